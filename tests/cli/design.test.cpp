#include "cli/design.h"

#include <catch2/catch.hpp>


#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.h"
#include "fixtures/command.h"
#include "fixtures/models.h"
#include "numeric/design.h"
#include "numeric/program.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using nlohmann::json;

namespace {

using testing::has;
using testing::read_file;
using testing::Run;
using testing::run_harmonid;
using testing::TempDir;

cli::DesignOptions seed_options() {
  cli::DesignOptions o;
  o.model = testing::shipped_model_path("dtg-horizontal-stand");
  o.fix = {"A=90"};
  o.step = 5;
  o.starts = 3;
  return o;
}

}  // namespace

TEST_CASE("design: a 3x6 grid as JSON with the keys of the interface", "[cli][design]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.grid = {"alpha1=3", "alpha2=6"};
  o.json = dir.file("d.json");
  o.out = dir.file("p.csv");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  CHECK(has(text.str(), "Certified efficiency bound"));
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(o.json));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  const std::vector<std::string> head{"criterion", "positions", "parameters", "value", "efficiency_bound"};
  REQUIRE(keys.size() > head.size());
  CHECK(std::vector<std::string>(keys.begin(), keys.begin() + 5) == head);
  CHECK(j["criterion"] == "Ds");
  REQUIRE(j["positions"].size() == 18);
  for (const auto& p : j["positions"]) {
    CHECK(p["alpha1"].is_number());
    CHECK(p["alpha2"].is_number());
    CHECK(p["repeat"] == 1);
  }
  REQUIRE(j["parameters"].size() == 5);
  CHECK(j["parameters"][0]["name"] == "w0");
  for (const auto& p : j["parameters"]) CHECK(p["std"].get<double>() > 0);
  const double bound = j["efficiency_bound"].get<double>();
  CHECK(bound > 0);
  CHECK(bound <= 1);
  CHECK(j["seed"] == 1);
  CHECK(j["design_space"]["kind"] == "grid");
  CHECK(j["design_space"]["counts"]["alpha2"] == 6);
  CHECK(j["fixed"]["A"] == 90);
  CHECK(j["value"].get<double>() <= j["approximate_value"].get<double>());
  CHECK(j["equally_spaced"]["efficiency_vs_best_grid"].get<double>() < 1);

  // The program file reads back, and gives the same standard deviations.
  const symbolic::Model& m = testing::seed_model();
  const numeric::Program p = numeric::read_program_csv(o.out, m);
  CHECK(p.measurements() == 18);
  CHECK(p.fixed_deg.at("A") == 90);
  symbolic::AnalysisOptions ao;
  ao.fix["A"] = 90;
  const symbolic::Analysis a = symbolic::analyze(m, ao);
  const auto s = numeric::design_setup(a, m.constant_values(), numeric::CriterionKind::Ds, 5);
  const auto approx = numeric::approximate_optimum(s, 1);
  std::vector<std::vector<double>> pos;
  for (const auto& row : p.rows) pos.push_back(row.angles_deg);
  const auto e = numeric::evaluate_design(s, pos, approx);
  for (std::size_t i = 0; i < 5; ++i)
    CHECK(*e.std[i] == Approx(j["parameters"][i]["std"].get<double>()).epsilon(1e-9));
}

TEST_CASE("design: free programs, the same output for the same seed", "[cli][design]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.positions = 12;
  o.criterion = "D";
  o.json = dir.file("a.json");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const std::string first = read_file(o.json);
  o.json = dir.file("b.json");
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  CHECK(read_file(o.json) == first);
  const json j = json::parse(first);
  CHECK(j["criterion"] == "D");
  CHECK(j["design_space"]["kind"] == "free");
  CHECK(j["measurements"] == 12);
  int total = 0;
  for (const auto& p : j["positions"]) total += p["repeat"].get<int>();
  CHECK(total == 12);
  CHECK(j["efficiency_bound"].get<double>() > 0.95);
}

TEST_CASE("design: a fixed angle without --fix takes its invariance value", "[cli][design]") {
  cli::DesignOptions o = seed_options();
  o.fix.clear();
  o.positions = 9;
  o.step = 10;
  o.json = "-";
  std::ostringstream text;
  // The JSON goes to standard output; the text stream stays empty.
  TempDir dir;
  o.json = dir.file("inv.json");
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  CHECK(j["fixed"]["A"] == 90);
  CHECK(j["fixed_by_invariance"] == json::array({"A"}));
  CHECK(has(text.str(), "an invariance value"));
}

