// Sufficient and necessary numbers of distinct angle values for grid programs (every
// combination of a set of values per program angle).
//
// For program angle t_j let the rows of C be grouped by o = (channel, harmonics of the
// other program angles). The functions of the model supported on o alone form the space
// W_o = C(ker C_{not o}) of functions of t_j, of dimension rank C - rank C_{not o}. Values
// of t_j that are fewer than dim W_o cannot separate W_o, whatever they are: so
//     n_j >= L_j = max_o (rank C - rank C_{not o})        (a proof, exact ranks).
// Sufficiency is shown by a witness: n_j values of t_j (the other angles over their
// continuum) at which the exact rank is rank C. When the witness has L_j values, the
// minimum is certified; the joint grid of all minimum counts is checked the same way.
// Witness points use rational half-angle tangents, so cos and sin are exact rationals,
// and random rational constants; an exact full rank at one point proves the generic one.
#pragma once

#include <vector>

#include "symbolic/identifiability.h"

namespace harmonid::symbolic {

struct MinimumValues {
  std::size_t angle = 0;
  int minimum = 1;
  int lower_bound = 1;
  bool certified = false;                  ///< minimum == lower_bound
  std::vector<double> witness_degrees;     ///< values of the angle that achieve full rank
  // The reason for the lower bound: the group o and what it holds.
  std::size_t witness_channel = 0;
  HarmonicKey witness_other;               ///< harmonics of the other program angles
  std::vector<std::size_t> witness_parameters;
  std::vector<int> witness_harmonics;      ///< harmonics of this angle spanned there
};

struct GridConditions {
  std::vector<MinimumValues> per_angle;   ///< one per program angle
  bool joint = false;                     ///< the grid of all minimum counts has full rank
  std::vector<std::vector<double>> joint_witness;  ///< per program angle, degrees
};

GridConditions grid_conditions(const Problem& p, const CoefficientMatrix& c,
                               const Identifiability& id, unsigned seed);

}  // namespace harmonid::symbolic
