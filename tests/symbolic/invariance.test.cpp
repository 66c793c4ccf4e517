// Both halves of the invariance (symbolic::invariance_effect): the regressors that vanish at
// an invariance value, and the derivatives of the known term and the regressors in the
// fixed angle there, checked against central differences of the model's own expressions
// evaluated in floating point at random positions.
#include "symbolic/invariance.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "reports/text.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

double value(const ex& e, const GiNaC::exmap& at) {
  const ex v = GiNaC::evalf(e.subs(at));
  REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// Every effect of every invariance value of `m` against finite differences: returns the
// number of values checked.
int check_effects(const Model& m) {
  const Analysis a = analyze(m);
  const auto constants = m.constant_values();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> turn(0, 2 * M_PI);
  int checked = 0;
  for (const auto& inv : a.invariance) {
    REQUIRE(inv.effects.size() == inv.values.size());
    const ex A = m.angles[inv.angle].symbol;
    for (std::size_t i = 0; i < inv.values.size(); ++i) {
      const InvarianceEffect& e = inv.effects[i];
      REQUIRE(e.channels.size() == m.channels.size());
      const double a0 = inv.values[i].degrees * M_PI / 180, h = 1e-4;
      for (int trial = 0; trial < 6; ++trial) {
        GiNaC::exmap at;
        for (const auto& c : m.constants) at[c.symbol] = constants.at(c.name);
        for (std::size_t j = 0; j < m.angles.size(); ++j) {
          if (j == inv.angle) continue;
          auto f = a.problem.fixed.find(j);  // a fixed angle with its value stays there
          at[m.angles[j].symbol] = f != a.problem.fixed.end() ? f->second.degrees * M_PI / 180 : turn(gen);
        }
        auto with = [&](double x) {
          GiNaC::exmap w = at;
          w[A] = x;
          return w;
        };
        for (std::size_t ch = 0; ch < m.channels.size(); ++ch) {
          const auto& cr = a.problem.reg.channels[ch];
          const auto& c = e.channels[ch];
          const double up = value(cr.known, with(a0 + h)), mid = value(cr.known, with(a0)),
                       down = value(cr.known, with(a0 - h));
          const double scale = 1 + std::fabs(mid);
          CHECK(value(c.known_slope_at, at) == Approx((up - down) / (2 * h)).margin(1e-6 * scale));
          CHECK(value(c.known_slope, with(a0)) == Approx((up - down) / (2 * h)).margin(1e-6 * scale));
          CHECK(value(c.known_curvature_at, at) == Approx((up - 2 * mid + down) / (h * h)).margin(1e-4 * scale));
          for (std::size_t q = 0; q < m.parameters.size(); ++q) {
            const double d = (value(cr.regressor[q], with(a0 + h)) - value(cr.regressor[q], with(a0 - h))) / (2 * h);
            double s = 0;
            for (const auto& [p, slope] : c.slopes_at)
              if (p == q) s = value(slope, at);
            CHECK(s == Approx(d).margin(1e-6 * scale));
          }
        }
        // A vanishing regressor is zero at A0 in every channel.
        for (std::size_t q : e.vanishing)
          for (std::size_t ch = 0; ch < m.channels.size(); ++ch)
            CHECK(std::fabs(value(a.problem.reg.channels[ch].regressor[q], with(a0))) < 1e-12);
      }
      // ... and not for generic values of the angle.
      for (std::size_t q : e.vanishing) {
        bool somewhere = false;
        for (const auto& cr : a.problem.reg.channels) somewhere = somewhere || !cr.regressor[q].is_zero();
        CHECK(somewhere);
      }
      ++checked;
    }
  }
  return checked;
}

}  // namespace

TEST_CASE("invariance effects: the seed at A = 90 and 270 deg", "[symbolic][invariance]") {
  const Model& m = harmonid::testing::seed_model();
  const Analysis a = analyze(m);
  REQUIRE(a.invariance.size() == 1);
  const Invariance& inv = a.invariance[0];
  REQUIRE(inv.values.size() == 2);
  REQUIRE(inv.effects.size() == 2);
  for (const auto& e : inv.effects) {
    // The stand errors er3 and gP drop out of the measurement ...
    std::vector<std::string> names;
    for (std::size_t q : e.vanishing) names.push_back(m.parameters[q].name);
    CHECK(names == std::vector<std::string>{"er3", "gP"});
    // ... and the known term U_L cos(alpha2) - U_N sin(alpha2) sin(A) is stationary in A: an
    // azimuth setting error enters at second order only.
    CHECK(e.first_order_free());
    CHECK_FALSE(e.channels[0].known_slope.is_zero());
    CHECK_FALSE(e.channels[0].known_curvature_at.is_zero());
  }
  CHECK(check_effects(m) == 2);
}

