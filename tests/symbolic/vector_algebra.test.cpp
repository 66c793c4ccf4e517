// The vector algebra of the model language: hand results, identities on symbolic vectors,
// and numeric evaluation at random points against an independent rotation (Eigen).
#include "symbolic/vector_algebra.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <random>

#include "symbolic/errors.h"
#include "symbolic/expression.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using harmonid::ExpressionError;
using GiNaC::ex;

namespace {

const GiNaC::realsymbol t("t"), A("A"), a1("a1"), a2("a2"), a3("a3"), b1("b1"), b2("b2"),
    b3("b3"), x("x");

const Scope& scope() {
  static const Scope s = {
      {"t", Value::scalar(t)},   {"A", Value::scalar(A)}, {"x", Value::scalar(x)},
      {"a", column({a1, a2, a3})}, {"b", column({b1, b2, b3})},
      {"M", Value{2, 3, {1, 2, 3, 4, 5, 6}}},
  };
  return s;
}

Value eval(const std::string& text) { return evaluate_expression(text, scope()); }

// Entrywise equality, with sin(A)^2 = 1 - cos(A)^2.
bool equal(const Value& v, const Value& w) {
  if (v.rows != w.rows || v.cols != w.cols) return false;
  for (std::size_t i = 0; i < v.entries.size(); ++i) {
    const ex d = (v.entries[i] - w.entries[i])
                     .expand()
                     .subs(GiNaC::pow(GiNaC::sin(A), 2) == 1 - GiNaC::pow(GiNaC::cos(A), 2),
                           GiNaC::subs_options::algebraic)
                     .expand();
    if (!d.is_zero()) return false;
  }
  return true;
}

// The message and 1-based column of the error `text` raises.
std::pair<std::string, int> error_of(const std::string& text) {
  try {
    eval(text);
  } catch (const ExpressionError& e) {
    return {e.what(), e.column()};
  }
  return {"", 0};
}

double num(const ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
}

}  // namespace

TEST_CASE("rot: hand results, right-handed", "[symbolic][vector_algebra]") {
  const ex c = GiNaC::cos(t), s = GiNaC::sin(t);
  CHECK(equal(eval("rot([0, 0, 1], t)"), Value{3, 3, {c, -s, 0, s, c, 0, 0, 0, 1}}));
  CHECK(equal(eval("rot([[1], [0], [0]], t)"), Value{3, 3, {1, 0, 0, 0, c, -s, 0, s, c}}));
  CHECK(equal(eval("rot([0, 1, 0], t)"), Value{3, 3, {c, 0, s, 0, 1, 0, -s, 0, c}}));
  // A quarter turn about z takes x to y (right-handed).
  CHECK(equal(eval("rot([0, 0, 1], pi/2) * [1, 0, 0]"), column({0, 1, 0})));
  // The axis is normalized: its length does not matter.
  CHECK(equal(eval("rot([0, 0, 5], t)"), eval("rot([0, 0, 1], t)")));
  // sin^2 + cos^2 = 1 is used: an axis of unit length written in sines needs no root.
  const Value r = eval("rot([sin(A), cos(A), 0], t)");
  for (const ex& e : r.entries) CHECK_FALSE(e.has(GiNaC::pow(GiNaC::wild(), GiNaC::numeric(-1, 2))));
  CHECK(equal(eval("rot([sin(A), cos(A), 0], t) * [sin(A), cos(A), 0]"),
              column({GiNaC::sin(A), GiNaC::cos(A), 0})));
}

