// First-order expansion in the parameters: hand results, GiNaC's own derivatives on random
// expressions, and the memoized numeric evaluator against evalf.
#include "symbolic/linearize.h"

#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "symbolic/expression.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

const GiNaC::realsymbol x("x"), y("y"), a("a"), t("t");

const std::vector<ex>& params() {
  static const std::vector<ex> p = {x, y};
  return p;
}

bool zero(const ex& e) {
  return e.expand(GiNaC::expand_options::expand_function_args).is_zero();
}

Value eval(const std::string& text) {
  static const Scope s = {{"x", Value::scalar(x)}, {"y", Value::scalar(y)},
                          {"a", Value::scalar(a)}, {"t", Value::scalar(t)}};
  return evaluate_expression(text, s);
}

}  // namespace

TEST_CASE("linearize: hand results", "[symbolic][linearize]") {
  Linearization l = linearize(GiNaC::sin(x) * GiNaC::cos(y) + x * y + a * x + 3, params());
  CHECK(l.known.is_equal(3));
  CHECK(zero(l.coefficients[0] - (1 + a)));
  CHECK(l.coefficients[1].is_zero());
  // 1/sqrt(1 + x^2): no first-order part, so a slightly skewed axis stays a unit vector.
  l = linearize(GiNaC::pow(1 + x * x, GiNaC::numeric(-1, 2)) * (2 + y), params());
  CHECK(l.known.is_equal(2));
  CHECK(l.coefficients[0].is_zero());
  CHECK(l.coefficients[1].is_equal(1));
  l = linearize(GiNaC::cos(t + x) / (1 + y), params());
  CHECK(zero(l.known - GiNaC::cos(t)));
  CHECK(zero(l.coefficients[0] + GiNaC::sin(t)));
  CHECK(zero(l.coefficients[1] + GiNaC::cos(t)));
  CHECK(zero(l.expression(params()) - (GiNaC::cos(t) - x * GiNaC::sin(t) - y * GiNaC::cos(t))));
}

TEST_CASE("linearize: products of rotations against GiNaC derivatives", "[symbolic][linearize]") {
  const Value r = eval("rot([1, 0, 0], x) * rot([0, 1, 0], y) * rot([[-y], [1], [0]], t)");
  const Value skewed = eval("rot([0, 1, 0], t)");
  for (std::size_t i = 0; i < 9; ++i) {
    const Linearization l = linearize(r.entries[i], params());
    // The skewed axis [-y, 1, 0] adds y * d/dn rot(n, t) along x.
    const Linearization tilt = linearize(eval("rot([[-y], [1], [0]], t)").entries[i], params());
    CHECK(zero(l.known - skewed.entries[i]));
    CHECK(zero(tilt.known - skewed.entries[i]));
    const ex le = l.expression(params());
    // Compare against GiNaC's own derivatives at zero.
    const ex d_x = r.entries[i].diff(x).subs(GiNaC::lst{x == 0, y == 0});
    const ex d_y = r.entries[i].diff(y).subs(GiNaC::lst{x == 0, y == 0});
    CHECK(zero(l.coefficients[0] - d_x));
    CHECK(zero(l.coefficients[1] - d_y));
    CHECK(zero(le - l.known - x * d_x - y * d_y));
  }
}

TEST_CASE("linearize: random expressions against GiNaC derivatives", "[symbolic][linearize]") {
  std::mt19937 gen(3);
  std::uniform_int_distribution<int> pick(0, 5), coef(-3, 3);
  auto leaf = [&]() -> ex {
    switch (pick(gen)) {
      case 0: return x;
      case 1: return y;
      case 2: return a;
      case 3: return GiNaC::sin(t);
      case 4: return GiNaC::cos(t);
      default: return coef(gen);
    }
  };
  std::function<ex(int)> random_ex = [&](int depth) -> ex {
    if (depth == 0) return leaf();
    switch (pick(gen)) {
      case 0: return random_ex(depth - 1) + random_ex(depth - 1);
      case 1: return random_ex(depth - 1) * random_ex(depth - 1);
      case 2: return GiNaC::sin(random_ex(depth - 1) + t);
      case 3: return GiNaC::cos(random_ex(depth - 1));
      case 4: return GiNaC::pow(2 + GiNaC::pow(random_ex(depth - 1), 2), -1);
      default: return GiNaC::exp(random_ex(depth - 1)) * random_ex(depth - 1);
    }
  };
  for (int k = 0; k < 40; ++k) {
    const ex e = random_ex(4);
    const Linearization l = linearize(e, params());
    const GiNaC::lst at0{x == 0, y == 0};
    INFO(e);
    INFO(l.known);
    INFO(e.subs(at0));
    CHECK(zero(l.known - e.subs(at0)));
    CHECK(zero(l.coefficients[0] - e.diff(x).subs(at0)));
    CHECK(zero(l.coefficients[1] - e.diff(y).subs(at0)));
  }
}

