// Hostile and awkward input, end to end through the harmonid executable: every case gets a
// one-line error naming the file and the place (exit status 2) or a correct result, within
// a time limit (a hang fails the test) and, outside sanitizer builds, 4 GiB of memory.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "fixtures/command.h"
#include "fixtures/models.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::testing;
using nlohmann::json;

namespace {

// A model of two program angles t, u with parameters a, b, c; `channel` is its measurement
// (with K = 2 a constant), `extra` more YAML at the end.
std::string model(const std::string& channel, const std::string& extra = "",
                  const std::string& parameters = "g: [a, b, c]") {
  return "name: hostile\n"
         "angles:\n"
         "  t: {}\n"
         "  u: {}\n"
         "constants:\n"
         "  K: 2\n"
         "parameters:\n"
         "  " + parameters + "\n"
         "measurements:\n"
         "  y: '" + channel + "'\n" + extra;
}

// analyze MODEL --json - on a model text; the JSON when the status is 0.
struct Analysis {
  Run run;
  json j;
};
Analysis analyze(const TempDir& dir, const std::string& text, const std::string& options = "") {
  const std::string path = dir.write("m.yaml", text);
  Analysis a;
  a.run = run_harmonid("analyze " + quoted(path) + " --json - " + options);
  if (a.run.status == 0) a.j = json::parse(a.run.out);
  return a;
}

Run analyze_bad(const TempDir& dir, const std::string& text, const std::string& options = "") {
  return run_harmonid("analyze " + quoted(dir.write("m.yaml", text)) + " " + options);
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

}  // namespace

TEST_CASE("hostile input: huge exponents, within a limit that can be raised",
          "[robustness][hostile]") {
  const TempDir dir;
  // sin(t)^100000 is refused where it is written, naming the option that raises the limit.
  expect_bad_input(analyze_bad(dir, model("a*sin(t)^100000 + b*cos(u) + c")),
                   "m.yaml:10:", "exponent 100000 exceeds the limit of 256");
  // Raised, the exponent passes and the harmonic it reaches is bounded next.
  expect_bad_input(analyze_bad(dir, model("a*sin(t)^100000 + b*cos(u) + c"),
                               "--max-exponent 100000"),
                   "measurements.y", "harmonic 100000 of t, over the limit of 256 (--max-harmonic)");
  // Within raised limits the answer is exact: sin(t)^300 is a sum of odd harmonics up to 300.
  const Analysis ok = analyze(dir, model("a*sin(t)^300 + b*cos(u) + c"),
                              "--max-exponent 300 --max-harmonic 300");
  INFO(ok.run.err);
  REQUIRE(ok.run.status == 0);
  CHECK(ok.j["rank"] == 3);
  CHECK(ok.j["parameters"][0]["harmonics"].size() == 151);  // cos(0 t) .. cos(300 t), even k
}

TEST_CASE("hostile input: high harmonics", "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model("a*cos(1000*u) + b*sin(t) + c")), "measurements.y",
                   "could reach harmonic 1000 of u, over the limit of 256 (--max-harmonic)");
  // Products reach high harmonics too, and are bounded before being multiplied out.
  expect_bad_input(analyze_bad(dir, model("a*(sin(100*t)*cos(100*u))^3 + b + c*sin(t)")),
                   "measurements.y", "could reach harmonic 300 of t");
  const Analysis ok = analyze(dir, model("a*cos(1000*u) + b*sin(t) + c"), "--max-harmonic 1000");
  INFO(ok.run.err);
  REQUIRE(ok.run.status == 0);
  CHECK(ok.j["rank"] == 3);
  CHECK(ok.j["parameters"][0]["harmonics"][0]["term"] == "cos(1000*u)");
}

TEST_CASE("hostile input: expressions that multiply out enormously", "[robustness][hostile]") {
  const TempDir dir;
  // Each power is within the limits, but multiplied out it would have ~10^9 terms.
  expect_bad_input(analyze_bad(dir, model("a*(sin(t) + cos(t) + sin(u) + cos(u) + K)^200 + b + c")),
                   "measurements.y", "over the limit of 100000 (--max-terms)");
  // Definitions that square the one before: a tree of 2^40 leaves in a small graph.
  std::string defs = "definitions:\n  d0: sin(t) + cos(u)\n";
  for (int i = 1; i <= 40; ++i)
    defs += "  d" + std::to_string(i) + ": d" + std::to_string(i - 1) + "*d" +
            std::to_string(i - 1) + " + sin(t)\n";
  const std::string doubling =
      "name: hostile\nangles:\n  t: {}\n  u: {}\nparameters:\n  g: [a, b]\n" + defs +
      "measurements:\n  y: a*d40 + b\n";
  const Run r = analyze_bad(dir, doubling);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("m.yaml"));
  CHECK(r.err.find('\n') == r.err.size() - 1);
}

