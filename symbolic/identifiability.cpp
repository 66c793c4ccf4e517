#include "symbolic/identifiability.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "symbolic/canonical.h"
#include "symbolic/circle_zeros.h"
#include "symbolic/printing.h"
#include "symbolic/random.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};


// A symbol the polynomial contains to the first power, for solving f = 0.
bool linear_symbol(const ex& f, const std::vector<ex>& symbols, ex& x) {
  for (const ex& s : symbols)
    if (f.has(s) && f.degree(s) == 1) {
      x = s;
      return true;
    }
  return false;
}

bool same_up_to_constant(const ex& a, const ex& b) { return proportional(a, b); }

bool has_symbol(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

Combination to_combination(const std::vector<ex>& v, const std::vector<std::size_t>& cols,
                           const Problem& p) {
  const std::vector<ex> t = vector_to_trig(v, p);
  Combination c;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!t[i].is_zero()) c.terms.emplace_back(cols[i], t[i]);
  return c;
}

// n/d for numbers n, d in square roots of primes, with a rational denominator: n times the
// other conjugates of d, over the norm of d (1/(1 + sqrt(2)) is sqrt(2) - 1).
ex rationalized(const ex& e) {
  const ex q = GiNaC::normal(split_square_roots(e));
  const ex n = q.numer(), d = q.denom();
  if (!has_root(d)) return split_square_roots(q.expand()).expand();
  RootSymbols rs;
  rs.to_symbols(d);
  const ex others = other_conjugates(d, rs.roots());
  const ex norm = split_square_roots((d * others).expand()).expand();
  if (has_root(norm)) return q;
  return split_square_roots((n * others).expand() / norm).expand();
}

// 1 - cos(A - A0) for the point u0 = -f0/f1: zero exactly at A0.
ex point_condition(const ex& u0, const ex& A) {
  const ex d = 1 + u0 * u0;
  const ex c0 = rationalized((1 - u0 * u0) / d), s0 = rationalized(2 * u0 / d);
  return (1 - c0 * GiNaC::cos(A) - s0 * GiNaC::sin(A)).expand();
}

// sin(A - A0) = 0 for the pair u0 = tan(A0/2), -1/u0: (1 - u0^2) sin A - 2 u0 cos A,
// integer coefficients.
ex opposite_pair_factor(const GiNaC::numeric& u0, const ex& A) {
  GiNaC::numeric cs = 1 - u0 * u0, cc = -2 * u0;
  const GiNaC::numeric l = GiNaC::lcm(cs.denom(), cc.denom());
  cs = cs * l;
  cc = cc * l;
  const GiNaC::numeric g = GiNaC::gcd(cs, cc);
  cs = cs / g;
  cc = cc / g;
  if (cc.is_negative() || (cc.is_zero() && cs.is_negative())) {
    cs = -cs;
    cc = -cc;
  }
  return (cc * GiNaC::cos(A) + cs * GiNaC::sin(A)).expand();
}

// The same for u0 in square roots of primes (A0 = 135 deg, u0 = 1 + sqrt(2)): cos A + c sin A,
// or sin A where the cosine's coefficient is zero.
ex opposite_pair_factor(const ex& u0, const ex& A) {
  if (GiNaC::is_a<GiNaC::numeric>(u0)) return opposite_pair_factor(GiNaC::ex_to<GiNaC::numeric>(u0), A);
  const ex cs = split_square_roots((1 - u0 * u0).expand()).expand(), cc = -2 * u0;
  if (cc.is_zero()) return GiNaC::sin(A);
  return (GiNaC::cos(A) + rationalized(cs / cc) * GiNaC::sin(A)).expand();
}

// Whether two numbers in square roots of primes are equal.
bool same_number(const ex& a, const ex& b) { return GiNaC::normal(split_square_roots((a - b).expand())).is_zero(); }

// The distinct factors of a product as GiNaC::factor writes it, without their powers.
std::vector<ex> factor_bases(const ex& factored) {
  std::vector<ex> out;
  const auto base = [](const ex& e) { return GiNaC::is_a<GiNaC::power>(e) ? e.op(0) : e; };
  if (GiNaC::is_a<GiNaC::mul>(factored))
    for (std::size_t i = 0; i < factored.nops(); ++i) out.push_back(base(factored.op(i)));
  else
    out.push_back(base(factored));
  return out;
}

}  // namespace

std::vector<std::vector<std::size_t>> components(const CoefficientMatrix& c, std::size_t np) {
  UnionFind uf(np);
  std::vector<bool> used(np, false);
  for (const auto& row : c.field) {
    std::size_t first = np;
    for (std::size_t q = 0; q < np; ++q) {
      if (row[q].is_zero()) continue;
      used[q] = true;
      if (first == np)
        first = q;
      else
        uf.unite(q, first);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> groups;
  for (std::size_t q = 0; q < np; ++q)
    if (used[q]) groups[uf.find(q)].push_back(q);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, members] : groups) out.push_back(members);
  std::sort(out.begin(), out.end());
  return out;
}

ExMatrix restrict_columns(const ExMatrix& m, const std::vector<std::size_t>& cols) {
  ExMatrix out;
  for (const auto& row : m) {
    std::vector<ex> r;
    bool nonzero = false;
    for (std::size_t q : cols) {
      r.push_back(row[q]);
      if (!row[q].is_zero()) nonzero = true;
    }
    if (nonzero) out.push_back(std::move(r));
  }
  return out;
}