TEST_CASE("design --compare: grids, free programs and equally spaced grids side by side",
          "[cli][design]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.compare = true;
  o.criterion = "D";
  o.step = 10;
  o.starts = 2;
  o.json = dir.file("c.json");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  CHECK(has(text.str(), "Equally spaced grids"));
  const json j = json::parse(read_file(o.json));
  REQUIRE(j["rows"].size() == 4);
  const std::vector<int> sizes{9, 12, 15, 18};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& r = j["rows"][i];
    CHECK(r["positions"] == sizes[i]);
    CHECK(r["counts"]["alpha1"] == 3);
    CHECK(r["grid"]["parameters"].size() == 5);
    // A grid is a program: the best free program is at least as good.
    CHECK(r["grid_vs_free"].get<double>() <= 1 + 1e-12);
    CHECK(r["free"]["efficiency_bound"].get<double>() >= r["grid"]["efficiency_bound"].get<double>() - 1e-12);
  }
  // 3 equal steps of alpha2 alias, and so do 4 from 0 (the seed's checked facts).
  CHECK(j["rows"][0]["equally_spaced"]["estimable"] == false);
  CHECK(j["rows"][1]["equally_spaced"]["estimable"] == false);
  CHECK(j["rows"][3]["equally_spaced"]["estimable"] == true);
}

TEST_CASE("design: bad input is exit status 2 with a one-line message", "[cli][design]") {
  const std::string base = "design dtg-horizontal-stand --fix A=90 --step 10 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--grid beta=3,alpha2=6", "--grid beta=3"},
      {"--grid A=3,alpha2=6", "fixed angle"},
      {"--grid alpha1=0,alpha2=6", "positive integer"},
      {"--grid alpha1=3", "no count for the program angle 'alpha2'"},
      {"", "--grid"},
      {"--grid alpha1=3,alpha2=6 --positions 18", "not both"},
      {"--positions 4", "4 positions cannot determine the 5 identifiable coordinates of interest"},
      {"--positions 7 --criterion D", "7 positions cannot determine the 8 identifiable coordinates"},
      {"--positions 0", "at least one position"},
      {"--grid alpha1=3,alpha2=6 --criterion X", "unknown criterion"},
      {"--grid alpha1=3,alpha2=2 --criterion D", "at least 3 distinct values of alpha2"},
      {"--positions 18 --step 0", "--step"},
      {"--positions 18 --compare", "--compare"},
      // At the equator U_L vanishes and the rank drops: a design of the generic model would
      // invert a singular information matrix.
      {"--positions 18 --set phi=0", "< 8, the generic rank"},
      {"--positions 18 --resolution -1", "--resolution -1: the resolution must be 0"},
      {"--positions 18 --resolution 360", "--resolution 360"},
      {"--positions 18 --resolution nan", "--resolution nan"},
      {"--positions 18 --resolution inf", "--resolution inf"},
      {"--positions 18 --resolution x", "--resolution"},
      {"--grid alpha1=3,alpha2=6 --resolution -0.1", "--resolution -0.1: the resolution must be 0"},
      {"--compare --resolution 400", "--resolution 400: the resolution must be 0"},
  };
  for (const auto& [args, message] : cases) {
    const Run r = run_harmonid(base + args);
    INFO(args << "\n" << r.err);
    CHECK(r.status == cli::kBadInput);
    CHECK(has(r.err, message));
    CHECK(r.err.find('\n') == r.err.size() - 1);
  }
  const Run missing = run_harmonid("design no-such-model --positions 18");
  CHECK(missing.status == cli::kBadInput);
}

