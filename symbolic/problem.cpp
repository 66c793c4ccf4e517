#include "symbolic/problem.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

// The continued-fraction approximation of x to within tol.
GiNaC::numeric rationalize(double x, double tol) {
  long long h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  double v = x;
  for (int i = 0; i < 60; ++i) {
    const double a = std::floor(v);
    const long long ai = static_cast<long long>(a);
    const long long h2 = ai * h1 + h0, k2 = ai * k1 + k0;
    h0 = h1;
    h1 = h2;
    k0 = k1;
    k1 = k2;
    if (std::fabs(static_cast<double>(h1) / static_cast<double>(k1) - x) < tol) break;
    const double frac = v - a;
    if (frac < 1e-18) break;
    v = 1.0 / frac;
    if (std::fabs(v) > 1e15) break;
  }
  return GiNaC::numeric(static_cast<long>(h1)) / GiNaC::numeric(static_cast<long>(k1));
}

}  // namespace

int max_harmonic(const Regressors& reg, std::size_t j) {
  int m = 1;
  for (const auto& ch : reg.channels) {
    for (const auto& f : ch.form)
      for (const auto& [k, c] : f.terms) m = std::max(m, std::abs(k[j]));
    for (const auto& [k, c] : ch.known_form.terms) m = std::max(m, std::abs(k[j]));
  }
  return m;
}

void substitute(TrigPoly& p, std::size_t j, const AngleValue& v) {
  TrigPoly out;
  for (const auto& [k, c] : p.terms) {
    const int h = k[j];
    ex f = h == 0 ? ex(1) : (h > 0 ? v.cos_k[h] : v.sin_k[-h]);
    HarmonicKey key = k;
    key[j] = 0;
    auto it = out.terms.find(key);
    if (it == out.terms.end())
      out.terms.emplace(key, c * f);
    else
      it->second += c * f;
  }
  canonicalize(out);
  p = std::move(out);
}

AngleValue angle_value_half_tangent(const GiNaC::numeric& u0, int max_k) {
  AngleValue v;
  v.degrees = std::fmod(2 * std::atan(u0.to_double()) * 180 / M_PI + 360.0, 360.0);
  const GiNaC::numeric d = 1 + u0 * u0;
  const GiNaC::numeric c1 = (1 - u0 * u0) / d, s1 = 2 * u0 / d;
  GiNaC::numeric c = 1, s = 0;
  for (int k = 0; k <= max_k; ++k) {
    v.cos_k.push_back(c);
    v.sin_k.push_back(s);
    const GiNaC::numeric cn = c * c1 - s * s1, sn = s * c1 + c * s1;
    c = cn;
    s = sn;
  }
  return v;
}

AngleValue angle_value_degrees(double degrees, int max_k) {
  const GiNaC::numeric r = rationalize(degrees, 1e-9);
  const ex a = r * GiNaC::Pi / 180;
  AngleValue v;
  v.degrees = degrees;
  v.exact_degrees = r;
  for (int k = 0; k <= max_k; ++k) {
    v.cos_k.push_back(GiNaC::cos(k * a));
    v.sin_k.push_back(GiNaC::sin(k * a));
  }
  return v;
}

std::vector<ex> Problem::field_symbols() const {
  std::vector<ex> out;
  for (const auto& c : model->constants) out.push_back(c.symbol);
  for (const auto& [j, u] : half_tangent) out.push_back(u);
  for (const auto& a : atoms.atoms()) out.push_back(a.tangent);
  return out;
}

std::vector<ex> Problem::unknown_symbols() const {
  std::vector<ex> out;
  for (const auto& c : model->constants) out.push_back(c.symbol);
  for (const auto& [j, u] : half_tangent) out.push_back(u);
  for (const auto& a : atoms.atoms())
    if (a.constant) out.push_back(a.tangent);
  return out;
}

GiNaC::exmap Problem::number_tangents() const {
  GiNaC::exmap out;
  for (const auto& a : atoms.atoms())
    if (!a.constant) out[a.tangent] = GiNaC::tan(a.angle / 2);
  return out;
}

std::vector<Problem::CircleVariable> Problem::circle_variables() const {
  std::vector<CircleVariable> out;
  for (const auto& [j, u] : half_tangent) out.push_back({u, reg.angles[j], j, std::nullopt});
  for (std::size_t i = 0; i < atoms.atoms().size(); ++i)
    out.push_back({atoms.atoms()[i].tangent, atoms.atoms()[i].angle, std::nullopt, i});
  return out;
}

