#include "reports/latex_worked.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "numeric/aliasing.h"
#include "reports/format.h"
#include "reports/latex_math.h"
#include "reports/latex_source.h"
#include "reports/plot.h"
#include "symbolic/errors.h"
#include "symbolic/harmonics.h"

namespace harmonid::reports {

namespace {

// A number as math, to `digits` significant digits: plain decimals from 1e-4 to 1e6, else
// m \cdot 10^{e}.
std::string number_math(double x, int digits = 6) {
  if (!std::isfinite(x)) return "\\mbox{---}";
  std::string s = fmt::format("{:.{}g}", x, digits);
  const auto e = s.find('e');
  if (e == std::string::npos) return s == "-0" ? "0" : s;
  const int exponent = std::stoi(s.substr(e + 1));
  std::string mantissa = s.substr(0, e);
  return (mantissa == "1" ? "" : mantissa + "\\cdot ") + "10^{" + std::to_string(exponent) + "}";
}

// x with `decimals` digits after the point, never "-0.00".
std::string fixed_text(double x, int decimals) {
  if (!std::isfinite(x)) return "\\mbox{---}";
  std::string s = fmt::format("{:.{}f}", x, std::max(0, decimals));
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// The decimals that show `std` to two significant digits.
int decimals_of(double std) {
  if (!(std > 0) || !std::isfinite(std)) return 4;
  return std::clamp(1 - static_cast<int>(std::floor(std::log10(std))), 0, 12);
}

std::string list_text(Lang L, const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += i + 1 == v.size() ? " " + tr(L, "and") + " " : ", ";
    s += v[i];
  }
  return s;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// A file name in typewriter type that may break after a slash or a hyphen.
std::string breakable_tt(const std::string& name) {
  std::string s;
  for (char c : escape_text(name)) {
    s += c;
    if (c == '/' || c == '-') s += "\\allowbreak{}";
  }
  return "\\texttt{" + s + "}";
}

class Worked {
 public:
  Worked(const symbolic::Model& m, const numeric::WorkedCalibration& w, const LatexOptions& o)
      : m_(m), w_(w), L_(o.lang), tex_(tex_names(m)) {}

  LatexSection section() const {
    LatexSection out;
    out.title = tr(L_, "s.worked");
    out.body = intro() + table() + residual_plot() + bias() + "\n";
    return out;
  }

 private:
  const symbolic::Model& m_;
  const numeric::WorkedCalibration& w_;
  Lang L_;
  TexNames tex_;

  std::string param(std::size_t q) const { return "$" + tex_.at(m_.parameters[q].name) + "$"; }
  std::string math(const std::string& tex) const { return "$" + decimal_comma(L_, tex) + "$"; }
  std::string angle_value(const std::string& name, double deg) const {
    return "$" + tex_.at(name) + " = " + decimal_comma(L_, degrees_text(deg)) + "^\\circ$";
  }
  std::string params(const std::vector<std::size_t>& qs) const {
    std::vector<std::string> v;
    for (std::size_t q : qs) v.push_back(param(q));
    return list_text(L_, v);
  }

  std::string intro() const {
    const numeric::Program& p = w_.program;
    // The grid's values per angle, from its positions.
    std::vector<std::string> values, counts;
    for (std::size_t j = 0; j < p.angles.size(); ++j) {
      std::set<double> vs;
      for (const auto& r : p.rows) vs.insert(r.angles_deg[j]);
      std::string t;
      for (double d : vs) t += (t.empty() ? "" : number_separator(L_)) + decimal_comma(L_, degrees_text(d));
      values.push_back("$" + tex_.at(p.angles[j]) + " \\in \\{" + t + "\\}$");
      counts.push_back(std::to_string(vs.size()));
    }
    std::string size;
    for (const auto& c : counts) size += (size.empty() ? "" : "\\times ") + c;
    size = "$" + size + "$";
    const std::string program =
        w_.equally_spaced ? say(L_, "worked.equal", size) : say(L_, "worked.optimal", size);
    std::vector<std::string> fixed, order, noise;
    for (const auto& [name, deg] : p.fixed_deg) fixed.push_back(angle_value(name, deg));
    for (const auto& a : p.angles) order.push_back(tex_.at(a));
    const numeric::Estimator& e = w_.run.estimator;
    for (std::size_t c = 0; c < e.noise.size(); ++c)
      noise.push_back("$\\sigma = " + decimal_comma(L_, number_math(e.noise[c], 4)) + "$" +
                      (e.noise.size() > 1 ? " (" + escape_text(e.channel_names[c]) + ")" : ""));
    const std::string truth = "truth/" + std::filesystem::path(w_.truth.file).filename().string();
    std::string s = say(L_, "worked.intro", breakable_tt(truth), program, list_text(L_, values),
                        fixed.empty() ? std::string() : say(L_, "worked.at", list_text(L_, fixed)),
                        count(L_, "position", w_.run.positions), "$(" + join(order, ", ") + ")$",
                        list_text(L_, noise), w_.seed) +
                    "\n\n";
    s += tr(L_, "worked.commands") + "\n\\begin{flushleft}\\small\\ttfamily\n";
    const std::string model = escape_text(m_.name);
    // "-{}-": two hyphens, not the dash the fonts' ligature makes of them.
    s += "harmonid simulate " + model + " -{}-program P.csv -{}-truth T.yaml\\\\\n";
    s += "\\hspace*{2em}-{}-trials 1 -{}-seed " + std::to_string(w_.seed) + " -{}-write-data D.csv\\\\\n";
    s += "harmonid estimate " + model + " -{}-program-data D.csv\n\\end{flushleft}\n";
    s += tr(L_, "worked.files") + "\n\n";
    return s;
  }

  std::string table() const {
    const numeric::Estimate& est = w_.estimate;
    std::string s = tr(L_, "worked.table") + "\n\\begin{center}\\small\\begin{tabular}{lrrr}\\toprule\n";
    s += tr(L_, "parameter") + " & " + tr(L_, "worked.true") + " & " + tr(L_, "worked.estimate") +
         " & $(\\hat x - x)/\\hat\\sigma$\\\\\\midrule\n";
    double worst = -1;
    std::size_t worst_q = 0;
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) {
      const auto& pe = est.parameters[q];
      const double truth = w_.truth.values[q];
      s += param(q) + " & " + math(number_math(truth)) + " & ";
      if (std::isnan(pe.value)) {
        s += "\\multicolumn{2}{r}{" + tr(L_, "worked.not_estimated") + "}\\\\\n";
        continue;
      }
      const int d = decimals_of(pe.std);
      const double z = (pe.value - truth) / pe.std;
      s += math(fixed_text(pe.value, d) + " \\pm " + fixed_text(pe.std, d)) + " & " + math(fixed_text(z, 2)) + "\\\\\n";
      if (std::isfinite(z) && std::fabs(z) > worst) {
        worst = std::fabs(z);
        worst_q = q;
      }
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    std::string sigma, model_sigma;
    for (std::size_t c = 0; c < est.channel_sigma.size(); ++c) {
      sigma += (sigma.empty() ? "" : "; ") + math(number_math(est.channel_sigma[c], 3));
      model_sigma += (model_sigma.empty() ? "" : "; ") + math(number_math(est.estimator.noise[c], 4));
    }
    s += say(L_, "worked.fit", est.estimator.reduced.rank, est.dof, sigma, model_sigma,
             worst >= 0 ? math(fixed_text(worst, 2)) : std::string("---"), worst >= 0 ? param(worst_q) : std::string()) +
         "\n";
    return s;
  }

  // The residuals over the noise of their channel, measurement by measurement: bars from
  // zero, the channels in the styles of the programs' plots, a legend below when there are
  // several.
  std::string residual_plot() const {
    const numeric::Estimate& est = w_.estimate;
    const std::size_t nc = est.estimator.noise.size();
    double top = 3;
    for (const auto& r : est.residuals)
      for (std::size_t c = 0; c < nc; ++c) top = std::max(top, std::ceil(std::fabs(r.residuals[c] / est.estimator.noise[c])));
    const std::size_t n = est.residuals.size();
    PlotPanel p;
    p.y_grid = true;
    nice_ticks(p.y, -top, top, 6, L_, true);
    nice_ticks(p.x, 0.5, static_cast<double>(n) + 0.5, 10, L_, true);
    p.x.label = "$i$";
    p.y.label = "$e_i/\\sigma$";
    std::string legend;
    for (std::size_t c = 0; c < nc; ++c) {
      const PlotStyle& st = plot_style(c);
      PlotSeries r;
      r.color = st.color, r.mark = st.mark, r.comb = true;  // bars: solid in every style
      for (std::size_t i = 0; i < n; ++i)
        r.points.push_back({static_cast<double>(i + 1), est.residuals[i].residuals[c] / est.estimator.noise[c]});
      p.series.push_back(std::move(r));
      legend += std::string(legend.empty() ? "" : "\\quad ") + "\\mbox{\\textcolor{" + st.color + "}{$" + st.symbol +
                "$} $" + tex_channel(c) + "$}";
    }
    PlotGrid g;
    g.panels.push_back(std::move(p));
    g.width = 12, g.height = 3.4;
    std::string s = "\\begin{figure}[htbp]\\centering\n" + tikz_plot(g);
    if (nc > 1) s += "\n\\medskip\n{\\small " + legend + "}\n";
    s += "\\caption{" + say(L_, "worked.figure") + "}\n\\end{figure}\n";
    return s;
  }

  std::string tex_channel(std::size_t c) const {
    return "\\mathrm{" + escape_text(w_.estimate.estimator.channel_names[c]) + "}";
  }

  std::string bias() const {
    if (!w_.bias) return "";
    const numeric::InvarianceBias& b = *w_.bias;
    const std::string& name = m_.angles[b.angle].name;
    const std::string at_v = angle_value(name, b.invariance_deg), at_w = angle_value(name, b.off.angle_deg);
    std::string s = "\n\\paragraph{" + tr(L_, "worked.bias_title") + "} " +
                    say(L_, "worked.bias", at_v, params(b.vanishing), at_w, params(b.omitted), numeric::kBiasTrials,
                        w_.seed) +
                    "\n";
    s += "\\begin{center}\\small\\begin{tabular}{lrrrrrrr}\\toprule\n & \\multicolumn{4}{c}{" + at_w +
         "} & \\multicolumn{3}{c}{" + at_v + "}\\\\\\cmidrule(lr){2-5}\\cmidrule(lr){6-8}\n" + tr(L_, "parameter") +
         " & $\\sigma$ & $b$ & $\\bar e$ & $b/\\sigma$ & $\\sigma$ & $b$ & $b/\\sigma$\\\\\\midrule\n";
    double worst_w = -1, worst_v = 0;
    std::size_t worst_q = 0;
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) {
      if (!m_.parameters[q].interest) continue;
      s += param(q);
      for (const numeric::BiasRun* r : {&b.off, &b.at}) {
        const auto& ps = r->simulation.parameters[q];
        const bool off = r == &b.off;
        if (!ps.stats) {
          s += off ? " & \\multicolumn{4}{c}{---}" : " & \\multicolumn{3}{c}{---}";
          continue;
        }
        const auto& st = *ps.stats;
        const int d = decimals_of(st.predicted_std) + 1;
        const double ratio = st.program_bias / st.predicted_std;
        s += " & " + math(fixed_text(st.predicted_std, d)) + " & " + math(fixed_text(st.program_bias, d));
        if (off) s += " & " + math(fixed_text(st.mean_error, d));
        s += " & " + math(fixed_text(ratio, 2));
        if (off && std::fabs(ratio) > worst_w) {
          worst_w = std::fabs(ratio);
          worst_q = q;
        }
        if (!off) worst_v = std::max(worst_v, std::fabs(ratio));
      }
      s += "\\\\\n";
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    if (worst_w >= 0)
      s += say(L_, "worked.bias_max", at_w, math(fixed_text(worst_w, 2)), param(worst_q), at_v, math(fixed_text(worst_v, 2))) +
           "\n";
    return s;
  }
};

// The exercises whose answers the analysis gives for the model.
class Exercises {
 public:
  Exercises(const symbolic::Analysis& a, const numeric::ReportStudy& st, const LatexOptions& o)
      : a_(a), st_(st), m_(*a.model), L_(o.lang), tex_(tex_names(m_)) {
    src_.symbols = tex_;
    for (const auto& g : m_.groups) src_.vectors.insert(g.name);
    for (const auto& d : m_.definitions) (d.value.is_scalar() ? src_.scalars : src_.matrices).insert(d.name);
  }

  std::optional<LatexSection> section() const {
    std::vector<std::pair<std::string, std::string>> items;  // question, answer
    invariance(items);
    spacing(items);
    constants(items);
    minimum(items);
    if (items.empty()) return std::nullopt;
    LatexSection out;
    out.title = tr(L_, "s.exercises");
    std::string& b = out.body;
    b += tr(L_, "ex.intro") + "\n\\begin{enumerate}\n";
    for (const auto& [q, ans] : items) b += "\\item " + q + "\n";
    b += "\\end{enumerate}\n\\subsection*{" + tr(L_, "ex.answers") + "}\n\\begin{enumerate}\n";
    for (const auto& [q, ans] : items) b += "\\item " + ans + "\n";
    b += "\\end{enumerate}\n";
    return out;
  }

 private:
  const symbolic::Analysis& a_;
  const numeric::ReportStudy& st_;
  const symbolic::Model& m_;
  Lang L_;
  TexNames tex_;
  SourceNames src_;

  std::string param(std::size_t q) const { return "$" + tex_.at(m_.parameters[q].name) + "$"; }
  std::string angle(std::size_t j) const { return tex_.at(m_.angles[j].name); }
  std::string degrees(double d) const { return decimal_comma(L_, degrees_text(d)); }

  void invariance(std::vector<std::pair<std::string, std::string>>& items) const {
    for (const auto& inv : a_.invariance) {
      if (inv.generic || inv.values.empty()) continue;
      std::string vals;
      for (const auto& v : inv.values) vals += (vals.empty() ? "" : number_separator(L_)) + degrees(v.degrees) + "^\\circ";
      std::string q = say(L_, "ex.invariance.q", angle(inv.angle));
      std::string ans = say(L_, "ex.invariance.a", angle(inv.angle), vals);
      // What vanishes there, from the analysis the report made at the first value.
      if (st_.fixed) {
        const auto it = st_.fixed->problem.fixed.find(inv.angle);
        if (it != st_.fixed->problem.fixed.end() &&
            std::fabs(numeric::reduce_degrees(it->second.degrees) - numeric::reduce_degrees(inv.values.front().degrees)) < 1e-9) {
          const auto vanishing = numeric::vanishing_parameters(*st_.fixed);
          if (!vanishing.empty()) {
            std::vector<std::string> ps;
            for (std::size_t p : vanishing) ps.push_back(param(p));
            q += " " + tr(L_, "ex.invariance.q2");
            ans += " " + say(L_, "ex.invariance.vanish", angle(inv.angle), degrees(inv.values.front().degrees), list_text(L_, ps));
          }
        }
      }
      items.emplace_back(q, ans);
    }
  }

  std::string direction(const numeric::Direction& d) const {
    std::string s;
    for (const auto& [q, c] : d.terms) {
      const double r = std::round(c);
      const std::string t = std::fabs(c - r) <= 1e-9 * std::max(1.0, std::fabs(c)) ? fmt::format("{:g}", r) : fmt::format("{:.4g}", c);
      const std::string x = tex_.at(m_.parameters[q].name);
      append_term(s, t == "1" ? x : t == "-1" ? "-" + x : t + "\\," + x);
    }
    return "$" + decimal_comma(L_, s) + "$";
  }

  std::string relation(const numeric::HarmonicRelation& r, std::size_t j) const {
    const GiNaC::ex t = m_.angles[j].symbol;
    std::string rhs;
    for (const auto& [h, c] : r.equals) {
      const double rr = std::round(c);
      const std::string k = std::fabs(c - rr) <= 1e-9 * std::max(1.0, std::fabs(c)) ? fmt::format("{:g}", rr) : fmt::format("{:.4g}", c);
      const std::string f = latex_math(symbolic::basis_function(h, t), tex_);
      append_term(rhs, k == "1" ? f : k == "-1" ? "-" + f : k + "\\," + f);
    }
    return "$" + latex_math(symbolic::basis_function(r.harmonic, t), tex_) + " = " + (rhs.empty() ? "0" : decimal_comma(L_, rhs)) + "$";
  }

  void spacing(std::vector<std::pair<std::string, std::string>>& items) const {
    if (!st_.spacing || !st_.fixed) return;
    for (const auto& r : *st_.spacing) {
      if (r.full_rank || r.offset_deg != 0) continue;
      const auto& aa = r.aliasing;
      std::vector<numeric::Direction> hidden;
      for (const auto& hr : aa.relations) hidden.insert(hidden.end(), hr.hidden.begin(), hr.hidden.end());
      hidden.insert(hidden.end(), aa.hidden_together.begin(), aa.hidden_together.end());
      if (hidden.empty() || aa.relations.empty()) continue;
      std::string values;
      for (double v : aa.values_deg) values += (values.empty() ? "" : number_separator(L_)) + degrees(v);
      int minimum = 1;
      for (const auto& mv : a_.grid.per_angle)
        if (mv.angle == aa.angle) minimum = mv.lower_bound;
      std::vector<std::string> rels, dirs;
      for (const auto& hr : aa.relations) rels.push_back(relation(hr, aa.angle));
      for (const auto& d : hidden) dirs.push_back(direction(d));
      items.emplace_back(
          say(L_, "ex.spacing.q", count(L_, "equally spaced value", r.count, true), angle(aa.angle), values, minimum),
          say(L_, "ex.spacing.a", list_text(L_, rels), aa.rank, st_.fixed->identifiability.rank, list_text(L_, dirs)));
      return;  // one is enough
    }
  }

  void constants(std::vector<std::pair<std::string, std::string>>& items) const {
    std::map<std::string, double> values;
    try {
      values = m_.constant_values(st_.set);
    } catch (const InputError&) {
      return;
    }
    std::vector<std::string> asked, given, answers;
    std::set<std::string> givens;
    for (const auto& c : m_.constants) {
      if (c.value_text.empty() || st_.set.count(c.name)) continue;
      bool derived = false;
      for (const auto& k : m_.constants)
        if (k.name != c.name && c.value.has(k.symbol)) {
          derived = true;
          givens.insert(k.name);
        }
      if (!derived) continue;
      const std::string& unit = L_ == Lang::Ru && !c.unit_ru.empty() ? c.unit_ru : c.unit;
      asked.push_back("$" + tex_.at(c.name) + " = " + decimal_comma(L_, latex_source(c.value_text, src_)) + "$");
      answers.push_back("$" + tex_.at(c.name) + " = " + decimal_comma(L_, number_math(values.at(c.name), 6)) + "$" +
                        (unit.empty() ? "" : "~" + escape_text(unit)));
    }
    if (asked.empty()) return;
    for (const auto& c : m_.constants) {
      if (!givens.count(c.name)) continue;
      bool derived = false;
      for (const auto& k : m_.constants) derived = derived || (k.name != c.name && c.value.has(k.symbol));
      if (derived) continue;  // asked for itself
      const std::string& unit = L_ == Lang::Ru && !c.unit_ru.empty() ? c.unit_ru : c.unit;
      const std::string v = st_.set.count(c.name) ? number_math(st_.set.at(c.name), 8) : latex_source(c.value_text, src_);
      given.push_back("$" + tex_.at(c.name) + " = " + decimal_comma(L_, v) + "$" + (unit.empty() ? "" : "~" + escape_text(unit)));
    }
    items.emplace_back(say(L_, "ex.constants.q", list_text(L_, asked), list_text(L_, given)),
                       say(L_, "ex.constants.a", list_text(L_, answers)));
  }

  void minimum(std::vector<std::pair<std::string, std::string>>& items) const {
    std::vector<std::string> parts;
    for (const auto& mv : a_.grid.per_angle) {
      if (!mv.certified || mv.discrete) return;  // only when every minimum is proved
      parts.push_back(say(L_, "ex.minimum.item", angle(mv.angle), mv.minimum));
    }
    if (parts.empty()) return;
    items.emplace_back(tr(L_, "ex.minimum.q"), say(L_, "ex.minimum.a", list_text(L_, parts)));
  }
};

}  // namespace

std::optional<LatexSection> exercises_section(const symbolic::Analysis& a, const numeric::ReportStudy& study,
                                              const LatexOptions& options) {
  return Exercises(a, study, options).section();
}

LatexSection worked_section(const symbolic::Model& model, const numeric::WorkedCalibration& w,
                            const LatexOptions& options) {
  return Worked(model, w, options).section();
}

}  // namespace harmonid::reports
