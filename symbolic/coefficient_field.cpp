#include "symbolic/coefficient_field.h"

#include <algorithm>
#include <cctype>

#include "symbolic/printing.h"

namespace harmonid::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_trig(const ex& e) {
  if (!GiNaC::is_a<GiNaC::function>(e)) return false;
  const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
  return n == "sin" || n == "cos" || n == "tan";
}

bool rational_number(const ex& e) {
  return GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational();
}

// cos(q pi) and sin(q pi) have a closed form that GiNaC evaluates (multiples of 15 and 18 deg,
// among others).
bool closed_form(const numeric& q) {
  const ex a = q * GiNaC::Pi;
  const ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  return !c.has(GiNaC::cos(GiNaC::wild())) && !c.has(GiNaC::sin(GiNaC::wild())) &&
         !s.has(GiNaC::cos(GiNaC::wild())) && !s.has(GiNaC::sin(GiNaC::wild()));
}

numeric rational_gcd(const numeric& a, const numeric& b) {
  return GiNaC::gcd(a.numer(), b.numer()) / GiNaC::lcm(a.denom(), b.denom());
}

bool has_constant(const ex& e, const Model& m) {
  for (const auto& c : m.constants)
    if (e.has(c.symbol)) return true;
  return false;
}

// A multiple this far above its base is not worth an exact relation (degree in t).
constexpr long kMaxMultiple = 72;

}  // namespace

std::pair<ex, ex> tangent_harmonic(long k, const ex& w) {
  const ex d = 1 + w * w;
  const ex c1 = (1 - w * w) / d, s1 = 2 * w / d;
  ex c = 1, s = 0;
  for (long i = 0; i < k; ++i) {
    const ex cn = GiNaC::normal(c * c1 - s * s1), sn = GiNaC::normal(s * c1 + c * s1);
    c = cn;
    s = sn;
  }
  return {c, s};
}

bool CoefficientField::split(const ex& arg_in, const Model& model, Argument& out) const {
  const ex arg = arg_in.expand();
  ex rest = arg;
  out.multiples.clear();
  for (std::size_t i = 0; i < model.constants.size(); ++i) {
    const ex& s = model.constants[i].symbol;
    if (!arg.has(s)) continue;
    if (arg.degree(s) != 1 || arg.ldegree(s) < 0) return false;
    const ex q = arg.coeff(s, 1);
    if (!rational_number(q)) return false;
    out.multiples.emplace_back(i, GiNaC::ex_to<numeric>(q));
    rest -= q * s;
  }
  rest = rest.expand();
  if (has_constant(rest, model)) return false;
  out.rest = rest;
  if (rest.is_zero()) return true;
  return rational_number(rest / GiNaC::Pi);
}

void CoefficientField::collect_rest(const ex& rest) {
  if (rest.is_zero()) return;
  const numeric q = GiNaC::abs(GiNaC::ex_to<numeric>(rest / GiNaC::Pi));
  if (closed_form(q)) return;
  if (std::find(turns_.begin(), turns_.end(), q) == turns_.end()) turns_.push_back(q);
}

void CoefficientField::collect_degrees(const numeric& degrees) {
  collect_rest(degrees * GiNaC::Pi / 180);
}

void CoefficientField::collect(const ex& e, const Model& model) {
  if (is_trig(e)) {
    Argument a;
    if (!split(e.op(0), model, a)) {
      // cos(K*eps), or a number in radians (cos(1)): no base angle to write it through.
      const std::string text = to_model_syntax(e);
      if (std::find(opaque_.begin(), opaque_.end(), text) == opaque_.end()) opaque_.push_back(text);
      return;
    }
    for (const auto& [i, q] : a.multiples) constant_multiples_[i].push_back(q);
    collect_rest(a.rest);
    return;
  }
  if (GiNaC::is_a<GiNaC::function>(e) && has_constant(e, model)) {
    const std::string text = to_model_syntax(e);
    if (std::find(opaque_.begin(), opaque_.end(), text) == opaque_.end()) opaque_.push_back(text);
    return;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && has_constant(e.op(0), model) &&
      !(GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_integer())) {
    const std::string text = to_model_syntax(e);
    if (std::find(opaque_.begin(), opaque_.end(), text) == opaque_.end()) opaque_.push_back(text);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), model);
}

