#include "symbolic/model_file.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

namespace {

using harmonid::InputError;
using harmonid::symbolic::Limits;
using harmonid::symbolic::load_model_file;
using harmonid::symbolic::load_model_text;
using harmonid::symbolic::Model;

const std::string kSeedPath = HARMONID_TEST_MODELS "/dtg-horizontal-stand.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string& seed_text() {
  static const std::string text = read_text(kSeedPath);
  return text;
}

// `text` with its only occurrence of `from` replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// A small valid model; the line numbers in the tests below refer to it.
const std::string kBase =
    "name: m\n"                               // 1
    "angles:\n"                               // 2
    "  t: {latex: '\\theta'}\n"               // 3
    "  B: {fixed: true}\n"                    // 4
    "constants:\n"                            // 5
    "  K: {value: 2}\n"                       // 6
    "  L: 3*K\n"                              // 7
    "parameters:\n"                           // 8
    "  g: [a, b]\n"                           // 9
    "  h: [c]\n"                              // 10
    "measurements:\n"                         // 11
    "  y: a + K*b*sin(t) + L*c*cos(t - B)\n"  // 12
    "noise:\n"                                // 13
    "  y: 0.5\n";                             // 14

const std::string kChannel = "  y: a + K*b*sin(t) + L*c*cos(t - B)\n";

std::string base_with(const std::string& from, const std::string& to) {
  return replaced(kBase, from, to);
}

std::string with_channel(const std::string& expression) {
  return base_with(kChannel, "  y: " + expression + "\n");
}

std::string with_definitions(const std::string& definitions) {
  return base_with("measurements:\n", "definitions:\n" + definitions + "measurements:\n");
}

InputError load_error(const std::string& text, const Limits& limits = {}) {
  try {
    load_model_text(text, "bad.yaml", limits);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the model loaded without an InputError:\n" << text);
  throw std::logic_error("unreachable");
}

// Requires loading `text` to fail naming the file, `key_path` and `fragment` on one line,
// and, when given (not -1), at `line` and `column`.
void expect_error(const std::string& text, const std::string& key_path, const std::string& fragment,
                  int line = -1, int column = -1, const Limits& limits = {}) {
  const InputError e = load_error(text, limits);
  const std::string what = e.what();
  INFO("message: " << what);
  CHECK(what.rfind("bad.yaml", 0) == 0);
  CHECK(e.place().file == "bad.yaml");
  CHECK(e.place().key_path == key_path);
  if (!key_path.empty()) CHECK_THAT(what, Catch::Contains(": " + key_path + ": "));
  CHECK_THAT(what, Catch::Contains(fragment));
  CHECK(what.find('\n') == std::string::npos);
  CHECK(what.find('\r') == std::string::npos);
  if (line >= 0) CHECK(e.place().line == line);
  if (column >= 0) CHECK(e.place().column == column);
}

GiNaC::ex parameter(const Model& m, const std::string& name) {
  const auto k = m.find_parameter(name);
  REQUIRE(k);
  return m.parameters[*k].symbol;
}
GiNaC::ex angle(const Model& m, const std::string& name) {
  const auto k = m.find_angle(name);
  REQUIRE(k);
  return m.angles[*k].symbol;
}
GiNaC::ex constant(const Model& m, const std::string& name) {
  const auto k = m.find_constant(name);
  REQUIRE(k);
  return m.constants[*k].symbol;
}

// The symbols of `from` mapped to the symbols of the same names in `to` (each load makes
// its own symbols).
GiNaC::exmap rename(const Model& from, const Model& to) {
  GiNaC::exmap map;
  for (const auto& a : from.angles) map[a.symbol] = angle(to, a.name);
  for (const auto& c : from.constants) map[c.symbol] = constant(to, c.name);
  for (const auto& p : from.parameters) map[p.symbol] = parameter(to, p.name);
  return map;
}

bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

}  // namespace

// ---------------------------------------------------------------------------------------
// The shipped seed model

TEST_CASE("the seed model: header, angles and constants", "[symbolic][model_file]") {
  const Model m = load_model_file(kSeedPath);
  CHECK(m.name == "dtg-horizontal-stand");
  CHECK(m.title == "DTG channel Y on a horizontally oriented two-axis stand");
  CHECK(m.source == "Yegorov & Al-Hussein (2005), eq. (1)");
  CHECK(m.file == kSeedPath);

  REQUIRE(m.angles.size() == 3);
  CHECK(m.angles[0].name == "alpha1");
  CHECK(m.angles[1].name == "alpha2");
  CHECK(m.angles[2].name == "A");
  CHECK_FALSE(m.angles[0].fixed);
  CHECK_FALSE(m.angles[1].fixed);
  CHECK(m.angles[2].fixed);
  CHECK(m.angles[0].latex == "\\alpha_1");
  CHECK(m.angles[2].description == "azimuth of the outer axis");
  CHECK(m.angles[2].description_ru == "азимут внешней оси (азимутальная выставка стенда)");
  CHECK(m.title_ru == "Канал Y ДНГ БИНС на двухосном стенде с горизонтальной внешней осью");
  CHECK(m.program_angles() == std::vector<std::size_t>{0, 1});

  REQUIRE(m.constants.size() == 4);
  CHECK(m.constants[0].name == "Omega");
  CHECK(m.constants[1].name == "phi");
  CHECK(m.constants[2].name == "U_N");
  CHECK(m.constants[3].name == "U_L");
  CHECK(m.constants[1].value_text == "55.75*deg");
  CHECK(m.constants[1].latex == "\\varphi");
  // Values are exact expressions in the other constants.
  CHECK(same(m.constants[1].value, GiNaC::numeric(223, 720) * GiNaC::Pi));
  CHECK(same(m.constants[2].value, constant(m, "Omega") * GiNaC::cos(constant(m, "phi"))));
}

