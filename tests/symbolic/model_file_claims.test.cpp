// The `claims:` list of a model file (symbolic/model_file.cpp, symbolic/claim.h): its syntax,
// and every malformed claim an error naming the file, the key path and the line.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "fixtures/models.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

namespace {

using harmonid::InputError;
using harmonid::symbolic::Claim;
using harmonid::symbolic::load_model_text;
using harmonid::symbolic::Model;

// A small valid model; claims are appended from line 13 on.
const std::string kBase =
    "name: m\n"                                  // 1
    "angles:\n"                                  // 2
    "  t: {}\n"                                  // 3
    "  s: {}\n"                                  // 4
    "  B: {fixed: true}\n"                       // 5
    "constants:\n"                               // 6
    "  K: {value: 2}\n"                          // 7
    "parameters:\n"                              // 8
    "  g: [a, b]\n"                              // 9
    "  h: [c]\n"                                 // 10
    "measurements:\n"                            // 11
    "  y: a + K*b*sin(t) + c*cos(s - B)\n";      // 12

Model with_claims(const std::string& claims) { return load_model_text(kBase + "claims:\n" + claims, "ok.yaml"); }

void expect_error(const std::string& claims, const std::string& key_path, const std::string& fragment, int line) {
  try {
    load_model_text(kBase + "claims:\n" + claims, "bad.yaml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO("message: " << what);
    CHECK(what.rfind("bad.yaml:", 0) == 0);
    CHECK(e.place().key_path == key_path);
    CHECK_THAT(what, Catch::Contains(fragment));
    CHECK(what.find('\n') == std::string::npos);
    if (line >= 0) CHECK(e.place().line == line);
    return;
  }
  FAIL("loaded without an InputError:\n" << claims);
}

}  // namespace

TEST_CASE("claims: every kind, with its terms", "[symbolic][model_file][claims]") {
  const Model m = with_claims(
      "  - {kind: modulation, parameters: [g], by: [t], where: eq. (1)}\n"
      "  - {kind: modulation, parameters: [c], by: [], where: {en: p. 2, ru: с. 2}}\n"
      "  - {kind: block, name: X1, parameters: [a, c], where: eq. (3)}\n"
      "  - {kind: invariance, angle: B, value: 90, to: [B, c], where: p. 3}\n"
      "  - {kind: values, angle: s, count: 3, at: {B: 0}, where: p. 4, note: full use}\n"
      "  - {kind: values, angle: t, counts: [2, 3], sense: minimal, at: {B: 0}, where: p. 4}\n"
      "  - {kind: program, positions: 9, at: {B: 90}, where: p. 5}\n");
  REQUIRE(m.claims.size() == 7);
  const auto& c = m.claims;
  CHECK(c[0].kind == Claim::Kind::modulation);
  CHECK(c[0].parameters == std::vector<std::size_t>{0, 1});  // the group g: a, b
  CHECK(c[0].angles == std::vector<std::size_t>{0});
  CHECK(c[0].where == "eq. (1)");
  CHECK(c[0].where_ru == "eq. (1)");
  CHECK(c[0].line == 14);
  CHECK(c[1].angles.empty());
  CHECK(c[1].where_ru == "с. 2");
  CHECK(c[2].kind == Claim::Kind::block);
  CHECK(c[2].name == "X1");
  CHECK(c[2].parameters == std::vector<std::size_t>{0, 2});
  CHECK(c[3].kind == Claim::Kind::invariance);
  CHECK(c[3].angle == 2);
  CHECK(c[3].value_deg == 90);
  CHECK(c[3].invariant_angles == std::vector<std::size_t>{2});
  CHECK(c[3].invariant_parameters == std::vector<std::size_t>{2});
  CHECK(c[4].kind == Claim::Kind::values);
  CHECK(c[4].counts == std::vector<int>{3});
  CHECK(c[4].sense == Claim::Sense::sufficient);
  CHECK(c[4].at.at("B") == 0);
  CHECK(c[4].note == "full use");
  CHECK(c[5].counts == std::vector<int>{2, 3});
  CHECK(c[5].sense == Claim::Sense::minimal);
  CHECK(c[6].kind == Claim::Kind::program);
  CHECK(c[6].positions == 9);
  CHECK(load_model_text(kBase, "none.yaml").claims.empty());
}

TEST_CASE("claims: the seed paper's statements load", "[symbolic][model_file][claims][seed]") {
  const Model& m = harmonid::testing::seed_model();
  REQUIRE(m.claims.size() == 15);
  CHECK(m.claims[6].name == "X2");
  CHECK(m.claims[10].counts == std::vector<int>{6});
  CHECK(m.claims[11].counts == std::vector<int>{3, 4, 5});
  CHECK(m.claims[14].positions == 9);
  for (const auto& c : m.claims) CHECK(!c.where.empty());
}

TEST_CASE("claims: bad input names the file, the key path and the line", "[symbolic][model_file][claims]") {
  expect_error("", "claims", "a list of the source's statements", -1);
  expect_error("  - 3\n", "claims[0]", "a claim is a mapping", 14);
  expect_error("  - {where: x}\n", "claims[0]", "missing required key 'claims[0].kind'", 14);
  expect_error("  - {kind: theorem, where: x}\n", "claims[0].kind", "unknown kind 'theorem'", 14);
  expect_error("  - {kind: block, parameters: [a]}\n", "claims[0]", "missing required key 'claims[0].where'", 14);
  expect_error("  - {kind: block, parameters: [a], where: x, angle: t}\n", "claims[0].angle", "unknown key 'angle'", 14);
  expect_error("  - {kind: block, parameters: [a]}\n  - {kind: block, parameters: [z], where: x}\n",
               "claims[0]", "missing required key", 14);
  expect_error("  - {kind: block, parameters: [z], where: x}\n", "claims[0].parameters[0]",
               "'z' is neither a parameter nor a parameter group", 14);
  expect_error("  - {kind: block, parameters: [g, a], where: x}\n", "claims[0].parameters[1]", "'a' is listed twice", 14);
  expect_error("  - {kind: block, name: 'X 2', parameters: [a], where: x}\n", "claims[0].name", "not a valid name", 14);
  expect_error("  - {kind: modulation, parameters: [a], where: x}\n", "claims[0]", "missing required key 'claims[0].by'", 14);
  expect_error("  - {kind: modulation, parameters: [a], by: [t, q], where: x}\n", "claims[0].by[1]",
               "'q' is not an angle of this model", 14);
  expect_error("  - {kind: modulation, parameters: [a], by: t, where: x}\n", "claims[0].by", "a list of angles", 14);
  expect_error("  - {kind: invariance, angle: t, value: 90, to: [c], where: x}\n", "claims[0].angle",
               "'t' is a program angle", 14);
  expect_error("  - {kind: invariance, angle: B, value: ninety, to: [c], where: x}\n", "claims[0].value",
               "expected a number", 14);
  expect_error("  - {kind: invariance, angle: B, value: 90, to: [t], where: x}\n", "claims[0].to[0]",
               "'t' is neither a parameter nor the angle 'B'", 14);
  expect_error("  - {kind: invariance, angle: B, value: 90, to: [c], at: {B: 90}, where: x}\n", "claims[0].at",
               "unknown key 'at'", 14);
  expect_error("  - {kind: values, angle: t, count: 3, where: x}\n", "claims[0]", "give 'B' in 'at'", 14);
  expect_error("  - {kind: values, angle: B, count: 3, at: {B: 0}, where: x}\n", "claims[0].angle",
               "'B' is a fixed angle", 14);
  expect_error("  - {kind: values, angle: t, count: 0, at: {B: 0}, where: x}\n", "claims[0].count",
               "a whole number from 1", 14);
  expect_error("  - {kind: values, angle: t, count: 2.5, at: {B: 0}, where: x}\n", "claims[0].count",
               "a whole number from 1", 14);
  expect_error("  - {kind: values, angle: t, counts: [3, 3], at: {B: 0}, where: x}\n", "claims[0].counts[1]",
               "the counts must increase", 14);
  expect_error("  - {kind: values, angle: t, count: 3, counts: [4], at: {B: 0}, where: x}\n", "claims[0].counts",
               "not both", 14);
  expect_error("  - {kind: values, angle: t, at: {B: 0}, where: x}\n", "claims[0]", "'claims[0].count'", 14);
  expect_error("  - {kind: values, angle: t, count: 3, sense: some, at: {B: 0}, where: x}\n", "claims[0].sense",
               "expected sufficient or minimal", 14);
  expect_error("  - {kind: values, angle: t, count: 3, at: {t: 0}, where: x}\n", "claims[0].at.t",
               "'t' is not a fixed angle", 14);
  expect_error("  - {kind: values, angle: t, count: 3, at: [B], where: x}\n", "claims[0].at", "maps fixed angles", 14);
  expect_error("  - {kind: program, at: {B: 0}, where: x}\n", "claims[0]", "missing required key 'claims[0].positions'", 14);
  expect_error("  - {kind: program, positions: -4, at: {B: 0}, where: x}\n", "claims[0].positions",
               "a whole number", 14);
  // The place of a claim written over several lines is its own key's line.
  expect_error("  - kind: program\n    positions: 9\n    at: {B: 0}\n    where: x\n    size: 3\n",
               "claims[0].size", "unknown key 'size'", 18);
}

}  // namespace HARMONID_TEST_UNIT
