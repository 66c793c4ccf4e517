#include "reports/latex_programs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/format.h"
#include "reports/latex_math.h"

namespace harmonid::reports {

namespace {

using numeric::CriterionKind;
using numeric::DesignSetup;
using numeric::ExactDesign;

template <class... Args>
std::string say(Lang lang, const std::string& key, Args&&... args) {
  return fmt::format(fmt::runtime(tr(lang, key)), std::forward<Args>(args)...);
}

// A positive number to 3 significant digits, in plain decimal notation for the tables.
std::string number3(double x) {
  if (!std::isfinite(x)) return "---";
  const double a = std::fabs(x);
  if (a == 0) return "0";
  const int digits = std::max(0, 2 - static_cast<int>(std::floor(std::log10(a))));
  return fmt::format("{:.{}f}", x, std::min(digits, 12));
}

std::string ratio_text(double x) { return std::isfinite(x) && x > 0 ? fmt::format("{:.4f}", x) : "---"; }

std::string criterion_key(CriterionKind k) {
  switch (k) {
    case CriterionKind::D: return "crit.D";
    case CriterionKind::Ds: return "crit.Ds";
    case CriterionKind::A: return "crit.A";
    case CriterionKind::E: return "crit.E";
    case CriterionKind::Minimax: return "crit.minimax";
  }
  return "crit.D";
}

class Writer {
 public:
  Writer(const numeric::ProgramStudy& st, const LatexOptions& o)
      : st_(st), s_(st.compare_setup), m_(s_.model()), L_(o.lang), o_(o), tex_(tex_names(m_)) {}

  LatexSection section() {
    LatexSection out;
    out.title = tr(L_, "s.programs");
    std::string& b = out.body;
    if (o_.explain) b += say(L_, "explain.programs") + "\n\n";
    b += intro();
    b += criteria_tables();
    b += study();
    return out;
  }

 private:
  const numeric::ProgramStudy& st_;
  const DesignSetup& s_;
  const symbolic::Model& m_;
  Lang L_;
  const LatexOptions& o_;
  TexNames tex_;

  std::string criterion_tex(CriterionKind k) const {
    switch (k) {
      case CriterionKind::D: return "$D$";
      case CriterionKind::Ds: return "$D_s$";
      case CriterionKind::A: return "$A$";
      case CriterionKind::E: return "$E$";
      case CriterionKind::Minimax: return tr(L_, "crit.minimax.name");
    }
    return "";
  }

  std::string param(std::size_t q) const { return "$" + tex_.at(m_.parameters[q].name) + "$"; }
  // Numbers with the report's decimal sign.
  std::string ratio(double x) const { return decimal_comma(L_, ratio_text(x)); }
  std::string degrees(double d) const { return decimal_comma(L_, degrees_text(d)); }
  std::string angle_tex(const std::string& name) const { return tex_.at(name); }

  std::string list(const std::vector<std::string>& v) const {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += i + 1 == v.size() ? " " + tr(L_, "and") + " " : ", ";
      s += v[i];
    }
    return s;
  }

  std::string coordinate(const numeric::Coordinate& c) const {
    if (c.parameter) return param(*c.parameter);
    const auto& comb = s_.analysis->identifiability.combinations[*c.combination];
    std::string f;
    const TermStyle style{[this](const GiNaC::ex& e) { return latex_math(e, tex_); }, "\\,", "\\left(", "\\right)"};
    for (const auto& [q, coef] : comb.terms) append_term(f, term_text(coef, tex_.at(m_.parameters[q].name), style));
    return "$" + f + "$";
  }

  std::string fixed_text() const {
    std::vector<std::string> v;
    for (const auto& [j, val] : s_.analysis->problem.fixed)
      v.push_back("$" + angle_tex(m_.angles[j].name) + " = " + degrees(val.degrees) + "^\\circ$");
    return list(v);
  }

  std::string noise_text() const {
    std::vector<std::string> v;
    for (std::size_t c = 0; c < s_.noise.size(); ++c) {
      const auto& ch = m_.channels[c];
      v.push_back(numbers_tex(L_, fmt::format("$\\sigma = {:g}$", s_.noise[c]), true) + (s_.noise.size() > 1 ? " (" + escape_text(ch.name) + ")" : "") +
                  (ch.noise ? "" : " " + tr(L_, "prog.noise_none")));
    }
    return list(v);
  }

  std::string counts_tex(const std::vector<std::size_t>& counts) const {
    std::string s;
    for (std::size_t k : counts) s += (s.empty() ? "" : "\\times ") + std::to_string(k);
    return "$" + s + "$";
  }

