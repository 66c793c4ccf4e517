#include "symbolic/invariance.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <optional>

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

// The zeros of f(u), u = tan(A/2), of degree D in u, as those of the form
//   h(t) = sum_k c_k sin(t)^k cos(t)^(D - k) = f(tan t) cos(t)^D,   t = A/2 in [0, 180) deg,
// which is bounded and keeps A = 180 deg (u = infinity) as an ordinary zero, t = 90 deg,
// where f drops degree. The derivative of such a form in t is a form of the same degree.
using Form = std::vector<double>;

double form_value(const Form& c, double t) {
  const int D = static_cast<int>(c.size()) - 1;
  const double s = std::sin(t), co = std::cos(t);
  double v = 0;
  for (int k = 0; k <= D; ++k) v += c[k] * std::pow(s, k) * std::pow(co, D - k);
  return v;
}

double form_norm(const Form& c) {
  double n = 0;
  for (double x : c) n += std::fabs(x);
  return n;  // bounds |h|
}

// dh/dt: d/dt s^k c^(D-k) = k s^(k-1) c^(D-k+1) - (D-k) s^(k+1) c^(D-k-1).
Form form_derivative(const Form& c) {
  const int D = static_cast<int>(c.size()) - 1;
  Form d(c.size(), 0.0);
  for (int j = 0; j <= D; ++j) {
    if (j + 1 <= D) d[j] += (j + 1) * c[j + 1];
    if (j - 1 >= 0) d[j] -= (D - j + 1) * c[j - 1];
  }
  return d;
}

// The roots of sum_k p_k z^k (p_D != 0) by the Aberth-Ehrlich iteration: every root at once,
// a multiple one as a cluster of about eps^(1/m) around it (polished and merged by the caller).
std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& p) {
  const int D = static_cast<int>(p.size()) - 1;
  std::vector<std::complex<double>> z;
  if (D < 1) return z;
  double radius = 0;  // Cauchy's bound
  for (int k = 0; k < D; ++k) radius = std::max(radius, std::fabs(p[k] / p[D]));
  radius = 1 + radius;
  for (int k = 0; k < D; ++k) z.push_back(std::polar(radius, 2 * M_PI * k / D + 0.4));
  auto eval = [&](std::complex<double> x, std::complex<double>& d) {
    std::complex<double> v = p[D];
    d = 0;
    for (int k = D - 1; k >= 0; --k) {
      d = d * x + v;
      v = v * x + p[k];
    }
    return v;
  };
  for (int it = 0; it < 500; ++it) {
    double change = 0;
    for (int k = 0; k < D; ++k) {
      std::complex<double> d;
      const std::complex<double> v = eval(z[k], d);
      if (v == 0.0) continue;
      if (d == 0.0) d = 1e-300;
      const std::complex<double> ratio = v / d;
      std::complex<double> sum = 0;
      for (int j = 0; j < D; ++j)
        if (j != k && z[j] != z[k]) sum += 1.0 / (z[k] - z[j]);
      const std::complex<double> w = ratio / (1.0 - ratio * sum);
      if (!std::isfinite(w.real()) || !std::isfinite(w.imag())) continue;
      z[k] -= w;
      change = std::max(change, std::abs(w) / (1 + std::abs(z[k])));
    }
    if (change < 1e-15) break;
  }
  return z;
}

