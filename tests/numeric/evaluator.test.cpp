#include "numeric/evaluator.h"

#include <catch2/catch.hpp>

#include <random>

#include "fixtures/models.h"
#include "numeric/rank.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

std::vector<numeric::Position> grid(const std::vector<double>& a1, const std::vector<double>& a2) {
  std::vector<numeric::Position> out;
  for (double x : a1)
    for (double y : a2) out.push_back({numeric::radians(x), numeric::radians(y)});
  return out;
}

std::vector<double> equal_steps(int n, double start) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(start + 360.0 * i / n);
  return v;
}

}  // namespace

TEST_CASE("fast evaluation equals GiNaC evaluation", "[numeric][evaluator][property]") {
  std::mt19937 gen(99);
  for (int trial = 0; trial < 10; ++trial) {
    testing::RandomModelOptions o;
    o.program_angles = 1 + trial % 3;
    o.parameters = 4;
    o.channels = 1 + trial % 2;
    const symbolic::Model m = symbolic::load_model_text(testing::random_model_text(gen, o), "r.yaml");
    const symbolic::Analysis a = symbolic::analyze(m);
    const auto values = m.constant_values();
    const numeric::Evaluator ev(a.problem, values);
    GiNaC::exmap subs;
    for (const auto& c : m.constants) subs[c.symbol] = GiNaC::numeric(values.at(c.name));
    std::uniform_real_distribution<double> ang(-3.2, 3.2);
    for (int k = 0; k < 5; ++k) {
      numeric::Position t(a.problem.program.size());
      GiNaC::exmap at = subs;
      for (std::size_t j = 0; j < t.size(); ++j) {
        t[j] = ang(gen);
        at[m.angles[a.problem.program[j]].symbol] = GiNaC::numeric(t[j]);
      }
      const Eigen::MatrixXd h = ev.regressors(t);
      const Eigen::VectorXd u = ev.known(t);
      for (std::size_t c = 0; c < m.channels.size(); ++c) {
        // The whole channel: sum_p h_p x_p + u at x = (1, 2, 3, ...).
        GiNaC::exmap xs = at;
        double fast = u(c);
        for (std::size_t q = 0; q < m.parameters.size(); ++q) {
          xs[m.parameters[q].symbol] = GiNaC::numeric(static_cast<int>(q + 1));
          fast += h(c, q) * static_cast<double>(q + 1);
        }
        const double exact = GiNaC::ex_to<GiNaC::numeric>(
                                 GiNaC::evalf(m.channels[c].expression.subs(xs))).to_double();
        CHECK(std::fabs(fast - exact) <= 1e-12 * std::max(1.0, std::fabs(exact)));
      }
    }
  }
}

TEST_CASE("seed grids at A = 90: equal steps alias as the paper's facts say",
          "[numeric][evaluator][seed]") {
  symbolic::AnalysisOptions o;
  o.fix["A"] = 90;
  const symbolic::Analysis a = symbolic::analyze(seed_model(), o);
  const numeric::Evaluator ev(a.problem, seed_model().constant_values());
  const auto rank = [&](int n2, double start) {
    return numeric::numeric_rank(ev.matrix(grid(equal_steps(3, 0), equal_steps(n2, start)))).rank;
  };
  CHECK(rank(3, 0) < 8);   // sin(2 a2) = -sin(a2) on the grid
  CHECK(rank(4, 0) < 8);   // sin(2 a2) vanishes on the grid
  CHECK(rank(5, 0) == 8);
  CHECK(rank(6, 0) == 8);
  CHECK(rank(4, 45) == 8);
  // Two values of alpha1 can never do.
  CHECK(numeric::numeric_rank(ev.matrix(grid({0, 90}, equal_steps(6, 0)))).rank < 8);
}

}  // namespace HARMONID_TEST_UNIT