TEST_CASE("hostile input: deeply nested and very long expressions", "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model(repeat("(", 1000) + "a" + repeat(")", 1000) + " + b + c")),
                   "m.yaml:10:", "nested too deeply (more than 200 levels)");
  expect_bad_input(analyze_bad(dir, model(repeat("-", 5000) + "a + b + c")), "m.yaml:10:",
                   "nested too deeply");
  // Raised, the same nesting gives the plain answer.
  const Analysis deep = analyze(dir, model(repeat("(", 300) + "a" + repeat(")", 300) + " + b*sin(t) + c*cos(u)"),
                                "--max-depth 400");
  INFO(deep.run.err);
  REQUIRE(deep.run.status == 0);
  CHECK(deep.j["rank"] == 3);
  expect_bad_input(analyze_bad(dir, model("a + b + c" + repeat(" + 0*a", 20000))), "m.yaml:10:",
                   "longer than 100000 characters");
  // A long sum within the limits: 2000 terms, each harmonic once.
  std::string sum = "a + b*sin(t) + c*cos(u)";
  for (int k = 2; k < 2000; ++k) sum += " + 0*a*cos(" + std::to_string(k % 200) + "*t)";
  const Analysis ok = analyze(dir, model(sum));
  INFO(ok.run.err);
  REQUIRE(ok.run.status == 0);
  CHECK(ok.j["rank"] == 3);
}

TEST_CASE("hostile input: thousands of parameters", "[robustness][hostile]") {
  const TempDir dir;
  // p_i on one of five regressors: rank 5, the rest hidden in identifiable sums.
  auto many = [](int n) {
    const char* shapes[] = {"sin(t)", "cos(t)", "sin(u)", "cos(u)", "1"};
    std::string names, channel;
    for (int i = 0; i < n; ++i) {
      names += (i ? ", p" : "p") + std::to_string(i);
      channel += (i ? " + p" : "p") + std::to_string(i) + "*" + shapes[i % 5];
    }
    return "name: many\nangles:\n  t: {}\n  u: {}\nparameters:\n  p: [" + names +
           "]\nmeasurements:\n  y: " + channel + "\n";
  };
  expect_bad_input(analyze_bad(dir, many(3000)), "parameters.p[500]",
                   "more than 500 parameters (the limit; raise it with --max-parameters)");
  const Run raised = analyze_bad(dir, many(600), "--max-parameters 600 --no-checks");
  INFO(raised.err);
  CHECK(raised.status == 0);
  const Analysis ok = analyze(dir, many(250));
  INFO(ok.run.err);
  REQUIRE(ok.run.status == 0);
  CHECK(ok.j["rank"] == 5);
  CHECK(ok.j["null_space"].size() == 245);
  CHECK(ok.j["numeric_checks"]["all_passed"] == true);
}

TEST_CASE("hostile input: division by zero, 0^0, NaN and infinite constants",
          "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model("a/0 + b + c")), "m.yaml:10:", "division by zero");
  expect_bad_input(analyze_bad(dir, model("a/(sin(t) - sin(t)) + b + c")), "m.yaml:10:",
                   "division by zero");
  expect_bad_input(analyze_bad(dir, model("a*0^0 + b + c")), "m.yaml:10:", "0^0 is undefined");
  // A constant that divides by zero only at its value: symbolically fine, numerically not.
  const std::string at_pole = model("a/(K - 2) + b*sin(t) + c*cos(u)");
  const Analysis pole = analyze(dir, at_pole);
  INFO(pole.run.err);
  REQUIRE(pole.run.status == 0);
  CHECK(pole.j["rank"] == 3);
  CHECK_THAT(pole.j["numeric_checks_skipped"].get<std::string>(),
             Catch::Contains("m.yaml: constants: the coefficient") &&
                 Catch::Contains("is undefined (division by zero) at the constants' values"));
  // NaN and infinity are not numbers of the language.
  for (const std::string v : {".nan", ".inf", "nan", "inf", "-inf", "1e999999"}) {
    INFO(v);
    const std::string text = "name: hostile\nangles:\n  t: {}\nconstants:\n  K: " + v +
                             "\nparameters:\n  g: [a, b]\nmeasurements:\n  y: a*K + b*sin(t)\n";
    expect_bad_input(analyze_bad(dir, text), "m.yaml:5:", "constants.K");
  }
  // A value too large for a double: exact symbolically, refused numerically.
  expect_bad_input(run_harmonid("analyze " + quoted(dir.write("m.yaml", model("a*K + b*sin(t) + c*cos(u)"))) +
                                " --set K=1e400"),
                   "--set K=1e400", "not a finite number");
  expect_bad_input(run_harmonid("analyze " + quoted(dir.write("m.yaml", model("a*K + b*sin(t) + c*cos(u)"))) +
                                " --set K=nan"),
                   "--set K=nan", "not a number");
}

