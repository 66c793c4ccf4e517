// The stand library (models/): each model's analysis as harmonid derives it, confirmed by
// the numeric checks; the six-position accelerometer program; reports for every model.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli/common.h"
#include "cli/report.h"
#include "cli/verify.h"
#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/json.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/printing.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::shipped_model_path;
using Json = reports::Json;

namespace {

struct Loaded {
  symbolic::Model model;
  Json json;  ///< analyze --json, with the numeric checks
};

Loaded analyze_shipped(const std::string& name, const std::map<std::string, double>& fix = {}) {
  Loaded out{symbolic::load_model_file(shipped_model_path(name)), {}};
  symbolic::AnalysisOptions o;
  o.fix = fix;
  const symbolic::Analysis a = symbolic::analyze(out.model, o);
  const numeric::NumericChecks c = numeric::check_analysis(a, out.model.constant_values(), 1);
  out.json = reports::analysis_json(a, &c);
  return out;
}

std::vector<std::vector<std::string>> blocks(const Json& j) {
  std::vector<std::vector<std::string>> out;
  for (const auto& b : j["blocks"]) out.push_back(b["parameters"].get<std::vector<std::string>>());
  return out;
}

std::vector<std::string> strings(const Json& j) { return j.get<std::vector<std::string>>(); }

void checks_pass(const Json& j) {
  INFO(j["numeric_checks"].dump(1));
  CHECK(j["numeric_checks"]["all_passed"].get<bool>());
}

using Blocks = std::vector<std::vector<std::string>>;

}  // namespace

TEST_CASE("library: both DTG channels share the stand errors", "[models][library]") {
  const Loaded l = analyze_shipped("dtg-two-channel");
  const Json& j = l.json;
  checks_pass(j);
  // The second channel sees er3 and gP through sin(alpha1) (U_L*sin(alpha1) and
  // U_L*sin(alpha1)*cos(alpha2)), which channel I_Y lacks: that pins them and separates
  // the seed's pairs w0/gP and wY/er3, for every azimuth.
  CHECK(j["rank"] == 15);
  CHECK(j["null_space"].empty());
  CHECK(j["identifiable_combinations"].empty());
  CHECK(j["interest_identifiable"].get<bool>());
  CHECK(strings(j["degenerate_when"]) == std::vector<std::string>{"U_L", "U_N"});
  CHECK(j["invariance"][0]["generic"].get<bool>());
  CHECK(j["min_distinct_values"]["alpha1"] == 3);
  CHECK(j["min_distinct_values"]["alpha2"] == 3);
  CHECK(blocks(j) == Blocks{{"w0", "wY", "dX", "dZ", "dYZ", "er1", "er3", "gP"},
                            {"wX", "wZ", "wYZ", "d0", "dY", "PsiX", "PsiZ"}});
  // At A = 90 deg the rank stays 15 and the blocks split further.
  const Loaded at90 = analyze_shipped("dtg-two-channel", {{"A", 90}});
  checks_pass(at90.json);
  CHECK(at90.json["rank"] == 15);
  CHECK(blocks(at90.json) == Blocks{{"w0", "wY", "dZ", "dYZ", "er1"},
                                    {"wX", "PsiZ"},
                                    {"wZ", "wYZ", "d0", "dY", "PsiX"},
                                    {"dX", "er3", "gP"}});
}

TEST_CASE("library: DTG on a stand with a vertical outer axis", "[models][library]") {
  const Loaded l = analyze_shipped("dtg-vertical-stand");
  const Json& j = l.json;
  checks_pass(j);
  // The instrument's X axis lies along the inner axis, which stays horizontal: gX = 0 in
  // every position, so wX does not enter the measurement at all.
  CHECK(j["rank"] == 9);
  REQUIRE(j["null_space"].size() == 1);
  CHECK(j["null_space"][0] == Json({{"wX", "1"}}));
  CHECK_FALSE(j["interest_identifiable"].get<bool>());
  CHECK(strings(j["degenerate_when"]) == std::vector<std::string>{"U_L", "U_N"});
  CHECK(j["min_distinct_values"]["alpha1"] == 4);
  CHECK(j["min_distinct_values"]["alpha2"] == 3);
  // The anisoelastic term gY*gZ = -sin(2*alpha1)/2 has its own harmonic of alpha1.
  CHECK(blocks(j) == Blocks{{"w0", "PsiZ"}, {"wY", "wZ", "e1", "e2", "gP", "PsiX"}, {"wYZ"}});
}

