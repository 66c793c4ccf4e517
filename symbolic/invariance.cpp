#include "symbolic/invariance.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "symbolic/circle_zeros.h"
#include "symbolic/printing.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

// Whether every parameter of interest is identifiable, certified at a point where it can be:
// a component of full column rank identifies all its parameters, and a modular rank bound
// that reaches the component's size proves that. Otherwise the exact identifiability.
bool interest_identifiable_fast(const Problem& p, const CoefficientMatrix& c) {
  const std::size_t np = p.parameter_count();
  std::vector<bool> settled(np, false);
  for (const auto& comp : components(c, np)) {
    bool interesting = false;
    for (std::size_t q : comp) interesting = interesting || p.model->parameters[q].interest;
    if (!interesting) continue;
    if (rank_lower_bound(restrict_columns(c.field, comp), comp.size()) < comp.size()) break;
    for (std::size_t q : comp) settled[q] = true;
  }
  bool all = true;
  for (std::size_t q = 0; q < np; ++q) all = all && (settled[q] || !p.model->parameters[q].interest);
  return all || interest_identifiable(p, identify(p, c, false));
}

}  // namespace

bool InvarianceEffect::first_order_free() const {
  for (const auto& c : channels)
    if (!c.known_slope_at.is_zero()) return false;
  return true;
}

InvarianceEffect invariance_effect(const Problem& p, std::size_t j, const AngleValue& v) {
  InvarianceEffect e;
  const std::vector<ex>& angles = p.reg.angles;
  const std::size_t np = p.parameter_count();
  auto at = [&](TrigPoly f) {
    substitute(f, j, v);
    for (auto& [k, c] : f.terms) c = GiNaC::normal(c);
    TrigPoly out;
    for (auto& [k, c] : f.terms)
      if (!c.is_zero()) out.terms.emplace(k, c);
    return out;
  };
  std::vector<bool> generic(np, false), there(np, false);
  for (const auto& ch : p.reg.channels) {
    InvarianceEffect::Channel c;
    const TrigPoly slope = derivative(ch.known_form, j);
    c.known_slope = to_expression(slope, angles);
    c.known_slope_at = to_expression(at(slope), angles);
    c.known_curvature_at = to_expression(at(derivative(slope, j)), angles);
    for (std::size_t q = 0; q < np; ++q) {
      generic[q] = generic[q] || !ch.form[q].is_zero();
      there[q] = there[q] || !at(ch.form[q]).is_zero();
      const TrigPoly h = at(derivative(ch.form[q], j));
      if (!h.is_zero()) c.slopes_at.emplace_back(q, to_expression(h, angles));
    }
    e.channels.push_back(std::move(c));
  }
  for (std::size_t q = 0; q < np; ++q)
    if (generic[q] && !there[q]) e.vanishing.push_back(q);
  return e;
}

std::vector<double> Invariance::degrees_at_constants() const {
  std::vector<double> out;
  for (const auto& c : conditions) out.insert(out.end(), c.degrees.begin(), c.degrees.end());
  std::sort(out.begin(), out.end());
  return out;
}

bool interest_identifiable(const Problem& p, const Identifiability& id) {
  for (std::size_t q = 0; q < p.parameter_count(); ++q)
    if (p.model->parameters[q].interest && !id.identifiable[q]) return false;
  return true;
}

