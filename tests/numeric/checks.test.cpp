#include "numeric/checks.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "symbolic/model_file.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

const numeric::Check* find_check(const numeric::NumericChecks& c, const std::string& name) {
  for (const auto& k : c.checks)
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace

TEST_CASE("checks: the seed, every check passed", "[numeric][checks][seed]") {
  const symbolic::Analysis a = symbolic::analyze(testing::seed_model());
  const auto c = numeric::check_analysis(a, testing::seed_model().constant_values());
  for (const auto& k : c.checks) {
    INFO(k.name << ": " << harmonid::reports::check_detail(k));
    CHECK(k.passed);
    CHECK_FALSE(k.undecided);
  }
  CHECK(c.all_passed());
  CHECK(c.undecided() == 0);
}

TEST_CASE("checks: 30 copies of the seed channel (300 parameters) agree with the exact analysis",
          "[numeric][checks][large]") {
  // Each copy has its own channel and parameters: the matrices of the checks split into
  // 30 independent blocks of rank 8, whose null directions (w0 - U_N cos(A) gP, wY +
  // U_N cos(A) er3) must not read as rank from the rounding of 300 columns together.
  const symbolic::Model m = symbolic::load_model_text(testing::seed_copies_text(30), "seed-x30.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  REQUIRE(a.identifiability.rank == 240);
  REQUIRE(a.gramian.rank == 240);
  const auto c = numeric::check_analysis(a, m.constant_values());
  for (const auto& k : c.checks) {
    INFO(k.name << ": " << harmonid::reports::check_detail(k));
    CHECK(k.passed);
  }
  CHECK(c.all_passed());
  CHECK(c.undecided() == 0);
  for (const char* name : {"generic rank", "identifiable parameters", "Gramian", "grid witness"}) {
    INFO(name);
    CHECK(find_check(c, name) != nullptr);
  }
  CHECK(find_check(c, "Gramian")->figures.rank == 240u);
  CHECK(find_check(c, "Gramian")->figures.exact == 240u);
  CHECK_THAT(harmonid::reports::check_detail(*find_check(c, "Gramian")), Catch::Contains("rank 240 (exact 240"));
}

TEST_CASE("checks: an undecided check is no disagreement", "[numeric][checks]") {
  numeric::NumericChecks c;
  c.checks.push_back({numeric::CheckKind::generic_rank, "generic rank", true, false, {}});
  c.checks.push_back({numeric::CheckKind::gramian, "Gramian", false, true, {}});
  CHECK(c.all_passed());
  CHECK(c.undecided() == 1);
  c.checks.push_back({numeric::CheckKind::null_space, "null space", false, false, {}});
  CHECK_FALSE(c.all_passed());
}

// Generically (K free) p0 (1 + cos t) + p1 (1 + K cos t) + 2 p2 hides the direction
// (-K, 1, (K - 1)/2): p2 is not identifiable. At K = 1 the direction is (-1, 1, 0) and p2 is,
// at the same rank 2. Found by fuzzing: the generic verdict stands, and the checks say that
// the model's values are a special point, and check the rest off it.
TEST_CASE("checks: constants at a special point of the identifiable set, the rank unchanged",
          "[numeric][checks]") {
  for (const char* k : {"1", "3"}) {
    INFO("K = " << k);
    const symbolic::Model m = symbolic::load_model_text(
        std::string("name: special\nangles:\n  t: {}\nconstants:\n  K: ") + k +
            "\nparameters:\n  p: [p0, p1, p2, p3]\nmeasurements:\n"
            "  y0: 'p0 + p0*cos(t) + p1*(1 + K*cos(t)) + p2 + p2'\n  y1: '0'\n",
        "special.yaml");
    const symbolic::Analysis a = symbolic::analyze(m);
    REQUIRE(a.identifiability.rank == 2);
    CHECK_FALSE(a.identifiability.identifiable[2]);
    const auto c = numeric::check_analysis(a, m.constant_values());
    for (const auto& x : c.checks) INFO(x.name << ": " << harmonid::reports::check_detail(x));
    CHECK(c.all_passed());
    const numeric::Check* s = find_check(c, "constants at a special point");
    if (std::string(k) == "1") {
      REQUIRE(s != nullptr);
      CHECK(s->kind == numeric::CheckKind::special_point);
      CHECK(s->figures.more == std::vector<std::string>{"p2"});
      CHECK(s->figures.fewer.empty());
      CHECK_THAT(harmonid::reports::check_detail(*s), Catch::Contains("identifiable as well: p2"));
      CHECK(c.constants.at("K") > 1.005);  // the other checks ran off the special point
    } else {
      CHECK(s == nullptr);
      CHECK(c.constants.at("K") == 3);
    }
  }
}

// p1 (1 + K cos A) and p0 (cos^3 A + 1): on the condition cos A + 1 = 0 the symbolic rank is
// 1 (p1 (1 - K) remains for a generic K); the model's K = 1 is a special point where it is 0.
// Found by fuzzing: the check confirms the generic rank off that point and says so.
TEST_CASE("checks: constants at a special point of a condition's rank", "[numeric][checks]") {
  const symbolic::Model m = symbolic::load_model_text(
      "name: special\nangles:\n  t: {}\n  u: {}\n  A: {fixed: true}\nconstants:\n  K: 1\n"
      "parameters:\n  p: [p0, p1]\nmeasurements:\n  y0: 'p1*(1 + K*cos(A))'\n  y1: 'p0*cos(A)^3 + p0'\n",
      "special.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_analysis(a, m.constant_values());
  for (const auto& x : c.checks) INFO(x.name << ": " << harmonid::reports::check_detail(x));
  CHECK(c.all_passed());
  const numeric::Check* k = find_check(c, "condition cos(A) + 1");
  REQUIRE(k != nullptr);
  CHECK(k->kind == numeric::CheckKind::condition_moved);
  CHECK(k->figures.rank_at_model == 0u);
  CHECK(k->figures.rank == k->figures.symbolic);
  CHECK_THAT(harmonid::reports::check_detail(*k), Catch::Contains("a special point of them, rank 0"));
}

TEST_CASE("checks: a condition with no real point at the fixed angle's random value is placed at another",
          "[numeric][checks]") {
  // p1 (1 + K + K^2 cos A): the condition K^2 cos A + K + 1 = 0 has a real K only where
  // cos A <= 1/4, and no real A at K = 1. The check's random A (seed 3) has cos A > 1/4.
  const symbolic::Model m = symbolic::load_model_text(
      "name: unplaced\nangles:\n  t: {}\n  u: {}\n  A: {fixed: true}\nconstants:\n  K: 1\n"
      "parameters:\n  p: [p0, p1]\nmeasurements:\n  y0: '0 + p1 + p1*K*(1 + K*cos(A))'\n",
      "unplaced.yaml");
  for (unsigned seed = 1; seed <= 12; ++seed) {
    INFO("seed " << seed);
    symbolic::AnalysisOptions o;
    o.seed = seed;
    const symbolic::Analysis a = symbolic::analyze(m, o);
    const auto c = numeric::check_analysis(a, m.constant_values(), seed);
    for (const auto& x : c.checks) INFO(x.name << ": " << harmonid::reports::check_detail(x));
    CHECK(c.all_passed());
    const numeric::Check* k = find_check(c, "condition -K^2*cos(A) - K - 1");
    REQUIRE(k != nullptr);
    CHECK(k->kind != numeric::CheckKind::condition_unplaced);
  }
}

TEST_CASE("checks: constants at a special point of a witness grid alone", "[numeric][checks]") {
  // p0 (1 + cos^3 t) + p1 (2 + K cos t): rank 2 for every K, and the witness t = 0, 180 deg
  // has rank 2 for K != 2; at K = 2 both regressors vanish at 180 deg.
  const symbolic::Model m = symbolic::load_model_text(
      "name: witness\nangles:\n  t: {}\nconstants:\n  K: 2\n"
      "parameters:\n  p: [p0, p1]\nmeasurements:\n  y0: 'p0 + p0*cos(t)^3 + p1*(1 + K*cos(t)) + p1'\n",
      "witness.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  REQUIRE(a.grid.joint);
  REQUIRE(a.grid.joint_witness == std::vector<std::vector<double>>{{0, 180}});
  const auto c = numeric::check_analysis(a, m.constant_values());
  for (const auto& x : c.checks) INFO(x.name << ": " << harmonid::reports::check_detail(x));
  CHECK(c.all_passed());
  const numeric::Check* k = find_check(c, "grid witness");
  REQUIRE(k != nullptr);
  CHECK(k->figures.rank_at_model == 1u);
  CHECK(k->figures.rank == 2u);
  CHECK_THAT(harmonid::reports::check_detail(*k), Catch::Contains("a special point of this grid, rank 1"));
}

}  // namespace HARMONID_TEST_UNIT
