#include "numeric/least_squares.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "fixtures/models.h"
#include "numeric/rank.h"
#include "reports/estimate.h"
#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

std::size_t param(const std::string& name) { return *seed_model().find_parameter(name); }

std::vector<numeric::Position> grid(const std::vector<double>& a1, const std::vector<double>& a2) {
  std::vector<numeric::Position> out;
  for (double y : a2)
    for (double x : a1) out.push_back({numeric::radians(x), numeric::radians(y)});
  return out;
}

const std::vector<numeric::Position>& grid_3x6() {
  static const auto g = grid({0, 120, 240}, {0, 60, 120, 180, 240, 300});
  return g;
}

numeric::Estimator seed_estimator(double azimuth, const std::vector<std::string>& omit = {}) {
  numeric::EstimatorOptions o;
  o.omit = omit;
  return numeric::make_estimator(seed_model(), grid_3x6(), std::vector<double>(18, 1.0),
                                 {{"A", azimuth}}, o);
}

Eigen::MatrixXd random_matrix(std::mt19937& gen, int rows, int cols) {
  std::normal_distribution<double> n;
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = n(gen);
  return m;
}

}  // namespace

TEST_CASE("full-rank weighted least squares equals the normal equations",
          "[numeric][least_squares]") {
  std::mt19937 gen(7);
  const Eigen::MatrixXd m = random_matrix(gen, 12, 4);
  Eigen::VectorXd w(12), y(12);
  std::uniform_real_distribution<double> u(0.5, 4);
  for (int i = 0; i < 12; ++i) {
    w(i) = u(gen);
    y(i) = u(gen);
  }
  const numeric::LeastSquares ls = numeric::least_squares(m, w);
  const Eigen::MatrixXd normal = m.transpose() * w.asDiagonal() * m;
  const Eigen::VectorXd direct = normal.ldlt().solve(m.transpose() * w.asDiagonal() * y);
  CHECK(ls.rank == 4);
  CHECK((ls.solve(y) - direct).norm() <= 1e-12 * direct.norm());
  CHECK((ls.covariance - normal.inverse()).norm() <= 1e-12 * normal.inverse().norm());
  CHECK(ls.weighted_rss(y, direct) ==
        Approx((w.array() * (y - m * direct).array().square()).sum()).epsilon(1e-12));
}

TEST_CASE("rank-deficient least squares estimates the estimable functionals",
          "[numeric][least_squares]") {
  std::mt19937 gen(11);
  Eigen::MatrixXd m = random_matrix(gen, 10, 4);
  m.col(3) = 2 * m.col(1);  // x1 and x3 enter only as x1 + 2 x3
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(10);
  const numeric::LeastSquares ls = numeric::least_squares(m, w);
  CHECK(ls.rank == 3);
  CHECK(ls.identifiable == numeric::numeric_rank(m).identifiable);
  CHECK(ls.identifiable == std::vector<bool>{true, false, true, false});
  Eigen::VectorXd x(4);
  x << 1, -2, 3, 0.25;
  const Eigen::VectorXd xh = ls.solve(m * x);
  CHECK(xh(0) == Approx(1).epsilon(1e-12));
  CHECK(xh(2) == Approx(3).epsilon(1e-12));
  CHECK(xh(1) + 2 * xh(3) == Approx(x(1) + 2 * x(3)).epsilon(1e-12));
  CHECK(ls.estimable(Eigen::Vector4d(0, 1, 0, 2)));
  CHECK(ls.estimable(Eigen::Vector4d(5, 1, -1, 2)));
  CHECK_FALSE(ls.estimable(Eigen::Vector4d(0, 1, 0, 0)));
  CHECK_FALSE(ls.estimable(Eigen::Vector4d(0, 2, 0, 1)));
  // The variance of the estimable x1 + 2 x3 is that of the one column it makes.
  const Eigen::Vector4d c(0, 1, 0, 2);
  Eigen::MatrixXd merged(10, 3);
  merged << m.col(0), m.col(1), m.col(2);
  const Eigen::MatrixXd inv = (merged.transpose() * merged).inverse();
  CHECK(c.dot(ls.covariance * c) == Approx(inv(1, 1)).epsilon(1e-10));
}

TEST_CASE("least squares does not depend on the units of the parameters",
          "[numeric][least_squares]") {
  std::mt19937 gen(3);
  Eigen::MatrixXd m = random_matrix(gen, 8, 3);
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(8);
  Eigen::VectorXd y(8);
  for (int i = 0; i < 8; ++i) y(i) = static_cast<double>(i) - 3.5;
  const numeric::LeastSquares a = numeric::least_squares(m, w);
  m.col(1) *= 1e-9;  // the same parameter in a unit 1e9 times larger
  const numeric::LeastSquares b = numeric::least_squares(m, w);
  CHECK(b.rank == 3);
  CHECK(b.solve(y)(1) * 1e-9 == Approx(a.solve(y)(1)).epsilon(1e-9));
  CHECK(b.solve(y)(0) == Approx(a.solve(y)(0)).epsilon(1e-9));
  CHECK(b.condition_number == Approx(a.condition_number).epsilon(1e-9));
}