namespace {

// GiNaC::Digits for a scope (restored on the way out, exceptions too).
struct DigitsScope {
  explicit DigitsScope(long digits) : saved(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~DigitsScope() { GiNaC::Digits = saved; }
  DigitsScope(const DigitsScope&) = delete;
  DigitsScope& operator=(const DigitsScope&) = delete;
  long saved;
};

// The double d as the exact rational it is.
GiNaC::numeric exact_rational(double d) {
  if (d == 0 || !std::isfinite(d)) return GiNaC::numeric(0);
  int e = 0;
  const double m = std::frexp(d, &e);  // d = m 2^e, 0.5 <= |m| < 1
  return GiNaC::numeric(static_cast<long long>(std::ldexp(m, 53))) * GiNaC::numeric(2).power(GiNaC::numeric(e - 53));
}

// The constants' values, exact where they are written so (45*deg stays pi/4, so that
// sin(phi) - cos(phi) cancels exactly), an override (--set) as the rational its double is.
// A constant without a value, or whose value needs one without, is left out: a coefficient
// in it does not evaluate, and its zeros are not given.
GiNaC::exmap exact_constants(const Model& m, const std::map<std::string, double>& overrides) {
  GiNaC::exmap known;
  for (const auto& c : m.constants) {
    auto o = overrides.find(c.name);
    if (o != overrides.end()) known[c.symbol] = exact_rational(o->second);
    else if (!c.value_text.empty()) known[c.symbol] = c.value;
  }
  // The loader rejected cycles: at most constants.size() rounds.
  for (std::size_t round = 0; round <= m.constants.size(); ++round) {
    bool changed = false;
    for (auto& [s, v] : known) {
      const ex next = v.subs(known);
      changed = changed || !next.is_equal(v);
      v = next;
    }
    if (!changed) break;
  }
  GiNaC::exmap out;
  for (const auto& c : m.constants) {
    auto it = known.find(c.symbol);
    if (it == known.end()) continue;
    bool free = false;
    for (const auto& d : m.constants) free = free || it->second.has(d.symbol);
    if (!free) out[c.symbol] = it->second;
  }
  return out;
}

// "A = atan2(y, x) + k*180 deg" or "A = atan2(y, x) +- acos(c) + k*360 deg" for a factor
// a + b cos A + c sin A; empty for higher harmonics.
std::string closed_form(const ex& trig, const ex& A, const std::string& name) {
  const ex e = trig.expand();
  const ex cA = GiNaC::cos(A), sA = GiNaC::sin(A);
  const ex b = e.coeff(cA, 1), c = e.coeff(sA, 1);
  const ex a = (e - b * cA - c * sA).expand();
  if (a.has(A) || b.has(A) || c.has(A) || (b.is_zero() && c.is_zero())) return "";
  if (a.is_zero()) {
    // b cos A + c sin A = 0: tan A = -b/c.
    ex y = -b, x = c;
    const ex lead = GiNaC::is_a<GiNaC::add>(y) ? y.op(0) : y;
    if (GiNaC::is_a<GiNaC::numeric>(lead) ? GiNaC::ex_to<GiNaC::numeric>(lead).is_negative()
        : (GiNaC::is_a<GiNaC::mul>(lead) && GiNaC::is_a<GiNaC::numeric>(lead.op(lead.nops() - 1)) &&
           GiNaC::ex_to<GiNaC::numeric>(lead.op(lead.nops() - 1)).is_negative())) {
      y = -y;
      x = -x;
    }
    return name + " = atan2(" + to_model_syntax(y) + ", " + to_model_syntax(x) + ") + k*180 deg";
  }
  if (c.is_zero())  // a + b cos A = 0
    return name + " = +-acos(" + to_model_syntax((-a / b).normal()) + ") + k*360 deg";
  if (b.is_zero())  // a + c sin A = 0
    return name + " = asin(" + to_model_syntax((-a / c).normal()) + ") or 180 deg - asin(" +
           to_model_syntax((-a / c).normal()) + ")";
  return name + " = atan2(" + to_model_syntax(c) + ", " + to_model_syntax(b) + ") +- acos(" +
         to_model_syntax((-a).expand()) + "/sqrt(" + to_model_syntax((b * b + c * c).expand()) +
         ")) + k*360 deg";
}

// Whether every parameter of interest is identifiable on f = 0 (exactly; empty: undecided).
std::optional<bool> interest_on(const Problem& p, const CoefficientMatrix& c, const Identifiability& id,
                                const ex& f) {
  for (std::size_t k = 0; k < id.components.size(); ++k) {
    const auto& comp = id.components[k];
    bool interesting = false;
    for (std::size_t q : comp) interesting = interesting || p.model->parameters[q].interest;
    if (!interesting) continue;
    const ExMatrix m = restrict_columns(c.field, comp);
    const auto r = rank_where_zero(m, comp.size(), id.component_rank[k], f, p);
    if (!r) return std::nullopt;
    for (std::size_t i = 0; i < comp.size(); ++i) {
      if (!p.model->parameters[comp[i]].interest) continue;
      std::vector<std::size_t> rest;
      for (std::size_t kk : comp)
        if (kk != comp[i]) rest.push_back(kk);
      const ExMatrix mr = restrict_columns(c.field, rest);
      const std::size_t generic = exact_rank(mr, rest.size());
      const auto rr = rank_where_zero(mr, rest.size(), generic, f, p);
      if (!rr) return std::nullopt;
      if (*rr != *r - 1) return false;
    }
  }
  // A parameter of interest with a zero regressor never becomes identifiable.
  for (std::size_t q = 0; q < p.parameter_count(); ++q) {
    if (!p.model->parameters[q].interest) continue;
    bool in = false;
    for (const auto& comp : id.components) in = in || std::find(comp.begin(), comp.end(), q) != comp.end();
    if (!in) return false;
  }
  return true;
}

}  // namespace

std::vector<Invariance> invariance(const Problem& p, const CoefficientMatrix& c,
                                   const Identifiability& id, const std::map<std::string, double>& constants) {
  std::vector<Invariance> out;
  const std::size_t np = p.parameter_count();
  const GiNaC::exmap values = exact_constants(*p.model, constants);
  for (std::size_t j : p.free_fixed) {
    Invariance inv;
    inv.angle = j;
    if (interest_identifiable(p, id)) {
      inv.generic = true;
      out.push_back(inv);
      continue;
    }
    const GiNaC::realsymbol& u = p.half_tangent.at(j);
    const std::vector<ex> symbols = p.field_symbols();
    std::vector<GiNaC::numeric> candidates;
    std::vector<ex> factors;  // candidates that are not a rational point
    bool hopeless = false;
    bool undecided = false;
    for (std::size_t q = 0; q < np; ++q) {
      if (!p.model->parameters[q].interest || id.identifiable[q]) continue;
      const std::vector<std::size_t>* comp = nullptr;
      for (const auto& k : id.components)
        if (std::find(k.begin(), k.end(), q) != k.end()) comp = &k;
      if (!comp) {  // a zero regressor stays zero at every value
        hopeless = true;
        break;
      }
      std::vector<std::size_t> rest;
      for (std::size_t k : *comp)
        if (k != q) rest.push_back(k);
      const Echelon e = echelon(restrict_columns(c.field, rest), rest.size());
      for (const ex& f : irreducible_factors(e.minor, p)) {
        if (!f.has(u)) continue;
        bool only_u = true;
        for (const ex& s : symbols)
          if (!s.is_equal(u) && f.has(s)) only_u = false;
        if (only_u && f.degree(u) == 1) {
          const ex root = GiNaC::normal(-f.coeff(u, 0) / f.coeff(u, 1));
          if (GiNaC::is_a<GiNaC::numeric>(root)) {
            const auto r = GiNaC::ex_to<GiNaC::numeric>(root);
            if (std::find(candidates.begin(), candidates.end(), r) == candidates.end())
              candidates.push_back(r);
            continue;
          }
        }
        bool dup = false;
        for (const ex& g : factors) dup = dup || proportional(g, f);
        if (!dup) factors.push_back(f);
      }
    }
    if (!hopeless) {
      const int kmax = max_harmonic(p.reg, j);
      std::vector<AngleValue> trial;
      for (const auto& u0 : candidates) trial.push_back(angle_value_half_tangent(u0, kmax));
      trial.push_back(angle_value_degrees(180, kmax));
      for (const AngleValue& v : trial) {
        const Problem at = with_fixed_value(p, j, v);
        if (interest_identifiable_fast(at, coefficient_matrix(at))) inv.values.push_back(v);
      }
      std::sort(inv.values.begin(), inv.values.end(),
                [](const AngleValue& a, const AngleValue& b) { return a.degrees < b.degrees; });
      for (const AngleValue& v : inv.values) inv.effects.push_back(invariance_effect(p, j, v));
      const ex A = p.reg.angles[j];
      const std::string name = p.model->angles[j].name;
      for (const ex& f : factors) {
        const ex trig = factor_to_trig(f, p);
        const std::optional<bool> ok = interest_on(p, c, id, f);
        if (!ok) {
          undecided = true;
          Note n;
          n.kind = Note::Kind::InterestUndecided;
          n.factors = {trig};
          inv.notes.push_back(n);
          continue;
        }
        if (!*ok) continue;
        InvarianceCondition ic;
        ic.field_factor = f;
        ic.factor = trig;
        ic.closed_form = closed_form(trig, A, name);
        // f as a polynomial in u with the constants (and the tangents of numbers and of
        // constants) at their values, evaluated with 60 digits: a coefficient that vanishes
        // there (the leading one where f drops degree, A = 180 deg) comes out as a zero to
        // 60 digits, not as rounding that would move the zero.
        GiNaC::exmap at = values;
        for (const auto& a : p.atoms.atoms())
          at[a.tangent] = a.constant ? GiNaC::tan(p.model->constants[*a.constant].symbol / (2 * a.divisor)).subs(values)
                                     : GiNaC::tan(a.angle / 2);
        std::vector<double> coef;
        ic.at_values = true;
        try {
          const DigitsScope digits(60);
          for (int k = 0; k <= f.degree(u) && ic.at_values; ++k) {
            const ex v = GiNaC::evalf(f.coeff(u, k).subs(at));
            ic.at_values = GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real();
            if (ic.at_values) coef.push_back(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
          }
        } catch (const std::exception&) {
          ic.at_values = false;
        }
        if (ic.at_values) ic.degrees = zeros_degrees(coef);
        inv.conditions.push_back(ic);
      }
    }
    inv.none_proved = hopeless || (!undecided && inv.values.empty() && inv.conditions.empty());
    out.push_back(inv);
  }
  return out;
}

}  // namespace harmonid::symbolic
