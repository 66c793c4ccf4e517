#include "numeric/simulate.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "fixtures/command.h"
#include "fixtures/models.h"
#include "fixtures/simulate.h"
#include "numeric/estimate.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

std::size_t param(const std::string& name) { return *seed_model().find_parameter(name); }

const numeric::Program& program_3x6() {
  static const numeric::Program p = numeric::read_program_csv(
      std::string(HARMONID_TEST_MODELS) + "/programs/dtg-3x6.csv", seed_model());
  return p;
}

const numeric::Truth& truth() {
  static const numeric::Truth t = numeric::read_truth_file(
      std::string(HARMONID_TEST_MODELS) + "/truth/dtg-horizontal-stand.yaml", seed_model());
  return t;
}

numeric::Simulation run(double azimuth, std::size_t trials, std::uint64_t seed,
                        const std::vector<std::string>& omit = {}) {
  numeric::SimulateOptions o;
  o.estimator.fix["A"] = azimuth;
  o.estimator.omit = omit;
  o.trials = trials;
  o.seed = seed;
  return numeric::simulate(seed_model(), program_3x6(), truth(), o);
}

double truth_of(const std::string& name) { return truth().values[param(name)]; }

// The predicted std of every identifiable parameter, computed apart from the estimator:
// the inverse of M^T M / sigma^2 on the identifiable columns.
std::map<std::string, double> independent_std(const numeric::Simulation& s,
                                              const std::vector<std::string>& names) {
  const Eigen::MatrixXd& full = s.estimator.full;
  Eigen::MatrixXd m(full.rows(), static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j)
    m.col(static_cast<Eigen::Index>(j)) = full.col(static_cast<Eigen::Index>(param(names[j])));
  const double sigma = 0.01;  // the seed model's noise
  const Eigen::MatrixXd cov = (m.transpose() * m).inverse() * sigma * sigma;
  std::map<std::string, double> out;
  for (std::size_t j = 0; j < names.size(); ++j)
    out[names[j]] = std::sqrt(cov(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)));
  return out;
}

}  // namespace

TEST_CASE("at A = 90 deg the drift estimates are not biased by the stand errors",
          "[numeric][simulate]") {
  const numeric::Simulation s = run(90, 2000, 1);
  const std::vector<std::string> visible = {"w0", "wX", "wY", "wZ", "wYZ", "er1", "PsiX", "PsiZ"};
  const auto expected_std = independent_std(s, visible);
  for (const std::string& name : visible) {
    INFO(name);
    const auto& ps = s.parameters[param(name)];
    REQUIRE(ps.stats);
    const auto& st = *ps.stats;
    CHECK(st.truth == truth_of(name));
    CHECK(st.predicted_bias == 0);
    CHECK(std::fabs(st.program_bias) <= 1e-12 * (1 + std::fabs(truth_of(name))));
    CHECK(st.predicted_std == Approx(expected_std.at(name)).epsilon(1e-9));
    CHECK(std::fabs(st.mean_error) <= 4 * st.standard_error);
    CHECK(st.std == Approx(st.predicted_std).epsilon(0.05));
  }
  // er3 and gP are invisible at A = 90: not estimated, and they bias nothing.
  CHECK_FALSE(s.parameters[param("er3")].stats);
  CHECK_FALSE(s.parameters[param("gP")].stats);
  CHECK(truth_of("er3") != 0);
  CHECK(truth_of("gP") != 0);
  CHECK(s.interest_estimated);
  CHECK(s.consistent);
  CHECK(s.trials == 2000);
  CHECK(s.seed == 1);
}

