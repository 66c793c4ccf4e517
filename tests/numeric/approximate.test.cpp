#include "numeric/approximate.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fixtures/design.h"
#include "fixtures/models.h"
#include "numeric/design.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using numeric::CriterionKind;

namespace {

// y = p0 + p1 cos t + p2 sin t: every design with equally spaced values of t (3 or more)
// has M = diag(1, 1/2, 1/2) per measurement, the optimum of D, A, E and minimax.
const char* kTrig = R"(name: trig
angles:
  t: {}
parameters:
  p: [p0, p1, p2]
measurements:
  y: p0 + p1*cos(t) + p2*sin(t)
)";

const symbolic::Model& trig_model() {
  static const symbolic::Model m = symbolic::load_model_text(kTrig, "trig.yaml");
  return m;
}

using testing::design_fixture;

}  // namespace

TEST_CASE("approximate optimum of the trigonometric model: M = diag(1, 1/2, 1/2), bound 1",
          "[numeric][approximate]") {
  for (CriterionKind k : {CriterionKind::D, CriterionKind::A, CriterionKind::E, CriterionKind::Minimax}) {
    const auto s = design_fixture(trig_model(), k, 1.0);
    const numeric::ApproximateDesign a = numeric::approximate_optimum(s->design, 3);
    INFO(numeric::criterion_name(k));
    CHECK(a.efficiency_bound > 1 - 1e-5);
    CHECK(a.efficiency_bound <= 1);
    const Eigen::Matrix3d expect = Eigen::Vector3d(1, 0.5, 0.5).asDiagonal();
    CHECK((a.information - expect).norm() < 1e-3);
    double total = 0;
    for (double w : a.weights) total += w;
    CHECK(total == Approx(1).epsilon(1e-12));
  }
}

TEST_CASE("the equivalence theorem at the D optimum: max d = r, attained on the support",
          "[numeric][approximate][seed]") {
  const auto s = design_fixture(testing::seed_model(), CriterionKind::D, 2.0, {{"A", 90}});
  const auto& c = s->design.candidates;
  const numeric::ApproximateDesign a = numeric::approximate_optimum(s->design, 1);
  const double r = static_cast<double>(c.dimension());
  const Eigen::MatrixXd minv = a.information.inverse();
  const Eigen::VectorXd d = numeric::sensitivities(c, minv);
  CHECK(r / d.maxCoeff() == Approx(a.efficiency_bound_candidates).epsilon(1e-9));
  // Over the continuum the bound is lower: the candidates miss the peaks between them.
  CHECK(a.efficiency_bound <= a.efficiency_bound_candidates);
  CHECK(a.efficiency_bound > 0.999);
  CHECK(d.maxCoeff() < r * (1 + 1e-5));
  for (std::size_t i = 0; i < a.support.size(); ++i)
    if (a.weights[i] > 1e-3) CHECK(d(static_cast<Eigen::Index>(a.support[i])) == Approx(r).epsilon(1e-4));
}

TEST_CASE("a certificate never exceeds the true efficiency", "[numeric][approximate][property]") {
  for (CriterionKind k : {CriterionKind::D, CriterionKind::Ds, CriterionKind::A}) {
    const auto s = design_fixture(testing::seed_model(), k, 5.0, {{"A", 90}});
    const auto& c = s->design.candidates;
    const numeric::ApproximateDesign opt = numeric::approximate_optimum(s->design, 1);
    std::mt19937 gen(11);
    std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
    std::uniform_real_distribution<double> wt(0.1, 1.0);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<std::size_t> xs;
      std::vector<double> ws;
      double total = 0;
      for (int i = 0; i < 40; ++i) {
        xs.push_back(pick(gen));
        ws.push_back(wt(gen));
        total += ws.back();
      }
      for (double& w : ws) w /= total;
      const Eigen::MatrixXd m = numeric::information(c, xs, ws);
      const double u = numeric::utility(s->design.criterion, m);
      const Eigen::VectorXd d = numeric::sensitivities(c, numeric::bound_matrix(s->design.criterion, m));
      const double bound = u / d.maxCoeff();
      INFO(numeric::criterion_name(k));
      CHECK(bound > 0);
      CHECK(bound <= u / opt.utility * (1 + 1e-9));
      CHECK(numeric::efficiency_bound(opt, m) <= u / opt.utility * (1 + 1e-9));
    }
  }
}

