#include "symbolic/grid_conditions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "symbolic/linear_algebra.h"
#include "symbolic/random.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

using u64 = std::uint64_t;

class RandomRationals {
 public:
  explicit RandomRationals(unsigned seed) : gen_(seed) {}
  GiNaC::numeric next() {
    // One draw per statement: the numerator, its sign, the denominator, in this order.
    const long num = static_cast<long>(gen_.between(1, 97));
    const bool negative = gen_.below(2) == 1;
    const long den = static_cast<long>(gen_.between(1, 89));
    return GiNaC::numeric(negative ? -num : num, den);
  }
  // n distinct half-angle tangents.
  std::vector<GiNaC::numeric> distinct(int n) {
    std::vector<GiNaC::numeric> out;
    while (static_cast<int>(out.size()) < n) {
      const GiNaC::numeric u = next();
      if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    }
    return out;
  }

 private:
  Random gen_;
};

ex phi(int h, const AngleValue& v) {
  if (h == 0) return 1;
  return h > 0 ? v.cos_k[h] : v.sin_k[-h];
}

// C (unscaled) with the constants and free fixed angles at a random rational point.
ExMatrix at_random_point(const Problem& p, const CoefficientMatrix& c, RandomRationals& rnd) {
  GiNaC::exmap point;
  for (const ex& s : p.field_symbols()) point[s] = rnd.next();
  ExMatrix out = c.field;
  for (std::size_t r = 0; r < out.size(); ++r)
    for (auto& x : out[r])
      if (!x.is_zero()) x = GiNaC::normal((x / c.row_scale[r]).subs(point));
  return out;
}

HarmonicKey without(const HarmonicKey& k, std::size_t jj) {
  HarmonicKey o;
  for (std::size_t i = 0; i < k.size(); ++i)
    if (i != jj) o.push_back(k[i]);
  return o;
}

// ---------------------------------------------------------------------------------------
// Arithmetic modulo a prime p < 2^32 (products fit in 64 bits).

struct Zp {
  u64 p = 0;
  u64 add(u64 a, u64 b) const {
    const u64 s = a + b;
    return s >= p ? s - p : s;
  }
  u64 sub(u64 a, u64 b) const { return a >= b ? a - b : a + p - b; }
  u64 mul(u64 a, u64 b) const { return a * b % p; }
  u64 pow(u64 a, u64 e) const {
    u64 r = 1;
    for (a %= p; e; e >>= 1, a = mul(a, a))
      if (e & 1) r = mul(r, a);
    return r;
  }
  u64 inv(u64 a) const { return pow(a, p - 2); }
};

// Miller-Rabin with the bases 2, 7, 61: exact below 4759123141 > 2^32.
bool is_prime(u64 n) {
  if (n < 2) return false;
  for (u64 q : {2ULL, 3ULL, 5ULL, 7ULL, 11ULL, 13ULL, 61ULL})
    if (n % q == 0) return n == q;
  u64 d = n - 1;
  int s = 0;
  while (!(d & 1)) d >>= 1, ++s;
  const Zp f{n};
  for (u64 a : {2ULL, 7ULL, 61ULL}) {
    u64 x = f.pow(a, d);
    if (x == 1 || x == n - 1) continue;
    bool composite = true;
    for (int i = 1; i < s && composite; ++i) {
      x = f.mul(x, x);
      composite = x != n - 1;
    }
    if (composite) return false;
  }
  return true;
}

// Tonelli-Shanks: a square root of a modulo the odd prime p, if a is a square.
bool sqrt_mod(const Zp& f, u64 a, u64& root) {
  a %= f.p;
  if (a == 0) {
    root = 0;
    return true;
  }
  if (f.pow(a, (f.p - 1) / 2) != 1) return false;
  u64 q = f.p - 1;
  u64 s = 0;
  while (!(q & 1)) q >>= 1, ++s;
  u64 z = 2;
  while (f.pow(z, (f.p - 1) / 2) != f.p - 1) ++z;
  u64 m = s, c = f.pow(z, q), t = f.pow(a, q), x = f.pow(a, (q + 1) / 2);
  while (t != 1) {
    u64 i = 0;
    for (u64 tt = t; tt != 1; tt = f.mul(tt, tt)) ++i;
    u64 b = c;
    for (u64 k = 0; k + 1 < m - i; ++k) b = f.mul(b, b);
    x = f.mul(x, b);
    c = f.mul(b, b);
    t = f.mul(t, c);
    m = i;
  }
  root = x;
  return true;
}

// A ring homomorphism onto Z/p from the coefficients' ring: every symbol (constant, free
// fixed angle's half-tangent) and pi, which is transcendental, to a random residue; a
// rational number to its residue; sqrt(q) of a rational to a product of fixed roots of
// its prime factors (and of -1), chosen once each, so that sqrt(2) sqrt(3) and sqrt(6)
// agree. Anything else (a function of a number) has no image: eval() says false.
bool rational_residue(const Zp& f, const GiNaC::numeric& q, u64& out) {
  if (!q.is_rational()) return false;
  const GiNaC::numeric p(static_cast<long>(f.p));
  const auto n = static_cast<u64>(GiNaC::mod(q.numer(), p).to_long());
  const auto d = static_cast<u64>(GiNaC::mod(q.denom(), p).to_long());
  if (d == 0) return false;
  out = f.mul(n, f.inv(d));
  return true;
}

class Image {
 public:
  // `i`: the image of sqrt(-1), the same as that of exp(i pi/2) in the grid values.
  Image(const Zp& f, Random& rnd, u64 i) : f_(f), rnd_(rnd) { roots_[0] = i; }
  /// Whether a square root of a prime was given an image: then only roots of unity of order
  /// dividing 4 may join it (sqrt(q) lies in Q(exp(2 pi i / L)) for some L, and the two
  /// images would have to agree).
  bool radicals() const { return roots_.size() > 1; }

  bool rational(const GiNaC::numeric& q, u64& out) const { return rational_residue(f_, q, out); }

  bool eval(const ex& e, u64& out) {
    if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) return number(GiNaC::ex_to<GiNaC::numeric>(e), out);
    if (GiNaC::is_a<GiNaC::symbol>(e) || (GiNaC::is_a<GiNaC::constant>(e) && e.is_equal(GiNaC::Pi))) {
      auto it = symbols_.find(e);
      if (it == symbols_.end())
        it = symbols_.emplace(e, static_cast<u64>(rnd_.between(1, static_cast<std::int64_t>(f_.p) - 1))).first;
      out = it->second;
      return true;
    }
    if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
      const bool sum = GiNaC::is_exactly_a<GiNaC::add>(e);
      u64 acc = sum ? 0 : 1;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        u64 v;
        if (!eval(e.op(i), v)) return false;
        acc = sum ? f_.add(acc, v) : f_.mul(acc, v);
      }
      out = acc;
      return true;
    }
    if (GiNaC::is_exactly_a<GiNaC::power>(e) && GiNaC::is_exactly_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric x = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      if (!x.is_rational() || (x.denom() != 1 && x.denom() != 2)) return false;
      u64 b;
      if (x.denom() == 2) {
        if (!GiNaC::is_exactly_a<GiNaC::numeric>(e.op(0)) || !square_root(GiNaC::ex_to<GiNaC::numeric>(e.op(0)), b))
          return false;
      } else if (!eval(e.op(0), b)) {
        return false;
      }
      const GiNaC::numeric n = x.numer();
      const GiNaC::numeric m = GiNaC::mod(GiNaC::abs(n), GiNaC::numeric(static_cast<long>(f_.p - 1)));
      b = f_.pow(b, static_cast<u64>(m.to_long()));
      if (n.is_negative()) {
        if (b == 0) return false;
        b = f_.inv(b);
      }
      out = b;
      return true;
    }
    return false;
  }

 private:
  const Zp f_;
  Random& rnd_;
  std::map<ex, u64, GiNaC::ex_is_less> symbols_;
  std::map<u64, u64> roots_;  ///< prime (or 0 for -1) -> its root

  bool number(const GiNaC::numeric& q, u64& out) {
    if (q.is_rational()) return rational(q, out);
    if (!q.is_crational()) return false;
    u64 re, im, i;
    if (!rational(GiNaC::real(q), re) || !rational(GiNaC::imag(q), im) || !root_of(0, i)) return false;
    out = f_.add(re, f_.mul(im, i));
    return true;
  }

  bool root_of(u64 q, u64& out) {
    auto it = roots_.find(q);
    if (it == roots_.end()) {
      u64 r;
      if (!sqrt_mod(f_, q == 0 ? f_.p - 1 : q % f_.p, r)) return false;
      it = roots_.emplace(q, r).first;
    }
    out = it->second;
    return true;
  }

  // sqrt(n/d) = sqrt(n d)/d, n d = s^2 t with t square-free: s sqrt(t) / d.
  bool square_root(const GiNaC::numeric& q, u64& out) {
    if (!q.is_rational() || q.is_zero()) return false;
    const GiNaC::numeric nd = GiNaC::abs(q.numer() * q.denom());
    if (nd > GiNaC::numeric(1L << 40)) return false;
    u64 rest = static_cast<u64>(nd.to_long()), value = 1;
    for (u64 prime : prime_factors(rest)) {
      int e = 0;
      while (rest % prime == 0) rest /= prime, ++e;
      value = f_.mul(value, f_.pow(prime % f_.p, static_cast<u64>(e / 2)));
      if (e % 2) {
        u64 r;
        if (!root_of(prime, r)) return false;
        value = f_.mul(value, r);
      }
    }
    if (q.is_negative()) {
      u64 i;
      if (!root_of(0, i)) return false;
      value = f_.mul(value, i);
    }
    u64 d;
    if (!rational(q.denom(), d) || d == 0) return false;
    out = f_.mul(value, f_.inv(d));
    return true;
  }
};

// ---------------------------------------------------------------------------------------
// Grids and their values.