TEST_CASE("the seed's estimator at A = 90 deg: eight parameters, each unbiased",
          "[numeric][least_squares]") {
  const numeric::Estimator e = seed_estimator(90);
  CHECK(e.all.rank == 8);
  CHECK(e.kept.size() == 10);
  for (const char* name : {"w0", "wX", "wY", "wZ", "wYZ", "er1", "PsiX", "PsiZ"})
    CHECK(e.targets[param(name)].kind == numeric::Target::kParameter);
  CHECK(e.targets[param("er3")].kind == numeric::Target::kNone);
  CHECK(e.targets[param("gP")].kind == numeric::Target::kNone);
  CHECK(e.combinations.empty());
}

TEST_CASE("at A = 60 deg with er3 and gP left out, w0 and wY measure the identifiable combinations",
          "[numeric][least_squares]") {
  const numeric::Estimator e = seed_estimator(60, {"er3", "gP"});
  const double un = e.constants.at("U_N");
  CHECK(e.all.rank == 8);
  CHECK(e.reduced.rank == 8);
  CHECK(e.omitted_confounded);
  CHECK(e.omitted == std::vector<std::size_t>{param("er3"), param("gP")});
  const numeric::Target& w0 = e.targets[param("w0")];
  const numeric::Target& wy = e.targets[param("wY")];
  REQUIRE(w0.kind == numeric::Target::kCombination);
  REQUIRE(wy.kind == numeric::Target::kCombination);
  // seed-model.md: only w0 - U_N cos(A) gP and wY + U_N cos(A) er3 are identifiable.
  CHECK(w0.functional(param("w0")) == 1);
  CHECK(w0.functional(param("gP")) == Approx(-un * 0.5).epsilon(1e-12));
  CHECK(wy.functional(param("er3")) == Approx(un * 0.5).epsilon(1e-12));
  CHECK(reports::target_text(e, param("w0")) == "w0 - U_N/2*gP");
  CHECK(reports::target_text(e, param("wY")) == "wY + U_N/2*er3");
  // The symbolic target is what the program's estimator measures: the rows of G_K M.
  const Eigen::MatrixXd gm = e.reduced.gain * e.full;
  for (std::size_t j = 0; j < e.kept.size(); ++j) {
    const std::size_t k = e.kept[j];
    CHECK((gm.row(static_cast<Eigen::Index>(j)).transpose() - e.targets[k].functional).norm() <=
          1e-9);
  }
  CHECK(e.targets[param("er3")].kind == numeric::Target::kNone);
}

TEST_CASE("leaving out an identifiable parameter biases by the program only",
          "[numeric][least_squares]") {
  const numeric::Estimator e = seed_estimator(90, {"er1"});
  CHECK_FALSE(e.omitted_confounded);
  CHECK(e.targets[param("w0")].kind == numeric::Target::kProgram);
  CHECK(reports::target_text(e, param("w0")).empty());
}

TEST_CASE("fixed angles come from --fix or the program, never both differently",
          "[numeric][least_squares]") {
  numeric::Program p;
  p.file = "P.csv";
  CHECK(numeric::fixed_angle_values(seed_model(), p, {{"A", 90}}) ==
        std::map<std::string, double>{{"A", 90}});
  p.fixed_deg["A"] = 60;
  CHECK(numeric::fixed_angle_values(seed_model(), p, {}) ==
        std::map<std::string, double>{{"A", 60}});
  CHECK(numeric::fixed_angle_values(seed_model(), p, {{"A", 60}}).at("A") == 60);
  CHECK_THROWS_WITH(numeric::fixed_angle_values(seed_model(), p, {{"A", 90}}),
                    Catch::EndsWith(".yaml: " "--fix A: --fix A=90 contradicts the program P.csv, where A = 60"));
  p.fixed_deg.clear();
  CHECK_THROWS_WITH(
      numeric::fixed_angle_values(seed_model(), p, {}),
      "P.csv: the fixed angle A has no value: give --fix A=DEG, or a column A in the program");
  CHECK_THROWS_WITH(numeric::fixed_angle_values(seed_model(), p, {{"alpha1", 0}, {"A", 90}}),
                    Catch::EndsWith(".yaml: " "--fix alpha1: 'alpha1' is a program angle: its values come from the program"));
  CHECK_THROWS_WITH(numeric::fixed_angle_values(seed_model(), p, {{"B", 0}}),
                    Catch::EndsWith(".yaml: " "--fix B: 'B' is not an angle of the model dtg-horizontal-stand"));
  CHECK_THROWS_WITH(
      numeric::parameter_indices(seed_model(), {"w0", "nope"}, "--omit"),
      Catch::EndsWith(".yaml: " "--omit nope: 'nope' is not a parameter or group of the model dtg-horizontal-stand"));
  CHECK(numeric::parameter_indices(seed_model(), {"gamma", "er1"}, "--omit").size() == 5);
}

}  // namespace HARMONID_TEST_UNIT