TEST_CASE("rot: orthogonal, fixes its axis, agrees with Eigen at random points",
          "[symbolic][vector_algebra]") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const Value r = eval("rot(a, t)");
  for (int k = 0; k < 20; ++k) {
    const double x1 = u(gen), x2 = u(gen), x3 = u(gen), th = 3 * u(gen);
    const GiNaC::exmap at = {{a1, x1}, {a2, x2}, {a3, x3}, {t, th}};
    const Eigen::Matrix3d e = Eigen::AngleAxisd(th, Eigen::Vector3d(x1, x2, x3).normalized()).matrix();
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) CHECK(num(r.at(i, j), at) == Approx(e(i, j)).margin(1e-12));
  }
  // Exactly orthogonal with a symbolic axis: R^T R = I after normalization.
  const Value rtr = eval("transpose(rot(a, t)) * rot(a, t)");
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const ex e = GiNaC::normal(rtr.at(i, j).expand().subs(
          GiNaC::pow(GiNaC::sin(t), 2) == 1 - GiNaC::pow(GiNaC::cos(t), 2)));
      CHECK(GiNaC::normal(e.expand()).is_equal(i == j ? 1 : 0));
    }
}

TEST_CASE("cross, dot, skew: hand results and identities", "[symbolic][vector_algebra]") {
  CHECK(equal(eval("cross([1, 0, 0], [0, 1, 0])"), column({0, 0, 1})));
  CHECK(equal(eval("cross([0, 1, 0], [1, 0, 0])"), column({0, 0, -1})));
  CHECK(equal(eval("dot([1, 2, 3], [4, 5, 6])"), Value::scalar(32)));
  CHECK(equal(eval("dot(a, cross(a, b))"), Value::scalar(0)));
  CHECK(equal(eval("dot(b, cross(a, b))"), Value::scalar(0)));
  CHECK(equal(eval("skew(a) * b"), eval("cross(a, b)")));
  CHECK(equal(eval("transpose(skew(a))"), eval("-skew(a)")));
  // Row vectors are accepted; results are columns.
  CHECK(equal(eval("cross([[1, 0, 0]], [0, 1, 0])"), column({0, 0, 1})));
  CHECK(equal(eval("dot(transpose(a), b)"), eval("transpose(a) * b")));
}

TEST_CASE("transpose, eye, col, row, entry and list literals", "[symbolic][vector_algebra]") {
  CHECK(equal(eval("transpose(M)"), Value{3, 2, {1, 4, 2, 5, 3, 6}}));
  CHECK(equal(eval("eye(2)"), Value{2, 2, {1, 0, 0, 1}}));
  CHECK(equal(eval("eye(3) * a"), eval("a")));
  CHECK(equal(eval("col(M, 2)"), column({2, 5})));
  CHECK(equal(eval("row(M, 2)"), Value{1, 3, {4, 5, 6}}));
  CHECK(equal(eval("entry(M, 2, 3)"), Value::scalar(6)));
  CHECK(equal(eval("entry(a, 3)"), Value::scalar(a3)));
  CHECK(equal(eval("entry(row(M, 1), 2)"), Value::scalar(2)));
  CHECK(equal(eval("[x, 2*x, 3]"), column({x, 2 * x, 3})));
  CHECK(equal(eval("[[x], [2*x], [3]]"), column({x, 2 * x, 3})));
  CHECK(equal(eval("[[1, 2], [3, 4]] * [1, 1]"), column({3, 7})));
  CHECK(equal(eval("[1, 2, 3] + a"), column({1 + a1, 2 + a2, 3 + a3})));
  CHECK(eval("[[1, 2, 3]]").rows == 1);
}

