#include "symbolic/identifiability.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "symbolic/canonical.h"
#include "symbolic/printing.h"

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

std::string text_of(const ex& e) { return to_model_syntax(e); }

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

Combination to_combination(const std::vector<ex>& v, const std::vector<std::size_t>& cols,
                           const Problem& p) {
  const std::vector<ex> t = vector_to_trig(v, p);
  Combination c;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!t[i].is_zero()) c.terms.emplace_back(cols[i], t[i]);
  return c;
}

// 1 - cos(A - A0) for the point u0 = -f0/f1: zero exactly at A0.
ex point_condition(const ex& u0, const ex& A) {
  const ex d = 1 + u0 * u0;
  const ex c0 = GiNaC::normal((1 - u0 * u0) / d), s0 = GiNaC::normal(2 * u0 / d);
  return (1 - c0 * GiNaC::cos(A) - s0 * GiNaC::sin(A)).expand();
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

std::vector<ex> irreducible_factors(const ex& poly, const Problem& p) {
  std::vector<ex> out;
  // 1 + u^2 (a row scale, so a frequent factor of minors) is dropped anyway: divide it out
  // exactly first, which lowers the degree that factor() works on.
  ex num = GiNaC::normal(poly).numer().expand();
  for (const auto& [j, u] : p.half_tangent) {
    if (!num.info(GiNaC::info_flags::rational_polynomial)) break;  // e.g. sqrt(3) in it
    const ex circle = 1 + u * u;
    ex q;
    while (!GiNaC::is_a<GiNaC::numeric>(num) && GiNaC::divide(num, circle, q)) num = q.expand();
  }
  const ex f = GiNaC::factor(num);
  std::vector<ex> parts;
  if (GiNaC::is_a<GiNaC::mul>(f))
    for (std::size_t i = 0; i < f.nops(); ++i) parts.push_back(f.op(i));
  else
    parts.push_back(f);
  for (ex part : parts) {
    if (GiNaC::is_a<GiNaC::power>(part)) part = part.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(part)) continue;
    bool circle = false;  // 1 + u^2
    for (const auto& [j, u] : p.half_tangent)
      if (same_up_to_constant(part, 1 + u * u)) circle = true;
    if (circle) continue;
    bool dup = false;
    for (const ex& o : out)
      if (same_up_to_constant(o, part)) dup = true;
    if (!dup) out.push_back(unit_normal(part.expand()));
  }
  std::sort(out.begin(), out.end(), CanonicalLess());  // GiNaC's order follows addresses
  return out;
}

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
  };
  std::vector<Candidate> candidates;
  const std::vector<ex> symbols = p.field_symbols();

  for (const auto& comp : out.components) {
    const ExMatrix m = restrict_columns(c.field, comp);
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
    if (!conditions || e.rank == 0) continue;
    for (const ex& f : irreducible_factors(e.minor, p)) {
      Candidate* cand = nullptr;
      for (auto& k : candidates)
        if (same_up_to_constant(k.factor, f)) cand = &k;
      if (!cand) {
        candidates.push_back({f, 0, true});
        cand = &candidates.back();
      }
      ex x;
      if (!linear_symbol(f, symbols, x)) {
        cand->decided = false;
        continue;
      }
      const ex x0 = GiNaC::normal(-f.coeff(x, 0) / f.coeff(x, 1));
      ExMatrix ms = m;
      for (auto& row : ms)
        for (auto& entry : row) entry = entry.subs(x == x0);
      // On f = 0 the rank is at most e.rank; a point of f = 0 where it is still e.rank
      // proves that f is no condition, without normalizing the matrix.
      if (rank_lower_bound(ms, comp.size()) >= e.rank) continue;
      for (auto& row : ms)
        for (auto& entry : row) entry = GiNaC::normal(entry);
      const std::size_t r0 = exact_rank(ms, comp.size());
      cand->drop += e.rank - r0;
    }
  }

  // A factor u - u0 in one half-angle tangent alone is the single angle A0; u = infinity,
  // the angle 180 deg, lies outside the half-angle chart and is tested directly.
  struct Point {
    std::size_t angle;
    std::optional<GiNaC::numeric> u0;  // none: 180 deg
    std::size_t rank;
    ex field_factor;
  };
  std::vector<Point> points;
  for (const auto& k : candidates) {
    if (!k.decided) {
      out.notes.push_back("not decided whether " + text_of(field_to_trig(k.factor, p)) +
                          " = 0 lowers the rank (no variable enters it linearly)");
      continue;
    }
    if (k.drop == 0) continue;
    bool point = false;
    for (const auto& [j, u] : p.half_tangent) {
      bool only_u = k.factor.degree(u) == 1;
      for (const auto& s : symbols)
        if (!s.is_equal(u) && k.factor.has(s)) only_u = false;
      const ex root = only_u ? GiNaC::normal(-k.factor.coeff(u, 0) / k.factor.coeff(u, 1)) : ex(0);
      if (only_u && GiNaC::is_a<GiNaC::numeric>(root)) {
        points.push_back({j, GiNaC::ex_to<GiNaC::numeric>(root), out.rank - k.drop, k.factor});
        point = true;
      }
    }
    if (point) continue;
    Condition cond;
    cond.field_factor = k.factor;
    cond.rank_when_zero = out.rank - k.drop;
    cond.factor = field_to_trig(k.factor, p);
    out.degenerate_when.push_back(cond);
  }
  if (conditions) {
    for (std::size_t j : p.free_fixed) {
      const Problem at180 = with_fixed_value(p, j, angle_value_degrees(180, max_harmonic(p.reg, j)));
      const CoefficientMatrix c180 = coefficient_matrix(at180);
      if (rank_lower_bound(c180.field, np) >= out.rank) continue;  // no drop at 180 deg
      const std::size_t r = identify(at180, c180, false).rank;
      if (r < out.rank) points.push_back({j, std::nullopt, r, 1 + GiNaC::cos(p.reg.angles[j])});
    }
  }
  // Two opposite angles A0 and A0 + 180 deg (u0 and -1/u0) with the same rank are the one
  // condition sin(A - A0) = 0; a lone angle is 1 - cos(A - A0) = 0.
  std::vector<bool> used(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    const Point& a = points[i];
    const ex A = p.reg.angles[a.angle];
    std::optional<std::size_t> partner;
    for (std::size_t k = i + 1; k < points.size() && !partner; ++k) {
      const Point& b = points[k];
      if (used[k] || b.angle != a.angle || b.rank != a.rank) continue;
      const bool opposite =
          (a.u0 && b.u0 && !a.u0->is_zero() && *b.u0 == -1 / *a.u0) ||
          (a.u0 && !b.u0 && a.u0->is_zero()) || (!a.u0 && b.u0 && b.u0->is_zero());
      if (opposite) partner = k;
    }
    Condition cond;
    cond.rank_when_zero = a.rank;
    cond.field_factor = a.u0 ? a.field_factor : points[partner.value_or(i)].field_factor;
    if (partner) {
      used[*partner] = true;
      // (1 - u0^2) sin A - 2 u0 cos A, from the finite one of the two.
      const GiNaC::numeric u0 = a.u0 ? *a.u0 : *points[*partner].u0;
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
      cond.factor = (cc * GiNaC::cos(A) + cs * GiNaC::sin(A)).expand();
    } else {
      cond.factor = a.u0 ? point_condition(*a.u0, A) : ex(1 + GiNaC::cos(A));
    }
    out.degenerate_when.push_back(cond);
  }
  std::sort(out.degenerate_when.begin(), out.degenerate_when.end(),
            [](const Condition& a, const Condition& b) { return text_of(a.factor) < text_of(b.factor); });
  return out;
}

}  // namespace harmonid::symbolic
