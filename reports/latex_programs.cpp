#include "reports/latex_programs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "reports/format.h"
#include "reports/latex_math.h"
#include "reports/plot.h"

namespace harmonid::reports {

namespace {

using numeric::CriterionKind;
using numeric::DesignSetup;
using numeric::ExactDesign;

// A positive number to 3 significant digits, in plain decimal notation for the tables.
std::string number3(double x) {
  if (!std::isfinite(x)) return "---";
  const double a = std::fabs(x);
  if (a == 0) return "0";
  const int digits = std::max(0, 2 - static_cast<int>(std::floor(std::log10(a))));
  return fmt::format("{:.{}f}", x, std::min(digits, 12));
}

std::string ratio_text(double x) { return std::isfinite(x) && x > 0 ? fmt::format("{:.4f}", x) : "---"; }

// About how wide a cell's LaTeX is when set in \small, in points: a command (\omega,
// \times) counts as one character, braces and math shifts as none.
double cell_width_pt(const std::string& tex) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    const char c = tex[i];
    if (c == '\\') {
      std::size_t j = i + 1;
      while (j < tex.size() && std::isalpha(static_cast<unsigned char>(tex[j]))) ++j;
      chars += 1;
      i = j > i + 1 ? j - 1 : j;
    } else if (c == '{' || c == '}' || c == '$' || c == '^' || c == '_') {
      continue;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {  // one per UTF-8 character
      ++chars;
    }
  }
  return 5.2 * static_cast<double>(chars) + 12.0;  // 12 pt: the column's two \tabcolsep
}

// A table with a column per parameter, split into as many tables as the text width needs:
// each part repeats the leading columns, and the trailing ones close the last part.
struct WideTable {
  std::string lead_spec;  // the leading columns' alignment, e.g. "ll"
  std::vector<std::string> lead_header, data_header, tail_header;
  struct Row {
    Row(std::vector<std::string> l, std::vector<std::string> d, std::vector<std::string> t, std::string sp = "",
        bool g = false)
        : lead(std::move(l)), data(std::move(d)), tail(std::move(t)), span(std::move(sp)), gap(g) {}
    std::vector<std::string> lead, data, tail;
    std::string span;  // when not empty: one cell over the data and trailing columns
    bool gap = false;  // a little space before the row
  };
  std::vector<Row> rows;

  std::string render() const {
    static constexpr double kWidth = 440;  // of the 459 pt text width
    const auto widths = [&](auto pick, std::size_t n, const std::vector<std::string>& header) {
      std::vector<double> w(n, 0);
      for (std::size_t i = 0; i < n; ++i) {
        if (i < header.size()) w[i] = cell_width_pt(header[i]);
        for (const auto& r : rows)
          if (r.span.empty() && i < pick(r).size()) w[i] = std::max(w[i], cell_width_pt(pick(r)[i]));
      }
      return w;
    };
    const std::vector<double> lw = widths([](const Row& r) -> const auto& { return r.lead; }, lead_header.size(), lead_header);
    const std::vector<double> dw = widths([](const Row& r) -> const auto& { return r.data; }, data_header.size(), data_header);
    const std::vector<double> tw = widths([](const Row& r) -> const auto& { return r.tail; }, tail_header.size(), tail_header);
    double lead = 0, tail = 0;
    for (double w : lw) lead += w;
    for (double w : tw) tail += w;
    const std::size_t n = dw.size();
    // Greedy parts, then as many parts of equal size where they fit.
    std::vector<std::size_t> cuts{0};
    while (cuts.back() < n) {
      std::size_t j = cuts.back();
      double w = lead;
      double rest = lead + tail;
      for (std::size_t k = j; k < n; ++k) rest += dw[k];
      if (rest <= kWidth) { cuts.push_back(n); break; }
      do w += dw[j++];
      while (j < n && w + dw[j] <= kWidth);
      if (j == n && w + tail > kWidth && j - cuts.back() > 1) --j;  // the last part holds the tail
      cuts.push_back(j);
    }
    const std::size_t parts = cuts.size() - 1;
    if (parts > 1) {
      std::vector<std::size_t> even{0};
      for (std::size_t p = 1; p <= parts; ++p) even.push_back((n * p + parts - 1) / parts);
      bool fits = true;
      for (std::size_t p = 0; p < parts && fits; ++p) {
        double w = lead + (p + 1 == parts ? tail : 0);
        for (std::size_t k = even[p]; k < even[p + 1]; ++k) w += dw[k];
        fits = w <= kWidth;
      }
      if (fits) cuts = even;
    }
    std::string s = "\\begin{center}\\small\n";
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
      const bool last = p + 2 == cuts.size();
      const std::size_t a = cuts[p], b = cuts[p + 1];
      const std::size_t cols = b - a + (last ? tail_header.size() : 0);
      if (p) s += "\\par\\medskip\n";
      s += "\\begin{tabular}{" + lead_spec + std::string(cols, 'r') + "}\\toprule\n";
      const auto line = [&](const std::vector<std::string>& l, const std::vector<std::string>& d,
                            const std::vector<std::string>& t) {
        std::string x;
        for (std::size_t i = 0; i < l.size(); ++i) x += (i ? " & " : "") + l[i];
        for (std::size_t k = a; k < b; ++k) x += " & " + (k < d.size() ? d[k] : std::string());
        if (last)
          for (const auto& c : t) x += " & " + c;
        return x + "\\\\\n";
      };
      s += line(lead_header, data_header, tail_header) + "\\midrule\n";
      for (const auto& r : rows) {
        if (r.gap) s += "\\addlinespace\n";
        if (r.span.empty()) {
          s += line(r.lead, r.data, r.tail);
        } else {
          std::string x;
          for (std::size_t i = 0; i < r.lead.size(); ++i) x += (i ? " & " : "") + r.lead[i];
          s += x + " & \\multicolumn{" + std::to_string(cols) + "}{l}{" + r.span + "}\\\\\n";
        }
      }
      s += "\\bottomrule\\end{tabular}\n";
    }
    return s + "\\end{center}\n";
  }
};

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

