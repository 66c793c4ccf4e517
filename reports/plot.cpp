// The reports' plots (reports/plot.h): axes, ticks and labels computed here, drawn in plain
// TikZ.
#include "reports/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace harmonid::reports {

namespace {

// The fewest decimals (up to twelve) that show every value exactly to rounding.
int decimals_of(const std::vector<double>& values) {
  for (int d = 0; d < 12; ++d) {
    const double f = std::pow(10.0, d);
    bool exact = true;
    for (double v : values) {
      const double s = v * f;
      if (std::fabs(s - std::round(s)) > 1e-6 * std::fabs(s)) exact = false;
    }
    if (exact) return d;
  }
  return 12;
}

std::string number(double v, int decimals, Lang lang) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0"
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (lang == Lang::Ru) {
    const std::size_t dot = s.find('.');
    if (dot != std::string::npos) s.replace(dot, 1, "{,}");
  }
  return "$" + s + "$";
}

const char* mark_name(PlotMark m) {
  switch (m) {
    case PlotMark::Circle: return "*";
    case PlotMark::Square: return "square*";
    case PlotMark::Triangle: return "triangle*";
    case PlotMark::Diamond: return "diamond*";
  }
  return "*";
}

// A coordinate in centimetres, to a hundredth of a millimetre.
std::string at(double x, double y) { return fmt::format("({:.3f},{:.3f})", x, y); }

// The width of a label of the tick labels' font, in centimetres, estimated from its digits and
// signs (the y axis' label is placed beside the widest).
double label_width(const std::string& tex) {
  double w = 0;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    const char c = tex[i];
    if (c == '$' || c == '{' || c == '}') continue;
    w += c == '-' ? 0.2 : (c == '.' || c == ',') ? 0.07 : 0.13;
  }
  return w;
}

void panel(std::string& s, const PlotPanel& p, double ox, double oy, double w, double h) {
  // An empty or undefined range draws its values in the middle of the box.
  const auto place = [](double v, double lo, double hi, double o, double len) {
    return hi > lo && std::isfinite(hi - lo) ? o + (v - lo) / (hi - lo) * len : o + len / 2;
  };
  const auto px = [&](double v) { return place(v, p.x.min, p.x.max, ox, w); };
  const auto py = [&](double v) { return place(v, p.y.min, p.y.max, oy, h); };
  const double tick = 0.1;
  if (p.y_grid)
    for (double t : p.y.ticks) s += "\\draw[black!15, very thin] " + at(ox, py(t)) + " -- " + at(ox + w, py(t)) + ";\n";
  s += "\\draw " + at(ox, oy) + " rectangle " + at(ox + w, oy + h) + ";\n";
  // Ticks inside the box on both sides, labels outside on the left and below.
  std::string marks;
  for (double t : p.x.ticks)
    marks += " " + at(px(t), oy) + " -- ++(0," + fmt::format("{}", tick) + ") " + at(px(t), oy + h) + " -- ++(0," +
             fmt::format("{}", -tick) + ")";
  for (double t : p.y.ticks)
    marks += " " + at(ox, py(t)) + " -- ++(" + fmt::format("{}", tick) + ",0) " + at(ox + w, py(t)) + " -- ++(" +
             fmt::format("{}", -tick) + ",0)";
  if (!marks.empty()) s += "\\draw" + marks + ";\n";
  for (std::size_t i = 0; i < p.x.labels.size() && i < p.x.ticks.size(); ++i)
    s += "\\node[anchor=north, inner sep=2pt, font=\\scriptsize] at " + at(px(p.x.ticks[i]), oy) + " {" + p.x.labels[i] +
         "};\n";
  double widest = 0;
  for (std::size_t i = 0; i < p.y.labels.size() && i < p.y.ticks.size(); ++i) {
    s += "\\node[anchor=east, inner sep=2pt, font=\\scriptsize] at " + at(ox, py(p.y.ticks[i])) + " {" + p.y.labels[i] +
         "};\n";
    widest = std::max(widest, label_width(p.y.labels[i]));
  }
  if (!p.x.label.empty())
    s += "\\node[anchor=north, font=\\small] at " + at(ox + w / 2, oy - (p.x.labels.empty() ? 0.1 : 0.4)) + " {" +
         p.x.label + "};\n";
  if (!p.y.label.empty())
    s += "\\node[anchor=south, rotate=90, font=\\small] at " + at(ox - widest - 0.15, oy + h / 2) + " {" + p.y.label +
         "};\n";
  if (p.y.exponent != 0)
    s += "\\node[anchor=south west, inner sep=1pt, font=\\scriptsize] at " + at(ox, oy + h) + " {$\\cdot 10^{" +
         std::to_string(-p.y.exponent) + "}$};\n";
  if (!p.title.empty())
    s += "\\node[anchor=south, font=\\small] at " + at(ox + w / 2, oy + h + (p.y.exponent != 0 ? 0.3 : 0.05)) + " {" +
         p.title + "};\n";
  const double scale = std::pow(10.0, p.y.exponent);
  for (const PlotSeries& r : p.series) {
    // A point without a finite value has no place in the box: left out (TeX would stop at it).
    std::vector<std::pair<double, double>> shown;
    for (const auto& [x, y] : r.points)
      if (std::isfinite(x) && std::isfinite(y * scale)) shown.push_back({x, y * scale});
    if (shown.empty()) continue;
    std::string coords;
    for (const auto& [x, y] : shown) coords += at(px(x), py(y));
    const std::string style = r.color + (r.dash.empty() ? "" : ", " + r.dash);
    if (r.comb) {
      std::string bars;
      for (const auto& [x, y] : shown) bars += " " + at(px(x), py(0)) + " -- " + at(px(x), py(y));
      s += "\\draw[thick, " + style + "]" + bars + ";\n";
      s += "\\draw[" + r.color + "] plot[only marks, mark=" + mark_name(r.mark) + ", mark size=1.6pt] coordinates {" +
           coords + "};\n";
    } else {
      s += "\\draw[thick, " + style + "] plot[mark=" + mark_name(r.mark) +
           ", mark size=1.6pt, mark options={solid}] coordinates {" + coords + "};\n";
    }
  }
}

}  // namespace

