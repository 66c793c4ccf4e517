#include "symbolic/expression.h"

#include <catch2/catch.hpp>
#include <string>

#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

namespace {

using harmonid::ExpressionError;
using harmonid::symbolic::evaluate_expression;
using harmonid::symbolic::Limits;
using harmonid::symbolic::Scope;
using harmonid::symbolic::Value;

const GiNaC::realsymbol& sym_x() {
  static const GiNaC::realsymbol x("x");
  return x;
}
const GiNaC::realsymbol& sym_y() {
  static const GiNaC::realsymbol y("y");
  return y;
}

// A 2x3 matrix A, a 3x2 matrix B, a row r (1x3), a column c (3x1) with distinct
// symbolic entries, so that a product in the wrong order gives a different result.
Value matrix(std::size_t rows, std::size_t cols, const std::string& prefix) {
  Value v{rows, cols, {}};
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      v.entries.push_back(GiNaC::realsymbol(prefix + std::to_string(i) + std::to_string(j)));
  return v;
}

const Scope& scope() {
  static const Scope s = {
      {"x", Value::scalar(sym_x())}, {"y", Value::scalar(sym_y())}, {"A", matrix(2, 3, "a")},
      {"B", matrix(3, 2, "b")},      {"r", matrix(1, 3, "r")},      {"c", matrix(3, 1, "c")},
  };
  return s;
}

Value eval(const std::string& text, const Limits& limits = {}) {
  return evaluate_expression(text, scope(), limits);
}

GiNaC::ex scalar(const std::string& text) {
  const Value v = eval(text);
  REQUIRE(v.is_scalar());
  REQUIRE(v.entries.size() == 1);
  return v.entries[0];
}

bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

bool same(const Value& a, const Value& b) {
  if (a.rows != b.rows || a.cols != b.cols || a.entries.size() != b.entries.size()) return false;
  for (std::size_t i = 0; i < a.entries.size(); ++i)
    if (!same(a.entries[i], b.entries[i])) return false;
  return true;
}

// The plain matrix product, to compare against.
Value product(const Value& a, const Value& b) {
  Value out{a.rows, b.cols, {}};
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t j = 0; j < b.cols; ++j) {
      GiNaC::ex s = 0;
      for (std::size_t k = 0; k < a.cols; ++k) s += a.at(i, k) * b.at(k, j);
      out.entries.push_back(s);
    }
  return out;
}

