// Numeric confirmation of the symbolic analysis: every exact conclusion is tested in
// floating point at the constants' values, with random positions from a seeded
// generator. A disagreement is a failed check, reported with its figures, never hidden.
// Ranks follow numeric/rank.h (independent blocks, a tolerance from the size and the
// entries' rounding bounds); where singular values lie so near the tolerance that the
// symbolic rank stays possible, the check is undecided, not failed.
//
//  - generic rank and identifiability: SVD of the regressor matrix at random positions;
//  - null space: |M v| / (|M| |v|) is at rounding level for each hidden direction;
//  - identifiable combinations: orthogonal to the numeric null space;
//  - conditions: with a factor set to zero (one constant solved from it) the rank drops
//    to the value the symbolic analysis gives;
//  - invariance: at each value of the fixed angle every parameter of interest is
//    identifiable;
//  - grid conditions: the witness grid has full rank, and dropping one value of an angle
//    whose minimum is certified loses rank; every minimal grid's witness has full rank, and
//    random grids of every size proved too small have less;
//  - the Gramian: the mean of h h^T over an equally spaced grid of 2K+1 values per angle
//    (exact for trigonometric polynomials of degree 2K) equals the symbolic Gramian;
//  - linearization (models with `linearize: true`): the regressors are the derivatives
//    of the exact measurement at zero, and the size of the dropped terms.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "numeric/linearization.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

struct Check {
  std::string name;    ///< "generic rank", "null space", ...
  bool passed = false;
  std::string detail;  ///< the figures
  /// Not passed, but not a disagreement either: the figures decide neither way (singular
  /// values within rounding of the tolerance leave the symbolic rank possible).
  bool undecided = false;
};

struct NumericChecks {
  std::vector<Check> checks;
  std::map<std::string, double> constants;     ///< the values used
  std::map<std::string, double> fixed_angles;  ///< degrees, for free fixed angles
  unsigned seed = 1;
  std::optional<LinearizationCheck> linearization;  ///< models with `linearize: true`
  /// No check failed (an undecided check is no disagreement).
  bool all_passed() const;
  std::size_t undecided() const;
};

/// `constants` as from Model::constant_values (with --set applied).
NumericChecks check_analysis(const symbolic::Analysis& a,
                             const std::map<std::string, double>& constants, unsigned seed = 1);

}  // namespace harmonid::numeric