TEST_CASE("the seed model: parameters, groups, interest and noise", "[symbolic][model_file]") {
  const Model m = load_model_file(kSeedPath);
  const std::vector<std::string> names = {"w0",  "wX",  "wY", "wZ",   "wYZ",
                                          "er1", "er3", "gP", "PsiX", "PsiZ"};
  REQUIRE(m.parameters.size() == names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    INFO("parameter " << i);
    CHECK(m.parameters[i].name == names[i]);
    CHECK(m.parameters[i].group == (i < 5 ? "w" : "gamma"));
    CHECK(m.parameters[i].interest == (i < 5));
  }
  CHECK(m.parameters[0].latex == "\\omega_0");
  CHECK(m.parameters[5].latex == "\\varepsilon_{r1}");

  REQUIRE(m.groups.size() == 2);
  CHECK(m.groups[0].name == "w");
  CHECK(m.groups[0].members == std::vector<std::size_t>{0, 1, 2, 3, 4});
  CHECK(m.groups[1].name == "gamma");
  CHECK(m.groups[1].members == std::vector<std::size_t>{5, 6, 7, 8, 9});

  REQUIRE(m.definitions.size() == 5);
  const std::vector<std::pair<std::string, std::string>> shapes = {
      {"H", "1x3"}, {"Hw", "3x5"}, {"F", "1x1"}, {"Hg", "3x5"}, {"UB", "1x1"}};
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    CHECK(m.definitions[i].name == shapes[i].first);
    CHECK(m.definitions[i].value.shape() == shapes[i].second);
  }

  REQUIRE(m.channels.size() == 1);
  CHECK(m.channels[0].name == "I_Y");
  CHECK(m.channels[0].text == "H*hcat(Hw, Hg)*vcat(w, gamma) + UB");
  REQUIRE(m.channels[0].noise);
  CHECK(*m.channels[0].noise == 0.01);
  CHECK(m.channels[0].line == 50);
  CHECK(m.channels[0].column == 8);
}

TEST_CASE("the seed model: constant values", "[symbolic][model_file]") {
  const Model m = load_model_file(kSeedPath);
  const double omega = 15.041067;
  const double phi = 55.75 * M_PI / 180.0;
  const auto v = m.constant_values();
  REQUIRE(v.size() == 4);
  CHECK(v.at("Omega") == Approx(omega).epsilon(1e-14));
  CHECK(v.at("phi") == Approx(phi).epsilon(1e-14));
  CHECK(v.at("U_N") == Approx(omega * std::cos(phi)).epsilon(1e-14));
  CHECK(v.at("U_L") == Approx(omega * std::sin(phi)).epsilon(1e-14));

  const auto unit = m.constant_values({{"Omega", 1.0}});
  CHECK(unit.at("Omega") == 1.0);
  CHECK(unit.at("U_N") == Approx(std::cos(phi)).epsilon(1e-14));
  CHECK(unit.at("U_L") == Approx(std::sin(phi)).epsilon(1e-14));

  const auto set = m.constant_values({{"U_N", 8.46}});
  CHECK(set.at("U_N") == 8.46);
  CHECK(set.at("U_L") == Approx(omega * std::sin(phi)).epsilon(1e-14));
}

