#include "numeric/design.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures/design.h"
#include "fixtures/models.h"
#include "numeric/parallel.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using numeric::CriterionKind;

namespace {

const char* kTrig = R"(name: trig
angles:
  t: {}
parameters:
  p: [p0, p1, p2]
measurements:
  y: p0 + p1*cos(t) + p2*sin(t)
noise:
  y: 0.5
)";

using testing::design_fixture;

std::unique_ptr<testing::DesignFixture> seed(CriterionKind k, double step = 1.0) {
  return design_fixture(testing::seed_model(), k, step, {{"A", 90}});
}

double log_det(const Eigen::MatrixXd& m) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  double s = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) s += 2 * std::log(llt.matrixLLT()(i, i));
  return s;
}

}  // namespace

TEST_CASE("candidate values on the stand's step", "[numeric][design]") {
  symbolic::Angle circle;
  circle.name = "t";
  CHECK(numeric::candidate_values(circle, 1).size() == 360);
  CHECK(numeric::candidate_values(circle, 1).back() == 359);
  const auto seven = numeric::candidate_values(circle, 7);
  CHECK(seven.size() == 52);
  CHECK(seven.back() == 357);
  CHECK(numeric::candidate_values(circle, 0.1)[3] == 0.3);
  symbolic::Angle part = circle;
  part.min_deg = -45;
  part.max_deg = 45;
  CHECK(numeric::candidate_values(part, 30) == std::vector<double>{-45, -15, 15, 45});
  CHECK(numeric::equally_spaced_values(circle, 4) == std::vector<double>{0, 90, 180, 270});
  CHECK(numeric::equally_spaced_values(part, 3) == std::vector<double>{-45, 0, 45});
  CHECK_THROWS_AS(numeric::candidate_values(circle, 0), InputError);
  CHECK_THROWS_AS(numeric::candidate_values(circle, -1), InputError);
  CHECK_THROWS_AS(numeric::candidate_values(circle, 1e-6), InputError);
}

TEST_CASE("the seed at A = 90: eight coordinates, the symbolic row space confirmed",
          "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::Ds);
  CHECK(s->design.coordinates.size() == s->analysis.identifiability.rank);
  CHECK(s->design.coordinates.size() == 8);
  CHECK(s->design.interest_parameters.size() == 5);
  CHECK(s->design.hidden_interest.empty());
  // The 1 deg step, and alpha2 = 90 + phi and 270 + phi, where every nuisance regressor
  // vanishes (phi = 55.75 deg).
  CHECK(s->design.candidates.size() == 360 * 362);
  using Special = std::vector<std::pair<std::string, double>>;
  CHECK(s->design.special_values == Special{{"alpha2", 145.75}, {"alpha2", 325.75}});
  CHECK(s->design.projection_residual < 1e-12);
  CHECK(s->design.criterion.interest.size() == 5);
  CHECK(s->design.criterion.nuisance().size() == 3);
}

TEST_CASE("generic azimuth: only combinations of w0 and wY are identifiable", "[numeric][design][seed]") {
  const auto s = design_fixture(testing::seed_model(), CriterionKind::Ds, 5.0, {{"A", 30}});
  const auto& m = s->model;
  CHECK(s->design.coordinates.size() == 8);
  std::vector<std::string> hidden;
  for (std::size_t q : s->design.hidden_interest) hidden.push_back(m.parameters[q].name);
  CHECK(hidden == std::vector<std::string>{"w0", "wY"});
  // The combinations are coordinates, and every regressor row lies in their span.
  std::size_t combos = 0;
  for (const auto& c : s->design.coordinates) combos += c.combination ? 1 : 0;
  CHECK(combos == 2);
  CHECK(s->design.projection_residual < 1e-12);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto e = numeric::free_design(s->design, 12, approx, {1, 2});
  CHECK(e.estimable);
  CHECK(e.std.size() == 3);
  CHECK(e.efficiency_bound > 0.9);
}

