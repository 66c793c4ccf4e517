#include "symbolic/linear_algebra.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>

#include "symbolic/random.h"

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

// Arithmetic in (Z/kPrime)[i].
using Gauss = GaussResidue;
static_assert(ModularPoint::kPrime % 4 == 3, "-1 must be no square modulo the prime");

std::uint64_t sub_mod(std::uint64_t a, std::uint64_t b) { return (a + kPrime - b) % kPrime; }
Gauss gauss_add(Gauss a, Gauss b) { return {(a.re + b.re) % kPrime, (a.im + b.im) % kPrime}; }
Gauss gauss_sub(Gauss a, Gauss b) { return {sub_mod(a.re, b.re), sub_mod(a.im, b.im)}; }
Gauss gauss_mul(Gauss a, Gauss b) {
  return {sub_mod(mul_mod(a.re, b.re), mul_mod(a.im, b.im)),
          (mul_mod(a.re, b.im) + mul_mod(a.im, b.re)) % kPrime};
}
// a^-1 = conj(a) / (re^2 + im^2); the norm of a non-zero element is non-zero, -1 being no
// square.
Gauss gauss_inverse(Gauss a) {
  const std::uint64_t n = inverse_mod((mul_mod(a.re, a.re) + mul_mod(a.im, a.im)) % kPrime);
  return {mul_mod(a.re, n), mul_mod(sub_mod(0, a.im), n)};
}
Gauss gauss_pow(Gauss a, std::uint64_t e) {
  Gauss r{1, 0};
  for (; e; e >>= 1, a = gauss_mul(a, a))
    if (e & 1) r = gauss_mul(r, a);
  return r;
}

// The fixed square root of the prime q (or of 0 and 1): q^((kPrime + 1) / 4) when q is a
// square modulo kPrime, else i times that of -q, which then is one.
Gauss prime_square_root(std::uint64_t q) {
  const std::uint64_t r = q % kPrime;
  const std::uint64_t s = pow_mod(r, (kPrime + 1) / 4);
  if (mul_mod(s, s) == r) return {s, 0};
  return {0, pow_mod(sub_mod(0, r), (kPrime + 1) / 4)};
}

// The image of sqrt(n), n a positive integer below 2^40: n = s^2 q1 q2 ... (distinct
// primes q) gives s sqrt(q1) sqrt(q2) ...
bool integer_square_root(const GiNaC::numeric& n, Gauss& out) {
  if (n > GiNaC::numeric(1L << 40)) return false;
  std::uint64_t rest = static_cast<std::uint64_t>(n.to_long());
  out = {1, 0};
  for (std::uint64_t q : prime_factors(rest)) {
    int e = 0;
    while (rest % q == 0) rest /= q, ++e;
    out = gauss_mul(out, {pow_mod(q % kPrime, static_cast<std::uint64_t>(e / 2)), 0});
    if (e % 2) out = gauss_mul(out, prime_square_root(q));
  }
  return true;
}

// sqrt(n) of a positive integer over the primes, as an expression; n itself beyond 2^40.
ex integer_root_over_primes(const GiNaC::numeric& n) {
  if (n > GiNaC::numeric(1L << 40)) return GiNaC::sqrt(ex(n));
  std::uint64_t rest = static_cast<std::uint64_t>(n.to_long());
  ex out = 1;
  for (std::uint64_t q : prime_factors(rest)) {
    int e = 0;
    while (rest % q == 0) rest /= q, ++e;
    const GiNaC::numeric gq(static_cast<long>(q));
    out *= GiNaC::pow(gq, e / 2);
    if (e % 2) out *= GiNaC::sqrt(ex(gq));
  }
  return out;
}

struct SplitSquareRoots : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_exactly_a<GiNaC::power>(e) && GiNaC::is_exactly_a<GiNaC::numeric>(e.op(0)) &&
        GiNaC::is_exactly_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric& b = GiNaC::ex_to<GiNaC::numeric>(e.op(0));
      const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      if (b.is_rational() && b.is_positive() && x.is_rational() && x.denom() == 2) {
        // b^(k/2) = (sqrt(n) / sqrt(d))^k for b = n/d.
        const ex root = integer_root_over_primes(b.numer()) / integer_root_over_primes(b.denom());
        return GiNaC::pow(root, x.numer()).expand();
      }
    }
    return e.map(*this);
  }
};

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

