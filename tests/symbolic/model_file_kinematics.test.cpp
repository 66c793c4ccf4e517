// Model files with stand kinematics: `linearize`, `typical`, flat YAML vectors, and the
// place of shape errors (file:line:column).
#include <catch2/catch.hpp>

#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using harmonid::InputError;

namespace {

const std::string head = R"(name: k
angles:
  t: {}
parameters:
  e: [x, y]
)";

std::string error_of(const std::string& text) {
  try {
    load_model_text(text, "k.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("model file: linearize and typical", "[symbolic][model_file][kinematic]") {
  const Model m = load_model_text(head + R"(linearize: true
typical: {e: 0.01}
definitions:
  n: [0, 0, 1]
  R: rot([[-y], [1], [0]], t) * rot(n, x)
measurements:
  c: dot(col(R, 1), [1, 0, 0]) + x*y
)",
                                  "k.yaml");
  REQUIRE(m.linearize);
  CHECK(*m.parameters[0].typical == 0.01);
  CHECK(*m.parameters[1].typical == 0.01);
  const auto& ch = m.channels[0];
  const GiNaC::ex t = m.angles[0].symbol, x = m.parameters[0].symbol, y = m.parameters[1].symbol;
  // R e1 = rot(a, t) (cos x, sin x, 0) with a = (-y, 1, 0)/|a|; its first entry is
  // (cos t + (1 - cos t) y^2/|a|^2) cos x - (1 - cos t) y/|a|^2 sin x: no first-order part.
  CHECK((ch.expression - GiNaC::cos(t)).expand().is_zero());
  CHECK_FALSE((ch.exact - ch.expression).expand().is_zero());
}

TEST_CASE("model file: kinematic errors name the place", "[symbolic][model_file][kinematic][errors]") {
  CHECK(error_of(head + "measurements:\n  c: dot(rot([1, 2], t), x)\n") ==
        "k.yaml:7:14: measurements.c: rot: the axis must be a 3-vector, not a 2x1 matrix");
  CHECK(error_of(head + "definitions:\n  v: [1, 2]\nmeasurements:\n  c: x*entry(v, 3)\n") ==
        "k.yaml:9:17: measurements.c: entry: index 3 is out of range: a 2x1 matrix has 2");
  CHECK(error_of(head + "typical: {x: 1}\nmeasurements:\n  c: x\n") ==
        "k.yaml:6:10: typical: 'typical' sizes the terms that linearization drops: it needs "
        "'linearize: true'");
  CHECK(error_of(head + "linearize: true\ntypical: {z: 1}\nmeasurements:\n  c: x\n") ==
        "k.yaml:7:11: typical.z: 'z' is neither a parameter group nor a parameter");
  CHECK(error_of(head + "linearize: true\ntypical: {x: -1}\nmeasurements:\n  c: x\n") ==
        "k.yaml:7:14: typical.x: a typical magnitude must be positive");
  CHECK(error_of(head + "linearize: true\nmeasurements:\n  c: sqrt(x)*cos(t)\n") ==
        "k.yaml:8:6: measurements.c: cannot linearize: not differentiable where the parameters "
        "are zero: sqrt(x)");
  // Without linearize, products of parameters are rejected as before.
  CHECK_THAT(error_of(head + "measurements:\n  c: x*y\n"),
             Catch::Matchers::StartsWith("k.yaml:7:6: measurements.c:") &&
                 Catch::Matchers::Contains("enters non-linearly"));
}

}  // namespace HARMONID_TEST_UNIT
