// The notes of the analysis are data (symbolic/note.h): each kind is said in English and in
// Russian from its figures, in the text output, the JSON (sentences and details) and the
// LaTeX report alike.
#include "reports/notes.h"

#include <catch2/catch.hpp>

#include <set>

#include "reports/json.h"
#include "reports/latex.h"
#include "reports/text.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/printing.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using Kind = symbolic::Note::Kind;

namespace {

// x1, x2 have the minor U_N^2 + U_L^2, which never changes sign (no condition by itself);
// sqrt(K) is a quantity in which a constant hides (the rank may be overestimated).
const char* kCaveats = R"(name: caveats
angles:
  a: {}
constants:
  U_N: {value: 1}
  U_L: {value: 2}
  K: {value: 3}
parameters:
  p: [x1, x2, x3]
measurements:
  y: 'x1*(U_N*cos(a) + U_L*sin(a)) + x2*(U_N*sin(a) - U_L*cos(a)) + x3*sqrt(K)*cos(2*a)'
)";

// sqrt(3) in a regressor that vanishes with cos(A): polynomial arithmetic over the rationals
// cannot decide that condition (tests/robustness/honesty.test.cpp has the numeric side).
const char* kUndecided = R"(name: undecided
angles:
  t: {}
  A: {fixed: true}
parameters:
  p: [p0, p1]
measurements:
  y: 'p0*(sin(A) - sqrt(2)/3)*sin(t) + p1*cos(t)'
)";  // sin(A) = sqrt(2)/3: tan(A/2) = (3 sqrt(2) -+ sqrt(14))/2, of degree 4: not decided

std::set<std::string> kinds_of(const std::vector<symbolic::Note>& notes) {
  std::set<std::string> k;
  for (const auto& n : notes) k.insert(symbolic::note_kind_name(n.kind));
  return k;
}

}  // namespace

TEST_CASE("every kind of note has a sentence in both languages, with its figures",
          "[reports][notes]") {
  const symbolic::Model m = symbolic::load_model_text(kCaveats, "caveats.yaml");
  const GiNaC::ex un = m.constants[0].symbol, ul = m.constants[1].symbol;
  std::vector<symbolic::Note> all;
  for (Kind k : {Kind::JointUndecided, Kind::ConditionUndecided, Kind::NoRealSolutions, Kind::RankAtValues,
                 Kind::OpaqueQuantity, Kind::InterestUndecided}) {
    symbolic::Note n;
    n.kind = k;
    n.factors = {un + ul};
    if (k == Kind::JointUndecided) n.factors.push_back(un - 2 * ul);
    n.rank = 7;
    n.parameter = 1;
    n.quantity = "sqrt(K)";
    all.push_back(n);
  }
  std::set<std::string> en_seen, ru_seen;
  for (const auto& n : all) {
    const std::string en = reports::note_text(reports::Lang::En, n, m);
    const std::string ru = reports::note_text(reports::Lang::Ru, n, m);
    INFO(symbolic::note_kind_name(n.kind) << ": " << en << " / " << ru);
    CHECK(en != ru);
    CHECK(en.find('{') == std::string::npos);
    CHECK(ru.find('{') == std::string::npos);
    // No English word is left in the Russian sentence, and its figures are in both.
    for (const char* w : {" the ", " whether ", " rank ", "not "}) CHECK(ru.find(w) == std::string::npos);
    if (n.kind == Kind::OpaqueQuantity) {
      CHECK_THAT(en, Catch::Contains("sqrt(K)"));
      CHECK_THAT(ru, Catch::Contains("sqrt(K)"));
    } else {
      CHECK_THAT(en, Catch::Contains("U_N + U_L"));
      CHECK_THAT(ru, Catch::Contains("U_N + U_L"));
    }
    if (n.kind == Kind::JointUndecided) CHECK_THAT(ru, Catch::Contains("U_N - 2*U_L"));
    if (n.kind == Kind::RankAtValues) {
      CHECK_THAT(en, Catch::Contains("rank 7 of the block of x2"));
      CHECK_THAT(ru, Catch::Contains("ранг 7") && Catch::Contains("x2"));
    }
    en_seen.insert(en);
    ru_seen.insert(ru);
    // The LaTeX form typesets the factors as mathematics.
    const std::string tex = reports::note_tex(
        reports::Lang::Ru, n, [](const GiNaC::ex& e) { return "F(" + symbolic::to_model_syntax(e) + ")"; },
        [](std::size_t q) { return "P" + std::to_string(q); }, [](const std::string& q) { return "Q:" + q; });
    if (n.kind == Kind::OpaqueQuantity) {
      CHECK_THAT(tex, Catch::Contains("Q:sqrt(K)"));
    } else {
      CHECK_THAT(tex, Catch::Contains("$F(U_N + U_L)$"));
    }
    if (n.kind == Kind::RankAtValues) CHECK_THAT(tex, Catch::Contains("$P1$"));
  }
  // Six kinds, six different sentences in each language.
  CHECK(en_seen.size() == all.size());
  CHECK(ru_seen.size() == all.size());
}