TEST_CASE("design: the executable writes the program CSV and JSON to standard output", "[cli][design]") {
  TempDir dir;
  const Run r = run_harmonid("design dtg-horizontal-stand --fix A=90 --step 10 --starts 2 --positions 10 --out " +
                             dir.file("p.csv") + " --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const json j = json::parse(r.out);
  CHECK(j["measurements"] == 10);
  const std::string csv = read_file(dir.file("p.csv"));
  CHECK(csv.rfind("alpha1,alpha2,A", 0) == 0);
}

// Each position measures every channel: an accelerometer triad's position gives three rows.
TEST_CASE("design: a multi-channel model counts every channel of a position", "[cli][design]") {
  TempDir dir;
  cli::DesignOptions o;
  o.model = testing::shipped_model_path("accelerometer-triad-six-position");
  o.step = 15;
  o.starts = 2;
  o.criterion = "D";
  o.positions = 6;  // 6 x 3 = 18 measurements for 18 coordinates
  o.json = dir.file("d.json");
  o.out = dir.file("p.csv");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  CHECK(j["measurements"] == 6);
  CHECK(j["estimable"] == true);
  CHECK(j["efficiency_bound"].get<double>() > 0);
  // The classic six-position program leaves s_i + c_i as one combination: singular for D.
  // The design found determines all 18, and verify agrees on its program file.
  const Run v = run_harmonid("verify " + o.model + " --program " + o.out + " --json -");
  INFO(v.out << v.err);
  REQUIRE(v.status == 0);
  CHECK(json::parse(v.out)["rank"] == 18);

  // Five positions are 15 measurements: too few.
  o.positions = 5;
  REQUIRE_THROWS_WITH(cli::run_design(o, text),
                      Catch::Contains("5 positions of 3 channels give 15 measurements, fewer than the 18"));
  // A 2 x 5 grid (a minimal grid of the analysis) is 10 positions, 30 measurements.
  o.positions = -1;
  o.grid = {"alpha1=2", "alpha2=5"};
  o.out.clear();
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  CHECK(json::parse(read_file(o.json))["measurements"] == 10);
  CHECK(json::parse(read_file(o.json))["estimable"] == true);
}

// At A = 90 every stand-error regressor carries U_L sin(alpha2) + U_N cos(alpha2), which
// vanishes at alpha2 = 90 deg + phi and 270 deg + phi (the inner axis along the Earth's
// axis). Six positions there identify all five drift coefficients; the nuisance parameters
// are not estimable and need not be (Ds).
TEST_CASE("design: a Ds program may leave the nuisance parameters undetermined", "[cli][design]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.positions = 6;
  o.criterion = "Ds";
  o.json = dir.file("d.json");
  o.out = dir.file("p.csv");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  INFO(text.str());
  CHECK(has(text.str(), "alpha2 = 145.75"));
  const json j = json::parse(read_file(o.json));
  REQUIRE(j["special_values"].size() == 2);
  CHECK(j["special_values"][0]["deg"].get<double>() == 145.75);
  CHECK(j["special_values"][1]["deg"].get<double>() == 325.75);
  CHECK(j["measurements"] == 6);
  CHECK(j["estimable"] == true);
  // w0's standard deviation is nearly that of the mean of six measurements: the Ds optimum
  // gives up about 1 % of it for the other coefficients (the exchange ends within 0.01 of
  // the best value found, 48.84, and its w0 std within 1.0-1.1 % of sigma/sqrt(6), by
  // compiler and start).
  const double sigma = 0.01;
  REQUIRE(j["parameters"][0]["name"] == "w0");
  const double w0 = j["parameters"][0]["std"].get<double>();
  CHECK(w0 <= 1.02 * sigma / std::sqrt(6.0));
  CHECK(w0 >= sigma / std::sqrt(6.0) * (1 - 1e-9));
  const double value = j["value"].get<double>();
  for (const auto& p : j["positions"]) {
    const double a2 = p["alpha2"].get<double>();
    CHECK((a2 == 145.75 || a2 == 325.75));
  }
  // verify on the program: the drift identified, the stand errors not.
  const Run v = run_harmonid("verify " + o.model + " --program " + o.out + " --json -");
  INFO(v.out << v.err);
  const json vj = json::parse(v.out);
  CHECK(vj["rank"] == 5);

  // Two values of alpha2 suffice then: a 3 x 2 grid on them identifies the drift.
  o.positions = -1;
  o.grid = {"alpha1=3", "alpha2=2"};
  o.out.clear();
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const json g = json::parse(read_file(o.json));
  CHECK(g["estimable"] == true);
  CHECK(g["design_space"]["values"]["alpha2"] == json::array({145.75, 325.75}));

  // The program of the invariance argument: alpha1 = 0, 120, 240 at both values (a 120 deg
  // step leaves the search no other choice, and the values stay on the candidates). w0 is
  // exactly the mean of the six measurements; the Ds design beats it on the criterion.
  o.step = 120;
  o.resolution = 0;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const json hand = json::parse(read_file(o.json));
  CHECK(hand["design_space"]["values"]["alpha1"] == json::array({0, 120, 240}));
  CHECK(hand["parameters"][0]["std"].get<double>() == Approx(sigma / std::sqrt(6.0)).epsilon(1e-9));
  CHECK(value > hand["value"].get<double>());
}

// At the command's defaults (1 deg, 8 starts, seed 1) the exchange from the rounding and
// from random programs had ended at four positions on one value where the stand errors drop
// out and two on the other (w0 6 % above sigma/sqrt(6)); the starts drawn from the
// approximate optimum find three and three.
TEST_CASE("design: the seed's 6-position Ds program at the defaults splits three and three", "[cli][design]") {
  const Run r = run_harmonid("design " + testing::shipped_model_path("dtg-horizontal-stand") +
                             " --fix A=90 --positions 6 --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const json j = json::parse(r.out);
  int at145 = 0, at325 = 0;
  for (const auto& p : j["positions"]) {
    const double a2 = p["alpha2"].get<double>();
    (a2 == 145.75 ? at145 : at325) += p["repeat"].get<int>();
    CHECK((a2 == 145.75 || a2 == 325.75));
  }
  CHECK(at145 == 3);
  CHECK(at325 == 3);
  const double floor = 0.01 / std::sqrt(6.0);
  CHECK(j["parameters"][0]["std"].get<double>() <= 1.0105 * floor);
  CHECK(j["parameters"][0]["std"].get<double>() >= floor * (1 - 1e-9));
}

// A three-axis stand has a cube of candidates: the default step is chosen by a budget.
TEST_CASE("design: a three-axis stand at the default step", "[cli][design]") {
  const Run r = run_harmonid("design " + testing::shipped_model_path("gyro-triad-three-axis") +
                             " --positions 12 --starts 1 --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const json j = json::parse(r.out);
  CHECK(j["step_chosen"] == true);
  CHECK(j["step"].get<double>() >= 1);
  CHECK(j["measurements"] == 12);
  CHECK(j["estimable"] == true);
}

TEST_CASE("design: the certificate over the continuum and the refined positions", "[cli][design][continuum]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.positions = 18;
  o.criterion = "D";
  o.resolution = 0.5;
  o.json = dir.file("d.json");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  CHECK(j["efficiency_bound_against"] == "continuum");
  CHECK(j["efficiency_bound"].get<double>() <= j["efficiency_bound_candidates"].get<double>());
  CHECK(j["efficiency_bound"].get<double>() > 0.99);
  CHECK(j["approximate"]["continuum"]["tight"] == true);
  CHECK(j["approximate"]["continuum"]["max_sensitivity_bound"].get<double>() >=
        j["approximate"]["continuum"]["max_sensitivity_candidates"].get<double>());
  CHECK(j["refinement"]["resolution_deg"] == 0.5);
  CHECK(j["refinement"]["refined"] == true);
  CHECK(j["refinement"]["utility_rounded"].get<double>() >= j["refinement"]["utility_candidates"].get<double>());
  // Every angle a multiple of the resolution, and some off the 5 deg candidates.
  int off = 0, measurements = 0;
  for (const auto& p : j["positions"]) {
    measurements += p["repeat"].get<int>();
    for (const char* a : {"alpha1", "alpha2"}) {
      const double v = p[a].get<double>();
      CHECK(std::fabs(v * 2 - std::round(v * 2)) < 1e-9);
      if (std::fabs(v / 5 - std::round(v / 5)) > 1e-9) ++off;
    }
  }
  CHECK(measurements == 18);
  CHECK(off > 0);
  CHECK(has(text.str(), "over the continuum of positions"));
  CHECK(has(text.str(), "refined off the candidates and rounded to 0.5 deg"));

  // --resolution 0: the candidate program, as before.
  o.resolution = 0;
  std::ostringstream text0;
  REQUIRE(cli::run_design(o, text0) == cli::kOk);
  const json k = json::parse(read_file(o.json));
  CHECK(k["refinement"]["refined"] == false);
  CHECK(k["refinement"]["resolution_deg"] == 0);
  for (const auto& p : k["positions"])
    for (const char* a : {"alpha1", "alpha2"}) {
      const double v = p[a].get<double>();
      CHECK(std::fabs(v / 5 - std::round(v / 5)) < 1e-9);
    }
  CHECK(k["value"].get<double>() <= j["value"].get<double>());
  CHECK(has(text0.str(), "on the candidates (--resolution 0)"));
}

TEST_CASE("design: grids and the study refined off the candidates", "[cli][design][continuum]") {
  TempDir dir;
  cli::DesignOptions o = seed_options();
  o.grid = {"alpha1=3", "alpha2=4"};
  o.criterion = "Ds";
  o.step = 15;
  o.json = dir.file("g.json");
  o.out = dir.file("g.csv");
  std::ostringstream text;
  REQUIRE(cli::run_design(o, text) == cli::kOk);
  INFO(text.str());
  const json j = json::parse(read_file(o.json));
  CHECK(j["refinement"]["resolution_deg"] == 0.01);
  CHECK(j["refinement"]["refined"] == true);
  CHECK(j["refinement"]["note"].is_null());
  CHECK(j["refinement"]["utility_rounded"].get<double>() >= j["refinement"]["utility_candidates"].get<double>());
  CHECK(j["refinement"]["candidate_value"].get<double>() <= j["value"].get<double>());
  // Still a 3 x 4 grid, of values off the 15 deg candidates, in 0.01 deg.
  const auto& values = j["design_space"]["values"];
  REQUIRE(values["alpha1"].size() == 3);
  REQUIRE(values["alpha2"].size() == 4);
  int off = 0;
  for (const char* a : {"alpha1", "alpha2"})
    for (const auto& v : values[a]) {
      CHECK(std::fabs(v.get<double>() * 100 - std::round(v.get<double>() * 100)) < 1e-6);
      off += std::fabs(v.get<double>() / 15 - std::round(v.get<double>() / 15)) > 1e-9;
    }
  CHECK(off > 0);
  CHECK(j["positions"].size() == 12);
  CHECK(has(text.str(), "of 7 grid values moved"));
  // The Ds optimum would rather measure alpha2 at 145.75 and 325.75 only (where the stand
  // errors drop out): the four values come in pairs, and the output says so.
  REQUIRE(j["design_space"]["close_values"].size() == 2);
  for (const auto& run : j["design_space"]["close_values"]) {
    CHECK(run["angle"] == "alpha2");
    CHECK(run["values"].size() == 2);
  }
  CHECK(has(text.str(), "Values within 1 deg of each other (alpha2 "));
  // The program written verifies as the design says.
  const Run v = run_harmonid("verify " + o.model + " --program " + o.out + " --json -");
  INFO(v.err);
  CHECK(json::parse(v.out)["rank"] == 8);

  // The study: refined unless --resolution 0, each row's free program no worse than its grid.
  o.grid = {"alpha2=4"};
  o.compare = true;
  o.out.clear();
  o.json = dir.file("c.json");
  std::ostringstream study;
  REQUIRE(cli::run_design(o, study) == cli::kOk);
  const json c = json::parse(read_file(o.json));
  CHECK(c["resolution_deg"] == 0.01);
  CHECK(has(study.str(), "Positions refined off the candidates and rounded to 0.01 deg"));
  o.resolution = 0;
  std::ostringstream study0;
  REQUIRE(cli::run_design(o, study0) == cli::kOk);
  const json c0 = json::parse(read_file(o.json));
  CHECK(c0["resolution_deg"] == 0);
  CHECK(has(study0.str(), "Positions on the candidates (--resolution 0)"));
  REQUIRE(c["rows"].size() == c0["rows"].size());
  for (std::size_t i = 0; i < c["rows"].size(); ++i) {
    const auto &r = c["rows"][i], &r0 = c0["rows"][i];
    CHECK(r["grid_vs_free"].get<double>() <= 1 + 1e-12);
    CHECK(r0["grid_refined"] == false);
    CHECK(r0["free_refined"] == false);
    CHECK(r["grid"]["value"].get<double>() >= r0["grid"]["value"].get<double>());
    CHECK(r["free"]["value"].get<double>() >= r0["free"]["value"].get<double>());
  }
}

}  // namespace HARMONID_TEST_UNIT
