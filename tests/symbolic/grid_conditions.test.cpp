// Grid conditions: the per-angle minima, and the Pareto set of grid sizes of all program
// angles together, with its witnesses and proofs, on fixed examples and on random models.
#include "symbolic/grid_conditions.h"

#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "fixtures/models.h"
#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/random.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using namespace harmonid::symbolic;
using Proof = GridShortfall::Proof;
using Sizes = std::vector<std::vector<int>>;

namespace {

Sizes minimal_sizes(const GridConditions& g) {
  Sizes out;
  for (const auto& mg : g.minimal) out.push_back(mg.sizes);
  return out;
}

const GridShortfall& smaller(const MinimalGrid& mg, const std::vector<int>& sizes) {
  for (const auto& sf : mg.smaller)
    if (sf.sizes == sizes) return sf;
  FAIL("no smaller size " << sizes.size());
  return mg.smaller.front();
}

// The numeric rank of the grid of `values` (degrees per program angle), at `constants`.
std::size_t grid_rank(const numeric::Evaluator& ev, const std::vector<std::vector<double>>& values) {
  std::vector<numeric::Position> positions;
  std::vector<std::size_t> idx(values.size(), 0);
  for (bool more = true; more;) {
    numeric::Position pos;
    for (std::size_t j = 0; j < values.size(); ++j) pos.push_back(numeric::radians(values[j][idx[j]]));
    positions.push_back(pos);
    std::size_t j = 0;
    while (j < values.size() && ++idx[j] == values[j].size()) idx[j++] = 0;
    more = j < values.size();
  }
  return numeric::numeric_rank(ev.matrix(positions)).rank;
}

std::vector<std::vector<double>> random_grid(Random& rnd, const std::vector<int>& sizes) {
  std::vector<std::vector<double>> v(sizes.size());
  for (std::size_t j = 0; j < sizes.size(); ++j)
    for (int i = 0; i < sizes[j]; ++i) v[j].push_back(rnd.uniform(0.0, 360.0));
  return v;
}

// A random model of `min_angles` to min_angles + angle_kinds - 1 program angles (by the
// trial number, as its other options), analyzed, with its constants at random values in
// [0.5, 2.5], independent of the model's. Built in place: the analysis refers to the model.
struct RandomTrial {
  RandomTrial(std::mt19937& gen, Random& rnd, int trial, int min_angles, int angle_kinds)
      : text(testing::random_model_text(gen, options(trial, min_angles, angle_kinds))),
        model(load_model_text(text, "random.yaml")),
        analysis(analyze(model)) {
    for (const auto& c : model.constants) constants[c.name] = rnd.uniform(0.5, 2.5);
  }
  static testing::RandomModelOptions options(int trial, int min_angles, int angle_kinds) {
    testing::RandomModelOptions o;
    o.program_angles = min_angles + trial % angle_kinds;
    o.parameters = 3 + trial % 4;
    o.channels = 1 + trial % 2;
    o.max_harmonic = 1 + trial % 2;
    return o;
  }
  const std::string text;
  const Model model;
  const Analysis analysis;
  std::map<std::string, double> constants;
};

}  // namespace

