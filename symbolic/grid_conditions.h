// Sufficient and necessary numbers of distinct angle values for grid programs (every
// combination of a set of values per program angle).
//
// Per angle. For program angle t_j let the rows of C be grouped by o = (channel, harmonics
// of the other program angles). The functions of the model supported on o alone form the
// space W_o = C(ker C_{not o}) of functions of t_j, of dimension rank C - rank C_{not o}.
// Values of t_j that are fewer than dim W_o cannot separate W_o, whatever they are: so
//     n_j >= L_j = max_o (rank C - rank C_{not o})        (a proof, exact ranks).
// Sufficiency is shown by a witness: n_j values of t_j (the other angles over their
// continuum) at which the exact rank is rank C. When the witness has L_j values, the
// minimum is certified.
//
// Jointly. The per-angle minima together may not suffice (an accelerometer triad on a
// two-axis stand: 2 values of each angle, but 4 positions of 3 channels give 12 rows for
// 15 unknowns). The grid sizes n = (n_1, ..., n_k) that identify everything identifiable
// over the continuum form an up-set (more values never lose rank); its minimal elements,
// the Pareto set, are found by enumerating sizes by their number of positions up to
// n_j <= 2 K_j + 1 (K_j the highest harmonic of t_j: more values separate nothing more).
// The grid matrix splits into blocks of parameters that share a channel, each tested
// separately. A size is
//  - sufficient when a witness grid has full exact rank: its rank modulo a prime p at a
//    homomorphic image of the exact point (constants at random residues, rational
//    half-angle tangents or roots of unity as residues) is a lower bound on the exact rank;
//  - proved insufficient by one of the bounds (for any values of the angles):
//      counting: for a set S of angles with N_S combinations of their values and the
//        others over their continuum, each group g = (channel, harmonics of the others)
//        gives at most min(N_S, rank C_g) rows: sum_g min(N_S, rank C_g) < rank of the
//        block (S = all angles: positions x channels);
//      per angle: n_j < L_j;
//      exact: the rank with the values as indeterminates (half-angle tangents over Q and
//        the constants), the largest over all grids of the size, by exact elimination
//        where that is small enough; also with the values of a set S of angles only, the
//        others over their continuum (an upper bound with fewer indeterminates);
//  - otherwise short at random points only: not proved.
// A minimal size is proved minimal when every size with one value fewer of one angle is
// proved insufficient (more values never lose rank, so all smaller sizes are then too).
//
// A discrete angle (a mounting, Angle::values) has no harmonics: its values are copies of
// the channels. A grid takes a set S of its values; S identifies the model when the rows of
// its copies have rank C (exact), and the sizes of the continuous angles are then searched
// as above on those rows alone. The Pareto set is over (|S|, n) for every such S; a size
// with one value fewer of the discrete angle is proved short when every choice of that many
// values has a short exact rank (the other angles over their continuum), and one with one
// value fewer of a continuous angle when the other choices are short so and the witness's
// choice has the proof above.
#pragma once

#include <vector>

#include "symbolic/identifiability.h"

namespace harmonid::symbolic {

struct MinimumValues {
  std::size_t angle = 0;
  int minimum = 1;
  int lower_bound = 1;
  bool certified = false;                  ///< minimum == lower_bound
  /// lower_bound proved by the exact rank with one value fewer as indeterminates (the
  /// other angles over their continuum), beyond the groups' bound below
  bool exact_bound = false;
  std::vector<double> witness_degrees;     ///< values of the angle that achieve full rank
  // The reason for the lower bound: the group o and what it holds.
  std::size_t witness_channel = 0;
  HarmonicKey witness_other;               ///< harmonics of the other program angles
  std::vector<std::size_t> witness_parameters;
  std::vector<int> witness_harmonics;      ///< harmonics of this angle spanned there
  /// A discrete angle: the bound is by exhaustion, each choice of lower_bound - 1 of its
  /// values (the other angles over their continuum) has exact rank at most `short_rank`.
  bool discrete = false;
  std::size_t short_rank = 0;
};

/// Why a grid size cannot identify the model, or that this is not proved.
struct GridShortfall {
  enum class Proof {
    none,       ///< short at random grids only (their rank bounds the best from below)
    counting,   ///< too few rows for the block: sum_g min(combinations, rank C_g) < rank
    per_angle,  ///< fewer values of an angle than its proved lower bound L_j
    exact,      ///< the exact rank with the values as indeterminates is short
    values,     ///< a discrete angle: every choice of this many of its values is short
  };
  std::vector<int> sizes;      ///< values per program angle
  Proof proof = Proof::none;
  std::size_t rank_seen = 0;   ///< rank of a random grid of the size (all blocks)
  std::size_t needed = 0;      ///< counting, exact: the rank of the block that falls short
  std::size_t at_most = 0;     ///< counting, exact: the most any grid of the size reaches there
  std::vector<std::size_t> channels;  ///< counting, exact: the channels of that block
  /// counting: program indices of the angles counted (S); exact: those with indeterminate
  /// values, the others over their continuum (all of them: the grid itself)
  std::vector<std::size_t> counted;
  std::size_t combinations = 0;       ///< counting: N_S, the product of their counts
  std::size_t groups = 0;             ///< counting: the groups g of the block
  std::size_t angle = 0;              ///< per_angle, values: program index of the angle
  int lower_bound = 0;                ///< per_angle: L_j
  bool proved() const { return proof != Proof::none; }
};

/// One minimal grid size with its witness.
struct MinimalGrid {
  std::vector<int> sizes;                    ///< values per program angle
  std::size_t positions = 1;                 ///< the product of the sizes
  std::vector<std::vector<double>> witness;  ///< per program angle, degrees, ascending
  bool equally_spaced = false;  ///< the witness is equally spaced (from 0 or half a step)
  double condition = 0;         ///< of the witness, column-scaled; 0 when not measured
  bool proved_minimal = false;  ///< every size with one value fewer is proved short
  std::vector<GridShortfall> smaller;  ///< one value fewer of each angle with more than one
};

struct GridConditions {
  std::vector<MinimumValues> per_angle;   ///< one per program angle
  bool joint = false;                     ///< the grid of all minimum counts has full rank
  std::vector<std::vector<double>> joint_witness;  ///< per program angle, degrees
  GridShortfall joint_shortfall;          ///< why that grid is short, when it is

  /// The Pareto set, by number of positions, then counts in program order: front() is the
  /// grid with fewest positions.
  std::vector<MinimalGrid> minimal;
  std::vector<int> caps;          ///< the largest count searched per angle (2 K_j + 1)
  bool search_complete = false;   ///< every size up to the caps was decided
  std::size_t sizes_tested = 0;   ///< sizes whose rank was computed
  std::string search_note;        ///< why the search stopped or did not run
};

GridConditions grid_conditions(const Problem& p, const CoefficientMatrix& c,
                               const Identifiability& id, unsigned seed);

}  // namespace harmonid::symbolic