TEST_CASE("at A = 60 deg, with er3 and gP left out, w0 and wY are biased as the combinations say",
          "[numeric][simulate]") {
  const numeric::Simulation s = run(60, 2000, 1, {"er3", "gP"});
  const double un = s.estimator.constants.at("U_N");
  const double c = std::cos(60 * M_PI / 180);
  // w0 and gP share the regressor 1 (gP's is -U_N cos A): the estimate of w0 is
  // w0 - U_N cos(A) gP. wY and er3 share cos(alpha2): wY + U_N cos(A) er3.
  const std::map<std::string, double> bias = {{"w0", -un * c * truth_of("gP")},
                                              {"wY", un * c * truth_of("er3")}};
  for (const auto& [name, b] : bias) {
    INFO(name);
    const auto& st = *s.parameters[param(name)].stats;
    CHECK(st.predicted_bias == Approx(b).epsilon(1e-9));
    CHECK(st.program_bias == Approx(b).epsilon(1e-9));
    CHECK(std::fabs(b) > 2 * st.predicted_std);    // larger than the noise of one calibration
    CHECK(std::fabs(b) > 50 * st.standard_error);  // and unmistakable in the mean
    CHECK(std::fabs(st.mean_error - b) <= 4 * st.standard_error);
    CHECK(st.std == Approx(st.predicted_std).epsilon(0.05));
  }
  for (const char* name : {"wX", "wZ", "wYZ", "er1", "PsiX", "PsiZ"}) {
    INFO(name);
    const auto& st = *s.parameters[param(name)].stats;
    CHECK(st.predicted_bias == 0);
    CHECK(std::fabs(st.mean_error) <= 4 * st.standard_error);
    CHECK(st.std == Approx(st.predicted_std).epsilon(0.05));
  }
  CHECK(s.parameters[param("er3")].omitted);
  CHECK(s.consistent);
}

TEST_CASE("at A = 60 deg without omissions the combinations are estimated, unbiased",
          "[numeric][simulate]") {
  const numeric::Simulation s = run(60, 2000, 5);
  for (const char* name : {"w0", "wY", "er3", "gP"})
    CHECK_FALSE(s.parameters[param(name)].stats);
  CHECK_FALSE(s.interest_estimated);
  REQUIRE(s.combinations.size() == 2);
  const double un = s.estimator.constants.at("U_N");
  bool w0_seen = false;
  for (const auto& cs : s.combinations) {
    const auto& coef = s.estimator.combinations[cs.combination].coefficients;
    if (coef(static_cast<Eigen::Index>(param("w0"))) != 0) {
      w0_seen = true;
      const double k = coef(static_cast<Eigen::Index>(param("w0")));
      CHECK(cs.stats.truth / k ==
            Approx(truth_of("w0") - un * 0.5 * truth_of("gP")).epsilon(1e-12));
    }
    CHECK(cs.stats.predicted_bias == 0);
    CHECK(std::fabs(cs.stats.mean_error) <= 4 * cs.stats.standard_error);
    CHECK(cs.stats.std == Approx(cs.stats.predicted_std).epsilon(0.05));
  }
  CHECK(w0_seen);
}

TEST_CASE("leaving out a visible parameter: the mean error is the program's bias",
          "[numeric][simulate]") {
  const numeric::Simulation s = run(90, 2000, 3, {"er1"});
  bool biased = false;
  for (const char* name : {"w0", "wY"}) {
    const auto& st = *s.parameters[param(name)].stats;
    CHECK(std::isnan(st.predicted_bias));
    CHECK(std::fabs(st.mean_error - st.program_bias) <= 4 * st.standard_error);
    biased = biased || std::fabs(st.program_bias) > 10 * st.standard_error;
  }
  CHECK(biased);
}

TEST_CASE("simulations are deterministic for a seed", "[numeric][simulate]") {
  const numeric::Simulation a = run(90, 50, 42), b = run(90, 50, 42), c = run(90, 50, 43);
  CHECK(a.first_trial == b.first_trial);
  CHECK(a.parameters[param("w0")].stats->mean == b.parameters[param("w0")].stats->mean);
  CHECK(a.parameters[param("w0")].stats->std == b.parameters[param("w0")].stats->std);
  CHECK(a.first_trial != c.first_trial);
  CHECK(a.parameters[param("w0")].stats->mean != c.parameters[param("w0")].stats->mean);
}

TEST_CASE("one trial estimated from its own data file gives the simulation's estimate",
          "[numeric][simulate]") {
  const numeric::Simulation s = run(60, 1, 9, {"er3", "gP"});
  const numeric::Program data = numeric::first_trial_data(s, program_3x6());
  CHECK(data.rows.size() == 18);
  CHECK(data.fixed_deg.at("A") == 60);
  const numeric::Program back = numeric::parse_program_csv(
      numeric::program_csv(data, true), "D.csv", seed_model(), numeric::DataColumns::Required);
  numeric::EstimatorOptions o;
  o.omit = {"er3", "gP"};
  const numeric::Estimate e = numeric::estimate(seed_model(), back, o);
  for (const char* name : {"w0", "wX", "wY", "er1", "PsiZ"}) {
    INFO(name);
    const auto& st = *s.parameters[param(name)].stats;
    CHECK(std::isnan(st.std));
    CHECK(e.parameters[param(name)].value == Approx(st.mean).epsilon(1e-12));
  }
}