TEST_CASE("overrides of constants name constants, and a model file is found by path or shipped name",
          "[symbolic][model_file]") {
  const Model m = load_model_file(kSeedPath);
  CHECK_NOTHROW(m.check_overrides({}));
  CHECK_NOTHROW(m.check_overrides({{"U_N", 8.46}, {"Omega", 1.0}}));
  try {
    m.check_overrides({{"U_N", 8.46}, {"w0", 1.0}});
    FAIL("w0 is a parameter, not a constant");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == kSeedPath + ": --set w0: 'w0' is not a constant of the model dtg-horizontal-stand");
  }

  using harmonid::symbolic::resolve_model_file;
  const std::string dir = HARMONID_TEST_MODELS;
  CHECK(resolve_model_file(kSeedPath, "/nonexistent") == kSeedPath);  // a path as it is
  CHECK(resolve_model_file("dtg-horizontal-stand", dir) == dir + "/dtg-horizontal-stand.yaml");
  const auto message = [&](const std::string& model) {
    try {
      resolve_model_file(model, dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("found");
  };
  CHECK(message("no-such-model") ==
        "no-such-model: no such model file, and no shipped model of that name (see 'harmonid models')");
  CHECK(message("no/such.yaml") == "no/such.yaml: no such model file");
  CHECK(message(dir) == dir + ": no such model file");  // a directory is no model file
}

TEST_CASE("the seed model: the channel multiplied out", "[symbolic][model_file]") {
  const Model m = load_model_file(kSeedPath);
  const GiNaC::ex e = m.channels[0].expression.expand();
  const GiNaC::ex a1 = angle(m, "alpha1"), a2 = angle(m, "alpha2"), az = angle(m, "A");
  const GiNaC::ex un = constant(m, "U_N"), ul = constant(m, "U_L");
  const auto coeff = [&](const std::string& p) { return e.coeff(parameter(m, p), 1); };
  CHECK(same(coeff("w0"), 1));
  CHECK(same(coeff("wX"), -GiNaC::sin(a1) * GiNaC::sin(a2)));
  CHECK(same(coeff("wY"), -GiNaC::cos(a2)));
  CHECK(same(coeff("wZ"), GiNaC::cos(a1) * GiNaC::sin(a2)));
  CHECK(same(coeff("wYZ"), -GiNaC::cos(a1) * GiNaC::sin(2 * a2) / 2));
  CHECK(same(coeff("gP"), -un * GiNaC::cos(az)));
  CHECK(same(coeff("er3"), -un * GiNaC::cos(a2) * GiNaC::cos(az)));
  GiNaC::exmap zero;
  for (const auto& p : m.parameters) zero[p.symbol] = 0;
  CHECK(same(e.subs(zero), -un * GiNaC::sin(a2) * GiNaC::sin(az) + ul * GiNaC::cos(a2)));
}

TEST_CASE("the seed channel written as H*Hw*w + H*Hg*gamma + UB", "[symbolic][model_file]") {
  const Model joined = load_model_text(seed_text(), "seed.yaml");
  const std::string original = "I_Y: H*hcat(Hw, Hg)*vcat(w, gamma) + UB";
  const Model split = load_model_text(
      replaced(seed_text(), original, "I_Y: H*Hw*w + H*Hg*gamma + UB"), "split.yaml");
  const GiNaC::ex a = joined.channels[0].expression;
  const GiNaC::ex b = split.channels[0].expression.subs(rename(split, joined));
  CHECK((a - b).expand().is_zero());

  // The comparison tells different channels apart: the blocks swapped are another model.
  const Model swapped = load_model_text(
      replaced(seed_text(), original, "I_Y: H*hcat(Hg, Hw)*vcat(w, gamma) + UB"), "swap.yaml");
  const GiNaC::ex c = swapped.channels[0].expression.subs(rename(swapped, joined));
  CHECK_FALSE((a - c).expand().is_zero());
}

TEST_CASE("the small model of these tests loads", "[symbolic][model_file]") {
  const Model m = load_model_text(kBase, "base.yaml");
  CHECK(m.file == "base.yaml");
  CHECK(m.angles.size() == 2);
  CHECK(m.angles[0].latex == "\\theta");
  CHECK(m.parameters.size() == 3);
  CHECK(m.parameters[2].group == "h");
  const auto v = m.constant_values();
  CHECK(v.at("K") == 2.0);
  CHECK(v.at("L") == 6.0);
  // A constant may use one written after it.
  const Model later = load_model_text(
      base_with("  K: {value: 2}\n  L: 3*K\n", "  L: 3*K\n  K: {value: 2}\n"), "later.yaml");
  CHECK(later.constant_values().at("L") == 6.0);
  // Interest by single parameter.
  const Model interest = load_model_text(
      base_with("measurements:\n", "interest: [g, c]\nmeasurements:\n"), "interest.yaml");
  CHECK(interest.parameters[0].interest);
  CHECK(interest.parameters[2].interest);
  const Model only_b = load_model_text(
      base_with("measurements:\n", "interest: [b]\nmeasurements:\n"), "interest.yaml");
  CHECK_FALSE(only_b.parameters[0].interest);
  CHECK(only_b.parameters[1].interest);
  CHECK_FALSE(only_b.parameters[2].interest);
}

// ---------------------------------------------------------------------------------------
// Malformed files

TEST_CASE("model files: YAML syntax errors", "[symbolic][model_file]") {
  expect_error(base_with("  t: {latex: '\\theta'}\n", "  t: {latex: '\\theta'\n"), "",
               "YAML syntax error");
  const InputError e = load_error(base_with("  B: {fixed: true}\n", "  B: [fixed: true}\n"));
  CHECK_THAT(e.what(), Catch::Contains("YAML syntax error"));
  CHECK(e.place().line == 4);
  CHECK(e.place().column > 0);
  expect_error(base_with("  y: 0.5\n", "  y: [0.5\n"), "", "YAML syntax error", 15, 1);
  expect_error(base_with("  y: 0.5\n", "  y: 0.5\n   z: 1\n"), "", "YAML syntax error", 15, 5);
  // yaml-cpp accepts a quoted scalar left open at the end of the file; the loader does not.
  expect_error(base_with("  y: 0.5\n", "  y: '0.5\n"), "noise.y", "no closing '", 14, 6);
  expect_error(base_with("  y: 0.5\n", "  y: \"0.5\n"), "noise.y", "no closing \"", 14, 6);
  CHECK(load_model_text(base_with("  y: 0.5\n", "  y: '0.5'\n"), "ok.yaml").channels[0].noise ==
        0.5);
}

TEST_CASE("model files: the file as a whole", "[symbolic][model_file]") {
  expect_error("", "", "empty");
  expect_error("# only a comment\n", "", "empty");
  expect_error("- a\n- b\n", "", "must be a YAML mapping");
  expect_error("just text\n", "", "must be a YAML mapping");
  expect_error(kBase + "---\nname: n\n", "", "one YAML document", 16, 1);
  // A bracket closed at document level: yaml-cpp's LoadAll would read empty documents from
  // it forever (found by fuzzing the loader); the loader stops at the second one.
  expect_error("  [x],\n  [y]]\n", "", "one YAML document", 1, 6);
}

TEST_CASE("model files: missing required keys", "[symbolic][model_file]") {
  expect_error(base_with("name: m\n", ""), "", "missing required key 'name'");
  expect_error(base_with("angles:\n  t: {latex: '\\theta'}\n  B: {fixed: true}\n", ""), "",
               "missing required key 'angles'");
  expect_error(base_with("parameters:\n  g: [a, b]\n  h: [c]\n", ""), "",
               "missing required key 'parameters'");
  expect_error(base_with("measurements:\n" + kChannel + "noise:\n  y: 0.5\n", ""), "",
               "missing required key 'measurements'");
}

TEST_CASE("model files: required sections that are empty or of the wrong kind",
          "[symbolic][model_file]") {
  expect_error(base_with("angles:\n  t: {latex: '\\theta'}\n  B: {fixed: true}\n", "angles: {}\n"),
               "angles", "at least one angle");
  expect_error(base_with("parameters:\n  g: [a, b]\n  h: [c]\n", "parameters: [a, b]\n"),
               "parameters", "must map group names");
  expect_error(base_with("measurements:\n" + kChannel, "measurements:\n"), "measurements",
               "at least one channel");
  expect_error(base_with("name: m\n", "name:\n"), "name", "expected a value");
  expect_error(base_with("name: m\n", "name: my model\n"), "name", "letters, digits", 1, 7);
  expect_error(base_with("name: m\n", "name: [m]\n"), "name", "expected a single value");
}

TEST_CASE("model files: unknown keys", "[symbolic][model_file]") {
  expect_error(kBase + "colour: red\n", "colour", "unknown key 'colour'", 15, 1);
  expect_error(base_with("  t: {latex: '\\theta'}\n", "  t: {latex: '\\theta', fixd: true}\n"),
               "angles.t.fixd", "unknown key 'fixd'", 3, 24);
  expect_error(base_with("  K: {value: 2}\n", "  K: {value: 2, units: s}\n"), "constants.K.units",
               "unknown key 'units'");
}

TEST_CASE("model files: duplicate keys", "[symbolic][model_file]") {
  // yaml-cpp 0.7 keeps both pairs of a duplicated key (and `node[key]` finds the first);
  // the loader must reject the file rather than silently use one of them.
  expect_error(kBase + "name: n\n", "name", "duplicate key 'name'", 15, 1);
  expect_error(base_with(kChannel, kChannel + "  y: a\n"), "measurements.y", "duplicate key 'y'",
               13, 3);
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: true, fixed: false}\n"),
               "angles.B.fixed", "duplicate key 'fixed'", 4, 20);
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: true}\n  t: {}\n"), "angles.t",
               "duplicate key 't'", 5, 3);
  expect_error(base_with("  L: 3*K\n", "  L: 3*K\n  K: 1\n"), "constants.K", "duplicate key 'K'");
  expect_error(base_with("  h: [c]\n", "  h: [c]\n  g: [d]\n"), "parameters.g",
               "duplicate key 'g'");
  expect_error(with_definitions("  D: 1\n  D: 2\n"), "definitions.D", "duplicate key 'D'");
  expect_error(kBase + "  y: 0.7\n", "noise.y", "duplicate key 'y'", 15, 3);
  expect_error(kBase + "latex:\n  a: 'x'\n  a: 'y'\n", "latex.a", "duplicate key 'a'");
  expect_error(kBase + "noise:\n  y: 1\n", "noise", "duplicate key 'noise'", 15, 1);
}

