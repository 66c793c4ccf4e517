// The plain-text summary that `harmonid analyze` prints for people.
#pragma once

#include <string>

#include "numeric/checks.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

/// `checks` may be null.
std::string analysis_text(const symbolic::Analysis& a, const numeric::NumericChecks* checks);

}  // namespace harmonid::reports
