#include "reports/text.h"

#include <fmt/format.h>

#include <algorithm>

#include "reports/checks.h"
#include "reports/format.h"
#include "reports/notes.h"
#include "symbolic/plural.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

using symbolic::harmonic_name;
using symbolic::harmonic_term;
using symbolic::to_model_syntax;

namespace {

std::string regressor_text(const symbolic::Analysis& a, std::size_t q, std::size_t channel) {
  const std::vector<std::string> names = program_angle_names(a);
  std::string s;
  for (const auto& t : a.parameters[q].harmonics) {
    if (t.channel != channel) continue;
    const std::string term = harmonic_term(t.key, names);
    append_term(s, term_text(t.coefficient, term == "1" ? "" : term, model_style()));
  }
  return s.empty() ? "0" : s;
}


std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace

std::string analysis_text(const symbolic::Analysis& a, const numeric::NumericChecks* checks) {
  const symbolic::Model& m = *a.model;
  const auto& p = a.problem;
  const auto& id = a.identifiability;
  const std::vector<std::string> names = program_angle_names(a);
  std::string o;
  auto line = [&](const std::string& s) { o += s + "\n"; };

  line(fmt::format("Model {}{}", m.name, m.title.empty() ? "" : ": " + m.title));
  if (!m.source.empty()) line("Source: " + m.source);
  std::vector<std::string> fixed;
  for (const auto& [j, v] : p.fixed)
    fixed.push_back(fmt::format("{} = {} deg{}", m.angles[j].name, degrees_text(v.degrees),
                                v.approximated ? " (to 1e-12 rad)" : ""));
  for (std::size_t j : p.free_fixed) fixed.push_back(m.angles[j].name + " left symbolic");
  line(fmt::format("Program angles: {}{}", names.empty() ? "none" : and_list(names, ", "),
                   fixed.empty() ? "" : "; fixed: " + and_list(fixed, ", ")));
  if (const auto d = m.discrete_angle()) {
    std::vector<std::string> v;
    for (double x : m.angles[*d].values_deg) v.push_back(degrees_text(x));
    line(fmt::format("Discrete angle {}: values {} deg; a position takes one of them and measures that "
                     "value's copy of each channel ({} channels of {} per position)",
                     m.angles[*d].name, and_list(v, ", "), m.channels_per_position(), m.channels.size()));
  }
  std::vector<std::string> interest;
  for (const auto& q : m.parameters)
    if (q.interest) interest.push_back(q.name);
  line(fmt::format("Parameters: {} ({} of interest: {})", m.parameters.size(), interest.size(),
                   and_list(interest, ", ")));
  if (m.linearize)
    line("Linearized: each channel is the first-order expansion of its exact measurement in all "
         "parameters about zero");

  // Regressors.
  std::size_t width = 4;
  for (const auto& q : m.parameters) width = std::max(width, q.name.size());
  for (std::size_t ch = 0; ch < m.channels.size(); ++ch) {
    line("");
    line(fmt::format("Regressors of {} in harmonic normal form", m.channels[ch].name));
    for (std::size_t q = 0; q < m.parameters.size(); ++q)
      line(fmt::format("  {:<{}}  {}", m.parameters[q].name, width, regressor_text(a, q, ch)));
  }

  // Modulation table and statements.
  line("");
  line("Modulation (x: the angle's harmonics occur in the regressor)");
  std::vector<std::size_t> cols = p.program;
  cols.insert(cols.end(), p.free_fixed.begin(), p.free_fixed.end());
  std::sort(cols.begin(), cols.end());
  std::string head = fmt::format("  {:<{}}", "", width);
  for (std::size_t j : cols) head += fmt::format("  {:^{}}", m.angles[j].name, std::max<std::size_t>(3, m.angles[j].name.size()));
  line(head);
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    std::string row = fmt::format("  {:<{}}", m.parameters[q].name, width);
    for (std::size_t j : cols) {
      const auto& mod = a.parameters[q].modulated_by;
      const bool x = std::find(mod.begin(), mod.end(), j) != mod.end();
      row += fmt::format("  {:^{}}", x ? "x" : ".", std::max<std::size_t>(3, m.angles[j].name.size()));
    }
    line(row);
  }
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    std::vector<std::string> by;
    for (std::size_t j : a.parameters[q].modulated_by) by.push_back(m.angles[j].name);
    const bool zero = a.parameters[q].harmonics.empty();
    if (zero)
      line(fmt::format("  {} does not enter the measurements", m.parameters[q].name));
    else if (by.empty())
      line(fmt::format("  {} is not modulated", m.parameters[q].name));
    else
      line(fmt::format("  {} is modulated {}by {}", m.parameters[q].name, by.size() == 1 ? "only " : "",
                       and_list(by)));
  }

  // Blocks.
  line("");
  if (!a.blocks.empty() && a.blocks[0].angle) {
    const std::string angle = m.angles[*a.blocks[0].angle].name;
    line(fmt::format("Blocks by frequency separation in {} ({})", angle,
                     count_en(a.blocks.size(), "block", "blocks")));
    for (std::size_t b = 0; b < a.blocks.size(); ++b)
      line(fmt::format("  block {}: [{}]  through {}", b, names_text(m, a.blocks[b].parameters),
                       harmonics_text(a.blocks[b].harmonics, angle)));
  } else {
    line("Blocks: none (no program angle separates the parameters)");
  }

  // Identifiability.
  line("");
  line("Identifiability over the continuum of positions");
  line(fmt::format("  rank {} of {}; the integral (Gramian) criterion gives rank {}{}", id.rank,
                   m.parameters.size(), a.gramian.rank,
                   a.gramian.rank == id.rank ? " (agrees)" : " (DISAGREES)"));
  std::vector<std::size_t> yes, no;
  for (std::size_t q = 0; q < m.parameters.size(); ++q) (id.identifiable[q] ? yes : no).push_back(q);
  line("  identifiable: " + (yes.empty() ? std::string("none") : names_text(m, yes)));
  line("  not identifiable: " + (no.empty() ? std::string("none") : names_text(m, no)));
  if (!id.null_space.empty()) {
    line(id.null_space.size() == 1 ? "  hidden direction (a basis of the null space):"
                                   : "  hidden directions (a basis of the null space):");
    for (const auto& v : id.null_space) line("    " + combination_text(m, v));
  }
  if (!id.combinations.empty()) {
    line(id.combinations.size() == 1 ? "  identifiable combination of the unidentifiable parameters:"
                                     : "  identifiable combinations of the unidentifiable parameters:");
    for (const auto& c : id.combinations) line("    " + combination_text(m, c));
  }
  if (id.degenerate_when.empty()) {
    line("  no factor of the constants lowers the rank");
  } else {
    line(id.degenerate_when.size() == 1 ? "  the rank holds unless this vanishes:"
                                        : "  the rank holds unless one of these vanishes:");
    for (const auto& c : id.degenerate_when) {
      std::string meaning;
      if (auto k = m.find_constant(to_model_syntax(c.factor)))
        if (!m.constants[*k].description.empty()) meaning = " (" + m.constants[*k].description + ")";
      if (meaning.empty() && !c.at_degrees.empty()) {
        std::vector<std::string> at;
        for (double d : c.at_degrees) at.push_back(degrees_text(d));
        meaning = " (" + to_model_syntax(c.angle) + " = " + list_text(at) + " deg)";
      }
      line(fmt::format("    {}{}: rank {}", to_model_syntax(c.factor), meaning, c.rank_when_zero));
    }
  }
  for (const auto& c : id.joint_conditions) {
    std::vector<std::string> fs;
    for (const auto& f : c.factors) fs.push_back(to_model_syntax(f) + " = 0");
    line(fmt::format("    jointly, {}: rank {}", and_list(fs), c.rank_when_zero));
  }
  for (const auto& n : id.notes) line("  note: " + note_text(Lang::En, n, m));
  line(std::string("  parameters of interest: ") +
       (a.interest_identifiable ? "all identifiable" : "NOT all identifiable"));

  // Invariance.
  for (const auto& v : a.invariance) {
    const std::string angle = m.angles[v.angle].name;
    if (v.generic) {
      line(fmt::format("  {}: the parameters of interest are identifiable for generic {}", angle, angle));
      continue;
    }
    std::vector<std::string> vals;
    for (const auto& x : v.values) vals.push_back(degrees_text(x.degrees));
    line("");
    line("Invariance");
    if (!vals.empty())
      line(fmt::format("  every parameter of interest is identifiable at {} = {} deg", angle,
                       and_list(vals)));
    for (const auto& ic : v.conditions) {
      std::vector<std::string> ds;
      for (double d : ic.degrees) ds.push_back(degrees_text(d));
      // Known values without a real zero say so: the closed form alone would read as a value.
      const std::string at = !ds.empty() ? fmt::format(" ({} = {} deg at the constants' values)", angle, and_list(ds))
                             : ic.at_values ? fmt::format(" (no real {} at the constants' values)", angle)
                                            : "";
      line(fmt::format("  every parameter of interest is identifiable where {} = 0{}{}", to_model_syntax(ic.factor),
                       ic.closed_form.empty() ? "" : ": " + ic.closed_form, at));
    }
    if (vals.empty() && v.conditions.empty())
      line(v.none_proved
               ? fmt::format("  no value of {} makes every parameter of interest identifiable (proved)", angle)
               : fmt::format("  no value of {} was found that makes every parameter of interest "
                             "identifiable; some could not be decided (see the notes)", angle));
    for (const auto& n : v.notes) line("  note: " + note_text(Lang::En, n, m));
    for (std::size_t i = 0; i < v.effects.size() && i < v.values.size(); ++i) {
      const auto& e = v.effects[i];
      const std::string at = fmt::format("{} = {}", angle, degrees_text(v.values[i].degrees));
      if (!e.vanishing.empty()) {
        std::vector<std::string> ps;
        for (std::size_t q : e.vanishing) ps.push_back(m.parameters[q].name);
        line(fmt::format("  at {}: the regressors of {} vanish (they do not enter the measurements)", at,
                         and_list(ps, ", ")));
      }
      for (std::size_t ch = 0; ch < e.channels.size(); ++ch) {
        const auto& c = e.channels[ch];
        const std::string y = m.channels[ch].name;
        if (!c.known_slope_at.is_zero()) {
          line(fmt::format("  at {}: d{}/d{} = {} (the known term's slope): an error in setting {} enters {} "
                           "at first order", at, y, angle, to_model_syntax(c.known_slope_at), angle, y));
          continue;
        }
        std::string rhs;
        std::vector<std::string> terms;
        for (const auto& [q, h] : c.slopes_at)
          terms.push_back(GiNaC::is_a<GiNaC::add>(h) ? "(" + to_model_syntax(h) + ")*" + m.parameters[q].name
                                                     : to_model_syntax(h * m.parameters[q].symbol));
        if (!terms.empty()) rhs = "d" + angle + "*(" + join(terms, " + ") + ")";
        if (!c.known_curvature_at.is_zero())
          rhs += (rhs.empty() ? "" : " + ") + fmt::format("d{}^2/2*({})", angle, to_model_syntax(c.known_curvature_at));
        // "+ -" as "-"
        for (std::size_t at_minus; (at_minus = rhs.find("+ -")) != std::string::npos;) rhs.replace(at_minus, 3, "- ");
        line(fmt::format("  at {}: the known term of {} is stationary in {}: an error d{} in setting it enters at "
                         "second order only, d{} = {}{}", at, y, angle, angle, y, rhs.empty() ? "" : rhs + " + ",
                         fmt::format("O(d{}^2*x, d{}^3)", angle, angle)));
      }
    }
  }

  // Grid programs.
  if (!a.grid.per_angle.empty()) {
    line("");
    line("Grid programs: fewest distinct values of each program angle");
    for (std::size_t jj = 0; jj < a.grid.per_angle.size(); ++jj) {
      const auto& mv = a.grid.per_angle[jj];
      const std::string angle = m.angles[mv.angle].name;
      std::vector<std::string> through;
      std::size_t k = 0;
      for (std::size_t i = 0; i < p.program.size(); ++i) {
        if (i == jj) continue;
        if (k < mv.witness_other.size()) {
          const int h = mv.witness_other[k++];
          if (m.angles[p.program[i]].discrete()) continue;  // its values are the channels' copies
          through.push_back(h == 0 ? "constant in " + names[i] : "in " + harmonic_name(h, names[i]));
        }
      }
      line(fmt::format("  {}: {}{}", angle, mv.minimum, mv.certified ? " (proved minimal)" : ""));
      if (mv.discrete) {
        if (mv.lower_bound > 1)
          line(fmt::format("    at least {}: every choice of {} of its {} values (the other angles over their "
                           "continuum) has exact rank at most {}, below {}",
                           mv.lower_bound, mv.lower_bound - 1, m.angles[mv.angle].values_deg.size(),
                           mv.short_rank, id.rank));
      } else if (mv.exact_bound) {
        line(fmt::format("    at least {}: with {} values of {} as indeterminates (the other angles over "
                         "their continuum) the exact rank is below {}",
                         mv.lower_bound, mv.lower_bound - 1, angle, id.rank));
      } else if (mv.lower_bound > 1 && !mv.witness_parameters.empty()) {
        std::vector<std::string> fs;
        for (int h : mv.witness_harmonics) fs.push_back(harmonic_name(h, angle));
        line(fmt::format("    at least {}: the terms of {}{} carry {} of {} alone "
                         "(through {}; {} {}); fewer values cannot separate them",
                         mv.lower_bound, m.channels[mv.witness_channel].name,
                         through.empty() ? std::string("") : " " + and_list(through),
                         count_en(static_cast<unsigned>(mv.lower_bound), "function", "functions"), angle,
                         and_list(fs, ", "), english_form(mv.witness_parameters.size(), "parameter", "parameters"),
                         names_text(m, mv.witness_parameters)));
      }
      std::vector<std::string> w;
      for (double d : mv.witness_degrees) w.push_back(fmt::format("{:.2f}", d));
      if (!w.empty())
        line(fmt::format("    {} {}: exact rank {} with {} = {} deg", mv.minimum,
                         english_form(static_cast<unsigned>(mv.minimum), "value suffices", "values suffice"), id.rank, angle,
                         and_list(w, ", ")));
    }
    std::vector<int> minima;
    for (const auto& mv : a.grid.per_angle) minima.push_back(mv.minimum);
    const auto& js = a.grid.joint_shortfall;
    line(fmt::format("  the grid of these counts together ({}): {}", grid_size_text(minima),
                     a.grid.joint ? "full rank (exact, at a witness grid)"
                     : js.sizes.empty() ? "NOT shown to have full rank"
                     : js.proved()      ? "not enough: " + shortfall_text(a, js)
                                        : "NOT shown to have full rank: " + shortfall_text(a, js)));
    if (!a.grid.minimal.empty()) {
      line("");
      line(fmt::format("Grid programs: fewest values of all program angles together ({})", join(names, " x ")));
      line("  " + minimal_grids_text(a));
      for (const auto& mg : a.grid.minimal) {
        std::vector<std::string> w;
        for (std::size_t jj = 0; jj < mg.witness.size() && jj < names.size(); ++jj) {
          std::vector<std::string> d;
          for (double x : mg.witness[jj]) d.push_back(fmt::format("{:.2f}", x));
          w.push_back(names[jj] + " = " + and_list(d, ", "));
        }
        line(fmt::format("  {} ({} positions){}: exact rank {} with {} deg{}{}", grid_size_text(mg.sizes),
                         mg.positions,
                         mg.smaller.empty()    ? ""
                         : mg.proved_minimal ? ", proved minimal"
                                             : ", minimality NOT proved",
                         id.rank, join(w, "; "), mg.equally_spaced ? " (equally spaced)" : "",
                         mg.condition > 0 ? fmt::format(", condition number {:.3g}", mg.condition) : ""));
      }
    }
    if (!a.grid.search_complete && !a.grid.search_note.empty())
      line("  the search of grid sizes is incomplete: " + a.grid.search_note);
  }

  if (checks) {
    line("");
    std::vector<std::string> vals;
    for (const auto& [n, v] : checks->fixed_angles) vals.push_back(fmt::format("{} = {:.4f} deg", n, v));
    line(fmt::format("Checked numerically (seed {}{})", checks->seed,
                     vals.empty() ? "" : "; " + and_list(vals, ", ")));
    for (const auto& c : checks->checks)
      line(fmt::format("  [{}] {}: {}", c.passed ? "ok" : c.undecided ? "undecided" : "FAILED", check_name(c),
                       check_detail(c)));
    if (!checks->all_passed()) line("  THE SYMBOLIC AND NUMERIC RESULTS DISAGREE");
    else if (checks->undecided())
      line(fmt::format("  {} check{} undecided in floating point (no disagreement)", checks->undecided(),
                       checks->undecided() == 1 ? "" : "s"));
    if (checks->linearization && !checks->linearization->dropped.empty()) {
      const auto& l = *checks->linearization;
      line("");
      line(fmt::format("Terms dropped by the linearization, parameters at +-their typical "
                       "magnitudes ({}):", count_en(l.points, "random position", "random positions")));
      for (const auto& d : l.dropped)
        line(fmt::format("  {}: largest dropped {:.3g}, largest first-order part {:.3g}{}", d.channel,
                         d.max_dropped, d.max_linear,
                         d.noise ? fmt::format(", noise {:.3g} ({:.2g} of it)", *d.noise,
                                               d.max_dropped / *d.noise)
                                 : std::string()));
      if (!l.untypical.empty())
        line("  without a typical magnitude (taken as 0): " + and_list(l.untypical, ", "));
    }
  }

  line("");
  line(fmt::format("Verdict: {} of {} identifiable; parameters of interest {}.{}", yes.size(),
                   count_en(m.parameters.size(), "parameter", "parameters"),
                   a.interest_identifiable ? "identifiable" : "NOT identifiable",
                   id.exact ? "" : " NOT EXACT: see the notes (some conclusions could not be decided)."));
  return o;
}

}  // namespace harmonid::reports