TEST_CASE("accelerometer triad on a two-axis stand: 2 x 3, not the grid of two values each",
          "[symbolic][grid_conditions]") {
  const Model m = load_model_file(std::string(HARMONID_TEST_FIXTURES) + "/accelerometer-triad-two-axis.yaml");
  const Analysis a = analyze(m);
  const GridConditions& g = a.grid;
  REQUIRE(a.identifiability.rank == 15);
  REQUIRE(g.per_angle.size() == 2);
  // alpha1: two values, by the groups' functions. alpha2: three, though its groups only
  // show two: with two values of alpha2 as indeterminates (alpha1 over its continuum) the
  // exact rank is 14, so no grid with two values of alpha2 identifies the triad (the
  // report of "2 x 3 or 3 x 2" was wrong about 3 x 2: its rank is 14, numerically too).
  CHECK(g.per_angle[0].minimum == 2);
  CHECK(g.per_angle[0].certified);
  CHECK_FALSE(g.per_angle[0].exact_bound);
  CHECK(g.per_angle[1].minimum == 3);
  CHECK(g.per_angle[1].lower_bound == 3);
  CHECK(g.per_angle[1].exact_bound);
  CHECK(g.per_angle[1].certified);
  REQUIRE(minimal_sizes(g) == Sizes{{2, 3}});
  const MinimalGrid& mg = g.minimal[0];
  CHECK(mg.positions == 6);
  CHECK(mg.proved_minimal);
  REQUIRE(mg.smaller.size() == 2);
  // 2 x 2: 4 positions x 3 channels give at most 12 of the 15 directions.
  const GridShortfall& s22 = smaller(mg, {2, 2});
  CHECK(s22.proof == Proof::counting);
  CHECK(s22.combinations == 4);
  CHECK(s22.groups == 3);
  CHECK(s22.at_most == 12);
  CHECK(s22.needed == 15);
  CHECK(s22.counted == std::vector<std::size_t>{0, 1});
  CHECK(s22.rank_seen == 11);  // the user's figure for the 2 x 2 grid
  const GridShortfall& s13 = smaller(mg, {1, 3});
  CHECK(s13.proof == Proof::counting);
  CHECK(s13.at_most == 9);
  CHECK(g.joint);  // the per-angle minima are 2 x 3 here
  CHECK(g.search_complete);

  // Independently, in floating point: the witness has full rank, 2 x 2 and 3 x 2 never.
  const numeric::Evaluator ev(a.problem, m.constant_values());
  CHECK(grid_rank(ev, mg.witness) == 15);
  Random rnd(5);
  for (int t = 0; t < 3; ++t) {
    CHECK(grid_rank(ev, random_grid(rnd, {2, 2})) == 11);
    CHECK(grid_rank(ev, random_grid(rnd, {3, 2})) == 14);
    CHECK(grid_rank(ev, random_grid(rnd, {7, 2})) == 14);
  }
}

TEST_CASE("gyro triad on a three-axis stand: six positions, not one", "[symbolic][grid_conditions]") {
  const Model m = load_model_file(testing::shipped_model_path("gyro-triad-three-axis"));
  const Analysis a = analyze(m);
  const GridConditions& g = a.grid;
  REQUIRE(a.identifiability.rank == 14);
  for (const auto& mv : g.per_angle) CHECK(mv.minimum == 1);
  // The per-angle minima make one position: 3 rows for 14 unknowns.
  CHECK_FALSE(g.joint);
  CHECK(g.joint_shortfall.proof == Proof::counting);
  CHECK(g.joint_shortfall.combinations == 1);
  CHECK(g.joint_shortfall.at_most == 3);
  // 5 positions would do by counting (15 rows) but none does; every grid of 6 positions
  // with 1, 2 and 3 values, and 2 x 2 x 2.
  CHECK(minimal_sizes(g) == Sizes{{1, 2, 3}, {1, 3, 2}, {2, 1, 3}, {2, 3, 1}, {3, 1, 2}, {3, 2, 1}, {2, 2, 2}});
  for (const auto& mg : g.minimal) {
    INFO(mg.sizes[0] << mg.sizes[1] << mg.sizes[2]);
    CHECK(mg.proved_minimal);
    for (const auto& sf : mg.smaller) {
      CHECK(sf.proof == Proof::counting);
      CHECK(sf.at_most < 14);
    }
  }
  const GridShortfall& s = smaller(g.minimal[0], {1, 2, 2});
  CHECK(s.combinations == 4);
  CHECK(s.groups == 3);
  CHECK(s.at_most == 12);
  const numeric::Evaluator ev(a.problem, m.constant_values());
  for (const auto& mg : g.minimal) CHECK(grid_rank(ev, mg.witness) == 14);
}

TEST_CASE("seed: the 3 x 3 grid, proved minimal, with A symbolic and at 90 deg",
          "[symbolic][grid_conditions][seed]") {
  for (bool fixed : {false, true}) {
    INFO(fixed);
    AnalysisOptions o;
    if (fixed) o.fix["A"] = 90;
    const Analysis a = analyze(testing::seed_model(), o);
    const GridConditions& g = a.grid;
    REQUIRE(minimal_sizes(g) == Sizes{{3, 3}});
    const MinimalGrid& mg = g.minimal[0];
    CHECK(mg.proved_minimal);
    CHECK(g.joint);
    CHECK(g.joint_witness == mg.witness);
    for (const auto& sizes : Sizes{{2, 3}, {3, 2}}) {
      const GridShortfall& sf = smaller(mg, sizes);
      CHECK(sf.proved());
      CHECK(sf.at_most < sf.needed);
    }
    // The witness is well conditioned (a random one reaches 1e3 and more).
    CHECK(mg.condition > 0);
    CHECK(mg.condition < 100);
  }
}

