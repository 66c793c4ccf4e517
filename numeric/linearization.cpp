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

  constexpr double h = 1e-5;
  // Central differences cost two exact evaluations per parameter: a few positions suffice.
  const std::size_t derivative_points = std::min<std::size_t>(points, 8);
  for (std::size_t k = 0; k < points; ++k) {
    for (const auto& a : model.angles) {
      const auto it = a.fixed ? fixed_deg.find(a.name) : fixed_deg.end();
      const double deg = it != fixed_deg.end() ? it->second
                                               : a.min_deg + (a.max_deg - a.min_deg) * gen.uniform();
      values[a.symbol] = deg * M_PI / 180.0;
    }
    for (std::size_t c = 0; c < model.channels.size(); ++c) {
      const auto& ch = model.channels[c];
      for (const auto& p : model.parameters) values[p.symbol] = 0;
      const double f0 = symbolic::evaluate_double(ch.exact, values);
      for (const auto& p : model.parameters) {
        if (k >= derivative_points) break;
        values[p.symbol] = h;
        const double plus = symbolic::evaluate_double(ch.exact, values);
        const double lin = symbolic::evaluate_double(ch.expression, values);
        values[p.symbol] = -h;
        const double minus = symbolic::evaluate_double(ch.exact, values);
        values[p.symbol] = 0;
        const double coefficient = (lin - f0) / h;
        const double fd = (plus - minus) / (2 * h);
        const double err = std::abs(fd - coefficient) / (1 + std::abs(f0) + std::abs(coefficient));
        // A value that is not finite (a root of a negative number) fails the check.
        out.derivative_error = std::isfinite(err) ? std::max(out.derivative_error, err) : INFINITY;
      }
      if (!any_typical) continue;
      for (const auto& p : model.parameters)
        values[p.symbol] = p.typical ? (gen.below(2) == 1 ? 1 : -1) * *p.typical : 0.0;
      const double exact = symbolic::evaluate_double(ch.exact, values);
      const double lin = symbolic::evaluate_double(ch.expression, values);
      for (const auto& p : model.parameters) values[p.symbol] = 0;
      const double known = symbolic::evaluate_double(ch.expression, values);
      auto& d = out.dropped[c];
      d.max_dropped = std::max(d.max_dropped, std::abs(exact - lin));
      d.max_linear = std::max(d.max_linear, std::abs(lin - known));
    }
  }
  out.derivatives_agree = out.derivative_error < 1e-6;
  return out;
}

}  // namespace harmonid::numeric