// The points t in [0, pi) near which h may vanish: the roots of h(t + a) as a polynomial in
// tan(t), its leading coefficient h(a + pi/2) made large by the choice of the turn a (so that
// no root runs off to infinity), that are real to within the spread of a multiple root.
std::vector<double> form_candidates(const Form& c) {
  const int D = static_cast<int>(c.size()) - 1;
  std::vector<double> out;
  if (D < 1) return out;
  double a = 0, best = -1;
  for (int i = 0; i < 2 * D + 3; ++i) {
    const double t = 0.1234 + M_PI * i / (2 * D + 3);
    const double v = std::fabs(form_value(c, t + M_PI / 2));
    if (v > best) {
      best = v;
      a = t;
    }
  }
  // s = sin(a) c' + cos(a) s', c = cos(a) c' - sin(a) s': the turned form's coefficients,
  // by powers of s'.
  const double sa = std::sin(a), ca = std::cos(a);
  std::vector<double> p(D + 1, 0.0);
  for (int k = 0; k <= D; ++k) {
    std::vector<double> term{c[k]};
    for (int i = 0; i < D; ++i) {
      const double lo = i < k ? sa : ca, hi = i < k ? ca : -sa;
      std::vector<double> next(term.size() + 1, 0.0);
      for (std::size_t j = 0; j < term.size(); ++j) {
        next[j] += term[j] * lo;
        next[j + 1] += term[j] * hi;
      }
      term = std::move(next);
    }
    for (int j = 0; j <= D; ++j) p[j] += term[j];
  }
  for (const auto& v : polynomial_roots(p)) {
    if (std::fabs(v.imag()) > 1e-4 * (1 + std::norm(v))) continue;  // d(atan v) = dv / (1 + v^2)
    double t = std::fmod(a + std::atan(v.real()), M_PI);
    if (t < 0) t += M_PI;
    out.push_back(t);
  }
  return out;
}

// Newton's iteration on the form g from t (g' its derivative); t itself when it does not settle.
double polish(const Form& g, const Form& dg, double t) {
  double x = t;
  for (int it = 0; it < 60; ++it) {
    const double d = form_value(dg, x);
    if (d == 0) break;
    const double step = form_value(g, x) / d;
    if (!std::isfinite(step)) break;
    x -= step;
    if (std::fabs(x - t) > 1e-3) return t;  // it left the root's neighbourhood
    if (std::fabs(step) < 1e-16) break;
  }
  return x;
}

// The zeros in [0, 360) deg of f(tan(A/2)) for the coefficients `coef` of f (constants at
// their values), every one once. A zero of multiplicity m is a simple zero of the (m-1)-th
// derivative of h, where h vanishes too: the candidates of h and of its first derivatives,
// each polished by Newton on the form it came from, are kept where h vanishes (against its
// magnitude), and those within 1e-5 deg of each other are one zero, placed by the highest
// derivative (a double zero computed as two near simple ones, or a pair of complex ones,
// 180 +- 6e-7 deg, is one). Degrees are rounded to 1e-9: beyond what doubles place.
std::vector<double> zeros_degrees(const std::vector<double>& coef) {
  std::vector<double> out;
  const double norm = form_norm(coef);
  if (norm == 0 || coef.size() < 2) return out;
  struct Zero {
    double deg;
    int order;
  };
  std::vector<Zero> found;
  std::vector<Form> forms{coef};
  const int D = static_cast<int>(coef.size()) - 1;
  for (int m = 1; m <= std::min(D, 3) + 1; ++m) forms.push_back(form_derivative(forms.back()));
  for (int m = 0; m + 1 < static_cast<int>(forms.size()) && m <= std::min(D - 1, 3); ++m) {
    if (form_norm(forms[m]) <= 1e-12 * norm) break;  // (1 + u^2)^k: no zero, a constant form
    for (double t : form_candidates(forms[m])) {
      const double x = polish(forms[m], forms[m + 1], t);
      if (std::fabs(form_value(coef, x)) > 1e-11 * norm) continue;
      double d = std::fmod(2 * x * 180 / M_PI, 360.0);
      if (d < 0) d += 360;
      found.push_back({d, m});
    }
  }
  std::sort(found.begin(), found.end(), [](const Zero& a, const Zero& b) { return a.deg < b.deg; });
  auto near = [](double a, double b) {
    const double d = std::fabs(a - b);
    return std::min(d, 360 - d) < 1e-5;
  };
  std::vector<Zero> merged;
  for (const Zero& z : found) {
    Zero* same = nullptr;
    for (Zero& w : merged)
      if (near(w.deg, z.deg)) same = &w;
    if (!same) merged.push_back(z);
    else if (z.order > same->order) *same = z;
  }
  for (const Zero& z : merged) {
    double d = std::round(z.deg * 1e9) / 1e9;
    if (d >= 360) d -= 360;
    out.push_back(d);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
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
