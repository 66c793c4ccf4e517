// The harmonid command run as a user runs it: exit statuses, messages on stderr, and the
// files and JSON it writes (docs/cli.md, "Exit status").

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/analyze.h"
#include "cli/common.h"
#include "fixtures/command.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

namespace {

namespace fs = std::filesystem;

const std::string kSeedPath = HARMONID_TEST_MODELS "/dtg-horizontal-stand.yaml";

using harmonid::testing::expect_bad_input;
using harmonid::testing::quoted;
using harmonid::testing::read_file;
using harmonid::testing::Run;
using harmonid::testing::run_harmonid;
using harmonid::testing::TempDir;

const std::string kSmallModel =
    "name: small\n"
    "angles:\n"
    "  t: {}\n"
    "  B: {fixed: true}\n"
    "constants:\n"
    "  K: 2\n"
    "parameters:\n"
    "  g: [a, b, c]\n"
    "measurements:\n"
    "  y: a + b*sin(t) + K*c*cos(t - B)\n";

}  // namespace

TEST_CASE("harmonid analyze: the seed model", "[cli]") {
  const Run by_path = run_harmonid("analyze " + quoted(kSeedPath));
  INFO("stderr: " << by_path.err);
  CHECK(by_path.status == 0);
  CHECK(by_path.err.empty());
  CHECK_THAT(by_path.out, Catch::StartsWith("Model dtg-horizontal-stand"));
  CHECK_THAT(by_path.out, Catch::Contains("rank 8 of 10"));
  CHECK_THAT(by_path.out, Catch::Contains("Verdict"));

  const Run by_name = run_harmonid("analyze dtg-horizontal-stand");
  CHECK(by_name.status == 0);
  CHECK(by_name.out == by_path.out);
}

TEST_CASE("harmonid analyze: a model file of one's own", "[cli]") {
  const TempDir tmp;
  const std::string model = tmp.write("small.yaml", kSmallModel);
  const Run r = run_harmonid("analyze " + quoted(model));
  INFO("stderr: " << r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::StartsWith("Model small"));
}

TEST_CASE("harmonid analyze: a bad model file", "[cli]") {
  const TempDir tmp;
  const std::string unknown =
      tmp.write("unknown.yaml",
                "name: bad\nangles:\n  t: {}\nparameters:\n  g: [a]\nmeasurements:\n"
                "  y: a*sin(t) + q\n");
  expect_bad_input(run_harmonid("analyze " + quoted(unknown)),
                   unknown + ":7:17: measurements.y: unknown name 'q'");

  const std::string nonlinear = tmp.write(
      "nonlinear.yaml",
      "name: bad\nangles:\n  t: {}\nparameters:\n  g: [a]\nmeasurements:\n  y: a^2*sin(t)\n");
  expect_bad_input(run_harmonid("analyze " + quoted(nonlinear)),
                   nonlinear + ":7:6: measurements.y: a enters non-linearly");

  const std::string syntax = tmp.write("syntax.yaml", "name: bad\nangles: {t: {}\n");
  expect_bad_input(run_harmonid("analyze " + quoted(syntax)), syntax + ":");

  const std::string missing = tmp.file("missing.yaml");
  expect_bad_input(run_harmonid("analyze " + quoted(missing)), missing + ": no such model file");

  // A model with an error elsewhere than the expressions, and a path with a space.
  const std::string spaced = tmp.write("with space.yaml", kSmallModel + "colour: red\n");
  expect_bad_input(run_harmonid("analyze " + quoted(spaced)),
                   spaced + ":11:1: colour: unknown key 'colour'");
}

TEST_CASE("harmonid analyze: an unknown shipped model", "[cli]") {
  expect_bad_input(run_harmonid("analyze no-such-model"),
                   "no-such-model: no such model file, and no shipped model of that name");
}

TEST_CASE("harmonid analyze: --fix", "[cli]") {
  const Run ok = run_harmonid("analyze dtg-horizontal-stand --fix A=90 --json -");
  INFO("stderr: " << ok.err);
  REQUIRE(ok.status == 0);
  const auto j = nlohmann::json::parse(ok.out);
  CHECK(j["fixed"]["A"] == 90);

  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix alpha1=10"),
                   "--fix alpha1: 'alpha1' is a program angle");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix Z=10"),
                   "--fix Z: 'Z' is not an angle of the model");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix A=north"),
                   "--fix A=north: the value is not a number");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix A"),
                   "--fix A: expected NAME=VALUE");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --fix A=90 --fix A=270"),
                   "'A' is given twice");
}

