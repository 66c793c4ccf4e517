#include "numeric/estimate.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <cmath>
#include <random>

#include "fixtures/models.h"
#include "numeric/simulate.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

std::size_t param(const symbolic::Model& m, const std::string& name) {
  return *m.find_parameter(name);
}

const std::string kModels = HARMONID_TEST_MODELS;

numeric::Truth seed_truth() {
  return numeric::read_truth_file(kModels + "/truth/dtg-horizontal-stand.yaml", seed_model());
}

// Measured data without noise: y = M x + u at every row of `p`.
numeric::Program exact_data(const symbolic::Model& m, numeric::Program p,
                            const std::vector<double>& x,
                            const std::map<std::string, double>& fixed) {
  numeric::EstimatorOptions o;
  std::vector<numeric::Position> pos;
  for (const auto& r : p.rows) {
    numeric::Position t;
    for (double d : r.angles_deg) t.push_back(numeric::radians(d));
    pos.push_back(t);
  }
  const numeric::Estimator e =
      numeric::make_estimator(m, pos, std::vector<double>(pos.size(), 1.0), fixed, o);
  const Eigen::VectorXd xv =
      Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  const Eigen::VectorXd y = e.full * xv + e.known;
  p.channels.clear();
  for (const auto& ch : m.channels) p.channels.push_back(ch.name);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    p.rows[i].data.clear();
    for (std::size_t c = 0; c < m.channels.size(); ++c)
      p.rows[i].data.push_back(y(static_cast<Eigen::Index>(i * m.channels.size() + c)));
  }
  for (const auto& [name, v] : fixed) p.fixed_deg[name] = v;
  return p;
}