TEST_CASE("for y = p0 + p1 cos t + p2 sin t equally spaced designs are D-optimal: bound 1",
          "[numeric][design]") {
  const symbolic::Model m = symbolic::load_model_text(kTrig, "trig.yaml");
  for (CriterionKind k : {CriterionKind::D, CriterionKind::A, CriterionKind::E, CriterionKind::Minimax}) {
    const auto s = design_fixture(m, k, 1.0);
    const auto approx = numeric::approximate_optimum(s->design, 1);
    INFO(numeric::criterion_name(k));
    for (std::size_t n : {3, 4, 5, 7}) {
      const auto eq = numeric::equally_spaced_grid(s->design, {n}, approx);
      CHECK(eq.efficiency_bound_candidates > 1 - 1e-5);
      // Over the continuum the bound on the sensitivity is within its tolerance, 1e-5.
      CHECK(eq.efficiency_bound > 1 - 2e-5);
      CHECK(eq.efficiency_bound <= eq.efficiency_bound_candidates);
      CHECK(eq.efficiency_bound <= 1);
      // Noise 0.5: var(p0) = 0.25 / n, var(p1) = var(p2) = 0.5 / n.
      CHECK(*eq.std[0] == Approx(std::sqrt(0.25 / static_cast<double>(n))).epsilon(1e-9));
      CHECK(*eq.std[1] == Approx(std::sqrt(0.5 / static_cast<double>(n))).epsilon(1e-9));
    }
    // A non-equally spaced design is certified below 1.
    const auto skew = numeric::evaluate_design(s->design, {{0}, {10}, {20}, {200}}, approx);
    CHECK(skew.efficiency_bound < 0.9);
    CHECK(skew.efficiency_bound > 0);
  }
  const auto s = design_fixture(m, CriterionKind::D, 1.0);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto best = numeric::free_design(s->design, 6, approx);
  CHECK(best.efficiency_bound > 1 - 1e-5);
}

