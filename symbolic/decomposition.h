// Modulation and block decomposition by frequency separation (seed paper, eq. (3)).
//
// An angle modulates x_p when a non-constant harmonic of it occurs in some h_{c,p}.
// Blocks: group the rows of C by (channel, harmonic of the first program angle t_1); two
// parameters are linked when they share such a group; the connected components are the
// blocks. With enough distinct values of t_1 the harmonics of t_1 separate, and each block
// is identified independently of the others (the paper's X2 and X3).
#pragma once

#include <vector>

#include "symbolic/problem.h"

namespace harmonid::symbolic {

/// Per parameter, the indices (into Model::angles, declaration order) of the angles
/// that modulate it: program angles and free fixed angles.
std::vector<std::vector<std::size_t>> modulation(const Problem& p);

struct Block {
  std::optional<std::size_t> angle;   ///< the angle that separates (none without program angles)
  std::vector<int> harmonics;         ///< of that angle, in the order 1, sin, cos, sin 2t, ...
  std::vector<std::size_t> parameters;
};

/// Blocks ordered by their first parameter; a parameter with a zero regressor is in none.
std::vector<Block> decompose(const Problem& p, const CoefficientMatrix& c);

}  // namespace harmonid::symbolic