TEST_CASE("a grid size proved short by its exact rank with indeterminate values",
          "[symbolic][grid_conditions]") {
  // y = b + s cos(a2) + (m1 sin(a1) + m2 cos(a1)) sin(a2): four positions for four unknowns,
  // and every count and group bound allows 2 x 2; but with two values of a1 the functions 1,
  // sin(a1), cos(a1) satisfy one relation, the same at every value of a2, and a direction
  // hides. The exact rank of 2 x 2 with its four values as indeterminates is 3.
  const Model m = load_model_text(R"(name: exact-toy
angles:
  a1: {}
  a2: {}
parameters:
  p: [b, s, m1, m2]
measurements:
  y: b + s*cos(a2) + m1*sin(a1)*sin(a2) + m2*cos(a1)*sin(a2)
)",
                                  "exact-toy.yaml");
  const Analysis a = analyze(m);
  const GridConditions& g = a.grid;
  REQUIRE(a.identifiability.rank == 4);
  REQUIRE(minimal_sizes(g) == Sizes{{2, 3}, {3, 2}});
  for (const auto& mg : g.minimal) {
    CHECK(mg.proved_minimal);
    const GridShortfall& sf = smaller(mg, {2, 2});
    CHECK(sf.proof == Proof::exact);
    CHECK(sf.at_most == 3);
    CHECK(sf.needed == 4);
    CHECK(sf.counted == std::vector<std::size_t>{0, 1});
  }
  CHECK_FALSE(g.joint);
  CHECK(g.joint_shortfall.proof == Proof::exact);
  const numeric::Evaluator ev(a.problem, m.constant_values());
  Random rnd(3);
  for (int t = 0; t < 3; ++t) CHECK(grid_rank(ev, random_grid(rnd, {2, 2})) == 3);
}

TEST_CASE("well-spread witnesses: equally spaced values where they have full rank",
          "[symbolic][grid_conditions]") {
  // One angle with harmonics up to 1: three values from 0 deg (cos and sin of 120 deg are
  // algebraic, certified through roots of unity modulo a prime) are the best grid.
  const Model m = load_model_text("name: spaced\nangles:\n  t: {}\nparameters:\n  p: [p0, p1, p2]\n"
                                  "measurements:\n  y: p0 + p1*cos(t) + p2*sin(t)\n",
                                  "spaced.yaml");
  const Analysis a = analyze(m);
  REQUIRE(minimal_sizes(a.grid) == Sizes{{3}});
  const MinimalGrid& mg = a.grid.minimal[0];
  CHECK(mg.equally_spaced);
  CHECK(mg.witness == std::vector<std::vector<double>>{{0, 120, 240}});
  CHECK(mg.condition == Approx(1.0));
}

TEST_CASE("a witness that no equally spaced grid gives is polished towards good conditioning",
          "[symbolic][grid_conditions][seed]") {
  // The seed's 3 x 3 grid has no equally spaced witness (no three equally spaced values of
  // alpha2 work). The best of the random grids had condition numbers of 4 to 10 (6.4 with
  // seed 1); the local search from it ends at a local optimum: at A = 90 deg near the
  // D-optimal grid's 1.45, with A symbolic below 5, alpha1 keeping its equally spaced values.
  for (unsigned seed = 1; seed <= 6; ++seed) {
    for (bool fixed : {false, true}) {
      INFO("seed " << seed << (fixed ? " at A = 90" : " A symbolic"));
      AnalysisOptions o;
      o.seed = seed;
      if (fixed) o.fix["A"] = 90;
      const Analysis a = analyze(testing::seed_model(), o);
      REQUIRE(minimal_sizes(a.grid) == Sizes{{3, 3}});
      const MinimalGrid& mg = a.grid.minimal[0];
      CHECK_FALSE(mg.equally_spaced);
      CHECK(mg.condition > 1);
      CHECK(mg.condition < (fixed ? 2.5 : 5.0));
      // Still a witness: full rank in floating point at the values it prints.
      // With A symbolic, at a generic azimuth (the analysis holds for almost every A).
      std::map<std::string, double> at;
      if (!fixed) at["A"] = 37;
      const numeric::Evaluator ev(a.problem, testing::seed_model().constant_values(), at);
      CHECK(grid_rank(ev, mg.witness) == a.identifiability.rank);
    }
  }
}

