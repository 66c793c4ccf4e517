// Numerical honesty end to end: verdicts that do not depend on units, near-singular
// programs reported with their figures, and output that the same seed reproduces byte
// for byte.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <map>
#include <regex>
#include <string>

#include "fixtures/command.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::testing;
using nlohmann::json;

namespace {

const std::string kSeed = HARMONID_TEST_MODELS "/dtg-horizontal-stand.yaml";
const std::string kPrograms = HARMONID_TEST_MODELS "/programs/";

// The seed model with the Earth rate in rad/s instead of deg/h.
std::string seed_in_rad_per_s(const TempDir& dir) {
  const std::string text = read_file(kSeed);
  const std::regex omega("Omega: *\\{ *value: *15\\.041067");
  REQUIRE(std::regex_search(text, omega));
  return dir.write("seed-rad-s.yaml",
                   std::regex_replace(text, omega, "Omega: {value: 7.292115e-5"));
}

json run_json(const std::string& args, int expected_status = 0) {
  const Run r = run_harmonid(args + " --json -");
  INFO(args << "\n" << r.err);
  REQUIRE(r.status == expected_status);
  return json::parse(r.out);
}

// The verdicts of an analysis: everything but the coefficients (which carry the units).
json verdicts(const json& a) {
  json v;
  for (const char* k : {"rank", "null_space", "degenerate_when", "interest_identifiable",
                        "invariance", "min_distinct_values", "blocks", "gramian_rank"})
    if (a.contains(k)) v[k] = a[k];
  for (const auto& p : a["parameters"])
    v["parameters"].push_back({p["name"], p["identifiable"], p["modulated_by"], p["block"]});
  if (a.contains("numeric_checks")) v["checks_passed"] = a["numeric_checks"]["all_passed"];
  return v;
}

}  // namespace

TEST_CASE("units: the Earth rate in rad/s and in deg/h give the same verdicts",
          "[robustness][units]") {
  const TempDir dir;
  const std::string rad = seed_in_rad_per_s(dir);
  for (const std::string fix : {"", " --fix A=90", " --fix A=60"}) {
    INFO(fix);
    const json deg_h = run_json("analyze " + quoted(kSeed) + fix);
    const json rad_s = run_json("analyze " + quoted(rad) + fix);
    CHECK(verdicts(rad_s) == verdicts(deg_h));
    CHECK(deg_h["numeric_checks"]["all_passed"] == true);
    // --set gives the same as the edited file.
    const json set = run_json("analyze " + quoted(kSeed) + fix + " --set Omega=7.292115e-5");
    CHECK(verdicts(set) == verdicts(deg_h));
  }
  for (const std::string program : {"dtg-3x6.csv", "dtg-3x3.csv", "dtg-3x4-from0.csv"}) {
    INFO(program);
    const std::string args = " --program " + quoted(kPrograms + program) + " --fix A=90";
    const int status = program == "dtg-3x6.csv" ? 0 : 1;
    const json deg_h = run_json("verify " + quoted(kSeed) + args, status);
    const json rad_s = run_json("verify " + quoted(rad) + args, status);
    CHECK(rad_s["rank"] == deg_h["rank"]);
    CHECK(rad_s["interest_identifiable"] == deg_h["interest_identifiable"]);
    CHECK(rad_s["near_singular"] == deg_h["near_singular"]);
    CHECK(rad_s["condition_number"].get<double>() ==
          Approx(deg_h["condition_number"].get<double>()).epsilon(1e-9));
    for (std::size_t q = 0; q < deg_h["parameters"].size(); ++q)
      CHECK(rad_s["parameters"][q]["identifiable"] == deg_h["parameters"][q]["identifiable"]);
  }
}

TEST_CASE("near-singular programs are reported with the figures", "[robustness][honesty]") {
  const TempDir dir;
  // alpha2 at 0, 120.0000001, 240: a hair from the aliased equal steps.
  std::string csv = "alpha1,alpha2\n";
  for (const char* a1 : {"0", "120", "240"})
    for (const char* a2 : {"0", "120.0000001", "240"}) csv += std::string(a1) + "," + a2 + "\n";
  const std::string p = dir.write("near.csv", csv);
  // Identifiable in exact arithmetic, but wZ and wYZ only along a direction with sigma <
  // 1e-8 sigma_max: near-singular, never plainly identifiable, so the verdict is negative.
  const json j = run_json("verify " + quoted(kSeed) + " --program " + quoted(p) + " --fix A=90", 1);
  CHECK(j["rank"] == 8);
  CHECK(j["near_singular"] == true);
  CHECK(j["interest_identifiable"] == false);
  for (const auto& q : j["parameters"]) {
    INFO(q.dump());
    const bool merged = q["name"] == "wZ" || q["name"] == "wYZ";
    CHECK(q["near_singular"] == merged);
    if (merged) CHECK(q["identifiable"] == false);
    if (merged) CHECK(q["std"].get<double>() > 1e5);
  }
  CHECK(j["warnings"].size() == 2);
  CHECK(j["smallest_singular_value"].get<double>() < 1e-8);
  CHECK(j["condition_number"].get<double>() > 1e8);
  const Run text = run_harmonid("verify " + quoted(kSeed) + " --program " + quoted(p) + " --fix A=90");
  INFO(text.out);
  CHECK_THAT(text.out, Catch::Contains("near-singular") || Catch::Contains("near singular"));
  CHECK_THAT(text.out, Catch::Contains("condition number"));
}