namespace {

// The number of distinct real zeros of q, a rational polynomial in x, by Sturm's theorem:
// the sign changes of the sequence q, q', -rem(q, q'), ... at -infinity less those at
// +infinity, read off the leading coefficients and degrees.
std::size_t real_zero_count(const ex& q, const ex& x) {
  std::vector<ex> seq{q.expand(), q.diff(GiNaC::ex_to<GiNaC::symbol>(x)).expand()};
  while (!seq.back().is_zero() && seq.back().degree(x) > 0)
    seq.push_back((-GiNaC::rem(seq[seq.size() - 2], seq.back(), x)).expand());
  const auto changes = [&](bool at_minus) {
    std::size_t n = 0;
    int last = 0;
    for (const ex& e : seq) {
      if (e.is_zero()) continue;
      const GiNaC::numeric lc = GiNaC::ex_to<GiNaC::numeric>(e.lcoeff(x));
      int sign = lc.is_positive() ? 1 : -1;
      if (at_minus && e.degree(x) % 2 == 1) sign = -sign;
      if (last != 0 && sign != last) ++n;
      last = sign;
    }
    return n;
  };
  const std::size_t minus = changes(true), plus = changes(false);
  return minus > plus ? minus - plus : 0;
}

// The angles A (degrees, in [0, 360)) where f, a rational polynomial in u = tan(A/2) alone,
// vanishes (circle_zeros.h), kept only when they are as many as Sturm's theorem counts
// (none missed, none spurious); otherwise, or with anything else in f, none. A = 180 deg
// (u infinite) is no zero of a polynomial in u.
std::vector<double> zeros_in_degrees(const ex& f_in, const ex& u) {
  const ex f = f_in.expand();
  if (!GiNaC::is_a<GiNaC::symbol>(u) || !f.info(GiNaC::info_flags::rational_polynomial) || !f.is_polynomial(u))
    return {};
  const int n = f.degree(u);
  if (n < 1 || n > 64) return {};
  std::vector<double> coef;
  for (int i = 0; i <= n; ++i) {
    const ex c = f.coeff(u, i);
    if (!GiNaC::is_a<GiNaC::numeric>(c)) return {};  // another symbol
    coef.push_back(GiNaC::ex_to<GiNaC::numeric>(c).to_double());
  }
  const std::vector<double> out = zeros_degrees(coef);
  if (out.size() != real_zero_count(f, u)) return {};
  return out;
}

// The real zeros of f, a polynomial of degree 2 or more in x alone with square roots in its
// coefficients (sin(A) = sqrt(2)/2 is sqrt(2) u^2 - 4 u + sqrt(2) = 0 in u = tan(A/2)), when
// they can all be found: every zero of f is one of its norm over the roots, a rational
// polynomial; where the norm factors over the rationals into factors of degree 1 and 2, its
// zeros are numbers in radicals, and f's real zeros are those of them that are real and where
// f vanishes exactly (u = sqrt(2) -+ 1), each once however often it is a zero (cos(A - 45
// deg) = 1 is a double zero). A factor of higher degree without real zeros (Sturm) adds none;
// with real zeros, or where the work would be too large: nothing.
std::optional<std::vector<ex>> real_zeros_in_radicals(const ex& f, const ex& x) {
  if (!f.is_polynomial(x)) return std::nullopt;
  RootSymbols rs;
  rs.to_symbols(f);
  const std::vector<ex> roots = rs.roots();
  // 2^roots conjugates of degree d in the norm: a bound on the factorization's work.
  const int degree = f.degree(x);
  if (degree < 2 || roots.empty() || roots.size() > 3 || degree * (1 << roots.size()) > 24 ||
      expression_size(f) > 400)
    return std::nullopt;
  const ex norm = norm_over_roots(f, roots);
  if (has_root(norm) || !norm.info(GiNaC::info_flags::rational_polynomial)) return std::nullopt;
  std::vector<ex> zeros;
  const auto try_zero = [&](const ex& x0) {
    if (same_number(f.subs(x == x0), 0)) zeros.push_back(x0);
  };
  for (ex q : factor_bases(GiNaC::factor(norm))) {
    q = q.expand();
    if (!q.has(x)) continue;
    const ex q0 = q.coeff(x, 0), q1 = q.coeff(x, 1), q2 = q.coeff(x, 2);
    if (q.degree(x) == 1) {
      try_zero(-q0 / q1);
    } else if (q.degree(x) == 2) {
      const ex disc = (q1 * q1 - 4 * q2 * q0).expand();
      if (!GiNaC::is_a<GiNaC::numeric>(disc) || !disc.info(GiNaC::info_flags::rational)) return std::nullopt;
      if (GiNaC::ex_to<GiNaC::numeric>(disc).is_negative()) continue;
      for (int sign : {-1, 1}) try_zero(split_square_roots((-q1 + sign * GiNaC::sqrt(disc)) / (2 * q2)));
    } else if (real_zero_count(q, x) > 0) {
      return std::nullopt;  // real zeros of a higher degree: not found
    }
  }
  return zeros;  // distinct: the norm's factors are distinct primes of Q[x]
}

}  // namespace

std::vector<ex> irreducible_factors(const ex& poly, const Problem& p) {
  std::vector<ex> out;
  const std::vector<Problem::CircleVariable> circle = p.circle_variables();
  // Square roots (sqrt(2) of a shift by pi/4) become symbols, so that factor() works over
  // the rationals: -sqrt(2) Omega cos(phi) splits into Omega and the factors of cos(phi).
  RootSymbols roots;
  ex num = roots.to_symbols(GiNaC::normal(poly).numer().expand()).expand();
  // 1 + u^2 (a row scale, so a frequent factor of minors) is dropped anyway: divide it out
  // exactly first, which lowers the degree that factor() works on.
  for (const auto& cv : circle) {
    if (!num.info(GiNaC::info_flags::rational_polynomial)) break;  // e.g. Pi in it
    const ex circle_poly = 1 + cv.tangent * cv.tangent;
    ex q;
    while (!GiNaC::is_a<GiNaC::numeric>(num) && GiNaC::divide(num, circle_poly, q)) num = q.expand();
  }
  const ex f = GiNaC::factor(num);
  const std::vector<ex> field = p.field_symbols();
  const auto add = [&](const ex& part) {
    for (const auto& cv : circle)
      if (same_up_to_constant(part, 1 + cv.tangent * cv.tangent)) return;  // 1 + u^2
    for (const ex& o : out)
      if (same_up_to_constant(o, part)) return;
    out.push_back(unit_normal(part));
  };
  for (ex part : factor_bases(f)) {
    part = roots.to_roots(part).expand();
    // A number, or a polynomial in the roots alone (sqrt(2) + sqrt(3)): non-zero, since the
    // product is.
    if (!has_symbol(part)) continue;
    // Irreducible with the roots for unknowns, it may still split over them: in one unknown,
    // into the points x = x_i of its real zeros, each a condition of its own as over the
    // rationals (none: it vanishes nowhere, and is no condition).
    if (has_root(part)) {
      std::vector<ex> in_part;
      for (const ex& s : field)
        if (part.has(s)) in_part.push_back(s);
      if (in_part.size() == 1 && part.degree(in_part.front()) >= 2) {
        if (const auto zeros = real_zeros_in_radicals(part, in_part.front())) {
          for (const ex& x0 : *zeros) add(in_part.front() - x0);
          continue;
        }
      }
    }
    add(part);
  }
  std::sort(out.begin(), out.end(), CanonicalLess());  // GiNaC's order follows addresses
  return out;
}

