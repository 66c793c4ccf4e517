#include "reports/claims.h"

#include <catch2/catch.hpp>

#include <string>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/latex.h"
#include "symbolic/model_file.h"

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

TEST_CASE("equally spaced values: the counts that work and those that do not when a larger count fails",
          "[reports][claims][text]") {
  // 3 values from 0 deg separate 1, cos t and sin 2t; 4 from 0 deg do not (sin 2t vanishes
  // at all of them); 5 or more always do. From half a step 3 or more work.
  const symbolic::Model m = symbolic::load_model_text(
      "name: c01\n"
      "angles:\n"
      "  t: {}\n"
      "parameters:\n"
      "  p: [x0, x1, x2]\n"
      "measurements:\n"
      "  I: x0 + x1*cos(t) + x2*sin(2*t)\n"
      "claims:\n"
      "  - {kind: values, angle: t, count: 3, sense: minimal, where: x}\n",
      "c01.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::ClaimChecks c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 1);
  const std::string t = reports::claims_text(m, c);
  CHECK_THAT(t, Catch::Contains("equally spaced values from 0 deg: 3 and 5 or more work, 4 do not; "
                                "equally spaced values from half a step: 3 or more work"));
  CHECK(t.find("need 5") == std::string::npos);
  const nlohmann::json j = reports::claims_json(m, c);
  CHECK_THAT(j[0]["text"].get<std::string>(), Catch::Contains("3 and 5 or more work, 4 do not"));
  const std::string en = reports::claims_latex(m, c, reports::Lang::En);
  CHECK_THAT(en, Catch::Contains("equally spaced values from $0^\\circ$: 3 and 5 or more work, 4 do not"));
  const std::string ru = reports::claims_latex(m, c, reports::Lang::Ru);
  CHECK_THAT(ru, Catch::Contains("равноотстоящие значения от $0^\\circ$: подходят 3 и 5 и более, не подходят 4"));
  CHECK_THAT(ru, Catch::Contains("равноотстоящие значения от половины шага: подходят 3 и более"));
}

TEST_CASE("an undecided claim: its verdict and what is known in text JSON and the report", "[reports][claims]") {
  // A minimal claim of 3 values of alpha1 whose minimum the analysis does not prove: the
  // fewest found are 3, the proved bound 2.
  const symbolic::Model& m = testing::seed_model();
  numeric::ClaimChecks checks;
  numeric::ClaimCheck k = seed_checks().checks[9];
  k.verdict = numeric::ClaimVerdict::undecided;
  k.reason = numeric::ClaimReason::values_minimum_unproved;
  k.lower_bound = 2;
  k.certified = false;
  checks.checks.push_back(k);
  const std::string t = reports::claims_text(m, checks);
  CHECK_THAT(t, Catch::Contains("1 claims: 0 confirmed, 0 refined, 0 not confirmed, 1 undecided."));
  CHECK_THAT(t, Catch::Contains("[undecided]"));
  CHECK_THAT(t, Catch::Contains("fewer than 2 never do (proved); whether fewer than 3 suffice is not proved"));
  const nlohmann::json j = reports::claims_json(m, checks);
  CHECK(j[0]["verdict"] == "undecided");
  CHECK(j[0]["reason"] == "values_minimum_unproved");
  const std::string en = reports::claims_latex(m, checks, reports::Lang::En);
  CHECK_THAT(en, Catch::Contains("& undecided &"));
  CHECK_THAT(en, Catch::Contains("1 undecided."));
  const std::string ru = reports::claims_latex(m, checks, reports::Lang::Ru);
  CHECK_THAT(ru, Catch::Contains("& не установлено &"));
  CHECK_THAT(ru, Catch::Contains("не установлено: 1."));
  CHECK_THAT(ru, Catch::Contains("достаточно ли меньше 3, не доказано"));
  // Without undecided claims the summary keeps its three counts.
  CHECK(reports::claims_text(m, seed_checks()).find("undecided.") == std::string::npos);
}

}  // namespace HARMONID_TEST_UNIT