TEST_CASE("invariance effects agree with finite differences on every model with a value",
          "[symbolic][invariance][property]") {
  int values = 0;
  for (const char* name : {"dtg-horizontal-stand-kinematic", "dtg-two-channel", "dtg-vertical-stand",
                           "strapdown-two-axis"})
    values += check_effects(load_model_file(harmonid::testing::shipped_model_path(name)));
  values += check_effects(load_model_text(R"(name: inv
angles: {t: {}, A: {fixed: true}}
constants: {k: {value: 3}}
parameters: {p: [p0, p1, p2, p3]}
interest: [p0]
measurements: {y: p0*sin(t) + k*cos(A)*sin(t)*p1 + cos(2*t)*p2 + sin(A)*cos(2*t)*p3 + k*sin(t + A)}
)", "inv.yaml"));
  CHECK(values >= 4);
}

TEST_CASE("invariance effects: a value where the setting error enters at first order",
          "[symbolic][invariance]") {
  // w0 shares gP's regressor cos(A) unless cos(A) = 0; the Earth-rate term U cos(t + A) has
  // the slope -U sin(t + A), -U cos(t) at A = 90 deg: not stationary.
  const Model m = load_model_text(R"(name: first-order
angles: {t: {}, A: {fixed: true}}
constants: {U: {value: 2}}
parameters: {x: [w0, gP]}
interest: [w0]
measurements: {y: w0 + cos(A)*gP + U*cos(t + A)}
)", "first-order.yaml");
  const Analysis a = analyze(m);
  REQUIRE(a.invariance.size() == 1);
  REQUIRE(a.invariance[0].values.size() == 2);
  const InvarianceEffect& e = a.invariance[0].effects[0];
  CHECK(a.invariance[0].values[0].degrees == Approx(90));
  CHECK_FALSE(e.first_order_free());
  REQUIRE(e.vanishing.size() == 1);
  CHECK(m.parameters[e.vanishing[0]].name == "gP");
  CHECK(check_effects(m) == 2);
}

namespace {

// a and b are of interest, n is not: a + b cos(t) + n g(B) cos(t), where n's regressor g
// vanishes at the zeros of g alone, and only there are a and b identifiable.
Model nuisance_model(const std::string& constants, const std::string& g) {
  return load_model_text("name: nuisance-zeros\nangles: {t: {}, B: {fixed: true}}\nconstants: {" + constants +
                             "}\nparameters: {x: [a, b], nuisance: [n]}\ninterest: [x]\n"
                             "measurements: {y: 'a + b*cos(t) + n*(" + g + ")*cos(t)'}\n",
                         "nuisance-zeros.yaml");
}

// The degrees of the one condition of `m`'s invariance (the constants as `set` makes them),
// each checked in floating point at the constants' values: n's regressor is zero there, and
// at random positions a and b are identifiable (n's column vanishes); one degree off, n
// shares b's direction and b is not identifiable.
std::vector<double> checked_condition_degrees(const Model& m, const std::map<std::string, double>& set = {}) {
  AnalysisOptions o;
  o.set = set;
  const Analysis a = analyze(m, o);
  REQUIRE(a.invariance.size() == 1);
  const Invariance& inv = a.invariance[0];
  CHECK(inv.values.empty());
  REQUIRE(inv.conditions.size() == 1);
  const InvarianceCondition& ic = inv.conditions[0];
  CHECK(ic.at_values);
  const auto constants = m.constant_values(set);
  GiNaC::exmap at;
  for (const auto& c : m.constants) at[c.symbol] = constants.at(c.name);
  const ex B = m.angles[1].symbol;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> turn(-M_PI, M_PI);
  std::vector<harmonid::numeric::Position> positions;
  for (int i = 0; i < 12; ++i) positions.push_back({turn(gen)});
  for (std::size_t i = 0; i < ic.degrees.size(); ++i) {
    const double d = ic.degrees[i];
    INFO("B = " << d);
    CHECK(d >= 0);
    CHECK(d < 360);
    if (i > 0) CHECK(d > ic.degrees[i - 1]);  // increasing, each once
    GiNaC::exmap w = at;
    w[B] = d * M_PI / 180;
    w[m.angles[0].symbol] = 0.3;
    CHECK(std::fabs(value(a.problem.reg.channels[0].regressor[2], w)) < 1e-9);
    CHECK(std::fabs(value(ic.factor, w)) < 1e-9);
    // The degrees are rounded (to 1e-9), so n's column is small against b's rather than zero.
    auto columns = [&](double deg) {
      const harmonid::numeric::Evaluator ev(a.problem, constants, {{"B", deg}});
      return Eigen::MatrixXd(ev.matrix(positions));
    };
    const Eigen::MatrixXd h = columns(d);
    CHECK(h.col(2).norm() < 1e-9 * h.col(1).norm());
    const auto r = harmonid::numeric::numeric_rank(h.leftCols(2));
    CHECK(r.rank == 2);
    CHECK(r.identifiable == std::vector<bool>{true, true});
    const Eigen::MatrixXd off = columns(d + 1);
    CHECK(off.col(2).norm() > 1e-5 * off.col(1).norm());  // (1 deg)^2 off a double zero
    CHECK_FALSE(harmonid::numeric::numeric_rank(off).identifiable[1]);
  }
  // And the analysis's own numeric checks at these constants' values pass.
  for (const auto& c : harmonid::numeric::check_analysis(a, constants, 1).checks) {
    INFO(c.name);
    CHECK(c.passed);
  }
  return ic.degrees;
}

}  // namespace

TEST_CASE("invariance at the constants' values follows --set", "[symbolic][invariance]") {
  // 1 - K cos(B) = 0: cos(B) = 1/K; 60 and 300 deg for the file's K = 2, acos(1/4) for K = 4.
  const Model m = nuisance_model("K: {value: 2}", "K*cos(B) - 1");
  auto d = checked_condition_degrees(m);
  REQUIRE(d.size() == 2);
  CHECK(d[0] == Approx(60));
  CHECK(d[1] == Approx(300));
  const double b = std::acos(0.25) * 180 / M_PI;  // 75.52 deg
  d = checked_condition_degrees(m, {{"K", 4}});
  REQUIRE(d.size() == 2);
  CHECK(d[0] == Approx(b).epsilon(1e-10));
  CHECK(d[1] == Approx(360 - b).epsilon(1e-10));
  // No value in the file: the override alone gives the degrees.
  const Model none = nuisance_model("K: {}", "K*cos(B) - 1");
  CHECK_FALSE(analyze(none).invariance[0].conditions[0].at_values);
  d = checked_condition_degrees(none, {{"K", 4}});
  REQUIRE(d.size() == 2);
  CHECK(d[0] == Approx(b).epsilon(1e-10));
  // ... and the text says them.
  AnalysisOptions o;
  o.set = {{"K", 4}};
  const std::string text = harmonid::reports::analysis_text(analyze(m, o), nullptr);
  CHECK(text.find("(B = 75.5225 and 284.478 deg at the constants' values)") != std::string::npos);
}

TEST_CASE("an invariance condition without a real zero at the constants' values says so",
          "[symbolic][invariance]") {
  // cos(B) = 1/K has no real solution for K = 0.5; the condition itself holds for other K.
  const Model m = nuisance_model("K: {value: 0.5}", "K*cos(B) - 1");
  CHECK(checked_condition_degrees(m).empty());
  const Analysis a = analyze(m);
  CHECK_FALSE(a.invariance[0].none_proved);
  const std::string text = harmonid::reports::analysis_text(a, nullptr);
  CHECK(text.find("B = +-acos(1/K) + k*360 deg (no real B at the constants' values)") != std::string::npos);
  // Without the value nothing is said of it.
  const std::string unknown = harmonid::reports::analysis_text(analyze(nuisance_model("K: {}", "K*cos(B) - 1")), nullptr);
  CHECK(unknown.find("at the constants' values") == std::string::npos);
}

TEST_CASE("an invariance zero at B = 180 deg where the condition drops degree in tan(B/2)",
          "[symbolic][invariance]") {
  // K1 + K2 cos(B) + K3 sin(B) is (K1 - K2) u^2 + 2 K3 u + K1 + K2 times 1/(1 + u^2): for
  // K1 = K2 the leading coefficient vanishes and B = 180 deg (u = infinity) is a zero.
  const std::string g = "K1 + K2*cos(B) + K3*sin(B)";
  auto d = checked_condition_degrees(nuisance_model("K1: {value: 1}, K2: {value: 1}, K3: {value: 1}", g));
  CHECK(d == std::vector<double>{180, 270});
  d = checked_condition_degrees(nuisance_model("K1: {value: 1}, K2: {value: 1}, K3: {value: 0}", g));
  CHECK(d == std::vector<double>{180});
  // 1 - K cos(B) for K = -1: cos(B) = -1, a double zero at 180 deg.
  const Model m = nuisance_model("K: {value: -1}", "K*cos(B) - 1");
  CHECK(checked_condition_degrees(m) == std::vector<double>{180});
  // K1 = K2 = 3, K3 = 4: 180 deg and tan(B/2) = -3/4.
  d = checked_condition_degrees(nuisance_model("K1: {value: 3}, K2: {value: 3}, K3: {value: 4}", g));
  REQUIRE(d.size() == 2);
  CHECK(d[0] == 180);
  CHECK(d[1] == Approx(360 - 2 * std::atan(0.75) * 180 / M_PI).epsilon(1e-10));
}

TEST_CASE("a double invariance zero where the condition touches zero without changing sign",
          "[symbolic][invariance]") {
  // -5 + 3 cos(B) + 4 sin(B) = 5 (cos(B - 53.13 deg) - 1): -2 (2u - 1)^2 / (1 + u^2), a double
  // zero at tan(B/2) = 1/2; with K1 = 5 the double zero is at tan(B/2) = -2.
  const std::string g = "K1 + K2*cos(B) + K3*sin(B)";
  auto d = checked_condition_degrees(nuisance_model("K1: {value: -5}, K2: {value: 3}, K3: {value: 4}", g));
  REQUIRE(d.size() == 1);
  CHECK(d[0] == Approx(2 * std::atan(0.5) * 180 / M_PI).epsilon(1e-10));  // 53.13 deg
  d = checked_condition_degrees(nuisance_model("K1: {value: 5}, K2: {value: 3}, K3: {value: 4}", g));
  REQUIRE(d.size() == 1);
  CHECK(d[0] == Approx(360 - 2 * std::atan(2.0) * 180 / M_PI).epsilon(1e-10));  // 233.13 deg
  // K cos(B) - L cos(2B) - 2 = -(2 cos(B) - 1)(cos(B) - 1) at K = 3, L = 1: a double zero at
  // 0 deg beside the simple ones at 60 and 300.
  const Model m = nuisance_model("K: {value: 3}, L: {value: 1}", "K*cos(B) - L*cos(2*B) - 2");
  d = checked_condition_degrees(m);
  REQUIRE(d.size() == 3);
  CHECK(d[0] == 0);
  CHECK(d[1] == Approx(60).epsilon(1e-10));
  CHECK(d[2] == Approx(300).epsilon(1e-10));
}

TEST_CASE("a double invariance zero at 0 or 180 deg is one value", "[symbolic][invariance]") {
  // cos(B) cos(phi) + sin(phi) at phi = 45 deg: cos(B) = -1, a double zero at 180 deg that
  // floating-point coefficients would split into 180 +- 6e-7 deg; with the minus sign, 0 deg.
  Model m = nuisance_model("phi: {value: 45*deg}", "cos(B)*cos(phi) + sin(phi)");
  CHECK(checked_condition_degrees(m) == std::vector<double>{180});
  m = nuisance_model("phi: {value: 45*deg}", "cos(B)*cos(phi) - sin(phi)");
  CHECK(checked_condition_degrees(m) == std::vector<double>{0});
  // cos(2B) = K for K = 1 and -1: double zeros at 0 and 180, at 90 and 270 deg.
  CHECK(checked_condition_degrees(nuisance_model("K: {value: 1}", "cos(2*B) - K")) == std::vector<double>{0, 180});
  CHECK(checked_condition_degrees(nuisance_model("K: {value: -1}", "cos(2*B) - K")) == std::vector<double>{90, 270});
}

}  // namespace HARMONID_TEST_UNIT