TEST_CASE("determinism: the same seed gives the same bytes", "[robustness][determinism]") {
  const TempDir dir;
  const std::string program = quoted(kPrograms + "dtg-3x6.csv");
  const std::string truth = quoted(HARMONID_TEST_MODELS "/truth/dtg-horizontal-stand.yaml");
  const std::vector<std::string> commands = {
      "analyze " + quoted(kSeed) + " --seed 7",
      "analyze " + quoted(kSeed) + " --fix A=90 --seed 3",
      "design " + quoted(kSeed) + " --fix A=90 --positions 9 --step 5 --starts 2 --seed 4",
      "simulate " + quoted(kSeed) + " --fix A=90 --program " + program + " --truth " + truth +
          " --trials 200 --seed 5",
  };
  for (const std::string& c : commands) {
    INFO(c);
    const std::string a = dir.file("a.json"), b = dir.file("b.json");
    const Run ra = run_harmonid(c + " --json " + quoted(a));
    const Run rb = run_harmonid(c + " --json " + quoted(b));
    INFO(ra.err << rb.err);
    REQUIRE(ra.status == 0);
    REQUIRE(rb.status == 0);
    const std::string ja = read_file(a);
    CHECK(ja == read_file(b));
    // The seed is recorded in the output.
    const json j = json::parse(ja);
    const bool has_seed = j.contains("seed") ||
                          (j.contains("numeric_checks") && j["numeric_checks"].contains("seed"));
    CHECK(has_seed);
  }
  // Another seed changes the simulation (the noise), so the test above can fail.
  const std::string c = commands.back();
  const Run r1 = run_harmonid(c + " --json -");
  const Run r2 = run_harmonid(std::regex_replace(c, std::regex("--seed 5"), "--seed 6") + " --json -");
  CHECK(r1.out != r2.out);
}

