#include "symbolic/gramian.h"

namespace harmonid::symbolic {

using GiNaC::ex;

Gramian gramian(const Problem& p, const CoefficientMatrix& c) {
  const std::size_t np = p.parameter_count();
  Gramian g;
  ExMatrix field(np, std::vector<ex>(np, 0));
  g.matrix.assign(np, std::vector<ex>(np, 0));
  for (std::size_t r = 0; r < c.field.size(); ++r) {
    const GiNaC::numeric w = mean_square(c.row_key[r]);
    const ex inv2 = 1 / (c.row_scale[r] * c.row_scale[r]);
    for (std::size_t a = 0; a < np; ++a) {
      if (c.field[r][a].is_zero()) continue;
      for (std::size_t b = 0; b < np; ++b) {
        if (c.field[r][b].is_zero()) continue;
        field[a][b] += w * c.field[r][a] * c.field[r][b] * inv2;
        g.matrix[a][b] += w * c.trig[r][a] * c.trig[r][b];
      }
    }
  }
  for (auto& row : field)
    for (auto& x : row) x = GiNaC::normal(x);
  for (auto& row : g.matrix)
    for (auto& x : row) x = x.expand();
  g.rank = exact_rank(field, np);
  return g;
}

}  // namespace harmonid::symbolic