TEST_CASE("model files: unknown names in expressions", "[symbolic][model_file]") {
  expect_error(with_channel("a + q*sin(t)"), "measurements.y", "unknown name 'q'", 12, 10);
  expect_error(with_definitions("  M: [[1, zz], [2, 3]]\n"), "definitions.M[0][1]",
               "unknown name 'zz'", 12, 11);
  expect_error(with_definitions("  D: a + E\n  E: 1\n"), "definitions.D", "unknown name 'E'", 12,
               10);
  // The key path of an entry in the seed's matrices.
  const std::string row = "[0, 0, 0, U_N*cos(A), -F],";
  expect_error(replaced(seed_text(), row, "[0, 0, Q, U_N*cos(A), -F],"), "definitions.Hg[1][2]",
               "unknown name 'Q'", 45, 15);
}

TEST_CASE("model files: where an error in an expression is", "[symbolic][model_file]") {
  // Quoted.
  expect_error(with_channel("'a + q'"), "measurements.y", "unknown name 'q'", 12, 11);
  expect_error(with_channel("\"a + q\""), "measurements.y", "unknown name 'q'", 12, 11);
  expect_error(with_channel("'a + ''q'"), "measurements.y", "unexpected character '''", 12, 11);
  // Written over several lines.
  expect_error(with_channel("a + K*b*sin(t)\n    + q"), "measurements.y", "unknown name 'q'", 13,
               7);
  expect_error(with_channel("'a + K*b*sin(t)\n    + q'"), "measurements.y", "unknown name 'q'", 13,
               7);
  expect_error(with_channel("a +\n\n    q"), "measurements.y", "unknown name 'q'", 14, 5);
  // At the end of the expression.
  expect_error(with_channel("a +"), "measurements.y", "unexpected end of expression", 12, 9);
  // Where the written text differs from the value (escapes, block scalars), the place is
  // the expression's start and the message counts characters.
  expect_error(with_channel("\"a + \\x71\""), "measurements.y", "unknown name 'q'", 12, 11);
  expect_error(with_channel("\"\\x61 + q\""), "measurements.y",
               "unknown name 'q' (character 5 of the expression)", 12, 6);
  expect_error(with_channel("|\n    a + q"), "measurements.y",
               "unknown name 'q' (character 5 of the expression)", 12, 6);
  // Characters the language does not have.
  expect_error(with_channel("a + K*b*sin(t) + \xc3\xa9"), "measurements.y", "non-ASCII character",
               12, 23);
  expect_error(with_channel("a + b; c"), "measurements.y", "unexpected character ';'", 12, 11);
}

TEST_CASE("model files: names defined twice across sections", "[symbolic][model_file]") {
  expect_error(base_with("  g: [a, b]\n", "  g: [t, b]\n"), "parameters.g[0]",
               "'t' is already defined at angles.t", 9, 7);
  expect_error(base_with("  L: 3*K\n", "  t: 3*K\n"), "constants.t",
               "'t' is already defined at angles.t", 7, 3);
  expect_error(base_with("  h: [c]\n", "  a: [c]\n"), "parameters.a",
               "'a' is already defined at parameters.g[0]", 10, 3);
  expect_error(base_with("  h: [c]\n", "  h: [c, a]\n"), "parameters.h[1]",
               "'a' is already defined at parameters.g[0]");
  expect_error(base_with("  h: [c]\n", "  h: [h]\n"), "parameters.h[0]",
               "'h' is already defined at parameters.h");
  expect_error(with_definitions("  K: 1\n"), "definitions.K", "already defined at constants.K");
  expect_error(with_definitions("  D: 1\n  E: D\n  D2: E\n  c: 2\n"), "definitions.c",
               "already defined at parameters.h[0]");
  expect_error(base_with(kChannel, "  g: a\n"), "measurements.g",
               "already defined at parameters.g");
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: true}\n  K: {}\n"), "constants.K",
               "already defined at angles.K");
}

TEST_CASE("model files: names reserved by the language", "[symbolic][model_file]") {
  expect_error(base_with("  g: [a, b]\n", "  g: [sin, b]\n"), "parameters.g[0]",
               "'sin' is reserved", 9, 7);
  expect_error(base_with("  B: {fixed: true}\n", "  pi: {fixed: true}\n"), "angles.pi",
               "'pi' is reserved", 4, 3);
  expect_error(base_with("  L: 3*K\n", "  deg: 3*K\n"), "constants.deg", "'deg' is reserved");
  expect_error(base_with("  h: [c]\n", "  hcat: [c]\n"), "parameters.hcat", "'hcat' is reserved");
  expect_error(with_definitions("  vcat: 1\n"), "definitions.vcat", "'vcat' is reserved");
  expect_error(base_with(kChannel, "  exp: a\n"), "measurements.exp", "'exp' is reserved");
  expect_error(base_with("  h: [c]\n", "  h: [cos]\n"), "parameters.h[0]", "'cos' is reserved");
}

TEST_CASE("model files: invalid names", "[symbolic][model_file]") {
  expect_error(base_with("  g: [a, b]\n", "  g: [1a, b]\n"), "parameters.g[0]",
               "'1a' is not a valid name", 9, 7);
  expect_error(base_with("  g: [a, b]\n", "  g: [a, 2]\n"), "parameters.g[1]",
               "'2' is not a valid name");
  expect_error(base_with("  B: {fixed: true}\n", "  t-x: {fixed: true}\n"), "angles.t-x",
               "'t-x' is not a valid name");
  expect_error(base_with("  L: 3*K\n", "  U N: 3*K\n"), "constants.U N", "not a valid name");
  expect_error(base_with("  B: {fixed: true}\n", "  \xce\xb8: {fixed: true}\n"), "angles.\xce\xb8",
               "not a valid name");
  expect_error(base_with("  h: [c]\n", "  h: [c, [d]]\n"), "parameters.h[1]",
               "expected a single value");
  expect_error(base_with("  h: [c]\n", "  h: [c, ~]\n"), "parameters.h[1]", "expected a value");
  expect_error(base_with("  h: [c]\n", "  h: c\n"), "parameters.h", "a group is a list");
  expect_error(base_with("  h: [c]\n", "  [h]: [c]\n"), "parameters", "a key must be a plain name");
}