std::string error_of(const std::string& csv) {
  try {
    numeric::parse_program_csv(csv, "D.csv", seed_model(), numeric::DataColumns::Required);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("data without noise gives the true values exactly", "[numeric][estimate]") {
  const numeric::Program prog =
      numeric::read_program_csv(kModels + "/programs/dtg-3x6.csv", seed_model());
  const numeric::Truth t = seed_truth();
  const numeric::Program data = exact_data(seed_model(), prog, t.values, {{"A", 90}});
  const numeric::Estimate e = numeric::estimate(seed_model(), data, {});
  CHECK(e.estimator.fixed_deg.at("A") == 90);  // from the data file's column
  for (const char* name : {"w0", "wX", "wY", "wZ", "wYZ", "er1", "PsiX", "PsiZ"}) {
    INFO(name);
    CHECK(std::fabs(e.parameters[param(seed_model(), name)].value -
                    t.values[param(seed_model(), name)]) <= 1e-9);
    CHECK(e.parameters[param(seed_model(), name)].std <= 1e-9);
  }
  CHECK(std::isnan(e.parameters[param(seed_model(), "er3")].value));
  CHECK(e.max_abs_residual <= 1e-12);
  CHECK(e.dof == 10);
  CHECK(e.interest_estimated);
}

TEST_CASE("estimates from simulated data recover the truth within their standard deviations",
          "[numeric][estimate]") {
  const numeric::Program prog =
      numeric::read_program_csv(kModels + "/programs/dtg-3x6.csv", seed_model());
  numeric::Program many = prog;
  for (auto& r : many.rows) r.repeat = 20;  // 360 measurements: the residual std is close to sigma
  numeric::SimulateOptions so;
  so.estimator.fix["A"] = 90;
  so.trials = 1;
  so.seed = 4;
  const numeric::Simulation s = numeric::simulate(seed_model(), many, seed_truth(), so);
  const numeric::Estimate e =
      numeric::estimate(seed_model(), numeric::first_trial_data(s, many), {});
  CHECK(e.rows == 360);
  CHECK(e.dof == 352);
  // s^2 (n - r) / sigma^2 is chi-square with 352 degrees of freedom: s within 25% of sigma.
  CHECK(e.channel_sigma[0] == Approx(0.01).epsilon(0.25));
  for (const auto& pe : e.parameters) {
    if (std::isnan(pe.value)) continue;
    INFO(seed_model().parameters[pe.parameter].name);
    const double truth = seed_truth().values[pe.parameter];
    CHECK(std::fabs(pe.value - truth) <= 4 * pe.std);
    // The std from the residuals is the predicted one, scaled by s / sigma.
    const double predicted = s.parameters[pe.parameter].stats->predicted_std;
    CHECK(pe.std == Approx(predicted * e.channel_sigma[0] / 0.01).epsilon(1e-9));
  }
}

TEST_CASE("the shipped data file estimates the shipped truth", "[numeric][estimate]") {
  const numeric::Program data = numeric::read_program_csv(
      kModels + "/programs/dtg-3x6-data.csv", seed_model(), numeric::DataColumns::Required);
  const numeric::Estimate e = numeric::estimate(seed_model(), data, {});
  const numeric::Truth t = seed_truth();
  CHECK(e.rows == 18);
  CHECK(e.estimator.reduced.rank == 8);
  CHECK(e.interest_estimated);
  for (const auto& pe : e.parameters) {
    if (std::isnan(pe.value)) continue;
    INFO(seed_model().parameters[pe.parameter].name);
    CHECK(std::fabs(pe.value - t.values[pe.parameter]) <= 4 * pe.std);
  }
  CHECK(e.residuals.size() == 18);
  CHECK(e.residuals[0].line > 0);
}

TEST_CASE("several channels are weighed by their relative noise", "[numeric][estimate]") {
  const symbolic::Model m = symbolic::load_model_text(
      "name: two-channels\n"
      "angles:\n  t: {}\n"
      "parameters:\n  x: [a, b, c]\n"
      "measurements:\n  I1: a + b*cos(t) + 2\n  I2: a/2 + c*sin(t) - b*sin(2*t)\n"
      "noise:\n  I1: 0.01\n  I2: 0.1\n",
      "two.yaml");
  numeric::Program p;
  p.file = "two.csv";
  p.angles = {"t"};
  for (int k = 0; k < 12; ++k) {
    numeric::ProgramRow r;
    r.angles_deg = {30.0 * k};
    r.line = k + 2;
    p.rows.push_back(r);
  }
  const std::vector<double> x = {1.5, -0.25, 3};
  numeric::Program data = exact_data(m, p, x, {});
  const numeric::Estimate exact = numeric::estimate(m, data, {});
  for (std::size_t q = 0; q < 3; ++q) CHECK(std::fabs(exact.parameters[q].value - x[q]) <= 1e-9);
  // Disturb the data by +-e_c, alternating: the weighted RSS is sum (e_c / noise_c)^2.
  std::mt19937 gen(2);
  std::normal_distribution<double> n;
  for (auto& r : data.rows) {
    r.data[0] += 0.01 * n(gen);
    r.data[1] += 0.1 * n(gen);
  }
  const numeric::Estimate e = numeric::estimate(m, data, {});
  CHECK(e.measurements == 24);
  CHECK(e.dof == 21);
  CHECK(e.channel_sigma[1] == Approx(10 * e.channel_sigma[0]).epsilon(1e-12));
  // The weighted fit by hand: the normal equations with weights 1/noise^2.
  Eigen::MatrixXd mm = e.estimator.full;
  Eigen::VectorXd y(24), w(24);
  for (std::size_t i = 0; i < 12; ++i)
    for (std::size_t c = 0; c < 2; ++c) {
      const auto r = static_cast<Eigen::Index>(2 * i + c);
      y(r) = data.rows[i].data[c] - e.estimator.known(r);
      w(r) = c == 0 ? 1e4 : 1e2;
    }
  const Eigen::MatrixXd nm = mm.transpose() * w.asDiagonal() * mm;
  const Eigen::VectorXd xh = nm.ldlt().solve(mm.transpose() * w.asDiagonal() * y);
  const double rss = (w.array() * (y - mm * xh).array().square()).sum();
  CHECK(e.weighted_rss == Approx(rss).epsilon(1e-9));
  for (std::size_t q = 0; q < 3; ++q) {
    CHECK(e.parameters[q].value == Approx(xh(static_cast<Eigen::Index>(q))).epsilon(1e-10));
    CHECK(e.parameters[q].std == Approx(std::sqrt(rss / 21 *
                                                  nm.inverse()(static_cast<Eigen::Index>(q),
                                                               static_cast<Eigen::Index>(q))))
                                     .epsilon(1e-9));
  }
  CHECK(e.residuals[0].residuals.size() == 2);
}

TEST_CASE("random models: noise-free data gives every identifiable parameter exactly",
          "[numeric][estimate]") {
  std::mt19937 gen(20240601);
  for (int trial = 0; trial < 8; ++trial) {
    testing::RandomModelOptions ro;
    ro.channels = 1 + trial % 2;
    const std::string text = testing::random_model_text(gen, ro);
    INFO(text);
    const symbolic::Model m = symbolic::load_model_text(text, "random.yaml");
    numeric::Program p;
    p.file = "random.csv";
    p.angles = {"t1", "t2"};
    std::uniform_real_distribution<double> deg(0, 360), val(-2, 2);
    for (int k = 0; k < 40; ++k) {
      numeric::ProgramRow r;
      r.angles_deg = {deg(gen), deg(gen)};
      p.rows.push_back(r);
    }
    std::vector<double> x;
    for (std::size_t q = 0; q < m.parameters.size(); ++q) x.push_back(val(gen));
    const numeric::Estimate e = numeric::estimate(m, exact_data(m, p, x, {}), {});
    const auto& id = e.estimator.analysis.identifiability;
    CHECK(e.estimator.reduced.rank == id.rank);
    for (std::size_t q = 0; q < m.parameters.size(); ++q) {
      CHECK(!std::isnan(e.parameters[q].value) == id.identifiable[q]);
      if (id.identifiable[q])
        CHECK(std::fabs(e.parameters[q].value - x[q]) <= 1e-9 * (1 + std::fabs(x[q])));
    }
    for (const auto& cv : e.combinations) {
      const auto& c = e.estimator.combinations[cv.combination].coefficients;
      double truth = 0;
      for (std::size_t q = 0; q < x.size(); ++q) truth += c(static_cast<Eigen::Index>(q)) * x[q];
      CHECK(std::fabs(cv.value - truth) <= 1e-9 * (1 + c.cwiseAbs().sum()));
    }
    CHECK(e.combinations.size() == id.combinations.size());
  }
}

TEST_CASE("data that does not fit the model is an error naming file, line and column",
          "[numeric][estimate]") {
  CHECK(error_of("alpha1,alpha2\n0,0\n") ==
        "D.csv:1: the header has no column for the channel 'I_Y'");
  CHECK(error_of("alpha1,alpha2,I_Y,I_X\n0,0,1,2\n") ==
        "D.csv:1:19: unknown column 'I_X' (angles of dtg-horizontal-stand: alpha1, alpha2, A; or "
        "repeat, or a channel: I_Y)");
  CHECK(error_of("alpha1,alpha2,I_Y\n0,0,1\n0,90,1.2x\n") == "D.csv:3:6: not a number: '1.2x'");
  CHECK(error_of("alpha1,alpha2,I_Y\n0,0\n") == "D.csv:2:4: 2 cells, but the header has 3 columns");
  CHECK(error_of("alpha1,I_Y\n0,1\n") ==
        "D.csv:1: the header has no column for the program angle 'alpha2'");
}

namespace {

using harmonid::testing::mountings_model;
using harmonid::testing::mountings_triad;

// The three mountings, the table at four azimuths in each: 12 positions, 36 measurements.
const char* const kMountingsProgram = "t,M\n0,0\n90,0\n180,0\n270,0\n0,120\n90,120\n180,120\n270,120\n"
                                      "0,240\n90,240\n180,240\n270,240\n";

const numeric::Truth& mountings_truth() {
  static const numeric::Truth t = numeric::parse_truth(
      "b: [0.5, -0.3, 0.2]\ns: [1.0e-3, -2.0e-3, 1.5e-3]\n"
      "m: [1.0e-3, -5.0e-4, 2.0e-3, -1.0e-3, 5.0e-4, -1.5e-3]\nlev: [1.0e-3, -2.0e-3]\n",
      "T.yaml", mountings_model());
  return t;
}

// The stacked regressor and known terms of a program, rows (position, W_X W_Y W_Z), from
// the measurement model evaluated in the test (fixtures/models.h).
std::pair<Eigen::MatrixXd, Eigen::VectorXd> independent_rows(const numeric::Program& p) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(3 * p.rows.size()), 14);
  Eigen::VectorXd u(m.rows());
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    const auto t = mountings_triad(p.rows[i].angles_deg[0], p.rows[i].angles_deg[1]);
    m.middleRows(static_cast<Eigen::Index>(3 * i), 3) = t.regressor;
    u.segment(static_cast<Eigen::Index>(3 * i), 3) = t.known;
  }
  return {m, u};
}

}  // namespace

