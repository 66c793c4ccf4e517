#include "numeric/continuum.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fixtures/design.h"
#include "fixtures/models.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using numeric::CriterionKind;

namespace {

// A regressor of degree 3 in t on a limited range of the stand, and one of degree 2 in s on
// the full circle.
const char* kLimited = R"(name: limited
angles:
  t: {range: [10, 130]}
  s: {}
parameters:
  p: [p0, p1, p2, p3, p4, p5]
measurements:
  y: p0 + p1*cos(t) + p2*sin(3*t) + p3*cos(2*s) + p4*sin(t)*sin(s) + p5*cos(3*t)*cos(s)
)";

using testing::design_fixture;

symbolic::Model shipped(const std::string& name) {
  return symbolic::load_model_file(testing::shipped_model_path(name));
}

// The largest sensitivity tr(G z^T z) on a grid of `n` values per continuous angle (offset
// from the candidates by an irrational fraction of a step) and at every discrete value.
double fine_maximum(const numeric::DesignSetup& s, const Eigen::MatrixXd& g, int n) {
  const numeric::RowField f(s);
  const auto& program = s.analysis->problem.program;
  const std::size_t k = program.size();
  std::vector<std::vector<double>> values(k);
  for (std::size_t j = 0; j < k; ++j) {
    const symbolic::Angle& a = s.model().angles[program[j]];
    if (a.discrete()) {
      values[j] = a.values_deg;
      continue;
    }
    const bool circle = a.max_deg - a.min_deg >= 360 - 1e-9;
    for (int i = 0; i < n; ++i) {
      const double u = circle ? (i + 0.6180339887) / n : static_cast<double>(i) / (n - 1);
      values[j].push_back(a.min_deg + u * (a.max_deg - a.min_deg));
    }
  }
  double best = 0;
  std::vector<std::size_t> idx(k, 0);
  std::vector<double> pos(k);
  Eigen::MatrixXd z;
  for (;;) {
    for (std::size_t j = 0; j < k; ++j) pos[j] = values[j][idx[j]];
    f.rows(pos, z);
    best = std::max(best, (z * g).cwiseProduct(z).sum());
    std::size_t j = k;
    while (j-- > 0) {
      if (++idx[j] < values[j].size()) break;
      idx[j] = 0;
    }
    if (j == static_cast<std::size_t>(-1)) break;
  }
  return best;
}

}  // namespace

