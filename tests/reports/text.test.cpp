#include "reports/text.h"

#include <catch2/catch.hpp>

#include "numeric/checks.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

// One angle, one block, one hidden direction (p1 - p0) and one identifiable combination
// (p0 + p1).
const char* kOneBlock = R"(name: one-block
angles:
  t: {}
parameters:
  p: [p0, p1, p2]
measurements:
  y: p0 + p1 + p2*(1 + sin(t))
)";

// b needs a single value: its only harmonic is carried by p2 alone.
const char* kSingleValue = R"(name: single-value
angles:
  a: {}
  b: {}
parameters:
  p: [p0, p1, p2]
measurements:
  y: p0*cos(a) + p1*sin(a) + p2*cos(b)
)";

std::string text_of(const char* model) {
  const symbolic::Model m = symbolic::load_model_text(model, "m.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::NumericChecks checks = numeric::check_analysis(a, m.constant_values());
  return reports::analysis_text(a, &checks);
}

}  // namespace

TEST_CASE("text: singular forms for one block, direction, combination", "[reports][text]") {
  const std::string t = text_of(kOneBlock);
  INFO(t);
  CHECK(t.find("Blocks by frequency separation in t (1 block)\n") != std::string::npos);
  CHECK(t.find("  hidden direction (a basis of the null space):\n    -p0 + p1\n") != std::string::npos);
  CHECK(t.find("  identifiable combination of the unidentifiable parameters:\n    p0 + p1\n") !=
        std::string::npos);
  // One program angle: no "through" list, and no double space where it would stand.
  CHECK(t.find("at least 2: the terms of y carry 2 functions of t alone (through 1, sin(t); "
               "parameters p0, p1, p2)") != std::string::npos);
  CHECK(t.find("2 values suffice: exact rank 2") != std::string::npos);
  CHECK(t.find("null space: 1 direction, max") != std::string::npos);
  CHECK(t.find("identifiable combinations: 1 combination, max") != std::string::npos);
  CHECK(t.find("with 1 value instead of 2") != std::string::npos);
  CHECK(t.find("Verdict: 1 of 3 parameters identifiable") != std::string::npos);
  for (const char* wrong : {"1 blocks", "1 directions", "1 combinations", "1 values", "  carry"})
    CHECK(t.find(wrong) == std::string::npos);
}

TEST_CASE("text: one value suffices", "[reports][text]") {
  const std::string t = text_of(kSingleValue);
  INFO(t);
  CHECK(t.find("  b: 1 (proved minimal)\n    1 value suffices: exact rank 3 with b = ") != std::string::npos);
  CHECK(t.find("1 values") == std::string::npos);
}

}  // namespace HARMONID_TEST_UNIT
