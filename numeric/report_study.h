// The numeric part of the derivation report (`harmonid report`): the checks of the analysis
// at the constants' values, the aliasing rules of equally spaced values, and the optimal
// programs with their comparative study. The fixed angles the analysis leaves symbolic take
// the values of numeric/fixed_angles.h. A model whose constants lack values gets none of
// them; one whose fixed angle has no such value gets the checks only. With a truth file, the
// worked calibration of numeric/worked_calibration.h on a program of the study.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "numeric/aliasing.h"
#include "numeric/checks.h"
#include "numeric/claims.h"
#include "numeric/criteria.h"
#include "numeric/design.h"
#include "numeric/positions.h"
#include "numeric/worked_calibration.h"
#include "symbolic/analysis.h"
#include "symbolic/model.h"

namespace harmonid::numeric {

struct ReportStudyOptions {
  std::vector<CriterionKind> criteria = {CriterionKind::D, CriterionKind::Ds};  ///< of the program tables
  CriterionKind compare = CriterionKind::Ds;  ///< of the comparative study
  double step_deg = 0;  ///< candidates' step, degrees; 0: chosen (StudyRequest::step_deg)
  int starts = 8;       ///< random starts of the exchange algorithms, 0 to 1000
  unsigned seed = 1;
  /// The programs refined off the candidates and rounded to this many degrees
  /// (StudyRequest::resolution_deg); 0: as found on the candidates.
  double resolution_deg = 0.01;
  bool programs = true;  ///< the optimal programs and the study
  /// The model's true values (numeric/truth.h) for the worked calibration; empty: none.
  std::string truth_file;
};

struct ReportStudy {
  std::optional<NumericChecks> checks;  ///< none when the constants lack values
  /// The source's claims with their verdicts; none when the model states none or its
  /// constants lack values.
  std::optional<ClaimChecks> claims;
  std::map<std::string, double> set;  ///< the constants' values given with --set
  /// With every fixed angle at a value (given, or the first invariance value); the study
  /// refers to it, so it stays where it is when the struct moves.
  std::unique_ptr<const symbolic::Analysis> fixed;
  /// The aliasing rules of equally spaced values, when `fixed` is there, computed with the
  /// angles the analysis leaves symbolic at `spacing_fixed_deg`.
  std::optional<std::vector<EqualSpacingRule>> spacing;
  std::map<std::string, double> spacing_fixed_deg;
  std::optional<ProgramStudy> study;
  /// The position table of the program the report recommends: the first criterion's best
  /// grid (its best free program when no grid estimates). With `study`.
  std::optional<PositionTable> positions;
  bool positions_of_grid = true;  ///< the table is of the grid, not of the free program
  /// Why the programs are missing when they were asked for and `fixed` is there (e.g. a
  /// candidate set too large for the chosen step); empty otherwise.
  std::string programs_unavailable;
  /// A fixed angle that the programs need a value of, when they were asked for, no value was
  /// given and the analysis has no exact invariance value of it (`fixed` is then absent).
  struct NeedsFix {
    std::string angle;
    bool generic = false;             ///< the interest is identifiable at its generic values
    std::vector<double> at_constants; ///< values that depend on the constants, at their values
  };
  std::vector<NeedsFix> programs_need_fix;
  /// The worked calibration, when a truth file was given and the study has a program: the
  /// study's equally spaced grid of its largest size, or that size's first optimal grid
  /// when the equally spaced one loses rank; simulated with the seed of the options.
  std::optional<WorkedCalibration> worked;
};

/// The report's numeric work on the analysis `a` of `model`, made with the fixed angles'
/// values `fix` (degrees), the constants' values overridden by `set`. InputError for options out of range,
/// and when programs of an explicit step cannot be computed.
ReportStudy report_study(const symbolic::Model& model, const symbolic::Analysis& a,
                         const std::map<std::string, double>& fix, const std::map<std::string, double>& set,
                         const ReportStudyOptions& o);

}  // namespace harmonid::numeric