TEST_CASE("approximate Ds optimum of the seed: certified, and the same for the same seed",
          "[numeric][approximate][seed]") {
  const auto s = design_fixture(testing::seed_model(), CriterionKind::Ds, 1.0, {{"A", 90}});
  const numeric::ApproximateDesign a = numeric::approximate_optimum(s->design, 7);
  const numeric::ApproximateDesign b = numeric::approximate_optimum(s->design, 7);
  // The candidates hold alpha2 = 90 + phi, 270 + phi, where the nuisance regressors
  // vanish: the solver works on M + R with a nuisance ridge of 1e-4, which the certificate
  // pays for.
  CHECK(a.efficiency_bound > 1 - 5e-4);
  CHECK(a.support == b.support);
  // Most of the weight is where every stand-error regressor vanishes.
  double special = 0;
  for (std::size_t i = 0; i < a.support.size(); ++i) {
    const double a2 = s->design.candidates.position_deg(a.support[i])[1];
    if (a2 == 145.75 || a2 == 325.75) special += a.weights[i];
  }
  CHECK(special > 0.5);
  CHECK(a.weights == b.weights);
  // The paper's drift vector needs alpha2 off the axes: the support avoids alpha2 = 0, 90.
  for (std::size_t x : a.support) {
    const double a2 = s->design.candidates.position_deg(x)[1];
    CHECK(std::fmod(a2, 90.0) != 0.0);
  }
}

TEST_CASE("candidate neighbours wrap around a full circle only", "[numeric][approximate]") {
  numeric::Candidates c;
  c.values_deg = {{0, 120, 240}, {0, 10, 20, 30}};
  c.circular = {true, false};
  c.z = numeric::RowMatrix::Zero(12, 1);
  CHECK(c.size() == 12);
  CHECK(c.index({2, 3}) == 11);
  CHECK(c.value_indices(7) == std::vector<std::size_t>{1, 3});
  CHECK(c.neighbours(c.index({0, 0})) == std::vector<std::size_t>{1, 4, 8});
  CHECK(c.neighbours(c.index({1, 3})) == std::vector<std::size_t>{3, 6, 11});
}

TEST_CASE("the line search of several channels agrees with a search on a fine grid of steps",
          "[numeric][approximate]") {
  std::mt19937 gen(5);
  std::normal_distribution<double> g(0.0, 1.0);
  int interior = 0, ends = 0;
  for (int trial = 0; trial < 48; ++trial) {
    // 3 channels of 7 coordinates, 2 of 14 (as the shipped two-channel models) and 3 of 14
    // (the mountings); the last of each twelve with the weight of l a thousandth of the
    // others', where the determinant ratio is a polynomial of wide coefficients.
    const Eigen::Index r = trial < 24 ? 7 : 14, ch = trial < 24 || trial >= 36 ? 3 : 2;
    // A design of twelve random positions and two more, k and l, with weights w_k, w_l.
    std::vector<Eigen::MatrixXd> h;
    for (int i = 0; i < 14; ++i) {
      Eigen::MatrixXd z(ch, r);
      for (Eigen::Index a = 0; a < ch; ++a)
        for (Eigen::Index b = 0; b < r; ++b) z(a, b) = g(gen);
      h.push_back(z);
    }
    const double wk = trial % 3 == 0 ? 0.0 : 0.05 + 0.005 * (trial % 24),
                 wl = trial % 12 == 11 ? 2e-5 : 0.02 + 0.015 * (trial % 5);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(r, r);
    for (int i = 0; i < 12; ++i) m += (1 - wk - wl) / 12 * h[i].transpose() * h[i];
    m += wk * h[12].transpose() * h[12] + wl * h[13].transpose() * h[13];
    numeric::Criterion crit;
    crit.kind = trial % 2 ? CriterionKind::Ds : CriterionKind::D;
    crit.dimension = static_cast<std::size_t>(r);
    for (Eigen::Index i = 0; i < (trial % 2 ? 4 : r); ++i) crit.interest.push_back(i);
    const double lo = -wk, hi = wl;
    const Eigen::MatrixXd delta = h[12].transpose() * h[12] - h[13].transpose() * h[13];
    const double step = numeric::exchange_step(crit, m, h[12], h[13], lo, hi);
    INFO("trial " << trial << " step " << step);
    REQUIRE(step >= lo);
    REQUIRE(step <= hi);
    // The objective on 20001 steps, by Cholesky factorizations of M + alpha delta.
    const int n = 20000;
    double best = 0, fbest = numeric::log_utility(crit, m);
    const double f0 = fbest;
    for (int i = 0; i <= n; ++i) {
      const double a = lo + (hi - lo) * i / n;
      const double f = numeric::log_utility(crit, m + a * delta);
      if (f > fbest) best = a, fbest = f;
    }
    const double fstep = numeric::log_utility(crit, m + step * delta);
    CHECK(fstep >= fbest - 1e-12 * std::max(1.0, std::fabs(fbest)));
    CHECK(fstep >= f0);
    CHECK(std::fabs(step - best) <= 2 * (hi - lo) / n);
    (best > lo && best < hi ? interior : ends) += 1;
  }
  // Both kinds of optimum occur.
  CHECK(interior > 0);
  CHECK(ends > 0);
}