namespace {

// Each coefficient that holds an angle of the field is brought to the field and back: zero
// when it is zero (cos(eps)^2 + sin(eps)^2 - 1), otherwise the shorter of the two forms.
void canonicalize_atoms(TrigPoly& f, const Problem& p) {
  for (auto it = f.terms.begin(); it != f.terms.end();) {
    if (!p.atoms.touches(it->second)) {
      ++it;
      continue;
    }
    const ex image = GiNaC::normal(p.atoms.to_field(it->second));
    if (image.is_zero()) {
      it = f.terms.erase(it);
      continue;
    }
    const ex back = field_to_trig(image, p);
    if (expression_size(back) < expression_size(it->second)) it->second = back;
    ++it;
  }
}

}  // namespace

Problem prepare(const Model& model, const Regressors& reg,
                const std::map<std::string, double>& fix_degrees) {
  Problem p;
  p.model = &model;
  p.reg = reg;
  for (const auto& [name, deg] : fix_degrees) {
    auto j = model.find_angle(name);
    if (!j) throw InputError(Place{model.file, "--fix " + name, 0, 0}, "'" + name + "' is not an angle of the model");
    if (!model.angles[*j].fixed)
      throw InputError(Place{model.file, "--fix " + name, 0, 0},
                       "'" + name + "' is a program angle: only fixed angles take --fix");
    if (!std::isfinite(deg))
      throw InputError(Place{model.file, "--fix " + name, 0, 0}, "the value must be a finite number of degrees");
  }
  for (std::size_t j = 0; j < model.angles.size(); ++j) {
    if (!model.angles[j].fixed) {
      p.program.push_back(j);
      continue;
    }
    auto it = fix_degrees.find(model.angles[j].name);
    if (it == fix_degrees.end()) {
      p.free_fixed.push_back(j);
      p.half_tangent.emplace(j, GiNaC::realsymbol("u_" + model.angles[j].name));
      continue;
    }
    const AngleValue v = angle_value_degrees(it->second, max_harmonic(reg, j));
    for (auto& ch : p.reg.channels) {
      for (auto& f : ch.form) substitute(f, j, v);
      substitute(ch.known_form, j, v);
    }
    p.fixed.emplace(j, v);
    if (v.exact_degrees) p.atoms.collect_degrees(*v.exact_degrees);
  }
  // The values of a discrete angle are in the channels' copies (model_file.cpp), kept
  // exact as a fixed angle's value is.
  if (const auto d = model.discrete_angle())
    for (const auto& v : model.angles[*d].values_exact) p.atoms.collect_degrees(v);
  for (const auto& ch : p.reg.channels) {
    for (const auto& f : ch.form)
      for (const auto& [k, c] : f.terms) p.atoms.collect(c, model);
    for (const auto& [k, c] : ch.known_form.terms) p.atoms.collect(c, model);
  }
  p.atoms.finalize(model);
  for (auto& ch : p.reg.channels) {
    for (auto& f : ch.form) canonicalize_atoms(f, p);
    canonicalize_atoms(ch.known_form, p);
  }
  return p;
}

Problem with_fixed_value(const Problem& src, std::size_t angle, const AngleValue& v) {
  Problem p = src;
  for (auto& ch : p.reg.channels) {
    for (auto& f : ch.form) substitute(f, angle, v);
    substitute(ch.known_form, angle, v);
  }
  p.free_fixed.erase(std::remove(p.free_fixed.begin(), p.free_fixed.end(), angle), p.free_fixed.end());
  p.half_tangent.erase(angle);
  p.fixed[angle] = v;
  if (v.exact_degrees) {
    p.atoms.collect_degrees(*v.exact_degrees);
    p.atoms.finalize(*p.model);
  }
  return p;
}

ex half_tangent_basis(int h, const ex& u) {
  if (h == 0) return 1;
  const int k = std::abs(h);
  const ex d = 1 + u * u;
  const ex c1 = (1 - u * u) / d, s1 = 2 * u / d;
  ex c = 1, s = 0;
  for (int i = 0; i < k; ++i) {
    const ex cn = (c * c1 - s * s1).normal(), sn = (s * c1 + c * s1).normal();
    c = cn;
    s = sn;
  }
  return h > 0 ? c : s;
}