std::vector<std::uint64_t> prime_factors(std::uint64_t n) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t q = 2; q * q <= n; ++q)
    if (n % q == 0) {
      out.push_back(q);
      while (n % q == 0) n /= q;
    }
  if (n > 1) out.push_back(n);
  return out;
}

ex split_square_roots(const ex& e) {
  SplitSquareRoots split;
  return split(e);
}

namespace {

bool is_prime_root(const ex& e) {
  if (!GiNaC::is_exactly_a<GiNaC::power>(e) || !GiNaC::is_exactly_a<GiNaC::numeric>(e.op(0)) ||
      !e.op(1).is_equal(GiNaC::numeric(1, 2)))
    return false;
  const GiNaC::numeric& b = GiNaC::ex_to<GiNaC::numeric>(e.op(0));
  return b.is_pos_integer();
}

struct ToSymbols : GiNaC::map_function {
  GiNaC::exmap& symbol_of;
  GiNaC::exmap& root_of;
  ToSymbols(GiNaC::exmap& s, GiNaC::exmap& r) : symbol_of(s), root_of(r) {}
  ex operator()(const ex& e) override {
    if (is_prime_root(e)) {
      auto it = symbol_of.find(e);
      if (it == symbol_of.end()) {
        const GiNaC::symbol s("r" + std::to_string(symbol_of.size()));
        it = symbol_of.emplace(e, s).first;
        root_of.emplace(s, e);
      }
      return it->second;
    }
    return e.map(*this);
  }
};

}  // namespace

ex RootSymbols::to_symbols(const ex& e) {
  ToSymbols f(symbol_of_, root_of_);
  return f(split_square_roots(e));
}

ex RootSymbols::to_roots(const ex& e) const {
  return root_of_.empty() ? e : e.subs(root_of_, GiNaC::subs_options::no_pattern);
}

std::vector<ex> RootSymbols::roots() const {
  std::vector<ex> out;
  for (const auto& [root, s] : symbol_of_) out.push_back(root);
  std::sort(out.begin(), out.end(), [](const ex& a, const ex& b) {
    return GiNaC::ex_to<GiNaC::numeric>(a.op(0)) < GiNaC::ex_to<GiNaC::numeric>(b.op(0));
  });
  return out;
}

