// `harmonid simulate`: the Monte Carlo statistics of a program's estimates beside their
// predictions, as text for people and as JSON for scripts.
#pragma once

#include <string>

#include "numeric/simulate.h"
#include "reports/json.h"

namespace harmonid::reports {

std::string simulate_text(const numeric::Simulation& s);
Json simulate_json(const numeric::Simulation& s);

}  // namespace harmonid::reports
