// What `harmonid design` prints: the optimal program (positions and repeats), the standard
// deviation of each parameter of interest, the criterion value and its certified
// efficiency bound, and for --compare the side-by-side study of grid, free and equally
// spaced programs; as text for people and as JSON for scripts (docs/cli.md, "JSON output").
#pragma once

#include <string>

#include "numeric/design.h"
#include "reports/json.h"

namespace harmonid::reports {

/// `timing`: with the wall time of the search (else the text is the same for the same input
/// and seed, byte for byte).
std::string design_text(const numeric::DesignSetup& s, const numeric::DesignResult& r, bool timing = false);
Json design_json(const numeric::DesignSetup& s, const numeric::DesignResult& r);

std::string comparison_text(const numeric::DesignSetup& s, const numeric::Comparison& c, bool timing = false);
Json comparison_json(const numeric::DesignSetup& s, const numeric::Comparison& c);

}  // namespace harmonid::reports
