#include "reports/format.h"

#include <fmt/format.h>

#include <algorithm>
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

std::string list_text(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string and_list(const std::vector<std::string>& v, const std::string& last) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += i + 1 == v.size() ? last : ", ";
    s += v[i];
  }
  return s;
}

std::string short_number(double v) { return std::isnan(v) ? "-" : fmt::format("{:.6g}", v); }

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

std::string grid_size_text(const std::vector<int>& sizes, const std::string& times) {
  std::string s;
  for (int n : sizes) s += (s.empty() ? "" : times) + std::to_string(n);
  return s;
}

namespace {

std::string plural(std::size_t n, const std::string& word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string angle_list(const symbolic::Analysis& a, const std::vector<std::size_t>& program_indices,
                       bool complement) {
  const std::vector<std::string> names = program_angle_names(a);
  std::vector<std::string> v;
  for (std::size_t j = 0; j < names.size(); ++j) {
    const bool in = std::find(program_indices.begin(), program_indices.end(), j) != program_indices.end();
    if (in != complement) v.push_back(names[j]);
  }
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
  return s;
}

// " (channels F_X, F_Y)" when the block that falls short is not the whole model.
std::string block_text(const symbolic::Analysis& a, const symbolic::GridShortfall& s) {
  if (s.channels.size() == a.model->channels.size()) return "";
  std::string c;
  for (std::size_t ch : s.channels) c += (c.empty() ? "" : ", ") + a.model->channels[ch].name;
  return fmt::format(" of the parameters of {} {}", s.channels.size() == 1 ? "channel" : "channels", c);
}

}  // namespace

std::string shortfall_text(const symbolic::Analysis& a, const symbolic::GridShortfall& s) {
  using Proof = symbolic::GridShortfall::Proof;
  const std::vector<std::string> names = program_angle_names(a);
  const std::size_t k = names.size();
  switch (s.proof) {
    case Proof::counting: {
      const std::string spanning = s.at_most < s.combinations * s.groups ? ", some spanning fewer" : "";
      if (s.counted.size() == k)
        return fmt::format("{} x {} give at most {} of the {} directions{}{}", plural(s.combinations, "position"),
                           plural(s.groups, "channel"), s.at_most, s.needed, block_text(a, s), spanning);
      return fmt::format("with {} of the values of {} (the other angles over their continuum), {} of a "
                         "channel and a harmonic of {} give at most {} of the {} directions{}{}",
                         plural(s.combinations, "combination"), angle_list(a, s.counted, false),
                         plural(s.groups, "pair"), angle_list(a, s.counted, true), s.at_most, s.needed,
                         block_text(a, s), spanning);
    }
    case Proof::per_angle: {
      const auto& mv = a.grid.per_angle[s.angle];
      return fmt::format("{} values of {}, fewer than the {} it needs whatever the other angles ({})",
                         s.sizes[s.angle], names[s.angle], s.lower_bound,
                         mv.exact_bound ? "proved by an exact rank" : "proved by its functions");
    }
    case Proof::exact:
      if (s.counted.size() == k)
        return fmt::format("the exact rank of every grid of this size (the values as indeterminates) is at "
                           "most {} of {}{}",
                           s.at_most, s.needed, block_text(a, s));
      return fmt::format("with the values of {} as indeterminates and the other angles over their continuum, "
                         "the exact rank is {} of {}{}",
                         angle_list(a, s.counted, false), s.at_most, s.needed, block_text(a, s));
    case Proof::values:
      if (s.groups > 0)
        return fmt::format("for each of the {} of {} of the values of {}, this grid is proved short on the copies "
                           "of the channels (by the proofs of its own grid search){}",
                           plural(s.combinations, "choice"), s.sizes[s.angle], names[s.angle],
                           s.groups == s.combinations
                               ? std::string()
                               : fmt::format(", or the choice alone has exact rank at most {} of {}", s.at_most, s.needed));
      return fmt::format("every choice of {} of the values of {} ({}, the other angles over their continuum) has "
                         "exact rank at most {} of {}",
                         s.sizes[s.angle], names[s.angle], plural(s.combinations, "choice"), s.at_most, s.needed);
    case Proof::none:
      break;
  }
  return fmt::format("rank {} of {} at random grids of this size, not proved for every grid", s.rank_seen,
                     a.identifiability.rank);
}

std::string minimal_grids_text(const symbolic::Analysis& a) {
  const auto& g = a.grid;
  std::string s;
  for (std::size_t i = 0; i < g.minimal.size(); ++i)
    s += (i == 0 ? "" : i + 1 == g.minimal.size() ? " or " : ", ") + grid_size_text(g.minimal[i].sizes);
  std::vector<std::vector<int>> seen;
  for (const auto& mg : g.minimal)
    for (const auto& sf : mg.smaller) {
      if (std::find(seen.begin(), seen.end(), sf.sizes) != seen.end()) continue;
      seen.push_back(sf.sizes);
      s += fmt::format("; {} {}: {}", grid_size_text(sf.sizes), sf.proved() ? "is not enough" : "falls short",
                       shortfall_text(a, sf));
    }
  return s;
}

}  // namespace harmonid::reports
