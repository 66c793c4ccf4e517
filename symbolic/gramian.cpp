#include "symbolic/gramian.h"

#include <cassert>

namespace harmonid::symbolic {

using GiNaC::ex;

Gramian gramian(const Problem& p, const CoefficientMatrix& c, std::optional<std::size_t> rank_c) {
  const std::size_t np = p.parameter_count();
  Gramian g;
  ExMatrix field(np, std::vector<ex>(np, 0));
  g.matrix.assign(np, std::vector<ex>(np, 0));
  // The rank is that of L G, L the lcm of the squared row scales (powers of 1 + u^2): its
  // entries are polynomials, sums of w_r (L / s_r^2) f_ra f_rb, so expand() suffices where the
  // sums of fractions of G itself each needed normal() (a third of the time).
  ex lcm = 1;
  std::vector<ex> squares(c.field.size());
  for (std::size_t r = 0; r < c.field.size(); ++r) {
    squares[r] = (c.row_scale[r] * c.row_scale[r]).expand();
    if (!squares[r].is_equal(lcm)) lcm = GiNaC::lcm(lcm, squares[r]);
  }
  for (std::size_t r = 0; r < c.field.size(); ++r) {
    const GiNaC::numeric w = mean_square(c.row_key[r]);
    ex factor;
    if (squares[r].is_equal(lcm)) {
      factor = w;
    } else {
      ex q;
      const bool exact = GiNaC::divide(lcm, squares[r], q);
      assert(exact);
      (void)exact;
      factor = (w * q).expand();
    }
    for (std::size_t a = 0; a < np; ++a) {
      if (c.field[r][a].is_zero()) continue;
      for (std::size_t b = 0; b < np; ++b) {
        if (c.field[r][b].is_zero()) continue;
        field[a][b] += factor * c.field[r][a] * c.field[r][b];
        g.matrix[a][b] += w * c.trig[r][a] * c.trig[r][b];
      }
    }
  }
  for (auto& row : g.matrix)
    for (auto& x : row)
      if (!x.is_zero()) x = x.expand();
  if (rank_c && rank_lower_bound(field, np) >= *rank_c) {
    g.rank = *rank_c;
    return g;
  }
  for (auto& row : field)
    for (auto& x : row)
      if (!x.is_zero()) x = x.expand();
  g.rank = exact_rank(field, np);
  return g;
}

}  // namespace harmonid::symbolic