class ProgramsWriter {
 public:
  ProgramsWriter(const numeric::ProgramStudy& st, const LatexOptions& o)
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
         (st_.step_chosen ? " " + tr(L_, "prog.step_chosen") : std::string()) +
         (st_.comparison.resolution_deg > 0
              ? " " + say(L_, "prog.refined", decimal_comma(L_, fmt::format("{:g}", st_.comparison.resolution_deg)))
              : std::string()) +
         "\n\n";
    if (!s_.special_values.empty()) {
      std::vector<std::string> sv;
      for (const auto& [a, deg] : s_.special_values) sv.push_back("$" + tex_.at(a) + " = " + degrees(deg) + "^\\circ$");
      s += say(L_, "prog.special", list(sv)) + "\n\n";
    }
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
  std::vector<std::string> stds(const ExactDesign& e) const {
    std::vector<std::string> s;
    for (const auto& x : e.std) s.push_back(x ? decimal_comma(L_, number3(*x)) : std::string("---"));
    for (std::size_t i = 0; i < s_.hidden_interest.size(); ++i) s.push_back("---");
    return s;
  }

  std::vector<std::string> std_header() const {
    std::vector<std::string> s;
    for (std::size_t q : s_.interest_parameters) s.push_back(param(q));
    for (std::size_t q : s_.hidden_interest) s.push_back(param(q));
    return s;
  }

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
    WideTable t{"ll", {tr(L_, "prog.criterion"), tr(L_, "prog.program")}, std_header(), {tr(L_, "prog.bound")}, {}};
    for (const auto& c : st_.criteria) {
      const std::string k = criterion_tex(c.setup.criterion.kind);
      t.rows.push_back({{k, say(L_, "prog.grid", counts_tex(c.counts))}, stds(c.grid), {ratio(c.grid.efficiency_bound)}});
      t.rows.push_back({{"", tr(L_, "prog.free")}, stds(c.free), {ratio(c.free.efficiency_bound)}});
    }
    s += t.render();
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
    WideTable t{"rl", {"$N$", tr(L_, "prog.program")}, std_header(), {tr(L_, "prog.bound"), tr(L_, "prog.vs_free")}, {}};
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      const std::string n = std::to_string(r.positions);
      t.rows.push_back({{n, tr(L_, "prog.optimal_grid")}, stds(r.grid),
                        {ratio(r.grid.efficiency_bound), ratio(r.grid_vs_free)}, "", i > 0});
      t.rows.push_back({{"", tr(L_, "prog.best_free")}, stds(r.free), {ratio(r.free.efficiency_bound), "1"}});
      if (r.equal.estimable)
        t.rows.push_back({{"", tr(L_, "prog.equal_grid")}, stds(r.equal),
                          {ratio(r.equal.efficiency_bound), ratio(r.equal_vs_free)}});
      else
        t.rows.push_back({{"", tr(L_, "prog.equal_grid")}, {}, {}, tr(L_, "prog.rank_lost")});
      if (r.equal_half.estimable)
        t.rows.push_back({{"", tr(L_, "prog.equal_half")}, stds(r.equal_half),
                          {ratio(r.equal_half.efficiency_bound), ratio(r.equal_half_vs_free)}});
      else
        t.rows.push_back({{"", tr(L_, "prog.equal_half")}, {}, {}, tr(L_, "prog.rank_lost")});
    }
    s += t.render();
    s += tr(L_, "prog.study_notes") + "\n";
    // The optimal grids' values and the equally spaced grids against the best grids.
    s += "\\begin{center}\\small\\begin{tabular}{r>{\\raggedright\\arraybackslash}p{0.45\\linewidth}>{\\raggedright\\arraybackslash}p{0.2\\linewidth}>{\\raggedright\\arraybackslash}p{0.2\\linewidth}}\\toprule\n$N$ & " + tr(L_, "prog.grid_values") + " & " +
         tr(L_, "prog.equal_vs_grid") + " & " + tr(L_, "prog.equal_half_vs_grid") + "\\\\\\midrule\n";
    for (const auto& r : rows)
      s += std::to_string(r.positions) + " & " + grid_values(r.grid) + " & " +
           (r.equal.estimable ? ratio(r.equal_vs_grid) : tr(L_, "prog.rank_lost")) + " & " +
           (r.equal_half.estimable ? ratio(r.equal_half_vs_grid) : tr(L_, "prog.rank_lost")) + "\\\\\n";
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    s += say(L_, "prog.approximate", decimal_comma(L_, fmt::format("{:.8f}", st_.comparison.approximate.efficiency_bound)),
             st_.comparison.approximate.support.size(),
             noun(L_, "support point.acc", st_.comparison.approximate.support.size()),
             count(L_, "support point.acc", st_.comparison.approximate.support.size(), true)) +
         "\n";
    return s;
  }

  // One small plot per parameter of interest: its standard deviation against the number of
  // positions for the four kinds of program (study_plots), each grid of plots a figure with
  // the legend below.
  std::string plot() const {
    const auto grids = plots();
    std::string s;
    for (std::size_t f = 0; f < grids.size(); ++f) {
      s += "\\begin{figure}[htbp]\\centering\n" + tikz_plot(grids[f]);
      // The legend, below the plots, in the plots' styles (plot_style); an entry never breaks
      // across lines.
      static const char* lines[] = {"---", "-\\,-", "$\\cdots$", "-$\\cdot$-"};
      static const char* names[] = {"prog.optimal_grids", "prog.best_frees", "prog.equal_grids", "prog.equal_halves"};
      s += "\n\\medskip\n{\\small ";
      for (std::size_t k = 0; k < 4; ++k)
        s += std::string(k ? "\\quad " : "") + "\\mbox{\\textcolor{" + plot_style(k).color + "}{$" + plot_style(k).symbol +
             "$ " + lines[k] + "} " + tr(L_, names[k]) + "}";
      s += "}\n";
      s += "\\caption{" +
           (f == 0 ? say(L_, "prog.figure", criterion_tex(s_.criterion.kind)) : tr(L_, "prog.figure_continued")) +
           "}\n\\end{figure}\n";
    }
    return s;
  }

 public:
  // At most four rows of plots make one figure, which is as many as a page holds with the
  // legend and the caption; more parameters fill as many figures as they need, of equal size.
  std::vector<PlotGrid> plots() const {
    const std::size_t np = s_.interest_parameters.size();
    std::vector<PlotGrid> out;
    if (np == 0) return out;
    const std::size_t cols = std::min<std::size_t>(3, np);
    const std::size_t per_page = 4 * cols;
    const std::size_t figures = (np + per_page - 1) / per_page;
    const std::size_t per_figure = ((np + figures - 1) / figures + cols - 1) / cols * cols;
    for (std::size_t from = 0; from < np; from += per_figure) out.push_back(plot_grid(from, std::min(np, from + per_figure), cols));
    return out;
  }

 private:
  // The plots of the parameters of interest from .. to - 1. Each has its own scale: the factor
  // 10^-k above its axis puts its smallest value in [1, 10), with tick labels in fixed point
  // under it.
  PlotGrid plot_grid(std::size_t from, std::size_t to, std::size_t cols) const {
    const auto& rows = st_.comparison.rows;
    PlotGrid g;
    g.columns = cols;
    g.width = 3.9, g.height = 2.7, g.hsep = 1.45, g.vsep = 1.25;
    std::vector<double> ns;
    for (const auto& r : rows) ns.push_back(static_cast<double>(r.positions));
    const auto [xlo, xhi] = padded_range(ns, 0.08);
    // The kinds of program in the order of plot_style and of the legend.
    static const ExactDesign numeric::ComparisonRow::*const kinds[] = {
        &numeric::ComparisonRow::grid, &numeric::ComparisonRow::free, &numeric::ComparisonRow::equal,
        &numeric::ComparisonRow::equal_half};
    for (std::size_t i = from; i < to; ++i) {
      PlotPanel p;
      p.title = param(s_.interest_parameters[i]);
      std::vector<double> values;
      for (std::size_t k = 0; k < 4; ++k) {
        const PlotStyle& st = plot_style(k);
        PlotSeries r;
        r.color = st.color, r.dash = st.dash, r.mark = st.mark;
        for (const auto& row : rows) {
          const ExactDesign& e = row.*(kinds[k]);
          if (!e.estimable || !e.std[i] || !std::isfinite(*e.std[i])) continue;
          r.points.push_back({static_cast<double>(row.positions), *e.std[i]});
          values.push_back(*e.std[i]);
        }
        if (!r.points.empty()) p.series.push_back(std::move(r));
      }
      p.y.exponent = scale_exponent(values);
      for (double& v : values) v *= std::pow(10.0, p.y.exponent);
      const auto [ylo, yhi] = padded_range(values, 0.08);
      nice_ticks(p.y, ylo, yhi, 4, L_);
      if ((i - from) % cols == 0) p.y.label = tr(L_, "prog.std_axis");
      p.x.min = xlo, p.x.max = xhi, p.x.ticks = ns;
      // N and its values under the lowest plot of each column only: every plot has the same.
      if (i + cols >= to) p.x.labels = tick_labels(ns, L_), p.x.label = "$N$";
      g.panels.push_back(std::move(p));
    }
    return g;
  }

 public:
  // The position table of the first criterion's program: its quantities, and which
  // parameters each position excites.
  LatexSection positions(const numeric::PositionTable& t, bool of_grid) const {
    LatexSection out;
    out.title = tr(L_, "s.positions");
    const auto& c = st_.criteria.front();
    const DesignSetup& cs = c.setup;
    const std::string program =
        of_grid ? say(L_, "pos.grid", criterion_tex(cs.criterion.kind), counts_tex(c.counts))
                : say(L_, "pos.free", criterion_tex(cs.criterion.kind), std::to_string(c.free.positions_deg.size()));
    std::string& b = out.body;
    b += say(L_, "pos.intro", program) + "\n";
    bool repeats = false;
    for (const auto& r : t.rows) repeats = repeats || r.repeats > 1;
    // Both tables lead with the position's number and angles (and its repeats).
    WideTable base;
    base.lead_spec = "r";
    base.lead_header.push_back("");
    for (const auto& a : cs.candidates.angles) {
      base.lead_spec += "r";
      base.lead_header.push_back("$" + angle_tex(a) + "$");
    }
    if (repeats) {
      base.lead_spec += "r";
      base.lead_header.push_back("$\\times$");
    }
    const auto lead = [&](std::size_t i) {
      const auto& r = t.rows[i];
      std::vector<std::string> l{std::to_string(i + 1)};
      for (double d : r.degrees) l.push_back(degrees(d));
      if (repeats) l.push_back(r.repeats > 1 ? std::to_string(r.repeats) : "");
      return l;
    };

    // The physics of each position: the model's quantities, or the known terms.
    const bool known = m_.quantities.empty() && m_.channels.size() <= 3;
    WideTable physics = base;
    std::vector<std::string> described;
    for (const auto& q : m_.quantities) {
      const std::string sym = q.latex.empty() ? "\\mathrm{" + escape_text(q.name) + "}" : q.latex;
      physics.data_header.push_back("$" + sym + "$");
      const std::string unit = L_ == Lang::Ru && !q.unit_ru.empty() ? q.unit_ru : q.unit;
      const std::string what = L_ == Lang::Ru && !q.description_ru.empty() ? q.description_ru : q.description;
      std::string d = "$" + sym + "$";
      if (!what.empty()) d += "~--- " + escape_text(what);
      if (!unit.empty()) d += " (" + escape_text(unit) + ")";
      described.push_back(d);
    }
    if (known)
      for (const auto& ch : m_.channels)
        physics.data_header.push_back(m_.channels.size() > 1 ? "$u_{" + escape_text(ch.name) + "}$" : "$u$");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& r = t.rows[i];
      std::vector<std::string> data;
      for (const auto& v : r.quantities) {
        std::string cell;
        for (double x : v) cell += (cell.empty() ? "" : number_separator(L_)) + number(x);
        data.push_back(v.size() > 1 ? "$(" + cell + ")$" : "$" + cell + "$");
      }
      if (known)
        for (double x : r.known) data.push_back("$" + number(x) + "$");
      physics.rows.emplace_back(lead(i), data, std::vector<std::string>{});
    }
    if (!described.empty()) b += say(L_, "pos.quantities", list(described)) + "\n" + physics.render();
    else if (known) b += tr(L_, "pos.known") + "\n" + physics.render();

    // The errors each position excites.
    WideTable marks = base;
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) marks.data_header.push_back(param(q));
    std::vector<std::size_t> count(m_.parameters.size(), 0);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& r = t.rows[i];
      std::vector<std::string> data;
      for (std::size_t q = 0; q < r.excited.size(); ++q) {
        data.push_back(r.excited[q] ? "$\\checkmark$" : "");
        if (r.excited[q]) count[q] += r.repeats;
      }
      marks.rows.emplace_back(lead(i), data, std::vector<std::string>{});
    }
    std::vector<std::string> last{"$\\Sigma$"};
    last.resize(marks.lead_header.size());
    std::vector<std::string> counts;
    for (std::size_t k : count) counts.push_back(std::to_string(k));
    marks.rows.emplace_back(last, counts, std::vector<std::string>{}, "", true);
    // Narrower column gaps than the width estimate assumes: the marks' columns fit with room.
    std::string table = marks.render();
    table.replace(0, std::string("\\begin{center}").size(), "\\begin{center}\\setlength{\\tabcolsep}{4pt}");
    b += tr(L_, "pos.marks") + "\n" + table;
    std::vector<std::string> never;
    for (std::size_t q = 0; q < t.never_excited.size(); ++q)
      if (t.never_excited[q]) never.push_back(param(q));
    if (!never.empty()) b += say(L_, "pos.never", list(never)) + "\n";
    return out;
  }

 private:
  // A figure of a position table: four significant digits, the report's decimal sign.
  std::string number(double x) const {
    if (!std::isfinite(x)) return "\\text{---}";
    if (x == 0) return "0";
    return decimal_comma(L_, fmt::format("{:.4g}", x));
  }
};

}  // namespace