TEST_CASE("a per-angle witness takes the minimal grid's values: one set of values, full rank with the other angles free",
          "[symbolic][grid_conditions][seed]") {
  // The seed: 3 values of alpha2 suffice, shown with the 3 x 3 grid's polished values (no 3
  // equally spaced ones work), not with random ones; alpha1 keeps 0, 120, 240.
  for (bool fixed : {false, true}) {
    INFO((fixed ? "at A = 90" : "A symbolic"));
    AnalysisOptions o;
    if (fixed) o.fix["A"] = 90;
    const Analysis a = analyze(testing::seed_model(), o);
    REQUIRE(minimal_sizes(a.grid) == Sizes{{3, 3}});
    REQUIRE(a.grid.joint);
    REQUIRE(a.grid.per_angle.size() == 2);
    CHECK(a.grid.per_angle[0].witness_degrees == std::vector<double>{0, 120, 240});
    CHECK(a.grid.per_angle[1].witness_degrees == a.grid.minimal[0].witness[1]);
    CHECK(a.grid.joint_witness == a.grid.minimal[0].witness);
  }
  // Random models: every per-angle witness has full rank with the other angles at many
  // random values (their continuum), whichever way it was found.
  std::mt19937 gen(515);
  Random rnd(29);
  int checked = 0, adopted = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const RandomTrial model(gen, rnd, trial, 2, 2);
    INFO(model.text);
    const Analysis& a = model.analysis;
    const numeric::Evaluator ev(a.problem, model.constants);
    for (std::size_t j = 0; j < a.grid.per_angle.size(); ++j) {
      const MinimumValues& mv = a.grid.per_angle[j];
      if (mv.witness_degrees.empty()) continue;
      REQUIRE(mv.witness_degrees.size() == static_cast<std::size_t>(mv.minimum));
      std::vector<std::vector<double>> values(a.grid.per_angle.size());
      for (std::size_t k = 0; k < values.size(); ++k)
        values[k] = k == j ? mv.witness_degrees : random_grid(rnd, {7})[0];
      CHECK(grid_rank(ev, values) == a.identifiability.rank);
      ++checked;
      if (a.grid.joint && mv.witness_degrees == a.grid.joint_witness[j]) ++adopted;
    }
  }
  CHECK(checked >= 20);
  CHECK(adopted > 0);
}

TEST_CASE("the same seed gives the same minimal grids and witnesses", "[symbolic][grid_conditions]") {
  AnalysisOptions o;
  o.seed = 7;
  const Model m = load_model_file(testing::shipped_model_path("gyro-triad-three-axis"));
  const Analysis a = analyze(m, o), b = analyze(m, o);
  REQUIRE(a.grid.minimal.size() == b.grid.minimal.size());
  for (std::size_t i = 0; i < a.grid.minimal.size(); ++i) {
    CHECK(a.grid.minimal[i].sizes == b.grid.minimal[i].sizes);
    CHECK(a.grid.minimal[i].witness == b.grid.minimal[i].witness);
  }
}

TEST_CASE("random models: every witness has full rank and every size proved short is short, numerically",
          "[symbolic][grid_conditions][property]") {
  std::mt19937 gen(4242);
  Random rnd(11);
  int witnesses = 0, shortfalls = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const RandomTrial model(gen, rnd, trial, 1, 3);
    INFO(model.text);
    const Analysis& a = model.analysis;
    const GridConditions& g = a.grid;
    const std::size_t r = a.identifiability.rank;
    REQUIRE_FALSE(g.minimal.empty());
    const numeric::Evaluator ev(a.problem, model.constants);
    for (std::size_t i = 0; i < g.minimal.size(); ++i) {
      const MinimalGrid& mg = g.minimal[i];
      // An antichain in order of positions.
      for (std::size_t k = 0; k < i; ++k) {
        CHECK(g.minimal[k].positions <= mg.positions);
        bool below = true;
        for (std::size_t j = 0; j < mg.sizes.size(); ++j) below = below && g.minimal[k].sizes[j] <= mg.sizes[j];
        CHECK_FALSE(below);
      }
      REQUIRE(mg.witness.size() == mg.sizes.size());
      for (std::size_t j = 0; j < mg.sizes.size(); ++j) CHECK(mg.witness[j].size() == static_cast<std::size_t>(mg.sizes[j]));
      CHECK(grid_rank(ev, mg.witness) == r);
      ++witnesses;
      for (const auto& sf : mg.smaller) {
        if (!sf.proved()) continue;
        for (int t = 0; t < 3; ++t) CHECK(grid_rank(ev, random_grid(rnd, sf.sizes)) < r);
        ++shortfalls;
      }
    }
  }
  CHECK(witnesses >= 16);
  CHECK(shortfalls > 0);
}

}  // namespace HARMONID_TEST_UNIT