// One value of a program angle, exactly: a random residue of the half-angle tangent (a
// generic point, for the rank of a size), a rational half-angle tangent, or the root of
// unity exp(2 pi i m / M) (equally spaced values, whose cos and sin are algebraic).
struct GridValue {
  enum class Kind { residue, rational, root } kind = Kind::rational;
  double degrees = 0;
  bool approximated = false;  ///< rational: the nearest rational point to `degrees`
  u64 residue = 0;
  GiNaC::numeric u;
  long m = 0, M = 1;
};
using Grid = std::vector<std::vector<GridValue>>;  ///< per program angle

// cos(k t), sin(k t) for k = 0..K.
template <class T>
struct Table {
  std::vector<T> c, s;
  T at(int h) const { return h == 0 ? c[0] : (h > 0 ? c[h] : s[-h]); }
};

long gcd_long(long a, long b) { return b == 0 ? a : gcd_long(b, a % b); }
u64 lcm(u64 a, u64 b) { return a / static_cast<u64>(gcd_long(static_cast<long>(a), static_cast<long>(b))) * b; }

// The continued-fraction approximation of x to within tol.
GiNaC::numeric rationalize(double x, double tol) {
  long long h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  double v = x;
  for (int i = 0; i < 60; ++i) {
    const double a = std::floor(v);
    const long long ai = static_cast<long long>(a);
    const long long h2 = ai * h1 + h0, k2 = ai * k1 + k0;
    h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    if (std::fabs(static_cast<double>(h1) / static_cast<double>(k1) - x) < tol) break;
    const double frac = v - a;
    if (frac < 1e-18) break;
    v = 1.0 / frac;
    if (std::fabs(v) > 1e15) break;
  }
  return GiNaC::numeric(static_cast<long>(h1)) / GiNaC::numeric(static_cast<long>(k1));
}

// The exact value standing for `degrees`: a root of unity where degrees = 360 m / M with
// M <= 1440, else the rational point of the circle within 1e-12 rad (its degrees).
GridValue value_of_degrees(double degrees) {
  GridValue v;
  v.degrees = degrees;
  for (long M = 1; M <= 1440; ++M) {
    const double m = degrees * static_cast<double>(M) / 360.0;
    if (std::fabs(m - std::round(m)) < 1e-9) {
      v.kind = GridValue::Kind::root;
      v.M = M;
      v.m = ((static_cast<long>(std::llround(m)) % M) + M) % M;
      return v;
    }
  }
  v.kind = GridValue::Kind::rational;
  v.approximated = true;
  v.u = rationalize(std::tan(degrees * M_PI / 360.0), 1e-13);
  return v;
}

double degrees_of_tangent(double u, double lo) {
  double d = 2 * std::atan(u) * 180 / M_PI;
  while (d < lo - 1e-9) d += 360;
  while (d >= lo + 360 - 1e-9) d -= 360;
  return d;
}