namespace {

// The minimal grid sizes in the order analyze lists them, e.g. "2x3".
std::vector<std::string> grid_sizes(const Json& j) {
  std::vector<std::string> out;
  for (const auto& g : j["minimal_grids"]) {
    std::string s;
    for (const auto& [angle, n] : g["sizes"].items()) s += (s.empty() ? "" : "x") + std::to_string(n.get<int>());
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("library: gyro triad on a three-axis stand", "[models][library]") {
  const Loaded l = analyze_shipped("gyro-triad-three-axis");
  const Json& j = l.json;
  checks_pass(j);
  CHECK(j["rank"] == 14);
  CHECK(j["null_space"].empty());
  CHECK(j["interest_identifiable"].get<bool>());
  // At the equator the Earth rate points north and e2 (about north) does not turn it.
  CHECK(strings(j["degenerate_when"]) == std::vector<std::string>{"U_L"});
  CHECK(blocks(j) == Blocks{{"bX", "mXY"},
                            {"bY", "sX", "sY", "sZ", "mXZ", "mZX", "e1", "e2"},
                            {"bZ", "mZY"},
                            {"mYX", "mYZ"}});
  // With two angles over the continuum, one value of the third suffices.
  CHECK(j["grid_conditions"]["per_angle"]["alpha1"]["minimum"] == 1);
  CHECK(j["grid_conditions"]["per_angle"]["alpha3"]["minimum"] == 1);
  // Together they do not: one position gives 3 equations for 14 unknowns. The minimal grids
  // are the six orders of 1 x 2 x 3 (6 positions, 18 rows) and 2 x 2 x 2; 1 x 2 x 2 gives at
  // most 12 rows, 1 x 1 x 3 at most 9.
  CHECK(grid_sizes(j) == std::vector<std::string>{"1x2x3", "1x3x2", "2x1x3", "2x3x1", "3x1x2",
                                                  "3x2x1", "2x2x2"});
  for (const auto& g : j["minimal_grids"]) CHECK(g["proved_minimal"].get<bool>());
  CHECK(j["min_distinct_values"] == Json({{"alpha1", 1}, {"alpha2", 2}, {"alpha3", 3}}));
}

TEST_CASE("library: accelerometer triad and the six-position test", "[models][library]") {
  const Loaded l = analyze_shipped("accelerometer-triad-six-position");
  const Json& j = l.json;
  checks_pass(j);
  CHECK(j["rank"] == 18);
  CHECK(j["null_space"].empty());
  CHECK(j["degenerate_when"].empty());
  CHECK(j["grid_conditions"]["per_angle"]["alpha1"]["minimum"] == 2);
  CHECK(j["grid_conditions"]["per_angle"]["alpha2"]["minimum"] == 4);
  // Jointly 2 x 4 is short at random grids (not proved for every grid), so the grids found
  // are 2 x 5 and 3 x 4, their minimality open; 1 x 5 is proved short (5 positions give a
  // channel 5 of its 6 directions).
  CHECK(grid_sizes(j) == std::vector<std::string>{"2x5", "3x4"});
  CHECK_FALSE(j["minimal_grids"][0]["proved_minimal"].get<bool>());
  CHECK(j["min_distinct_values"] == Json({{"alpha1", 2}, {"alpha2", 5}}));

  // The classic six-position program: bias and misalignments identified; the scale factor
  // only together with the cubic coefficient, since f^3 = f at +-1 g.
  cli::VerifyOptions o;
  o.model = "accelerometer-triad-six-position";
  o.program = std::string(HARMONID_TEST_MODELS) + "/programs/accelerometer-six-position.csv";
  o.json = "";
  std::ostringstream text;
  CHECK(cli::run_verify(o, text) == cli::kNegative);
  const std::string out = text.str();
  CHECK_THAT(out, Catch::Contains("Rank 15 of 18"));
  CHECK_THAT(out, Catch::Contains("sY and cY merge (sY - cY is hidden)"));
  CHECK_THAT(out, Catch::Contains("sX and cX merge (sX - cX is hidden)"));
  CHECK_THAT(out, Catch::Contains("sZ and cZ merge (sZ - cZ is hidden)"));
  CHECK_THAT(out, Catch::Contains("parameters of interest NOT identifiable (sX, sY and sZ)"));
  // Biases and misalignments: std = noise/sqrt(4) and noise/sqrt(2) (four and two
  // positions carry them), quadratic terms noise*sqrt(3)/2.
  CHECK_THAT(out, Catch::Contains("bX    yes       yes           5e-05"));
  CHECK_THAT(out, Catch::Contains("mXY   yes       yes           7.071e-05"));
  CHECK_THAT(out, Catch::Contains("qX    no        yes           8.66e-05"));
}

TEST_CASE("library: a full strapdown block on a two-axis stand", "[models][library]") {
  const Loaded l = analyze_shipped("strapdown-two-axis");
  const Json& j = l.json;
  checks_pass(j);
  REQUIRE(l.model.channels.size() == 6);
  CHECK(j["parameters"].size() == 27);
  CHECK(j["rank"] == 27);
  CHECK(j["null_space"].empty());
  CHECK(j["interest_identifiable"].get<bool>());
  CHECK(j["degenerate_when"].empty());
  CHECK(j["invariance"][0]["generic"].get<bool>());
  CHECK(j["grid_conditions"]["per_angle"]["alpha1"]["minimum"] == 2);
  CHECK(j["grid_conditions"]["per_angle"]["alpha2"]["minimum"] == 2);
  // 2 x 2 gives 4 positions x 6 channels, at most 24 of the 27 directions.
  CHECK(grid_sizes(j) == std::vector<std::string>{"2x3", "3x2"});
  for (const auto& g : j["minimal_grids"]) CHECK(g["proved_minimal"].get<bool>());
  CHECK(j["min_distinct_values"] == Json({{"alpha1", 2}, {"alpha2", 3}}));
  CHECK(blocks(j).size() == 8);
  // The linearization drops terms far below the noise at the typical magnitudes.
  for (const auto& d : j["linearization"]["dropped"]) {
    INFO(d.dump());
    CHECK(d["max_dropped"].get<double>() < 0.1 * d["noise"].get<double>());
  }
}

// The model's whole report (analysis, checks, the programs study, the worked calibration) as
// LaTeX, through the command's own function.
namespace {

void gives_a_report(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("harmonid-library-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cli::ReportOptions o;
  o.model = name;
  o.output = (dir / (name + ".tex")).string();
  if (testing::kSanitized) {  // the same sections from a coarser programs study
    o.step = 10;
    o.starts = 2;
  }
  std::ostringstream out;
  CHECK(cli::run_report(o, out) == cli::kOk);
  std::ifstream in(o.output);
  std::stringstream tex;
  tex << in.rdbuf();
  CHECK_THAT(tex.str(), Catch::Contains("\\end{document}"));
  std::filesystem::remove_all(dir);
}

}  // namespace

// Every shipped model gives a report: one test case per model, so that CTest runs them side
// by side (the seed's report has tests of its own).
TEST_CASE("library: the kinematic seed gives a report", "[models][library][report]") {
  gives_a_report("dtg-horizontal-stand-kinematic");
}
TEST_CASE("library: the two-channel DTG gives a report", "[models][library][report]") {
  gives_a_report("dtg-two-channel");
}
TEST_CASE("library: the vertical stand gives a report", "[models][library][report]") {
  gives_a_report("dtg-vertical-stand");
}
TEST_CASE("library: the three-axis gyro triad gives a report", "[models][library][report]") {
  gives_a_report("gyro-triad-three-axis");
}
TEST_CASE("library: the accelerometer triad gives a report", "[models][library][report]") {
  gives_a_report("accelerometer-triad-six-position");
}
TEST_CASE("library: the strapdown block gives a report", "[models][library][report]") {
  gives_a_report("strapdown-two-axis");
}
TEST_CASE("library: the gyro triad in three mountings gives a report", "[models][library][report]") {
  gives_a_report("gyro-triad-single-axis-mountings");
}

TEST_CASE("library: the README's example of a new stand works as described", "[models][library]") {
  std::ifstream in(std::string(HARMONID_TEST_MODELS) + "/../README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  const auto start = readme.find("```yaml\nname: my-stand");
  REQUIRE(start != std::string::npos);
  const auto end = readme.find("```\n", start + 8);
  const symbolic::Model m =
      symbolic::load_model_text(readme.substr(start + 8, end - start - 8), "README.md");
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::NumericChecks c = numeric::check_analysis(a, m.constant_values(), 1);
  const Json j = reports::analysis_json(a, &c);
  checks_pass(j);
  CHECK(j["rank"] == 4);
  CHECK(strings(j["degenerate_when"]) == std::vector<std::string>{"U_N"});
  const Json& k = j["parameters"][1]["harmonics"];
  REQUIRE(k.size() == 1);
  CHECK(k[0]["term"] == "cos(alpha1)");
  CHECK(k[0]["coefficient"] == "-1");
  CHECK(j["linearization"]["dropped"][0]["max_dropped"].get<double>() < 1e-3);
}

TEST_CASE("library: gyro triad on a single-axis table in three mountings", "[models][library][mountings]") {
  const Loaded l = analyze_shipped("gyro-triad-single-axis-mountings");
  const Json& j = l.json;
  checks_pass(j);
  CHECK(j["discrete_angles"]["M"]["values"] == Json({0, 120, 240}));
  CHECK(j["discrete_angles"]["M"]["channels_per_position"] == 3);
  // The same stand with the three faces written out as channel sets: the turns of the cube
  // about its diagonal by 120 and 240 deg are the cyclic permutations of its axes.
  std::ifstream in(shipped_model_path("gyro-triad-single-axis-mountings"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  auto replace = [&text](const std::string& what, const std::string& with) {
    const auto at = text.find(what);
    REQUIRE(at != std::string::npos);
    text.replace(at, what.size(), with);
  };
  replace("name: gyro-triad-single-axis-mountings", "name: written-out");
  replace("values: [0, 120, 240], ", "");
  replace("* rot([1, 1, 1], M)\n", "\n  R1: eye(3)\n  R2: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]\n  R3: R2 * R2\n");
  replace("  W: N * transpose(P) * Omega_L + b\n",
          "  W1: N * transpose(P * R1) * Omega_L + b\n  W2: N * transpose(P * R2) * Omega_L + b\n"
          "  W3: N * transpose(P * R3) * Omega_L + b\n");
  replace("  W_X: entry(W, 1)\n  W_Y: entry(W, 2)\n  W_Z: entry(W, 3)\n",
          "  W1_X: entry(W1, 1)\n  W1_Y: entry(W1, 2)\n  W1_Z: entry(W1, 3)\n"
          "  W2_X: entry(W2, 1)\n  W2_Y: entry(W2, 2)\n  W2_Z: entry(W2, 3)\n"
          "  W3_X: entry(W3, 1)\n  W3_Y: entry(W3, 2)\n  W3_Z: entry(W3, 3)\n");
  replace("noise:\n  W_X: 0.01\n  W_Y: 0.01\n  W_Z: 0.01\n", "");
  const symbolic::Model written = symbolic::load_model_text(text, "written-out.yaml");
  const symbolic::Analysis w = symbolic::analyze(written);
  CHECK(j["rank"] == w.identifiability.rank);
  CHECK(j["rank"] == 14);
  CHECK(j["null_space"].empty());
  std::vector<std::string> factors;
  for (const auto& c : w.identifiability.degenerate_when) factors.push_back(symbolic::to_model_syntax(c.factor));
  CHECK(strings(j["degenerate_when"]) == factors);
  const std::vector<std::string> deg = strings(j["degenerate_when"]);
  CHECK(std::set<std::string>(deg.begin(), deg.end()) == std::set<std::string>{"U_N", "U_L"});
  for (const auto& c : j["conditions"]) {
    INFO(c.dump());
    CHECK(c["rank_when_zero"] == (c["factor"] == "U_L" ? 13 : 11));
  }
  // One face alone leaves the vertical gyro's bias and scale factor merged (rank 9, as the
  // block Z up of derivations/triad_mountings.py); two faces over the continuum of t
  // identify everything, as the first two channel sets written out do.
  CHECK(j["grid_conditions"]["per_angle"]["M"]["minimum"] == 2);
  CHECK(j["grid_conditions"]["per_angle"]["M"]["certified"] == true);
  CHECK(j["grid_conditions"]["per_angle"]["M"]["reason"]["fewer_values_rank_at_most"] == 9);
  replace("  W3_X: entry(W3, 1)\n  W3_Y: entry(W3, 2)\n  W3_Z: entry(W3, 3)\n", "");
  replace("name: written-out", "name: two-faces");
  CHECK(symbolic::analyze(symbolic::load_model_text(text, "two-faces.yaml")).identifiability.rank == 14);
  CHECK(j["grid_conditions"]["per_angle"]["t"]["minimum"] == w.grid.per_angle[0].minimum);
  // Every face at each of 2 values of t, or 3 values of t in two faces.
  CHECK(grid_sizes(j) == std::vector<std::string>{"2x3", "3x2"});
  CHECK(j["minimal_grids"][0]["proved_minimal"].get<bool>());
  CHECK(j["minimal_grids"][1]["proved_minimal"].get<bool>());
}

}  // namespace HARMONID_TEST_UNIT
