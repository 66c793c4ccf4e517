#include "cli/verify.h"


#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.h"
#include "fixtures/command.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using nlohmann::json;

namespace {

const std::string kPrograms = std::string(HARMONID_TEST_MODELS) + "/programs/";

using testing::has;
using testing::read_file;
using testing::Run;
using testing::run_harmonid;
using testing::TempDir;

Run verify(const std::string& program, const std::string& more = "--fix A=90") {
  return run_harmonid("verify dtg-horizontal-stand --program " + program + " " + more);
}

}  // namespace

TEST_CASE("verify: the 3x6 program works, as text and JSON", "[cli][verify]") {
  const Run text = verify(kPrograms + "dtg-3x6.csv");
  INFO(text.out << text.err);
  CHECK(text.status == 0);
  CHECK(has(text.out, "Rank 8 of 10 parameters; over the continuum of positions 8"));
  CHECK(has(text.out, "a grid of 3 x 6 values; A = 90 deg"));
  CHECK(has(text.out, "max(rows, cols)*eps*sigma_max"));
  CHECK(has(text.out,
            "Verdict: 8 of 10 parameters identifiable; parameters of interest identifiable."));

  const Run j = verify(kPrograms + "dtg-3x6.csv", "--fix A=90 --json -");
  REQUIRE(j.status == 0);
  const json v = json::parse(j.out);
  // The keys that docs/cli.md lists first, in order.
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(j.out);
  std::vector<std::string> keys;
  for (auto it = ordered.begin(); it != ordered.end(); ++it) keys.push_back(it.key());
  const std::vector<std::string> head{"positions", "rank", "interest_identifiable", "parameters",
                                      "condition_number"};
  REQUIRE(keys.size() > head.size());
  CHECK(std::vector<std::string>(keys.begin(), keys.begin() + 5) == head);
  CHECK(v["positions"] == 18);
  CHECK(v["measurements"] == 18);
  CHECK(v["rank"] == 8);
  CHECK(v["continuum_rank"] == 8);
  CHECK(v["interest_identifiable"] == true);
  CHECK(v["condition_number"].is_number());
  CHECK(v["condition_number"].get<double>() >= 1);
  CHECK(v["smallest_singular_value"].get<double>() > 0);
  CHECK(v["fixed"]["A"] == 90);
  CHECK(v["grid"] == true);
  CHECK(v["distinct_values"]["alpha1"] == json::array({0, 120, 240}));
  CHECK(v["aliasing"].empty());
  REQUIRE(v["parameters"].size() == 10);
  for (const auto& p : v["parameters"]) {
    INFO(p.dump());
    const bool hidden = p["name"] == "er3" || p["name"] == "gP";
    CHECK(p["identifiable"] == !hidden);
    CHECK(p["std"].is_null() == hidden);
    if (!hidden) CHECK(p["std"].get<double>() > 0);
  }
  // The noise of I_Y is 0.01: w0's std is of that order over 18 measurements.
  CHECK(v["parameters"][0]["name"] == "w0");
  CHECK(v["parameters"][0]["std"].get<double>() < 0.01);
}

TEST_CASE("verify: the working programs of seed-model.md exit 0", "[cli][verify]") {
  for (const std::string name : {"dtg-3x5.csv", "dtg-3x4-from45.csv"}) {
    const Run r = verify(kPrograms + name, "--fix A=90 --json -");
    INFO(name << r.err);
    REQUIRE(r.status == 0);
    const json v = json::parse(r.out);
    CHECK(v["rank"] == 8);
    CHECK(v["interest_identifiable"] == true);
  }
}

TEST_CASE("verify: 3 equal steps of alpha2 fail and say why", "[cli][verify]") {
  const Run r = verify(kPrograms + "dtg-3x3.csv");
  INFO(r.out << r.err);
  CHECK(r.status == 1);
  CHECK(has(r.out, "RANK LOST"));
  CHECK(has(r.out,
            "3 equally spaced alpha2 values from 0 deg (0, 120, 240): sin(2*alpha2) = "
            "-sin(alpha2) on these values; wZ and wYZ merge (wZ - 2*wYZ is hidden)"));
  CHECK(has(r.out, "NOT identifiable (wZ and wYZ)"));
  const Run j = verify(kPrograms + "dtg-3x3.csv", "--fix A=90 --json -");
  CHECK(j.status == 1);
  const json v = json::parse(j.out);
  CHECK(v["positions"] == 9);
  CHECK(v["rank"] == 7);
  CHECK(v["interest_identifiable"] == false);
  CHECK(v["lost"] == json::array({"wZ", "wYZ"}));
  REQUIRE(v["aliasing"].size() == 1);
  const json& a = v["aliasing"][0];
  CHECK(a["kind"] == "relation");
  CHECK(a["angle"] == "alpha2");
  CHECK(a["relation"] == "sin(2*alpha2) = -sin(alpha2)");
  CHECK(a["parameters"] == json::array({"wZ", "wYZ"}));
  CHECK(a["hidden"][0]["wZ"] == 1);
  CHECK(a["hidden"][0]["wYZ"] == -2);
  CHECK(a["rank_lost"] == 1);
  for (const auto& p : v["parameters"])
    if (p["name"] == "wZ" || p["name"] == "wYZ") CHECK(p["std"].is_null());
}