namespace {

// Whether e holds an irrational number other than a square root of a prime (Pi, a cube
// root): GiNaC's polynomial arithmetic (normal, factor, prem) takes such a number for an
// independent quantity, so an elimination on a condition could miss a relation it obeys.
// Square roots, as split_square_roots writes them, obey only sqrt(q)^2 = q, which GiNaC
// applies itself.
bool has_irrational(const ex& e) {
  if (GiNaC::is_a<GiNaC::constant>(e)) return true;
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(0)) &&
      !e.op(1).info(GiNaC::info_flags::integer) && !has_root(e))
    return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_irrational(e.op(i))) return true;
  return false;
}

// Whether f = f1 x + f0 stays irreducible over the rationals with the square roots in f and
// the matrix adjoined, where f0 and f1 may have a common factor although they have none
// over the rationals with the roots for unknowns: f = x (y^2 - 2) + (y - sqrt(2)) z is
// (y - sqrt(2)) (x (y + sqrt(2)) + z), and the substitution x = -f0/f1 misses the plane
// y = sqrt(2). A common factor makes the norms (rational polynomials) share one, so coprime
// norms prove f irreducible. More than three roots: not decided.
bool coprime_over_roots(const ex& f0, const ex& f1, const std::vector<ex>& roots) {
  // 2^roots factors in each norm: a bound on the work, for hostile input too.
  if (roots.size() > 3 || expression_size(f0) + expression_size(f1) > 400) return false;
  const ex n0 = norm_over_roots(f0, roots), n1 = norm_over_roots(f1, roots);
  if (has_root(n0) || has_root(n1)) return false;
  if (!n0.info(GiNaC::info_flags::rational_polynomial) || !n1.info(GiNaC::info_flags::rational_polynomial))
    return false;
  return GiNaC::is_a<GiNaC::numeric>(GiNaC::gcd(n0, n1));
}

// The rank of the matrix with x = x0, over the other unknowns: a point of rank `rank` ends
// the search (f = 0 keeps the rank there), else the exact rank, with the roots in x0 and the
// matrix obeying their squares.
std::size_t rank_at(const ExMatrix& m, std::size_t ncols, std::size_t rank, const GiNaC::lst& at, bool roots) {
  ExMatrix ms = m;
  for (auto& row : ms)
    for (auto& entry : row) {
      entry = entry.subs(at);
      if (roots) entry = split_square_roots(entry);
    }
  if (rank_lower_bound(ms, ncols) >= rank) return rank;
  for (auto& row : ms)
    for (auto& entry : row) entry = GiNaC::normal(entry);
  return exact_rank(ms, ncols);
}

}  // namespace

std::optional<std::size_t> rank_where_zero(const ExMatrix& m_in, std::size_t ncols, std::size_t rank,
                                           const ex& f_in, const Problem& p) {
  // Undecided rather than wrong: y = p0*Pi*sin(t)*sin(2*A) + p1*(sin(A) + 1) has rank 0
  // at sin(A) = -1, which the elimination could read as 1.
  if (has_irrational(f_in)) return std::nullopt;
  for (const auto& row : m_in)
    for (const ex& entry : row)
      if (has_irrational(entry)) return std::nullopt;
  // Square roots over the primes, so that every relation among them is GiNaC's own.
  bool roots = has_root(f_in);
  const ex f = roots ? split_square_roots(f_in).expand() : f_in;
  ExMatrix m = m_in;
  for (auto& row : m)
    for (auto& entry : row)
      if (has_root(entry)) {
        entry = split_square_roots(entry);
        roots = true;
      }
  // Solved for an unknown only: a number's tangent in f is a fixed value.
  const std::vector<ex> symbols = p.unknown_symbols();
  ex x;
  try {
    if (linear_symbol(f, symbols, x)) {
      const ex f1 = f.coeff(x, 1), f0 = f.coeff(x, 0);
      if (roots) {
        RootSymbols all;
        all.to_symbols(f);
        for (const auto& row : m)
          for (const ex& entry : row) all.to_symbols(entry);
        if (!coprime_over_roots(f0, f1, all.roots())) return std::nullopt;
      }
      // On f = 0 the rank is at most `rank`; a point of f = 0 where it is still `rank`
      // proves that f is no condition, without normalizing the matrix.
      return rank_at(m, ncols, rank, GiNaC::lst{x == GiNaC::normal(-f0 / f1)}, roots);
    }
    // Over the function field of f = 0 the square roots would have to be adjoined too, where
    // f may split (u^2 - 2): not decided. (Where f is in one unknown with all its zeros real
    // numbers in radicals, irreducible_factors has split it into them.)
    if (roots) return std::nullopt;
    // No variable enters linearly: eliminate over the function field of f = 0, in the
    // variable of lowest degree.
    int best = 0;
    for (const ex& s : symbols) {
      if (!f.has(s)) continue;
      const int d = f.degree(s);
      if (d > 0 && (best == 0 || d < best)) {
        best = d;
        x = s;
      }
    }
    if (best == 0) return std::nullopt;
    return rank_on_hypersurface(m, ncols, f, x);
  } catch (const std::exception&) {
    return std::nullopt;  // an irrational number GiNaC's polynomial division refuses
  }
}