// A prime p = 1 (mod L) below 2^32, the `skip`-th from the top.
u64 prime_one_mod(u64 L, int skip) {
  for (u64 t = (0xFFFFFFFFULL - 1) / L; t > 0; --t) {
    const u64 p = 1 + L * t;
    if (is_prime(p) && skip-- == 0) return p;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------
// Dense rank modulo p, one row at a time.

class ModularEchelon {
 public:
  ModularEchelon(const Zp& f, std::size_t cols) : f_(f), cols_(cols) {}
  std::size_t rank() const { return rows_.size(); }
  // Reduces v by the rows so far; keeps it when independent. Returns the work done.
  std::size_t insert(std::vector<u64> v) {
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const u64 a = v[pivots_[k]];
      if (a == 0) continue;
      const auto& r = rows_[k];
      for (std::size_t j = 0; j < cols_; ++j)
        if (r[j]) v[j] = f_.sub(v[j], f_.mul(a, r[j]));
    }
    const std::size_t work = rows_.size() * cols_ + cols_;
    for (std::size_t j = 0; j < cols_; ++j) {
      if (v[j] == 0) continue;
      const u64 inv = f_.inv(v[j]);
      for (auto& x : v) x = f_.mul(x, inv);
      rows_.push_back(std::move(v));
      pivots_.push_back(j);
      break;
    }
    return work;
  }

 private:
  Zp f_;
  std::size_t cols_;
  std::vector<std::vector<u64>> rows_;
  std::vector<std::size_t> pivots_;
};

// Eigenvalues of a symmetric matrix by cyclic Jacobi rotations (small matrices only).
std::vector<double> symmetric_eigenvalues(std::vector<std::vector<double>> a) {
  const std::size_t n = a.size();
  for (int sweep = 0; sweep < 60; ++sweep) {
    double off = 0, total = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) (i == j ? total : off) += a[i][j] * a[i][j];
    if (off <= 1e-30 * (total + off)) break;
    for (std::size_t p = 0; p + 1 < n; ++p)
      for (std::size_t q = p + 1; q < n; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (std::size_t k = 0; k < n; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < n; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i][i];
  std::sort(out.rbegin(), out.rend());
  return out;
}

std::size_t term_count(const ex& e) { return GiNaC::is_exactly_a<GiNaC::add>(e) ? e.nops() : 1; }

// The rank of a matrix of polynomials with rational coefficients, by fraction-free (Bareiss)
// elimination with the pivot of fewest terms anywhere: after k pivots an entry is a
// (k+1)-minor, and Sylvester's identity makes the division by the previous pivot exact.
// Nothing when the work (products of terms) exceeds `budget`.
std::optional<std::size_t> bareiss_rank(ExMatrix a, std::size_t ncols, double budget) {
  ex prev = 1;
  std::vector<bool> used(ncols, false);
  std::size_t r = 0;
  for (; r < a.size() && r < ncols; ++r) {
    std::size_t bi = a.size(), bc = ncols, best_size = 0;
    for (std::size_t i = r; i < a.size(); ++i)
      for (std::size_t c = 0; c < ncols; ++c) {
        if (used[c] || a[i][c].is_zero()) continue;
        const std::size_t s = term_count(a[i][c]);
        if (bi == a.size() || s < best_size) bi = i, bc = c, best_size = s;
      }
    if (bi == a.size()) break;
    std::swap(a[r], a[bi]);
    used[bc] = true;
    const ex pivot = a[r][bc];
    for (std::size_t i = r + 1; i < a.size(); ++i) {
      for (std::size_t j = 0; j < ncols; ++j) {
        if (used[j]) continue;
        budget -= static_cast<double>(term_count(pivot) * term_count(a[i][j]) +
                                      term_count(a[i][bc]) * term_count(a[r][j]));
        if (budget < 0) return std::nullopt;
        ex e = (pivot * a[i][j] - a[i][bc] * a[r][j]).expand();
        if (!e.is_zero() && !prev.is_equal(1)) {
          budget -= static_cast<double>(term_count(e) * term_count(prev));
          ex q;
          if (budget < 0 || !GiNaC::divide(e, prev, q)) return std::nullopt;
          e = q;
        }
        a[i][j] = e;
      }
      a[i][bc] = 0;
    }
    prev = pivot;
  }
  return r;
}

// ---------------------------------------------------------------------------------------
// The joint search.

// Parameters that share a channel: their columns share the grid matrix's rows.
struct Block {
  std::vector<std::size_t> channels;
  std::vector<std::size_t> params;                    ///< global indices, ascending
  std::vector<std::vector<std::size_t>> channel_rows;  ///< rows of C, per channel above
  std::size_t rank = 0;                               ///< rank of C on the block
};

// The coefficients of C (unscaled) modulo a prime p = 1 (mod L), at random residues of the
// constants, with an element g of order L (so that roots of unity of order dividing L
// have images).
struct Prepared {
  Zp f;
  u64 L = 4, g = 0, i = 0, half = 0, half_i = 0;  ///< g of order L, i = sqrt(-1), 1/2, 1/(2i)
  bool radicals = false;  ///< the coefficients hold square roots (see Image::radicals)
  std::vector<std::vector<std::pair<std::size_t, u64>>> rows;  ///< per row: (column in block, residue)
};

class Search {
 public:
  Search(const Problem& p, const CoefficientMatrix& c, const Identifiability& id, unsigned seed,
         GridConditions& out)
      : p_(p), c_(c), id_(id), out_(out), rnd_(0x5eed0000ULL + seed) {
    k_ = p.program.size();
    np_ = p.parameter_count();
    kmax_.assign(k_, 0);
    for (const auto& key : c.row_key)
      for (std::size_t j = 0; j < k_; ++j) kmax_[j] = std::max(kmax_[j], std::abs(key[j]));
    for (std::size_t j = 0; j < k_; ++j) out_.caps.push_back(2 * kmax_[j] + 1);
    make_blocks();
    numeric_coefficients();
  }

  /// Whether the coefficients have images modulo primes (not with a function of a number).
  bool available() { return k_ > 0 && prepared(4, 0) && prepared(4, 1); }

  void run() {
    if (!available()) {
      out_.search_note = "the coefficients have no image modulo a prime (a function of a number in them)";
      return;
    }
    std::vector<std::vector<int>> sizes{{}};
    double total = 1;
    for (int cap : out_.caps) total *= cap;
    if (total > 1e6) {
      out_.search_note = "more than a million grid sizes up to the counts that separate every harmonic";
      return;
    }
    for (std::size_t j = 0; j < k_; ++j) {
      std::vector<std::vector<int>> next;
      for (const auto& s : sizes)
        for (int n = 1; n <= out_.caps[j]; ++n) {
          next.push_back(s);
          next.back().push_back(n);
        }
      sizes = std::move(next);
    }
    std::stable_sort(sizes.begin(), sizes.end(), [](const auto& a, const auto& b) {
      return positions(a) != positions(b) ? positions(a) < positions(b) : a < b;
    });
    std::vector<std::vector<int>> sufficient;  // found sufficient (witnessed or not)
    bool stopped = false;
    for (const auto& n : sizes) {
      bool dominated = false;
      for (const auto& s : sufficient) dominated = dominated || covers(n, s);
      if (dominated) continue;
      if (work_ > kWorkLimit) {
        stopped = true;
        break;
      }
      GridShortfall sf = shortfall(n);
      if (sf.sizes.empty()) {  // sufficient
        sufficient.push_back(n);
        MinimalGrid mg;
        mg.sizes = n;
        mg.positions = positions(n);
        if (witness(n, mg)) out_.minimal.push_back(std::move(mg));
        continue;
      }
      status_[n] = sf;
    }
    out_.search_complete = !stopped;
    if (stopped)
      out_.search_note = "the search stopped at its work limit: sizes beyond were not decided";
    for (auto& mg : out_.minimal) {
      mg.proved_minimal = true;
      for (std::size_t j = 0; j < k_; ++j) {
        if (mg.sizes[j] <= 1) continue;
        std::vector<int> s = mg.sizes;
        --s[j];
        auto it = status_.find(s);
        GridShortfall sf = it != status_.end() ? it->second : shortfall(s);
        if (sf.sizes.empty()) sf.sizes = s;  // full at other random points: not proved short
        if (!sf.proved() && exact_proof(sf)) status_[s] = sf;
        mg.smaller.push_back(sf);
        mg.proved_minimal = mg.proved_minimal && sf.proved();
      }
    }
  }

  // n equally spaced values of angle jj (from the start of its range, else from half a
  // step) at which the exact rank is full with the other angles over their continuum.
  std::optional<std::vector<double>> spaced_per_angle(std::size_t jj, int n) {
    if (!available()) return std::nullopt;
    for (bool half : {false, true}) {
      Grid g(k_);
      g[jj] = spaced(jj, n, half);
      u64 L = 4;
      bool approximated = false;
      for (const GridValue& v : g[jj]) {
        if (v.kind == GridValue::Kind::root) L = lcm(L, static_cast<u64>(v.M));
        approximated = approximated || v.approximated;
      }
      const Prepared* pr = approximated || L > (1ULL << 24) ? nullptr : prepared(L, 0);
      if (!pr) continue;
      const auto ranks = modular_ranks(*pr, g, 1u << jj);
      bool full = ranks.has_value();
      for (std::size_t bi = 0; full && bi < blocks_.size(); ++bi) full = (*ranks)[bi] == blocks_[bi].rank;
      if (!full) continue;
      std::vector<double> out;
      for (const GridValue& v : g[jj]) out.push_back(v.degrees);
      std::sort(out.begin(), out.end());
      return out;
    }
    return std::nullopt;
  }

  // Whether angle jj with n values (the others over their continuum) is proved short.
  bool exact_per_angle(std::size_t jj, int n) {
    if (!available() || n < 1) return false;
    GridShortfall sf;
    sf.sizes = out_.caps;
    sf.sizes[jj] = n;
    return exact_short(sf, 1u << jj);
  }

  // The grid of the given counts: sufficient (with a witness) or its shortfall.
  void joint(const std::vector<int>& n) {
    for (const auto& mg : out_.minimal)
      if (mg.sizes == n) {
        out_.joint = true;
        out_.joint_witness = mg.witness;
        return;
      }
    if (!available()) return;
    auto it = status_.find(n);
    GridShortfall sf = it != status_.end() ? it->second : shortfall(n);
    if (!sf.sizes.empty()) {
      if (!sf.proved()) exact_proof(sf);
      out_.joint_shortfall = sf;
      return;
    }
    MinimalGrid mg;
    mg.sizes = n;
    if (witness(n, mg)) {
      out_.joint = true;
      out_.joint_witness = mg.witness;
    }
  }

 private:
  static constexpr double kWorkLimit = 2e8;  // modular multiply-adds of the whole search
  static constexpr std::size_t kFigurePositions = 64;  // random rank of a proved-short size
  static constexpr double kExactBudget = 2e5;  // products of terms in one exact elimination
  const Problem& p_;
  const CoefficientMatrix& c_;
  const Identifiability& id_;
  GridConditions& out_;
  Random rnd_;
  std::size_t k_ = 0, np_ = 0;
  std::vector<int> kmax_;
  std::vector<Block> blocks_;
  std::vector<std::size_t> column_;  ///< parameter -> column in its block
  std::map<std::pair<u64, int>, std::optional<Prepared>> prepared_;
  std::vector<std::vector<std::pair<std::size_t, double>>> numeric_;  ///< C at the constants' values
  bool numeric_ok_ = false;
  std::map<unsigned, std::vector<std::vector<std::size_t>>> group_ranks_;  ///< S -> per block
  std::map<std::vector<int>, GridShortfall> status_;
  double work_ = 0;

  unsigned all() const { return (1u << k_) - 1; }

  static std::size_t positions(const std::vector<int>& n) {
    std::size_t N = 1;
    for (int x : n) N *= static_cast<std::size_t>(x);
    return N;
  }
  static bool covers(const std::vector<int>& n, const std::vector<int>& s) {
    for (std::size_t j = 0; j < n.size(); ++j)
      if (n[j] < s[j]) return false;
    return true;
  }

  void make_blocks() {
    const std::size_t nch = p_.reg.channels.size();
    // Union-find over channels: two channels join when a parameter enters both.
    std::vector<std::size_t> parent(nch);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<std::size_t> channel_of(np_, nch);
    for (std::size_t row = 0; row < c_.field.size(); ++row)
      for (std::size_t q = 0; q < np_; ++q) {
        if (c_.field[row][q].is_zero()) continue;
        const std::size_t ch = c_.row_channel[row];
        if (channel_of[q] == nch)
          channel_of[q] = ch;
        else
          parent[find(ch)] = find(channel_of[q]);
      }
    std::map<std::size_t, std::size_t> block_of_root;
    column_.assign(np_, 0);
    for (std::size_t q = 0; q < np_; ++q) {
      if (channel_of[q] == nch) continue;
      const std::size_t root = find(channel_of[q]);
      auto it = block_of_root.find(root);
      if (it == block_of_root.end()) {
        it = block_of_root.emplace(root, blocks_.size()).first;
        blocks_.emplace_back();
      }
      Block& b = blocks_[it->second];
      column_[q] = b.params.size();
      b.params.push_back(q);
    }
    for (auto& b : blocks_) {
      const std::size_t root = find(channel_of[b.params[0]]);
      for (std::size_t ch = 0; ch < nch; ++ch)
        if (find(ch) == root) b.channels.push_back(ch);
      b.channel_rows.resize(b.channels.size());
      for (std::size_t row = 0; row < c_.field.size(); ++row) {
        auto it = std::find(b.channels.begin(), b.channels.end(), c_.row_channel[row]);
        if (it != b.channels.end()) b.channel_rows[static_cast<std::size_t>(it - b.channels.begin())].push_back(row);
      }
      // C's components lie inside blocks (a row of C belongs to one channel).
      for (std::size_t k = 0; k < id_.components.size(); ++k)
        if (std::binary_search(b.params.begin(), b.params.end(), id_.components[k].front()))
          b.rank += id_.component_rank[k];
    }
    blocks_.erase(std::remove_if(blocks_.begin(), blocks_.end(), [](const Block& b) { return b.rank == 0; }),
                  blocks_.end());
  }

  // C in doubles at the model's constants (random ones where a value is missing), for the
  // condition number of witnesses only.
  void numeric_coefficients() {
    GiNaC::exmap point;
    try {
      const auto values = p_.model->constant_values();
      for (const auto& cst : p_.model->constants) point[cst.symbol] = GiNaC::numeric(values.at(cst.name));
    } catch (const std::exception&) {
      for (const auto& cst : p_.model->constants) point[cst.symbol] = GiNaC::numeric(rnd_.uniform(0.5, 2.0));
    }
    for (const auto& [j, u] : p_.half_tangent) point[u] = GiNaC::numeric(rnd_.uniform(-2.0, 2.0));
    numeric_.assign(c_.field.size(), {});
    try {
      for (std::size_t row = 0; row < c_.field.size(); ++row)
        for (std::size_t q = 0; q < np_; ++q) {
          if (c_.field[row][q].is_zero()) continue;
          // Numerator and denominator apart: a substitution that meets a pole (a/(K - 2) at
          // K = 2) throws from inside GiNaC, which then leaks what it was building.
          const ex nd = (c_.field[row][q] / c_.row_scale[row]).numer_denom();
          const ex den = GiNaC::evalf(nd.op(1).subs(point));
          if (!GiNaC::is_a<GiNaC::numeric>(den) || den.is_zero()) return;
          const ex v = GiNaC::evalf(nd.op(0).subs(point)) / den;
          if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return;
          const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
          if (!std::isfinite(d)) return;
          numeric_[row].emplace_back(q, d);
        }
    } catch (const std::exception&) {
      return;
    }
    numeric_ok_ = true;
  }

  // The modular image for roots of unity of orders dividing L; `variant` picks independent
  // points (another prime, other residues).
  const Prepared* prepared(u64 L, int variant) {
    auto key = std::make_pair(L, variant);
    auto it = prepared_.find(key);
    if (it != prepared_.end()) return it->second ? &*it->second : nullptr;
    std::optional<Prepared> result;
    for (int attempt = 0; attempt < 8 && !result; ++attempt) {
      const u64 prime = prime_one_mod(L, variant * 8 + attempt);
      if (prime == 0) break;
      Prepared pr;
      pr.f = Zp{prime};
      pr.L = L;
      const std::vector<u64> factors = prime_factors(L);
      for (u64 a = 2; a < 1000 && pr.g == 0; ++a) {
        const u64 g = pr.f.pow(a, (prime - 1) / L);
        bool order = true;
        for (u64 q : factors) order = order && pr.f.pow(g, L / q) != 1;
        if (order) pr.g = g;
      }
      if (pr.g == 0) continue;
      pr.i = pr.f.pow(pr.g, L / 4);
      pr.half = pr.f.inv(2);
      pr.half_i = pr.f.inv(pr.f.mul(2, pr.i));
      Image image(pr.f, rnd_, pr.i);
      bool ok = true;
      pr.rows.resize(c_.field.size());
      for (std::size_t row = 0; row < c_.field.size() && ok; ++row) {
        u64 scale;
        ok = image.eval(c_.row_scale[row], scale) && scale != 0;
        if (!ok) break;
        const u64 inv = pr.f.inv(scale);
        for (std::size_t q = 0; q < np_ && ok; ++q) {
          if (c_.field[row][q].is_zero()) continue;
          u64 v;
          ok = image.eval(c_.field[row][q], v);
          if (ok && v) pr.rows[row].emplace_back(column_[q], pr.f.mul(v, inv));
        }
      }
      pr.radicals = image.radicals();
      if (ok) result = std::move(pr);
    }
    return (prepared_[key] = std::move(result)) ? &*prepared_[key] : nullptr;
  }

  // cos(k t), sin(k t) of one value modulo p.
  bool table(const Prepared& pr, const GridValue& v, int K, Table<u64>& t) const {
    const Zp& f = pr.f;
    u64 c1, s1;
    if (v.kind == GridValue::Kind::root) {
      if (pr.L % static_cast<u64>(v.M) != 0 || (pr.radicals && 4 % v.M != 0)) return false;
      const u64 z = f.pow(pr.g, (pr.L / static_cast<u64>(v.M)) * static_cast<u64>(v.m) % pr.L), zi = f.inv(z);
      c1 = f.mul(f.add(z, zi), pr.half);
      s1 = f.mul(f.sub(z, zi), pr.half_i);
    } else {
      u64 u = v.residue;
      if (v.kind == GridValue::Kind::rational && !rational_residue(f, v.u, u)) return false;
      const u64 d = f.add(1, f.mul(u, u));
      if (d == 0) return false;
      const u64 di = f.inv(d);
      c1 = f.mul(f.sub(1, f.mul(u, u)), di);
      s1 = f.mul(f.mul(2, u), di);
    }
    t.c.assign(1, 1);
    t.s.assign(1, 0);
    for (int k = 1; k <= K; ++k) {
      const u64 c = t.c.back(), s = t.s.back();
      t.c.push_back(f.sub(f.mul(c, c1), f.mul(s, s1)));
      t.s.push_back(f.add(f.mul(s, c1), f.mul(c, s1)));
    }
    return true;
  }

  // The rows of block b per channel, grouped by their harmonics of the angles outside S
  // (which stay over their continuum): one group per channel when S holds every angle.
  std::vector<std::vector<std::vector<std::size_t>>> row_groups(const Block& b, unsigned S) const {
    std::vector<std::vector<std::vector<std::size_t>>> out;
    for (const auto& rows : b.channel_rows) {
      std::map<HarmonicKey, std::vector<std::size_t>, HarmonicKeyLess> groups;
      for (std::size_t row : rows) {
        HarmonicKey key = c_.row_key[row];
        for (std::size_t j = 0; j < k_; ++j)
          if (S >> j & 1) key[j] = 0;
        groups[key].push_back(row);
      }
      out.emplace_back();
      for (auto& [key, g] : groups) out.back().push_back(std::move(g));
    }
    return out;
  }

  // Calls line(v) for every row of block b's grid matrix: per combination of the values of
  // the angles in S (tabs[j], empty for the others), channel, and harmonics of the others.
  template <class T, class Add, class Mul, class Line>
  void grid_rows(const Block& b, unsigned S, const std::vector<std::vector<std::pair<std::size_t, T>>>& coef,
                 const std::vector<std::vector<Table<T>>>& tabs, T zero, T one, Add add, Mul mul,
                 Line line) const {
    const auto groups = row_groups(b, S);
    std::vector<std::size_t> idx(k_, 0);
    for (bool more = true; more;) {
      for (const auto& channel : groups)
        for (const auto& rows : channel) {
          std::vector<T> v(b.params.size(), zero);
          for (std::size_t row : rows) {
            T w = one;
            for (std::size_t j = 0; j < k_; ++j)
              if (S >> j & 1) w = mul(w, tabs[j][idx[j]].at(c_.row_key[row][j]));
            for (const auto& [col, x] : coef[row]) v[col] = add(v[col], mul(x, w));
          }
          if (!line(v)) return;
        }
      std::size_t j = 0;
      while (j < k_ && (!(S >> j & 1) || ++idx[j] == tabs[j].size())) idx[j++] = 0;
      more = j < k_;
    }
  }

  // The rank of each block at the grid modulo p (empty when a value has no image), with
  // only the angles in S at values (g[j] empty for the others, over their continuum).
  std::optional<std::vector<std::size_t>> modular_ranks(const Prepared& pr, const Grid& g, unsigned S) {
    std::vector<std::vector<Table<u64>>> tabs(k_);
    for (std::size_t j = 0; j < k_; ++j)
      for (const GridValue& v : g[j]) {
        tabs[j].emplace_back();
        if (!table(pr, v, kmax_[j], tabs[j].back())) return std::nullopt;
      }
    const Zp& f = pr.f;
    std::vector<std::size_t> ranks;
    for (const Block& b : blocks_) {
      ModularEchelon e(f, b.params.size());
      grid_rows<u64>(b, S, pr.rows, tabs, 0, 1, [&f](u64 x, u64 y) { return f.add(x, y); },
                     [&f](u64 x, u64 y) { return f.mul(x, y); }, [&](std::vector<u64>& v) {
                       work_ += static_cast<double>(e.insert(std::move(v)));
                       return e.rank() < b.rank;
                     });
      ranks.push_back(e.rank());
    }
    return ranks;
  }

  // sigma_max / sigma_min of the grid matrix with unit columns on the identifiable
  // coordinates, in doubles: a tiny Jacobi eigensolver on each block's Gram matrix (the
  // layer has no Eigen); 0 when not measured.
  double condition(const Grid& g) const {
    if (!numeric_ok_) return 0;
    std::vector<std::vector<Table<double>>> tabs(k_);
    for (std::size_t j = 0; j < k_; ++j)
      for (const GridValue& v : g[j]) {
        Table<double> t;
        const double a = v.degrees * M_PI / 180;
        for (int h = 0; h <= kmax_[j]; ++h) {
          t.c.push_back(std::cos(h * a));
          t.s.push_back(std::sin(h * a));
        }
        tabs[j].push_back(t);
      }
    double top = 0, bottom = std::numeric_limits<double>::infinity();
    for (const Block& b : blocks_) {
      const std::size_t n = b.params.size();
      if (n > 120) return 0;
      std::vector<std::vector<std::pair<std::size_t, double>>> coef(numeric_.size());
      for (std::size_t row = 0; row < numeric_.size(); ++row)
        for (const auto& [q, x] : numeric_[row]) coef[row].emplace_back(column_[q], x);
      std::vector<std::vector<double>> gram(n, std::vector<double>(n, 0.0));
      grid_rows<double>(b, all(), coef, tabs, 0.0, 1.0, std::plus<double>(), std::multiplies<double>(),
                        [&](std::vector<double>& v) {
                          for (std::size_t i = 0; i < n; ++i)
                            if (v[i] != 0)
                              for (std::size_t j = 0; j < n; ++j) gram[i][j] += v[i] * v[j];
                          return true;
                        });
      std::vector<double> scale(n);
      for (std::size_t i = 0; i < n; ++i) scale[i] = gram[i][i] > 0 ? 1 / std::sqrt(gram[i][i]) : 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) gram[i][j] *= scale[i] * scale[j];
      const std::vector<double> ev = symmetric_eigenvalues(gram);
      top = std::max(top, ev.front());
      bottom = std::min(bottom, ev[b.rank - 1]);
    }
    if (!(bottom > 0)) return std::numeric_limits<double>::infinity();
    return std::sqrt(top / bottom);
  }

  // The upper bounds of rank C_g over the groups g = (channel, harmonics of the angles not
  // in S) of each block: exact where the modular rank reaches the trivial bound or the
  // group is small, else that bound.
  const std::vector<std::vector<std::size_t>>& groups_of(unsigned S) {
    auto it = group_ranks_.find(S);
    if (it != group_ranks_.end()) return it->second;
    const Prepared& pr = *prepared(4, 0);
    std::vector<std::vector<std::size_t>> per_block;
    for (const Block& b : blocks_) {
      std::map<std::pair<std::size_t, HarmonicKey>, std::vector<std::size_t>> groups;
      for (const auto& rows : b.channel_rows)
        for (std::size_t row : rows) {
          HarmonicKey key = c_.row_key[row];
          for (std::size_t j = 0; j < k_; ++j)
            if (S >> j & 1) key[j] = 0;
          groups[{c_.row_channel[row], key}].push_back(row);
        }
      std::vector<std::size_t> ranks;
      for (const auto& [g, rows] : groups) {
        std::set<std::size_t> cols;
        for (std::size_t row : rows)
          for (const auto& [col, x] : pr.rows[row]) cols.insert(col);
        for (std::size_t row : rows)
          for (std::size_t q = 0; q < np_; ++q)
            if (!c_.field[row][q].is_zero()) cols.insert(column_[q]);
        const std::size_t trivial = std::min(rows.size(), cols.size());
        if (trivial == 0) continue;
        ModularEchelon e(pr.f, b.params.size());
        for (std::size_t row : rows) {
          std::vector<u64> v(b.params.size(), 0);
          for (const auto& [col, x] : pr.rows[row]) v[col] = x;
          e.insert(std::move(v));
        }
        std::size_t rank = trivial;
        if (e.rank() < trivial && rows.size() * cols.size() <= 400) {
          ExMatrix m;
          for (std::size_t row : rows) {
            std::vector<ex> v;
            for (std::size_t q : b.params) v.push_back(c_.field[row][q]);
            m.push_back(v);
          }
          rank = exact_rank(m, b.params.size());
        }
        ranks.push_back(rank);
      }
      per_block.push_back(ranks);
    }
    return group_ranks_[S] = per_block;
  }

  // Why size n is short, with the best proof found; an empty `sizes` when it is
  // sufficient at a random point.
  GridShortfall shortfall(const std::vector<int>& n) {
    GridShortfall sf;
    sf.sizes = n;
    // Counting with every angle counted first (positions x channels), then the per-angle
    // bounds, then the other sets of angles.
    std::vector<unsigned> sets;
    const unsigned every = all();
    sets.push_back(every);
    if (k_ <= 6) {
      for (unsigned S = every - 1; S > 0; --S) sets.push_back(S);
    } else {
      for (std::size_t j = 0; j < k_; ++j) sets.push_back(1u << j);
    }
    auto counting = [&](unsigned S) {
      std::size_t N = 1;
      for (std::size_t j = 0; j < k_; ++j)
        if (S >> j & 1) N *= static_cast<std::size_t>(n[j]);
      const auto& per_block = groups_of(S);
      for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
        std::size_t bound = 0;
        for (std::size_t r : per_block[bi]) bound += std::min(N, r);
        if (bound >= blocks_[bi].rank) continue;
        sf.proof = GridShortfall::Proof::counting;
        sf.needed = blocks_[bi].rank;
        sf.at_most = bound;
        sf.channels = blocks_[bi].channels;
        sf.counted.clear();
        for (std::size_t j = 0; j < k_; ++j)
          if (S >> j & 1) sf.counted.push_back(j);
        sf.combinations = N;
        sf.groups = per_block[bi].size();
        return true;
      }
      return false;
    };
    bool proved = counting(every);
    for (std::size_t j = 0; j < k_ && !proved && j < out_.per_angle.size(); ++j)
      if (n[j] < out_.per_angle[j].lower_bound) {
        sf.proof = GridShortfall::Proof::per_angle;
        sf.angle = j;
        sf.lower_bound = out_.per_angle[j].lower_bound;
        proved = true;
      }
    for (std::size_t i = 1; i < sets.size() && !proved; ++i) proved = counting(sets[i]);
    // A size proved short gets the rank of one random grid as a figure, where it has few
    // positions: one of many would cost the most for nothing (1 x 2001 values of an angle
    // of harmonic 1000).
    ++out_.sizes_tested;
    if (proved && positions(n) > kFigurePositions) return sf;
    // The rank at two independent random points: a lower bound on the best grid of the size.
    std::size_t best = 0;
    bool full = false;
    for (int variant = 0; variant < 2 && !full; ++variant) {
      const Prepared* pr = prepared(4, variant);
      Grid g(k_);
      for (std::size_t j = 0; j < k_; ++j)
        for (int i = 0; i < n[j]; ++i) {
          GridValue v;
          v.kind = GridValue::Kind::residue;
          v.residue = static_cast<u64>(rnd_.between(1, static_cast<std::int64_t>(pr->f.p) - 1));
          g[j].push_back(v);
        }
      const auto ranks = modular_ranks(*pr, g, all());
      if (!ranks) continue;
      std::size_t total = 0;
      full = true;
      for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
        total += (*ranks)[bi];
        full = full && (*ranks)[bi] == blocks_[bi].rank;
      }
      best = std::max(best, total);
      if (proved) break;  // one point for the figure
    }
    if (full && !proved) return GridShortfall{};
    sf.rank_seen = best;
    return sf;
  }

  // Proves size n short by an exact rank with indeterminate values where affordable: the
  // grid itself first, then with the values of fewer angles (the others over their
  // continuum), fewest indeterminates first.
  bool exact_proof(GridShortfall& sf) {
    std::vector<unsigned> sets;
    for (unsigned S = 1; S <= all(); ++S) sets.push_back(S);
    auto variables = [&](unsigned S) {
      int v = 0;
      for (std::size_t j = 0; j < k_; ++j)
        if (S >> j & 1) v += sf.sizes[j];
      return v;
    };
    std::stable_sort(sets.begin(), sets.end(), [&](unsigned a, unsigned b) {
      if ((a == all()) != (b == all())) return a == all();
      return variables(a) < variables(b);
    });
    for (unsigned S : sets)
      if (exact_short(sf, S)) return true;
    return false;
  }


  // The exact rank with the values of the angles in S as indeterminates (their half-angle
  // tangents, and the constants), the others over their continuum, on each block short at
  // a random point: the largest rank of any grid of these counts. Rows are cleared of
  // denominators (non-zero factors), so the entries are polynomials. Only small problems
  // without radicals.
  bool exact_short(GridShortfall& sf, unsigned S) {
    const std::vector<int>& n = sf.sizes;
    const Prepared* pr = prepared(4, 1);
    if (!pr) return false;
    Grid g(k_);
    for (std::size_t j = 0; j < k_; ++j)
      for (int i = 0; (S >> j & 1) && i < n[j]; ++i) {
        GridValue v;
        v.kind = GridValue::Kind::residue;
        v.residue = static_cast<u64>(rnd_.between(1, static_cast<std::int64_t>(pr->f.p) - 1));
        g[j].push_back(v);
      }
    const auto ranks = modular_ranks(*pr, g, S);
    if (!ranks) return false;
    std::size_t combinations = 1;
    for (std::size_t j = 0; j < k_; ++j)
      if (S >> j & 1) combinations *= static_cast<std::size_t>(n[j]);
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
      const Block& b = blocks_[bi];
      if ((*ranks)[bi] >= b.rank) continue;
      const auto groups = row_groups(b, S);
      std::size_t per_combination = 0;
      for (const auto& channel : groups) per_combination += channel.size();
      const std::size_t rows = combinations * per_combination;
      if (rows * b.params.size() > 400) continue;
      // phi_h(t) (1 + u^2)^K as a polynomial in u = tan(t/2), per angle and harmonic.
      std::vector<std::vector<GiNaC::realsymbol>> u(k_);
      std::vector<std::map<int, ex>> poly(k_);
      std::vector<int> K(k_, 0);  // the block's own highest harmonics: the lowest degrees
      const GiNaC::realsymbol x("x");
      for (std::size_t j = 0; j < k_; ++j) {
        if (!(S >> j & 1)) continue;
        for (const auto& rows_of : b.channel_rows)
          for (std::size_t row : rows_of) K[j] = std::max(K[j], std::abs(c_.row_key[row][j]));
        for (int i = 0; i < n[j]; ++i) u[j].emplace_back("v" + std::to_string(j) + "_" + std::to_string(i));
        for (int h = -K[j]; h <= K[j]; ++h)
          poly[j][h] = GiNaC::normal(half_tangent_basis(h, x) * GiNaC::pow(1 + x * x, K[j])).expand();
      }
      // The rows of C over a common denominator of the block's row scales (powers of
      // 1 + u^2 of the free fixed angles): polynomial coefficients, or no exact proof here.
      ex common = 1;
      for (const auto& rows_of : b.channel_rows)
        for (std::size_t row : rows_of) common = GiNaC::lcm(common, c_.row_scale[row]);
      std::vector<std::vector<std::pair<std::size_t, ex>>> coef(c_.field.size());
      bool polynomial = true;
      for (const auto& rows_of : b.channel_rows)
        for (std::size_t row : rows_of) {
          const ex f = GiNaC::normal(common / c_.row_scale[row]);
          for (std::size_t q = 0; q < np_ && polynomial; ++q) {
            if (c_.field[row][q].is_zero()) continue;
            const ex e = (c_.field[row][q] * f).expand();
            polynomial = e.info(GiNaC::info_flags::rational_polynomial);  // no radicals, no 1/K
            coef[row].emplace_back(column_[q], e);
          }
        }
      if (!polynomial) continue;
      // Affordable when a dense minor of full size has few monomials: a value of angle j
      // enters combinations / n_j of the combinations with degree 2 K_j, a constant each
      // row with the degree it has in C.
      double monomials = 1;
      for (std::size_t j = 0; j < k_; ++j)
        if (S >> j & 1)
          monomials *= std::pow(static_cast<double>(std::min(rows / static_cast<std::size_t>(n[j]), b.rank) *
                                                        2 * static_cast<std::size_t>(K[j]) + 1),
                                n[j]);
      for (const ex& sym : p_.field_symbols()) {
        int degree = 0;
        for (const auto& entries : coef)
          for (const auto& [col, e] : entries) degree = std::max(degree, e.degree(sym));
        monomials *= static_cast<double>(std::min(rows, b.rank) * static_cast<std::size_t>(degree) + 1);
      }
      if (monomials > 4000) continue;
      std::vector<std::vector<Table<ex>>> tabs(k_);
      for (std::size_t j = 0; j < k_; ++j)
        for (int i = 0; (S >> j & 1) && i < n[j]; ++i) {
          Table<ex> t;
          for (int h = 0; h <= K[j]; ++h) {
            t.c.push_back(poly[j][h].subs(x == u[j][static_cast<std::size_t>(i)]));
            t.s.push_back(poly[j][-h].subs(x == u[j][static_cast<std::size_t>(i)]));
          }
          tabs[j].push_back(t);
        }
      ExMatrix m;
      grid_rows<ex>(b, S, coef, tabs, ex(0), ex(1), [](const ex& a, const ex& c) { return a + c; },
                    [](const ex& a, const ex& c) { return a * c; }, [&](std::vector<ex>& v) {
                      for (auto& e : v) e = e.expand();
                      m.push_back(v);
                      return true;
                    });
      const auto rank = bareiss_rank(m, b.params.size(), kExactBudget);
      if (!rank || *rank >= b.rank) continue;
      sf.proof = GridShortfall::Proof::exact;
      sf.needed = b.rank;
      sf.at_most = *rank;
      sf.channels = b.channels;
      sf.counted.clear();
      for (std::size_t j = 0; j < k_; ++j)
        if (S >> j & 1) sf.counted.push_back(j);
      return true;
    }
    return false;
  }

  // Candidate values of program angle j: n equally spaced over the stand's range (from its
  // start or from half a step), or n random rational points of it.
  std::vector<GridValue> spaced(std::size_t j, int n, bool half) const {
    const Angle& a = p_.model->angles[p_.program[j]];
    const double span = a.max_deg - a.min_deg;
    std::vector<GridValue> out;
    for (int i = 0; i < n; ++i) {
      double d;
      if (span >= 360 - 1e-9)
        d = a.min_deg + 360.0 * (i + (half ? 0.5 : 0.0)) / n;
      else if (half || n == 1)
        d = a.min_deg + span * (i + 0.5) / n;
      else
        d = a.min_deg + span * i / (n - 1);
      out.push_back(value_of_degrees(d));
    }
    return out;
  }

  std::vector<GridValue> random_values(std::size_t j, int n) {
    const Angle& a = p_.model->angles[p_.program[j]];
    const double span = std::min(360.0, a.max_deg - a.min_deg);
    std::vector<GridValue> out;
    for (int tries = 0; static_cast<int>(out.size()) < n && tries < 1000; ++tries) {
      const double d = a.min_deg + rnd_.uniform(0.0, span);
      const double t = std::clamp(std::tan(d * M_PI / 360.0), -1e4, 1e4);
      const long den = static_cast<long>(rnd_.between(1, 89));
      GridValue v;
      v.u = GiNaC::numeric(static_cast<long>(std::llround(t * static_cast<double>(den))), den);
      v.degrees = degrees_of_tangent(v.u.to_double(), a.min_deg);
      if (v.degrees > a.max_deg + 1e-9) continue;
      bool fresh = true;
      for (const GridValue& w : out) fresh = fresh && w.u != v.u;
      if (fresh) out.push_back(v);
    }
    return out;
  }

  bool full_rank(const Grid& g) {
    u64 L = 4;
    for (const auto& vs : g)
      for (const GridValue& v : vs)
        if (v.kind == GridValue::Kind::root) L = lcm(L, static_cast<u64>(v.M));
    if (L > (1ULL << 24)) return false;
    const Prepared* pr = prepared(L, 0);
    if (!pr) return false;
    const auto ranks = modular_ranks(*pr, g, all());
    if (!ranks) return false;
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
      if ((*ranks)[bi] != blocks_[bi].rank) return false;
    return true;
  }

  // The rational point of program angle j's circle nearest `degrees` with a small denominator
  // (within about 0.01 deg), inside the stand's range; empty outside it.
  std::optional<GridValue> nearby_value(std::size_t j, double degrees) const {
    const Angle& a = p_.model->angles[p_.program[j]];
    const double span = std::min(360.0, a.max_deg - a.min_deg);
    double d = a.min_deg + std::fmod(std::fmod(degrees - a.min_deg, 360.0) + 360.0, 360.0);
    if (d > a.min_deg + span + 1e-9) return std::nullopt;
    const double t = std::tan(d * M_PI / 360.0);
    if (!(std::fabs(t) < 1e4)) return std::nullopt;
    GridValue v;
    v.u = rationalize(t, 1e-4 * (1 + t * t));
    v.degrees = degrees_of_tangent(v.u.to_double(), a.min_deg);
    if (v.degrees > a.max_deg + 1e-9) return std::nullopt;
    return v;
  }

  // A local search from a grid of full exact rank towards a better-conditioned one: every
  // value that is not an exact equally spaced one moves by +-30, 10, 3, 1 and 0.3 deg while
  // the condition number falls; a move is kept only if the grid keeps its full exact rank.
  // Random starting values end near a local optimum of the conditioning, which is what a
  // witness should show (values a program could use), not the first grid that has the rank.
  void polish(std::pair<Grid, double>& best) {
    if (!(best.second > 0) || !std::isfinite(best.second)) return;
    int evaluations = 0;
    for (double step : {30.0, 10.0, 3.0, 1.0, 0.3}) {
      for (bool improved = true; improved && evaluations < 3000;) {
        improved = false;
        for (std::size_t j = 0; j < best.first.size(); ++j)
          for (std::size_t i = 0; i < best.first[j].size(); ++i) {
            if (best.first[j][i].kind == GridValue::Kind::root) continue;
            for (double dir : {1.0, -1.0}) {
              const auto v = nearby_value(j, best.first[j][i].degrees + dir * step);
              if (!v) continue;
              bool fresh = true;
              for (const GridValue& w : best.first[j]) fresh = fresh && std::fabs(w.degrees - v->degrees) > 1e-6;
              if (!fresh) continue;
              Grid g = best.first;
              g[j][i] = *v;
              ++evaluations;
              const double cond = condition(g);
              if (!(cond > 0 && cond < best.second * (1 - 1e-6))) continue;
              if (!full_rank(g)) continue;
              best = {g, cond};
              improved = true;
              break;
            }
          }
      }
    }
  }

  // The witness of a sufficient size: the best-conditioned equally spaced grid of full
  // exact rank, else the best-conditioned of a few random rational grids with as many angles
  // as keep the rank moved to equally spaced values.
  bool witness(const std::vector<int>& n, MinimalGrid& mg) {
    std::vector<Grid> spaced_grids;
    const std::size_t combos = k_ <= 4 ? (1u << k_) : 2;
    for (std::size_t mask = 0; mask < combos; ++mask) {
      Grid g(k_);
      for (std::size_t j = 0; j < k_; ++j) {
        const bool half = k_ <= 4 ? (mask >> j & 1) : mask == 1;
        g[j] = spaced(j, n[j], half);
      }
      spaced_grids.push_back(g);
    }
    // The best-conditioned grid of full exact rank among `grids`, with its condition number.
    auto pick = [&](const std::vector<Grid>& grids) -> std::optional<std::pair<Grid, double>> {
      std::optional<std::pair<Grid, double>> best;
      for (const Grid& g : grids) {
        bool approximated = false;
        for (const auto& vs : g)
          for (const GridValue& v : vs) approximated = approximated || v.approximated;
        if (!full_rank(g)) continue;
        const double cond = condition(g);
        // A grid approximated by rational points must not be singular in doubles: its exact
        // rank is that of the approximation.
        if (approximated && !(cond > 0 && cond < 1e8)) continue;
        if (!best || (cond > 0 && (best->second == 0 || cond < best->second * (1 - 1e-9)))) best.emplace(g, cond);
      }
      return best;
    };
    auto found = pick(spaced_grids);
    mg.equally_spaced = found.has_value();
    for (int round = 0; round < 3 && !found; ++round) {
      std::vector<Grid> random_grids;
      for (int i = 0; i < 6; ++i) {
        Grid g(k_);
        bool ok = true;
        for (std::size_t j = 0; j < k_; ++j) {
          g[j] = random_values(j, n[j]);
          ok = ok && static_cast<int>(g[j].size()) == n[j];
        }
        if (ok) random_grids.push_back(g);
      }
      found = pick(random_grids);
      // Then equally spaced values of each angle where the rank stays full and the
      // conditioning does not get much worse: the well-spread grid nearest to equal spacing.
      for (std::size_t j = 0; found && j < k_; ++j)
        for (bool half : {false, true}) {
          Grid g = found->first;
          g[j] = spaced(j, n[j], half);
          if (auto better = pick({g}); better && (found->second == 0 || better->second <= 1.5 * found->second)) {
            found = better;
            break;
          }
        }
    }
    if (!found) return false;
    if (!mg.equally_spaced) polish(*found);
    mg.witness.clear();
    for (const auto& vs : found->first) {
      std::vector<double> d;
      for (const GridValue& v : vs) d.push_back(v.degrees);
      std::sort(d.begin(), d.end());
      mg.witness.push_back(d);
    }
    mg.condition = found->second;
    return true;
  }
};

}  // namespace