bool has_root(const ex& e) {
  if (is_prime_root(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_root(e.op(i))) return true;
  return false;
}

ex norm_over_roots(const ex& e, const std::vector<ex>& roots) { return (e * other_conjugates(e, roots)).expand(); }

ex other_conjugates(const ex& e, const std::vector<ex>& roots) {
  ex out = 1;
  for (std::size_t signs = 1; signs < (std::size_t{1} << roots.size()); ++signs) {
    GiNaC::exmap conj;
    for (std::size_t k = 0; k < roots.size(); ++k)
      if (signs >> k & 1) conj[roots[k]] = -roots[k];
    out = (out * e.subs(conj, GiNaC::subs_options::no_pattern)).expand();
  }
  return out;
}

ModularPoint::ModularPoint(std::uint64_t seed) : seed_(seed) {}

bool ModularPoint::eval(const ex& e, Gauss& out) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& q = GiNaC::ex_to<GiNaC::numeric>(e);
    out = {0, 0};
    return residue(q.real(), out.re) && residue(q.imag(), out.im);
  }
  if (GiNaC::is_exactly_a<GiNaC::symbol>(e) || GiNaC::is_exactly_a<GiNaC::realsymbol>(e) ||
      GiNaC::is_exactly_a<GiNaC::possymbol>(e)) {
    auto it = values_.find(e);
    if (it == values_.end()) {
      std::uint64_t h = 14695981039346656037ULL;  // FNV-1a of the name
      for (unsigned char ch : GiNaC::ex_to<GiNaC::symbol>(e).get_name()) h = (h ^ ch) * 1099511628211ULL;
      Random draw(seed_ ^ h);
      it = values_.emplace(e, 1 + draw.below(kPrime - 1)).first;
    }
    out = {it->second, 0};
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_exactly_a<GiNaC::add>(e);
    Gauss acc{sum ? 0u : 1u, 0};
    for (std::size_t i = 0; i < e.nops(); ++i) {
      Gauss v;
      if (!eval(e.op(i), v)) return false;
      acc = sum ? gauss_add(acc, v) : gauss_mul(acc, v);
    }
    out = acc;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const ex expo = e.op(1);
    GiNaC::numeric n;  // the exponent is n, or n / 2 of a positive rational number
    Gauss b;
    if (expo.info(GiNaC::info_flags::integer)) {
      n = GiNaC::ex_to<GiNaC::numeric>(expo);
      if (!eval(e.op(0), b)) return false;
    } else if (GiNaC::is_exactly_a<GiNaC::numeric>(expo) && GiNaC::ex_to<GiNaC::numeric>(expo).is_rational() &&
               GiNaC::ex_to<GiNaC::numeric>(expo).denom() == 2 &&
               GiNaC::is_exactly_a<GiNaC::numeric>(e.op(0)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(0)).is_rational() &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(0)).is_positive()) {
      // sqrt(a / d) = sqrt(a) sqrt(d) / d, both roots positive.
      const GiNaC::numeric& q = GiNaC::ex_to<GiNaC::numeric>(e.op(0));
      Gauss ra, rd;
      std::uint64_t d;
      if (!integer_square_root(q.numer(), ra) || !integer_square_root(q.denom(), rd) ||
          !residue(q.denom(), d) || d == 0)
        return false;
      b = gauss_mul(gauss_mul(ra, rd), {inverse_mod(d), 0});
      n = GiNaC::ex_to<GiNaC::numeric>(expo).numer();
    } else {
      return false;
    }
    // b^n: the multiplicative group has kPrime^2 - 1 elements.
    const GiNaC::numeric order(GiNaC::numeric(static_cast<long>(kPrime)) * static_cast<long>(kPrime) - 1);
    const GiNaC::numeric m = GiNaC::mod(GiNaC::abs(n), order);
    b = gauss_pow(b, static_cast<std::uint64_t>(m.to_long()));
    if (n.is_negative()) {
      if (b.is_zero()) return false;
      b = gauss_inverse(b);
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
  Gauss ax, bx, ay, by;
  if (x.eval(a, ax) && x.eval(b, bx) && y.eval(a, ay) && y.eval(b, by) &&
      gauss_mul(ax, by) != gauss_mul(ay, bx))
    return false;
  if (b.is_zero()) return a.is_zero();
  return GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(split_square_roots(a / b)));
}

std::size_t rank_lower_bound(const ExMatrix& a, std::size_t ncols) {
  ModularPoint point;
  std::vector<std::vector<Gauss>> m;
  m.reserve(a.size());
  for (const auto& row : a) {
    std::vector<Gauss> r(ncols);
    bool nonzero = false;
    for (std::size_t j = 0; j < ncols; ++j) {
      if (row[j].is_zero()) continue;
      if (!point.eval(row[j], r[j])) return 0;
      nonzero = nonzero || !r[j].is_zero();
    }
    if (nonzero) m.push_back(std::move(r));
  }
  // Elimination over (Z/kPrime)[i], a field: the rank there is at most the rank over the
  // entries' own field.
  std::size_t rank = 0;
  for (std::size_t c = 0; c < ncols && rank < m.size(); ++c) {
    std::size_t p = rank;
    while (p < m.size() && m[p][c].is_zero()) ++p;
    if (p == m.size()) continue;
    std::swap(m[rank], m[p]);
    const Gauss inv = gauss_inverse(m[rank][c]);
    for (std::size_t i = rank + 1; i < m.size(); ++i) {
      if (m[i][c].is_zero()) continue;
      const Gauss f = gauss_mul(m[i][c], inv);
      for (std::size_t j = c; j < ncols; ++j)
        if (!m[rank][j].is_zero()) m[i][j] = gauss_sub(m[i][j], gauss_mul(f, m[rank][j]));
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
