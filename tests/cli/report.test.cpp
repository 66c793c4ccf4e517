#include "cli/report.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/common.h"
#include "fixtures/command.h"
#include "fixtures/report.h"
#include "numeric/fixed_angles.h"
#include "reports/latex_programs.h"
#include "reports/plot.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
namespace fs = std::filesystem;

namespace {

using harmonid::testing::has;
using harmonid::testing::read_file;
using harmonid::testing::short_report;
using harmonid::testing::TempDir;

}  // namespace

TEST_CASE("report: the seed's LaTeX with the aliasing rules and the optimal programs", "[cli][report]") {
  TempDir dir;
  const cli::ReportOptions o = short_report(dir, "seed.tex");
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  CHECK(has(tex, "\\paragraph{Aliasing of equally spaced values.}"));
  CHECK(has(tex, "The figures are for $A = 90^\\circ$."));
  CHECK(has(tex, "\\section{Optimal programs}"));
  // The Ds study's candidates gain the values where every stand error drops out: said.
  CHECK(has(tex, "vanishes whatever the other angles, $\\alpha_2 = 145.75^\\circ$ and $\\alpha_2 = 325.75^\\circ$"));
  CHECK(has(tex, "on a $10^\\circ$ step"));
  CHECK(has(tex, "\\label{fig:study}"));
  CHECK(has(tex, "{$\\omega_{YZ}$};"));  // a plot's title
  CHECK(has(tex, "the invariance value found above"));
  // The programs section comes before the numeric verification.
  CHECK(tex.find("\\section{Optimal programs}") < tex.find("\\section{Numeric verification}"));
  // The programs refined off the 10 deg candidates, as design refines them; said.
  CHECK(has(tex, "refined off the candidates"));
  CHECK(has(tex, "rounded to $0.01^\\circ$"));
  cli::ReportOptions candidates = o;
  candidates.resolution = 0;
  candidates.output = dir.file("candidates.tex");
  REQUIRE(cli::run_report(candidates, out) == cli::kOk);
  const std::string on = read_file(candidates.output);
  CHECK(has(on, "\\section{Optimal programs}"));
  CHECK_FALSE(has(on, "refined off the candidates"));
  CHECK(on != tex);
  cli::ReportOptions none = o;
  none.programs = false;
  none.output = dir.file("none.tex");
  REQUIRE(cli::run_report(none, out) == cli::kOk);
  const std::string without = read_file(none.output);
  CHECK_FALSE(has(without, "\\section{Optimal programs}"));
  CHECK(has(without, "Aliasing of equally spaced values"));
}

TEST_CASE("report: the criteria asked for, at a given azimuth", "[cli][report]") {
  TempDir dir;
  cli::ReportOptions o = short_report(dir, "a.tex");
  o.fix = {"A=270"};
  o.criteria = {"A", "minimax"};
  o.lang = "ru";
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  CHECK(has(tex, "\\section{Оптимальные программы идентификации}"));
  CHECK(has(tex, "минимакс & "));
  CHECK(has(tex, "$A$ & "));
  CHECK(has(tex, "$A = 270^\\circ$"));
  CHECK_FALSE(has(tex, "значение, найденное выше"));  // the azimuth was given
}

TEST_CASE("report: both halves of the invariance and the position table, en and ru", "[cli][report]") {
  TempDir dir;
  for (const std::string lang : {"en", "ru"}) {
    cli::ReportOptions o = short_report(dir, "seed-" + lang + ".tex");
    o.lang = lang;
    std::ostringstream out;
    REQUIRE(cli::run_report(o, out) == cli::kOk);
    const std::string tex = read_file(o.output);
    const bool en = lang == "en";
    // The regressors of er3 and gP vanish at A = 90 deg; the known term is stationary there,
    // with its second derivative U_N sin(alpha2) computed.
    CHECK(has(tex, en ? "The regressors of $\\varepsilon_{r3}$ and $\\gamma_P$ vanish at every position"
                      : "Регрессоры $\\varepsilon_{r3}$ и $\\gamma_P$ обращаются в нуль во всех положениях"));
    CHECK(has(tex, en ? "enters only at second order" : "лишь во втором порядке малости"));
    CHECK(has(tex, "\\tfrac12\\,\\delta A^2\\left(U_{N}\\sin\\alpha_2\\right)"));
    // The position table of the D-optimal 3 x 6 grid, with the quantities and the marks.
    CHECK(has(tex, en ? "\\section{Positions of the program}" : "\\section{Положения программы}"));
    CHECK(has(tex, en ? "the $D$-optimal grid $3\\times 6$" : "$D$-оптимальной сетки $3\\times 6$"));
    CHECK(has(tex, "$\\mathbf{e}_Y$ & $U_Y$ & $g_Y$"));
    CHECK(has(tex, "$\\checkmark$"));
    CHECK(has(tex, en ? "No position of the program excites $\\varepsilon_{r3}$ and $\\gamma_P$"
                      : "Ни одно положение программы не возбуждает $\\varepsilon_{r3}$ и $\\gamma_P$"));
    if (en) CHECK(tex.find("\\section{Optimal programs}") < tex.find("\\section{Positions of the program}"));
  }
}