TEST_CASE("harmonid analyze: --set", "[cli]") {
  const Run ok = run_harmonid("analyze dtg-horizontal-stand --set U_N=8.46 --set 'U_L=12.4'");
  INFO("stderr: " << ok.err);
  CHECK(ok.status == 0);

  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --set Q=1"),
                   "--set Q: 'Q' is not a constant of the model dtg-horizontal-stand");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --set U_N=abc"),
                   "--set U_N=abc: the value is not a number");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --set U_N=1/0"), "division by zero");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --set U_N=1e999"),
                   "not a finite number");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --set =1"), "expected NAME=VALUE");
}

TEST_CASE("harmonid analyze: --set moves the invariance values at the constants' values", "[cli]") {
  // n's regressor (K cos(B) - 1) cos(t) vanishes where cos(B) = 1/K: 60 and 300 deg for the
  // file's K = 2, acos(1/4) for K = 4, none for K = 0.5; the numeric checks agree.
  const TempDir dir;
  const std::string model = dir.write("inv-cosB.yaml", "name: inv-cosB\nangles: {t: {}, B: {fixed: true}}\n"
                                                       "constants: {K: {value: 2}}\n"
                                                       "parameters: {x: [a, b], nuisance: [n]}\ninterest: [x]\n"
                                                       "measurements: {y: 'a + b*cos(t) + n*(K*cos(B) - 1)*cos(t)'}\n");
  auto degrees = [&](const std::string& set) {
    const Run r = run_harmonid("analyze " + quoted(model) + set + " --json -");
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["numeric_checks"]["all_passed"] == true);
    return j["invariance"][0]["conditions"][0]["degrees"].get<std::vector<double>>();
  };
  CHECK(degrees("") == std::vector<double>{60, 300});
  const double b = std::acos(0.25) * 180 / M_PI;
  const auto four = degrees(" --set K=4");
  REQUIRE(four.size() == 2);
  CHECK(four[0] == Approx(b).epsilon(1e-10));
  CHECK(four[1] == Approx(360 - b).epsilon(1e-10));
  CHECK(degrees(" --set K=0.5").empty());
  const Run text = run_harmonid("analyze " + quoted(model) + " --set K=4");
  CHECK(harmonid::testing::has(text.out, "(B = 75.5225 and 284.478 deg at the constants' values)"));
  CHECK(harmonid::testing::has(run_harmonid("analyze " + quoted(model) + " --set K=0.5").out, "(no real B at the constants' values)"));
}

TEST_CASE("harmonid: usage errors", "[cli]") {
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --bogus"), "--bogus");
  expect_bad_input(run_harmonid("analyze"), "MODEL");
  expect_bad_input(run_harmonid(""), "subcommand");
  expect_bad_input(run_harmonid("frobnicate"), "subcommand");
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --seed minus-one"), "--seed");

  const Run help = run_harmonid("analyze --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("--fix"));
}

TEST_CASE("harmonid analyze --json -: valid JSON on standard output", "[cli]") {
  const Run r = run_harmonid("analyze dtg-horizontal-stand --json -");
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  for (const char* key :
       {"model", "rank", "null_space", "degenerate_when", "invariance", "min_distinct_values"}) {
    INFO("key " << key);
    CHECK(j.contains(key));
  }
  CHECK(j["model"] == "dtg-horizontal-stand");
  CHECK(j["rank"] == 8);
  REQUIRE(j["null_space"].is_array());
  CHECK(j["null_space"].size() == 2);
  CHECK(j["degenerate_when"] == nlohmann::json::array({"U_L", "U_N"}));
  REQUIRE(j["invariance"].is_array());
  REQUIRE(j["invariance"].size() == 1);
  CHECK(j["invariance"][0]["angle"] == "A");
  CHECK(j["invariance"][0]["values"] == nlohmann::json::array({90, 270}));
  CHECK(j["min_distinct_values"]["alpha1"] == 3);
  CHECK(j["min_distinct_values"]["alpha2"] == 3);
}

TEST_CASE("harmonid analyze: the source's claims in the text and the JSON", "[cli][claims]") {
  // The seed states its paper's claims: one command checks them all.
  const Run r = run_harmonid("analyze dtg-horizontal-stand --fix A=90 --json -");
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["claims"].is_array());
  REQUIRE(j["claims"].size() == 15);
  CHECK(j["claims"][10]["verdict"] == "refined");
  CHECK(j["claims"][10]["figures"]["minimum"] == 3);
  // The claims are checked at their own fixed angles, whatever --fix says: the modulation by
  // A is confirmed although the analysis fixes A.
  CHECK(j["claims"][2]["verdict"] == "confirmed");
  const Run t = run_harmonid("analyze dtg-horizontal-stand");
  CHECK_THAT(t.out, Catch::Contains("\nClaims of the source: 15 claims: 12 confirmed, 3 refined, 0 not confirmed."));
  CHECK_THAT(t.out, Catch::Contains("[refined] conclusions: 6 values of alpha2 suffice"));
  // A model without claims says nothing of them.
  const Run n = run_harmonid("analyze dtg-vertical-stand --json -");
  REQUIRE(n.status == 0);
  CHECK_FALSE(nlohmann::json::parse(n.out).contains("claims"));
  CHECK(run_harmonid("analyze dtg-vertical-stand").out.find("Claims") == std::string::npos);
}