CoefficientMatrix coefficient_matrix(const Problem& p) {
  CoefficientMatrix m;
  const std::size_t np = p.parameter_count();
  const auto& angles = p.reg.angles;
  std::map<std::pair<std::size_t, HarmonicKey>, std::size_t> index;
  // The terms of each row, by parameter: only the parameters the row has (a model of many
  // channels or blocks has few per row), so a row costs its terms, not the parameter count.
  struct Terms {
    GiNaC::exvector trig, field;
  };
  using Acc = std::map<std::size_t, Terms>;
  std::vector<std::pair<std::size_t, HarmonicKey>> keys;
  std::vector<Acc> acc;
  // phi_h(A) in u, built once per angle and harmonic (each takes |h| normal() calls).
  std::map<std::pair<std::size_t, int>, ex> field_basis;
  auto field_phi = [&](std::size_t j, int h) -> const ex& {
    auto it = field_basis.find({j, h});
    if (it == field_basis.end())
      it = field_basis.emplace(std::make_pair(j, h), half_tangent_basis(h, p.half_tangent.at(j))).first;
    return it->second;
  };
  for (std::size_t c = 0; c < p.reg.channels.size(); ++c) {
    for (std::size_t q = 0; q < np; ++q) {
      for (const auto& [k, coef] : p.reg.channels[c].form[q].terms) {
        HarmonicKey kp;
        for (std::size_t j : p.program) kp.push_back(k[j]);
        ex t = coef, f = p.atoms.to_field(coef);
        for (std::size_t j : p.free_fixed) {
          t *= basis_function(k[j], angles[j]);
          f *= field_phi(j, k[j]);
        }
        auto key = std::make_pair(c, kp);
        auto it = index.find(key);
        std::size_t row;
        if (it == index.end()) {
          row = keys.size();
          index.emplace(key, row);
          keys.push_back(key);
          acc.emplace_back();
        } else {
          row = it->second;
        }
        Terms& terms = acc[row][q];
        terms.trig.push_back(t);
        terms.field.push_back(f);
      }
    }
  }
  // Rows in channel order, then by harmonic.
  std::vector<std::size_t> order(keys.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  HarmonicKeyLess less;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (keys[a].first != keys[b].first) return keys[a].first < keys[b].first;
    return less(keys[a].second, keys[b].second);
  });
  for (std::size_t i : order) {
    std::vector<ex> trow(np), frow(np);
    ex denominator = 1;
    bool nonzero = false;
    for (const auto& [q, terms] : acc[i]) {
      trow[q] = GiNaC::ex(GiNaC::add(terms.trig)).expand();
      frow[q] = GiNaC::normal(GiNaC::ex(GiNaC::add(terms.field)));
      if (frow[q].is_zero()) continue;
      nonzero = true;
      denominator = GiNaC::lcm(denominator, frow[q].denom());
    }
    if (!nonzero) continue;  // e.g. cos^2 A + sin^2 A - 1 folded to zero
    if (!denominator.is_equal(1))
      for (auto& x : frow)
        if (!x.is_zero()) x = GiNaC::normal(x * denominator);
    m.row_channel.push_back(keys[i].first);
    m.row_key.push_back(keys[i].second);
    m.trig.push_back(std::move(trow));
    m.field.push_back(std::move(frow));
    m.row_scale.push_back(denominator);
  }
  return m;
}

namespace {

// sin(B)^k cos(B)^(D-k), k = 0..D, in harmonics of B (D even: all of them even, integer
// harmonics of A = 2 B); built once per D and shared by every polynomial of that degree.
const std::vector<TrigPoly>& half_angle_monomials(int D) {
  static const GiNaC::realsymbol B("B_half");
  static std::map<int, std::vector<TrigPoly>> cache;
  static std::mutex guard;
  const std::lock_guard<std::mutex> lock(guard);
  auto it = cache.find(D);
  if (it != cache.end()) return it->second;
  std::vector<TrigPoly> out;
  for (int k = 0; k <= D; ++k)
    out.push_back(to_trig_poly(GiNaC::pow(GiNaC::sin(B), k) * GiNaC::pow(GiNaC::cos(B), D - k), {B}, {"B"}));
  return cache.emplace(D, std::move(out)).first->second;
}

// p(u) of degree <= D as sum_k a_k sin(B)^k cos(B)^(D-k) with B = A/2, D even, written in
// integer harmonics of A; `mono` from half_angle_monomials(D).
ex homogenize(const ex& poly, const GiNaC::symbol& u, const std::vector<TrigPoly>& mono, const ex& A,
               bool half = false) {
  TrigPoly t;
  for (std::size_t k = 0; k < mono.size(); ++k) {
    const ex a = poly.coeff(u, static_cast<int>(k));
    if (a.is_zero()) continue;
    for (const auto& [key, c] : mono[k].terms) {
      auto it = t.terms.find(key);
      if (it == t.terms.end())
        t.terms.emplace(key, a * c);
      else
        it->second += a * c;
    }
  }
  canonicalize(t);
  ex out = 0;
  for (const auto& [key, c] : t.terms)
    out += c * (half ? basis_function(key[0], A / 2) : basis_function(key[0] / 2, A));
  return out;
}

}  // namespace