namespace {

// Where the grid of the per-angle minima has full rank, its values of an angle witness that
// angle's minimum too: with the other angles over their continuum instead of on the grid,
// the rows only grow. Those values were chosen for the grid's conditioning (Search::polish)
// and are the ones the grid is shown with, so the per-angle witness takes them in place of
// its random ones; equally spaced values (`spaced`) stay.
void adopt_joint_witness(GridConditions& out, const std::vector<bool>& spaced) {
  if (!out.joint || out.joint_witness.size() != out.per_angle.size()) return;
  for (std::size_t jj = 0; jj < out.per_angle.size(); ++jj) {
    MinimumValues& mv = out.per_angle[jj];
    const std::vector<double>& grid = out.joint_witness[jj];
    if (!spaced[jj] && !mv.witness_degrees.empty() && grid.size() == static_cast<std::size_t>(mv.minimum))
      mv.witness_degrees = grid;
  }
}

GridConditions continuous_grid_conditions(const Problem& p, const CoefficientMatrix& c,
                                          const Identifiability& id, unsigned seed) {
  GridConditions out;
  const std::size_t np = p.parameter_count();
  const std::size_t r = id.rank;
  RandomRationals rnd(seed);
  std::vector<int> kmax;
  for (std::size_t j : p.program) kmax.push_back(max_harmonic(p.reg, j));

  // Exact rank of each component (from the identifiability), for rank C_{not o} = sum
  // over components.
  std::vector<std::size_t> comp_of(np, id.components.size());
  const std::vector<std::size_t>& comp_rank = id.component_rank;
  for (std::size_t k = 0; k < id.components.size(); ++k)
    for (std::size_t q : id.components[k]) comp_of[q] = k;
  Search search(p, c, id, seed, out);
  std::vector<bool> spaced(p.program.size(), false);  // the witness is equally spaced

  for (std::size_t jj = 0; jj < p.program.size(); ++jj) {
    MinimumValues mv;
    mv.angle = p.program[jj];
    // Groups o = (channel, other harmonics) -> rows.
    std::map<std::pair<std::size_t, HarmonicKey>, std::vector<std::size_t>> groups;
    for (std::size_t row = 0; row < c.field.size(); ++row)
      groups[{c.row_channel[row], without(c.row_key[row], jj)}].push_back(row);

    mv.lower_bound = 1;
    for (const auto& [o, rows] : groups) {
      std::set<std::size_t> touched;
      for (std::size_t row : rows)
        for (std::size_t q = 0; q < np; ++q)
          if (!c.field[row][q].is_zero()) touched.insert(comp_of[q]);
      std::size_t dim = 0;
      std::vector<std::size_t> support;
      std::set<std::size_t> in_o(rows.begin(), rows.end());
      for (std::size_t k : touched) {
        ExMatrix rest;
        for (std::size_t row = 0; row < c.field.size(); ++row) {
          if (in_o.count(row)) continue;
          std::vector<ex> v;
          bool nz = false;
          for (std::size_t q : id.components[k]) {
            v.push_back(c.field[row][q]);
            if (!c.field[row][q].is_zero()) nz = true;
          }
          if (nz) rest.push_back(v);
        }
        // The rows outside o have rank at most the component's: reaching it at a point
        // proves no direction is lost, without the exact elimination.
        if (rank_lower_bound(rest, id.components[k].size()) >= comp_rank[k]) continue;
        const Echelon e = echelon(rest, id.components[k].size());
        dim += comp_rank[k] - e.rank;
        if (comp_rank[k] == e.rank) continue;
        for (const auto& v : null_space(e, id.components[k].size()))
          for (std::size_t i = 0; i < v.size(); ++i)
            if (!v[i].is_zero()) support.push_back(id.components[k][i]);
      }
      if (static_cast<int>(dim) > mv.lower_bound ||
          (static_cast<int>(dim) == mv.lower_bound && mv.witness_parameters.empty())) {
        mv.lower_bound = static_cast<int>(dim);
        // Name the parameters that the group's own terms carry.
        std::vector<std::size_t> seen;
        for (std::size_t q : support)
          for (std::size_t row : rows)
            if (!c.field[row][q].is_zero()) seen.push_back(q);
        support = seen;
        std::sort(support.begin(), support.end());
        support.erase(std::unique(support.begin(), support.end()), support.end());
        mv.witness_channel = o.first;
        mv.witness_other = o.second;
        mv.witness_parameters = support;
        std::set<int> hs;
        for (std::size_t row : rows)
          for (std::size_t q : support)
            if (!c.field[row][q].is_zero()) hs.insert(c.row_key[row][jj]);
        mv.witness_harmonics.assign(hs.begin(), hs.end());
        std::sort(mv.witness_harmonics.begin(), mv.witness_harmonics.end(),
                  [](int a, int b) { return harmonic_rank(a) < harmonic_rank(b); });
      }
    }

    // Witness: n values of t_j, the other angles over their continuum.
    const int upper = 2 * kmax[jj] + 1;
    mv.minimum = upper;
    bool found = false;
    for (int n = std::max(1, mv.lower_bound); n <= upper && !found; ++n) {
      for (int attempt = 0; attempt < 3 && !found; ++attempt) {
        const ExMatrix u = at_random_point(p, c, rnd);
        const std::vector<GiNaC::numeric> ts = rnd.distinct(n);
        std::vector<AngleValue> vals;
        for (const auto& t : ts) vals.push_back(angle_value_half_tangent(t, kmax[jj]));
        ExMatrix m;
        for (const auto& [o, rows] : groups)
          for (const AngleValue& v : vals) {
            std::vector<ex> line(np, 0);
            for (std::size_t row : rows)
              for (std::size_t q = 0; q < np; ++q)
                if (!u[row][q].is_zero()) line[q] += u[row][q] * phi(c.row_key[row][jj], v);
            m.push_back(line);
          }
        // The rows are combinations of those of C at a point: rank at most r.
        if (rank_at_most(m, np, r) == r) {
          found = true;
          mv.minimum = n;
          for (const AngleValue& v : vals) mv.witness_degrees.push_back(v.degrees);
          std::sort(mv.witness_degrees.begin(), mv.witness_degrees.end());
        }
      }
    }
    // Equally spaced values rather than random ones where they have full rank too.
    if (found)
      if (auto values = search.spaced_per_angle(jj, mv.minimum)) {
        mv.witness_degrees = *values;
        spaced[jj] = true;
      }
    // One value fewer than found, as indeterminates with the other angles over their
    // continuum: where its exact rank is short, the minimum is proved.
    if (found && mv.minimum > mv.lower_bound && search.exact_per_angle(jj, mv.minimum - 1)) {
      mv.lower_bound = mv.minimum;
      mv.exact_bound = true;
    }
    mv.certified = found && mv.minimum == mv.lower_bound;
    out.per_angle.push_back(mv);
  }
  if (p.program.empty()) return out;

  // The Pareto set of grid sizes, then the grid of all per-angle minima.
  search.run();
  std::vector<int> minima;
  for (const auto& mv : out.per_angle) minima.push_back(mv.minimum);
  if (search.available()) {
    search.joint(minima);
    adopt_joint_witness(out, spaced);
    return out;
  }
  // Without modular images, the joint grid by exact elimination at random rational points.
  for (int attempt = 0; attempt < 3 && !out.joint; ++attempt) {
    const ExMatrix u = at_random_point(p, c, rnd);
    std::vector<std::vector<AngleValue>> vals(p.program.size());
    for (std::size_t jj = 0; jj < p.program.size(); ++jj)
      for (const auto& t : rnd.distinct(out.per_angle[jj].minimum))
        vals[jj].push_back(angle_value_half_tangent(t, kmax[jj]));
    std::size_t positions = 1;
    for (const auto& v : vals) positions *= v.size();
    if (positions * p.reg.channels.size() > 200000) break;
    ExMatrix m;
    std::vector<std::size_t> idx(p.program.size(), 0);
    for (std::size_t pos = 0; pos < positions; ++pos) {
      for (std::size_t ch = 0; ch < p.reg.channels.size(); ++ch) {
        std::vector<ex> line(np, 0);
        for (std::size_t row = 0; row < c.field.size(); ++row) {
          if (c.row_channel[row] != ch) continue;
          ex f = 1;
          for (std::size_t jj = 0; jj < p.program.size(); ++jj)
            f *= phi(c.row_key[row][jj], vals[jj][idx[jj]]);
          for (std::size_t q = 0; q < np; ++q)
            if (!u[row][q].is_zero()) line[q] += u[row][q] * f;
        }
        m.push_back(line);
      }
      for (std::size_t jj = 0; jj < idx.size(); ++jj) {
        if (++idx[jj] < vals[jj].size()) break;
        idx[jj] = 0;
      }
    }
    if (rank_at_most(m, np, r) == r) {
      out.joint = true;
      out.joint_witness.clear();
      for (const auto& v : vals) {
        std::vector<double> d;
        for (const auto& a : v) d.push_back(a.degrees);
        std::sort(d.begin(), d.end());
        out.joint_witness.push_back(d);
      }
    }
  }
  return out;
}

// The rows of the copies of the channels for the values in `mask` of the discrete angle
// (program index dj), and the problem without that angle: the continuous angles' own grid
// search on them.
struct Choice {
  unsigned mask = 0;
  std::size_t count = 0;  // values chosen
  Problem problem;
  CoefficientMatrix matrix;
  Identifiability id;
  GridConditions grid;
};

bool chosen(const Problem& p, std::size_t ch, unsigned mask) {
  const auto& m = p.model->channels[ch].mounting;
  return !m || ((mask >> m->value) & 1U);
}

void restrict_to(const Problem& p, const CoefficientMatrix& c, std::size_t dj, Choice& out) {
  out.problem = p;
  out.problem.program.erase(out.problem.program.begin() + static_cast<std::ptrdiff_t>(dj));
  for (std::size_t ch = 0; ch < p.reg.channels.size(); ++ch) {
    if (chosen(p, ch, out.mask)) continue;
    for (auto& f : out.problem.reg.channels[ch].form) f.terms.clear();
    out.problem.reg.channels[ch].known_form.terms.clear();
  }
  for (std::size_t row = 0; row < c.field.size(); ++row) {
    if (!chosen(p, c.row_channel[row], out.mask)) continue;
    out.matrix.row_channel.push_back(c.row_channel[row]);
    HarmonicKey key = c.row_key[row];
    key.erase(key.begin() + static_cast<std::ptrdiff_t>(dj));
    out.matrix.row_key.push_back(key);
    out.matrix.trig.push_back(c.trig[row]);
    out.matrix.field.push_back(c.field[row]);
    out.matrix.row_scale.push_back(c.row_scale[row]);
  }
}

// The largest exact rank (modulo the random point) of a grid of the continuous `sizes` at
// random values, over the choices of `count` values of the discrete angle.
std::size_t random_grid_rank(const std::vector<Choice>& choices, std::size_t count, const std::vector<int>& sizes,
                             std::size_t r, RandomRationals& rnd) {
  std::size_t best = 0;
  for (const Choice& ch : choices) {
    if (ch.count != count) continue;
    const Problem& p = ch.problem;
    const CoefficientMatrix& c = ch.matrix;
    const std::size_t np = p.parameter_count();
    const ExMatrix u = at_random_point(p, c, rnd);
    std::vector<std::vector<AngleValue>> vals(p.program.size());
    for (std::size_t jj = 0; jj < p.program.size(); ++jj)
      for (const auto& t : rnd.distinct(sizes[jj]))
        vals[jj].push_back(angle_value_half_tangent(t, max_harmonic(p.reg, p.program[jj])));
    std::size_t positions = 1;
    for (const auto& v : vals) positions *= v.size();
    if (positions * p.reg.channels.size() > 200000) continue;
    ExMatrix m;
    std::vector<std::size_t> idx(p.program.size(), 0);
    for (std::size_t pos = 0; pos < positions; ++pos) {
      for (std::size_t chn = 0; chn < p.reg.channels.size(); ++chn) {
        std::vector<ex> line(np, 0);
        bool any = false;
        for (std::size_t row = 0; row < c.field.size(); ++row) {
          if (c.row_channel[row] != chn) continue;
          ex f = 1;
          for (std::size_t jj = 0; jj < p.program.size(); ++jj) f *= phi(c.row_key[row][jj], vals[jj][idx[jj]]);
          for (std::size_t q = 0; q < np; ++q)
            if (!u[row][q].is_zero()) line[q] += u[row][q] * f, any = true;
        }
        if (any) m.push_back(line);
      }
      for (std::size_t jj = 0; jj < idx.size(); ++jj) {
        if (++idx[jj] < vals[jj].size()) break;
        idx[jj] = 0;
      }
    }
    best = std::max(best, rank_at_most(m, np, r));
  }
  return best;
}

std::vector<int> with_count(std::vector<int> sizes, std::size_t dj, std::size_t count) {
  sizes.insert(sizes.begin() + static_cast<std::ptrdiff_t>(dj), static_cast<int>(count));
  return sizes;
}

// A continuous choice's shortfall in the indices of the whole program.
GridShortfall lifted(GridShortfall s, std::size_t dj, std::size_t count, std::size_t continuous) {
  s.sizes = with_count(s.sizes, dj, count);
  const bool all = s.counted.size() == continuous;
  for (auto& j : s.counted)
    if (j >= dj) ++j;
  if (s.angle >= dj && s.proof == GridShortfall::Proof::per_angle) ++s.angle;
  // Counted over every continuous angle, the groups are the copies of the channels: as
  // many positions of the grid times the channels of one position.
  if (s.proof == GridShortfall::Proof::counting && all && count > 0 && s.groups % count == 0) {
    s.counted.insert(std::lower_bound(s.counted.begin(), s.counted.end(), dj), dj);
    s.combinations *= count;
    s.groups /= count;
  }
  return s;
}

// Whether the continuous sizes `n` are proved short on a choice's copies: some minimal grid
// of the choice has a smaller size proved short that is at least n in every angle.
bool proved_short_on(const GridConditions& g, const std::vector<int>& n) {
  for (const MinimalGrid& mg : g.minimal)
    for (const GridShortfall& sf : mg.smaller) {
      if (!sf.proved() || sf.sizes.size() != n.size()) continue;
      bool covers = true;
      for (std::size_t i = 0; i < n.size(); ++i) covers = covers && n[i] <= sf.sizes[i];
      if (covers) return true;
    }
  return false;
}

std::size_t binomial(std::size_t n, std::size_t m) {
  std::size_t b = 1;
  for (std::size_t i = 1; i <= m; ++i) b = b * (n - m + i) / i;
  return b;
}

// Every choice of `count` of the discrete angle's `k` values is short with the continuous
// sizes `rest`: over the continuum of the other angles (its exact rank), or with those sizes
// proved short on its copies (`groups` counts those). Writes the proof into `sf`.
bool every_short(const std::vector<Choice>& choices, std::size_t count, const std::vector<int>& rest,
                 const std::vector<std::size_t>& best_short, std::size_t k, std::size_t dj, GridShortfall& sf) {
  std::size_t by_grid = 0;
  for (const Choice& other : choices) {
    if (other.count != count) continue;
    if (!proved_short_on(other.grid, rest)) return false;
    ++by_grid;
  }
  sf.proof = GridShortfall::Proof::values;
  sf.angle = dj;
  sf.at_most = best_short[count];
  sf.rank_seen = best_short[count];
  sf.combinations = binomial(k, count);
  sf.groups = by_grid;
  sf.counted = {dj};
  return true;
}

}  // namespace