TEST_CASE("harmonid analyze --json OUT: writes the file whole", "[cli]") {
  const TempDir tmp;
  const std::string out = tmp.file("analysis.json");
  const Run r = run_harmonid("analyze dtg-horizontal-stand --json " + quoted(out));
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("Verdict"));  // the text still goes to standard output
  const auto j = nlohmann::json::parse(read_file(out));
  CHECK(j["model"] == "dtg-horizontal-stand");
  CHECK(j["rank"] == 8);
  CHECK(tmp.entries() == 1);  // no temporary file left beside it

  // An existing file is replaced.
  const std::string small = tmp.write("small.yaml", kSmallModel);
  const Run again = run_harmonid("analyze " + quoted(small) + " --json " + quoted(out));
  REQUIRE(again.status == 0);
  CHECK(nlohmann::json::parse(read_file(out))["model"] == "small");
}

TEST_CASE("harmonid analyze --json: nothing is written on failure", "[cli]") {
  const TempDir tmp;
  const std::string missing_dir = tmp.file("no-such-dir");
  const std::string out = missing_dir + "/analysis.json";
  expect_bad_input(run_harmonid("analyze dtg-horizontal-stand --json " + quoted(out)), out);
  CHECK_FALSE(fs::exists(missing_dir));
  CHECK(tmp.entries() == 0);

  // A bad model writes no JSON.
  const std::string bad = tmp.write("bad.yaml", kSmallModel + "  z: q\n");
  const std::string json = tmp.file("bad.json");
  expect_bad_input(run_harmonid("analyze " + quoted(bad) + " --json " + quoted(json)), bad);
  CHECK_FALSE(fs::exists(json));
}

TEST_CASE("harmonid models", "[cli]") {
  const Run r = run_harmonid("models");
  INFO("stderr: " << r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::Contains("dtg-horizontal-stand "));
  CHECK_THAT(r.out, Catch::Contains("dtg-horizontal-stand-kinematic "));
  CHECK_THAT(r.out, Catch::Contains("DTG channel Y on a horizontally oriented two-axis stand"));
}

TEST_CASE("run_analyze called directly", "[cli]") {
  using harmonid::cli::AnalyzeOptions;
  using harmonid::cli::run_analyze;
  AnalyzeOptions o;
  o.model = kSeedPath;
  std::ostringstream out;
  CHECK(run_analyze(o, out) == harmonid::cli::kOk);
  CHECK_THAT(out.str(), Catch::StartsWith("Model dtg-horizontal-stand"));
  CHECK_THAT(out.str(), Catch::Contains("rank 8 of 10"));

  // With A fixed at 90 degrees every parameter of interest is identifiable.
  AnalyzeOptions fixed = o;
  fixed.fix = {"A=90"};
  fixed.no_checks = true;
  std::ostringstream fixed_out;
  CHECK(run_analyze(fixed, fixed_out) == harmonid::cli::kOk);
  CHECK(fixed_out.str() != out.str());
  CHECK_THAT(fixed_out.str(), !Catch::Contains("Checked numerically"));

  // JSON to a file, text to the stream.
  const TempDir tmp;
  AnalyzeOptions json = o;
  json.json = tmp.file("a.json");
  std::ostringstream json_out;
  CHECK(run_analyze(json, json_out) == harmonid::cli::kOk);
  CHECK(json_out.str() == out.str());
  CHECK(nlohmann::json::parse(read_file(json.json))["rank"] == 8);

  // Bad input is an InputError naming the place.
  AnalyzeOptions bad = o;
  bad.fix = {"alpha2=10"};
  std::ostringstream unused;
  CHECK_THROWS_AS(run_analyze(bad, unused), harmonid::InputError);
  bad = o;
  bad.set = {"Nope=1"};
  CHECK_THROWS_WITH(run_analyze(bad, unused), Catch::Contains("--set Nope"));
  bad = o;
  bad.model = tmp.write("bad.yaml", "name: bad\n");
  CHECK_THROWS_WITH(run_analyze(bad, unused),
                    Catch::StartsWith(bad.model + ":") && Catch::Contains("angles"));
  CHECK(unused.str().empty());
}

}  // namespace HARMONID_TEST_UNIT
