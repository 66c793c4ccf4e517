#include "symbolic/linear_algebra.h"

#include <cstdint>
#include <map>
#include <numeric>
#include <random>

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

constexpr std::uint64_t kPrime = ModularPoint::kPrime;

std::uint64_t mul_mod(std::uint64_t a, std::uint64_t b) { return a * b % kPrime; }

std::uint64_t pow_mod(std::uint64_t a, std::uint64_t e) {
  std::uint64_t r = 1;
  for (; e; e >>= 1, a = mul_mod(a, a))
    if (e & 1) r = mul_mod(r, a);
  return r;
}

std::uint64_t inverse_mod(std::uint64_t a) { return pow_mod(a, kPrime - 2); }

bool residue(const GiNaC::numeric& q, std::uint64_t& out) {
  if (!q.is_rational()) return false;
  const GiNaC::numeric p(static_cast<long>(kPrime));
  const auto n = static_cast<std::uint64_t>(GiNaC::mod(q.numer(), p).to_long());
  const auto d = static_cast<std::uint64_t>(GiNaC::mod(q.denom(), p).to_long());
  if (d == 0) return false;
  out = mul_mod(n, inverse_mod(d));
  return true;
}

}  // namespace

namespace {

// The row, times one power of lc, reduced modulo f to degree < d in x.
void reduce_row(std::vector<ex>& row, const ex& f, const GiNaC::symbol& x, int d, const ex& lc) {
  int top = 0;
  for (auto& e : row) {
    if (e.is_zero()) continue;
    e = e.expand();
    top = std::max(top, e.degree(x) - d + 1);
  }
  if (top <= 0) return;
  for (auto& e : row) {
    if (e.is_zero()) continue;
    const int deg = e.degree(x);
    if (deg < d) {
      e = (e * GiNaC::pow(lc, top)).expand();
      continue;
    }
    // prem multiplies by lc^(deg - d + 1).
    const ex r = GiNaC::prem(e, f, x);
    e = (r * GiNaC::pow(lc, top - (deg - d + 1))).expand();
  }
  // A common numeric content is a unit: divide it out to keep the numbers small.
  GiNaC::numeric g = 0;
  for (const auto& e : row)
    if (!e.is_zero()) g = GiNaC::gcd(g, e.integer_content());
  if (g != 0 && g != 1)
    for (auto& e : row)
      if (!e.is_zero()) e = (e / g).expand();
}

}  // namespace

std::size_t rank_on_hypersurface(const ExMatrix& a_in, std::size_t ncols, const ex& f_in,
                                 const ex& x_in) {
  const GiNaC::symbol& x = GiNaC::ex_to<GiNaC::symbol>(x_in);
  const ex f = f_in.expand();
  const int d = f.degree(x);
  const ex lc = f.lcoeff(x);
  ExMatrix a;
  for (const auto& row_in : a_in) {
    std::vector<ex> row;
    bool nonzero = false;
    for (const ex& e : row_in) {
      ex n = e.is_zero() ? ex(0) : GiNaC::normal(e).numer();
      row.push_back(n);
    }
    reduce_row(row, f, x, d, lc);
    for (const ex& e : row) nonzero = nonzero || !e.is_zero();
    if (nonzero) a.push_back(std::move(row));
  }
  std::size_t r = 0;
  for (std::size_t c = 0; c < ncols && r < a.size(); ++c) {
    std::size_t best = a.size(), best_size = 0;
    for (std::size_t i = r; i < a.size(); ++i) {
      if (a[i][c].is_zero()) continue;
      const std::size_t s = expression_size(a[i][c]);
      if (best == a.size() || s < best_size) {
        best = i;
        best_size = s;
      }
    }
    if (best == a.size()) continue;
    std::swap(a[r], a[best]);
    const ex pivot = a[r][c];
    for (std::size_t i = r + 1; i < a.size(); ++i) {
      if (a[i][c].is_zero()) continue;
      const ex m = a[i][c];
      for (std::size_t j = 0; j < ncols; ++j) a[i][j] = (pivot * a[i][j] - m * a[r][j]).expand();
      a[i][c] = 0;
      reduce_row(a[i], f, x, d, lc);
    }
    ++r;
  }
  return r;
}

