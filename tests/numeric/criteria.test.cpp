#include "numeric/criteria.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "symbolic/errors.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using numeric::CriterionKind;

namespace {

Eigen::MatrixXd random_spd(std::mt19937& gen, int n) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n + 2);
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) a(i, j) = g(gen);
  return a * a.transpose() / n;
}

numeric::Criterion random_criterion(std::mt19937& gen, CriterionKind k, int r) {
  numeric::Criterion c;
  c.kind = k;
  c.dimension = static_cast<std::size_t>(r);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (int i = 0; i < r; ++i)
    if (k == CriterionKind::D || i % 2 == 0) c.interest.push_back(i);
  c.scale.resize(static_cast<Eigen::Index>(c.interest.size()));
  for (Eigen::Index i = 0; i < c.scale.size(); ++i) c.scale(i) = u(gen);
  return c;
}

}  // namespace

TEST_CASE("bound matrices are supergradients: tr(G M) = u(M) and u(N) <= tr(G N)",
          "[numeric][criteria][property]") {
  std::mt19937 gen(5);
  for (CriterionKind k : {CriterionKind::D, CriterionKind::Ds, CriterionKind::A, CriterionKind::E,
                          CriterionKind::Minimax}) {
    for (int trial = 0; trial < 20; ++trial) {
      const int r = 3 + trial % 4;
      const numeric::Criterion c = random_criterion(gen, k, r);
      const Eigen::MatrixXd m = random_spd(gen, r);
      const Eigen::MatrixXd g = numeric::bound_matrix(c, m);
      const double u = numeric::utility(c, m);
      CHECK((g * m).trace() == Approx(u).epsilon(1e-9));
      for (int k2 = 0; k2 < 5; ++k2) {
        const Eigen::MatrixXd n = random_spd(gen, r);
        CHECK(numeric::utility(c, n) <= (g * n).trace() * (1 + 1e-12));
      }
    }
  }
}

TEST_CASE("criterion values follow their utilities", "[numeric][criteria]") {
  std::mt19937 gen(8);
  for (CriterionKind k : {CriterionKind::D, CriterionKind::Ds, CriterionKind::A, CriterionKind::E,
                          CriterionKind::Minimax}) {
    const numeric::Criterion c = random_criterion(gen, k, 5);
    const Eigen::MatrixXd m = random_spd(gen, 5);
    CHECK(numeric::value_from_utility(c, numeric::utility(c, m)) ==
          Approx(numeric::criterion_value(c, m)).epsilon(1e-10));
    // Homogeneous of degree one: twice the measurements, twice the utility.
    CHECK(numeric::utility(c, 2 * m) == Approx(2 * numeric::utility(c, m)).epsilon(1e-10));
  }
  const numeric::Criterion c = random_criterion(gen, CriterionKind::D, 3);
  CHECK(std::isnan(numeric::criterion_value(c, Eigen::MatrixXd::Zero(3, 3))));
  CHECK(numeric::utility(c, Eigen::MatrixXd::Zero(3, 3)) == 0);
}

TEST_CASE("Ds is D of the Schur complement, A the scaled trace, minimax the worst std",
          "[numeric][criteria]") {
  std::mt19937 gen(21);
  const Eigen::MatrixXd m = random_spd(gen, 5);
  numeric::Criterion c = random_criterion(gen, CriterionKind::Ds, 5);  // interest 0, 2, 4
  const Eigen::MatrixXd v = m.inverse();
  Eigen::Matrix3d vi;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) vi(i, j) = v(2 * i, 2 * j);
  CHECK(numeric::criterion_value(c, m) == Approx(-std::log(vi.determinant())).epsilon(1e-10));
  c.kind = CriterionKind::A;
  double a = 0, worst = 0;
  for (int i = 0; i < 3; ++i) {
    a += c.scale(i) * c.scale(i) * vi(i, i);
    worst = std::max(worst, c.scale(i) * std::sqrt(vi(i, i)));
  }
  CHECK(numeric::criterion_value(c, m) == Approx(a).epsilon(1e-10));
  c.kind = CriterionKind::Minimax;
  CHECK(numeric::criterion_value(c, m) == Approx(worst).epsilon(1e-10));
  c.kind = CriterionKind::E;
  const Eigen::Matrix3d scaled = c.scale.asDiagonal().inverse() * vi.inverse() * c.scale.asDiagonal().inverse();
  CHECK(numeric::criterion_value(c, m) ==
        Approx(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scaled).eigenvalues()(0)).epsilon(1e-9));
  // A weight replaces R^2 in A.
  c.kind = CriterionKind::A;
  c.weight = Eigen::Matrix3d::Identity();
  CHECK(numeric::criterion_value(c, m) == Approx(vi.trace()).epsilon(1e-10));
}