// Requires evaluating `text` to fail at the 1-based `column` with a message holding
// `fragment`.
void check_error(const std::string& text, int column, const std::string& fragment,
                 const Limits& limits = {}) {
  INFO("expression: " << text);
  try {
    evaluate_expression(text, scope(), limits);
    FAIL("no ExpressionError");
  } catch (const ExpressionError& e) {
    INFO("message: " << e.what());
    CHECK(e.column() == column);
    CHECK_THAT(e.what(), Catch::Contains(fragment));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("numbers are exact rationals", "[symbolic][expression]") {
  CHECK(scalar("7.29e-5").is_equal(GiNaC::numeric(729, 10000000)));
  CHECK(scalar("15.041067").is_equal(GiNaC::numeric(15041067, 1000000)));
  CHECK(scalar("1/2").is_equal(GiNaC::numeric(1, 2)));
  CHECK(scalar("0.5").is_equal(GiNaC::numeric(1, 2)));
  CHECK(scalar(".25").is_equal(GiNaC::numeric(1, 4)));
  CHECK(scalar("5.").is_equal(GiNaC::numeric(5)));
  CHECK(scalar("1e3").is_equal(GiNaC::numeric(1000)));
  CHECK(scalar("2.50E+2").is_equal(GiNaC::numeric(250)));
  CHECK(scalar("007").is_equal(GiNaC::numeric(7)));
  CHECK(scalar("0.000").is_zero());
  CHECK(scalar("1e-30").is_equal(GiNaC::pow(GiNaC::numeric(10), -30)));
  // Not a floating-point value: 0.1 + 0.2 is exactly 0.3.
  CHECK(scalar("0.1 + 0.2 - 0.3").is_zero());
}

TEST_CASE("pi and deg are exact", "[symbolic][expression]") {
  CHECK(scalar("pi").is_equal(GiNaC::Pi));
  CHECK(same(scalar("deg"), GiNaC::Pi / 180));
  CHECK(same(scalar("180*deg"), GiNaC::Pi));
  CHECK(same(scalar("55.75*deg"), GiNaC::numeric(223, 720) * GiNaC::Pi));
  CHECK(scalar("sin(90*deg)").is_equal(1));
  CHECK(scalar("cos(pi)").is_equal(-1));
}

TEST_CASE("operator precedence and associativity", "[symbolic][expression]") {
  const GiNaC::ex x = sym_x(), y = sym_y();
  CHECK(same(scalar("-x^2"), -GiNaC::pow(x, 2)));
  CHECK(scalar("-2^2").is_equal(-4));
  CHECK(scalar("(-2)^2").is_equal(4));
  CHECK(scalar("2^3^2").is_equal(512));  // right-associative: 2^(3^2)
  CHECK(scalar("(2^3)^2").is_equal(64));
  CHECK(scalar("2^-1").is_equal(GiNaC::numeric(1, 2)));
  CHECK(scalar("2^-2^2").is_equal(GiNaC::numeric(1, 16)));
  CHECK(scalar("2+3*4").is_equal(14));
  CHECK(scalar("(2+3)*4").is_equal(20));
  CHECK(scalar("8/2/2").is_equal(2));  // left-associative
  CHECK(scalar("8-2-2").is_equal(4));
  CHECK(scalar("2*3^2").is_equal(18));
  CHECK(scalar("--3").is_equal(3));
  CHECK(scalar("+3").is_equal(3));
  CHECK(same(scalar("x - -y"), x + y));
  CHECK(same(scalar("x*y/2"), x * y / 2));
  CHECK(same(scalar("x/2*y"), x * y / 2));
  CHECK(same(scalar("sin(2*x)/2"), GiNaC::sin(2 * x) / 2));
  CHECK(same(scalar("x^(1/2)"), GiNaC::sqrt(x)));
  CHECK(same(scalar(" x\t+ y "), x + y));
}

TEST_CASE("functions", "[symbolic][expression]") {
  const GiNaC::ex x = sym_x();
  CHECK(same(scalar("sin(x)"), GiNaC::sin(x)));
  CHECK(same(scalar("cos(x)"), GiNaC::cos(x)));
  CHECK(same(scalar("tan(x)"), GiNaC::tan(x)));
  CHECK(same(scalar("exp(x)"), GiNaC::exp(x)));
  CHECK(same(scalar("sqrt(x)"), GiNaC::sqrt(x)));
  CHECK(scalar("sqrt(4)").is_equal(2));
  CHECK(same(scalar("sin(cos(x))"), GiNaC::sin(GiNaC::cos(x))));
}

TEST_CASE("matrix products are taken in the order written", "[symbolic][expression]") {
  const Value& a = scope().at("A");
  const Value& b = scope().at("B");
  const Value& r = scope().at("r");
  const Value& c = scope().at("c");

  const Value ab = eval("A*B");
  CHECK(ab.rows == 2);
  CHECK(ab.cols == 2);
  CHECK(same(ab, product(a, b)));

  const Value ba = eval("B*A");
  CHECK(ba.rows == 3);
  CHECK(ba.cols == 3);
  CHECK(same(ba, product(b, a)));

  const Value abc = eval("A*B*A*c");  // ((A*B)*A)*c
  CHECK(abc.rows == 2);
  CHECK(abc.cols == 1);
  CHECK(same(abc, product(product(product(a, b), a), c)));

  const Value cr = eval("c*r");
  CHECK(cr.rows == 3);
  CHECK(cr.cols == 3);
  CHECK(same(cr, product(c, r)));
}

TEST_CASE("a 1x1 result is a scalar", "[symbolic][expression]") {
  const Value rc = eval("r*c");
  CHECK(rc.is_scalar());
  CHECK(same(rc.entries[0], product(scope().at("r"), scope().at("c")).entries[0]));
  // A 1x1 product combines with scalars and may be used where a scalar is required.
  const Value s = eval("sin(r*c) + x^(r*c - r*c + 2)");
  CHECK(s.is_scalar());
  CHECK(eval("hcat(x)").is_scalar());
  CHECK(eval("vcat(r*c)").is_scalar());
}

TEST_CASE("scalars times matrices, sums, negation and division", "[symbolic][expression]") {
  const Value& a = scope().at("A");
  const Value twice = eval("2*A");
  REQUIRE(twice.rows == 2);
  REQUIRE(twice.cols == 3);
  for (std::size_t i = 0; i < a.entries.size(); ++i)
    CHECK(same(twice.entries[i], 2 * a.entries[i]));
  CHECK(same(eval("A*2"), twice));
  CHECK(same(eval("A + A"), twice));
  CHECK(same(eval("A - A + A"), a));
  CHECK(same(eval("-A + 2*A"), a));
  CHECK(same(eval("(2*A)/2"), a));
  CHECK(same(eval("x*A*y"), eval("A*(x*y)")));
}

TEST_CASE("hcat and vcat", "[symbolic][expression]") {
  const Value& a = scope().at("A");
  const Value h = eval("hcat(A, A, A)");
  REQUIRE(h.rows == 2);
  REQUIRE(h.cols == 9);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 9; ++j) CHECK(h.at(i, j).is_equal(a.at(i, j % 3)));

  const Value v = eval("vcat(A, r)");
  REQUIRE(v.rows == 3);
  REQUIRE(v.cols == 3);
  CHECK(v.at(1, 2).is_equal(a.at(1, 2)));
  CHECK(v.at(2, 0).is_equal(scope().at("r").at(0, 0)));

  const Value row = eval("hcat(1, x, 3)");
  REQUIRE(row.rows == 1);
  REQUIRE(row.cols == 3);
  CHECK(row.at(0, 1).is_equal(sym_x()));
  const Value col = eval("vcat(1, x, 3)");
  REQUIRE(col.rows == 3);
  REQUIRE(col.cols == 1);
  CHECK(col.at(2, 0).is_equal(3));

  // Blocks multiply like the matrices they join: [r r] [c; c] = 2 r c.
  const Value hv = eval("hcat(r, r)*vcat(c, c)");
  CHECK(hv.is_scalar());
  CHECK(same(hv.entries[0], 2 * product(scope().at("r"), scope().at("c")).entries[0]));
  CHECK(same(eval("hcat(A, 2*A)*vcat(c, c)"), eval("3*A*c")));
}

TEST_CASE("unknown names and functions", "[symbolic][expression]") {
  check_error("x + foo", 5, "unknown name 'foo'");
  check_error("foo(x)", 1, "unknown function 'foo'");
  // The function is reported, not its argument.
  check_error("2*bar(zzz)", 3, "unknown function 'bar'");
  check_error("x(2)", 1, "'x' is not a function");
  check_error("pi(2)", 1, "'pi' is not a function");
  check_error("Sin(x)", 1, "unknown function 'Sin'");
  check_error("PI", 1, "unknown name 'PI'");
}

TEST_CASE("a function name without parentheses", "[symbolic][expression]") {
  check_error("sin", 1, "'sin' is a function");
  check_error("2*cos + 1", 3, "'cos' is a function");
  check_error("x*hcat", 3, "'hcat' is a function");
  check_error("sqrt x", 1, "'sqrt' is a function");
}

TEST_CASE("function arguments", "[symbolic][expression]") {
  check_error("sin()", 5, "needs an argument");
  check_error("sin(x, y)", 1, "takes one argument");
  check_error("cos(A)", 5, "cos() of a 2x3 matrix");
  check_error("cos(1 + A)", 7, "cannot add a 1x1 and a 2x3");
  check_error("sin(x", 6, "expected ',' or ')'");
  check_error("sqrt(-4)", 6, "not real");
  check_error("(-8)^(1/3)", 5, "not real");
  check_error("tan(pi/2)", 1, "cannot evaluate");
}

TEST_CASE("dimension mismatches", "[symbolic][expression]") {
  check_error("A + B", 3, "cannot add a 2x3 and a 3x2");
  check_error("A - x", 3, "cannot subtract a 2x3 and a 1x1");
  check_error("x + c", 3, "cannot add");
  check_error("A*A", 2, "cannot multiply a 2x3 by a 2x3");
  check_error("x + B*B", 6, "cannot multiply a 3x2 by a 3x2");
  check_error("r*r", 2, "cannot multiply a 1x3 by a 1x3");
  check_error("hcat(A, c)", 9, "hcat: block 2 has 3 rows, the first has 2");
  check_error("hcat(x, x, c)", 12, "block 3");
  check_error("vcat(A, c)", 9, "vcat: block 2 has 1 columns, the first has 3");
  check_error("vcat(r, r, B)", 12, "block 3");
  check_error("A^2", 2, "cannot raise a 2x3 matrix to a power");
  check_error("x^c", 2, "an exponent must be a scalar");
}

TEST_CASE("division", "[symbolic][expression]") {
  check_error("x / A", 3, "cannot divide by a 2x3 matrix");
  check_error("1/r", 2, "cannot divide by a 1x3 matrix");
  check_error("1/0", 2, "division by zero");
  check_error("x + x/(y - y)", 6, "division by zero");
  check_error("A/0.0", 2, "division by zero");
  check_error("0^-1", 2, "division by zero");
  CHECK(scalar("0/x").is_zero());
}

TEST_CASE("0^0 is undefined", "[symbolic][expression]") {
  check_error("0^0", 2, "0^0 is undefined");
  check_error("1 + (x - x)^0", 12, "0^0 is undefined");
  CHECK(scalar("0^1").is_zero());
  CHECK(scalar("x^0").is_equal(1));
}

TEST_CASE("exponents are limited", "[symbolic][expression]") {
  const Limits defaults;
  const int max = defaults.max_exponent;
  CHECK(same(scalar("x^" + std::to_string(max)), GiNaC::pow(sym_x(), max)));
  CHECK(same(scalar("x^-" + std::to_string(max)), GiNaC::pow(sym_x(), -max)));
  check_error("x^" + std::to_string(max + 1), 2, "exceeds the limit of " + std::to_string(max));
  check_error("x^-" + std::to_string(max + 1), 2, "exceeds the limit");
  check_error("x^(1/" + std::to_string(max + 1) + ")", 2, "exceeds the limit");
  // Exponents that merge beyond the limit.
  check_error("(x^200)^2", 8, "exceeds the limit");
  check_error("x^200*x^200", 6, "exceeds the limit");
  check_error("x^200/x^-200", 6, "exceeds the limit");

  Limits small;
  small.max_exponent = 3;
  CHECK_NOTHROW(eval("x^3", small));
  check_error("x^4", 2, "exceeds the limit of 3", small);
  check_error("(1 + x)^2^2", 8, "exceeds the limit of 3", small);
}

TEST_CASE("exact numbers are kept to a bounded size", "[symbolic][expression]") {
  CHECK(scalar("(2^256)^4").is_equal(GiNaC::pow(GiNaC::numeric(2), 1024)));
  check_error("((2^256)^256)^256", 9, "too large");
  check_error("(2^250)^250*(2^250)^250", 12, "too large");
  check_error("(2^250)^250*x*(2^250)^250", 14, "too large");
  check_error("1e1001", 1, "out of range");
  check_error("1e-1001", 1, "out of range");
  check_error(std::string(401, '9'), 1, "too long");
}

TEST_CASE("nesting is limited", "[symbolic][expression]") {
  const Limits defaults;
  const int max = defaults.max_depth;
  const auto nested = [](int n) {
    return std::string(static_cast<std::size_t>(n), '(') + "x" +
           std::string(static_cast<std::size_t>(n), ')');
  };
  CHECK(scalar(nested(max)).is_equal(sym_x()));
  check_error(nested(max + 1), max + 1, "nested too deeply (more than " + std::to_string(max));
  // Far deeper than any stack would allow without the limit.
  check_error(nested(40000), max + 1, "nested too deeply");
  check_error(std::string(90000, '-') + "x", max + 1, "nested too deeply");

  Limits small;
  small.max_depth = 2;
  CHECK_NOTHROW(eval("sin(cos(x))", small));
  CHECK_NOTHROW(eval("((x))", small));
  check_error("sin(sin(sin(x)))", 9, "nested too deeply", small);
  check_error("(((x)))", 3, "nested too deeply", small);
  check_error("hcat(1, vcat(2, sin(x)))", 17, "nested too deeply", small);
  check_error("---x", 3, "nested too deeply", small);
}

TEST_CASE("the length of an expression is limited", "[symbolic][expression]") {
  Limits small;
  small.max_length = 10;
  CHECK_NOTHROW(eval("1+1+1+1+1", small));
  check_error("1+1+1+1+1+1", 1, "longer than 10 characters", small);
}

TEST_CASE("empty expressions", "[symbolic][expression]") {
  check_error("", 1, "empty expression");
  check_error("   ", 1, "empty expression");
  check_error(" \t\n ", 1, "empty expression");
}

TEST_CASE("stray characters and incomplete expressions", "[symbolic][expression]") {
  check_error("x $ y", 3, "unexpected character '$'");
  check_error("x = 1", 3, "unexpected character '='");
  check_error("x)", 2, "unexpected ')'");
  check_error("(x", 3, "expected ')'");
  check_error("x +", 4, "unexpected end of expression");
  check_error("x y", 3, "unexpected 'y'");
  check_error("2x", 2, "unexpected 'x'");
  check_error("1.2.3", 4, "unexpected '.3'");
  check_error(".", 1, "unexpected '.'");
  check_error("x,y", 2, "unexpected ','");
  check_error("*x", 1, "unexpected '*'");
  check_error("x*/y", 3, "unexpected '/'");
  check_error("()", 2, "unexpected ')'");
  check_error("{x}", 1, "unexpected character '{'");
  check_error("]", 1, "unexpected ']'");
}

TEST_CASE("non-ASCII and control characters", "[symbolic][expression]") {
  check_error("x + \xce\xb1", 5, "non-ASCII character");  // Greek alpha in UTF-8
  check_error("\xc2\xb2", 1, "non-ASCII character");
  check_error("x\x01", 2, "control character");
  check_error("x\x7f", 2, "control character");
}

TEST_CASE("identifiers and reserved names", "[symbolic][expression]") {
  using harmonid::symbolic::is_identifier;
  using harmonid::symbolic::is_reserved_name;
  CHECK(is_identifier("alpha1"));
  CHECK(is_identifier("_x"));
  CHECK(is_identifier("U_N"));
  CHECK_FALSE(is_identifier(""));
  CHECK_FALSE(is_identifier("1a"));
  CHECK_FALSE(is_identifier("a-b"));
  CHECK_FALSE(is_identifier("a b"));
  CHECK_FALSE(is_identifier("\xce\xb1"));
  for (const char* name : {"sin", "cos", "tan", "sqrt", "exp", "hcat", "vcat", "pi", "deg"})
    CHECK(is_reserved_name(name));
  CHECK_FALSE(is_reserved_name("x"));
  CHECK_FALSE(is_reserved_name("Pi"));
}

}  // namespace HARMONID_TEST_UNIT
