#include "numeric/aliasing.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "fixtures/models.h"
#include "numeric/verify.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

const symbolic::Analysis& seed_generic() {
  static const symbolic::Analysis a = symbolic::analyze(seed_model());
  return a;
}

using harmonid::testing::seed_at_90;

std::size_t param(const std::string& name) { return *seed_model().find_parameter(name); }

const numeric::EqualSpacingRule& rule(const std::vector<numeric::EqualSpacingRule>& rules, std::size_t angle,
                                      std::size_t n, bool offset) {
  for (const auto& r : rules)
    if (r.angle == angle && r.count == n && (r.offset_deg > 0) == offset) return r;
  FAIL("no rule for angle " << angle << ", n = " << n);
  return rules.front();
}

}  // namespace

TEST_CASE("equal spacing rules of the seed at A = 90", "[numeric][aliasing][seed]") {
  const auto& a = seed_generic();
  const numeric::Evaluator ev(a.problem, seed_model().constant_values(), {{"A", 90}});
  const auto rules = numeric::equal_spacing_rules(a, ev, {0.01});
  // alpha1 carries harmonics 0, 1: 3 values (its proved minimum) only; alpha2 up to sin 2t:
  // 3, 4, 5 values; each from 0 and from half a step.
  CHECK(rules.size() == 2 + 6);
  for (const auto& r : rules) {
    CHECK(r.aliasing.values_deg.size() == r.count);
    REQUIRE(r.aliasing.step_deg);
    CHECK(*r.aliasing.step_deg == Approx(360.0 / static_cast<double>(r.count)));
  }
  CHECK(rule(rules, 0, 3, false).full_rank);
  CHECK(rule(rules, 0, 3, true).full_rank);
  // 3 values from 0: sin 2t = -sin t, wZ and wYZ merge (wZ - 2 wYZ hidden).
  const auto& r3 = rule(rules, 1, 3, false);
  CHECK_FALSE(r3.full_rank);
  bool merged = false;
  for (const auto& hr : r3.aliasing.relations) {
    if (hr.harmonic != -2) continue;
    REQUIRE(hr.equals.size() == 1);
    CHECK(hr.equals[0].first == -1);
    CHECK(hr.equals[0].second == Approx(-1));
    for (const auto& d : hr.hidden)
      if (d.terms.size() == 2 && d.terms[0].first == param("wZ") && d.terms[1].first == param("wYZ")) {
        CHECK(d.terms[1].second == Approx(-2));
        merged = true;
      }
  }
  CHECK(merged);
  // 4 values from 0: sin 2t vanishes, wYZ is lost; from 45 deg cos 2t vanishes instead,
  // which the model does not use.
  const auto& r4 = rule(rules, 1, 4, false);
  CHECK_FALSE(r4.full_rank);
  bool lost = false;
  for (const auto& hr : r4.aliasing.relations)
    if (hr.harmonic == -2 && hr.equals.empty())
      for (const auto& d : hr.hidden) lost = lost || (d.terms.size() == 1 && d.terms[0].first == param("wYZ"));
  CHECK(lost);
  const auto& r4o = rule(rules, 1, 4, true);
  CHECK(r4o.aliasing.values_deg.front() == Approx(45));
  CHECK(r4o.full_rank);
  CHECK(rule(rules, 1, 5, false).full_rank);
  CHECK(rule(rules, 1, 5, true).full_rank);
}

TEST_CASE("each equal spacing rule agrees with the rank of a whole grid", "[numeric][aliasing][seed]") {
  // The rules come from one angle alone; a grid with that angle's values and enough values
  // of the other has the same rank, as verify finds it.
  const auto& a = seed_at_90();
  const numeric::Evaluator ev(a.problem, seed_model().constant_values());
  const auto rules = numeric::equal_spacing_rules(a, ev, {0.01});
  REQUIRE_FALSE(rules.empty());
  for (const auto& r : rules) {
    numeric::Program p;
    p.angles = {"alpha1", "alpha2"};
    const std::vector<double> other = {10, 100, 200, 250, 330, 355, 17};
    for (double v : r.aliasing.values_deg)
      for (double w : other) {
        numeric::ProgramRow row;
        row.angles_deg = r.angle == 0 ? std::vector<double>{v, w} : std::vector<double>{w, v};
        p.rows.push_back(row);
      }
    p.fixed_deg["A"] = 90;
    const auto v = numeric::verify_program(a, p, seed_model().constant_values());
    INFO("angle " << r.angle << ", " << r.count << " values from " << r.offset_deg);
    CHECK(v.rank == r.aliasing.rank);
    CHECK((v.rank == v.continuum_rank) == r.full_rank);
  }
}

}  // namespace HARMONID_TEST_UNIT
