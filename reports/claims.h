// The source's claims with their verdicts (numeric/claims.h), rendered: the section of the
// analysis text, the JSON key `claims`, and the report's section "Correspondence with the
// source" (one row per claim: the claim, where the source states it, the verdict, the
// reason with its figures). Each language's sentences are made from the verdict's kind and
// figures, not translated from English.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "numeric/claims.h"
#include "reports/language.h"
#include "symbolic/model.h"

namespace harmonid::reports {

/// "confirmed", "refined", "not confirmed" (JSON: "not_confirmed").
std::string verdict_text(Lang lang, numeric::ClaimVerdict v);

/// The analysis text's section on the claims; empty when the model states none.
std::string claims_text(const symbolic::Model& m, const numeric::ClaimChecks& checks);

/// The JSON array of the claims: kind, where, the claim's terms, verdict, reason and figures
/// (numbers as numbers), and the English sentence of the reason.
nlohmann::json claims_json(const symbolic::Model& m, const numeric::ClaimChecks& checks);

/// `harmonid analyze --json`: the analysis with its numeric checks (analysis_json of json.h),
/// then numeric_checks_skipped, claims and claims_skipped where the confirmation has them.
nlohmann::json analyze_json(const symbolic::Analysis& a, const numeric::AnalysisConfirmation& c);

/// The report's section "Correspondence with the source" (a table that fits the page).
std::string claims_latex(const symbolic::Model& m, const numeric::ClaimChecks& checks, Lang lang);

}  // namespace harmonid::reports
