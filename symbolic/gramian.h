// The integral identifiability criterion (seed paper, eq. (2)): the Gramian
//     G = (2 pi)^-m  integral over full turns of every program angle of  sum_c h_c h_c^T,
// computed exactly from the normal form by orthogonality of the product basis:
//     G = C^T W C,   W = diag(prod_j (K_j == 0 ? 1 : 1/2)).
// Its rank equals rank C (frequency separation); both are computed and compared.
#pragma once

#include <optional>

#include "symbolic/problem.h"

namespace harmonid::symbolic {

struct Gramian {
  ExMatrix matrix;       ///< in the constants and free fixed angles
  std::size_t rank = 0;  ///< exact, over the field
};

/// `rank_c`, when given, is rank C, an upper bound of rank G (G = C^T W C): the rank is then
/// confirmed at a point (linear_algebra.h, rank_at_most) where it can be, exactly otherwise.
Gramian gramian(const Problem& p, const CoefficientMatrix& c,
                std::optional<std::size_t> rank_c = std::nullopt);

}  // namespace harmonid::symbolic