TEST_CASE("model files: matrix dimensions", "[symbolic][model_file]") {
  expect_error(with_definitions("  M: [[1, 2], [3]]\n"), "definitions.M[1]",
               "row 1 has 1 entries, row 0 has 2", 12, 15);
  expect_error(with_definitions("  M: [[1, 2], 3]\n"), "definitions.M[1]", "mixes rows");
  expect_error(with_definitions("  M: [1, [2, 3]]\n"), "definitions.M[1]", "mixes rows");
  expect_error(with_definitions("  M: [[], []]\n"), "definitions.M[0]", "an empty row");
  expect_error(with_definitions("  M: []\n"), "definitions.M", "an empty list is not a matrix");
  expect_error(with_definitions("  M: [[g, 1]]\n"), "definitions.M[0][0]",
               "a matrix entry must be a scalar, not a 2x1 value");
  expect_error(with_definitions("  M: {a: 1}\n"), "definitions.M", "a definition is");
  expect_error(with_definitions("  M: [[1, 2]]\n  N: g*M*M\n"), "definitions.N",
               "cannot multiply a 2x2 by a 1x2", 13, 9);
  expect_error(with_channel("hcat(g, g)*vcat(g, h) + a"), "measurements.y",
               "cannot multiply a 2x2 by a 3x1");
  expect_error(with_channel("hcat(g, hcat(h, h))"), "measurements.y",
               "hcat: block 2 has 1 rows, the first has 2", 12, 14);
  expect_error(with_channel("vcat(g, hcat(h, h))"), "measurements.y",
               "vcat: block 2 has 2 columns, the first has 1", 12, 14);
  expect_error(with_channel("a + g"), "measurements.y", "cannot add a 1x1 and a 2x1", 12, 8);

  // The seed's H*Hw with sizes that do not fit, in either form of the channel.
  const std::string h = "H:  [[1, sin(alpha1), cos(alpha1)]]";
  const std::string short_h = replaced(seed_text(), h, "H:  [[1, sin(alpha1)]]");
  expect_error(short_h, "measurements.I_Y", "cannot multiply a 1x2 by a 3x10 matrix", 50, 9);
  expect_error(
      replaced(short_h, "I_Y: H*hcat(Hw, Hg)*vcat(w, gamma) + UB", "I_Y: H*Hw*w + H*Hg*gamma + UB"),
      "measurements.I_Y", "cannot multiply a 1x2 by a 3x5 matrix", 50, 9);
  expect_error(replaced(seed_text(), "vcat(w, gamma)", "vcat(w, w0)"), "measurements.I_Y",
               "cannot multiply a 1x10 by a 6x1 matrix");
}

TEST_CASE("model files: a measurement must be a scalar", "[symbolic][model_file]") {
  expect_error(with_channel("g"), "measurements.y",
               "a measurement must be a scalar, but this is a 2x1 matrix", 12, 6);
  expect_error(with_channel("hcat(a, b)"), "measurements.y", "but this is a 1x2 matrix");
  expect_error(with_channel("[a, b]"), "measurements.y", "expected a single value");
  expect_error(replaced(seed_text(), "I_Y: H*hcat(Hw, Hg)*vcat(w, gamma) + UB",
                        "I_Y: hcat(Hw, Hg)*vcat(w, gamma)"),
               "measurements.I_Y", "but this is a 3x1 matrix");
}

TEST_CASE("model files: parameters must enter linearly", "[symbolic][model_file]") {
  const InputError e =
      load_error(replaced(seed_text(), "vcat(w, gamma) + UB", "vcat(w, gamma) + UB + er1^2"));
  CHECK_THAT(e.what(), Catch::Contains("measurements.I_Y: er1 enters non-linearly: er1^2"));
  CHECK(e.place().key_path == "measurements.I_Y");
  CHECK(e.place().line == 50);
  CHECK(e.place().column == 8);

  expect_error(with_channel("a^2 + b*sin(t)"), "measurements.y", "a enters non-linearly: a^2", 12,
               6);
  // The lowest-indexed parameter and the factors in declaration order, whatever GiNaC's order.
  expect_error(with_channel("b*a + c"), "measurements.y", "a enters non-linearly: a*b");
  expect_error(with_channel("c*sin(b) + a*cos(c)"), "measurements.y", "c enters non-linearly: cos(c)");
  expect_error(with_channel("b + 1/a"), "measurements.y", "a enters non-linearly");
  expect_error(with_channel("b + (1 + a)^2"), "measurements.y", "a enters non-linearly");
  expect_error(with_channel("b + sqrt(a)"), "measurements.y", "a enters non-linearly");
  expect_error(with_channel("b*sin(a)"), "measurements.y", "a enters non-linearly: sin(a)");
  expect_error(with_channel("b + cos(t + a)"), "measurements.y", "a enters non-linearly");
  expect_error(with_channel("b + K^a"), "measurements.y", "a enters non-linearly");
}

TEST_CASE("model files: regressors must be trigonometric in the angles", "[symbolic][model_file]") {
  expect_error(with_channel("a*t^2 + b"), "measurements.y",
               "the regressor of a depends on t not through sin/cos: t^2", 12, 6);
  expect_error(with_channel("a*tan(t) + b"), "measurements.y",
               "the regressor of a depends on t not through sin/cos: tan(t)");
  expect_error(with_channel("a*exp(t) + b"), "measurements.y",
               "the regressor of a depends on t not through sin/cos: exp(t)");
  expect_error(with_channel("a*sqrt(t) + b"), "measurements.y", "the regressor of a depends on t");
  expect_error(with_channel("a*t + b"), "measurements.y", "the regressor of a depends on t");
  expect_error(with_channel("a + b*B"), "measurements.y", "the regressor of b depends on B");
  expect_error(with_channel("a + t^2"), "measurements.y", "the known term depends on t");
  expect_error(with_channel("a*sin(t)^(1/2) + b"), "measurements.y", "the regressor of a");
}

TEST_CASE("model files: harmonics must be integer multiples", "[symbolic][model_file]") {
  expect_error(with_channel("a*sin(t/2) + b"), "measurements.y", "non-integer harmonic of t", 12,
               6);
  expect_error(with_channel("a + b*cos(3*t/2)"), "measurements.y", "non-integer harmonic of t");
  // Integer multiples load.
  CHECK_NOTHROW(load_model_text(with_channel("a*sin(2*t) + b*cos(3*t - B)*sin(t) + c"), "ok.yaml"));
}

TEST_CASE("model files: groups and interest", "[symbolic][model_file]") {
  expect_error(base_with("  h: [c]\n", "  h: []\n"), "parameters.h",
               "a group needs at least one parameter", 10, 6);
  expect_error(base_with("  h: [c]\n", "  h:\n"), "parameters.h", "a group is a list");
  const auto with_interest = [](const std::string& interest) {
    return base_with("measurements:\n", "interest: " + interest + "\nmeasurements:\n");
  };
  expect_error(with_interest("[q]"), "interest[0]",
               "'q' is neither a parameter group nor a parameter", 11, 12);
  expect_error(with_interest("[g, t]"), "interest[1]", "'t' is neither");
  expect_error(with_interest("[g, K]"), "interest[1]", "'K' is neither");
  expect_error(with_interest("[]"), "interest", "a list of groups or parameters");
  expect_error(with_interest("g"), "interest", "a list of groups or parameters");
}

