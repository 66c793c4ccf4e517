// The report's teaching material: the worked calibration of a model with a truth file, as
// the commands simulate and estimate compute it, and the appendix of exercises.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli/common.h"
#include "cli/report.h"
#include "fixtures/command.h"
#include "fixtures/report.h"
#include "numeric/program.h"
#include "numeric/report_study.h"
#include "numeric/truth.h"
#include "symbolic/analysis.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using nlohmann::json;

namespace {

using harmonid::testing::has;
using harmonid::testing::named;
using harmonid::testing::quoted;
using harmonid::testing::read_file;
using harmonid::testing::report_fixture;
using harmonid::testing::run_harmonid;
using harmonid::testing::short_report;
using harmonid::testing::TempDir;

const std::string kModels = HARMONID_TEST_MODELS;
const std::string kTruth = kModels + "/truth/dtg-horizontal-stand.yaml";

// As the report writes a figure: `decimals` after the point, never "-0.00", in math.
std::string fixed(double x, int decimals) {
  std::string s = fmt::format("{:.{}f}", x, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}
int decimals_of(double std) { return 1 - static_cast<int>(std::floor(std::log10(std))); }

}  // namespace

TEST_CASE("report: the seed's worked calibration is what simulate and estimate give", "[cli][report][worked]") {
  TempDir dir;
  const cli::ReportOptions o = short_report(dir, "seed.tex");
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  REQUIRE(has(tex, "\\section{Worked calibration}"));
  CHECK(tex.find("\\section{Optimal programs}") < tex.find("\\section{Worked calibration}"));
  CHECK(has(tex, "the equally spaced $3\\times 6$ grid of the comparative study"));
  CHECK(has(tex, "from the seed 1."));
  CHECK(has(tex, "\\label{fig:residuals}"));
  CHECK(has(tex, "{$e_i/\\sigma$}"));  // the residual plot's axis

  const auto seed = report_fixture(o);
  REQUIRE(seed->study.worked);
  const numeric::WorkedCalibration& w = *seed->study.worked;
  // The program is the shipped 3 x 6 grid, at the invariance value A = 90 deg.
  std::set<std::vector<double>> grid, shipped;
  for (const auto& r : w.program.rows) grid.insert(r.angles_deg);
  for (const auto& r : numeric::read_program_csv(kModels + "/programs/dtg-3x6.csv", seed->model).rows)
    shipped.insert(r.angles_deg);
  CHECK(grid == shipped);
  CHECK(w.program.fixed_deg.at("A") == 90);

  // One trial of simulate, written as data, then estimate: the report's table holds its figures.
  const std::string program = dir.write("P.csv", numeric::program_csv(w.program));
  const std::string data = dir.file("D.csv");
  const auto sim = run_harmonid("simulate dtg-horizontal-stand --program " + quoted(program) + " --truth " +
                                quoted(kTruth) + " --trials 1 --seed 1 --write-data " + quoted(data));
  REQUIRE(sim.status == 0);
  const auto est = run_harmonid("estimate dtg-horizontal-stand --program-data " + quoted(data) + " --json -");
  REQUIRE(est.status == 0);
  const json e = json::parse(est.out);
  std::size_t estimated = 0;
  for (const auto& p : e["parameters"]) {
    if (p["estimate"].is_null()) continue;
    ++estimated;
    const double value = p["estimate"], std = p["std"];
    const int d = decimals_of(std);
    INFO(p["name"]);
    CHECK(has(tex, "$" + fixed(value, d) + " \\pm " + fixed(std, d) + "$"));
    const double truth = w.truth.values[*seed->model.find_parameter(p["name"])];
    CHECK(has(tex, "$" + fixed((value - truth) / std, 2) + "$"));
  }
  CHECK(estimated == 8);  // er3 and gP are not identifiable at A = 90 deg
  CHECK(has(tex, fmt::format("Rank 8, {} degrees of freedom", e["dof"].get<int>())));

  // The bias the invariance avoids: er3 and gP vanish at A = 90 deg; omitted at A = 60 deg
  // they bias w0 and wY by more than their standard deviation, at A = 90 deg by nothing.
  REQUIRE(w.bias);
  const numeric::InvarianceBias& b = *w.bias;
  CHECK(b.invariance_deg == 90);
  CHECK(b.off.angle_deg == 60);
  std::vector<std::string> omitted;
  for (std::size_t q : b.omitted) omitted.push_back(seed->model.parameters[q].name);
  CHECK(omitted == std::vector<std::string>{"er3", "gP"});
  CHECK(has(tex, "the regressors of $\\varepsilon_{r3}$ and $\\gamma_P$ vanish identically"));
  numeric::Program at60 = w.program;
  at60.fixed_deg["A"] = 60;
  const std::string program60 = dir.write("P60.csv", numeric::program_csv(at60));
  const auto s60 = run_harmonid("simulate dtg-horizontal-stand --program " + quoted(program60) + " --truth " +
                                quoted(kTruth) + " --omit er3,gP --trials 1000 --seed 1 --json -");
  REQUIRE(s60.status == 0);
  const json j60 = json::parse(s60.out);
  std::size_t biased = 0;
  for (const auto& p : j60["parameters"]) {
    if (!p["interest"].get<bool>()) continue;
    const std::size_t q = *seed->model.find_parameter(p["name"]);
    const auto& mine = *b.off.simulation.parameters[q].stats;
    const double bias = p["program_bias"], std = p["predicted_std"], mean_error = p["mean_error"];
    INFO(p["name"]);
    CHECK(mine.program_bias == Approx(bias).margin(1e-15));
    CHECK(mine.mean_error == Approx(mean_error).margin(1e-15));
    const int d = decimals_of(std) + 1;
    CHECK(has(tex, "$" + fixed(mean_error, d) + "$"));
    CHECK(has(tex, "$" + fixed(bias / std, 2) + "$"));
    if (std::fabs(bias / std) > 1) ++biased;
    const auto& at90 = *b.at.simulation.parameters[q].stats;
    CHECK(std::fabs(at90.program_bias / at90.predicted_std) < 1);
    CHECK(std::fabs(at90.mean_error / at90.predicted_std) < 1);
  }
  CHECK(biased == 2);  // w0 and wY
  CHECK(has(tex, "; at $A = 90^\\circ$ it is $0.00$."));

  // Russian: the same section, with the decimal comma.
  cli::ReportOptions ru = o;
  ru.lang = "ru";
  ru.output = dir.file("ru.tex");
  REQUIRE(cli::run_report(ru, out) == cli::kOk);
  const std::string rtex = read_file(ru.output);
  CHECK(has(rtex, "\\section{Модельный пример калибровки}"));
  CHECK(has(rtex, "равномерная сетка $3\\times 6$ из сравнительного анализа программ"));
  CHECK(has(rtex, "\\label{fig:residuals}"));
  const auto& w0 = named(e["parameters"], "w0");
  const int d = decimals_of(w0["std"]);
  std::string w0_ru;
  for (char c : fixed(w0["estimate"], d) + " \\pm " + fixed(w0["std"], d)) w0_ru += c == '.' ? std::string("{,}") : std::string(1, c);
  CHECK(has(rtex, "$" + w0_ru + "$"));
  CHECK(has(rtex, "Смещение, которого позволяет избежать инвариантность."));

  // Without the programs there is no program to simulate: no section, no error.
  cli::ReportOptions none = o;
  none.programs = false;
  none.output = dir.file("none.tex");
  REQUIRE(cli::run_report(none, out) == cli::kOk);
  CHECK_FALSE(has(read_file(none.output), "Worked calibration"));
}

TEST_CASE("report: a model without a truth file has no worked calibration", "[cli][report][worked]") {
  TempDir dir;
  CHECK(numeric::truth_file_beside(cli::resolve_model("accelerometer-triad-six-position")).empty());
  CHECK_FALSE(numeric::truth_file_beside(cli::resolve_model("dtg-horizontal-stand")).empty());
  const cli::ReportOptions o = short_report(dir, "acc.tex", "accelerometer-triad-six-position");
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  CHECK(has(tex, "\\section{Optimal programs}"));
  CHECK_FALSE(has(tex, "Worked calibration"));
  CHECK_FALSE(has(tex, "\\appendix"));  // no exercises unless asked for
}

TEST_CASE("report --exercises: the answers are the analysis' figures", "[cli][report][exercises]") {
  TempDir dir;
  cli::ReportOptions o = short_report(dir, "ex.tex");
  o.exercises = true;
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  REQUIRE(has(tex, "\\appendix\n\\section{Exercises}"));
  const std::string answers = tex.substr(tex.find("\\subsection*{Answers}"));
  const auto seed = report_fixture(o);
  const symbolic::Analysis& a = seed->analysis;
  // The invariance values of A.
  REQUIRE(a.invariance.size() == 1);
  std::string values;
  for (const auto& v : a.invariance[0].values) values += (values.empty() ? "" : ",\\allowbreak\\ ") + fmt::format("{:g}^\\circ", v.degrees);
  CHECK(values == "90^\\circ,\\allowbreak\\ 270^\\circ");
  CHECK(has(answers, "\\item $A = " + values + "$."));
  CHECK(has(answers, "the regressors of $\\varepsilon_{r3}$ and $\\gamma_P$ vanish identically"));
  // The first equally spaced grid from 0 that loses rank, and what it hides.
  const numeric::EqualSpacingRule* lost = nullptr;
  for (const auto& r : *seed->study.spacing)
    if (!lost && !r.full_rank && r.offset_deg == 0) lost = &r;
  REQUIRE(lost);
  CHECK(lost->count == 3);
  CHECK(has(tex, "Show that three equally spaced values of $\\alpha_2$ from $0^\\circ$"));
  CHECK(has(answers, fmt::format("the rank falls from {} to {}", seed->study.fixed->identifiability.rank, lost->aliasing.rank)));
  CHECK(has(answers, "$\\omega_Z - 2\\,\\omega_{YZ}$ is hidden"));
  // The derived constants at the model's values, with their units.
  const auto constants = seed->model.constant_values();
  CHECK(has(answers, fmt::format("$U_{{N}} = {:.6g}$~deg/h", constants.at("U_N"))));
  CHECK(has(answers, fmt::format("$U_{{L}} = {:.6g}$~deg/h", constants.at("U_L"))));
  // The proved minimum numbers of values.
  std::string minimum;
  for (const auto& mv : a.grid.per_angle) {
    REQUIRE(mv.certified);
    minimum += (minimum.empty() ? "" : " and ") + fmt::format("${}$: {}", mv.angle == 0 ? "\\alpha_1" : "\\alpha_2", mv.minimum);
  }
  CHECK(has(answers, "\\item " + minimum + ". Each minimum is proved"));

  o.lang = "ru";
  o.output = dir.file("ex-ru.tex");
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string ru = read_file(o.output);
  CHECK(has(ru, "\\section{Упражнения}"));
  CHECK(has(ru, "\\subsection*{Ответы}"));
  std::string un = fmt::format("{:.6g}", constants.at("U_N"));
  un.replace(un.find('.'), 1, "{,}");
  CHECK(has(ru, "$U_{N} = " + un + "$~°/ч"));
  CHECK(has(ru, "\\item $A = 90^\\circ;\\allowbreak\\ 270^\\circ$."));
  CHECK(has(ru, "Покажите, что три равноотстоящих значения угла $\\alpha_2$"));
  CHECK(has(ru, fmt::format("\\item $\\alpha_1$~--- {} и $\\alpha_2$~--- {}. Каждый минимум доказан",
                            a.grid.per_angle[0].minimum, a.grid.per_angle[1].minimum)));
}

TEST_CASE("report: a model with mountings has a worked calibration, as simulate and estimate give it",
          "[cli][report][worked][mountings]") {
  TempDir dir;
  const std::string name = "gyro-triad-single-axis-mountings";
  const cli::ReportOptions o = short_report(dir, "mountings.tex", name, 30);
  std::ostringstream out;
  REQUIRE(cli::run_report(o, out) == cli::kOk);
  const std::string tex = read_file(o.output);
  REQUIRE(has(tex, "\\section{Worked calibration}"));
  CHECK(has(tex, "$M \\in \\{0,\\allowbreak\\ 120,\\allowbreak\\ 240\\}$: "));  // no fixed angle to name

  const auto fixture = report_fixture(o);
  const symbolic::Model& model = fixture->model;
  REQUIRE_FALSE(fixture->truth_file.empty());
  REQUIRE(fixture->study.worked);
  const numeric::WorkedCalibration& w = *fixture->study.worked;
  std::set<double> mountings;
  for (const auto& r : w.program.rows) mountings.insert(r.angles_deg[1]);
  CHECK(mountings == std::set<double>{0, 120, 240});

  const std::string program = dir.write("P.csv", numeric::program_csv(w.program));
  const std::string data = dir.file("D.csv");
  const auto sim = run_harmonid("simulate " + name + " --program " + quoted(program) + " --truth " +
                                harmonid::testing::quoted(fixture->truth_file) + " --trials 1 --seed 1 --write-data " + quoted(data));
  REQUIRE(sim.status == 0);
  const auto est = run_harmonid("estimate " + name + " --program-data " + quoted(data) + " --json -");
  REQUIRE(est.status == 0);
  const json e = json::parse(est.out);
  for (const auto& p : e["parameters"]) {
    INFO(p["name"]);
    REQUIRE_FALSE(p["estimate"].is_null());
    const double value = p["estimate"], std = p["std"];
    const int d = decimals_of(std);
    CHECK(has(tex, "$" + fixed(value, d) + " \\pm " + fixed(std, d) + "$"));
    const double truth = w.truth.values[*model.find_parameter(p["name"])];
    CHECK(std::fabs(value - truth) <= 4 * std);
  }
  CHECK(e["dof"] == 3 * w.program.rows.size() - 14);
  CHECK(has(tex, fmt::format("Rank 14, {} degrees of freedom", e["dof"].get<int>())));
  CHECK(has(tex, "} $\\mathrm{W\\_Z}$}"));  // the legend: residuals of the written channels
  CHECK_FALSE(w.bias);  // no fixed angle, no invariance
}

}  // namespace HARMONID_TEST_UNIT
