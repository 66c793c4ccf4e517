// The JSON that scripts read (docs/cli.md, "JSON output"), built from the result structs.
// Keys keep the order of the interface; output is deterministic (no timings).
#pragma once

#include <nlohmann/json.hpp>

#include "numeric/checks.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

using Json = nlohmann::ordered_json;

/// A number, integral values as integers: {"A": 90}, {"wZ": 1, "wYZ": -2}.
Json integral_json(double x);

/// Degrees as clean_degrees gives them, integral values as integers.
Json degrees_json(double d);

/// `harmonid analyze --json`; `checks` may be null.
Json analysis_json(const symbolic::Analysis& a, const numeric::NumericChecks* checks);

}  // namespace harmonid::reports