TEST_CASE("model files: noise", "[symbolic][model_file]") {
  expect_error(base_with("  y: 0.5\n", "  z: 0.5\n"), "noise.z", "'z' is not a measurement channel",
               14, 3);
  expect_error(base_with("  y: 0.5\n", "  a: 0.5\n"), "noise.a", "not a measurement channel");
  expect_error(base_with("  y: 0.5\n", "  y: -0.5\n"), "noise.y",
               "a standard deviation must be positive", 14, 6);
  expect_error(base_with("  y: 0.5\n", "  y: 0\n"), "noise.y", "must be positive");
  expect_error(base_with("  y: 0.5\n", "  y: abc\n"), "noise.y", "expected a number, not 'abc'");
  expect_error(base_with("  y: 0.5\n", "  y: .nan\n"), "noise.y", "expected a number");
  expect_error(base_with("  y: 0.5\n", "  y: K\n"), "noise.y", "expected a number");
  expect_error(base_with("  y: 0.5\n", "  y: 1e999\n"), "noise.y", "expected a number");
  expect_error(base_with("noise:\n  y: 0.5\n", "noise: [0.5]\n"), "noise", "maps channel names");
  // Expressions without names are numbers.
  const Model m = load_model_text(base_with("  y: 0.5\n", "  y: 1/4\n"), "ok.yaml");
  CHECK(*m.channels[0].noise == 0.25);
}

TEST_CASE("model files: constants", "[symbolic][model_file]") {
  expect_error(base_with("  K: {value: 2}\n  L: 3*K\n", "  K: {value: 2*L}\n  L: 3*K\n"),
               "constants.K.value", "the value of 'K' depends on itself: K -> L -> K", 6, 14);
  expect_error(base_with("  L: 3*K\n", "  L: 3*L\n"), "constants.L",
               "the value of 'L' depends on itself: L -> L", 7, 6);
  expect_error(
      base_with("  L: 3*K\n", "  L: 3*t\n"), "constants.L",
      "'t' is an angle: a constant's value may use only numbers, pi, deg and other constants", 7,
      8);
  expect_error(base_with("  L: 3*K\n", "  L: {value: sin(B)}\n"), "constants.L.value",
               "'B' is an angle", 7, 18);
  expect_error(base_with("  L: 3*K\n", "  L: 3*a\n"), "constants.L", "'a' is a parameter", 7, 8);
  expect_error(base_with("  L: 3*K\n", "  L: 3*g\n"), "constants.L", "'g' is a parameter group");
  expect_error(base_with("  L: 3*K\n", "  L: 3*Z\n"), "constants.L", "unknown name 'Z'", 7, 8);
  expect_error(base_with("  L: 3*K\n", "  L: 3/(K - K)\n"), "constants.L", "division by zero");
  expect_error(base_with("  L: 3*K\n", "  L: [1, 2]\n"), "constants.L",
               "expected a value or a mapping");
  expect_error(base_with("  L: 3*K\n", "  L: {value: [1]}\n"), "constants.L.value",
               "expected a single value");
}

TEST_CASE("model files: a longer cycle of constants", "[symbolic][model_file]") {
  std::string constants;
  const int n = 300;
  for (int i = 0; i < n; ++i)
    constants += "  C" + std::to_string(i) + ": 1 + C" + std::to_string((i + 1) % n) + "\n";
  const InputError e = load_error(base_with("  L: 3*K\n", "  L: 3*K\n" + constants));
  CHECK_THAT(e.what(), Catch::Contains("depends on itself: C0 -> C1 -> C2"));
  CHECK_THAT(e.what(), Catch::EndsWith("C299 -> C0"));
}

TEST_CASE("model files: angles", "[symbolic][model_file]") {
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: maybe}\n"), "angles.B.fixed",
               "expected true or false, not 'maybe'");
  expect_error(base_with("  B: {fixed: true}\n", "  B: 5\n"), "angles.B", "expected a mapping");
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: true, range: [10]}\n"),
               "angles.B.range", "[min, max]");
  expect_error(base_with("  B: {fixed: true}\n", "  B: {fixed: true, range: [10, 5]}\n"),
               "angles.B.range", "minimum must be below");
  const Model m =
      load_model_text(base_with("  B: {fixed: true}\n", "  B: {range: [0, 90]}\n"), "ok.yaml");
  CHECK_FALSE(m.angles[1].fixed);
  CHECK(m.angles[1].max_deg == 90.0);
}

TEST_CASE("model files: texts in English and Russian", "[symbolic][model_file]") {
  // One string serves both languages; a mapping gives each its own, or one for both.
  const Model m = load_model_text(
      "name: m\ntitle: {en: A stand, ru: Стенд}\nsource: a paper\n"
      "angles:\n  t: {description: {en: inner axis, ru: 'внутренняя ось'}}\n  u: {description: outer axis}\n"
      "constants:\n  K: {value: 2, description: {ru: коэффициент}}\n"
      "parameters:\n  g: [a, b]\n  h: [c]\n"
      "descriptions:\n  g: {en: drifts, ru: уходы}\n  h: stand errors\n"
      "measurements:\n  y: a + K*b*sin(t) + c*cos(u)\n",
      "texts.yaml");
  CHECK(m.title == "A stand");
  CHECK(m.title_ru == "Стенд");
  CHECK(m.source == "a paper");
  CHECK(m.source_ru == "a paper");
  CHECK(m.angles[0].description == "inner axis");
  CHECK(m.angles[0].description_ru == "внутренняя ось");
  CHECK(m.angles[1].description == "outer axis");
  CHECK(m.angles[1].description_ru == "outer axis");
  CHECK(m.constants[0].description == "коэффициент");
  CHECK(m.constants[0].description_ru == "коэффициент");
  CHECK(m.groups[0].description == "drifts");
  CHECK(m.groups[0].description_ru == "уходы");
  CHECK(m.groups[1].description == "stand errors");
  CHECK(m.groups[1].description_ru == "stand errors");
  expect_error(base_with("  t: {latex: '\\theta'}\n", "  t: {description: {en: x, de: y}}\n"),
               "angles.t.description.de", "unknown key 'de' (expected one of: en, ru)");
  expect_error(base_with("  t: {latex: '\\theta'}\n", "  t: {description: {}}\n"), "angles.t.description",
               "expected a text, or a mapping");
  expect_error(base_with("  t: {latex: '\\theta'}\n", "  t: {description: {en: [x]}}\n"),
               "angles.t.description.en", "expected a single value");
  expect_error(kBase + "descriptions:\n  z: a parameter\n", "descriptions.z",
               "'z' is neither a parameter group nor a parameter", 16, 3);
  expect_error(kBase + "descriptions:\n  t: an angle\n", "descriptions.t", "neither a parameter group nor a parameter");
  expect_error(kBase + "descriptions: [g]\n", "descriptions", "maps parameter groups and parameters");
  expect_error(kBase + "descriptions:\n  a: {en: x, fr: y}\n", "descriptions.a.fr", "unknown key 'fr'");
  expect_error(kBase + "descriptions:\n  a: one\n  a: two\n", "descriptions.a", "duplicate key 'a'");
}