// The block line search against Brent's over log-determinants, on one model and criterion:
// cheap enough to go a decade further in about the same time, its bounds are then at least
// as high. One test case each, so that CTest runs them side by side.
namespace {

void block_search_certifies(const char* name, double step, const std::map<std::string, double>& fix,
                          CriterionKind k) {
  const symbolic::Model model = symbolic::load_model_file(testing::shipped_model_path(name));
  const auto s = design_fixture(model, k, step, fix);
  REQUIRE(s->design.candidates.channels > 1);
  const numeric::ApproximateDesign block =
      numeric::approximate_optimum(s->design, 1, true, numeric::kApproximateTolerance / 10);
  const numeric::ApproximateDesign brent = numeric::approximate_optimum(s->design, 1, false);
  INFO(name << " " << numeric::criterion_name(k) << ": " << block.efficiency_bound << " against "
            << brent.efficiency_bound);
  REQUIRE(block.continuum.obtained);
  REQUIRE(brent.continuum.obtained);
  CHECK(block.efficiency_bound >= brent.efficiency_bound);
  CHECK(block.efficiency_bound_candidates >= brent.efficiency_bound_candidates);
  CHECK(block.efficiency_bound <= block.efficiency_bound_candidates);
  // The bound is the utility over the largest sensitivity, recomputed from the design.
  const Eigen::MatrixXd m = numeric::information(s->design.candidates, block.support, block.weights);
  CHECK(numeric::efficiency_bound_candidates(block, m) == Approx(block.efficiency_bound_candidates).epsilon(1e-9));
}

}  // namespace

TEST_CASE("several channels: the block line search certifies at least as well as Brent's (two-channel DTG, D)",
          "[numeric][approximate]") {
  block_search_certifies("dtg-two-channel", testing::kSanitized ? 10.0 : 3.0, {{"A", 90}}, CriterionKind::D);
}

TEST_CASE("several channels: the block line search certifies at least as well as Brent's (two-channel DTG, Ds)",
          "[numeric][approximate]") {
  block_search_certifies("dtg-two-channel", testing::kSanitized ? 10.0 : 3.0, {{"A", 90}}, CriterionKind::Ds);
}

TEST_CASE("several channels: the block line search certifies at least as well as Brent's (accelerometer triad, D)",
          "[numeric][approximate]") {
  block_search_certifies("accelerometer-triad-six-position", 5.0, {}, CriterionKind::D);
}

TEST_CASE("several channels: the block line search certifies at least as well as Brent's (accelerometer triad, Ds)",
          "[numeric][approximate]") {
  block_search_certifies("accelerometer-triad-six-position", 5.0, {}, CriterionKind::Ds);
}

TEST_CASE("several channels: the free search leaves no move of one angle of one position that gains",
          "[numeric][approximate][design]") {
  // The exact search scores its trials by determinant ratios of the rank-2c update; here
  // every trial of its coordinate passes is recomputed by a Cholesky factorization of the
  // information after the move.
  struct Case {
    const char* model;
    CriterionKind kind;
    double step;
    std::map<std::string, double> fix;
  };
  for (const Case& t : {Case{"dtg-two-channel", CriterionKind::D, 15.0, {{"A", 90}}},
                        Case{"dtg-two-channel", CriterionKind::Ds, 15.0, {{"A", 90}}},
                        Case{"gyro-triad-single-axis-mountings", CriterionKind::Ds, 15.0, {}}}) {
    const symbolic::Model model = symbolic::load_model_file(testing::shipped_model_path(t.model));
    const auto s = design_fixture(model, t.kind, t.step, t.fix);
    const auto& c = s->design.candidates;
    REQUIRE(c.channels > 1);
    const numeric::ApproximateDesign a = numeric::approximate_optimum(s->design, 1);
    numeric::ExchangeOptions o;
    o.starts = 2;
    const numeric::ExactDesign e = numeric::free_design(s->design, 12, a, o);
    const auto& crit = s->design.criterion;
    const Eigen::MatrixXd m = s->design.rows(e.positions_deg).transpose() * s->design.rows(e.positions_deg);
    const double lu = numeric::log_utility(crit, m);
    INFO(t.model << " " << numeric::criterion_name(t.kind) << ": log u " << lu);
    REQUIRE(std::isfinite(lu));
    int moves = 0;
    for (const auto& pos : e.positions_deg) {
      const Eigen::MatrixXd zo = s->design.rows({pos});
      for (std::size_t j = 0; j < c.values_deg.size(); ++j)
        for (double v : c.values_deg[j]) {
          if (v == pos[j]) continue;
          auto moved = pos;
          moved[j] = v;
          const Eigen::MatrixXd zi = s->design.rows({moved});
          const double after = numeric::log_utility(crit, m - zo.transpose() * zo + zi.transpose() * zi);
          CHECK(after <= lu + 1e-9 * std::max(1.0, std::fabs(lu)));
          ++moves;
        }
    }
    CHECK(moves > 100);
    // The certificate of the approximate optimum bounds the program.
    CHECK(e.efficiency_bound > 0.9);
    CHECK(e.efficiency_bound <= 1);
  }
}

}  // namespace HARMONID_TEST_UNIT