namespace {

// Whether a polynomial in the tangents of numbers alone (t of 34.25 deg) vanishes at their
// values: evaluated with 60 digits, against the magnitude of its terms. Returns false when it
// is clearly non-zero, true when it vanishes to 40 digits (not a proof: undecided).
bool vanishes_at_numbers(const ex& f, const Problem& p) {
  const GiNaC::exmap v = p.number_tangents();
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 60;
  const ex e = f.expand();
  GiNaC::numeric value = 0, magnitude = 0;
  bool ok = true;
  auto add_term = [&](const ex& t) {
    const ex n = GiNaC::evalf(t.subs(v));
    if (!GiNaC::is_a<GiNaC::numeric>(n)) {
      ok = false;
      return;
    }
    value += GiNaC::ex_to<GiNaC::numeric>(n);
    magnitude += GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(n));
  };
  if (GiNaC::is_a<GiNaC::add>(e))
    for (std::size_t i = 0; i < e.nops(); ++i) add_term(e.op(i));
  else
    add_term(e);
  const bool zero = ok && GiNaC::abs(value) <= magnitude * GiNaC::numeric(1, 10).power(40);
  GiNaC::Digits = saved;
  return zero || !ok;
}

// Whether the polynomial takes both signs at real points (sampled) of the unknowns, the
// tangents of numbers at their values. An irreducible polynomial has a real zero set of
// codimension one exactly when it changes sign; one that does not (U_N^2 + U_L^2) vanishes
// only on a set of higher codimension, which the joint conditions cover, and is no
// condition by itself. With a number's tangent t in it, f stays squarefree at t's value
// (its discriminant, a polynomial in t, does not vanish at a transcendental number), so the
// same holds there.
bool changes_sign(const ex& f, const std::vector<ex>& unknowns, const GiNaC::exmap& numbers) {
  harmonid::Random rnd(0x5eed);
  bool pos = false, neg = false;
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 40;
  const ex g = numbers.empty() ? f : GiNaC::evalf(f.subs(numbers));
  for (int i = 0; i < 400 && !(pos && neg); ++i) {
    GiNaC::exmap v;
    for (const ex& s : unknowns)
      if (g.has(s)) v[s] = GiNaC::numeric(static_cast<long>(rnd.between(-4000, 4000)), 1000);
    const ex x = GiNaC::evalf(g.subs(v));
    if (!GiNaC::is_a<GiNaC::numeric>(x) || !GiNaC::ex_to<GiNaC::numeric>(x).is_real()) {
      GiNaC::Digits = saved;
      return true;
    }
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(x);
    if (n.is_positive()) pos = true;
    if (n.is_negative()) neg = true;
  }
  GiNaC::Digits = saved;
  return pos && neg;
}

bool only_numbers(const ex& f, const Problem& p) {
  for (const auto& c : p.model->constants)
    if (f.has(c.symbol)) return false;
  for (const auto& [j, u] : p.half_tangent)
    if (f.has(u)) return false;
  for (const auto& a : p.atoms.atoms())
    if (a.constant && f.has(a.tangent)) return false;
  return true;
}

// The field rows at the tangent w = infinity (its angle at 180 deg): row r of C is
// field_r / scale_r; both are polynomials in w and C is bounded in w, so the limit is the
// coefficient of w^deg(scale_r) in field_r over that of scale_r.
ExMatrix at_infinity(const CoefficientMatrix& c, const ex& w) {
  const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(w);
  ExMatrix out;
  for (std::size_t r = 0; r < c.field.size(); ++r) {
    const ex scale = c.row_scale[r].expand();
    const int D = scale.degree(s);
    std::vector<ex> row;
    for (const ex& e : c.field[r]) row.push_back(e.is_zero() ? ex(0) : e.expand().coeff(s, D));
    out.push_back(std::move(row));
  }
  return out;
}