TEST_CASE("criterion names", "[numeric][criteria]") {
  for (CriterionKind k : {CriterionKind::D, CriterionKind::Ds, CriterionKind::A, CriterionKind::E,
                          CriterionKind::Minimax})
    CHECK(numeric::parse_criterion(numeric::criterion_name(k)) == k);
  CHECK(numeric::parse_criterion("ds") == CriterionKind::Ds);
  CHECK_THROWS_AS(numeric::parse_criterion("G"), InputError);
  CHECK(numeric::maximized(CriterionKind::D));
  CHECK_FALSE(numeric::maximized(CriterionKind::Minimax));
}

// Designs need not determine the nuisance parameters: where M is singular with its null
// space inside the nuisance coordinates, the criteria other than D take V = K^T M^- K, the
// limit of the nonsingular M + delta P_N as delta -> 0; where a null direction touches the
// interest, nothing is estimable.
TEST_CASE("a singular M whose null space is nuisance only: V from a generalized inverse",
          "[numeric][criteria]") {
  std::mt19937 gen(7);
  std::normal_distribution<double> g;
  for (CriterionKind k : {CriterionKind::Ds, CriterionKind::A, CriterionKind::E, CriterionKind::Minimax}) {
    for (int trial = 0; trial < 20; ++trial) {
      const int r = 7;
      const numeric::Criterion c = random_criterion(gen, k, r);  // interest 0, 2, 4, 6
      // Rows whose nuisance part lies in a 2-dimensional subspace of the 3 nuisance
      // coordinates: M is singular (rank 6), the interest estimable.
      Eigen::MatrixXd h(9, r);
      for (int i = 0; i < h.rows(); ++i) {
        for (int j = 0; j < r; ++j) h(i, j) = g(gen);
        h(i, 5) = 0.5 * h(i, 1) - 2 * h(i, 3);
      }
      const Eigen::MatrixXd m = h.transpose() * h;
      Eigen::MatrixXd v;
      INFO(numeric::criterion_name(k) << " trial " << trial);
      REQUIRE(numeric::interest_covariance(c, m, v));
      REQUIRE(numeric::utility(c, m) > 0);
      // The limit of the regularized matrices.
      Eigen::MatrixXd ridge = m;
      for (Eigen::Index i : c.nuisance()) ridge(i, i) += 1e-7;
      Eigen::MatrixXd vr;
      REQUIRE(numeric::interest_covariance(c, ridge, vr));
      CHECK((v - vr).norm() <= 1e-5 * vr.norm());
      CHECK(numeric::utility(c, m) == Approx(numeric::utility(c, ridge)).epsilon(1e-5));
      // The same rows with a null direction that touches interest coordinate 2.
      Eigen::MatrixXd h2 = h;
      for (int i = 0; i < h2.rows(); ++i) h2(i, 2) = h2(i, 1) + h2(i, 3);
      const Eigen::MatrixXd m2 = h2.transpose() * h2;
      CHECK_FALSE(numeric::interest_covariance(c, m2, v));
      CHECK(numeric::utility(c, m2) == 0);
    }
  }
  // D needs every coordinate.
  numeric::Criterion d = random_criterion(gen, CriterionKind::D, 3);
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 3);
  m(2, 2) = 0;
  CHECK(numeric::utility(d, m) == 0);
}

// A regressor that vanishes exactly is evaluated as rounding (cos(90 deg) = 6e-17): with a
// reference scale per coordinate, such a column is no information, not a direction.
TEST_CASE("a coordinate at the rounding level of its reference carries no information",
          "[numeric][criteria]") {
  std::mt19937 gen(11);
  std::normal_distribution<double> g;
  numeric::Criterion c;
  c.kind = CriterionKind::Ds;
  c.dimension = 4;
  c.interest = {0, 1, 2};
  // Three positions: the interest is determined, the nuisance regressor is 1e-17 there.
  Eigen::MatrixXd h(3, 4);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) h(i, j) = g(gen);
    h(i, 3) = 1e-17 * g(gen);
  }
  const Eigen::MatrixXd m = h.transpose() * h;
  const double exact = std::pow((h.leftCols(3).transpose() * h.leftCols(3)).determinant(), 1.0 / 3);
  c.reference = Eigen::VectorXd::Ones(4);
  CHECK(numeric::utility(c, m) == Approx(exact).epsilon(1e-9));
  // Without the reference the rounding is read as a regressor, and it takes a direction.
  c.reference.resize(0);
  CHECK(numeric::utility(c, m) < 0.5 * exact);
}

}  // namespace HARMONID_TEST_UNIT