TEST_CASE("model files: descriptions of parameters beside their groups'", "[symbolic][model_file]") {
  // A parameter's own description, in either order with its group's; the group keeps its own.
  for (const std::string d : {"descriptions:\n  g: drifts\n  b: {en: g-sensitive drift, ru: уход}\n",
                              "descriptions:\n  b: {en: g-sensitive drift, ru: уход}\n  g: drifts\n"}) {
    INFO(d);
    const Model m = load_model_text(kBase + d, "descriptions.yaml");
    CHECK(m.groups[0].description == "drifts");
    CHECK(m.parameters[0].description.empty());
    CHECK(m.parameters[1].description == "g-sensitive drift");
    CHECK(m.parameters[1].description_ru == "уход");
    CHECK(m.parameters[2].description.empty());
  }
  // The shipped seed describes every parameter in both languages.
  const Model seed = load_model_text(seed_text(), "seed.yaml");
  for (const auto& p : seed.parameters) {
    INFO(p.name);
    CHECK_FALSE(p.description.empty());
    CHECK_FALSE(p.description_ru.empty());
    CHECK(p.description != p.description_ru);
  }
}

TEST_CASE("model files: the reference list", "[symbolic][model_file]") {
  const Model m = load_model_text(
      kBase + "references:\n"
              "  - {authors: {en: 'A. Author', ru: 'А. Автор'}, title: A paper, where: {en: A journal, ru: Журнал}, year: 2005}\n"
              "  - {authors: B. Writer, title: {en: A book}}\n",
      "references.yaml");
  REQUIRE(m.references.size() == 2);
  CHECK(m.references[0].authors == "A. Author");
  CHECK(m.references[0].authors_ru == "А. Автор");
  CHECK(m.references[0].title_ru == "A paper");
  CHECK(m.references[0].where_ru == "Журнал");
  CHECK(m.references[0].year == "2005");
  CHECK(m.references[1].where.empty());
  CHECK(m.references[1].year.empty());
  // The seed's source is the paper, in both languages.
  const Model seed = load_model_text(seed_text(), "seed.yaml");
  REQUIRE_FALSE(seed.references.empty());
  CHECK(seed.references[0].year == "2005");
  CHECK_THAT(seed.references[0].authors, Catch::Contains("Yegorov"));
  CHECK_THAT(seed.references[0].authors_ru, Catch::Contains("Егоров"));

  expect_error(kBase + "references: a paper\n", "references", "'references' is a list", 15, 13);
  expect_error(kBase + "references: []\n", "references", "'references' is a list");
  expect_error(kBase + "references:\n  - a paper\n", "references[0]", "a reference is a mapping");
  expect_error(kBase + "references:\n  - {title: T}\n", "references[0]", "missing required key 'references[0].authors'");
  expect_error(kBase + "references:\n  - {authors: A, title: T, pages: 3}\n", "references[0].pages", "unknown key 'pages'");
  expect_error(kBase + "references:\n  - {authors: A, title: T, year: 05}\n", "references[0].year",
               "a year is four digits, not '05'");
  expect_error(kBase + "references:\n  - {authors: A, title: [T]}\n", "references[0].title", "expected a single value");
}

TEST_CASE("model files: units of constants and parameters", "[symbolic][model_file]") {
  // A group's unit reaches its members; a parameter's own entry wins, before or after it.
  for (const std::string units : {"units:\n  g: deg/h\n  b: {en: deg/h/g, ru: °/ч/g}\n",
                                  "units:\n  b: {en: deg/h/g, ru: °/ч/g}\n  g: deg/h\n"}) {
    INFO(units);
    const Model m = load_model_text(base_with("  K: {value: 2}\n", "  K: {value: 2, unit: {en: g, ru: g}}\n") + units,
                                    "units.yaml");
    CHECK(m.constants[0].unit == "g");
    CHECK(m.constants[1].unit.empty());
    CHECK(m.parameters[0].unit == "deg/h");
    CHECK(m.parameters[0].unit_ru == "deg/h");
    CHECK(m.parameters[1].unit == "deg/h/g");
    CHECK(m.parameters[1].unit_ru == "°/ч/g");
    CHECK(m.parameters[2].unit.empty());
  }
  expect_error(kBase + "units:\n  z: rad\n", "units.z", "'z' is neither a parameter group nor a parameter", 16, 3);
  expect_error(kBase + "units: [g]\n", "units", "maps parameters (or groups) to their units");
  expect_error(kBase + "units:\n  g: {de: x}\n", "units.g.de", "unknown key 'de'");
  expect_error(base_with("  K: {value: 2}\n", "  K: {value: 2, unit: [x]}\n"), "constants.K.unit",
               "expected a single value");
}

TEST_CASE("model files: quantities for the position table", "[symbolic][model_file]") {
  const Model m = load_model_text(kBase + "quantities:\n  e: {value: [cos(t), sin(t), 0], latex: '\\mathbf{e}'}\n"
                                          "  u: {value: K*cos(t - B) + a, unit: {en: g, ru: g}, description: {en: x, ru: y}}\n",
                                  "q.yaml");
  REQUIRE(m.quantities.size() == 2);
  CHECK(m.quantities[0].value.rows == 3);
  CHECK(m.quantities[0].latex == "\\mathbf{e}");
  CHECK(m.quantities[1].value.is_scalar());
  CHECK(m.quantities[1].text == "K*cos(t - B) + a");
  CHECK(m.quantities[1].unit_ru == "g");
  CHECK(m.quantities[1].description_ru == "y");
  expect_error(kBase + "quantities: [a]\n", "quantities", "maps names to");
  expect_error(kBase + "quantities:\n  q: cos(t)\n", "quantities.q", "a quantity is a mapping");
  expect_error(kBase + "quantities:\n  q: {latex: x}\n", "quantities.q", "missing required key 'quantities.q.value'");
  expect_error(kBase + "quantities:\n  q: {value: t, colour: red}\n", "quantities.q.colour", "unknown key 'colour'");
  expect_error(kBase + "quantities:\n  q: {value: '[[1, 2], [3, 4]]'}\n", "quantities.q.value", "not a 2x2 matrix");
  expect_error(kBase + "quantities:\n  q: {value: [1, 2, 3, 4, 5, 6, 7]}\n", "quantities.q.value", "at most 6 entries");
  expect_error(kBase + "quantities:\n  a: {value: t}\n", "quantities.a", "already defined");
  expect_error(kBase + "quantities:\n  q: {value: cos(zz)}\n", "quantities.q.value", "zz");
}