TEST_CASE("the field's rows and derivatives agree with the evaluator", "[numeric][design][continuum]") {
  const auto s = design_fixture(shipped("gyro-triad-single-axis-mountings"), CriterionKind::D, 10.0);
  const numeric::RowField f(s->design);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(0, 360);
  const auto& program = s->analysis.problem.program;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> pos;
    for (std::size_t j : program) {
      const auto& a = s->model.angles[j];
      pos.push_back(a.discrete() ? a.values_deg[static_cast<std::size_t>(trial) % a.values_deg.size()] : u(gen));
    }
    Eigen::MatrixXd z, dz;
    f.rows(pos, z, &dz);
    const Eigen::MatrixXd ref = s->design.rows({pos});
    CHECK((z - ref).cwiseAbs().maxCoeff() <= 1e-12 * (1 + ref.cwiseAbs().maxCoeff()));
    for (std::size_t j = 0; j < program.size(); ++j) {
      if (s->model.angles[program[j]].discrete()) continue;
      const double hdeg = 1e-4;
      std::vector<double> a = pos, b = pos;
      a[j] += hdeg, b[j] -= hdeg;
      const Eigen::MatrixXd fd = (s->design.rows({a}) - s->design.rows({b})) / (2 * numeric::radians(hdeg));
      const Eigen::Index ch = static_cast<Eigen::Index>(f.channels());
      const Eigen::MatrixXd exact = dz.middleRows(static_cast<Eigen::Index>(j) * ch, ch);
      CHECK((fd - exact).cwiseAbs().maxCoeff() <= 1e-6 * (1 + exact.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("the continuum bound on the sensitivity holds on a much finer grid", "[numeric][design][continuum]") {
  struct Case {
    std::string name;
    symbolic::Model model;
    CriterionKind kind;
    double step;
    std::map<std::string, double> fix;
    int fine;
  };
  const std::vector<Case> cases = {
      {"seed D", testing::seed_model(), CriterionKind::D, 5.0, {{"A", 90}}, 1500},
      {"seed A", testing::seed_model(), CriterionKind::A, 10.0, {{"A", 90}}, 1500},
      {"mountings Ds", shipped("gyro-triad-single-axis-mountings"), CriterionKind::Ds, 15.0, {}, 20000},
      {"accelerometer D", shipped("accelerometer-triad-six-position"), CriterionKind::D, 15.0, {}, 1200},
      {"limited range D", symbolic::load_model_text(kLimited, "limited.yaml"), CriterionKind::D, 10.0, {}, 1500},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const auto s = design_fixture(c.model, c.kind, c.step, c.fix);
    const numeric::ApproximateDesign a = numeric::approximate_optimum(s->design, 1);
    REQUIRE(a.continuum.obtained);
    // Under the sanitizers a third of the values per angle (a ninth of the points of two).
    const double fine = fine_maximum(s->design, a.bound, testing::kSanitized ? c.fine / 3 : c.fine);
    // The bound is an upper bound on the maximum over the continuum, and tight.
    CHECK(a.continuum.max_sensitivity >= fine);
    CHECK(a.continuum.max_sensitivity >= a.max_sensitivity);
    CHECK(a.continuum.largest_found <= a.continuum.max_sensitivity);
    CHECK(a.continuum.max_sensitivity <= fine * (1 + 1e-3));
    // The certificates: the continuum one is the lower.
    CHECK(a.efficiency_bound <= a.efficiency_bound_candidates);
    CHECK(a.efficiency_bound <= a.utility / fine * (1 + 1e-12));
  }
}

TEST_CASE("the continuum certificate holds against a design off the coarse candidates",
          "[numeric][design][continuum]") {
  // On a 30 deg step the candidates miss most of the stand: the candidate-relative bound of
  // the coarse program may exceed its efficiency against a better program, the continuum
  // bound may not.
  const auto coarse = design_fixture(testing::seed_model(), CriterionKind::D, 30.0, {{"A", 90}});
  const auto fine = design_fixture(testing::seed_model(), CriterionKind::D, 1.0, {{"A", 90}});
  const auto ac = numeric::approximate_optimum(coarse->design, 1);
  const auto af = numeric::approximate_optimum(fine->design, 1);
  const auto ec = numeric::free_design(coarse->design, 18, ac, {1, 4});
  const auto ef = numeric::free_design(fine->design, 18, af, {1, 4});
  numeric::Refinement info;
  const auto er = numeric::refine_design(fine->design, ef, af, 0.01, &info);
  const double better = std::max(ef.utility, er.utility);
  REQUIRE(better > ec.utility);
  const double reached = ec.utility / better;
  CHECK(ec.efficiency_bound <= reached);
  CHECK(ec.efficiency_bound <= ec.efficiency_bound_candidates);
  // The approximate optimum on 30 deg against the one on 1 deg.
  CHECK(ac.efficiency_bound <= ac.utility / af.utility * (1 + 1e-9));
}

TEST_CASE("refined programs are never worse than the candidate programs, and rounded",
          "[numeric][design][continuum]") {
  struct Case {
    std::string name;
    symbolic::Model model;
    CriterionKind kind;
    double step;
    std::map<std::string, double> fix;
    std::size_t n;
    double resolution;
  };
  const std::vector<Case> cases = {
      {"seed D", testing::seed_model(), CriterionKind::D, 10.0, {{"A", 90}}, 18, 0.01},
      {"seed Ds", testing::seed_model(), CriterionKind::Ds, 10.0, {{"A", 90}}, 18, 0.5},
      {"seed A", testing::seed_model(), CriterionKind::A, 15.0, {{"A", 90}}, 12, 0.25},
      {"seed E", testing::seed_model(), CriterionKind::E, 15.0, {{"A", 90}}, 12, 0.01},
      {"seed minimax", testing::seed_model(), CriterionKind::Minimax, 15.0, {{"A", 90}}, 12, 0.1},
      {"accelerometer D", shipped("accelerometer-triad-six-position"), CriterionKind::D, 15.0, {}, 12, 0.01},
      {"mountings A", shipped("gyro-triad-single-axis-mountings"), CriterionKind::A, 15.0, {}, 9, 0.05},
      {"three-axis D", shipped("gyro-triad-three-axis"), CriterionKind::D, 30.0, {}, 12, 1.0},
      {"limited range D", symbolic::load_model_text(kLimited, "limited.yaml"), CriterionKind::D, 10.0, {}, 8, 0.01},
  };
  int improved = 0;
  for (const auto& c : cases) {
    INFO(c.name);
    const auto s = design_fixture(c.model, c.kind, c.step, c.fix);
    const auto a = numeric::approximate_optimum(s->design, 1);
    const auto e = numeric::free_design(s->design, c.n, a, {1, 3});
    numeric::Refinement info;
    const auto r = numeric::refine_design(s->design, e, a, c.resolution, &info);
    CHECK(r.utility >= e.utility);
    CHECK(r.positions_deg.size() == e.positions_deg.size());
    CHECK(info.utility_candidates == e.utility);
    CHECK(info.utility_continuous >= e.utility * (1 - 1e-12));  // from the field's rows
    if (info.refined) {
      CHECK(r.utility == Approx(info.utility_rounded).epsilon(1e-12));
      ++improved;
    } else {
      CHECK(r.positions_deg == e.positions_deg);
    }
    const auto& program = s->analysis.problem.program;
    // The candidate program kept: its positions are the candidates (the special values of
    // the criteria other than D among them), not rounded.
    if (!info.refined) continue;
    for (const auto& p : r.positions_deg)
      for (std::size_t j = 0; j < p.size(); ++j) {
        const auto& an = s->model.angles[program[j]];
        if (an.discrete()) {
          CHECK(an.value_index(p[j]));
          continue;
        }
        CHECK(p[j] >= an.min_deg - 1e-9);
        CHECK(p[j] <= an.max_deg + 1e-9);
        const double q = p[j] / c.resolution;
        CHECK(std::fabs(q - std::round(q)) < 1e-6);
      }
  }
  CHECK(improved >= 6);
  // Resolution 0: the candidate program itself.
  const auto s = design_fixture(testing::seed_model(), CriterionKind::D, 10.0, {{"A", 90}});
  const auto a = numeric::approximate_optimum(s->design, 1);
  const auto e = numeric::free_design(s->design, 18, a, {1, 3});
  numeric::Refinement info;
  CHECK(numeric::refine_design(s->design, e, a, 0, &info).positions_deg == e.positions_deg);
  CHECK_FALSE(info.refined);
}

TEST_CASE("refined grids stay grids of the same counts, never worse, at a local optimum",
          "[numeric][design][continuum]") {
  struct Case {
    std::string name;
    symbolic::Model model;
    CriterionKind kind;
    double step;
    std::map<std::string, double> fix;
    std::vector<std::size_t> counts;
    double resolution;
  };
  const std::vector<Case> cases = {
      {"seed D", testing::seed_model(), CriterionKind::D, 10.0, {{"A", 90}}, {3, 6}, 0.01},
      {"seed Ds", testing::seed_model(), CriterionKind::Ds, 10.0, {{"A", 90}}, {3, 4}, 0.01},
      {"seed A", testing::seed_model(), CriterionKind::A, 15.0, {{"A", 90}}, {3, 5}, 0.25},
      {"accelerometer D", shipped("accelerometer-triad-six-position"), CriterionKind::D, 15.0, {}, {2, 5}, 0.01},
      {"mountings Ds", shipped("gyro-triad-single-axis-mountings"), CriterionKind::Ds, 15.0, {}, {4, 2}, 0.01},
      {"three-axis D", shipped("gyro-triad-three-axis"), CriterionKind::D, 30.0, {}, {1, 2, 4}, 0.5},
      {"limited range D", symbolic::load_model_text(kLimited, "limited.yaml"), CriterionKind::D, 10.0, {}, {4, 3},
       0.01},
  };
  int improved = 0;
  for (const auto& c : cases) {
    INFO(c.name);
    const auto s = design_fixture(c.model, c.kind, c.step, c.fix);
    const auto a = numeric::approximate_optimum(s->design, 1);
    const auto e = numeric::grid_design(s->design, c.counts, a, {1, 2});
    REQUIRE(e.estimable);
    numeric::Refinement info;
    const auto r = numeric::refine_design(s->design, e, a, c.resolution, &info);
    CHECK(r.utility >= e.utility);
    CHECK(info.utility_candidates == e.utility);
    CHECK(info.utility_continuous >= e.utility * (1 - 1e-12));
    // A grid of the same counts: distinct, sorted values, every combination once.
    REQUIRE(r.grid_deg.size() == c.counts.size());
    for (std::size_t j = 0; j < c.counts.size(); ++j) {
      CHECK(r.grid_deg[j].size() == c.counts[j]);
      CHECK(std::adjacent_find(r.grid_deg[j].begin(), r.grid_deg[j].end(),
                               [](double x, double y) { return !(x < y); }) == r.grid_deg[j].end());
    }
    CHECK(r.positions_deg == numeric::grid_positions(r.grid_deg));
    if (!info.refined) {
      CHECK(r.positions_deg == e.positions_deg);
      continue;
    }
    ++improved;
    CHECK(r.utility == Approx(info.utility_rounded).epsilon(1e-12));
    const auto& program = s->analysis.problem.program;
    for (std::size_t j = 0; j < program.size(); ++j) {
      const auto& an = s->model.angles[program[j]];
      for (double v : r.grid_deg[j]) {
        if (an.discrete()) {
          CHECK(std::find(e.grid_deg[j].begin(), e.grid_deg[j].end(), v) != e.grid_deg[j].end());
          continue;
        }
        CHECK(v >= an.min_deg - 1e-9);
        CHECK(v <= an.max_deg + 1e-9);
        const double q = v / c.resolution;
        CHECK(std::fabs(q - std::round(q)) < 1e-6);
      }
    }
    // A local optimum of the grid's values: moving any one value by 2 deg either way, at
    // every position that has it, does not raise u by more than the rounding can explain
    // (a wrong sign or a missing position in the gradient would leave such a gain).
    for (std::size_t j = 0; j < program.size(); ++j) {
      const auto& an = s->model.angles[program[j]];
      if (an.discrete()) continue;
      for (std::size_t v = 0; v < r.grid_deg[j].size(); ++v)
        for (double d : {-2.0, 2.0}) {
          auto values = r.grid_deg;
          values[j][v] = std::clamp(values[j][v] + d, an.min_deg, an.max_deg);
          const auto moved = numeric::evaluate_design(s->design, numeric::grid_positions(values), a);
          CHECK(moved.utility <= r.utility + 1e-6 * std::fabs(r.utility));
        }
    }
  }
  CHECK(improved >= 5);
}

TEST_CASE("angles round to the resolution within their range", "[numeric][design][continuum]") {
  symbolic::Angle circle;
  circle.name = "a";
  CHECK(numeric::round_to_resolution(circle, 12.3456, 0.01) == Approx(12.35));
  CHECK(numeric::round_to_resolution(circle, 359.996, 0.01) == 0);
  CHECK(numeric::round_to_resolution(circle, 44.2, 0.5) == 44);
  symbolic::Angle limited = circle;
  limited.min_deg = 10.2;
  limited.max_deg = 130.7;
  CHECK(numeric::round_to_resolution(limited, 10.21, 0.5) == Approx(10.5));
  CHECK(numeric::round_to_resolution(limited, 130.69, 1) == 130);
}

}  // namespace HARMONID_TEST_UNIT