TEST_CASE("vector algebra: shape errors name the place", "[symbolic][vector_algebra][errors]") {
  auto e = error_of("rot([1, 2], t)");
  CHECK(e.first == "rot: the axis must be a 3-vector, not a 2x1 matrix");
  CHECK(e.second == 5);
  e = error_of("rot(a, a)");
  CHECK(e.first == "rot: the angle must be a scalar, not a 3x1 matrix");
  CHECK(e.second == 8);
  CHECK(error_of("rot([0, 0, 0], t)").first == "rot: the axis is the zero vector");
  CHECK(error_of("rot(a)").first == "rot() takes an axis and an angle: rot(axis, angle)");
  CHECK(error_of("cross(M, a)").first ==
        "cross: the first argument must be a 3-vector, not a 2x3 matrix");
  CHECK(error_of("dot([1, 2], a)").first == "dot: the vectors have 2 and 3 entries");
  e = error_of("col(M, 4)");
  CHECK(e.first == "col: column 4 is out of range: a 2x3 matrix has 3");
  CHECK(e.second == 8);
  CHECK(error_of("entry(M, 0, 1)").first == "entry: row must be a positive integer (1-based)");
  CHECK(error_of("entry(M, 1)").first ==
        "entry: a 2x3 matrix needs a row and a column: entry(M, i, j)");
  CHECK(error_of("row(M, x)").first == "row: row must be a positive integer (1-based)");
  CHECK(error_of("eye(0)").first == "eye: the size must be a positive integer");
  CHECK(error_of("eye(1000)").first == "eye: matrix too large");
  CHECK(error_of("skew(M)").first == "skew: the argument must be a 3-vector, not a 2x3 matrix");
  CHECK(error_of("[]").first == "an empty list is not a matrix");
  CHECK(error_of("[[1, 2], [3]]").first == "row 2 has 1 entries, row 1 has 2");
  CHECK(error_of("[1, [2]]").first == "mixes rows and single entries: write every row as a list");
  CHECK(error_of("[[1], 2]").first == "mixes rows and single entries: write every row as a list");
  CHECK(error_of("[a, 1]").first == "an entry of a list must be a scalar, not a 3x1 matrix");
  CHECK(error_of("[1, 2").first == "expected ',' or ']'");
  CHECK(error_of("rot").first == "'rot' is a function: write rot(...)");
  CHECK(is_reserved_name("entry"));
}

TEST_CASE("cross, dot, skew, transpose, col, row, entry at random points (Eigen)",
          "[symbolic][vector_algebra]") {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Value c = eval("cross(a, b)");
  const Value d = eval("dot(a, b)");
  const Value k = eval("skew(a) * skew(b)");
  const Value tr = eval("transpose(rot(a, x) * skew(b))");
  const Value r = eval("row(rot(a, x), 2)");
  const Value q = eval("col(rot(a, x), 3)");
  const Value e = eval("entry(rot(a, x), 3, 1)");
  for (int n = 0; n < 20; ++n) {
    const Eigen::Vector3d va(u(gen), u(gen), u(gen)), vb(u(gen), u(gen), u(gen));
    const double th = u(gen);
    const GiNaC::exmap at = {{a1, va(0)}, {a2, va(1)}, {a3, va(2)},
                             {b1, vb(0)}, {b2, vb(1)}, {b3, vb(2)}, {x, th}};
    auto hat = [](const Eigen::Vector3d& v) {
      Eigen::Matrix3d m;
      m << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
      return m;
    };
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(th, va.normalized()).matrix();
    const Eigen::Vector3d cross_ab = va.cross(vb);
    const Eigen::Matrix3d kk = hat(va) * hat(vb);
    const Eigen::Matrix3d tt = (rot * hat(vb)).transpose();
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(num(c.entries[i], at) == Approx(cross_ab(i)).margin(1e-12));
      CHECK(num(r.entries[i], at) == Approx(rot(1, i)).margin(1e-12));
      CHECK(num(q.entries[i], at) == Approx(rot(i, 2)).margin(1e-12));
      for (std::size_t j = 0; j < 3; ++j) {
        CHECK(num(k.at(i, j), at) == Approx(kk(i, j)).margin(1e-11));
        CHECK(num(tr.at(i, j), at) == Approx(tt(i, j)).margin(1e-11));
      }
    }
    CHECK(num(d.entries[0], at) == Approx(va.dot(vb)).margin(1e-12));
    CHECK(num(e.entries[0], at) == Approx(rot(2, 0)).margin(1e-12));
  }
}

}  // namespace HARMONID_TEST_UNIT