TEST_CASE("model files: latex", "[symbolic][model_file]") {
  expect_error(kBase + "latex:\n  zz: 'x'\n", "latex.zz",
               "'zz' is not a parameter, angle or constant", 16, 3);
  expect_error(kBase + "latex: [a]\n", "latex", "maps names to their LaTeX form");
  const Model m = load_model_text(kBase + "latex:\n  a: '\\alpha'\n  K: 'k'\n", "ok.yaml");
  CHECK(m.parameters[0].latex == "\\alpha");
  CHECK(m.constants[0].latex == "k");
}

TEST_CASE("model files: limits reach the expressions", "[symbolic][model_file]") {
  Limits small;
  small.max_exponent = 2;
  CHECK_NOTHROW(load_model_text(with_channel("a*K^2 + b"), "ok.yaml", small));
  expect_error(with_channel("a*K^3 + b"), "measurements.y", "exceeds the limit of 2", 12, 9, small);
  small.max_depth = 1;
  expect_error(with_channel("a*((K)) + b"), "measurements.y", "nested too deeply", 12, 9, small);
}

TEST_CASE("model files: reading files", "[symbolic][model_file]") {
  namespace fs = std::filesystem;
  const std::string missing = "/nonexistent-harmonid-dir/model.yaml";
  try {
    load_model_file(missing);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.place().file == missing);
    CHECK_THAT(e.what(), Catch::StartsWith(missing + ": "));
    CHECK_THAT(e.what(), Catch::Contains("cannot open"));
  }
  const std::string dir = fs::temp_directory_path().string();
  try {
    load_model_file(dir);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.place().file == dir);
    CHECK_THAT(e.what(), Catch::Contains("directory"));
  }
  // Errors in a file name the file as given.
  const fs::path path = fs::temp_directory_path() /
                        ("harmonid-model-file-test-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path, std::ios::binary);
    out << with_channel("a + q");
  }
  try {
    load_model_file(path.string());
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(path.string() + ":12:10: measurements.y: "));
  }
  fs::remove(path);
}

namespace {

// A table with a discrete angle M: `m` is M's mapping in the file.
std::string mounted(const std::string& m, const std::string& more_angles = "") {
  return "name: mounted\nangles:\n  t: {}\n  M: " + m + "\n" + more_angles +
         "parameters:\n  p: [a, b]\nmeasurements:\n  y: a*cos(t + M) + b*sin(M)\n";
}

}  // namespace

TEST_CASE("model file: a discrete angle's values", "[symbolic][model_file][mountings]") {
  const Model m = load_model_text(mounted("{values: [0, 90, 22.5]}"), "ok.yaml");
  const auto j = m.find_angle("M");
  REQUIRE(j);
  CHECK(m.discrete_angle() == j);
  CHECK(m.angles[*j].values_deg == std::vector<double>{0, 90, 22.5});
  CHECK(m.angles[*j].values_exact[2] == GiNaC::numeric(45, 2));
  CHECK(m.angles[*j].value_index(450) == std::optional<std::size_t>(1));
  CHECK(!m.angles[*j].value_index(45));
  // One copy of the channel per value, the value substituted exactly.
  REQUIRE(m.channels.size() == 3);
  CHECK(m.channels_per_position() == 1);
  CHECK(m.channels[1].name == "y@M=90");
  CHECK(m.channels[1].base == "y");
  const GiNaC::ex t = angle(m, "t"), a = parameter(m, "a"), b = parameter(m, "b");
  CHECK(!m.channels[1].expression.has(angle(m, "M")));
  for (double tv : {0.3, 1.7, -2.9}) {  // y at M = 90 deg is -a sin(t) + b
    const GiNaC::exmap at{{t, tv}, {a, 0.7}, {b, -1.3}};
    const GiNaC::ex d = GiNaC::evalf((m.channels[1].expression - (-a * GiNaC::sin(t) + b)).subs(at));
    CHECK(std::fabs(GiNaC::ex_to<GiNaC::numeric>(d).to_double()) < 1e-12);
    const GiNaC::ex d0 = GiNaC::evalf((m.channels[0].expression - a * GiNaC::cos(t)).subs(at));
    CHECK(std::fabs(GiNaC::ex_to<GiNaC::numeric>(d0).to_double()) < 1e-12);
  }
  CHECK(m.measures_at(1, 90));
  CHECK(!m.measures_at(1, 0));
}

TEST_CASE("model file: bad values of a discrete angle", "[symbolic][model_file][mountings]") {
  expect_error(mounted("{values: []}"), "angles.M.values", "at least two angles in degrees");
  expect_error(mounted("{values: [0]}"), "angles.M.values", "at least two angles in degrees");
  expect_error(mounted("{values: 90}"), "angles.M.values", "at least two angles in degrees");
  expect_error(mounted("{values: [0, north]}"), "angles.M.values[1]", "expected a rational number of degrees, not 'north'");
  expect_error(mounted("{values: [0, pi]}"), "angles.M.values[1]", "expected a rational number of degrees");
  expect_error(mounted("{values: [0, [90]]}"), "angles.M.values[1]", "expected a single value");
  expect_error(mounted("{values: [0, 90, 360]}"), "angles.M.values[2]", "is given twice (as angles.M.values[0]");
  expect_error(mounted("{values: [0, 90, 90]}"), "angles.M.values[2]", "is given twice");
  expect_error(mounted("{values: [0, 200], range: [0, 180]}"), "angles.M.values[1]", "outside the angle's range");
  expect_error(mounted("{values: [0, 90], fixed: true}"), "angles.M.values", "values are for a program angle");
  expect_error(mounted("{values: [0, 90]}", "  K: {values: [0, 180]}\n"), "angles.K.values",
               "only one angle may have values; 'M' has them already");
  expect_error(mounted("{values: [0, 10, 20, 30, 40, 50, 60, 70, 80]}"), "angles.M.values", "at most 8 values");
  expect_error(mounted("{value: [0, 90]}"), "angles.M.value", "unknown key 'value'");
}

}  // namespace HARMONID_TEST_UNIT