GridConditions grid_conditions(const Problem& p, const CoefficientMatrix& c,
                               const Identifiability& id, unsigned seed) {
  const auto d = p.model->discrete_angle();
  if (!d) return continuous_grid_conditions(p, c, id, seed);
  const std::size_t dj = static_cast<std::size_t>(std::find(p.program.begin(), p.program.end(), *d) - p.program.begin());
  const Angle& angle = p.model->angles[*d];
  const std::size_t k = angle.values_deg.size();
  const std::size_t r = id.rank;
  const unsigned all = (1U << k) - 1;
  RandomRationals rnd(seed + 7919);

  // Every choice of values: its exact rank over the continuum of the other angles, and the
  // continuous grid search where that is the model's rank.
  std::vector<Choice> choices;
  std::vector<std::size_t> best_short(k + 1, 0);  // the largest short rank per count
  for (unsigned mask = 1; mask <= all; ++mask) {
    Choice ch;
    ch.mask = mask;
    for (std::size_t i = 0; i < k; ++i) ch.count += (mask >> i) & 1U;
    restrict_to(p, c, dj, ch);
    ch.id = mask == all ? id : identify(ch.problem, ch.matrix, false);
    if (ch.id.rank < r) {
      best_short[ch.count] = std::max(best_short[ch.count], ch.id.rank);
      continue;
    }
    ch.grid = continuous_grid_conditions(ch.problem, ch.matrix, ch.id, seed);
    if (ch.problem.program.empty()) {  // the discrete angle alone: one position per value
      ch.grid.minimal.assign(1, MinimalGrid{});
      ch.grid.minimal.front().proved_minimal = true;
      ch.grid.search_complete = true;
    }
    choices.push_back(std::move(ch));
  }
  const Choice& whole = choices.back();  // every value: the model's own rank
  auto full_rank_choices = [&](std::size_t count) {
    std::size_t n = 0;
    for (const Choice& ch : choices) n += ch.count == count;
    return n;
  };
  auto values_of = [&](unsigned mask) {
    std::vector<double> v;
    for (std::size_t i = 0; i < k; ++i)
      if ((mask >> i) & 1U) v.push_back(angle.values_deg[i]);
    std::sort(v.begin(), v.end());
    return v;
  };

  GridConditions out;
  out.per_angle = whole.grid.per_angle;
  // Their groups' harmonics of the other angles gain the discrete angle's (always 0).
  for (std::size_t cj = 0; cj < out.per_angle.size(); ++cj) {
    auto& w = out.per_angle[cj].witness_other;
    const std::size_t self = cj + (cj >= dj ? 1 : 0);
    const std::size_t slot = dj < self ? dj : dj - 1;
    if (!w.empty() && slot <= w.size()) w.insert(w.begin() + static_cast<std::ptrdiff_t>(slot), 0);
  }
  MinimumValues mv;
  mv.angle = *d;
  mv.discrete = true;
  mv.certified = true;
  mv.minimum = static_cast<int>(k);
  for (const Choice& ch : choices)
    if (static_cast<int>(ch.count) < mv.minimum || (static_cast<int>(ch.count) == mv.minimum && mv.witness_degrees.empty())) {
      mv.minimum = static_cast<int>(ch.count);
      mv.witness_degrees = values_of(ch.mask);
    }
  mv.lower_bound = mv.minimum;
  mv.short_rank = best_short[static_cast<std::size_t>(mv.minimum) - 1];
  out.per_angle.insert(out.per_angle.begin() + static_cast<std::ptrdiff_t>(dj), mv);
  out.caps = with_count(whole.grid.caps, dj, k);
  out.search_complete = true;
  for (const Choice& ch : choices) {
    out.search_complete = out.search_complete && ch.grid.search_complete;
    out.sizes_tested += ch.grid.sizes_tested;
    if (out.search_note.empty()) out.search_note = ch.grid.search_note;
  }

  // The Pareto set over (count, continuous sizes).
  struct Candidate {
    const Choice* choice;
    const MinimalGrid* grid;
    std::vector<int> sizes;
  };
  std::vector<Candidate> cands;
  for (const Choice& ch : choices)
    for (const MinimalGrid& g : ch.grid.minimal) cands.push_back({&ch, &g, with_count(g.sizes, dj, ch.count)});
  auto below = [](const std::vector<int>& a, const std::vector<int>& b) {  // a <= b, a != b
    bool strict = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] > b[i]) return false;
      strict = strict || a[i] < b[i];
    }
    return strict;
  };
  for (std::size_t i = 0; i < cands.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < cands.size() && !dominated; ++j)
      dominated = below(cands[j].sizes, cands[i].sizes) || (j < i && cands[j].sizes == cands[i].sizes);
    if (dominated) continue;
    const Candidate& cd = cands[i];
    MinimalGrid mg = *cd.grid;
    mg.sizes = cd.sizes;
    mg.positions = cd.grid->positions * cd.choice->count;
    mg.witness.insert(mg.witness.begin() + static_cast<std::ptrdiff_t>(dj), values_of(cd.choice->mask));
    mg.smaller.clear();
    mg.proved_minimal = true;
    const std::size_t n = cd.choice->count;
    std::size_t cont = 0;  // index among the continuous angles
    for (std::size_t jj = 0; jj < mg.sizes.size(); ++jj) {
      if (jj != dj) ++cont;
      if (mg.sizes[jj] <= 1) continue;
      GridShortfall sf;
      sf.sizes = mg.sizes;
      --sf.sizes[jj];
      sf.needed = r;
      auto every_choice_short = [&](std::size_t count, const std::vector<int>& rest) {
        return every_short(choices, count, rest, best_short, k, dj, sf);
      };
      if (jj == dj) {
        if (!every_choice_short(n - 1, cd.grid->sizes))
          sf.rank_seen = random_grid_rank(choices, n - 1, cd.grid->sizes, r, rnd);
      } else {
        // The witness's choice proves its own size short; the other choices of n values
        // must be short over the continuum.
        const GridShortfall* own = nullptr;
        for (const auto& s : cd.grid->smaller) {
          std::vector<int> want = cd.grid->sizes;
          --want[cont - 1];
          if (s.sizes == want) own = &s;
        }
        std::vector<int> rest = cd.grid->sizes;
        --rest[cont - 1];
        if (own && own->proved() && full_rank_choices(n) == 1) {
          sf = lifted(*own, dj, n, rest.size());
        } else if (!every_choice_short(n, rest)) {
          sf.rank_seen = random_grid_rank(choices, n, rest, r, rnd);
        }
      }
      mg.proved_minimal = mg.proved_minimal && sf.proved();
      mg.smaller.push_back(sf);
    }
    out.minimal.push_back(std::move(mg));
  }
  std::stable_sort(out.minimal.begin(), out.minimal.end(), [](const MinimalGrid& a, const MinimalGrid& b) {
    return a.positions != b.positions ? a.positions < b.positions : a.sizes < b.sizes;
  });

  // The grid of the per-angle minima.
  std::vector<int> minima;
  for (const auto& m : out.per_angle) minima.push_back(m.minimum);
  for (const auto& mg : out.minimal)
    if (mg.sizes == minima) {
      out.joint = true;
      out.joint_witness = mg.witness;
    }
  if (!out.joint) {
    if (static_cast<std::size_t>(mv.minimum) == k) {
      out.joint_shortfall = lifted(whole.grid.joint_shortfall, dj, k, whole.problem.program.size());
    } else {
      GridShortfall& js = out.joint_shortfall;
      js.sizes = minima;
      js.needed = r;
      std::vector<int> rest = minima;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(dj));
      const auto count = static_cast<std::size_t>(mv.minimum);
      if (!every_short(choices, count, rest, best_short, k, dj, js))
        js.rank_seen = random_grid_rank(choices, count, rest, r, rnd);
    }
  }
  return out;
}

}  // namespace harmonid::symbolic
