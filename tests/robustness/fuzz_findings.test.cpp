// The findings of the fuzzers (fuzz/analyze.cpp), each as it was found: the whole analysis
// and its numeric confirmation must agree, or say why they cannot.
#include <catch2/catch.hpp>

#include <string>

#include "numeric/checks.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

std::string model(const std::string& constants, const std::string& parameters,
                  const std::string& measurements) {
  return "name: fuzz\nangles:\n  t: {}\n  u: {}\n  A: {fixed: true}\nconstants:\n" + constants +
         "parameters:\n  p: [" + parameters + "]\nmeasurements:\n" + measurements;
}

numeric::NumericChecks checked(const std::string& text, unsigned seed = 1) {
  const symbolic::Model m = symbolic::load_model_text(text, "fuzz.yaml");
  symbolic::AnalysisOptions o;
  o.seed = seed;
  const symbolic::Analysis a = symbolic::analyze(m, o);
  numeric::NumericChecks c = numeric::check_analysis(a, m.constant_values(), seed);
  for (const auto& k : c.checks) {
    INFO(k.name << ": " << harmonid::reports::check_detail(k));
    CHECK(k.passed);
  }
  return c;
}

}  // namespace

TEST_CASE("fuzz finding: an irrational coefficient in a hidden direction", "[robustness][fuzz]") {
  // sin(A - pi/4) brings sqrt(2) into the null space, where GiNaC's lcm refused it.
  checked(model("  K: 2\n  L: 1/4\n", "p0, p1, p2", "  y0: '0 + p0*sin(A - pi/4) + p1 + p2*sin(1*u) + p2'\n"));
}

TEST_CASE("fuzz finding: a regressor that cancels near the check's azimuth", "[robustness][fuzz]") {
  // 1 - cos(A): the Gramian's entries lose digits near A = 0; the comparison allows for it.
  for (unsigned seed = 1; seed <= 6; ++seed)
    checked(model("  K: 1\n  L: 1/6\n", "p0, p1, p2, p3", "  y0: '0 + p0*sin(A - pi/2) + p0'\n  y1: '0'\n"), seed);
}

TEST_CASE("fuzz finding: the model's constants on a condition", "[robustness][fuzz]") {
  // At K = 1 the regressors of p0 and p1 coincide: the generic rank 2 does not hold there,
  // which the checks report (rank 1 at the model's values) before checking at K moved off.
  const numeric::NumericChecks c =
      checked("name: fuzz\nangles:\n  t: {}\n  u: {}\nconstants:\n  K: 1\n  L: 1/3\nparameters:\n"
              "  p: [p0, p1]\nmeasurements:\n  y0: '0 + p0 + p0*sin(1*t)*K + p1 + p1*sin(1*t)'\n  y1: '0'\n");
  REQUIRE(!c.checks.empty());
  CHECK(c.checks.front().name == "constants on a condition");
  CHECK_THAT(harmonid::reports::check_detail(c.checks.front()), Catch::Contains("make K-1 vanish: rank 1 there") ||
                                          Catch::Contains("vanish: rank 1 there"));
  CHECK(c.constants.at("K") != 1.0);
}

TEST_CASE("fuzz finding: a condition solved by an irrational constant", "[robustness][fuzz]") {
  // 1 + K sin(A - pi/4) vanishes at K = sqrt(2)/(sin A - cos A)... never at a rational K: the
  // check places K there exactly, an algebraic number.
  checked("name: fuzz\nangles:\n  t: {}\n  A: {fixed: true}\nconstants:\n  K: 1\n  L: 1/5\n"
          "parameters:\n  p: [p0, p1]\nmeasurements:\n  y0: '0 + p1 + p1*K*sin(A - pi/4)'\n  y1: '0 + p0'\n");
}

}  // namespace HARMONID_TEST_UNIT
