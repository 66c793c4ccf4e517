#include "cli/simulate.h"


#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.h"
#include "fixtures/command.h"
#include "cli/estimate.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using nlohmann::json;

namespace {

const std::string kModels = HARMONID_TEST_MODELS;
const std::string kProgram = kModels + "/programs/dtg-3x6.csv";
const std::string kTruth = kModels + "/truth/dtg-horizontal-stand.yaml";

using harmonid::testing::named;
using harmonid::testing::read_file;
using harmonid::testing::TempDir;

cli::SimulateOptions seed_options() {
  cli::SimulateOptions o;
  o.model = "dtg-horizontal-stand";
  o.program = kProgram;
  o.truth = kTruth;
  o.trials = 200;
  o.fix = {"A=90"};
  return o;
}

// Runs the command line; returns the exit status, stdout in `out`, stderr in `err`.
int run_command(const std::string& args, std::string& out, std::string& err) {
  const harmonid::testing::Run r = harmonid::testing::run_harmonid(args);
  out = r.out;
  err = r.err;
  return r.status;
}

}  // namespace

TEST_CASE("simulate writes its JSON and text", "[cli][simulate]") {
  TempDir dir;
  cli::SimulateOptions o = seed_options();
  o.json = dir.file("sim.json");
  o.seed = 17;
  std::ostringstream text;
  CHECK(cli::run_simulate(o, text) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  CHECK(j["model"] == "dtg-horizontal-stand");
  CHECK(j["fixed"]["A"] == 90);
  CHECK(j["trials"] == 200);
  CHECK(j["seed"] == 17);
  CHECK(j["positions"] == 18);
  CHECK(j["rank"] == 8);
  CHECK(j["truth"]["defaulted"].empty());
  CHECK(j["interest_estimated"] == true);
  const json& w0 = named(j["parameters"], "w0");
  CHECK(w0["status"] == "estimated");
  CHECK(w0["true"] == 0.5);
  CHECK(w0["predicted_bias"] == 0.0);
  CHECK(w0["measures"] == "w0");
  CHECK(std::fabs(w0["mean_error"].get<double>()) <= 4 * w0["standard_error"].get<double>());
  const json& gp = named(j["parameters"], "gP");
  CHECK(gp["status"] == "not identifiable");
  CHECK(gp["mean"].is_null());
  const std::string t = text.str();
  CHECK(t.find("200 trials, seed 17") != std::string::npos);
  CHECK(t.find("Verdict: every parameter of interest is estimated") != std::string::npos);
}

TEST_CASE("simulate at A = 60: hidden drift is a negative verdict, omission shows the bias",
          "[cli][simulate]") {
  TempDir dir;
  cli::SimulateOptions o = seed_options();
  o.fix = {"A=60"};
  std::ostringstream text;
  CHECK(cli::run_simulate(o, text) == cli::kNegative);
  o.omit = {"er3", "gP"};
  o.json = dir.file("sim.json");
  std::ostringstream text2;
  CHECK(cli::run_simulate(o, text2) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  const json& w0 = named(j["parameters"], "w0");
  CHECK(w0["measures"] == "w0 - U_N/2*gP");
  CHECK(w0["predicted_bias"].get<double>() > 0);  // gP < 0 in the truth
  CHECK(named(j["parameters"], "gP")["status"] == "omitted");
  CHECK(j["omitted"] == json::array({"er3", "gP"}));
  CHECK(text2.str().find("w0 measures w0 - U_N/2*gP: predicted bias -U_N/2*gP = ") !=
        std::string::npos);
}

TEST_CASE("simulate --write-data gives data that estimate reads back", "[cli][simulate]") {
  TempDir dir;
  cli::SimulateOptions o = seed_options();
  o.trials = 1;
  o.seed = 3;
  o.write_data = dir.file("data.csv");
  o.json = dir.file("sim.json");
  std::ostringstream text;
  CHECK(cli::run_simulate(o, text) == cli::kOk);
  cli::EstimateOptions e;
  e.model = "dtg-horizontal-stand";
  e.data = o.write_data;
  e.json = dir.file("est.json");
  std::ostringstream etext;
  CHECK(cli::run_estimate(e, etext) == cli::kOk);
  const json sim = json::parse(read_file(o.json)), est = json::parse(read_file(e.json));
  CHECK(est["fixed"]["A"] == 90);  // written into the data file
  CHECK(est["dof"] == 10);
  CHECK(est["residuals"].size() == 18);
  for (const std::string name : {"w0", "wX", "wYZ", "PsiZ"}) {
    INFO(name);
    CHECK(named(est["parameters"], name)["estimate"].get<double>() ==
          Approx(named(sim["parameters"], name)["mean"].get<double>()).epsilon(1e-12));
  }
  CHECK(etext.str().find("Verdict: every parameter of interest is estimated.") !=
        std::string::npos);
}

TEST_CASE("simulate and estimate reject bad input", "[cli][simulate]") {
  std::ostringstream out;
  cli::SimulateOptions o = seed_options();
  o.truth = "/nonexistent/T.yaml";
  CHECK_THROWS_WITH(cli::run_simulate(o, out), "/nonexistent/T.yaml: cannot open the truth file");
  o = seed_options();
  o.omit = {"bogus"};
  CHECK_THROWS_WITH(cli::run_simulate(o, out), Catch::Contains("--omit bogus"));
  o = seed_options();
  o.fix = {"A=60"};
  o.program = kModels + "/programs/dtg-3x6-data.csv";  // holds A = 90
  CHECK_THROWS_WITH(cli::run_simulate(o, out), Catch::Contains("contradicts the program"));
  cli::EstimateOptions e;
  e.model = "dtg-horizontal-stand";
  e.data = kProgram;  // positions without data
  CHECK_THROWS_WITH(cli::run_estimate(e, out),
                    kProgram + ":3: the header has no column for the channel 'I_Y'");
}

TEST_CASE("the command line: exit 2 with one line for bad input, JSON alone on '-'",
          "[cli][simulate]") {
  TempDir dir;
  const std::string bad = dir.file("bad.yaml");
  std::ofstream(bad) << "w0: 1\nwX: fast\n";
  std::string out, err;
  CHECK(run_command("simulate dtg-horizontal-stand --program " + kProgram + " --truth " + bad +
                        " --fix A=90",
                    out, err) == 2);
  CHECK(err == "harmonid: " + bad + ":2:5: wX: 'fast' is not a number: unknown name 'fast'\n");
  CHECK(run_command("simulate dtg-horizontal-stand --program " + kProgram + " --truth " + kTruth +
                        " --fix A=90 --trials 20 --json -",
                    out, err) == 0);
  CHECK(json::parse(out)["trials"] == 20);
  CHECK(run_command("estimate dtg-horizontal-stand --program-data " + kModels +
                        "/programs/dtg-3x6-data.csv --json -",
                    out, err) == 0);
  CHECK(json::parse(out)["rank"] == 8);
  CHECK(run_command("estimate dtg-horizontal-stand --program-data " + kProgram, out, err) ==
        2);
}

// The noise is harmonid::Random's own (no standard-library distribution), so the shipped file
// is what every build writes.
TEST_CASE("the shipped data file is what its documented command writes", "[cli][simulate]") {
  TempDir dir;
  cli::SimulateOptions o = seed_options();
  o.trials = 1;
  o.write_data = dir.file("data.csv");
  std::ostringstream text;
  CHECK(cli::run_simulate(o, text) == cli::kOk);
  auto body = [](const std::string& s) {  // without the comment lines, which name paths
    std::istringstream in(s);
    std::string line, out;
    while (std::getline(in, line))
      if (line.empty() || line[0] != '#') out += line + "\n";
    return out;
  };
  CHECK(body(read_file(o.write_data)) == body(read_file(kModels + "/programs/dtg-3x6-data.csv")));
}

namespace {

const char* const kMountings = "gyro-triad-single-axis-mountings";

// Two azimuths of the table in each of the three mountings, the smallest grid that
// identifies all 14 parameters, each position twice.
const char* const kMountingsProgram = "t,M,repeat\n0,0,2\n180,0,2\n0,120,2\n180,120,2\n0,240,2\n180,240,2\n";

}  // namespace

TEST_CASE("simulate and estimate a model with mountings", "[cli][simulate][mountings]") {
  TempDir dir;
  cli::SimulateOptions o;
  o.model = kMountings;
  o.program = dir.write("P.csv", kMountingsProgram);
  o.truth = dir.write("T.yaml", "b: [0.5, -0.3, 0.2]\ns: [1.0e-3, -2.0e-3, 1.5e-3]\nlev: [1.0e-3, -2.0e-3]\n");
  o.trials = 500;
  o.seed = 7;
  o.json = dir.file("sim.json");
  std::ostringstream text;
  CHECK(cli::run_simulate(o, text) == cli::kOk);
  const json j = json::parse(read_file(o.json));
  CHECK(j["positions"] == 6);
  CHECK(j["measurements"] == 12);
  CHECK(j["rank"] == 14);
  CHECK(j["consistent"] == true);
  CHECK(j["interest_estimated"] == true);
  CHECK(j["noise"] == json({{"W_X", 0.01}, {"W_Y", 0.01}, {"W_Z", 0.01}}));
  for (const auto& p : j["parameters"]) {
    INFO(p["name"]);
    CHECK(p["status"] == "estimated");
    CHECK(std::fabs(p["mean_error"].get<double>()) <= 4 * p["standard_error"].get<double>());
  }
  CHECK(text.str().find("W_X 0.01, W_Y 0.01, W_Z 0.01") != std::string::npos);

  // One trial written as data, 12 rows of W_X, W_Y, W_Z in the mounting of each row.
  o.trials = 1;
  o.write_data = dir.file("D.csv");
  std::ostringstream one;
  CHECK(cli::run_simulate(o, one) == cli::kOk);
  const std::string data = read_file(o.write_data);
  CHECK(data.find("\nt,M,W_X,W_Y,W_Z\n") != std::string::npos);
  const json sim = json::parse(read_file(o.json));
  cli::EstimateOptions e;
  e.model = kMountings;
  e.data = o.write_data;
  e.json = dir.file("est.json");
  std::ostringstream etext;
  CHECK(cli::run_estimate(e, etext) == cli::kOk);
  const json est = json::parse(read_file(e.json));
  CHECK(est["measurements"] == 36);
  CHECK(est["dof"] == 22);
  CHECK(est["residuals"].size() == 12);
  CHECK(est["residuals"][4]["M"] == 120);
  CHECK(est["residuals"][4].contains("W_Z"));
  CHECK(est["sigma"].size() == 3);
  for (const auto& p : est["parameters"]) {
    INFO(p["name"]);
    CHECK(p["estimate"].get<double>() ==
          Approx(named(sim["parameters"], p["name"])["mean"].get<double>()).epsilon(1e-12));
  }
  CHECK(etext.str().find("Verdict: every parameter of interest is estimated.") != std::string::npos);

  // The levelling errors left out.
  e.omit = {"lev"};
  std::ostringstream otext;
  CHECK(cli::run_estimate(e, otext) == cli::kOk);
  const json omitted = json::parse(read_file(e.json));
  CHECK(named(omitted["parameters"], "l1")["status"] == "omitted");
  CHECK(omitted["dof"] == 24);
}

TEST_CASE("the command line: a designed program with mountings simulates and estimates; a value not "
          "among the mountings is bad input", "[cli][simulate][mountings]") {
  TempDir dir;
  const std::string program = dir.file("m8.csv"), data = dir.file("d.csv");
  const std::string truth = dir.write("T.yaml", "bX: 0.1\n");
  std::string out, err;
  REQUIRE(run_command(std::string("design ") + kMountings + " --positions 8 --out " + program, out, err) == 0);
  REQUIRE(run_command(std::string("simulate ") + kMountings + " --program " + program + " --truth " + truth +
                          " --trials 200 --write-data " + data + " --json -",
                      out, err) == 0);
  CHECK(json::parse(out)["consistent"] == true);
  REQUIRE(run_command(std::string("estimate ") + kMountings + " --program-data " + data + " --json -", out, err) == 0);
  CHECK(json::parse(out)["rank"] == 14);

  const std::string bad = dir.write("bad.csv", "t,M\n0,0\n90,60\n");
  testing::expect_bad_input(testing::run_harmonid(std::string("simulate ") + kMountings + " --program " +
                                                  testing::quoted(bad) + " --truth " + truth),
                            "bad.csv:3:4: M = 60 deg is not one of its values (0, 120, 240)");
  const std::string bad_data = dir.write("bad-data.csv", "t,M,W_X,W_Y,W_Z\n0,0,1,2,3\n90,45,1,2,3\n");
  testing::expect_bad_input(
      testing::run_harmonid(std::string("estimate ") + kMountings + " --program-data " + testing::quoted(bad_data)),
      "bad-data.csv:3:4: M = 45 deg is not one of its values (0, 120, 240)");
  const std::string copies = dir.write("copies.csv", "t,M,W_X@M=0,W_Y@M=0,W_Z@M=0\n0,0,1,2,3\n");
  testing::expect_bad_input(
      testing::run_harmonid(std::string("estimate ") + kMountings + " --program-data " + testing::quoted(copies)),
      "copies.csv:1:5: unknown column 'W_X@M=0'", "or a channel: W_X, W_Y, W_Z");
}

}  // namespace HARMONID_TEST_UNIT