TEST_CASE("hostile input: empty groups, unused parameters, measurements without parameters",
          "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model("a + b*sin(t)", "", "g: []")), "parameters.g",
                   "a group needs at least one parameter");
  // c appears in no measurement: it is hidden, and said so.
  const Analysis unused = analyze(dir, model("a + b*sin(t)"));
  INFO(unused.run.err);
  REQUIRE(unused.run.status == 0);
  CHECK(unused.j["rank"] == 2);
  CHECK(unused.j["null_space"] == json::parse(R"([{"c": "1"}])"));
  CHECK(unused.j["parameters"][2]["identifiable"] == false);
  CHECK(unused.j["interest_identifiable"] == false);
  // A measurement with no parameter in it carries no information, and is said so too.
  const std::string two = "name: hostile\nangles:\n  t: {}\nparameters:\n  g: [a, b]\n"
                          "measurements:\n  y: a + b*sin(t)\n  z: cos(t)\n";
  const Analysis none = analyze(dir, two);
  INFO(none.run.err);
  REQUIRE(none.run.status == 0);
  CHECK(none.j["rank"] == 2);
  const std::string nothing = "name: hostile\nangles:\n  t: {}\nparameters:\n  g: [a]\n"
                              "measurements:\n  z: cos(t)\n";
  const Analysis zero = analyze(dir, nothing);
  INFO(zero.run.err);
  REQUIRE(zero.run.status == 0);
  CHECK(zero.j["rank"] == 0);
  CHECK(zero.j["interest_identifiable"] == false);
}

TEST_CASE("hostile input: names that collide", "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model("a + b*sin(t) + c", "", "g: [a, t, c]")),
                   "parameters.g[1]", "'t'");
  const std::string pi = "name: hostile\nangles:\n  t: {}\nconstants:\n  pi: 3\n"
                         "parameters:\n  g: [a]\nmeasurements:\n  y: a\n";
  expect_bad_input(analyze_bad(dir, pi), "m.yaml:5:", "pi");
  expect_bad_input(analyze_bad(dir, model("a + b + c", "", "sin: [a, b, c]")), "m.yaml:8:",
                   "sin");
  expect_bad_input(analyze_bad(dir, model("a + b + c", "", "g: [a, b, g]")), "m.yaml:8:", "'g'");
}

TEST_CASE("hostile input: non-ASCII and LaTeX-special names and text", "[robustness][hostile]") {
  const TempDir dir;
  expect_bad_input(analyze_bad(dir, model("a + b + c", "", "g: [a, b, \xCF\x89]")),
                   "parameters.g[2]", "");
  expect_bad_input(analyze_bad(dir, model("a + b + \xCF\x89")), "m.yaml:10:",
                   "non-ASCII character");
  // Text and LaTeX keys that try to run TeX are escaped or refused: the report holds none
  // of it as commands.
  const std::string text =
      "name: hostile\n"
      "title: 'a \\input{/etc/passwd} $x$ 100% #1 & {~^} \\\\ \xD0\xB3\xD0\xB8\xD1\x80\xD0\xBE'\n"
      "source: '\\write18{touch pwned}'\n"
      "angles:\n"
      "  t: {latex: '\\immediate\\write18{touch pwned}', description: '\\openout'}\n"
      "constants:\n"
      "  K_1: {value: 2, latex: '\\def\\x{1}', description: '%'}\n"
      "parameters:\n"
      "  g_x: [a_1, b__2, c_]\n"
      "latex:\n"
      "  a_1: '\\catcode`\\^^M=13'\n"
      "  b__2: '\\omega_{2}'\n"
      "measurements:\n"
      "  y_1: a_1 + K_1*b__2*sin(t) + c_*cos(t)\n";
  const std::string path = dir.write("m.yaml", text);
  const std::string tex = dir.file("r.tex");
  const Run r = run_harmonid("report " + quoted(path) + " -o " + quoted(tex));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string out = read_file(tex);
  for (const std::string bad : {"\\input{", "\\write18", "\\immediate", "\\def\\x", "\\catcode",
                                "\\openout"}) {
    INFO(bad);
    CHECK(out.find(bad) == std::string::npos);
  }
  CHECK(out.find("\\omega_{2}") != std::string::npos);  // plain math is kept
  CHECK(out.find("100\\%") != std::string::npos);
}