  std::string intro() const {
    std::vector<std::string> coords, hidden;
    for (const auto& c : s_.coordinates) coords.push_back(coordinate(c));
    for (std::size_t q = 0; q < m_.parameters.size(); ++q)
      if (!s_.analysis->identifiability.identifiable[q]) hidden.push_back(param(q));
    std::string fixed = fixed_text();
    if (!s_.fixed_by_invariance.empty()) fixed += tr(L_, "prog.by_invariance");
    std::string s =
        say(L_, "prog.intro", fixed.empty() ? tr(L_, "prog.no_fixed") : fixed,
            count(L_, "identifiable coordinate.acc", s_.coordinates.size()), list(coords),
            hidden.empty() ? "" : say(L_, "prog.hidden", list(hidden)), noise_text(),
            count(L_, "identifiable coordinate.acc", s_.coordinates.size(), true)) +
        "\n\n";
    std::vector<std::string> angles, sizes;
    for (std::size_t j = 0; j < s_.candidates.angles.size(); ++j) {
      angles.push_back("$" + angle_tex(s_.candidates.angles[j]) + "$");
      sizes.push_back(std::to_string(s_.candidates.values_deg[j].size()));
    }
    std::string sz;
    for (const auto& x : sizes) sz += (sz.empty() ? "" : "\\times ") + x;
    s += say(L_, "prog.candidates", list(angles), degrees(s_.step_deg),
             "$" + sz + " = " + std::to_string(s_.candidates.size()) + "$", noun(L_, "position", s_.candidates.size()),
             st_.comparison.exchange.starts, noun(L_, "random start.gen", st_.comparison.exchange.starts),
             st_.comparison.exchange.seed,
             count(L_, "random start.gen", st_.comparison.exchange.starts, true)) +
         (st_.step_chosen ? " " + tr(L_, "prog.step_chosen") : std::string()) + "\n\n";
    // The criteria.
    s += tr(L_, "prog.criteria") + "\n\\begin{center}\\begin{tabular}{lp{0.72\\linewidth}}\\toprule\n" + tr(L_, "prog.criterion") +
         " & " + tr(L_, "prog.goal") + "\\\\\\midrule\n";
    bool scaled = false;
    std::vector<CriterionKind> kinds;
    for (const auto& c : st_.criteria) kinds.push_back(c.setup.criterion.kind);
    if (std::find(kinds.begin(), kinds.end(), s_.criterion.kind) == kinds.end()) kinds.push_back(s_.criterion.kind);
    for (CriterionKind k : kinds) {
      s += criterion_tex(k) + " & " + tr(L_, criterion_key(k)) + "\\\\\n";
      scaled = scaled || k == CriterionKind::A || k == CriterionKind::E || k == CriterionKind::Minimax;
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    if (scaled) s += tr(L_, "prog.scaling") + "\n\n";
    return s;
  }

  // One row of standard deviations of the parameters of interest.
  std::string stds(const ExactDesign& e) const {
    std::string s;
    for (const auto& x : e.std) s += " & " + (x ? decimal_comma(L_, number3(*x)) : std::string("---"));
    for (std::size_t i = 0; i < s_.hidden_interest.size(); ++i) s += " & ---";
    return s;
  }

  std::string std_header() const {
    std::string s;
    for (std::size_t q : s_.interest_parameters) s += " & " + param(q);
    for (std::size_t q : s_.hidden_interest) s += " & " + param(q);
    return s;
  }

  std::size_t interest_columns() const { return s_.interest_parameters.size() + s_.hidden_interest.size(); }

  std::string grid_values(const ExactDesign& e) const {
    std::vector<std::string> parts;
    for (std::size_t j = 0; j < e.grid_deg.size(); ++j) {
      std::string v;
      for (double d : e.grid_deg[j]) v += (v.empty() ? "" : number_separator(L_)) + degrees(d);
      parts.push_back("$" + angle_tex(s_.candidates.angles[j]) + " \\in \\{" + v + "\\}$");
    }
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
    return s;
  }

  std::string criteria_tables() const {
    if (st_.criteria.empty()) return "";
    const auto& first = st_.criteria.front();
    const std::size_t n = first.grid.positions_deg.size();
    std::string s = say(L_, "prog.table_intro", n, noun(L_, "position.gen", n), counts_tex(first.counts),
                        count(L_, "position.gen", n, true)) +
                    "\n";
    s += "\\begin{center}\\small\\begin{tabular}{ll" + std::string(interest_columns(), 'r') + "r}\\toprule\n";
    s += tr(L_, "prog.criterion") + " & " + tr(L_, "prog.program") + std_header() + " & " + tr(L_, "prog.bound") +
         "\\\\\\midrule\n";
    for (const auto& c : st_.criteria) {
      const std::string k = criterion_tex(c.setup.criterion.kind);
      s += k + " & " + say(L_, "prog.grid", counts_tex(c.counts)) + stds(c.grid) + " & " + ratio(c.grid.efficiency_bound) +
           "\\\\\n";
      s += " & " + tr(L_, "prog.free") + stds(c.free) + " & " + ratio(c.free.efficiency_bound) + "\\\\\n";
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    // Values of the grids.
    s += tr(L_, "prog.values") + "\n\\begin{itemize}\n";
    for (const auto& c : st_.criteria)
      s += "\\item " + criterion_tex(c.setup.criterion.kind) + ": " + grid_values(c.grid) + "\n";
    s += "\\end{itemize}\n";
    // Positions of the free programs, side by side.
    std::vector<numeric::Program> programs;
    std::size_t rows = 0;
    for (const auto& c : st_.criteria) {
      programs.push_back(numeric::design_program(c.setup, c.free));
      rows = std::max(rows, programs.back().rows.size());
    }
    const std::size_t na = s_.candidates.angles.size();
    s += tr(L_, "prog.free_positions") + "\n\\begin{center}\\small\\begin{tabular}{r";
    for (std::size_t k = 0; k < programs.size(); ++k) s += (k ? "|" : "") + std::string(na + 1, 'r');
    s += "}\\toprule\n";
    for (std::size_t k = 0; k < programs.size(); ++k)
      s += " & \\multicolumn{" + std::to_string(na + 1) + "}{c}{" + criterion_tex(st_.criteria[k].setup.criterion.kind) + "}";
    s += "\\\\\n";
    for (std::size_t k = 0; k < programs.size(); ++k) {
      for (const auto& a : s_.candidates.angles) s += " & $" + angle_tex(a) + "$";
      s += " & $\\times$";
    }
    s += "\\\\\\midrule\n";
    for (std::size_t i = 0; i < rows; ++i) {
      s += std::to_string(i + 1);
      for (const auto& p : programs) {
        if (i < p.rows.size()) {
          for (double d : p.rows[i].angles_deg) s += " & " + degrees(d);
          s += " & " + (p.rows[i].repeat > 1 ? std::to_string(p.rows[i].repeat) : std::string());
        } else {
          s += std::string(na + 1, '&');
        }
      }
      s += "\\\\\n";
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    return s;
  }

  std::string study() const {
    const auto& rows = st_.comparison.rows;
    if (rows.empty()) return "";
    std::string s = "\\subsection*{" + tr(L_, "prog.study_title") + "}\n";
    std::vector<std::string> sizes, grids;
    for (const auto& r : rows) {
      sizes.push_back(std::to_string(r.positions));
      grids.push_back(counts_tex(r.counts));
    }
    s += say(L_, "prog.study", criterion_tex(s_.criterion.kind), list(sizes),
             noun(L_, "position.gen", rows.back().positions), list(grids)) +
         "\n";
    s += plot();
    // The table: one row per size and kind of program.
    s += "\\begin{center}\\small\\begin{tabular}{rl" + std::string(interest_columns(), 'r') + "rr}\\toprule\n";
    s += "$N$ & " + tr(L_, "prog.program") + std_header() + " & " + tr(L_, "prog.bound") + " & " + tr(L_, "prog.vs_free") +
         "\\\\\\midrule\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      if (i) s += "\\addlinespace\n";
      s += std::to_string(r.positions) + " & " + tr(L_, "prog.optimal_grid") + stds(r.grid) + " & " +
           ratio(r.grid.efficiency_bound) + " & " + ratio(r.grid_vs_free) + "\\\\\n";
      s += " & " + tr(L_, "prog.best_free") + stds(r.free) + " & " + ratio(r.free.efficiency_bound) + " & 1\\\\\n";
      if (r.equal.estimable)
        s += " & " + tr(L_, "prog.equal_grid") + stds(r.equal) + " & " + ratio(r.equal.efficiency_bound) + " & " +
             ratio(r.equal_vs_free) + "\\\\\n";
      else
        s += " & " + tr(L_, "prog.equal_grid") + " & \\multicolumn{" + std::to_string(interest_columns() + 2) + "}{l}{" +
             tr(L_, "prog.rank_lost") + "}\\\\\n";
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    s += tr(L_, "prog.study_notes") + "\n";
    // The optimal grids' values and the equally spaced grids against the best grids.
    s += "\\begin{center}\\small\\begin{tabular}{rlr}\\toprule\n$N$ & " + tr(L_, "prog.grid_values") + " & " +
         tr(L_, "prog.equal_vs_grid") + "\\\\\\midrule\n";
    for (const auto& r : rows)
      s += std::to_string(r.positions) + " & " + grid_values(r.grid) + " & " +
           (r.equal.estimable ? ratio(r.equal_vs_grid) : tr(L_, "prog.rank_lost")) + "\\\\\n";
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    s += say(L_, "prog.approximate", decimal_comma(L_, fmt::format("{:.8f}", st_.comparison.approximate.efficiency_bound)),
             st_.comparison.approximate.support.size(),
             noun(L_, "support point.acc", st_.comparison.approximate.support.size()),
             count(L_, "support point.acc", st_.comparison.approximate.support.size(), true)) +
         "\n";
    return s;
  }

  // One small plot per parameter of interest: its standard deviation against the number of
  // positions for the three kinds of program.
  std::string plot() const {
    const auto& rows = st_.comparison.rows;
    const std::size_t np = s_.interest_parameters.size();
    if (np == 0) return "";
    const std::size_t cols = std::min<std::size_t>(3, np);
    const std::size_t plot_rows = (np + cols - 1) / cols;
    std::string ticks;
    for (const auto& r : rows) ticks += (ticks.empty() ? "" : ",") + std::to_string(r.positions);
    std::string s = "\\begin{figure}[htbp]\\centering\n\\begin{tikzpicture}\n";
    s += "\\begin{groupplot}[group style={group size=" + std::to_string(cols) + " by " + std::to_string(plot_rows) +
         ", horizontal sep=1.25cm, vertical sep=1.7cm}, width=0.32\\linewidth, height=0.27\\linewidth, xtick={" + ticks +
         "}, xlabel={$N$}, tick label style={font=\\scriptsize}, label style={font=\\small}, title style={font=\\small}, "
         "scaled y ticks=base 10:3, every axis plot/.append style={thick, mark size=1.6pt}" +
         (L_ == Lang::Ru ? ", /pgf/number format/use comma" : "") + "]\n";
    const auto series = [&](const ExactDesign numeric::ComparisonRow::*which, std::size_t i, const std::string& style) {
      std::string coords;
      for (const auto& r : rows) {
        const ExactDesign& e = r.*which;
        if (!e.estimable || !e.std[i]) continue;
        coords += fmt::format("({},{:.6g})", r.positions, *e.std[i]);
      }
      return coords.empty() ? std::string() : "\\addplot[" + style + "] coordinates {" + coords + "};\n";
    };
    for (std::size_t i = 0; i < np; ++i) {
      s += "\\nextgroupplot[title={" + param(s_.interest_parameters[i]) + "}" +
           (i % cols == 0 ? ", ylabel={" + tr(L_, "prog.std_axis") + "}" : std::string()) + "]\n";
      s += series(&numeric::ComparisonRow::grid, i, "blue, mark=*");
      s += series(&numeric::ComparisonRow::free, i, "red, dashed, mark=square*");
      s += series(&numeric::ComparisonRow::equal, i, "black!60, dotted, mark=triangle*");
    }
    s += "\\end{groupplot}\n";
    // The legend, below the plots.
    s += "\\end{tikzpicture}\n\n\\medskip\n{\\small \\textcolor{blue}{$\\bullet$ ---} " + tr(L_, "prog.optimal_grids") +
         "\\quad \\textcolor{red}{$\\blacksquare$ -\\,-} " + tr(L_, "prog.best_frees") +
         "\\quad \\textcolor{black!60}{$\\blacktriangle$ $\\cdots$} " + tr(L_, "prog.equal_grids") + "}\n";
    s += "\\caption{" + say(L_, "prog.figure", criterion_tex(s_.criterion.kind)) + "}\n\\end{figure}\n";
    return s;
  }
};

}  // namespace

LatexSection programs_section(const numeric::ProgramStudy& study, const LatexOptions& options) {
  return Writer(study, options).section();
}

LatexSection programs_unavailable(const std::string& reason, const LatexOptions& options) {
  return {tr(options.lang, "s.programs"), say(options.lang, "prog.unavailable", escape_text(reason)) + "\n"};
}

}  // namespace harmonid::reports
