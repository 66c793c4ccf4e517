#include "numeric/rank.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "numeric/evaluator.h"
#include "symbolic/analysis.h"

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