TEST_CASE("verify: 4 equal steps of alpha2 from 0 fail and say why", "[cli][verify]") {
  const Run r = verify(kPrograms + "dtg-3x4-from0.csv", "--fix A=90 --json -");
  INFO(r.out << r.err);
  CHECK(r.status == 1);
  const json v = json::parse(r.out);
  CHECK(v["rank"] == 7);
  REQUIRE(v["aliasing"].size() == 1);
  CHECK(v["aliasing"][0]["message"] ==
        "4 equally spaced alpha2 values from 0 deg (0, 90, 180, 270): sin(2*alpha2) vanishes on "
        "these values; wYZ unidentifiable");
}

TEST_CASE("verify: too few values, and a fixed angle from the program", "[cli][verify]") {
  TempDir dir;
  const std::string two = dir.write("two.csv",
                                    "alpha1,alpha2,A\n0,0,90\n180,0,90\n0,120,90\n180,120,90\n"
                                    "0,240,90\n180,240,90\n");
  const Run r = run_harmonid("verify dtg-horizontal-stand --program " + two);
  INFO(r.out << r.err);
  CHECK(r.status == 1);
  CHECK(has(r.out, "only 2 distinct alpha1 values: any program needs at least 3"));
  CHECK(has(r.out, "sin(alpha1) vanishes on these values"));
  // The same value by --fix is fine; another is an error.
  CHECK(run_harmonid("verify dtg-horizontal-stand --program " + two + " --fix A=90").status == 1);
  const Run clash = run_harmonid("verify dtg-horizontal-stand --program " + two + " --fix A=0");
  CHECK(clash.status == 2);
  CHECK(has(clash.err, "--fix A=0 contradicts the program"));
}

TEST_CASE("verify: --json OUT writes a file and still prints the text", "[cli][verify]") {
  TempDir dir;
  const std::string out = dir.file("v.json");
  const Run r = verify(kPrograms + "dtg-3x5.csv", "--fix A=90 --json " + out);
  CHECK(r.status == 0);
  CHECK(has(r.out, "Verdict:"));
  const json v = json::parse(read_file(out));
  CHECK(v["positions"] == 15);
  // An output that cannot be written is bad input, and nothing is left behind.
  const Run bad =
      verify(kPrograms + "dtg-3x5.csv", "--fix A=90 --json " + dir.file("no/such/dir/v.json"));
  CHECK(bad.status == 2);
}

