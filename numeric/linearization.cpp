#include "numeric/linearization.h"

#include <algorithm>
#include <cmath>

#include "symbolic/linearize.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

using GiNaC::ex;

LinearizationCheck check_linearization(const symbolic::Model& model,
                                       const std::map<std::string, double>& constants,
                                       const std::map<std::string, double>& fixed_deg,
                                       unsigned seed, std::size_t points) {
  LinearizationCheck out;
  out.points = points;
  out.derivative_points = std::min<std::size_t>(points, 8);
  Random gen(seed);
  symbolic::SymbolValues values;
  for (const auto& c : model.constants) values[c.symbol] = constants.at(c.name);
  bool any_typical = false;
  for (const auto& p : model.parameters) {
    values[p.symbol] = 0;
    if (p.typical)
      any_typical = true;
    else
      out.untypical.push_back(p.name);
  }
  if (any_typical)
    for (const auto& ch : model.channels) out.dropped.push_back(DroppedTerms{ch.name, 0, 0, ch.noise});

  // Every expression compiled once, evaluated at a vector of the symbols' values.
  for (const auto& a : model.angles) values[a.symbol] = 0;
  std::vector<GiNaC::ex> symbols;
  std::vector<double> v;
  for (const auto& [symbol, value] : values) symbols.push_back(symbol), v.push_back(value);
  const auto slot = [&](const GiNaC::ex& symbol) {
    return static_cast<std::size_t>(std::find_if(symbols.begin(), symbols.end(), [&](const GiNaC::ex& s) {
                                      return s.is_equal(symbol);
                                    }) - symbols.begin());
  };
  std::vector<std::size_t> angle_slot, parameter_slot;
  for (const auto& a : model.angles) angle_slot.push_back(slot(a.symbol));
  for (const auto& p : model.parameters) parameter_slot.push_back(slot(p.symbol));
  std::vector<symbolic::CompiledExpression> exact, linear;
  for (const auto& ch : model.channels) {
    exact.emplace_back(ch.exact, symbols);
    linear.emplace_back(ch.expression, symbols);
  }
  const auto zero_parameters = [&] {
    for (std::size_t s : parameter_slot) v[s] = 0;
  };

  constexpr double h = 1e-5;
  // Central differences cost two exact evaluations per parameter: a few positions suffice.
  const std::size_t derivative_points = std::min<std::size_t>(points, 8);
  for (std::size_t k = 0; k < points; ++k) {
    for (std::size_t i = 0; i < model.angles.size(); ++i) {
      const auto& a = model.angles[i];
      const auto it = a.fixed ? fixed_deg.find(a.name) : fixed_deg.end();
      const double deg = it != fixed_deg.end() ? it->second
                                               : a.min_deg + (a.max_deg - a.min_deg) * gen.uniform();
      v[angle_slot[i]] = deg * M_PI / 180.0;
    }
    for (std::size_t c = 0; c < model.channels.size(); ++c) {
      zero_parameters();
      const double f0 = exact[c](v);
      for (std::size_t p = 0; p < model.parameters.size(); ++p) {
        if (k >= derivative_points) break;
        const std::size_t s = parameter_slot[p];
        v[s] = h;
        const double plus = exact[c](v);
        const double lin = linear[c](v);
        v[s] = -h;
        const double minus = exact[c](v);
        v[s] = 0;
        const double coefficient = (lin - f0) / h;
        const double fd = (plus - minus) / (2 * h);
        const double err = std::abs(fd - coefficient) / (1 + std::abs(f0) + std::abs(coefficient));
        // A value that is not finite (a root of a negative number) fails the check.
        out.derivative_error = std::isfinite(err) ? std::max(out.derivative_error, err) : INFINITY;
      }
      if (!any_typical) continue;
      for (std::size_t p = 0; p < model.parameters.size(); ++p) {
        const auto& typical = model.parameters[p].typical;
        v[parameter_slot[p]] = typical ? (gen.below(2) == 1 ? 1 : -1) * *typical : 0.0;
      }
      const double exact_value = exact[c](v);
      const double lin = linear[c](v);
      zero_parameters();
      const double known = linear[c](v);
      auto& d = out.dropped[c];
      d.max_dropped = std::max(d.max_dropped, std::abs(exact_value - lin));
      d.max_linear = std::max(d.max_linear, std::abs(lin - known));
    }
  }
  out.derivatives_agree = out.derivative_error < 1e-6;
  return out;
}

}  // namespace harmonid::numeric