ModularPoint::ModularPoint(std::uint64_t seed) : gen_(seed) {}

bool ModularPoint::eval(const ex& e, std::uint64_t& out) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) return residue(GiNaC::ex_to<GiNaC::numeric>(e), out);
  if (GiNaC::is_exactly_a<GiNaC::symbol>(e) || GiNaC::is_exactly_a<GiNaC::realsymbol>(e) ||
      GiNaC::is_exactly_a<GiNaC::possymbol>(e)) {
    auto it = values_.find(e);
    if (it == values_.end()) {
      std::uniform_int_distribution<std::uint64_t> draw(1, kPrime - 1);
      it = values_.emplace(e, draw(gen_)).first;
    }
    out = it->second;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_exactly_a<GiNaC::add>(e);
    std::uint64_t acc = sum ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      std::uint64_t v;
      if (!eval(e.op(i), v)) return false;
      acc = sum ? (acc + v) % kPrime : mul_mod(acc, v);
    }
    out = acc;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const ex expo = e.op(1);
    if (!expo.info(GiNaC::info_flags::integer)) return false;
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(expo);
    std::uint64_t b;
    if (!eval(e.op(0), b)) return false;
    const GiNaC::numeric m = GiNaC::mod(GiNaC::abs(n), GiNaC::numeric(static_cast<long>(kPrime - 1)));
    b = pow_mod(b, static_cast<std::uint64_t>(m.to_long()));
    if (n.is_negative()) {
      if (b == 0) return false;
      b = inverse_mod(b);
    }
    out = b;
    return true;
  }
  return false;
}

bool proportional(const ex& a, const ex& b) {
  // a = c b makes a(x) b(y) = a(y) b(x) at any two points (and modulo the prime): a pair of
  // points where it fails disproves it at the cost of two evaluations.
  ModularPoint x(1), y(2);
  std::uint64_t ax, bx, ay, by;
  if (x.eval(a, ax) && x.eval(b, bx) && y.eval(a, ay) && y.eval(b, by) &&
      mul_mod(ax, by) != mul_mod(ay, bx))
    return false;
  if (b.is_zero()) return a.is_zero();
  return GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(a / b));
}

std::size_t rank_lower_bound(const ExMatrix& a, std::size_t ncols) {
  ModularPoint point;
  std::vector<std::vector<std::uint64_t>> m;
  m.reserve(a.size());
  for (const auto& row : a) {
    std::vector<std::uint64_t> r(ncols, 0);
    bool nonzero = false;
    for (std::size_t j = 0; j < ncols; ++j) {
      if (row[j].is_zero()) continue;
      if (!point.eval(row[j], r[j])) return 0;
      nonzero = nonzero || r[j] != 0;
    }
    if (nonzero) m.push_back(std::move(r));
  }
  std::size_t rank = 0;
  for (std::size_t c = 0; c < ncols && rank < m.size(); ++c) {
    std::size_t p = rank;
    while (p < m.size() && m[p][c] == 0) ++p;
    if (p == m.size()) continue;
    std::swap(m[rank], m[p]);
    const std::uint64_t inv = inverse_mod(m[rank][c]);
    for (std::size_t i = rank + 1; i < m.size(); ++i) {
      if (m[i][c] == 0) continue;
      const std::uint64_t f = mul_mod(m[i][c], inv);
      for (std::size_t j = c; j < ncols; ++j)
        if (m[rank][j]) m[i][j] = (m[i][j] + kPrime - mul_mod(f, m[rank][j])) % kPrime;
    }
    ++rank;
  }
  return rank;
}

std::size_t rank_at_most(const ExMatrix& a, std::size_t ncols, std::size_t expected) {
  if (rank_lower_bound(a, ncols) >= expected) return expected;
  return exact_rank(a, ncols);
}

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
