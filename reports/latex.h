// The derivation report as a LaTeX document that reads like the paper: the model as
// written, the regressors in harmonic normal form, modulation, block decomposition (eq. (3)),
// identifiability with its conditions and invariance, sufficient conditions for grid
// programs, optimal programs when given, and the numeric verification. Every string from
// the model file is escaped; the model's `latex` keys are used only when plainly math.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "numeric/aliasing.h"
#include "numeric/checks.h"
#include "numeric/claims.h"
#include "reports/language.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

/// One more section, already typeset (e.g. optimal programs, verified programs), placed
/// after the grid conditions and before the numeric verification.
struct LatexSection {
  std::string title;
  std::string body;
};

struct LatexOptions {
  Lang lang = Lang::En;
  bool explain = false;  ///< teaching text between the steps
  std::vector<LatexSection> extra;
  /// Appendices, after the numeric verification (e.g. the exercises).
  std::vector<LatexSection> appendix;
  /// The aliasing rules of equally spaced values for the grid section
  /// (numeric::equal_spacing_rules), computed with the fixed angles at `spacing_fixed_deg`.
  const std::vector<numeric::EqualSpacingRule>* spacing = nullptr;
  std::map<std::string, double> spacing_fixed_deg;
  /// Values replacing the model file's constants (--set), shown in the table of constants.
  std::map<std::string, double> set;
  /// The source's claims with their verdicts (numeric::check_claims): the section
  /// "Correspondence with the source", before the numeric verification.
  const numeric::ClaimChecks* claims = nullptr;
};

std::string analysis_latex(const symbolic::Analysis& a, const numeric::NumericChecks* checks,
                           const LatexOptions& options = {});

}  // namespace harmonid::reports
