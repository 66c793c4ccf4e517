// What `harmonid verify` prints: the program's rank and conditioning, the identifiability
// and standard deviation of every parameter, and why rank is lost (aliasing), as text for
// people and as JSON for scripts (docs/cli.md, "JSON output").
#pragma once

#include <string>
#include <vector>

#include "numeric/verify.h"
#include "reports/json.h"

namespace harmonid::reports {

/// One sentence per cause of lost rank, e.g. "3 equally spaced alpha2 values from 0 deg
/// (0, 120, 240): sin(2*alpha2) = -sin(alpha2) on these values; wZ and wYZ merge".
struct AliasingMessage {
  std::string kind;      ///< "relation", "relations together", "too few values", "joint", ...
  std::string angle;     ///< empty for "joint" and "constants"
  std::string relation;  ///< for "relation": "sin(2*alpha2) = -sin(alpha2)"
  std::vector<std::string> conditions;  ///< for "constants": the factors that are 0
  std::size_t rank_lost = 0;
  const std::vector<numeric::Direction>* hidden = nullptr;  ///< may be null
  std::string text;
};

std::vector<AliasingMessage> aliasing_messages(const numeric::Verification& v);

/// "sin(2*alpha2) = -sin(alpha2)", "sin(2*alpha2) vanishes".
std::string relation_text(const numeric::HarmonicRelation& r, const std::string& angle);

/// "wZ - 2*wYZ".
std::string direction_text(const symbolic::Model& m, const numeric::Direction& d);

std::string verify_text(const numeric::Verification& v);
Json verify_json(const numeric::Verification& v);

}  // namespace harmonid::reports