ex field_to_trig(const ex& e, const Problem& p) {
  ex cur = GiNaC::normal(e);
  for (const auto& cv : p.circle_variables()) {
    const GiNaC::symbol& u = GiNaC::ex_to<GiNaC::symbol>(cv.tangent);
    if (!cur.has(u)) continue;
    const ex nd = GiNaC::normal(cur).numer_denom();
    const ex n = nd.op(0).expand(), d = nd.op(1).expand();
    int D = std::max(n.degree(u), d.degree(u));
    if (D % 2) ++D;
    const ex A = cv.angle;
    const std::vector<TrigPoly>& mono = half_angle_monomials(D);
    const ex tn = homogenize(n, u, mono, A), td = homogenize(d, u, mono, A);
    cur = td.is_equal(1) ? tn : tn / td;
    if (GiNaC::is_a<GiNaC::numeric>(td)) cur = (tn / td).expand();
  }
  return cur;
}

namespace {

// A common multiple of two denominators. GiNaC's lcm takes polynomials over the rationals
// only; an irrational number (sqrt(2), from sin(A - pi/4)) stands in as a symbol meanwhile.
ex common_multiple(const ex& a, const ex& b) {
  GiNaC::exmap repl;
  const ex pa = a.to_polynomial(repl), pb = b.to_polynomial(repl);
  return GiNaC::lcm(pa, pb).subs(repl);
}

}  // namespace

ex factor_to_trig(const ex& f, const Problem& p) {
  ex out = GiNaC::normal(f).numer().expand();
  for (const auto& cv : p.circle_variables()) {
    const GiNaC::symbol& u = GiNaC::ex_to<GiNaC::symbol>(cv.tangent);
    const int D = out.degree(u);
    if (D == 0) continue;
    // f(u) cos(A/2)^D: of odd degree, a trigonometric polynomial in A/2 (an even power of
    // cos(A/2) would add the zero A = 180 deg that f does not have).
    out = homogenize(out, u, half_angle_monomials(D), cv.angle, D % 2 == 1).expand();
  }
  // A numeric factor is arbitrary: integer content 1.
  if (out.info(GiNaC::info_flags::polynomial) || GiNaC::is_a<GiNaC::add>(out)) {
    try {
      const GiNaC::numeric g = out.integer_content();
      if (!g.is_zero() && g != 1) out = (out / g).expand();
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::vector<ex> vector_to_trig(const std::vector<ex>& v, const Problem& p) {
  ex den = 1;
  for (const ex& x : v) den = common_multiple(den, GiNaC::normal(x).denom());
  std::vector<ex> out;
  for (const ex& x : v) out.push_back(GiNaC::normal(x * den).expand());
  for (const auto& cv : p.circle_variables()) {
    const GiNaC::symbol& u = GiNaC::ex_to<GiNaC::symbol>(cv.tangent);
    int D = 0;
    for (const ex& x : out) D = std::max(D, x.degree(u));
    if (D == 0) continue;
    if (D % 2) ++D;
    const std::vector<TrigPoly>& mono = half_angle_monomials(D);
    for (ex& x : out) x = homogenize(x, u, mono, cv.angle);
  }
  // A common numeric factor is arbitrary: make the integer content 1.
  GiNaC::numeric g = 0;
  auto coefficient = [](const ex& term) -> GiNaC::numeric {
    if (GiNaC::is_a<GiNaC::numeric>(term)) return GiNaC::ex_to<GiNaC::numeric>(term);
    if (GiNaC::is_a<GiNaC::mul>(term) && GiNaC::is_a<GiNaC::numeric>(term.op(term.nops() - 1)))
      return GiNaC::ex_to<GiNaC::numeric>(term.op(term.nops() - 1));
    return 1;
  };
  for (const ex& x : out) {
    if (GiNaC::is_a<GiNaC::add>(x))
      for (std::size_t i = 0; i < x.nops(); ++i) g = GiNaC::gcd(g, GiNaC::abs(coefficient(x.op(i))));
    else if (!x.is_zero())
      g = GiNaC::gcd(g, GiNaC::abs(coefficient(x)));
  }
  if (g.is_rational() && !g.is_zero() && g != 1)
    for (ex& x : out) x = (x / g).expand();
  return out;
}

}  // namespace harmonid::symbolic
