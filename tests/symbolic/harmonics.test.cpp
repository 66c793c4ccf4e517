#include "symbolic/harmonics.h"

#include <catch2/catch.hpp>

#include <random>

#include "symbolic/expression.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

struct Angles {
  GiNaC::realsymbol a{"a"}, b{"b"}, k{"k"};
  std::vector<ex> list() const { return {a, b}; }
  std::vector<std::string> names() const { return {"a", "b"}; }
  Scope scope() const {
    return {{"a", Value::scalar(a)}, {"b", Value::scalar(b)}, {"k", Value::scalar(k)}};
  }
  TrigPoly form(const std::string& text) const {
    return to_trig_poly(evaluate_expression(text, scope()).entries[0], list(), names());
  }
  ex expr(const std::string& text) const { return evaluate_expression(text, scope()).entries[0]; }
};

// The form's expression and the original agree at random points.
double max_difference(const Angles& s, const std::string& text, std::mt19937& gen) {
  const ex original = s.expr(text);
  const ex back = to_expression(s.form(text), s.list());
  std::uniform_real_distribution<double> u(-3, 3);
  double worst = 0;
  for (int i = 0; i < 5; ++i) {
    GiNaC::exmap pt{{s.a, u(gen)}, {s.b, u(gen)}, {s.k, u(gen)}};
    const double x = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(original.subs(pt))).to_double();
    const double y = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(back.subs(pt))).to_double();
    worst = std::max(worst, std::fabs(x - y) / std::max(1.0, std::fabs(x)));
  }
  return worst;
}

}  // namespace

TEST_CASE("basis ordering follows 1, sin t, cos t, sin 2t, ...", "[symbolic][harmonics]") {
  CHECK(harmonic_rank(0) < harmonic_rank(-1));
  CHECK(harmonic_rank(-1) < harmonic_rank(1));
  CHECK(harmonic_rank(1) < harmonic_rank(-2));
  HarmonicKeyLess less;
  CHECK(less({0, 1}, {-1, 0}));
  CHECK_FALSE(less({-1, 0}, {0, 1}));
}

TEST_CASE("fixed examples of the normal form", "[symbolic][harmonics]") {
  Angles s;
  SECTION("powers: sin^3 a = (3 sin a - sin 3a)/4") {
    const TrigPoly p = s.form("sin(a)^3");
    REQUIRE(p.terms.size() == 2);
    CHECK(p.terms.at({-1, 0}).is_equal(GiNaC::numeric(3, 4)));
    CHECK(p.terms.at({-3, 0}).is_equal(GiNaC::numeric(-1, 4)));
  }
  SECTION("a phase shift: sin(b - pi/3) = sin(b)/2 - sqrt(3)/2 cos(b)") {
    const TrigPoly p = s.form("sin(b - pi/3)");
    REQUIRE(p.terms.size() == 2);
    CHECK(p.terms.at({0, -1}).is_equal(GiNaC::numeric(1, 2)));
    CHECK((p.terms.at({0, 1}) + GiNaC::sqrt(ex(3)) / 2).expand().is_zero());
  }
  SECTION("a product of two angles stays a product") {
    const TrigPoly p = s.form("-sin(a)*sin(b)");
    REQUIRE(p.terms.size() == 1);
    CHECK(p.terms.at({-1, -1}).is_equal(-1));
  }
  SECTION("sin(a + b) by the addition formula") {
    const TrigPoly p = s.form("sin(a + b)");
    REQUIRE(p.terms.size() == 2);
    CHECK(p.terms.at({-1, 1}).is_equal(1));
    CHECK(p.terms.at({1, -1}).is_equal(1));
  }
  SECTION("identities cancel exactly") {
    CHECK(s.form("cos(a)^2 + sin(a)^2 - 1").is_zero());
    CHECK(s.form("sin(2*a) - 2*sin(a)*cos(a)").is_zero());
    CHECK(s.form("cos(a - b) - cos(a)*cos(b) - sin(a)*sin(b)").is_zero());
  }
  SECTION("constants stay in the coefficients") {
    const TrigPoly p = s.form("k^2*cos(2*a) + k");
    CHECK(p.terms.at({0, 0}).is_equal(s.k));
    CHECK((p.terms.at({2, 0}) - s.k * s.k).expand().is_zero());
  }
  SECTION("the mean square of the basis") {
    CHECK(mean_square({0, 0}) == 1);
    CHECK(mean_square({0, 3}) == GiNaC::numeric(1, 2));
    CHECK(mean_square({-1, 2}) == GiNaC::numeric(1, 4));
  }
}

TEST_CASE("what is not a trigonometric polynomial is rejected", "[symbolic][harmonics]") {
  Angles s;
  CHECK_THROWS_WITH(s.form("a^2"), Catch::Contains("depends on a not through sin/cos"));
  CHECK_THROWS_WITH(s.form("a*sin(a)"), Catch::Contains("not through sin/cos"));
  CHECK_THROWS_WITH(s.form("tan(a)"), Catch::Contains("not through sin/cos: tan(a)"));
  CHECK_THROWS_WITH(s.form("exp(b)"), Catch::Contains("not through sin/cos"));
  CHECK_THROWS_WITH(s.form("1/cos(a)"), Catch::Contains("not through sin/cos"));
  CHECK_THROWS_WITH(s.form("sin(a/2)"), Catch::Contains("non-integer harmonic of a"));
  CHECK_THROWS_WITH(s.form("sin(k*a)"), Catch::Contains("not a fixed integer"));
  CHECK_THROWS_WITH(s.form("sin(a^2)"), Catch::Contains("not linear in a"));
  Limits tight;
  tight.max_harmonic = 10;
  CHECK_THROWS_WITH(to_trig_poly(s.expr("cos(11*a)"), s.list(), s.names(), tight),
                    Catch::Contains("exceeds the limit"));
}

TEST_CASE("the normal form equals the expression at random points", "[symbolic][harmonics]") {
  Angles s;
  std::mt19937 gen(7);
  const std::vector<std::string> examples = {
      "sin(a)^3*cos(2*b)",        "(sin(a) + k*cos(b))^4",     "sin(a - pi/3)*cos(a + b)^2",
      "k*sin(3*a - 2*b + 1)",     "cos(a)^5 - sin(b)^2*k^3",   "sin(2*a)*sin(3*a)*sin(5*b)",
      "(1 + cos(a))*(1 - cos(a))", "sin(a + 30*deg)*cos(b - 45*deg)"};
  for (const auto& e : examples) {
    INFO(e);
    CHECK(max_difference(s, e, gen) < 1e-12);
  }
  // Random products and sums of factors.
  std::uniform_int_distribution<int> k(0, 3), pick(0, 3);
  const std::vector<std::string> f = {"sin", "cos"};
  for (int n = 0; n < 40; ++n) {
    std::string e;
    for (int t = 0; t < 3; ++t) {
      std::string term = std::to_string(k(gen) + 1);
      for (int m = 0; m < 3; ++m)
        term += "*" + f[pick(gen) % 2] + "(" + std::to_string(k(gen)) + "*a - " +
                std::to_string(k(gen)) + "*b + " + std::to_string(k(gen)) + ")";
      e += (t ? " + " : "") + term;
    }
    INFO(e);
    CHECK(max_difference(s, e, gen) < 1e-12);
  }
}

}  // namespace HARMONID_TEST_UNIT
