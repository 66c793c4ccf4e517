#include "numeric/rank.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "fixtures/models.h"
#include "numeric/evaluator.h"
#include "symbolic/analysis.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

TEST_CASE("rank decisions do not depend on units", "[numeric][rank]") {
  symbolic::AnalysisOptions o;
  o.fix["A"] = 90;
  const symbolic::Analysis a = symbolic::analyze(testing::seed_model(), o);
  std::vector<numeric::Position> pos;
  for (double x : {0.0, 120.0, 240.0})
    for (double y : {0.0, 60.0, 120.0, 180.0, 240.0, 300.0})
      pos.push_back({numeric::radians(x), numeric::radians(y)});
  auto values = testing::seed_model().constant_values();
  const numeric::RankResult deg_h = numeric::numeric_rank(numeric::Evaluator(a.problem, values).matrix(pos));
  // The Earth rate in rad/s instead of deg/h.
  const double k = 7.292115e-5 / 15.041067;
  values["U_N"] *= k;
  values["U_L"] *= k;
  values["Omega"] *= k;
  const numeric::RankResult rad_s = numeric::numeric_rank(numeric::Evaluator(a.problem, values).matrix(pos));
  CHECK(deg_h.rank == 8);
  CHECK(rad_s.rank == 8);
  CHECK(deg_h.identifiable == rad_s.identifiable);
  CHECK(rad_s.condition_number == Approx(deg_h.condition_number).epsilon(1e-9));
}

TEST_CASE("rank, null space and near-singularity of small matrices", "[numeric][rank]") {
  Eigen::MatrixXd m(3, 3);
  m << 1, 2, 0, 2, 4, 0, 0, 0, 5;
  const auto r = numeric::numeric_rank(m);
  CHECK(r.rank == 2);
  CHECK(r.identifiable == std::vector<bool>{false, false, true});
  CHECK(r.null_space.cols() == 1);
  Eigen::MatrixXd n(2, 2);
  n << 1, 1, 1, 1 + 1e-10;
  const auto s = numeric::numeric_rank(n);
  CHECK(s.rank == 2);
  CHECK(s.near_singular);
}

TEST_CASE("a column within its entries' rounding bounds is zero, never rescaled",
          "[numeric][rank]") {
  // Column 0: cos(t); column 1: residues of a regressor that vanishes exactly, far below the
  // rounding bound of its entries (their terms are of order 1).
  const int n = 8;
  Eigen::MatrixXd m(n, 2), bound(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    m(i, 0) = std::cos(t);
    m(i, 1) = 1e-17 * std::sin(t + 0.3);
    bound(i, 0) = 1e-15;
    bound(i, 1) = 1e-15;
  }
  const auto r = numeric::numeric_rank(m, bound);
  CHECK(r.rank == 1);
  CHECK(r.zero_column == std::vector<bool>{false, true});
  CHECK(r.identifiable == std::vector<bool>{true, false});
  CHECK(r.scale(1) == 1);
  REQUIRE(r.null_space.cols() == 1);
  CHECK(std::fabs(r.null_space(1, 0)) == Approx(1));
  // Without the bounds the residues are data: scaled to unit norm they read as a perfect
  // regressor (condition number 1), which is what the bounds prevent.
  const auto blind = numeric::numeric_rank(m);
  CHECK(blind.rank == 2);
  CHECK(blind.condition_number < 2);
}

TEST_CASE("a column whose rounding could explain what identifies it is near-singular",
          "[numeric][rank]") {
  // Column 1 is 1e-13 sin(t): above the bound of its entries (1e-14, from terms of order 1),
  // orthogonal to column 0, so its scaled column is perfect; but a seventh of it may be
  // rounding: rho = |b_1| std_1 = |b_1| / |m_1|.
  const int n = 8;
  Eigen::MatrixXd m(n, 2), bound(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    m(i, 0) = std::cos(t);
    m(i, 1) = 1e-13 * std::sin(t);
    bound(i, 0) = 1e-14 * std::fabs(m(i, 0)) + 1e-16;
    bound(i, 1) = 1e-14;
  }
  const auto r = numeric::numeric_rank(m, bound);
  CHECK(r.rank == 2);
  CHECK(r.identifiable == std::vector<bool>{true, true});
  CHECK(r.near_singular_column == std::vector<bool>{false, true});
  CHECK(r.near_singular);
  CHECK(r.rounding_ratio(1) == Approx(bound.col(1).norm() / m.col(1).norm()).epsilon(1e-9));
  CHECK(r.rounding_ratio(0) < 1e-12);
  // std_1 = 1 / |m_1| = 1 / (1e-13 sqrt(n/2)).
  CHECK(r.std_of(1) == Approx(1 / (1e-13 * std::sqrt(n / 2.0))).epsilon(1e-9));
  // A column within rounding of the span of another: c = a + 1e-13 b, with |b| of order 1.
  Eigen::MatrixXd k(n, 2), kb(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    k(i, 0) = std::cos(t);
    k(i, 1) = std::cos(t) + 1e-13 * std::sin(t);
    kb(i, 0) = kb(i, 1) = 1e-15;
  }
  const auto s = numeric::numeric_rank(k, kb);
  CHECK(s.near_singular_column == std::vector<bool>{true, true});
}

