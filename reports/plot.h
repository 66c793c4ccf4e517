// The reports' plots as data, drawn in plain TikZ. Every decision a plotting package would
// take while typesetting (the axis ranges, the ticks, the power of ten factored out of the tick
// labels, their decimals) is taken here, where it can be tested, and the picture TeX receives
// is a list of lines, marks and labels at coordinates already computed. That is most of the
// TeX time a report's plots had cost (pgfplots computes in TeX's arithmetic, a fifth of a
// second to load and a few hundredths for every axis), and no plot depends any more on how a
// package version places its labels.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "reports/language.h"

namespace harmonid::reports {

/// A mark at each point: a filled circle, square, triangle or diamond.
enum class PlotMark { Circle, Square, Triangle, Diamond };

/// The reports' series styles, in order: the same colour, line and mark for the k-th kind of
/// program or the k-th channel in every plot, and the TeX symbol of its mark for legends.
struct PlotStyle {
  const char* color;
  const char* dash;    // a TikZ dash style, empty: solid
  PlotMark mark;
  const char* symbol;  // math mode: \bullet, \blacksquare, ...
};
const PlotStyle& plot_style(std::size_t k);

/// One data series of a panel: points in data units, drawn as a polyline with marks, or as
/// vertical bars from y = 0 ending in marks (comb).
struct PlotSeries {
  std::vector<std::pair<double, double>> points;
  std::string color;       // an xcolor name: "blue", "black!60"
  std::string dash;        // a TikZ dash style, empty: solid ("dashed", "dotted", "dashdotted")
  PlotMark mark = PlotMark::Circle;
  bool comb = false;
};

/// One axis: its range and ticks in shown units (data times 10^exponent), the tick labels
/// (TeX, in fixed point), and its label.
struct PlotAxis {
  double min = 0, max = 1;
  std::vector<double> ticks;
  std::vector<std::string> labels;  // one per tick; empty: ticks without labels
  std::string label;                // TeX, empty: none
  int exponent = 0;                 // the factor 10^-exponent is printed above the axis when nonzero
};

/// One panel: a box with its axes, a title above and its series.
struct PlotPanel {
  std::string title;  // TeX
  PlotAxis x, y;
  std::vector<PlotSeries> series;
  bool y_grid = false;  // horizontal lines at the y ticks
};

/// Panels in rows of `columns`, each box width x height centimetres, hsep and vsep apart.
struct PlotGrid {
  std::vector<PlotPanel> panels;
  std::size_t columns = 1;
  double width = 4, height = 3, hsep = 1.3, vsep = 1.2;
};

/// The smallest power of ten 10^k with which the smallest positive value lies in [1, 10):
/// k = -floor(log10(min)); 0 when no value is positive.
int scale_exponent(const std::vector<double>& values);

/// Ticks at 1, 2, 2.5 or 5 times a power of ten, about `target` of them inside [lo, hi]
/// (at least two), and their labels in fixed point with as many decimals as the step needs
/// (a decimal comma in Russian); `whole`: whole steps only (counts, measurement numbers).
void nice_ticks(PlotAxis& axis, double lo, double hi, int target, Lang lang, bool whole = false);

/// Labels of explicit tick values, in fixed point with as many decimals as they need.
std::vector<std::string> tick_labels(const std::vector<double>& ticks, Lang lang);

/// The range of the values widened by `pad` of its length on both sides (by `pad` of their
/// magnitude, or 1, when they are all equal).
std::pair<double, double> padded_range(const std::vector<double>& values, double pad);

/// The tikzpicture of the grid (the environment included; no figure around it).
std::string tikz_plot(const PlotGrid& grid);

}  // namespace harmonid::reports
