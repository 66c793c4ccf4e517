// models/dtg-horizontal-stand-kinematic.yaml derives eq. (1) of the seed paper from the
// stand's geometry: every regressor and the known term equal those of the hand-written
// seed model exactly, and the two analyses coincide.
#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/json.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/regressors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using harmonid::testing::seed_model;
using harmonid::testing::shipped_model_path;
using GiNaC::ex;

namespace {

const Model& kinematic_model() {
  static const Model m = load_model_file(shipped_model_path("dtg-horizontal-stand-kinematic"));
  return m;
}

// Renames the symbols of `from` (angles, constants) to those of the same name in `to`.
GiNaC::exmap rename(const Model& from, const Model& to) {
  GiNaC::exmap m;
  for (const auto& a : from.angles) m[a.symbol] = to.angles[*to.find_angle(a.name)].symbol;
  for (const auto& c : from.constants) m[c.symbol] = to.constants[*to.find_constant(c.name)].symbol;
  return m;
}

harmonid::reports::Json without_name(harmonid::reports::Json j) {
  j.erase("model");
  return j;
}

}  // namespace

TEST_CASE("kinematic seed: regressors and known term equal eq. (1) exactly",
          "[models][kinematic][seed]") {
  const Model& k = kinematic_model();
  const Model& s = seed_model();
  REQUIRE(k.linearize);
  REQUIRE(k.parameters.size() == s.parameters.size());
  const Regressors rk = extract_regressors(k);
  const Regressors rs = extract_regressors(s);
  const GiNaC::exmap to_seed = rename(k, s);
  const auto& ck = rk.channels.at(0);
  const auto& cs = rs.channels.at(0);
  for (std::size_t p = 0; p < s.parameters.size(); ++p) {
    INFO(s.parameters[p].name);
    REQUIRE(k.parameters[p].name == s.parameters[p].name);
    const ex diff = ck.regressor[p].subs(to_seed) - cs.regressor[p];
    CHECK(to_trig_poly(diff, rs.angles, rs.angle_names).is_zero());
  }
  const ex known = ck.known.subs(to_seed) - cs.known;
  CHECK(to_trig_poly(known, rs.angles, rs.angle_names).is_zero());
  // The exact measurement is kept, and what was dropped is of second order: it vanishes
  // with every parameter scaled to zero faster than the scale.
  CHECK_FALSE(k.channels[0].exact.is_equal(k.channels[0].expression));
}

TEST_CASE("kinematic seed: the analyses coincide", "[models][kinematic][seed]") {
  for (const auto& fix : {std::map<std::string, double>{}, std::map<std::string, double>{{"A", 90}}}) {
    AnalysisOptions o;
    o.fix = fix;
    const Analysis ak = analyze(kinematic_model(), o);
    const Analysis as = analyze(seed_model(), o);
    CHECK(ak.identifiability.rank == as.identifiability.rank);
    CHECK(without_name(harmonid::reports::analysis_json(ak, nullptr)).dump() ==
          without_name(harmonid::reports::analysis_json(as, nullptr)).dump());
  }
}

TEST_CASE("kinematic seed: numeric checks of the linearization", "[models][kinematic][seed]") {
  const Model& k = kinematic_model();
  AnalysisOptions o;
  o.fix = {{"A", 90}};
  const Analysis a = analyze(k, o);
  const auto checks = harmonid::numeric::check_analysis(a, k.constant_values(), 1);
  CHECK(checks.all_passed());
  REQUIRE(checks.linearization);
  const auto& l = *checks.linearization;
  CHECK(l.derivatives_agree);
  CHECK(l.derivative_error < 1e-7);
  REQUIRE(l.dropped.size() == 1);
  // Drifts 0.5 deg/h and stand errors 1e-3 rad: the dropped products (drift times angle
  // error, Earth rate times two angle errors) are a few 1e-3 deg/h at most, below the
  // noise 0.01 deg/h, and far below the first-order part.
  CHECK(l.dropped[0].max_dropped > 1e-5);
  CHECK(l.dropped[0].max_dropped < 0.01);
  CHECK(l.dropped[0].max_linear > 0.1);
  CHECK(l.untypical.empty());
}

}  // namespace HARMONID_TEST_UNIT
