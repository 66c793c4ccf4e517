#include "reports/format.h"

#include <fmt/format.h>

#include <cmath>

#include "symbolic/printing.h"

namespace harmonid::reports {

using symbolic::to_model_syntax;

std::string combination_text(const symbolic::Model& m, const symbolic::Combination& c) {
  std::string s;
  for (const auto& [q, coef] : c.terms) {
    const std::string name = m.parameters[q].name;
    std::string t;
    const GiNaC::ex e = coef;
    if (e.is_equal(1)) {
      t = name;
    } else if (e.is_equal(-1)) {
      t = "-" + name;
    } else {
      std::string cs = to_model_syntax(e);
      const bool sum = GiNaC::is_a<GiNaC::add>(e);
      t = sum ? "(" + cs + ")*" + name : cs + "*" + name;
    }
    if (s.empty())
      s = t;
    else if (t[0] == '-')
      s += " - " + t.substr(1);
    else
      s += " + " + t;
  }
  return s.empty() ? "0" : s;
}

std::vector<std::string> program_angle_names(const symbolic::Analysis& a) {
  std::vector<std::string> out;
  for (std::size_t j : a.problem.program) out.push_back(a.model->angles[j].name);
  return out;
}

double clean_degrees(double d) {
  const double r = std::round(d);
  if (std::fabs(d - r) < 1e-9) return r == -0.0 ? 0.0 : r;
  return std::round(d * 1e9) / 1e9;
}

std::string degrees_text(double d) { return fmt::format("{:g}", clean_degrees(d)); }

std::string harmonics_text(const std::vector<int>& hs, const std::string& angle) {
  std::string s;
  for (int h : hs) s += (s.empty() ? "" : ", ") + symbolic::harmonic_name(h, angle);
  return s;
}

std::string names_text(const symbolic::Model& m, const std::vector<std::size_t>& qs) {
  std::string s;
  for (std::size_t q : qs) s += (s.empty() ? "" : ", ") + m.parameters[q].name;
  return s;
}

}  // namespace harmonid::reports