TEST_CASE("linearize: what has no expansion at zero", "[symbolic][linearize][errors]") {
  CHECK_THROWS_AS(linearize(GiNaC::sqrt(x), params()), NotLinearizable);
  CHECK_THROWS_AS(linearize(1 / (x + y), params()), NotLinearizable);
  CHECK_THROWS_AS(linearize(GiNaC::pow(a, x), params()), NotLinearizable);
  CHECK_NOTHROW(linearize(GiNaC::pow(x, 2) * a, params()));
}

TEST_CASE("evaluate_double agrees with evalf", "[symbolic][linearize]") {
  const Value r = eval("rot([x, y, 1], t) * rot([1, a, 0], x*y) * [1, 2, 3]");
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 10; ++k) {
    const double vx = u(gen), vy = u(gen), va = u(gen), vt = u(gen);
    const SymbolValues v = {{x, vx}, {y, vy}, {a, va}, {t, vt}};
    const GiNaC::exmap m = {{x, vx}, {y, vy}, {a, va}, {t, vt}};
    for (const ex& e : r.entries) {
      const double want = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
      CHECK(evaluate_double(e, v) == Approx(want).margin(1e-12));
    }
  }
  CHECK_THROWS_AS(evaluate_double(x + a, {{x, 1.0}}), std::domain_error);
}

// One compiled form evaluated at many points, as the numeric checks use it: random
// expressions with shared subexpressions (the same GiNaC object in several places), every
// function it knows, powers and pi, each point against GiNaC's own evalf.
TEST_CASE("CompiledExpression: one compilation, many points, against evalf", "[symbolic][linearize]") {
  std::mt19937 gen(11);
  std::uniform_int_distribution<int> pick(0, 6), coef(-3, 3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const std::vector<ex> symbols = {t, a, x, y};
  for (int k = 0; k < 30; ++k) {
    std::vector<ex> made = {x, y, a, t, GiNaC::Pi};
    const auto some = [&] { return made[std::uniform_int_distribution<std::size_t>(0, made.size() - 1)(gen)]; };
    for (int n = 0; n < 12; ++n) {
      const ex p = some(), q = some();
      switch (pick(gen)) {
        case 0: made.push_back(p + q + coef(gen)); break;
        case 1: made.push_back(p * q * coef(gen)); break;
        case 2: made.push_back(GiNaC::sin(p) - GiNaC::cos(q)); break;
        case 3: made.push_back(GiNaC::tan(p / 4) * GiNaC::exp(q / 3)); break;
        case 4: made.push_back(GiNaC::abs(p) + GiNaC::pow(q, 2)); break;
        case 5: made.push_back(GiNaC::pow(2 + GiNaC::pow(p, 2), -1) * q); break;
        default: made.push_back(GiNaC::pow(p, 3) - p * q); break;
      }
    }
    const ex e = made.back() + made[made.size() - 2] * made[made.size() - 3];
    INFO(e);
    const CompiledExpression f(e, symbols);
    for (int point = 0; point < 5; ++point) {
      const std::vector<double> v = {u(gen), u(gen), u(gen), u(gen)};
      const GiNaC::exmap m = {{t, v[0]}, {a, v[1]}, {x, v[2]}, {y, v[3]}};
      const double want = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
      CHECK(f(v) == Approx(want).epsilon(1e-11).margin(1e-11));
      CHECK(f(v) == evaluate_double(e, {{t, v[0]}, {a, v[1]}, {x, v[2]}, {y, v[3]}}));
    }
  }
  CHECK(CompiledExpression(ex(5), symbols)({0, 0, 0, 0}) == 5);
  CHECK(CompiledExpression(x, symbols)({0, 0, 2.5, 0}) == 2.5);
  CHECK_THROWS_AS(CompiledExpression(x + a, {x}), std::domain_error);
  CHECK_THROWS_AS(CompiledExpression(GiNaC::log(x), {x}), std::domain_error);
}

}  // namespace HARMONID_TEST_UNIT
