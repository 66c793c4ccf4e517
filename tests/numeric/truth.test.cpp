#include "numeric/truth.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "fixtures/models.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

std::size_t param(const std::string& name) { return *seed_model().find_parameter(name); }

// The message of the InputError that parsing `text` throws ("" when none).
std::string error_of(const std::string& text) {
  try {
    numeric::parse_truth(text, "T.yaml", seed_model());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("truth files give values by parameter or group, the rest 0", "[numeric][truth]") {
  const numeric::Truth t = numeric::parse_truth(
      "w: [0.5, 0.2, -0.3, 0.1, 0.05]\ner1: 1e-3\ngP: pi/1000  # an expression\nPsiX: -2\n",
      "T.yaml", seed_model());
  CHECK(t.values[param("w0")] == 0.5);
  CHECK(t.values[param("wYZ")] == 0.05);
  CHECK(t.values[param("er1")] == 1e-3);
  CHECK(t.values[param("gP")] == Approx(M_PI / 1000).epsilon(1e-15));
  CHECK(t.values[param("PsiX")] == -2);
  CHECK(t.values[param("er3")] == 0);
  CHECK(t.defaulted(seed_model()) == std::vector<std::string>{"er3", "PsiZ"});
  CHECK(t.file == "T.yaml");
}

TEST_CASE("a complete truth file defaults nothing", "[numeric][truth]") {
  const numeric::Truth t = numeric::read_truth_file(
      std::string(HARMONID_TEST_MODELS) + "/truth/dtg-horizontal-stand.yaml", seed_model());
  CHECK(t.defaulted(seed_model()).empty());
  for (double v : t.values) CHECK(v != 0);
}

TEST_CASE("bad truth files name the file, the key and the line and column", "[numeric][truth]") {
  CHECK(error_of("w0: 1\nbogus: 2\n") ==
        "T.yaml:2:1: bogus: 'bogus' is not a parameter or group of dtg-horizontal-stand "
        "(parameters: w0, wX, wY, wZ, wYZ, er1, er3, gP, PsiX, PsiZ)");
  CHECK(error_of("w0: 1\nwX: fast\n") ==
        "T.yaml:2:5: wX: 'fast' is not a number: unknown name 'fast'");
  CHECK(error_of("w0:\n") == "T.yaml:1:1: w0: expected a number, found none");
  CHECK(error_of("w0: [1, 2]\n") == "T.yaml:1:5: w0: expected a number, not a list or mapping");
  CHECK(error_of("w0: 1\nw0: 2\n") == "T.yaml:2:1: w0: 'w0' is given twice (also by 'w0')");
  CHECK(error_of("w: [1, 2, 3, 4, 5]\nwY: 2\n") ==
        "T.yaml:2:1: wY: 'wY' is given twice (also by 'w[2]')");
  CHECK(error_of("gamma: [1, 2]\n") ==
        "T.yaml:1:8: gamma: the group 'gamma' takes a list of 5 values, one per member");
  CHECK(error_of("w: [1, 2, ~, 4, 5]\n") == "T.yaml:1:11: w[2]: expected a number, found none");
  CHECK(error_of("w: [1, 2, x, 4, 5]\n") ==
        "T.yaml:1:11: w[2]: 'x' is not a number: unknown name 'x'");
  CHECK(error_of("[1, 2]\n") ==
        "T.yaml:1:1: a truth file is a YAML mapping of parameter names to true values");
  CHECK(error_of("") == "T.yaml: a truth file is a YAML mapping of parameter names to true values");
  CHECK(error_of("w0: 1/0\n").rfind("T.yaml:1:5: w0: ", 0) == 0);
  CHECK(error_of("w0: [1\n").rfind("T.yaml:", 0) == 0);
  CHECK_THROWS_AS(numeric::read_truth_file("/nonexistent/T.yaml", seed_model()), InputError);
}

}  // namespace HARMONID_TEST_UNIT