// Pairs of conditions: where both factors vanish the rank can fall below what either gives
// alone. One factor is solved for a variable it has linearly; the other, on that
// hypersurface, splits into the components of the intersection, and the rank on each is
// rank_where_zero's; the generic rank on the intersection is the largest of them.
void joint_conditions(const Problem& p, const std::vector<ExMatrix>& comp_matrix,
                      Identifiability& out) {
  const std::vector<ex> symbols = p.unknown_symbols();
  const auto& conds = out.degenerate_when;
  // The component matrices on f1 = 0, x = x0 substituted (rows scaled by denominators that
  // do not vanish there generically), with each one's rank there.
  const auto on_condition = [&](const ex& x, const ex& x0, std::vector<ExMatrix>& ms, std::vector<std::size_t>& r1) {
    ms.clear();
    r1.clear();
    for (std::size_t b = 0; b < comp_matrix.size(); ++b) {
      ExMatrix m = comp_matrix[b];
      for (auto& row : m)
        for (auto& e : row)
          if (!e.is_zero()) e = GiNaC::normal(e.subs(x == x0)).numer();
      const std::size_t n = out.components[b].size();
      std::size_t r = out.component_rank[b];
      if (rank_lower_bound(m, n) < r) r = exact_rank(m, n);
      ms.push_back(std::move(m));
      r1.push_back(r);
    }
  };
  // The rank where f1 = 0 (as ms) and h = 0 as well; none when not decided.
  const auto rank_on_both = [&](const std::vector<ExMatrix>& ms, const std::vector<std::size_t>& r1,
                                const ex& h) -> std::optional<std::size_t> {
    std::size_t total = 0;
    for (std::size_t b = 0; b < ms.size(); ++b) {
      const std::optional<std::size_t> r = rank_where_zero(ms[b], out.components[b].size(), r1[b], h, p);
      if (!r) return std::nullopt;
      total += *r;
    }
    return total;
  };
  const auto record = [&](JointCondition j) {
    for (const auto& o : out.joint_conditions)
      if (o.rank_when_zero == j.rank_when_zero && o.factors.size() == 2 &&
          ((to_model_syntax(o.factors[0]) == to_model_syntax(j.factors[0]) &&
            to_model_syntax(o.factors[1]) == to_model_syntax(j.factors[1])) ||
           (to_model_syntax(o.factors[1]) == to_model_syntax(j.factors[0]) &&
            to_model_syntax(o.factors[0]) == to_model_syntax(j.factors[1]))))
        return;
    out.joint_conditions.push_back(std::move(j));
  };
  std::vector<ExMatrix> ms;
  std::vector<std::size_t> r1;
  for (std::size_t i = 0; i < conds.size(); ++i)
    for (std::size_t k = i + 1; k < conds.size(); ++k) {
      if (conds[i].at_infinity || conds[k].at_infinity) continue;
      ex f1 = conds[i].field_factor, f2 = conds[k].field_factor, x;
      if (expression_size(f2) < expression_size(f1)) std::swap(f1, f2);
      if (!linear_symbol(f1, symbols, x)) {
        std::swap(f1, f2);
        if (!linear_symbol(f1, symbols, x)) continue;
      }
      const ex x0 = GiNaC::normal(-f1.coeff(x, 0) / f1.coeff(x, 1));
      const ex g = GiNaC::normal(f2.subs(x == x0)).numer();
      if (g.is_zero() || GiNaC::is_a<GiNaC::numeric>(g)) continue;  // no common point
      on_condition(x, x0, ms, r1);
      // Each component h of the intersection on its own: where its rank is below what
      // either condition gives alone, f1 = 0 and h = 0 is a joint condition.
      for (const ex& h : irreducible_factors(g, p)) {
        const std::optional<std::size_t> total = rank_on_both(ms, r1, h);
        if (!total) {
          out.exact = false;
          Note n;
          n.kind = Note::Kind::JointUndecided;
          n.factors = {conds[i].factor, conds[k].factor};
          out.notes.push_back(n);
          continue;
        }
        if (*total >= std::min(conds[i].rank_when_zero, conds[k].rank_when_zero)) continue;
        // The component as a second factor: the other condition itself where it is that
        // component, else the factor h (in the variables left after solving f1).
        const bool whole = proportional(h, GiNaC::normal(f2.subs(x == x0)).numer());
        JointCondition j;
        const ex first = f1.is_equal(conds[i].field_factor) ? conds[i].factor : conds[k].factor;
        ex second = whole ? (f1.is_equal(conds[i].field_factor) ? conds[k].factor : conds[i].factor)
                          : factor_to_trig(h, p);
        // A point u0 of one angle: with its opposite -1/u0 the pair sin(A - A0) = 0.
        for (const auto& cv : p.circle_variables()) {
          const ex& u = cv.tangent;
          if (whole || !h.has(u) || h.degree(u) != 1) continue;
          const ex root = GiNaC::normal(-h.coeff(u, 0) / h.coeff(u, 1));
          if (!GiNaC::is_a<GiNaC::numeric>(root)) continue;
          const GiNaC::numeric u0 = GiNaC::ex_to<GiNaC::numeric>(root);
          bool paired = false;
          for (const ex& h2 : irreducible_factors(g, p))
            if (!u0.is_zero() && proportional(h2, (u * u0 + 1).expand())) paired = true;
          if (paired) second = opposite_pair_factor(u0.is_negative() || u0 > 1 ? -1 / u0 : u0, cv.angle);
        }
        j.factors = {first, second};
        j.field_factors = {f1, h};
        j.rank_when_zero = *total;
        record(std::move(j));
      }
    }
  // Within one condition: on f1 = 0 the matrix has minors of its own, whose factors (not
  // conditions of the whole matrix) lower the rank further. sin(A) = K cos(A) merges two
  // parameters, and K = 1 on it takes a third away (rank 1 at A = 45, 225 deg), where K = 1
  // alone does nothing.
  for (std::size_t i = 0; i < conds.size(); ++i) {
    if (conds[i].at_infinity || conds[i].rank_when_zero == 0) continue;
    const ex f1 = conds[i].field_factor;
    ex x;
    if (!linear_symbol(f1, symbols, x)) continue;
    const ex x0 = GiNaC::normal(-f1.coeff(x, 0) / f1.coeff(x, 1));
    try {
    on_condition(x, x0, ms, r1);
    std::vector<ex> seen;
    for (std::size_t b = 0; b < ms.size(); ++b) {
      if (r1[b] == 0) continue;
      const Echelon e = echelon(ms[b], out.components[b].size());
      for (const ex& h : irreducible_factors(e.minor, p)) {
        if (only_numbers(h, p)) continue;
        if (std::any_of(seen.begin(), seen.end(), [&](const ex& o) { return same_up_to_constant(o, h); })) continue;
        seen.push_back(h);
        // A condition of the whole matrix pairs with f1 above.
        bool known = false;
        for (const auto& c2 : conds) {
          if (c2.at_infinity) continue;
          const ex on = GiNaC::normal(c2.field_factor.subs(x == x0)).numer();
          if (!on.is_zero() && same_up_to_constant(on, h)) known = true;
        }
        if (known) continue;
        ex lin;
        if (!linear_symbol(h, symbols, lin) && !has_root(h) && !changes_sign(h, symbols, p.number_tangents()))
          continue;  // no real point on f1 = 0 of codimension one there
        const std::optional<std::size_t> total = rank_on_both(ms, r1, h);
        if (!total) {
          out.exact = false;
          Note n;
          n.kind = Note::Kind::JointUndecided;
          n.factors = {conds[i].factor, factor_to_trig(h, p)};
          out.notes.push_back(n);
          continue;
        }
        if (*total >= conds[i].rank_when_zero) continue;
        // A point of one angle (h linear in its tangent alone) reads as the points of
        // conditions do (1 + sin(theta) at 270 deg).
        ex second = factor_to_trig(h, p), point_angle = 0, point_value = 0;
        for (const auto& cv : p.circle_variables()) {
          const ex& u = cv.tangent;
          if (!h.has(u) || h.degree(u) != 1) continue;
          ex root = GiNaC::normal(-h.coeff(u, 0) / h.coeff(u, 1));
          if (has_symbol(root)) continue;
          if (!GiNaC::is_a<GiNaC::numeric>(root)) root = rationalized(root);  // sqrt(3)/3
          second = point_condition(root, cv.angle);
          point_angle = cv.angle;
          point_value = 2 * GiNaC::atan(root);
        }
        // Said already where a condition or a pair of no higher rank vanishes all over this
        // set: each factor vanishes there modulo h, or, in the point's angle alone, at the
        // point (cos(theta) = 0 at 270 deg).
        const auto vanishes_here = [&](const ex& f) {
          try {
            const ex on = GiNaC::normal(f.subs(x == x0)).numer().expand();
            ex q;
            return on.is_zero() || GiNaC::divide(on, h.expand(), q);
          } catch (const std::exception&) {
            return false;  // square roots in it: not shown to be said, so said again
          }
        };
        const auto zero_at_point = [&](const ex& trig) {
          if (point_angle.is_zero() || !trig.has(point_angle)) return false;
          const ex v = GiNaC::evalf(trig.subs(point_angle == point_value));
          return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(v)) < 1e-12;
        };
        bool said = false;
        for (std::size_t k = 0; k < conds.size() && !said; ++k)
          said = k != i && conds[k].rank_when_zero <= *total && !conds[k].at_infinity &&
                 vanishes_here(conds[k].field_factor);
        for (const auto& o : out.joint_conditions) {
          if (said || o.rank_when_zero > *total || o.field_factors.size() != 2) continue;
          said = (vanishes_here(o.field_factors[0]) || zero_at_point(o.factors[0])) &&
                 (vanishes_here(o.field_factors[1]) || zero_at_point(o.factors[1]));
        }
        if (said) continue;
        JointCondition j;
        j.factors = {conds[i].factor, second};
        j.field_factors = {f1, h};
        j.rank_when_zero = *total;
        record(std::move(j));
      }
    }
    } catch (const std::exception&) {
      // An irrational number GiNaC's polynomial arithmetic refuses: what lies within this
      // condition is not known.
      out.exact = false;
      Note n;
      n.kind = Note::Kind::JointUndecided;
      n.factors = {conds[i].factor, conds[i].factor};
      out.notes.push_back(n);
    }
  }
}

}  // namespace