LatexSection programs_section(const numeric::ProgramStudy& study, const LatexOptions& options) {
  return ProgramsWriter(study, options).section();
}

std::vector<PlotGrid> study_plots(const numeric::ProgramStudy& study, const LatexOptions& options) {
  return ProgramsWriter(study, options).plots();
}

LatexSection positions_section(const numeric::ProgramStudy& study, const numeric::PositionTable& table, bool of_grid,
                               const LatexOptions& options) {
  return ProgramsWriter(study, options).positions(table, of_grid);
}

LatexSection programs_unavailable(const std::string& reason, const LatexOptions& options) {
  return {tr(options.lang, "s.programs"), say(options.lang, "prog.unavailable", escape_text(reason)) + "\n"};
}

LatexSection programs_need_fix(const symbolic::Model& m, const std::vector<numeric::ReportStudy::NeedsFix>& angles,
                               const LatexOptions& options) {
  const TexNames tex = tex_names(m);
  const Lang L = options.lang;
  std::string s;
  for (const auto& need : angles) {
    const std::string math = "$" + tex.at(need.angle) + "$", option = "\\texttt{--fix " + escape_text(need.angle) + "=DEG}";
    if (!need.at_constants.empty()) {
      std::string values;
      for (double d : need.at_constants)
        values += (values.empty() ? "" : ", ") + std::string("$") + decimal_comma(L, degrees_text(d)) + "^\\circ$";
      s += say(L, "prog.need_fix_at", math, values, option);
    } else if (need.generic) {
      s += say(L, "prog.need_fix", math, option);
    } else {
      s += say(L, "prog.need_fix_none", math);
    }
    s += "\n";
  }
  return {tr(L, "s.programs"), s};
}

}  // namespace harmonid::reports