TEST_CASE("mountings: a position measures its mounting's copy of each channel",
          "[numeric][estimate][mountings]") {
  const symbolic::Model& m = mountings_model();
  const numeric::Program p = numeric::parse_program_csv(kMountingsProgram, "P.csv", m);
  const numeric::Estimator e =
      numeric::make_estimator(m, p.positions(), std::vector<double>(p.rows.size(), 1.0), {}, {});
  CHECK(e.channel_names == std::vector<std::string>{"W_X", "W_Y", "W_Z"});
  CHECK(e.channels() == 3);
  REQUIRE(e.full.rows() == 36);
  CHECK(e.all.rank == 14);
  const auto [mi, ui] = independent_rows(p);
  CHECK((e.full - mi).cwiseAbs().maxCoeff() <= 1e-12 * mi.cwiseAbs().maxCoeff());
  CHECK((e.known - ui).cwiseAbs().maxCoeff() <= 1e-12 * ui.cwiseAbs().maxCoeff());
  // Row 4 is W_Y at t = 0, M = 120 (position 2 of the second mounting: row 3 * 4 + 1 = 13).
  CHECK(m.channels[e.row_channel[13]].name == "W_Y@M=120");
  CHECK(m.channels[e.row_channel[0]].name == "W_X@M=0");
  CHECK(m.channels[e.row_channel[35]].name == "W_Z@M=240");
}

