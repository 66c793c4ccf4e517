#include "reports/format.h"

#include <fmt/format.h>

#include <cmath>

#include "symbolic/printing.h"

namespace harmonid::reports {

using symbolic::to_model_syntax;

const TermStyle& model_style() {
  static const TermStyle style{[](const GiNaC::ex& e) { return to_model_syntax(e); }, "*", "(", ")"};
  return style;
}

std::string term_text(const GiNaC::ex& coef, const std::string& factor, const TermStyle& style) {
  if (factor.empty()) return style.print(coef);
  if (coef.is_equal(1)) return factor;
  if (coef.is_equal(-1)) return "-" + factor;
  const std::string c = style.print(coef);
  if (GiNaC::is_a<GiNaC::add>(coef)) return style.open + c + style.close + style.mul + factor;
  return c + style.mul + factor;
}

void append_term(std::string& sum, const std::string& term) {
  if (sum.empty())
    sum = term;
  else if (!term.empty() && term[0] == '-')
    sum += " - " + term.substr(1);
  else
    sum += " + " + term;
}

std::string combination_text(const symbolic::Model& m, const symbolic::Combination& c) {
  std::string s;
  for (const auto& [q, coef] : c.terms) append_term(s, term_text(coef, m.parameters[q].name, model_style()));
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