TEST_CASE("independent blocks: the same rank, singular values and null space as the whole",
          "[numeric][rank]") {
  // Three channels with their own parameters, rows interleaved, one block rank deficient
  // (its third column the sum of the first two) and one zero column.
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const int rows = 30;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, 10);
  for (int i = 0; i < rows; ++i) {
    const int ch = i % 3;
    if (ch == 0)
      for (int j : {0, 1, 2}) m(i, j) = u(gen);
    if (ch == 1) {
      m(i, 3) = u(gen);
      m(i, 4) = 1e3 * u(gen);  // another unit
      m(i, 5) = m(i, 3) + 1e-3 * m(i, 4);
    }
    if (ch == 2)
      for (int j : {6, 7, 8}) m(i, j) = u(gen);
  }
  const auto r = numeric::numeric_rank(m);
  CHECK(r.blocks == 3);
  CHECK(r.rank == 8);
  CHECK(r.identifiable ==
        std::vector<bool>{true, true, true, false, false, false, true, true, true, false});
  REQUIRE(r.null_space.cols() == 2);
  CHECK((r.null_space.transpose() * r.null_space - Eigen::MatrixXd::Identity(2, 2)).norm() < 1e-12);
  CHECK((m * r.scale.asDiagonal() * r.null_space).norm() < 1e-12);
  // Against one SVD of the whole column-scaled matrix.
  Eigen::MatrixXd scaled = m;
  for (int j = 0; j < 9; ++j) scaled.col(j).normalize();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
  REQUIRE(r.singular_values.size() == s.size());
  for (Eigen::Index i = 0; i < 8; ++i) CHECK(r.singular_values(i) == Approx(s(i)).epsilon(1e-12));
  // The kept part reproduces the matrix: M D = U_r S_r V_r^T.
  const auto l = numeric::numeric_rank(m, Eigen::MatrixXd(), true);
  CHECK((l.left_basis * l.kept.asDiagonal() * l.row_basis.transpose() - m * l.scale.asDiagonal()).norm() <
        1e-12);
}

TEST_CASE("a singular value near the tolerance leaves the rank open", "[numeric][rank]") {
  Eigen::MatrixXd m(4, 2);
  m << 1, 1, 1, 1, 1, 1, 1, 1;
  m(0, 1) += 1e-14;  // 2.5e-15 after scaling: near 4 eps sigma_max
  const auto r = numeric::numeric_rank(m);
  CHECK(r.rank_min == 1);
  CHECK(r.rank_max == 2);
  Eigen::MatrixXd k(4, 2);
  k << 1, 0, 0, 1, 1, 1, 1, -1;
  const auto s = numeric::numeric_rank(k);
  CHECK(s.rank == 2);
  CHECK(s.rank_min == 2);
  CHECK(s.rank_max == 2);
}

TEST_CASE("null and column bases in the matrix's own coordinates", "[numeric][rank]") {
  Eigen::MatrixXd a(2, 3);
  a << 1, 1e3, 0, 2, 2e3, 0;  // x0 + 1000 x1 = 0, and x2 free
  const Eigen::MatrixXd n = numeric::null_basis(a);
  REQUIRE(n.cols() == 2);
  CHECK((a * n).norm() < 1e-10);
  CHECK((n.transpose() * n - Eigen::MatrixXd::Identity(2, 2)).norm() < 1e-12);
  const Eigen::MatrixXd c = numeric::column_basis(a);
  REQUIRE(c.cols() == 1);
  CHECK(std::fabs(c.col(0).dot(Eigen::Vector2d(1, 2).normalized())) == Approx(1));
}

}  // namespace HARMONID_TEST_UNIT