Identifiability identify(const Problem& p, const CoefficientMatrix& c, bool conditions) {
  const std::size_t np = p.parameter_count();
  Identifiability out;
  out.identifiable.assign(np, true);
  out.components = components(c, np);
  std::vector<bool> in_component(np, false);
  for (const auto& comp : out.components)
    for (std::size_t q : comp) in_component[q] = true;
  for (std::size_t q = 0; q < np; ++q)
    if (!in_component[q]) {  // a zero regressor: the measurements never see it
      out.identifiable[q] = false;
      Combination v;
      v.terms.emplace_back(q, 1);
      out.null_space.push_back(v);
    }

  struct Candidate {
    ex factor;
    std::size_t drop = 0;
    bool decided = true;
    std::vector<std::size_t> tested;  // the components whose rank on the factor is counted
    ex tangent = 0;  // a constant's point c = 0: its tangent, 0 there too (else 0)
  };
  std::vector<Candidate> candidates;
  // Components with a factor of their pivot minor left undecided: their other zeros are not
  // known, so a condition found elsewhere is tested on them too.
  std::vector<bool> incomplete(out.components.size(), false);
  const std::vector<ex> symbols = p.field_symbols();
  const std::vector<ex> unknowns = p.unknown_symbols();
  const GiNaC::exmap numbers = p.number_tangents();
  std::vector<ExMatrix> comp_matrix;
  for (const auto& comp : out.components) comp_matrix.push_back(restrict_columns(c.field, comp));
  // A constant c both in the coefficients and inside sin and cos (eps and sin(eps)) is two
  // symbols to the algebra, c and the tangent w of c/d, which are not independent: w =
  // tan(c/(2d)). Away from c = 0 one of them is transcendental wherever the other is
  // algebraic (Lindemann), so a rank over c with w free, or over w with c free, is the rank
  // at those points. c = 0, where w = 0 too, is the one point of both: its rank is taken
  // there. A factor in c and w together is a transcendental equation in c, not decided.
  struct Linked {
    ex constant, tangent;
  };
  std::vector<Linked> linked;
  for (const auto& a : p.atoms.atoms()) {
    if (!a.constant) continue;
    const ex cs = p.model->constants[*a.constant].symbol;
    bool in_field = false;
    for (const auto& row : c.field)
      for (const ex& entry : row)
        if (entry.has(cs)) in_field = true;
    if (in_field) linked.push_back({cs, a.tangent});
  }
  const auto linked_pair = [&](const ex& f) -> const Linked* {
    for (const auto& l : linked)
      if (f.has(l.constant) && f.has(l.tangent)) return &l;
    return nullptr;
  };
  // The rank of component matrix m at c = 0 and w = 0: none where an irrational number
  // other than a square root makes the elimination unsure (as rank_where_zero).
  const auto rank_at_zero = [&](const ExMatrix& m, std::size_t ncols, std::size_t rank,
                                const Candidate& cand) -> std::optional<std::size_t> {
    for (const auto& row : m)
      for (const ex& entry : row)
        if (has_irrational(entry)) return std::nullopt;
    return rank_at(m, ncols, rank, GiNaC::lst{cand.factor == 0, cand.tangent == 0}, true);
  };
  const auto rank_on = [&](const ExMatrix& m, std::size_t ncols, std::size_t rank, const Candidate& cand) {
    return cand.tangent.is_zero() ? rank_where_zero(m, ncols, rank, cand.factor, p) : rank_at_zero(m, ncols, rank, cand);
  };
  for (const auto& l : linked) candidates.push_back({l.constant, 0, true, {}, l.tangent});
  // The candidate of factor f, found up to a constant or new.
  const auto candidate_for = [&](const ex& f) {
    for (auto& kk : candidates)
      if (same_up_to_constant(kk.factor, f)) return &kk;
    candidates.push_back({f, 0, true, {}});
    return &candidates.back();
  };

  for (std::size_t k = 0; k < out.components.size(); ++k) {
    const auto& comp = out.components[k];
    const ExMatrix& m = comp_matrix[k];
    const Echelon e = echelon(m, comp.size());
    out.rank += e.rank;
    out.component_rank.push_back(e.rank);
    const ExMatrix kernel = null_space(e, comp.size());
    std::vector<std::size_t> hidden;  // local indices of unidentifiable parameters
    for (std::size_t i = 0; i < comp.size(); ++i) {
      bool h = false;
      for (const auto& v : kernel)
        if (!v[i].is_zero()) h = true;
      if (h) {
        hidden.push_back(i);
        out.identifiable[comp[i]] = false;
      }
    }
    for (const auto& v : kernel) out.null_space.push_back(to_combination(v, comp, p));
    if (!hidden.empty()) {
      // {c supported on hidden : v . c = 0 for v in ker C}, pivots on the later parameters
      // so that each combination leads with an earlier (usually interesting) one.
      ExMatrix nh;
      for (const auto& v : kernel) {
        std::vector<ex> r;
        for (std::size_t i : hidden) r.push_back(v[i]);
        nh.push_back(r);
      }
      std::vector<std::size_t> reversed(hidden.size());
      std::iota(reversed.rbegin(), reversed.rend(), 0);
      const Echelon en = echelon(nh, hidden.size(), reversed);
      ExMatrix combos = null_space(en, hidden.size());
      std::vector<std::size_t> cols;
      for (std::size_t i : hidden) cols.push_back(comp[i]);
      for (const auto& v : combos) out.combinations.push_back(to_combination(v, cols, p));
    }
    // A model with angles given by numbers without a closed form treats their tangents as
    // transcendental; the rank holds at the true values unless the pivot minor vanishes
    // there.
    if (!p.atoms.empty() && e.rank > 0) {
      for (const ex& f : irreducible_factors(e.minor, p))
        if (only_numbers(f, p) && vanishes_at_numbers(f, p)) {
          out.exact = false;
          Note n;
          n.kind = Note::Kind::RankAtValues;
          n.factors = {factor_to_trig(f, p)};
          n.rank = e.rank;
          n.parameter = comp[0];
          out.notes.push_back(n);
        }
    }
    if (!conditions || e.rank == 0) continue;
    for (auto& cand : candidates) {
      if (cand.tangent.is_zero()) continue;  // the points c = 0 of linked constants, first
      const std::optional<std::size_t> r0 = rank_at_zero(m, comp.size(), e.rank, cand);
      cand.tested.push_back(k);
      if (!r0) cand.decided = false;
      else cand.drop += e.rank - *r0;
    }
    for (const ex& f : irreducible_factors(e.minor, p)) {
      if (only_numbers(f, p)) continue;  // a number, not a condition on the constants
      if (std::any_of(linked.begin(), linked.end(), [&](const Linked& l) { return same_up_to_constant(f, l.constant); }))
        continue;  // c = 0 is its point's candidate, with w = 0
      if (linked_pair(f)) {
        // eps - sin(eps): its zeros solve a transcendental equation.
        Candidate* cand = candidate_for(f);
        cand->decided = false;
        cand->tested.push_back(k);
        incomplete[k] = true;
        continue;
      }
      ex lin;
      // With square roots in it, f may be a square over them (sqrt(2) - cos(A) - sin(A) is
      // (sqrt(2) + 1) (u - sqrt(2) + 1)^2 over cos^2(A/2)): no sign change proves nothing.
      if (!linear_symbol(f, unknowns, lin) && !has_root(f) && !changes_sign(f, unknowns, numbers)) {
        Note note;
        note.kind = Note::Kind::NoRealSolutions;
        note.factors = {factor_to_trig(f, p)};
        if (std::find(out.notes.begin(), out.notes.end(), note) == out.notes.end()) out.notes.push_back(note);
        continue;
      }
      Candidate* cand = candidate_for(f);
      const std::optional<std::size_t> r0 = rank_where_zero(m, comp.size(), e.rank, f, p);
      cand->tested.push_back(k);
      if (!r0) {
        cand->decided = false;
        incomplete[k] = true;
        continue;
      }
      cand->drop += e.rank - *r0;
    }
  }
  for (auto& cand : candidates)
    for (std::size_t k = 0; k < out.components.size() && cand.decided; ++k) {
      if (!incomplete[k] || out.component_rank[k] == 0 ||
          std::find(cand.tested.begin(), cand.tested.end(), k) != cand.tested.end())
        continue;
      const std::optional<std::size_t> r0 =
          rank_on(comp_matrix[k], out.components[k].size(), out.component_rank[k], cand);
      if (!r0) cand.decided = false;
      else cand.drop += out.component_rank[k] - *r0;
    }
  for (const auto& o : p.atoms.opaque()) {
    out.exact = false;
    Note n;
    n.kind = Note::Kind::OpaqueQuantity;
    n.quantity = o;
    out.notes.push_back(n);
  }

  // A factor u - u0 in one half-angle tangent alone is the single angle A0; u = infinity,
  // the angle 180 deg, lies outside the half-angle chart and is tested directly.
  const std::vector<Problem::CircleVariable> circle = p.circle_variables();
  struct Point {
    std::size_t var;
    std::optional<ex> u0;  // a rational number, or one in square roots of primes; none: 180 deg
    std::size_t rank;
    ex field_factor;
  };
  std::vector<Point> points;
  for (const auto& k : candidates) {
    if (!k.decided) {
      out.exact = false;
      Note n;
      n.kind = Note::Kind::ConditionUndecided;
      n.factors = {factor_to_trig(k.factor, p)};
      // Factors of two blocks' minors that differ by a number print alike: one note.
      if (std::find(out.notes.begin(), out.notes.end(), n) == out.notes.end()) out.notes.push_back(n);
      continue;
    }
    if (k.drop == 0) continue;
    bool point = false;
    for (std::size_t v = 0; v < circle.size() && !point; ++v) {
      const ex& u = circle[v].tangent;
      bool only_u = k.factor.degree(u) == 1;
      for (const auto& s : symbols)
        if (!s.is_equal(u) && k.factor.has(s)) only_u = false;
      const ex root = only_u ? GiNaC::normal(-k.factor.coeff(u, 0) / k.factor.coeff(u, 1)) : ex(0);
      if (only_u && !has_symbol(root)) {
        points.push_back({v, GiNaC::is_a<GiNaC::numeric>(root) ? root : rationalized(root), out.rank - k.drop,
                          k.factor});
        point = true;
      }
    }
    if (point) continue;
    Condition cond;
    cond.field_factor = k.factor;
    cond.rank_when_zero = out.rank - k.drop;
    cond.factor = factor_to_trig(k.factor, p);
    // A factor in one angle alone that did not split (sin(A) - cos(A), irreducible over the
    // rationals): where its points are.
    for (const auto& cv : circle) {
      if (!k.factor.has(cv.tangent)) continue;
      bool alone = true;
      for (const auto& s : symbols)
        if (!s.is_equal(cv.tangent) && k.factor.has(s)) alone = false;
      if (alone && !has_root(k.factor)) {
        cond.at_degrees = zeros_in_degrees(k.factor, cv.tangent);
        if (!cond.at_degrees.empty()) cond.angle = cv.angle;
      }
      break;
    }
    out.degenerate_when.push_back(cond);
  }
  if (conditions) {
    for (std::size_t v = 0; v < circle.size(); ++v) {
      const auto& cv = circle[v];
      if (cv.atom && !p.atoms.atoms()[*cv.atom].constant) continue;  // a number is not 180 deg
      std::size_t r = 0;
      if (cv.fixed_angle) {
        const std::size_t j = *cv.fixed_angle;
        const Problem at180 = with_fixed_value(p, j, angle_value_degrees(180, max_harmonic(p.reg, j)));
        const CoefficientMatrix c180 = coefficient_matrix(at180);
        if (rank_lower_bound(c180.field, np) >= out.rank) continue;  // no drop at 180 deg
        r = identify(at180, c180, false).rank;
      } else {
        const ExMatrix inf = at_infinity(c, cv.tangent);
        if (rank_lower_bound(inf, np) >= out.rank) continue;
        for (const auto& comp : components(c, np)) {
          ExMatrix mc = restrict_columns(inf, comp);
          for (auto& row : mc)
            for (auto& x : row) x = GiNaC::normal(x);
          r += exact_rank(mc, comp.size());
        }
      }
      if (r < out.rank) points.push_back({v, std::nullopt, r, cv.tangent});
    }
  }
  // Two opposite angles A0 and A0 + 180 deg (u0 and -1/u0) with the same rank are the one
  // condition sin(A - A0) = 0; a lone angle is 1 - cos(A - A0) = 0.
  std::vector<bool> used(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    const Point& a = points[i];
    const ex A = circle[a.var].angle;
    std::optional<std::size_t> partner;
    for (std::size_t k = i + 1; k < points.size() && !partner; ++k) {
      const Point& b = points[k];
      if (used[k] || b.var != a.var || b.rank != a.rank) continue;
      const bool opposite =
          (a.u0 && b.u0 && !a.u0->is_zero() && same_number(*b.u0, -1 / *a.u0)) ||
          (a.u0 && !b.u0 && a.u0->is_zero()) || (!a.u0 && b.u0 && b.u0->is_zero());
      if (opposite) partner = k;
    }
    Condition cond;
    cond.rank_when_zero = a.rank;
    cond.field_factor = a.u0 ? a.field_factor : points[partner.value_or(i)].field_factor;
    cond.at_infinity = !a.u0 && !partner;
    if (partner) {
      used[*partner] = true;
      cond.factor = opposite_pair_factor(a.u0 ? *a.u0 : *points[*partner].u0, A);
    } else {
      cond.factor = a.u0 ? point_condition(*a.u0, A) : ex(1 + GiNaC::cos(A));
    }
    // The angles of the points: 2 atan(u0), and 180 deg at u = infinity.
    const Point* const both[] = {&a, partner ? &points[*partner] : nullptr};
    for (const Point* q : both) {
      if (!q) continue;
      double d = 180;
      if (q->u0) {
        const ex v = GiNaC::evalf(*q->u0);
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !v.info(GiNaC::info_flags::real)) {
          cond.at_degrees.clear();
          break;
        }
        d = 2 * std::atan(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) * 180 / M_PI;
      }
      cond.at_degrees.push_back(d < 0 ? d + 360 : d);
    }
    std::sort(cond.at_degrees.begin(), cond.at_degrees.end());
    if (!cond.at_degrees.empty()) cond.angle = A;
    out.degenerate_when.push_back(cond);
  }
  std::sort(out.degenerate_when.begin(), out.degenerate_when.end(),
            [](const Condition& a, const Condition& b) { return to_model_syntax(a.factor) < to_model_syntax(b.factor); });
  if (conditions) joint_conditions(p, comp_matrix, out);
  return out;
}

}  // namespace harmonid::symbolic

namespace harmonid::symbolic {

bool Note::operator==(const Note& o) const {
  if (kind != o.kind || quantity != o.quantity || rank != o.rank || parameter != o.parameter ||
      factors.size() != o.factors.size())
    return false;
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (!factors[i].is_equal(o.factors[i])) return false;
  return true;
}

const char* note_kind_name(Note::Kind k) {
  switch (k) {
    case Note::Kind::JointUndecided: return "joint_undecided";
    case Note::Kind::ConditionUndecided: return "condition_undecided";
    case Note::Kind::NoRealSolutions: return "no_real_solutions";
    case Note::Kind::RankAtValues: return "rank_at_values";
    case Note::Kind::OpaqueQuantity: return "opaque_quantity";
    case Note::Kind::InterestUndecided: return "interest_undecided";
  }
  return "";
}

}  // namespace harmonid::symbolic