TEST_CASE("a repeated position is measured afresh each time", "[numeric][simulate]") {
  numeric::Program twice = program_3x6();
  for (auto& r : twice.rows) r.repeat = 2;
  numeric::SimulateOptions o;
  o.estimator.fix["A"] = 90;
  o.trials = 10;
  const numeric::Simulation a = numeric::simulate(seed_model(), twice, truth(), o);
  const numeric::Simulation b = run(90, 10, 1);
  CHECK(a.measurements == 36);
  CHECK(a.positions == 18);
  const double ratio = a.parameters[param("w0")].stats->predicted_std /
                       b.parameters[param("w0")].stats->predicted_std;
  CHECK(ratio == Approx(1 / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(numeric::first_trial_data(a, twice).rows.size() == 36);
}

TEST_CASE("simulate rejects bad options", "[numeric][simulate]") {
  numeric::SimulateOptions o;
  o.trials = 0;
  o.estimator.fix["A"] = 90;
  CHECK_THROWS_AS(numeric::simulate(seed_model(), program_3x6(), truth(), o), InputError);
  o.trials = 10;
  o.estimator.fix.clear();
  CHECK_THROWS_WITH(numeric::simulate(seed_model(), program_3x6(), truth(), o),
                    Catch::Contains("the fixed angle A has no value"));
  o.estimator.fix["A"] = 90;
  o.estimator.omit = {"w", "gamma"};
  CHECK_THROWS_WITH(numeric::simulate(seed_model(), program_3x6(), truth(), o),
                    Catch::Contains("every parameter is left out"));
  o.estimator.omit.clear();
  o.estimator.set["nope"] = 1;
  CHECK_THROWS_WITH(numeric::simulate(seed_model(), program_3x6(), truth(), o),
                    Catch::EndsWith(".yaml: " "--set nope: 'nope' is not a constant of the model dtg-horizontal-stand"));
}

TEST_CASE("the first trial as a data file names what it was simulated from", "[numeric][simulate]") {
  const numeric::Simulation s = run(90, 1, 5);
  const std::string csv = numeric::first_trial_csv(s, program_3x6());
  const std::string first = csv.substr(0, csv.find('\n'));
  CHECK(first == "# Measurements simulated by harmonid simulate (the first trial): model dtg-horizontal-stand, "
                 "program " + program_3x6().file + ", truth " + truth().file + ", seed 5");
  const numeric::Program back =
      numeric::parse_program_csv(csv, "D.csv", seed_model(), numeric::DataColumns::Required);
  REQUIRE(back.rows.size() == 18);
  for (std::size_t i = 0; i < back.rows.size(); ++i)
    CHECK(back.rows[i].data[0] == s.first_trial(static_cast<Eigen::Index>(i)));
}

namespace {

using harmonid::testing::mountings_model;
using harmonid::testing::mountings_regressor;
using harmonid::testing::mountings_simulation;

}  // namespace

TEST_CASE("mountings: the estimates' mean error and spread are the predicted ones",
          "[numeric][simulate][mountings]") {
  const symbolic::Model& m = mountings_model();
  const auto f = mountings_simulation(m, 2);
  const numeric::Truth& truth = f.truth;
  const numeric::Simulation s = numeric::simulate(m, f.program, truth, f.options);
  CHECK(s.positions == 9);
  CHECK(s.estimator.full.rows() == 27);
  CHECK(s.estimator.reduced.rank == 14);
  const Eigen::MatrixXd mi = mountings_regressor(f.program);
  const Eigen::MatrixXd inv = (mi.transpose() * mi).inverse();
  for (std::size_t q = 0; q < 14; ++q) {
    INFO(m.parameters[q].name);
    const auto& ps = s.parameters[q];
    REQUIRE(ps.stats);
    const auto& st = *ps.stats;
    const auto k = static_cast<Eigen::Index>(q);
    CHECK(st.truth == truth.values[q]);
    CHECK(st.predicted_bias == 0);
    CHECK(std::fabs(st.program_bias) <= 1e-9 * st.predicted_std);
    CHECK(st.predicted_std == Approx(0.01 * std::sqrt(inv(k, k))).epsilon(1e-9));
    CHECK(std::fabs(st.mean_error) <= 4 * st.standard_error);
    CHECK(st.std == Approx(st.predicted_std).epsilon(0.07));
  }
  CHECK(s.interest_estimated);
  CHECK(s.consistent);
}

TEST_CASE("mountings: leaving out the levelling errors biases the estimates as the program says",
          "[numeric][simulate][mountings]") {
  const symbolic::Model& m = mountings_model();
  auto f = mountings_simulation(m, 3);
  const numeric::Truth& truth = f.truth;
  f.options.estimator.omit = {"lev"};
  const numeric::Simulation s = numeric::simulate(m, f.program, truth, f.options);
  // E x_K^ - x_K = (M_K^T M_K)^-1 M_K^T M_O x_O, on the test's own regressor.
  const Eigen::MatrixXd mi = mountings_regressor(f.program);
  const Eigen::MatrixXd mk = mi.leftCols(12), mo = mi.rightCols(2);
  const Eigen::VectorXd xo = Eigen::Vector2d(truth.values[12], truth.values[13]);
  const Eigen::VectorXd bias = (mk.transpose() * mk).ldlt().solve(mk.transpose() * mo * xo);
  bool biased = false;
  for (std::size_t q = 0; q < 12; ++q) {
    INFO(m.parameters[q].name);
    const auto& st = *s.parameters[q].stats;
    const double b = bias(static_cast<Eigen::Index>(q));
    CHECK(std::isnan(st.predicted_bias));  // the levelling is identifiable: only the program says
    CHECK(st.program_bias == Approx(b).margin(1e-9 * st.predicted_std));
    CHECK(std::fabs(st.mean_error - b) <= 4 * st.standard_error);
    biased = biased || (std::fabs(b) > st.predicted_std && std::fabs(b) > 20 * st.standard_error);
  }
  CHECK(biased);  // larger than the noise of one calibration, and unmistakable in the mean
  CHECK(s.parameters[12].omitted);
  CHECK(s.consistent);
}

TEST_CASE("mountings: a table azimuth error hides in l2, and leaving it out biases l2 as the combination says",
          "[numeric][simulate][mountings]") {
  // The shipped model with the table's zero off by psi: psi and l2 tilt the Earth rate the
  // same way (U_N psi e and -U_L l2 e), so l2 measures l2 - U_N/U_L*psi whatever the program.
  std::string text = testing::read_file(testing::shipped_model_path("gyro-triad-single-axis-mountings"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("lev: [l1, l2]\n", "lev: [l1, l2]\n  azimuth: [psi]\n");
  replace("rot([0, 0, 1], t)", "rot([0, 0, 1], psi) * rot([0, 0, 1], t)");
  const symbolic::Model m = symbolic::load_model_text(text, "azimuth.yaml");
  auto f = mountings_simulation(m, 4, "azimuth: [3.0e-3]\n");
  const numeric::Program& p = f.program;
  const numeric::Truth& truth = f.truth;
  numeric::SimulateOptions& o = f.options;
  const std::size_t l2 = *m.find_parameter("l2"), psi = *m.find_parameter("psi");
  const numeric::Simulation hidden = numeric::simulate(m, p, truth, o);
  CHECK_FALSE(hidden.parameters[l2].stats);
  CHECK_FALSE(hidden.parameters[psi].stats);
  CHECK(hidden.interest_estimated);  // the levelling errors are not of interest

  o.estimator.omit = {"psi"};
  const numeric::Simulation s = numeric::simulate(m, p, truth, o);
  const double phi = 55.75 * M_PI / 180;
  const double expected = -truth.values[psi] / std::tan(phi);  // -U_N/U_L*psi
  const auto& ps = s.parameters[l2];
  REQUIRE(ps.stats);
  CHECK(ps.target.kind == numeric::Target::kCombination);
  CHECK(ps.stats->predicted_bias == Approx(expected).epsilon(1e-9));
  CHECK(ps.stats->program_bias == Approx(expected).epsilon(1e-9));
  CHECK(std::fabs(expected) > 50 * ps.stats->standard_error);
  CHECK(std::fabs(ps.stats->mean_error - expected) <= 4 * ps.stats->standard_error);
  for (std::size_t q = 0; q < 12; ++q) {
    INFO(m.parameters[q].name);
    CHECK(s.parameters[q].stats->predicted_bias == 0);
    CHECK(std::fabs(s.parameters[q].stats->mean_error) <= 4 * s.parameters[q].stats->standard_error);
  }
  CHECK(s.consistent);
}

}  // namespace HARMONID_TEST_UNIT