const PlotStyle& plot_style(std::size_t k) {
  static const PlotStyle styles[] = {{"blue", "", PlotMark::Circle, "\\bullet"},
                                     {"red", "dashed", PlotMark::Square, "\\blacksquare"},
                                     {"black!60", "dotted", PlotMark::Triangle, "\\blacktriangle"},
                                     {"teal", "dashdotted", PlotMark::Diamond, "\\blacklozenge"}};
  return styles[k % 4];
}

int scale_exponent(const std::vector<double>& values) {
  double bottom = 0;
  for (double v : values)
    if (std::isfinite(v) && v > 0) bottom = bottom > 0 ? std::min(bottom, v) : v;
  return bottom > 0 ? -static_cast<int>(std::floor(std::log10(bottom) + 1e-9)) : 0;
}

std::pair<double, double> padded_range(const std::vector<double>& values, double pad) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) return {0, 1};
  const double span = hi - lo;
  const double d = span > 1e-12 * std::max(std::fabs(lo), std::fabs(hi)) ? pad * span
                                                                           : pad * std::max(1.0, std::fabs(lo));
  return {lo - d, hi + d};
}

void nice_ticks(PlotAxis& axis, double lo, double hi, int target, Lang lang, bool whole) {
  axis.min = lo, axis.max = hi;
  axis.ticks.clear();
  const double raw = (hi - lo) / std::max(1, target);
  if (!(raw > 0) || !std::isfinite(raw)) return;
  static const double kMantissas[] = {1, 2, 2.5, 5};
  // The step of 1, 2, 2.5 or 5 times 10^k nearest the raw one (by ratio); a finer one while
  // fewer than two ticks fall inside.
  double e = std::pow(10.0, std::floor(std::log10(raw)));
  std::size_t m = 0;
  double best = HUGE_VAL;
  for (double scale : {1.0, 10.0})
    for (std::size_t j = 0; j < 4; ++j) {
      const double step = kMantissas[j] * e * scale;
      if (whole && std::fabs(step - std::round(step)) > 1e-9) continue;
      const double d = std::fabs(std::log(step / raw));
      if (d < best - 1e-12) best = d, m = j + (scale > 1 ? 4 : 0);
    }
  if (m >= 4) m -= 4, e *= 10;
  if (best == HUGE_VAL) m = 0, e = 1;  // whole steps over a range below one
  for (int guard = 0; guard < 8; ++guard) {
    const double step = kMantissas[m] * e;
    std::vector<double> ticks;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k)
      ticks.push_back(k * step);
    if (ticks.size() >= 2 || guard == 7 || (whole && step <= 1)) {
      axis.ticks = ticks;
      break;
    }
    if (m == 0) m = 4, e /= 10;
    --m;
    if (whole && std::fabs(kMantissas[m] * e - std::round(kMantissas[m] * e)) > 1e-9) m = 0;
  }
  axis.labels = tick_labels(axis.ticks, lang);
}

std::vector<std::string> tick_labels(const std::vector<double>& ticks, Lang lang) {
  const int d = decimals_of(ticks);
  std::vector<std::string> out;
  for (double t : ticks) out.push_back(number(t, d, lang));
  return out;
}

std::string tikz_plot(const PlotGrid& g) {
  std::string s = "\\begin{tikzpicture}\n";
  const std::size_t cols = std::max<std::size_t>(1, g.columns);
  for (std::size_t i = 0; i < g.panels.size(); ++i) {
    const double ox = static_cast<double>(i % cols) * (g.width + g.hsep);
    const double oy = -static_cast<double>(i / cols) * (g.height + g.vsep);
    panel(s, g.panels[i], ox, oy, g.width, g.height);
  }
  s += "\\end{tikzpicture}\n";
  return s;
}

}  // namespace harmonid::reports
