#include "symbolic/canonical.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>

#include "symbolic/printing.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

std::string ginac_text(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// Fresh symbols of the same names, created in the same order: GiNaC's order of their terms
// follows hash values that change with every set (and with addresses), ours does not.
struct Fresh {
  GiNaC::realsymbol A{"A"}, U_N{"U_N"}, U_L{"U_L"}, x{"x"}, y{"y"};
};

}  // namespace

TEST_CASE("printed order does not follow GiNaC's hash order", "[symbolic][canonical]") {
  std::set<std::string> ginac, ours, latexish;
  for (int i = 0; i < 40; ++i) {
    Fresh s;
    const ex e = s.U_N * GiNaC::cos(s.A) - s.U_L * GiNaC::sin(s.A) + 2 * s.x * s.y - s.y +
                 (s.U_L - s.U_N) / (s.x - s.y) + GiNaC::sin(s.A - GiNaC::Pi / 4);
    ginac.insert(ginac_text(e));
    ours.insert(to_model_syntax(e));
  }
  // The test means something only if GiNaC's own order did vary.
  CHECK(ginac.size() > 1);
  REQUIRE(ours.size() == 1);
  CHECK(*ours.begin() ==
        "U_N*cos(A) - U_L*sin(A) + 2*x*y - y + sin(A - pi/4) - (U_N - U_L)/(x - y)");
}

TEST_CASE("sums: higher degree first, declaration order, a positive term in front",
          "[symbolic][canonical]") {
  Fresh s;
  CHECK(to_model_syntax(1 - GiNaC::cos(s.A)) == "1 - cos(A)");
  CHECK(to_model_syntax(s.A - GiNaC::Pi / 4) == "A - pi/4");
  CHECK(to_model_syntax(s.x * s.x + 1) == "x^2 + 1");
  CHECK(to_model_syntax(s.y - s.x) == "y - x");
  CHECK(to_model_syntax(-s.x - s.y) == "-x - y");
  CHECK(to_model_syntax(s.U_L + s.U_N) == "U_N + U_L");  // U_N was created first
  CHECK(to_model_syntax(s.x * s.y * s.y + s.x * s.x * s.y) == "x^2*y + x*y^2");
}

TEST_CASE("products: sums made primitive with a positive leading term", "[symbolic][canonical]") {
  Fresh s;
  const ex a = (s.U_L - s.U_N) / (s.x - s.y);
  const ex b = (s.U_N - s.U_L) / (s.y - s.x);
  REQUIRE((a - b).is_zero());
  CHECK(to_model_syntax(a) == to_model_syntax(b));
  CHECK(to_model_syntax(a) == "-(U_N - U_L)/(x - y)");
  // Content to the coefficient: (2x + 2y)*U_N is 2*U_N*(x + y).
  const ex c = GiNaC::mul(GiNaC::add(2 * s.x, 2 * s.y), s.U_N);
  CHECK(to_model_syntax(c) == "2*U_N*(x + y)");
  CHECK(to_model_syntax(GiNaC::pow(s.y - s.x, 2)) == "(x - y)^2");
  CHECK(to_model_syntax(GiNaC::pow(s.y - s.x, 3)) == "-(x - y)^3");
  CHECK(to_model_syntax(s.U_N * GiNaC::cos(s.A) * s.x) == "U_N*x*cos(A)");
  CHECK(to_model_syntax(GiNaC::sqrt(ex(2)) * s.x / 2) == "sqrt(2)*x/2");
}

TEST_CASE("unit_normal picks one of the proportional polynomials", "[symbolic][canonical]") {
  Fresh s;
  const ex f = s.U_N - 2 * s.U_L;
  CHECK(unit_normal(f).is_equal(unit_normal(-3 * f)));
  CHECK(to_model_syntax(unit_normal(-f / 7)) == "U_N - 2*U_L");
  CHECK(unit_normal(-4 * s.U_L).is_equal(s.U_L));
}

TEST_CASE("canonical_compare is a total order independent of hashes", "[symbolic][canonical]") {
  for (int i = 0; i < 10; ++i) {
    Fresh s;
    std::vector<ex> v = {s.y, GiNaC::sin(s.x), s.x + s.y, 3, s.x * s.y, GiNaC::pow(s.x, 2), s.x, GiNaC::Pi};
    std::sort(v.begin(), v.end(), CanonicalLess());
    std::vector<std::string> names;
    for (const ex& e : v) names.push_back(to_model_syntax(e));
    CHECK(names == std::vector<std::string>{"3", "pi", "x", "y", "sin(x)", "x^2", "x*y", "x + y"});
    for (const ex& a : v)
      for (const ex& b : v) CHECK((canonical_compare(a, b) == 0) == a.is_equal(b));
  }
}

TEST_CASE("floating-point sums and products do not depend on the operands' order",
          "[symbolic][canonical]") {
  std::vector<double> v = {1e16, 1.0, -1e16, 3.5, 1e-3, -2.25, 7e15};
  const double s = sum_in_order(v), p = product_in_order(v);
  std::sort(v.begin(), v.end());
  do {
    const double s2 = sum_in_order(v), p2 = product_in_order(v);
    REQUIRE(std::memcmp(&s, &s2, sizeof s) == 0);
    REQUIRE(std::memcmp(&p, &p2, sizeof p) == 0);
  } while (std::next_permutation(v.begin(), v.end()));
  CHECK(std::isnan(sum_in_order({1.0, NAN, 2.0})));
}

}  // namespace HARMONID_TEST_UNIT