void CoefficientField::finalize(const Model& model) {
  model_ = &model;
  atoms_.clear();
  atom_of_constant_.clear();
  powers_.clear();
  for (const auto& [i, qs] : constant_multiples_) {
    numeric d = 1;
    for (const numeric& q : qs) d = GiNaC::lcm(d, q.denom());
    CircleAtom a;
    a.constant = i;
    a.divisor = d.to_int();
    const auto& c = model.constants[i];
    a.angle = c.symbol / d;
    a.name = c.name;
    a.tangent = symbol(d == 1 ? "w_" + c.name : "w_" + c.name + "_" + std::to_string(a.divisor));
    atom_of_constant_[i] = atoms_.size();
    atoms_.push_back(a);
  }
  // Numbers: the smallest first, so that a multiple finds its base; two numbers with a
  // rational ratio share their greatest common measure unless it has a closed form.
  std::vector<numeric> turns = turns_;
  std::sort(turns.begin(), turns.end(), [](const numeric& a, const numeric& b) { return a < b; });
  struct Base {
    numeric turns;
    numeric largest;
  };
  std::vector<Base> bases;
  for (const numeric& t : turns) {
    bool placed = false;
    for (auto& b : bases) {
      const numeric g = rational_gcd(b.turns, t);
      const numeric top = std::max(b.largest, t);
      if ((top / g).to_double() > kMaxMultiple) continue;
      if (g != b.turns && closed_form(g)) continue;
      b.turns = g;
      b.largest = top;
      placed = true;
      break;
    }
    if (!placed) bases.push_back({t, t});
  }
  for (const auto& b : bases) {
    CircleAtom a;
    a.turns = b.turns;
    a.angle = b.turns * GiNaC::Pi;
    const numeric deg = b.turns * 180;
    a.name = to_model_syntax(deg) + " deg";
    std::string tag = to_model_syntax(deg);
    for (char& ch : tag)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    a.tangent = symbol("t_" + tag);
    atoms_.push_back(a);
  }
}

GiNaC::realsymbol CoefficientField::symbol(const std::string& name) {
  auto it = symbols_.find(name);
  if (it == symbols_.end()) it = symbols_.emplace(name, GiNaC::realsymbol(name)).first;
  return it->second;
}

std::pair<ex, ex> CoefficientField::power_of(std::size_t atom, long k) const {
  auto it = powers_.find({atom, k});
  if (it == powers_.end()) it = powers_.emplace(std::make_pair(atom, k), tangent_harmonic(k, atoms_[atom].tangent)).first;
  return it->second;
}

std::pair<ex, ex> CoefficientField::cos_sin(const ex& arg) const {
  Argument a;
  if (!model_ || !split(arg, *model_, a)) return {GiNaC::cos(arg), GiNaC::sin(arg)};
  ex c = 1, s = 0;
  auto rotate = [&](const ex& ci, const ex& si) {
    const ex cn = c * ci - s * si, sn = s * ci + c * si;
    c = cn;
    s = sn;
  };
  if (!a.rest.is_zero()) {
    const numeric q = GiNaC::ex_to<numeric>(a.rest / GiNaC::Pi);
    std::optional<std::size_t> base;
    long k = 0;
    for (std::size_t i = 0; i < atoms_.size() && !base; ++i) {
      if (atoms_[i].constant) continue;
      const numeric m = q / atoms_[i].turns;
      if (m.is_integer()) {
        base = i;
        k = m.to_long();
      }
    }
    if (base) {
      auto [ci, si] = power_of(*base, std::labs(k));
      rotate(ci, k < 0 ? ex(-si) : si);
    } else {
      rotate(GiNaC::cos(a.rest), GiNaC::sin(a.rest));
    }
  }
  for (const auto& [i, q] : a.multiples) {
    auto it = atom_of_constant_.find(i);
    if (it == atom_of_constant_.end()) return {GiNaC::cos(arg), GiNaC::sin(arg)};
    const numeric m = q * atoms_[it->second].divisor;
    if (!m.is_integer()) return {GiNaC::cos(arg), GiNaC::sin(arg)};
    const long k = m.to_long();
    auto [ci, si] = power_of(it->second, std::labs(k));
    rotate(ci, k < 0 ? ex(-si) : si);
  }
  return {c, s};
}

bool CoefficientField::touches(const ex& e) const {
  if (atoms_.empty()) return false;
  return e.has(GiNaC::sin(GiNaC::wild())) || e.has(GiNaC::cos(GiNaC::wild())) ||
         e.has(GiNaC::tan(GiNaC::wild()));
}

ex CoefficientField::to_field(const ex& e) const {
  if (!touches(e)) return e;
  if (is_trig(e)) {
    const auto [c, s] = cos_sin(e.op(0));
    const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (n == "cos") return c;
    if (n == "sin") return s;
    return s / c;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    GiNaC::exvector terms;
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(to_field(e.op(i)));
    return GiNaC::add(terms);
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    GiNaC::exvector factors;
    for (std::size_t i = 0; i < e.nops(); ++i) factors.push_back(to_field(e.op(i)));
    return GiNaC::mul(factors);
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return GiNaC::pow(to_field(e.op(0)), e.op(1));
  return e;
}

}  // namespace harmonid::symbolic
