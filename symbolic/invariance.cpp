#include "symbolic/invariance.h"

#include <algorithm>
#include <cmath>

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

bool interest_identifiable(const Problem& p, const Identifiability& id) {
  for (std::size_t q = 0; q < p.parameter_count(); ++q)
    if (p.model->parameters[q].interest && !id.identifiable[q]) return false;
  return true;
}

std::vector<Invariance> invariance(const Problem& p, const CoefficientMatrix& c,
                                   const Identifiability& id) {
  std::vector<Invariance> out;
  const std::size_t np = p.parameter_count();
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
    bool hopeless = false;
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
        bool only_u = true;
        for (const ex& s : symbols)
          if (!s.is_equal(u) && f.has(s)) only_u = false;
        if (!only_u || !f.has(u)) continue;
        if (f.degree(u) != 1) {
          inv.notes.push_back("the values where " + to_model_syntax(field_to_trig(f, p)) +
                              " = 0 were not checked (irrational)");
          continue;
        }
        const ex root = GiNaC::normal(-f.coeff(u, 0) / f.coeff(u, 1));
        if (!GiNaC::is_a<GiNaC::numeric>(root)) continue;
        const auto r = GiNaC::ex_to<GiNaC::numeric>(root);
        if (std::find(candidates.begin(), candidates.end(), r) == candidates.end())
          candidates.push_back(r);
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
    }
    out.push_back(inv);
  }
  return out;
}

}  // namespace harmonid::symbolic