TEST_CASE("the analysis's notes reach the text, the JSON and the Russian report as data",
          "[reports][notes]") {
  const symbolic::Model m = symbolic::load_model_text(kCaveats, "caveats.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto& id = a.identifiability;
  CHECK_FALSE(id.exact);
  CHECK(kinds_of(id.notes) == std::set<std::string>{"no_real_solutions", "opaque_quantity"});
  // The factor that never changes sign is reported once, however many blocks have it.
  std::size_t nr = 0;
  for (const auto& n : id.notes) nr += n.kind == Kind::NoRealSolutions;
  CHECK(nr == 1);

  const reports::Json j = reports::analysis_json(a, nullptr);
  REQUIRE(j["condition_notes"].size() == id.notes.size());
  REQUIRE(j["condition_note_details"].size() == id.notes.size());
  for (std::size_t i = 0; i < id.notes.size(); ++i) {
    const auto& d = j["condition_note_details"][i];
    CHECK(d["kind"] == symbolic::note_kind_name(id.notes[i].kind));
    CHECK(j["condition_notes"][i] == reports::note_text(reports::Lang::En, id.notes[i], m));
    if (id.notes[i].kind == Kind::NoRealSolutions) {
      CHECK(d["factors"] == reports::Json({"U_N^2 + U_L^2"}));
    } else {
      CHECK(d["quantity"] == "sqrt(K)");
      CHECK(d["factors"].empty());
    }
  }
  const std::string text = reports::analysis_text(a, nullptr);
  CHECK_THAT(text, Catch::Contains("note: U_N^2 + U_L^2 = 0 has no real solutions"));
  CHECK_THAT(text, Catch::Contains("note: sqrt(K) is treated as a quantity independent of the constants"));

  reports::LatexOptions ru;
  ru.lang = reports::Lang::Ru;
  const std::string tex = reports::analysis_latex(a, nullptr, ru);
  CHECK_THAT(tex, Catch::Contains("не имеет вещественных решений"));
  CHECK_THAT(tex, Catch::Contains("\\texttt{sqrt(K)} рассматривается как не зависящая от констант"));
  CHECK_THAT(tex, !Catch::Contains("has no real solutions"));
  CHECK_THAT(tex, !Catch::Contains("is treated as a quantity"));
  const std::string en = reports::analysis_latex(a, nullptr);
  CHECK_THAT(en, Catch::Contains("has no real solutions of codimension one"));
}

TEST_CASE("an undecided condition is a note of its kind with its factor", "[reports][notes]") {
  const symbolic::Model m = symbolic::load_model_text(kUndecided, "undecided.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  CHECK_FALSE(a.identifiability.exact);
  CHECK(kinds_of(a.identifiability.notes) == std::set<std::string>{"condition_undecided"});
  const reports::Json j = reports::analysis_json(a, nullptr);
  bool sin_a = false;
  for (const auto& d : j["condition_note_details"]) {
    CHECK(d["kind"] == "condition_undecided");
    REQUIRE(d["factors"].size() == 1);
    sin_a = sin_a || d["factors"][0] == "sqrt(2) - 3*sin(A)";
  }
  CHECK(sin_a);
  reports::LatexOptions ru;
  ru.lang = reports::Lang::Ru;
  CHECK_THAT(reports::analysis_latex(a, nullptr, ru), Catch::Contains("не установлено, понижает ли ранг условие"));
}

}  // namespace HARMONID_TEST_UNIT