TEST_CASE("irrational coefficients: a condition is decided or undecided, never given a wrong rank",
          "[robustness][honesty]") {
  // y = p0 c sin(t) cos(A) + p1 (sin(A) + 1) with c = sqrt(3) or sqrt(2)/2 (a shift by
  // pi/4): at A = 270 deg both regressors vanish (rank 0 of 2). The square roots are
  // symbols for the factorization and obey their squares in the elimination, so every
  // variant is decided with rank 0 there, as the variant without a root is.
  const TempDir dir;
  const auto model = [&](const std::string& y) {
    return dir.write("irrational.yaml", "name: irrational\nangles:\n  t: {}\n  A: {fixed: true}\nparameters:\n"
                                        "  p: [p0, p1]\nmeasurements:\n  y: '" + y + "'\n");
  };
  for (const std::string c : {"sqrt(3)*sin(t)", "sin(t - pi/4)*2", "sqrt(6)*sin(t + pi/3)", "sin(t)"}) {
    INFO(c);
    const json a = run_json("analyze " + quoted(model("p0*" + c + "*cos(A) + p1*(sin(A) + 1)")));
    CHECK(a["rank"] == 2);
    CHECK(a["numeric_checks"]["all_passed"] == true);
    bool at_270 = false;
    for (const auto& d : a["conditions"])
      if (d["factor"] == "sin(A) + 1") {
        at_270 = true;
        CHECK(d["rank_when_zero"] == 0);
      }
    CHECK(at_270);
    CHECK(a["exact"] == true);
  }
  // sin(A) = sqrt(2)/2 (A = 45 or 135 deg) hides p0: its factor, of degree 2 in the
  // half-angle tangent u with sqrt(2) in it, has the zeros u = sqrt(2) -+ 1, numbers of the
  // field the elimination works in: split into the two angles, each a condition of rank 1,
  // as a rational sine value splits (from the real zeros of the factor's norm over the
  // roots, a rational polynomial). With cos(A) = sqrt(2)/2 hiding p1 as well, 45 deg
  // (both) is rank 0, and 135 and 315 deg (one each) pair into cos(A) + sin(A).
  for (const auto& [y, expected] : std::vector<std::pair<std::string, std::map<std::string, int>>>{
           {"p0*(sin(A) - sqrt(2)/2)*sin(t) + p1*cos(t)",
            {{"1 - sqrt(2)*cos(A)/2 - sqrt(2)*sin(A)/2", 1}, {"sqrt(2)*cos(A)/2 - sqrt(2)*sin(A)/2 + 1", 1}}},
           {"p0*(sin(A) - sqrt(2)/2)*sin(t) + p1*(cos(A) - sqrt(2)/2)*cos(t)",
            {{"1 - sqrt(2)*cos(A)/2 - sqrt(2)*sin(A)/2", 0}, {"cos(A) + sin(A)", 1}}},
           // sin(A) + cos(A) = sqrt(2) only at 45 deg, a double zero: the factor never changes
           // sign, which had been taken for "no real solutions", and p1's loss there missed.
           {"p0*sin(t) + p1*(sin(A) + cos(A) - sqrt(2))*cos(t)", {{"1 - sqrt(2)*cos(A)/2 - sqrt(2)*sin(A)/2", 1}}},
           // |sin(A) + cos(A)| <= sqrt(2) < sqrt(3): no real zero, no condition.
           {"p0*sin(t) + p1*(sin(A) + cos(A) + sqrt(3))*cos(t)", {}}}) {
    INFO(y);
    const json a = run_json("analyze " + quoted(model(y)));
    CHECK(a["rank"] == 2);
    CHECK(a["exact"] == true);
    CHECK(a["numeric_checks"]["all_passed"] == true);
    std::map<std::string, int> got;
    for (const auto& d : a["conditions"]) got[d["factor"].get<std::string>()] = d["rank_when_zero"].get<int>();
    CHECK(got == expected);
  }
  // sin(A) = sqrt(2)/3: the tangents (3 sqrt(2) -+ sqrt(14))/2 have degree 4 over the
  // rationals, beyond the splitting. Undecided, said so, and no rank claimed for it.
  const json a = run_json("analyze " + quoted(model("p0*(sin(A) - sqrt(2)/3)*sin(t) + p1*cos(t)")));
  CHECK(a["rank"] == 2);
  CHECK(a["exact"] == false);
  CHECK(a["numeric_checks"]["all_passed"] == true);
  for (const auto& d : a["conditions"]) CHECK(d["factor"] != "sqrt(2) - 3*sin(A)");
  bool noted = false;
  for (const auto& n : a["condition_note_details"])
    if (n["kind"] == "condition_undecided" && n["factors"][0] == "sqrt(2) - 3*sin(A)") noted = true;
  CHECK(noted);
}

TEST_CASE("a fixed angle without a closed form is a number in the conditions on the constants",
          "[robustness][honesty]") {
  // With A fixed at 20 deg, cos(A) is cos(pi/9), whose half-angle tangent the algebra keeps
  // as a transcendental number. A condition on the constant eps must take it at its value:
  // cos(eps) = -3 cos(A) has a real solution only where |3 cos(A)| <= 1 (A within 19.47 deg
  // of 90 or 270), never at 10, 20 or 34.25 deg, where it had been read as a condition in
  // eps and the tangent together (rank 1), which no numeric point could then place. At
  // 80 deg, cos(eps) = -0.52 holds at real eps, and p2 merges with p1 there.
  const TempDir dir;
  const std::string file =
      dir.write("number-angle.yaml",
                "name: number_angle\nangles:\n  t: {}\n  A: {fixed: true}\nconstants:\n  eps: {value: 0.37}\n"
                "parameters:\n  x: [p1, p2]\nmeasurements:\n  y: p1*cos(t) + p2*(cos(t) + (cos(eps) + 3*cos(A))*sin(t))\n");
  for (const std::string a : {"10", "20", "34.25", "80"}) {
    INFO("A = " << a);
    const json r = run_json("analyze " + quoted(file) + " --fix A=" + a);
    CHECK(r["rank"] == 2);
    CHECK(r["numeric_checks"]["all_passed"] == true);
    if (a == "80") {
      REQUIRE(r["conditions"].size() == 1);
      CHECK(r["conditions"][0]["rank_when_zero"] == 1);
      // The numeric checks placed a point on it and found the rank there.
      continue;
    }
    CHECK(r["conditions"].empty());
    bool noted = false;
    for (const auto& n : r["condition_note_details"])
      if (n["kind"] == "no_real_solutions") noted = true;
    CHECK(noted);
  }
}

