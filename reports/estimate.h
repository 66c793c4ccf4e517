// `harmonid estimate`: the estimates from measured data, as text for people and as JSON
// for scripts; and the pieces of the estimator's description that `simulate` shares.
#pragma once

#include <string>

#include "numeric/estimate.h"
#include "reports/json.h"

namespace harmonid::reports {

std::string estimate_text(const numeric::Estimate& e);
Json estimate_json(const numeric::Estimate& e);

/// What the estimate of parameter q measures: "w0", "w0 - 1/2*U_N*gP", or "" when it is
/// not estimated or only the program determines its bias.
std::string target_text(const numeric::Estimator& e, std::size_t q);

/// "estimated", "omitted" or "not identifiable" (with this program and estimator).
std::string status_text(const numeric::Estimator& e, std::size_t q);

/// "A = 90 deg, B = 10 deg" (empty without fixed angles).
std::string fixed_text(const numeric::Estimator& e);
Json fixed_json(const numeric::Estimator& e);

/// A number, or null when it is NaN.
Json number_json(double v);

}  // namespace harmonid::reports
