#include "reports/plot.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using reports::Lang;
using reports::PlotAxis;

namespace {

// A tick label back to its value: "$-2{,}5$" or "$-2.5$".
double value_of(std::string label) {
  std::string s;
  for (std::size_t i = 0; i < label.size(); ++i) {
    if (label.compare(i, 3, "{,}") == 0) {
      s += '.';
      i += 2;
    } else if (label[i] != '$') {
      s += label[i];
    }
  }
  return std::stod(s);
}

}  // namespace

TEST_CASE("plot ticks: equally spaced nice steps inside the range with exact fixed-point labels",
          "[reports][plot][property]") {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> mag(-6, 6), unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, mag(gen));
    const double lo = (unit(gen) - 0.5) * 20 * scale, hi = lo + (0.05 + unit(gen)) * scale;
    const int target = 2 + trial % 6;
    const Lang lang = trial % 2 ? Lang::Ru : Lang::En;
    PlotAxis a;
    reports::nice_ticks(a, lo, hi, target, lang);
    INFO(lo << " " << hi << " " << target);
    CHECK(a.min == lo);
    CHECK(a.max == hi);
    REQUIRE(a.ticks.size() >= 2);
    CHECK(a.ticks.size() <= static_cast<std::size_t>(3 * target + 1));
    const double step = a.ticks[1] - a.ticks[0];
    // 1, 2, 2.5 or 5 times a power of ten.
    const double e = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / e;
    CHECK((std::fabs(m - 1) < 1e-6 || std::fabs(m - 2) < 1e-6 || std::fabs(m - 2.5) < 1e-6 || std::fabs(m - 5) < 1e-6));
    std::set<std::string> distinct;
    REQUIRE(a.labels.size() == a.ticks.size());
    for (std::size_t i = 0; i < a.ticks.size(); ++i) {
      CHECK(a.ticks[i] >= lo - 1e-9 * step);
      CHECK(a.ticks[i] <= hi + 1e-9 * step);
      if (i > 0) CHECK(a.ticks[i] - a.ticks[i - 1] == Approx(step).epsilon(1e-9));
      // Fixed point, no exponent, the decimal sign of the language, and the tick's value.
      CHECK(a.labels[i].find('e') == std::string::npos);
      CHECK((lang == Lang::Ru ? a.labels[i].find('.') : a.labels[i].find("{,}")) == std::string::npos);
      CHECK(value_of(a.labels[i]) == Approx(a.ticks[i]).margin(1e-6 * step));
      distinct.insert(a.labels[i]);
    }
    CHECK(distinct.size() == a.labels.size());
    // The ticks span at least a third of the range: none is left nearly bare.
    CHECK(a.ticks.back() - a.ticks.front() >= (hi - lo) / 3);
  }
}

TEST_CASE("plot ticks: whole steps for counts and measurement numbers", "[reports][plot]") {
  for (int n = 1; n <= 400; ++n) {
    PlotAxis a;
    reports::nice_ticks(a, 0.5, n + 0.5, 10, Lang::En, true);
    INFO(n);
    REQUIRE(a.ticks.size() >= 1);
    for (std::size_t i = 0; i < a.ticks.size(); ++i) {
      CHECK(a.ticks[i] == std::round(a.ticks[i]));
      CHECK(a.labels[i].find('.') == std::string::npos);
    }
    if (n >= 2) CHECK(a.ticks.size() >= 2);
  }
}

TEST_CASE("plot scale: the factor puts the smallest positive value between 1 and 10", "[reports][plot]") {
  CHECK(reports::scale_exponent({0.00412, 0.0029}) == 3);
  CHECK(reports::scale_exponent({0.001}) == 3);
  CHECK(reports::scale_exponent({2.5e-5, 1}) == 5);
  CHECK(reports::scale_exponent({3.0, 12.0}) == 0);
  CHECK(reports::scale_exponent({45.0}) == -1);
  CHECK(reports::scale_exponent({0.0, -1.0}) == 0);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> mag(-12, 12);
  for (int i = 0; i < 1000; ++i) {
    const double v = std::pow(10.0, mag(gen));
    const double shown = v * std::pow(10.0, reports::scale_exponent({v, 2 * v}));
    CHECK(shown >= 1 - 1e-9);
    CHECK(shown < 10);
  }
}

TEST_CASE("plot: a panel's marks and labels are where its data are", "[reports][plot]") {
  reports::PlotPanel p;
  p.title = "$\\omega_0$";
  p.x.min = 0, p.x.max = 10, p.x.ticks = {0, 5, 10};
  p.x.labels = reports::tick_labels(p.x.ticks, Lang::En);
  p.y.exponent = 3;
  reports::nice_ticks(p.y, 1, 3, 4, Lang::Ru);
  p.series.push_back({{{0, 0.001}, {10, 0.003}}, "blue", "dashed", reports::PlotMark::Square, false});
  reports::PlotGrid g;
  g.panels = {p, p};
  g.columns = 2;
  g.width = 4, g.height = 2, g.hsep = 1;
  const std::string t = reports::tikz_plot(g);
  // Data (0, 1e-3) and (10, 3e-3) at the corners of the box: shown as 1 and 3 (10^-3).
  CHECK(t.find("plot[mark=square*, mark size=1.6pt, mark options={solid}] coordinates {(0.000,0.000)(4.000,2.000)}") !=
        std::string::npos);
  CHECK(t.find("coordinates {(5.000,0.000)(9.000,2.000)}") != std::string::npos);  // the second column
  CHECK(t.find("{$\\cdot 10^{-3}$}") != std::string::npos);
  CHECK(t.find("{$1{,}5$}") != std::string::npos);
  CHECK(t.find("{$\\omega_0$}") != std::string::npos);
  CHECK(t.rfind("\\begin{tikzpicture}", 0) == 0);
}

TEST_CASE("plot: points without a finite value and empty ranges give a picture TeX can draw", "[reports][plot]") {
  reports::PlotPanel p;
  p.x.min = 1, p.x.max = 1;  // an empty range
  reports::nice_ticks(p.y, -3, 3, 6, Lang::En, true);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  p.series.push_back({{{1, 0.5}, {2, nan}, {3, inf}, {nan, 1}}, "blue", "", reports::PlotMark::Circle, true});
  p.series.push_back({{{1, nan}}, "red", "dashed", reports::PlotMark::Square, false});
  reports::PlotGrid g;
  g.panels = {p};
  const std::string t = reports::tikz_plot(g);
  CHECK(t.find("nan") == std::string::npos);
  CHECK(t.find("inf") == std::string::npos);
  CHECK(t.find("coordinates {(2.000,1.750)}") != std::string::npos);  // the one finite point, mid-box in x
  CHECK(t.find("red") == std::string::npos);                           // a series with no finite point
}

}  // namespace HARMONID_TEST_UNIT