TEST_CASE("report: bad options are exit status 2 and write nothing", "[cli][report]") {
  TempDir dir;
  const std::string out = dir.file("r.tex");
  for (const std::string args : {"--criteria X", "--compare Q", "--step 400", "--step -2", "--starts -1", "--lang de",
                                 "--resolution -1", "--resolution 360"}) {
    INFO(args);
    harmonid::testing::expect_bad_input(
        harmonid::testing::run_harmonid("report dtg-horizontal-stand " + args + " -o " + out), "");
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("report: each plot of the programs has one scale factor and fixed-point labels", "[cli][report]") {
  // Standard deviations of 1e-5 (accelerometer biases) and of 1e-3 (the seed's drifts): every
  // plot's factor 10^-k puts its smallest value in [1, 10), its ticks are labelled in fixed
  // point in that unit, and every value lies inside its box.
  for (const auto& [model, lang] : {std::pair<std::string, reports::Lang>{"accelerometer-triad-six-position", reports::Lang::En},
                                    {"dtg-horizontal-stand", reports::Lang::Ru}}) {
    TempDir dir;
    const auto f = harmonid::testing::report_fixture(short_report(dir, "p.tex", model, 15));
    REQUIRE(f->study.study);
    reports::LatexOptions o;
    o.lang = lang;
    const auto grids = reports::study_plots(*f->study.study, o);
    REQUIRE_FALSE(grids.empty());
    std::size_t plots = 0;
    for (const auto& g : grids)
      for (std::size_t p = 0; p < g.panels.size(); ++p, ++plots) {
        const reports::PlotPanel& panel = g.panels[p];
        INFO(model << ": " << panel.title);
        double bottom = HUGE_VAL;
        const double unit = std::pow(10.0, panel.y.exponent);
        for (const auto& series : panel.series)
          for (const auto& [n, v] : series.points) {
            bottom = std::min(bottom, v);
            CHECK(v * unit >= panel.y.min);
            CHECK(v * unit <= panel.y.max);
            CHECK(n >= panel.x.min);
            CHECK(n <= panel.x.max);
          }
        REQUIRE(bottom > 0);
        REQUIRE(bottom < HUGE_VAL);
        CHECK(bottom * unit >= 1 - 1e-12);
        CHECK(bottom * unit < 10);
        REQUIRE(panel.y.ticks.size() >= 2);
        REQUIRE(panel.y.labels.size() == panel.y.ticks.size());
        for (const auto& l : panel.y.labels) {
          CHECK(l.find('e') == std::string::npos);
          CHECK(has(l, lang == reports::Lang::Ru ? "." : "{,}") == false);
        }
        // N and its values under the lowest plot of each column only.
        const bool lowest = p + g.columns >= g.panels.size();
        CHECK(panel.x.labels.empty() == !lowest);
        CHECK((panel.y.label.empty()) == (p % g.columns != 0));
      }
    CHECK(plots >= 5);
    // The same plots in the report, with their figure.
    cli::ReportOptions ro = short_report(dir, "p.tex", model, 15);
    ro.lang = lang == reports::Lang::Ru ? "ru" : "en";
    std::ostringstream out;
    REQUIRE(cli::run_report(ro, out) == cli::kOk);
    const std::string tex = read_file(ro.output);
    CHECK(has(tex, reports::tikz_plot(grids.front())));
    CHECK(has(tex, "\\label{fig:study}"));
  }
}

// A fixed angle with no invariance value and no --fix: the programs are not designed, and the
// report says why and what to give (it had left the section out without a word).
TEST_CASE("report: programs that need a fixed angle's value say so in both languages", "[cli][report]") {
  for (const std::string lang : {"en", "ru"}) {
    TempDir dir;
    cli::ReportOptions o = short_report(dir, "p.tex", "dtg-two-channel", 15);
    o.lang = lang;
    std::ostringstream out;
    REQUIRE(cli::run_report(o, out) == cli::kOk);
    const std::string tex = read_file(o.output);
    CHECK(has(tex, lang == "en" ? "No optimal programs were computed: a program is designed at one value"
                                : "Оптимальные программы не рассчитаны: программа строится"));
    CHECK(has(tex, "\\texttt{--fix A=DEG}"));
    CHECK_FALSE(has(tex, "\\label{fig:study}"));
    o.fix = {"A=90"};
    REQUIRE(cli::run_report(o, out) == cli::kOk);
    const std::string fixed = read_file(o.output);
    CHECK_FALSE(has(fixed, "\\texttt{--fix A=DEG}"));
    CHECK(has(fixed, "\\label{fig:study}"));
  }
}

// A stand tilted by eps about its outer axis: every parameter of interest is identifiable where
// U_N cos(A) cos(eps) + U_L sin(eps) = 0, that is cos(A) = -tan(phi) tan(eps), values that depend
// on the constants (122.314 and 237.686 deg at phi = 55.75, eps = 20 deg). The design and the
// report name them for --fix; they had said that no value identifies the interest.
TEST_CASE("report and design: values of a fixed angle that depend on the constants are named for --fix",
          "[cli][report]") {
  const double d2r = M_PI / 180;
  const double a = std::acos(-std::tan(55.75 * d2r) * std::tan(20 * d2r)) / d2r;
  const std::string first = fmt::format("{:.3f}", a), second = fmt::format("{:.3f}", 360 - a);
  REQUIRE(first == "122.314");
  TempDir dir;
  const std::string model = dir.write("tilted.yaml",
    "name: tilted\n"
    "angles:\n"
    "  alpha1: {}\n"
    "  alpha2: {}\n"
    "  A: {fixed: true}\n"
    "constants:\n"
    "  Omega: 15.041067\n"
    "  phi: 55.75*deg\n"
    "  eps: 20*deg\n"
    "  U_N: Omega*cos(phi)\n"
    "  U_L: Omega*sin(phi)\n"
    "parameters:\n"
    "  w: [w0, wX, wY, wZ, wYZ]\n"
    "  gamma: [er1, er3, gP]\n"
    "interest: [w]\n"
    "linearize: true\n"
    "definitions:\n"
    "  Omega_L: [0, U_N, U_L]\n"
    "  g_L: [0, 0, -1]\n"
    "  o: [sin(A)*cos(eps), cos(A)*cos(eps), sin(eps)]\n"
    "  ww: [-sin(A)*sin(eps), -cos(A)*sin(eps), cos(eps)]\n"
    "  v: cross(o, ww)\n"
    "  P0: hcat(o, ww, v)\n"
    "  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(ww, alpha1) * P0\n"
    "  g_B: transpose(P) * g_L\n"
    "  gX: entry(g_B, 1)\n"
    "  gY: entry(g_B, 2)\n"
    "  gZ: entry(g_B, 3)\n"
    "measurements:\n"
    "  I_Y: dot(col(P, 2), Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ + wYZ*gY*gZ\n");
  const symbolic::Model m = cli::load_model(model);
  CHECK_THROWS_WITH(numeric::analysis_with_fixed_angles(m, {}),
                    Catch::Contains("values that depend on the constants: A = " + first + ", " + second + " deg"));
  cli::ReportOptions o = short_report(dir, "t.tex", model, 15);
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  CHECK(has(tex, "depend on the constants (see the section Invariance): $" + first + "^\\circ$, $" + second +
                     "^\\circ$ at their values"));
  CHECK(has(tex, "\\texttt{--fix A=DEG}"));
}

}  // namespace HARMONID_TEST_UNIT