namespace {

// The seed's 3 x 6 grid (alpha1 0, 120, 240; alpha2 every 60 deg) as CSV lines.
std::string grid_rows(const std::string& eol = "\n") {
  std::string s;
  for (int a1 : {0, 120, 240})
    for (int a2 = 0; a2 < 360; a2 += 60) s += std::to_string(a1) + "," + std::to_string(a2) + eol;
  return s;
}

Run verify(const TempDir& dir, const std::string& csv, const std::string& options = "--fix A=90") {
  return run_harmonid("verify dtg-horizontal-stand --program " + quoted(dir.write("p.csv", csv)) +
                      " --json - " + options);
}

}  // namespace

TEST_CASE("awkward CSV: BOM, CRLF, comments, quotes give the plain answer", "[robustness][csv]") {
  const TempDir dir;
  const std::string plain = "alpha1,alpha2\n" + grid_rows();
  const Run ref = verify(dir, plain);
  INFO(ref.err);
  REQUIRE(ref.status == 0);
  const json r = json::parse(ref.out);
  CHECK(r["rank"] == 8);
  for (const std::string& awkward :
       {"\xEF\xBB\xBF" + plain, "alpha1,alpha2\r\n" + grid_rows("\r\n"),
        "# a comment\n\nalpha1 , alpha2\n# between rows\n" + grid_rows() + "\n\n",
        "\"alpha1\",\"alpha2\"\n" + grid_rows()}) {
    const Run v = verify(dir, awkward);
    INFO(awkward.substr(0, 40) << "\n" << v.err);
    REQUIRE(v.status == 0);
    CHECK(json::parse(v.out) == r);
  }
}

TEST_CASE("awkward CSV: bad cells are named by file, line and column", "[robustness][csv]") {
  const TempDir dir;
  const std::string head = "alpha1,alpha2\n0,0\n";
  expect_bad_input(verify(dir, head + "120\n"), "p.csv:3:", "1 cell, but the header has 2");
  expect_bad_input(verify(dir, head + "120,\n"), "p.csv:3:5", "a missing value");
  expect_bad_input(verify(dir, head + "120,0,7\n"), "p.csv:3:", "3 cells, but the header has 2");
  expect_bad_input(verify(dir, "alpha1,alpha2,beta\n0,0,1\n"), "p.csv:1:", "unknown column 'beta'");
  expect_bad_input(verify(dir, head + "120,abc\n"), "p.csv:3:5", "not a number: 'abc'");
  expect_bad_input(verify(dir, head + "nan,0\n"), "p.csv:3:1", "not a number");
  expect_bad_input(verify(dir, head + "120,400\n"), "p.csv:3:5",
                   "outside the stand's range [0, 360]");
  expect_bad_input(verify(dir, ""), "p.csv", "empty");
  expect_bad_input(verify(dir, "alpha1,alpha2\r\n0,0\r\n1\xC2\xB0,0\r\n"), "p.csv:3:1",
                   "not a number");
}

TEST_CASE("awkward programs: repeated positions and a program of one row", "[robustness][csv]") {
  const TempDir dir;
  // A position written twice counts twice: the same as repeat 2.
  const std::string twice = "alpha1,alpha2\n" + grid_rows() + "0,0\n";
  std::string repeat = "alpha1,alpha2,repeat\n0,0,2\n";
  for (int a1 : {0, 120, 240})
    for (int a2 = 0; a2 < 360; a2 += 60)
      if (a1 || a2) repeat += std::to_string(a1) + "," + std::to_string(a2) + ",1\n";
  const Run a = verify(dir, twice), b = verify(dir, repeat);
  INFO(a.err << b.err);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  CHECK(ja["positions"] == 18);
  CHECK(ja["measurements"] == 19);
  CHECK(ja["rank"] == 8);
  CHECK(ja["parameters"] == jb["parameters"]);
  // One row: rank 1, the verdict negative (exit status 1), every figure still given.
  const Run one = verify(dir, "alpha1,alpha2\n0,0\n");
  INFO(one.err);
  REQUIRE(one.status == 1);
  const json j = json::parse(one.out);
  CHECK(j["positions"] == 1);
  CHECK(j["rank"] == 1);
  CHECK(j["interest_identifiable"] == false);
}

// The sanitizer builds turn Eigen's own index and size checks on (CMakeLists.txt forces a
// header that defines eigen_assert into every file): there a bad index inside Eigen's inline
// code aborts, which UndefinedBehaviorSanitizer, kept out of that code, would not report.
TEST_CASE("sanitizer builds check Eigen's own assertions", "[robustness]") {
#ifndef HARMONID_EIGEN_ASSERTIONS
  CHECK_FALSE(kSanitized);
#else
  SUCCEED("Eigen's assertions are on");
#endif
}

}  // namespace HARMONID_TEST_UNIT
