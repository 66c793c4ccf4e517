#include "reports/json.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "numeric/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

TEST_CASE("analyze JSON carries the interface's keys and the seed's values", "[reports][json]") {
  symbolic::AnalysisOptions o;
  o.fix["A"] = 90;
  const symbolic::Analysis a = symbolic::analyze(testing::seed_model(), o);
  const auto checks = numeric::check_analysis(a, testing::seed_model().constant_values());
  const reports::Json j = reports::analysis_json(a, &checks);
  CHECK(j["model"] == "dtg-horizontal-stand");
  CHECK(j["fixed"]["A"] == 90);
  CHECK(j["rank"] == 8);
  CHECK(j["interest_identifiable"] == true);
  CHECK(j["degenerate_when"] == reports::Json::parse(R"(["U_L", "U_N"])"));
  CHECK(j["null_space"] == reports::Json::parse(R"([{"er3": "1"}, {"gP": "1"}])"));
  CHECK(j["identifiable_combinations"].empty());
  CHECK(j["invariance"].empty());
  CHECK(j["min_distinct_values"] == reports::Json::parse(R"({"alpha1": 3, "alpha2": 3})"));
  const auto& w0 = j["parameters"][0];
  CHECK(w0["name"] == "w0");
  CHECK(w0["group"] == "w");
  CHECK(w0["interest"] == true);
  CHECK(w0["modulated_by"].empty());
  CHECK(w0["harmonics"][0]["term"] == "1");
  CHECK(w0["harmonics"][0]["coefficient"] == "1");
  CHECK(w0["identifiable"] == true);
  CHECK(w0["block"] == 0);
  CHECK(j["parameters"][1]["modulated_by"] == reports::Json::parse(R"(["alpha1", "alpha2"])"));
  CHECK(j["parameters"][6]["block"].is_null());  // er3
  CHECK(j["blocks"][0]["angle"] == "alpha1");
  CHECK(j["blocks"][0]["harmonics"] == reports::Json::parse(R"(["1"])"));
  CHECK(j["blocks"][0]["parameters"] == reports::Json::parse(R"(["w0", "wY", "er1"])"));
  CHECK(j["numeric_checks"]["all_passed"] == true);
}

TEST_CASE("analyze JSON at generic azimuth", "[reports][json]") {
  const symbolic::Analysis a = symbolic::analyze(testing::seed_model());
  const reports::Json j = reports::analysis_json(a, nullptr);
  CHECK(j["fixed"].empty());
  CHECK(j["rank"] == 8);
  CHECK(j["interest_identifiable"] == false);
  reports::Json inv = j["invariance"];
  REQUIRE(inv.size() == 1);
  // Both halves of the invariance at each value: er3 and gP drop out, and the known term is
  // stationary in A (its slope -U_N cos(A) sin(alpha2) vanishes), its curvature U_N sin(alpha2).
  const reports::Json effects = inv[0]["effects"];
  inv[0].erase("effects");
  CHECK(inv == reports::Json::parse(R"([{"angle": "A", "values": [90, 270], "generic": false, "none_proved": false}])"));
  REQUIRE(effects.size() == 2);
  CHECK(effects[0]["degrees"] == 90);
  CHECK(effects[0]["vanishing"] == reports::Json::parse(R"(["er3", "gP"])"));
  CHECK(effects[0]["first_order_free"] == true);
  CHECK(effects[0]["channels"][0]["known_slope"] == "-U_N*cos(A)*sin(alpha2)");
  CHECK(effects[0]["channels"][0]["known_slope_at"] == "0");
  CHECK(effects[0]["channels"][0]["known_curvature_at"] == "U_N*sin(alpha2)");
  CHECK(effects[0]["channels"][0]["regressor_slopes_at"] ==
        reports::Json::parse(R"j({"er3": "U_N*cos(alpha2)", "gP": "U_N", "PsiX": "-U_N*sin(alpha1)", "PsiZ": "U_N*cos(alpha1)"})j"));
  CHECK(effects[1]["channels"][0]["known_curvature_at"] == "-U_N*sin(alpha2)");
  const auto& combos = j["identifiable_combinations"];
  REQUIRE(combos.size() == 2);
  CHECK(combos[0] == reports::Json::parse(R"j({"w0": "1", "gP": "-U_N*cos(A)"})j"));
  CHECK(combos[1] == reports::Json::parse(R"j({"wY": "1", "er3": "U_N*cos(A)"})j"));
  // Deterministic: the same analysis twice gives the same bytes.
  CHECK(reports::analysis_json(symbolic::analyze(testing::seed_model()), nullptr).dump() == j.dump());
}

}  // namespace HARMONID_TEST_UNIT
