#include "symbolic/linear_algebra.h"

#include <numeric>

namespace harmonid::symbolic {

using GiNaC::ex;

std::size_t expression_size(const ex& e) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < e.nops(); ++i) n += expression_size(e.op(i));
  return n;
}

namespace {

// normal() of an entry; a rational number is already normal (witness grids and points on a
// condition give matrices of numbers, where normal() alone would be most of the work).
ex simplify(const ex& e) { return GiNaC::is_exactly_a<GiNaC::numeric>(e) ? e : GiNaC::normal(e); }

// Forward elimination: out gets the rank, the pivots and (with `minor`) their product; `a`
// is left with the pivot rows on top. The rank alone needs neither the minor nor the back
// substitution, about half the work of the reduced form.
void eliminate(ExMatrix& a, std::size_t ncols, const std::vector<std::size_t>& order_in, bool minor,
               Echelon& out) {
  std::vector<std::size_t> order = order_in;
  if (order.empty()) {
    order.resize(ncols);
    std::iota(order.begin(), order.end(), 0);
  }
  for (auto& row : a)
    for (auto& x : row)
      if (!x.is_zero()) x = simplify(x);  // sparse matrices: zeros cost nothing
  std::vector<std::size_t> origin(a.size());
  std::iota(origin.begin(), origin.end(), 0);

  std::size_t r = 0;
  for (std::size_t c : order) {
    if (r == a.size()) break;
    // The simplest non-zero entry of column c at or below row r: numbers first.
    std::size_t best = a.size(), best_size = 0;
    for (std::size_t i = r; i < a.size(); ++i) {
      if (a[i][c].is_zero()) continue;
      const std::size_t s = GiNaC::is_a<GiNaC::numeric>(a[i][c]) ? 0 : expression_size(a[i][c]);
      if (best == a.size() || s < best_size) {
        best = i;
        best_size = s;
      }
    }
    if (best == a.size()) continue;
    std::swap(a[r], a[best]);
    std::swap(origin[r], origin[best]);
    const ex pivot = a[r][c];
    if (minor) out.minor *= pivot;
    for (std::size_t i = r + 1; i < a.size(); ++i) {
      if (a[i][c].is_zero()) continue;
      const ex f = simplify(a[i][c] / pivot);
      for (std::size_t j = 0; j < ncols; ++j)
        if (!a[r][j].is_zero()) a[i][j] = simplify(a[i][j] - f * a[r][j]);
      a[i][c] = 0;
    }
    out.pivot_cols.push_back(c);
    out.pivot_rows.push_back(origin[r]);
    ++r;
  }
  out.rank = r;
  if (minor) out.minor = GiNaC::normal(out.minor);
}

}  // namespace

Echelon echelon(const ExMatrix& input, std::size_t ncols, const std::vector<std::size_t>& order) {
  ExMatrix a = input;
  Echelon out;
  eliminate(a, ncols, order, true, out);
  const std::size_t r = out.rank;
  // Back substitution to the reduced form.
  a.resize(r);
  for (std::size_t k = r; k-- > 0;) {
    const std::size_t c = out.pivot_cols[k];
    const ex pivot = a[k][c];
    for (std::size_t j = 0; j < ncols; ++j)
      if (!a[k][j].is_zero()) a[k][j] = simplify(a[k][j] / pivot);
    for (std::size_t i = 0; i < k; ++i) {
      if (a[i][c].is_zero()) continue;
      const ex f = a[i][c];
      for (std::size_t j = 0; j < ncols; ++j)
        if (!a[k][j].is_zero()) a[i][j] = simplify(a[i][j] - f * a[k][j]);
    }
  }
  out.reduced = std::move(a);
  return out;
}

ExMatrix null_space(const Echelon& e, std::size_t ncols) {
  std::vector<bool> is_pivot(ncols, false);
  for (std::size_t c : e.pivot_cols) is_pivot[c] = true;
  ExMatrix basis;
  for (std::size_t f = 0; f < ncols; ++f) {
    if (is_pivot[f]) continue;
    std::vector<ex> v(ncols, 0);
    v[f] = 1;
    for (std::size_t k = 0; k < e.rank; ++k) v[e.pivot_cols[k]] = GiNaC::normal(-e.reduced[k][f]);
    basis.push_back(std::move(v));
  }
  return basis;
}

std::size_t exact_rank(const ExMatrix& input, std::size_t ncols) {
  ExMatrix a = input;
  Echelon out;
  eliminate(a, ncols, {}, false, out);
  return out.rank;
}

}  // namespace harmonid::symbolic