TEST_CASE("the D and Ds values of the equally spaced 3x6 seed grid, computed two ways",
          "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::D, 5.0);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto eq = numeric::equally_spaced_grid(s->design, {3, 6}, approx);
  REQUIRE(eq.positions_deg.size() == 18);
  // Directly: the evaluator's regressors of the identifiable parameters, over the noise.
  const auto& m = s->model;
  std::vector<numeric::Position> pos;
  for (double a1 : {0.0, 120.0, 240.0})
    for (double a2 : {0.0, 60.0, 120.0, 180.0, 240.0, 300.0})
      pos.push_back({numeric::radians(a1), numeric::radians(a2)});
  const numeric::Evaluator ev(s->analysis.problem, m.constant_values());
  const Eigen::MatrixXd h = ev.matrix(pos);
  std::vector<Eigen::Index> live;
  for (std::size_t q = 0; q < m.parameters.size(); ++q)
    if (m.parameters[q].name != "er3" && m.parameters[q].name != "gP") live.push_back(static_cast<Eigen::Index>(q));
  Eigen::MatrixXd x(h.rows(), static_cast<Eigen::Index>(live.size()));
  for (std::size_t i = 0; i < live.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = h.col(live[i]) / 0.01;
  const Eigen::MatrixXd info = x.transpose() * x;
  CHECK(eq.value == Approx(log_det(info)).epsilon(1e-10));
  // Ds: the Schur complement on the drift components (the first five live columns).
  const Eigen::MatrixXd mii = info.topLeftCorner(5, 5), min = info.topRightCorner(5, 3),
                        mnn = info.bottomRightCorner(3, 3);
  const double ds = log_det(mii - min * mnn.inverse() * min.transpose());
  const auto sd = seed(CriterionKind::Ds, 5.0);
  const auto approx_s = numeric::approximate_optimum(sd->design, 1);
  const auto eq_s = numeric::equally_spaced_grid(sd->design, {3, 6}, approx_s);
  CHECK(eq_s.value == Approx(ds).epsilon(1e-10));
  // The standard deviations are those of (X^T X)^-1.
  const Eigen::MatrixXd cov = info.inverse();
  for (int i = 0; i < 5; ++i) CHECK(*eq_s.std[static_cast<std::size_t>(i)] == Approx(std::sqrt(cov(i, i))).epsilon(1e-9));
}

TEST_CASE("seed designs of 18 positions: certified, and the grid's price", "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::D);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto free = numeric::free_design(s->design, 18, approx);
  CHECK(free.positions_deg.size() == 18);
  CHECK(free.efficiency_bound > 0.995);
  CHECK(free.efficiency_bound <= 1);
  // The bound is below the efficiency against the approximate optimum itself.
  CHECK(free.efficiency_bound <= free.utility / approx.utility * (1 + 1e-12));
  const auto grid = numeric::grid_design(s->design, {3, 6}, approx);
  const auto eq = numeric::equally_spaced_grid(s->design, {3, 6}, approx);
  REQUIRE(grid.grid_deg.size() == 2);
  CHECK(grid.grid_deg[0].size() == 3);
  CHECK(grid.grid_deg[1].size() == 6);
  const double grid_vs_free = grid.utility / free.utility, eq_vs_free = eq.utility / free.utility;
  CHECK(grid_vs_free > 0.95);
  CHECK(grid_vs_free < 1);
  CHECK(eq_vs_free > 0.85);
  CHECK(eq_vs_free < grid_vs_free);
  CHECK(grid.efficiency_bound < free.efficiency_bound);
}

TEST_CASE("the Ds design of 18 free positions", "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::Ds);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto free = numeric::free_design(s->design, 18, approx);
  CHECK(free.efficiency_bound > 0.99);
  for (const auto& x : free.std) CHECK(*x > 0);
}

TEST_CASE("the same seed gives the same design", "[numeric][design][seed]") {
  // Under the sanitizers on a 6 deg step, which has the four equal steps from 0 as well.
  const auto s = seed(CriterionKind::Ds, testing::kSanitized ? 6.0 : 3.0);
  numeric::DesignRequest r;
  r.positions = 12;
  r.exchange = {42, 3};
  const auto a = numeric::run_design(s->design, r);
  const auto b = numeric::run_design(s->design, r);
  CHECK(a.design.positions_deg == b.design.positions_deg);
  CHECK(a.design.value == b.design.value);
  CHECK(a.approximate.weights == b.approximate.weights);
  r.grid = {3, 4};
  const auto c = numeric::run_design(s->design, r);
  const auto d = numeric::run_design(s->design, r);
  CHECK(c.design.grid_deg == d.design.grid_deg);
  REQUIRE(c.equally_spaced);
  // 4 equal steps of alpha2 from 0 make sin(2 alpha2) vanish: wYZ is lost.
  CHECK_FALSE(c.equally_spaced->estimable);
  CHECK_FALSE(c.equally_spaced->std[4]);
  CHECK(c.equally_spaced->std[0]);
}

TEST_CASE("bad design requests", "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::D, 10.0);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  CHECK_THROWS_AS(numeric::free_design(s->design, 7, approx), InputError);
  CHECK_THROWS_AS(numeric::grid_design(s->design, {3, 2}, approx), InputError);   // below the proved minimum
  CHECK_THROWS_AS(numeric::grid_design(s->design, {3, 37}, approx), InputError);  // 36 values on 10 deg
  CHECK_THROWS_AS(numeric::grid_design(s->design, {0, 6}, approx), InputError);
  CHECK_THROWS_AS(numeric::grid_design(s->design, {3}, approx), InputError);
  symbolic::AnalysisOptions o;
  const symbolic::Analysis free_a = symbolic::analyze(testing::seed_model(), o);
  CHECK_THROWS_AS(numeric::design_setup(free_a, testing::seed_model().constant_values(), CriterionKind::D, 1),
                  InputError);
}

TEST_CASE("design programs merge repeated positions", "[numeric][design]") {
  const symbolic::Model m = symbolic::load_model_text(kTrig, "trig.yaml");
  const auto s = design_fixture(m, CriterionKind::D, 1.0);
  const auto approx = numeric::approximate_optimum(s->design, 1);
  const auto e = numeric::evaluate_design(s->design, {{0}, {120}, {240}, {0}, {120}, {240}}, approx);
  const numeric::Program p = numeric::design_program(s->design, e);
  REQUIRE(p.rows.size() == 3);
  CHECK(p.rows[0].repeat == 2);
  CHECK(p.measurements() == 6);
  CHECK(numeric::program_csv(p) == "t,repeat\n0,2\n120,2\n240,2\n");
}

TEST_CASE("random models: row space confirmed, designs certified", "[numeric][design][property]") {
  std::mt19937 gen(17);
  int designed = 0;
  for (int trial = 0; trial < 8; ++trial) {
    testing::RandomModelOptions o;
    o.program_angles = 1 + trial % 2;
    o.parameters = 4 + trial % 3;
    o.channels = 1 + (trial / 2) % 2;
    o.fixed_angle = trial % 4 == 3;
    const symbolic::Model m = symbolic::load_model_text(testing::random_model_text(gen, o), "r.yaml");
    std::map<std::string, double> fix;
    if (o.fixed_angle) fix["A"] = 35;
    std::unique_ptr<testing::DesignFixture> s;
    try {
      s = design_fixture(m, trial % 3 == 0 ? CriterionKind::D : CriterionKind::Ds, 6.0, fix);
    } catch (const InputError& e) {
      // No parameter of interest identifiable: only D applies (the message says so).
      CHECK(std::string(e.what()).find("only the D criterion") != std::string::npos);
      continue;
    }
    INFO("trial " << trial << " coordinates " << s->design.coordinates.size());
    CHECK(s->design.coordinates.size() == s->analysis.identifiability.rank);
    CHECK(s->design.projection_residual < 1e-9);
    const auto approx = numeric::approximate_optimum(s->design, 1);
    // On a 6 deg step the candidates' optimum certifies itself on the candidates; over the
    // continuum it may be beaten (the bound against the continuum is the lower one).
    CHECK(approx.efficiency_bound_candidates > 1 - 1e-4);
    CHECK(approx.efficiency_bound <= approx.efficiency_bound_candidates);
    CHECK(approx.continuum.obtained);
    const auto e = numeric::free_design(s->design, s->design.coordinates.size() + 2, approx, {1, 2});
    CHECK(e.estimable);
    CHECK(e.efficiency_bound > 0);
    CHECK(e.efficiency_bound <= 1);
    CHECK(e.efficiency_bound <= e.utility / approx.utility * (1 + 1e-9));
    ++designed;
  }
  CHECK(designed >= 5);
}

TEST_CASE("the comparative study of the seed: sizes, grids against free programs", "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::Ds, 5.0);
  const auto grids = numeric::comparison_grids(s->analysis);
  REQUIRE(grids.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) CHECK(grids[i] == std::vector<std::size_t>{3, 3 + i});
  CHECK(numeric::comparison_grids(s->analysis, {0, 4}).size() == 2);
  CHECK_THROWS_AS(numeric::comparison_grids(s->analysis, {3, 2}), InputError);
  const auto c = numeric::compare_designs(s->design, grids, {1, 2});
  REQUIRE(c.rows.size() == 4);
  for (const auto& row : c.rows) {
    // The free search starts from the grid too, so the free program is never worse.
    CHECK(row.free.utility >= row.grid.utility * (1 - 1e-12));
    CHECK(row.grid_vs_free <= 1 + 1e-12);
    CHECK(row.free.efficiency_bound <= 1);
    CHECK(row.grid.efficiency_bound > 0.5);
    // w0's regressor is 1: no program of N measurements estimates it better than 0.01/sqrt(N).
    const double floor_w0 = 0.01 / std::sqrt(static_cast<double>(row.positions));
    CHECK(*row.free.std[0] >= floor_w0 * (1 - 1e-9));
    CHECK(*row.grid.std[0] >= floor_w0 * (1 - 1e-9));
    CHECK(*row.free.std[0] <= floor_w0 * 1.2);
  }
  for (std::size_t i = 1; i < 4; ++i) CHECK(*c.rows[i].grid.std[0] < *c.rows[i - 1].grid.std[0]);
  // 3 and 4 equally spaced alpha2 values from 0 alias; 5 and 6 do not.
  CHECK_FALSE(c.rows[0].equal.estimable);
  CHECK_FALSE(c.rows[1].equal.estimable);
  CHECK(c.rows[2].equal.estimable);
  CHECK(c.rows[3].equal.estimable);
  CHECK(c.rows[3].equal_vs_grid < 1);
  // From half a step: 3 values of alpha2 (60, 180, 300) still alias, sin 2 alpha2 = sin alpha2;
  // 4 values (45, 135, 225, 315) no longer lose sin 2 alpha2 and identify everything.
  CHECK_FALSE(c.rows[0].equal_half.estimable);
  CHECK(c.rows[1].equal_half.estimable);
  CHECK(c.rows[1].equal_half.grid_deg[1] == std::vector<double>{45, 135, 225, 315});
  CHECK(c.rows[1].equal_half.grid_deg[0] == std::vector<double>{60, 180, 300});
  CHECK(c.rows[1].equal_half_vs_grid <= 1 + 1e-12);
  CHECK(c.rows[1].equal_half_vs_free > 0);
}

TEST_CASE("grid values close to each other are found, across 360 on a circle", "[numeric][design]") {
  using V = std::vector<std::vector<double>>;
  CHECK(numeric::close_values({45, 135, 225, 315}, true, 1).empty());
  CHECK(numeric::close_values({145.74, 145.75, 145.76, 325.74, 325.76}, true, 1) ==
        V{{145.74, 145.75, 145.76}, {325.74, 325.76}});
  // Across 360: 359.5 and 0.2 are 0.7 deg apart on the circle, not on a limited range.
  CHECK(numeric::close_values({0.2, 90, 359.5}, true, 1) == V{{359.5, 0.2}});
  CHECK(numeric::close_values({0.2, 90, 359.5}, false, 1).empty());
  CHECK(numeric::close_values({0, 0.5, 1, 1.5}, true, 1) == V{{0, 0.5, 1, 1.5}});
  CHECK(numeric::close_values({10}, true, 1).empty());
  CHECK(numeric::close_values({10, 10.5, 30}, false, 1) == V{{10, 10.5}});
}

TEST_CASE("the comparative study refined off the candidates: no worse, free no worse than grid",
          "[numeric][design][seed][continuum]") {
  const auto s = seed(CriterionKind::Ds, 10.0);
  const auto grids = numeric::comparison_grids(s->analysis);
  const auto on = numeric::compare_designs(s->design, grids, {1, 1});
  const auto off = numeric::compare_designs(s->design, grids, {1, 1}, 0.01);
  CHECK(on.resolution_deg == 0);
  CHECK(off.resolution_deg == 0.01);
  REQUIRE(on.rows.size() == off.rows.size());
  int refined = 0;
  for (std::size_t i = 0; i < on.rows.size(); ++i) {
    const auto &c = on.rows[i], &r = off.rows[i];
    INFO("row " << i);
    CHECK_FALSE(c.grid_refinement.refined);
    CHECK(r.grid.utility >= c.grid.utility);
    CHECK(r.free.utility >= c.free.utility);
    CHECK(r.free.utility >= r.grid.utility * (1 - 1e-12));
    CHECK(r.grid.grid_deg.size() == 2);
    CHECK(r.grid.positions_deg.size() == c.positions);
    CHECK(r.free.positions_deg.size() == c.positions);
    // The equally spaced grids are what they are.
    CHECK(r.equal.positions_deg == c.equal.positions_deg);
    refined += r.grid_refinement.refined + r.free_refinement.refined;
  }
  // A 10 deg step is coarse: the refinement finds better positions.
  CHECK(refined >= 4);
}

TEST_CASE("the program study reuses the comparison for its criterion", "[numeric][design][seed]") {
  const auto s = seed(CriterionKind::Ds, 10.0);
  numeric::StudyRequest r;
  r.criteria = {CriterionKind::Ds, CriterionKind::D};
  r.step_deg = 10;
  r.exchange = {1, 1};
  const auto st = numeric::program_study(s->analysis, s->model.constant_values(), r);
  REQUIRE(st.criteria.size() == 2);
  REQUIRE(st.comparison.rows.size() == 4);
  CHECK(st.criteria[0].grid.positions_deg == st.comparison.rows.back().grid.positions_deg);
  CHECK(st.criteria[0].counts == std::vector<std::size_t>{3, 6});
  CHECK(st.criteria[1].setup.criterion.kind == CriterionKind::D);
  CHECK(st.criteria[1].free.positions_deg.size() == 18);
  CHECK(st.criteria[1].free.utility >= st.criteria[1].grid.utility * (1 - 1e-12));
  CHECK(st.criteria[1].grid.efficiency_bound > 0.9);
}

TEST_CASE("the program study is the same on one thread and on several", "[numeric][design][seed]") {
  // Its searches run side by side, each on its own generator: the programs and their
  // figures do not depend on the threads, to the last bit.
  const auto s = seed(CriterionKind::Ds, 10.0);
  numeric::StudyRequest r;
  r.criteria = {CriterionKind::D, CriterionKind::Ds};
  r.step_deg = 10;
  r.exchange = {1, 2};
  const auto study = [&](const char* threads) {
    ::setenv("HARMONID_THREADS", threads, 1);
    auto st = numeric::program_study(s->analysis, s->model.constant_values(), r);
    ::unsetenv("HARMONID_THREADS");
    return st;
  };
  const auto one = study("1"), three = study("3");
  CHECK(numeric::worker_count() >= 1);
  REQUIRE(one.comparison.rows.size() == three.comparison.rows.size());
  for (std::size_t k = 0; k < one.comparison.rows.size(); ++k) {
    const auto &a = one.comparison.rows[k], &b = three.comparison.rows[k];
    CHECK(a.grid.positions_deg == b.grid.positions_deg);
    CHECK(a.free.positions_deg == b.free.positions_deg);
    CHECK(a.free.utility == b.free.utility);
    CHECK(a.free.efficiency_bound == b.free.efficiency_bound);
    CHECK(a.equal_half.utility == b.equal_half.utility);
  }
  REQUIRE(one.criteria.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(one.criteria[i].grid.positions_deg == three.criteria[i].grid.positions_deg);
    CHECK(one.criteria[i].free.positions_deg == three.criteria[i].free.positions_deg);
    CHECK(one.criteria[i].approximate.utility == three.criteria[i].approximate.utility);
  }
  // The D criterion's programs are its own, not the compared criterion's.
  CHECK(one.criteria[0].setup.criterion.kind == CriterionKind::D);
  CHECK(one.criteria[1].free.positions_deg == one.comparison.rows.back().free.positions_deg);
}

TEST_CASE("tasks side by side: every index once, the lowest index's exception", "[numeric][parallel]") {
  for (const char* threads : {"1", "2", "5"}) {
    INFO(threads);
    ::setenv("HARMONID_THREADS", threads, 1);
    std::vector<int> hits(37, 0);
    numeric::parallel_for(hits.size(), [&](std::size_t i) { hits[i] += static_cast<int>(i) + 1; });
    for (std::size_t i = 0; i < hits.size(); ++i) CHECK(hits[i] == static_cast<int>(i) + 1);
    std::vector<int> ran(10, 0);
    CHECK_THROWS_WITH(numeric::parallel_for(ran.size(),
                                            [&](std::size_t i) {
                                              ran[i] = 1;
                                              if (i == 3 || i == 7) throw std::runtime_error("task " + std::to_string(i));
                                            }),
                      "task 3");
    // The other tasks still ran.
    for (int x : ran) CHECK(x == 1);
    numeric::parallel_for(0, [](std::size_t) { FAIL("no task"); });
  }
  ::setenv("HARMONID_THREADS", "0", 1);  // out of range: the hardware's count
  CHECK(numeric::worker_count() >= 1);
  ::unsetenv("HARMONID_THREADS");
}

TEST_CASE("a modest step for quick studies", "[numeric][design][seed]") {
  // The seed: 8 coordinates, one channel; 2 deg gives 180 x 180 x 8 = 259200 numbers.
  CHECK(numeric::modest_step(testing::seed_at_90(), 2, 300000) == 2);
  CHECK(numeric::modest_step(testing::seed_at_90(), 2, 120000) == 3);  // 120 x 120 x 8 = 115200
  CHECK(numeric::modest_step(testing::seed_at_90(), 1, 2000000) == 1);
  CHECK(numeric::modest_step(testing::seed_at_90(), 2, 10) == 45);     // nothing fits: the coarsest
}

TEST_CASE("grid counts from NAME=COUNT, in the order of the program angles", "[numeric][design][seed]") {
  const symbolic::Model& m = testing::seed_model();
  CHECK(numeric::grid_counts(m, {{"alpha2", 6}, {"alpha1", 3}}, false, "--grid") == std::vector<std::size_t>{3, 6});
  CHECK(numeric::grid_counts(m, {{"alpha2", 5}}, true, "--grid") == std::vector<std::size_t>{0, 5});
  CHECK(numeric::grid_counts(m, {}, true, "--grid") == std::vector<std::size_t>{0, 0});
  CHECK_THROWS_WITH(numeric::grid_counts(m, {{"alpha2", 5}}, false, "--grid"),
                    "--grid: no count for the program angle 'alpha1'");
  CHECK_THROWS_WITH(numeric::grid_counts(m, {{"beta", 3}}, true, "--grid"),
                    "--grid beta=3: 'beta' is not an angle of dtg-horizontal-stand (program angles: alpha1, alpha2)");
  CHECK_THROWS_WITH(numeric::grid_counts(m, {{"A", 3}}, true, "--grid"), Catch::Contains("'A' is a fixed angle"));
  for (double bad : {0.0, -2.0, 2.5, 2e6, std::nan("")})
    CHECK_THROWS_WITH(numeric::grid_counts(m, {{"alpha1", bad}}, true, "--grid"),
                      Catch::EndsWith("a count must be a positive integer"));
}

TEST_CASE("the command's design setup: the default step and the angles fixed by invariance",
          "[numeric][design][seed]") {
  const symbolic::Model& m = testing::seed_model();
  const numeric::FixedAngleAnalysis f = numeric::analysis_with_fixed_angles(m, {});
  REQUIRE(f.by_invariance == std::vector<std::string>{"A"});
  const numeric::DesignSetup chosen = numeric::design_setup(f, m.constant_values(), CriterionKind::Ds, std::nan(""));
  CHECK(chosen.step_chosen);
  CHECK(chosen.fixed_by_invariance == std::vector<std::string>{"A"});
  // One channel, eight coordinates: the 1 deg candidates (360 x 360) times 8 x 8 fit 1e7.
  CHECK(chosen.step_deg == numeric::modest_step(f.analysis, 1, numeric::kDefaultDesignWork / 8));
  CHECK(chosen.step_deg == 1);
  const numeric::DesignSetup given = numeric::design_setup(f, m.constant_values(), CriterionKind::Ds, 10);
  CHECK_FALSE(given.step_chosen);
  CHECK(given.step_deg == 10);
  CHECK(given.candidates.values_deg[0].size() == 36);
}

}  // namespace HARMONID_TEST_UNIT