TEST_CASE("a constant both outside and inside sin and cos has its point 0 decided and nothing else claimed",
          "[robustness][honesty]") {
  // eps and sin(eps) are two symbols to the algebra (eps and the tangent w of eps/2), tied by
  // w = tan(eps/2). Each model loses p2 against p1 where the coefficient of sin(t) vanishes,
  // which is at eps = 0 for all of them (and at +-1.8955 for eps - 2 sin(eps)). Taken as
  // independent, eps^2 + 1 - cos(eps) had been "no real solutions" (rank 2 claimed at
  // eps = 0), and eps - sin(eps) a condition whose numeric point was not on it (exit 3).
  const TempDir dir;
  const auto model = [&](const std::string& name, const std::string& coefficient, const std::string& eps) {
    return dir.write(name + ".yaml", "name: " + name + "\nangles:\n  t: {}\nconstants:\n  eps: {value: " + eps +
                                         "}\nparameters:\n  x: [p1, p2]\nmeasurements:\n  y: p1*cos(t) + p2*(cos(t) + (" +
                                         coefficient + ")*sin(t))\n");
  };
  for (const std::string coefficient : {"eps - sin(eps)", "eps^2 + 1 - cos(eps)", "eps - 2*sin(eps)", "eps*cos(eps)"}) {
    INFO(coefficient);
    const json a = run_json("analyze " + quoted(model("linked", coefficient, "0.3")));
    CHECK(a["rank"] == 2);
    CHECK(a["numeric_checks"]["all_passed"] == true);
    std::map<std::string, int> got;
    for (const auto& d : a["conditions"]) got[d["factor"].get<std::string>()] = d["rank_when_zero"].get<int>();
    CHECK(got["eps"] == 1);
    // The rest of the zeros solve a transcendental equation: not decided, and said so.
    bool noted = false;
    for (const auto& n : a.value("condition_note_details", json::array())) {
      CHECK(n["kind"] != "no_real_solutions");
      if (n["kind"] == "condition_undecided") noted = true;
    }
    // eps cos(eps) = 0 at eps = 0 and where cos(eps) = 0 (w = +-1, eps transcendental):
    // both decided.
    CHECK(noted == (coefficient != "eps*cos(eps)"));
    CHECK(a["exact"] == !noted);
    // The same model with eps = 0 written in: rank 1, as the condition says.
    std::string at_zero = coefficient;
    at_zero = std::regex_replace(at_zero, std::regex("eps"), "0");
    CHECK(run_json("analyze " + quoted(model("at_zero", at_zero, "0.3")))["rank"] == 1);
  }
}

TEST_CASE("a condition within a condition: the minors on a condition's zeros lower the rank further",
          "[robustness][honesty]") {
  // On sin(A) = K cos(A) p2 merges with p1 (rank 2); there p3's regressor is (K - 1) sin 2t,
  // so K = 1 as well (A = 45, 225 deg) leaves rank 1. K = 1 alone lowers nothing, so it is
  // no condition of the whole matrix and no pair of conditions finds it. With no Earth rate
  // (U_L = U_N = 0, no real point of U_N^2 + U_L^2 by itself) a gyro triad measures only its
  // biases: rank 3 of 14.
  const TempDir dir;
  const std::string y = "p1*cos(t) + p2*(cos(t) + (K*cos(A) - sin(A))*sin(t)) + p3*((K*cos(A) - sin(A))*cos(2*t) + (K - 1)*sin(2*t))";
  const auto model = [&](const std::string& name, const std::string& text) {
    return dir.write(name + ".yaml", "name: " + name + "\nangles:\n  t: {}\n  A: {fixed: true}\nconstants:\n  K: {value: 3}\n"
                                         "parameters:\n  x: [p1, p2, p3]\nmeasurements:\n  y: '" + text + "'\n");
  };
  const json a = run_json("analyze " + quoted(model("nested", y)));
  CHECK(a["rank"] == 3);
  CHECK(a["numeric_checks"]["all_passed"] == true);
  REQUIRE(a["joint_conditions"].size() == 1);
  CHECK(a["joint_conditions"][0]["rank_when_zero"] == 1);
  CHECK(a["joint_conditions"][0]["factors"][1] == "sin(A) - cos(A)");
  // The same with K = 1 written in and A at 45 deg, then at 225: rank 1.
  const std::string at_one = std::regex_replace(y, std::regex("K"), "1");
  for (const char* deg : {"45", "225"})
    CHECK(run_json("analyze " + quoted(model("at_one", at_one)) + " --fix A=" + deg)["rank"] == 1);
  const json triad = run_json("analyze gyro-triad-three-axis");
  bool no_earth_rate = false;
  for (const auto& j : triad["joint_conditions"])
    if (j["rank_when_zero"] == 3) no_earth_rate = true;
  CHECK(no_earth_rate);
}

}  // namespace HARMONID_TEST_UNIT
