#include "reports/claims.h"

#include <catch2/catch.hpp>

#include <string>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/latex.h"

namespace HARMONID_TEST_UNIT {

namespace {

using namespace harmonid;

const symbolic::Analysis& seed() {
  static const symbolic::Analysis a = symbolic::analyze(testing::seed_model());
  return a;
}

const numeric::ClaimChecks& seed_checks() {
  static const numeric::ClaimChecks c = numeric::check_claims(seed(), testing::seed_model().constant_values(), 1);
  return c;
}

}  // namespace

TEST_CASE("claims as JSON: verdicts, reasons and figures as numbers", "[reports][claims][json]") {
  const nlohmann::json j = reports::claims_json(testing::seed_model(), seed_checks());
  REQUIRE(j.is_array());
  REQUIRE(j.size() == 15);
  CHECK(j[0]["kind"] == "modulation");
  CHECK(j[0]["verdict"] == "confirmed");
  CHECK(j[6]["name"] == "X2");
  const auto& six = j[10];
  CHECK(six["kind"] == "values");
  CHECK(six["angle"] == "alpha2");
  CHECK(six["counts"] == nlohmann::json::array({6}));
  CHECK(six["verdict"] == "refined");
  CHECK(six["reason"] == "values_fewer_suffice");
  CHECK(six["figures"]["minimum"].is_number_integer());
  CHECK(six["figures"]["minimum"] == 3);
  CHECK(six["figures"]["any_distinct"] == 5);
  CHECK(six["figures"]["fixed"]["A"].is_number());
  CHECK(six["figures"]["witness"][0].is_number_float());
  CHECK(six["at"]["A"] == 90);
  const auto& p12 = j[13];
  CHECK(p12["positions"] == 12);
  CHECK(p12["figures"]["minimal_positions"] == 9);
  CHECK(p12["figures"]["grids"][0]["equally_spaced"][0]["rank"].is_number_integer());
  CHECK_THAT(p12["text"].get<std::string>(), Catch::Contains("not from 0 deg"));
  CHECK(j[14]["verdict"] == "refined");
}

TEST_CASE("claims as text: one line per claim with its verdict, and its reason", "[reports][claims][text]") {
  const std::string t = reports::claims_text(testing::seed_model(), seed_checks());
  CHECK_THAT(t, Catch::Contains("Claims of the source: 15 claims: 12 confirmed, 3 refined, 0 not confirmed."));
  CHECK_THAT(t, Catch::Contains("[confirmed] text after eq. (3): w0 is not modulated by any angle"));
  CHECK_THAT(t, Catch::Contains("[refined] conclusions: 6 values of alpha2 suffice (at A = 90 deg)"));
  CHECK_THAT(t, Catch::Contains("3 well-chosen values suffice, and fewer never do (proved)"));
  CHECK_THAT(t, Catch::Contains("no 3 equally spaced values work; equally spaced values need 5, or 4 starting at 45 deg"));
  CHECK_THAT(t, Catch::Contains("any 5 distinct values separate every harmonic up to order 2, so 6 leave room to spare"));
  CHECK_THAT(t, Catch::Contains("X2 = [w0, wY, er1, er3, gP] is a block"));
  CHECK_THAT(t, Catch::Contains("the regressors of er3, gP vanish there"));
  CHECK(reports::claims_text(testing::seed_model(), numeric::ClaimChecks{}).empty());
}

TEST_CASE("claims in the report: the section in English and Russian", "[reports][claims][latex]") {
  for (const auto lang : {reports::Lang::En, reports::Lang::Ru}) {
    reports::LatexOptions o;
    o.lang = lang;
    o.claims = &seed_checks();
    const std::string tex = reports::analysis_latex(seed(), nullptr, o);
    if (lang == reports::Lang::En) {
      CHECK_THAT(tex, Catch::Contains("\\section{Correspondence with the source}"));
      CHECK_THAT(tex, Catch::Contains("three well-chosen values suffice"));
      CHECK_THAT(tex, Catch::Contains("& refined &"));
    } else {
      CHECK_THAT(tex, Catch::Contains("\\section{Соответствие источнику}"));
      CHECK_THAT(tex, Catch::Contains("достаточно шести значений угла"));
      CHECK_THAT(tex, Catch::Contains("достаточно трёх удачно выбранных значений"));
      CHECK_THAT(tex, Catch::Contains("& уточнено &"));
      CHECK_THAT(tex, Catch::Contains("модулируется только углом"));
    }
    // Without claims the report has no such section.
    reports::LatexOptions none;
    none.lang = lang;
    CHECK(reports::analysis_latex(seed(), nullptr, none).find("\\section{" + std::string(lang == reports::Lang::En ? "Correspondence" : "Соответствие")) ==
          std::string::npos);
  }
}

}  // namespace HARMONID_TEST_UNIT
