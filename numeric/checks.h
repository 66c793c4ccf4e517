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
#include <optional>
#include <string>
#include <vector>

#include "numeric/linearization.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

/// What a check compares; each kind has its own sentence in the reports
/// (reports/checks.h), made from the figures in either language.
enum class CheckKind {
  generic_rank,             ///< SVD rank at random positions against the symbolic rank
  identifiable_parameters,  ///< numeric against symbolic identifiability, per parameter
  null_space,               ///< |M v|/(|M||v|) over the hidden directions
  combinations,             ///< |c.v|/(|c||v|) of the combinations over numeric null directions
  condition,                ///< the rank where a factor of the constants vanishes
  condition_moved,          ///< the same at constants moved off a special point of them
  condition_bisection,      ///< the same at a point placed by bisection (reported, not compared)
  condition_unplaced,       ///< no numeric point could be placed on the condition
  invariance,               ///< the parameters of interest at an invariance value
  invariance_condition,     ///< the parameters of interest where an invariance factor vanishes
  invariance_unplaced,      ///< no point of an invariance condition could be placed exactly
  minimal_grid,             ///< the witness of a minimal grid
  short_grid,               ///< random grids of a size proved too small
  grid_witness,             ///< the witness of the grid of the per-angle minima
  grid_minimum,             ///< one value fewer of an angle whose minimum is certified
  special_point,            ///< the model's constants are a special point of them
  on_condition,             ///< the model's constants make a condition vanish
  gramian,                  ///< quadrature against the exact Gramian
  linearization,            ///< regressors against central differences
};

/// Singular values within rounding of the tolerance: the ranks they leave possible.
struct RankSpan {
  double tolerance = 0;
  double factor = 0;  ///< numeric/rank.h kRankGap, either way
  std::size_t rank_min = 0, rank_max = 0;
};

/// The figures of a check; each kind sets those its sentence names, the rest stay empty.
struct CheckFigures {
  std::string subject;                      ///< a factor (model syntax) or an angle's name
  std::optional<double> degrees;            ///< invariance: the angle's value
  std::vector<int> sizes;                   ///< grids: values per program angle
  std::optional<std::size_t> rank;          ///< the numeric rank
  std::optional<std::size_t> symbolic;      ///< the symbolic rank it is compared with
  std::optional<std::size_t> generic;       ///< the model's generic rank
  std::optional<std::size_t> exact;         ///< the exact Gramian's rank
  std::optional<std::size_t> rank_at_model; ///< at the model's own values of the constants
  std::optional<std::size_t> positions;     ///< random positions
  std::optional<std::size_t> count;         ///< directions, combinations, values, grids
  std::optional<std::size_t> instead_of;    ///< grid minimum: the witness's values
  std::optional<double> sigma_ratio;        ///< sigma_min / sigma_max
  std::optional<double> residual;           ///< max |M v|/(|M||v|) or |c.v|/(|c||v|)
  std::optional<double> condition_number;
  std::optional<double> difference;         ///< largest relative difference
  std::vector<std::string> parameters;      ///< that disagree, or are not identifiable
  std::vector<std::string> near_singular;   ///< near-singular columns: undecided
  std::vector<std::string> more;            ///< special point: identifiable as well
  std::vector<std::string> fewer;           ///< special point: not identifiable
  std::vector<std::string> factors;         ///< factors (model syntax) that vanish
  std::map<std::string, double> constants;  ///< the values moved to
  std::optional<RankSpan> span;             ///< why a rank comparison is undecided
};

struct Check {
  CheckKind kind = CheckKind::generic_rank;
  /// "generic rank", "condition K-1", ...: the check's identifier (JSON `name`, the text).
  std::string name;
  bool passed = false;
  /// Not passed, but not a disagreement either: the figures decide neither way (singular
  /// values within rounding of the tolerance leave the symbolic rank possible).
  bool undecided = false;
  CheckFigures figures;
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