TEST_CASE("verify: bad input exits 2 with a one-line message naming the place", "[cli][verify]") {
  TempDir dir;
  struct Case {
    std::string args, expect;
  };
  const std::string broken = dir.write("broken.csv", "alpha1,alpha2\n0,0\n120,x\n");
  const std::string no_a = kPrograms + "dtg-3x6.csv";
  const std::vector<Case> cases{
      {"verify dtg-horizontal-stand --fix A=90", "--program is required"},
      {"verify dtg-horizontal-stand --program " + dir.file("missing.csv") + " --fix A=90",
       "cannot open the program file"},
      {"verify dtg-horizontal-stand --program " + broken + " --fix A=90",
       broken + ":3:5: not a number: 'x'"},
      {"verify dtg-horizontal-stand --program " + no_a, "the fixed angle A has no value"},
      {"verify dtg-horizontal-stand --program " + no_a + " --fix alpha1=3",
       "'alpha1' is a program angle"},
      {"verify dtg-horizontal-stand --program " + no_a + " --fix A=90 --set nope=1",
       "'nope' is not a constant"},
      {"verify no-such-model --program " + no_a, "no such model"},
  };
  for (const auto& c : cases) {
    const Run r = run_harmonid(c.args);
    INFO(c.args << "\n" << r.err);
    CHECK(r.status == 2);
    CHECK(has(r.err, c.expect));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("verify: run_verify without argv", "[cli][verify]") {
  cli::VerifyOptions o;
  o.model = "dtg-horizontal-stand";
  o.program = kPrograms + "dtg-3x4-from45.csv";
  o.fix = {"A=90"};
  std::ostringstream out;
  CHECK(cli::run_verify(o, out) == cli::kOk);
  CHECK(has(out.str(), "Rank 8 of 10"));
  o.program = kPrograms + "dtg-3x4-from0.csv";
  std::ostringstream out2;
  CHECK(cli::run_verify(o, out2) == cli::kNegative);
  o.fix = {};
  std::ostringstream out3;
  CHECK_THROWS_AS(cli::run_verify(o, out3), InputError);
  // A constant set to a degenerate value: the model itself loses rank at U_L = 0.
  o.fix = {"A=90"};
  o.program = kPrograms + "dtg-3x6.csv";
  o.set = {"U_L=0"};
  std::ostringstream out4;
  CHECK(cli::run_verify(o, out4) == cli::kNegative);
  CHECK(has(out4.str(),
            "at these values of the constants the model has rank 7 even over the "
            "continuum of positions (generic rank 8): U_L is 0"));
}

TEST_CASE("verify: relations that hide a parameter only together", "[cli][verify]") {
  TempDir dir;
  const std::string model =
      dir.write("together.yaml",
                "name: together\nangles:\n  t: {}\nparameters:\n  p: [a, b, c]\n"
                "measurements:\n  y: a + b*(sin(t) + sin(2*t)) + c*cos(t)\n");
  const std::string program = dir.write("p.csv", "t\n0\n180\n");
  const Run r = run_harmonid("verify " + model + " --program " + program + " --json -");
  INFO(r.out << r.err);
  CHECK(r.status == 1);
  const json v = json::parse(r.out);
  CHECK(v["rank"] == 2);
  CHECK(v["lost"] == json::array({"b"}));
  REQUIRE(v["aliasing"].size() == 2);
  CHECK(v["aliasing"][0]["kind"] == "too few values");
  CHECK(v["aliasing"][1]["kind"] == "relations together");
  CHECK(v["aliasing"][1]["message"] ==
        "2 equally spaced t values from 0 deg (0, 180): sin(2*t) and sin(t) vanish on these "
        "values, together; b unidentifiable");
  // With no noise in the model, the noise is 1: a's std over 2 positions is 1/sqrt(2).
  CHECK(v["parameters"][0]["std"].get<double>() == Approx(std::sqrt(0.5)));
}

TEST_CASE("verify: a regressor that vanishes at the fixed angle's value exits 1",
          "[cli][verify][vanishing]") {
  // c's regressor is cos(phi + T) sin(t), zero at the program's T = 90 deg - phi: its column
  // is rounding (or the error of T's value), never an identifiable parameter with std 1e13.
  const std::string dir = std::string(HARMONID_TEST_FIXTURES) + "/models/";
  const std::string args = "verify " + testing::quoted(dir + "vanishing-regressor.yaml") +
                           " --program " + testing::quoted(dir + "vanishing-regressor.csv");
  const testing::Run j = testing::run_harmonid(args + " --json -");
  INFO(j.out << j.err);
  CHECK(j.status == 1);
  CHECK(j.err.empty());
  const json v = json::parse(j.out);
  CHECK(v["interest_identifiable"] == false);
  CHECK(v["fixed"]["T"] == 34.25);
  CHECK(v["continuum_rank"] == 2);
  REQUIRE(v["parameters"].size() == 2);
  const json& a = v["parameters"][0];
  const json& c = v["parameters"][1];
  CHECK(a["name"] == "a");
  CHECK(a["identifiable"] == true);
  CHECK(a["near_singular"] == false);
  CHECK(a["std"].get<double>() == Approx(0.5).epsilon(1e-12));
  CHECK(c["name"] == "c");
  CHECK(c["identifiable"] == false);
  CHECK(c["continuum_identifiable"] == true);
  REQUIRE(v["warnings"].is_array());
  if (c["near_singular"] == true) {
    CHECK(v["warnings"].size() == 1);
  } else {
    CHECK(c["std"].is_null());
    CHECK(v["rank"] == 1);
    CHECK(v["lost"] == json::array({"c"}));
  }
  const testing::Run text = testing::run_harmonid(args);
  INFO(text.out);
  CHECK(text.status == 1);
  CHECK(has(text.out, "parameters of interest NOT identifiable (c)"));
}

}  // namespace HARMONID_TEST_UNIT