TEST_CASE("mountings: estimate is the least-squares solution and recovers the truth",
          "[numeric][estimate][mountings]") {
  const symbolic::Model& m = mountings_model();
  const numeric::Program p = numeric::parse_program_csv(kMountingsProgram, "P.csv", m);
  numeric::SimulateOptions so;
  so.trials = 1;
  so.seed = 11;
  const numeric::Simulation s = numeric::simulate(m, p, mountings_truth(), so);
  const std::string csv = numeric::first_trial_csv(s, p);
  CHECK(csv.find("\nt,M,W_X,W_Y,W_Z\n") != std::string::npos);
  const numeric::Program data = numeric::parse_program_csv(csv, "D.csv", m, numeric::DataColumns::Required);
  REQUIRE(data.rows.size() == 12);
  const numeric::Estimate e = numeric::estimate(m, data, {});
  CHECK(e.measurements == 36);
  CHECK(e.dof == 22);
  CHECK(e.interest_estimated);

  // The least-squares fit by hand on the test's own regressor (equal noise: unweighted).
  const auto [mi, ui] = independent_rows(data);
  Eigen::VectorXd y(36);
  for (std::size_t i = 0; i < 12; ++i)
    for (std::size_t c = 0; c < 3; ++c) y(static_cast<Eigen::Index>(3 * i + c)) = data.rows[i].data[c];
  const Eigen::MatrixXd nm = mi.transpose() * mi;
  const Eigen::MatrixXd inv = nm.inverse();
  const Eigen::VectorXd xh = nm.ldlt().solve(mi.transpose() * (y - ui));
  const double rss = (y - ui - mi * xh).squaredNorm();
  const double sigma = 0.01;  // the model's noise of every channel
  CHECK(e.weighted_rss == Approx(rss / (sigma * sigma)).epsilon(1e-8));
  for (std::size_t q = 0; q < 14; ++q) {
    INFO(m.parameters[q].name);
    const auto k = static_cast<Eigen::Index>(q);
    const auto& pe = e.parameters[q];
    const double predicted = sigma * std::sqrt(inv(k, k));
    CHECK(std::fabs(pe.value - xh(k)) <= 1e-9 * predicted);
    CHECK(pe.std == Approx(std::sqrt(rss / 22 * inv(k, k))).epsilon(1e-8));
    CHECK(std::fabs(pe.value - mountings_truth().values[q]) <= 4 * predicted);
    // The simulation's single trial is the same estimate.
    CHECK(s.parameters[q].stats->mean == Approx(pe.value).epsilon(1e-12));
  }
  // The residuals per row are in the written channels, the mounting's copies.
  REQUIRE(e.residuals.size() == 12);
  CHECK(e.residuals[5].residuals.size() == 3);
  CHECK(e.residuals[5].residuals[2] ==
        Approx((y - ui - mi * xh)(17)).margin(1e-9 * sigma));

  // The data columns in another order are the same data.
  std::string shuffled = "t,M,W_Z,W_X,W_Y\n";
  for (const auto& r : data.rows)
    shuffled += fmt::format("{},{},{:.17g},{:.17g},{:.17g}\n", r.angles_deg[0], r.angles_deg[1], r.data[2],
                            r.data[0], r.data[1]);
  const numeric::Estimate e2 =
      numeric::estimate(m, numeric::parse_program_csv(shuffled, "S.csv", m, numeric::DataColumns::Required), {});
  for (std::size_t q = 0; q < 14; ++q) CHECK(e2.parameters[q].value == e.parameters[q].value);
}

TEST_CASE("mountings: data columns are the written channels, and M one of its values",
          "[numeric][estimate][mountings]") {
  const symbolic::Model& m = mountings_model();
  auto error = [&](const std::string& csv) {
    try {
      numeric::parse_program_csv(csv, "D.csv", m, numeric::DataColumns::Required);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error("t,M,W_X,W_Y\n0,0,1,2\n") == "D.csv:1: the header has no column for the channel 'W_Z'");
  CHECK(error("t,M,W_X@M=0,W_Y,W_Z\n0,0,1,2,3\n") ==
        "D.csv:1:5: unknown column 'W_X@M=0' (angles of gyro-triad-single-axis-mountings: t, M; or repeat, "
        "or a channel: W_X, W_Y, W_Z)");
  CHECK(error("t,M,W_X,W_Y,W_Z\n0,0,1,2,3\n90,60,1,2,3\n") ==
        "D.csv:3:4: M = 60 deg is not one of its values (0, 120, 240)");
  CHECK(error("t,M,W_X,W_Y,W_Z\n0,0,1,2,3\n") == "");
}

}  // namespace HARMONID_TEST_UNIT
