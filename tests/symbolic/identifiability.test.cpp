// Fixed examples, and properties on random trigonometric models: the exact results are
// confirmed in floating point (rank, null space, combinations, conditions, invariance,
// grid witnesses, Gramian).
#include "symbolic/identifiability.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/printing.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

// Every numeric check of the analysis passes (seed: the random positions').
void check_numerically(const Analysis& a, const Model& m, unsigned seed) {
  const auto checks = harmonid::numeric::check_analysis(a, m.constant_values(), seed);
  for (const auto& c : checks.checks) {
    INFO("seed " << seed << ", " << c.name << ": " << harmonid::reports::check_detail(c));
    CHECK(c.passed);
  }
}

TEST_CASE("a hidden combination and a condition, by hand", "[symbolic][identifiability]") {
  // y = p0 + k*p1 + cos(t)*p2 + (k - 1)*sin(t)*p3: p0, p1 share the constant regressor.
  const Model m = load_model_text(R"(name: tiny
angles: {t: {}}
constants: {k: {value: 2}}
parameters: {p: [p0, p1, p2, p3]}
measurements: {y: p0 + k*p1 + cos(t)*p2 + (k - 1)*sin(t)*p3}
)", "tiny.yaml");
  const Analysis a = analyze(m);
  const auto& id = a.identifiability;
  CHECK(id.rank == 3);
  CHECK(id.identifiable == std::vector<bool>{false, false, true, true});
  REQUIRE(id.null_space.size() == 1);
  REQUIRE(id.combinations.size() == 1);
  // p0 + k*p1 is what the measurements see.
  const auto& c = id.combinations[0].terms;
  REQUIRE(c.size() == 2);
  CHECK(GiNaC::normal(c[1].second / c[0].second - m.constants[0].symbol).is_zero());
  // k - 1 = 0 hides p3; k = 0 makes p0 alone identifiable but does not lower the rank.
  REQUIRE(id.degenerate_when.size() == 1);
  CHECK(GiNaC::normal(id.degenerate_when[0].factor / (m.constants[0].symbol - 1)).is_equal(1));
  CHECK(id.degenerate_when[0].rank_when_zero == 2);
  CHECK(a.gramian.rank == 3);
}

TEST_CASE("a parameter in no measurement is hidden", "[symbolic][identifiability]") {
  const Model m = load_model_text(R"(name: unused
angles: {t: {}}
parameters: {p: [p0, p1]}
measurements: {y: p0*sin(t)}
)", "unused.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 1);
  CHECK(a.identifiability.identifiable == std::vector<bool>{true, false});
  CHECK(a.identifiability.null_space.size() == 1);
  CHECK(a.parameters[1].harmonics.empty());
  CHECK_FALSE(a.parameters[1].block);
}

TEST_CASE("phase shifts with square roots: the relations among the roots decide the rank",
          "[symbolic][identifiability]") {
  // sin(pi/4) sin(pi/3) = sqrt(2) sqrt(3)/4 = sqrt(6)/4: the two regressors are proportional
  // (the second is 4 times the first), which exact elimination saw only with sqrt(6) written
  // as sqrt(2) sqrt(3); before, the analysis said rank 2 and the numeric checks disagreed.
  // Then a rank that stands: pi/3 and pi/4 phases, the parameters independent.
  struct Case {
    const char* measurement;
    std::size_t rank;
  };
  for (const Case& c : {Case{"p0*(sin(pi/4)*sin(pi/3)*cos(t) + sin(t)) + p1*(sqrt(6)*cos(t) + 4*sin(t))", 1},
                        Case{"p0*(sqrt(1/2)*cos(t) + sin(t)) + p1*(cos(t) + sqrt(2)*sin(t))", 1},
                        Case{"p0*sin(t - pi/4) + p1*cos(2*t + pi/3) + p2*sqrt(12)*sin(2*t + pi/6)", 3},
                        Case{"p0*sin(t - pi/4)*cos(u + pi/3) + p1*cos(t + pi/4)*sin(u - pi/6) + p2*cos(t - u)", 2}}) {
    const std::string text = std::string("name: roots\nangles: {t: {}, u: {}}\nparameters: {p: [p0, p1") +
                             (c.rank == 1 ? "" : ", p2") + "]}\nmeasurements: {y: '" + c.measurement + "'}\n";
    INFO(text);
    const Model m = load_model_text(text, "roots.yaml");
    const Analysis a = analyze(m);
    CHECK(a.identifiability.rank == c.rank);
    CHECK(a.gramian.rank == c.rank);
    check_numerically(a, m, 3);
  }
}

TEST_CASE("conditions with square roots in the coefficients are decided, from the physics",
          "[symbolic][identifiability]") {
  // A gyro whose input axis is raised by beta out of the plane of a single-axis table
  // turning about the vertical (angle t), at latitude phi under the Earth's rate Omega. The
  // axis in the local level frame (north, east, up) is (cos(beta) cos(t), cos(beta) sin(t),
  // sin(beta)) and the Earth's rate Omega (cos(phi), 0, sin(phi)); a misalignment d turns the
  // axis towards (-sin(t), cos(t), 0). Bias b, scale factor error k:
  //   y - Omega (cos(phi) cos(beta) cos(t) + sin(phi) sin(beta))
  //     = b + k Omega (cos(phi) cos(beta) cos(t) + sin(phi) sin(beta)) - d Omega cos(phi) sin(t).
  // Block {b, k} through 1 and cos(t) has the minor Omega cos(phi) cos(beta), block {d} through
  // sin(t) the entry -Omega cos(phi): rank 3, and 1 where Omega = 0 or cos(phi) = 0 (then
  // k's regressor is a constant, like b's, and d's vanishes). cos(beta) is a number, never
  // zero here. With beta = pi/4 the minor carried sqrt(2), which factor() left whole: the
  // analysis called the conditions undecided (twice) instead.
  for (const char* beta : {"pi/6", "pi/4", "pi/3", "5*pi/12"}) {
    const std::string axis = std::string("(cos(phi)*cos(") + beta + ")*cos(t) + sin(phi)*sin(" + beta + "))";
    const std::string text = "name: tilted-gyro\nangles: {t: {}}\n"
                             "constants: {Omega: 15.041, phi: {value: 55.75, unit: deg}}\n"
                             "parameters: {p: [b, k, d]}\n"
                             "measurements: {y: 'b + (1 + k)*Omega*" + axis + " - d*Omega*cos(phi)*sin(t) - Omega*" + axis + "'}\n";
    INFO(text);
    const Model m = load_model_text(text, "tilted.yaml");
    const Analysis a = analyze(m);
    const auto& id = a.identifiability;
    CHECK(id.rank == 3);
    CHECK(id.exact);
    CHECK(id.notes.empty());
    REQUIRE(id.degenerate_when.size() == 2);
    std::vector<std::string> factors;
    for (const auto& d : id.degenerate_when) {
      factors.push_back(to_model_syntax(d.factor));
      CHECK(d.rank_when_zero == 1);
    }
    std::sort(factors.begin(), factors.end());
    CHECK(factors == std::vector<std::string>{"Omega", "cos(phi)"});
    check_numerically(a, m, 5);
  }
  // A factor with the roots in it, linear in a constant: sqrt(2) h - sqrt(3) = 0 hides p0.
  // The norms of its coefficients, 2 and 3, prove it irreducible with the roots adjoined.
  const Model m = load_model_text("name: root-factor\nangles: {t: {}}\nconstants: {h: {value: 0.3}}\n"
                                  "parameters: {p: [p0, p1]}\n"
                                  "measurements: {y: '(sqrt(2)*h - sqrt(3))*sin(t)*p0 + h*cos(t)*p1'}\n",
                                  "root-factor.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.exact);
  REQUIRE(a.identifiability.degenerate_when.size() == 2);
  for (const auto& d : a.identifiability.degenerate_when) CHECK(d.rank_when_zero == 1);
  check_numerically(a, m, 5);
}

TEST_CASE("a condition in one fixed angle with square roots splits into the angles where it holds",
          "[symbolic][identifiability]") {
  // A gyro whose horizontal input axis is set at the azimuth A (fixed in a program), compared
  // with a reference gyro whose horizontal axis is at 45 deg; a table turns both about the
  // vertical by t. The Earth's rate along the two axes differs by U_N (cos(A + t) - cos(45 deg
  // + t)) with U_N = Omega cos(phi). A differential scale factor k of the difference, the
  // difference of the two biases b and a tilt d of the test axis towards the vertical:
  //   y = b + k U_N (cos(A) - cos(45 deg)) cos(t) - k U_N (sin(A) - sin(45 deg)) sin(t)
  //         + d Omega sin(phi),
  // so that k is lost where both brackets vanish, at A = 45 deg alone; and b, d share the
  // constant regressor (their combination b + Omega sin(phi) d is identifiable). The factors
  // of the minors carry sqrt(2): cos(A) = sqrt(2)/2 is, in u = tan(A/2), of degree 2 with
  // the zeros u = -+(sqrt(2) - 1), 45 and -45 deg.
  const Model m = load_model_text(
      "name: reference-gyro\nangles: {t: {}, A: {fixed: true}}\n"
      "constants: {Omega: 15.041, phi: {value: 55.75, unit: deg}}\n"
      "parameters: {p: [b, k, d]}\n"
      "measurements: {y: 'b + k*Omega*cos(phi)*((cos(A) - cos(pi/4))*cos(t) - (sin(A) - sin(pi/4))*sin(t))"
      " + d*Omega*sin(phi)'}\n",
      "reference.yaml");
  const Analysis a = analyze(m);
  const auto& id = a.identifiability;
  CHECK(id.rank == 2);
  CHECK(id.exact);
  CHECK(id.notes.empty());
  bool at_45 = false;
  for (const auto& d : id.degenerate_when) {
    INFO(to_model_syntax(d.factor));
    // Every condition vanishes where its angle says, and nowhere near 45 deg but at it.
    const ex f = d.factor;
    const ex A = m.angles[1].symbol;
    const double at = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(
                                                        f.subs(GiNaC::lst{A, m.constants[0].symbol, m.constants[1].symbol},
                                                               GiNaC::lst{GiNaC::Pi / 4, 15.041, 0.973})))
                          .to_double();
    if (std::fabs(at) < 1e-12) {
      at_45 = true;
      CHECK(d.rank_when_zero == 1);
    }
  }
  CHECK(at_45);
  check_numerically(a, m, 5);
  check_numerically(a, m, 6);
}

TEST_CASE("a condition at points of one angle lists them: all its zeros and no others", "[symbolic][identifiability]") {
  // Rational points (sin(A) = 3/5, cos(A) = 4/5: 36.87 deg together, 143.13 and 323.13 deg
  // for the sine alone), points in square roots (45 deg; 135 and 315 deg), a double zero
  // (sin(A) + cos(A) = sqrt(2) at 45 deg), and a constant angle (cos(phi) = 0 at 90 and 270
  // deg, beside sin(A) = 0 at 0 and 180), and factors irreducible over the rationals that stay
  // one condition (sin(A) = cos(A) at 45 and 225 deg, sin(A) = 1/2 at 30 and 150, tan(A) = 2,
  // a cubic in sin(A)). Each listed angle is a zero of the factor, and a scan of the circle
  // finds no other.
  for (const char* y : {"p0*(sin(A) - 3/5)*sin(t) + p1*(cos(A) - 4/5)*cos(t)",
                        "p0*sin(t) + p1*(sin(A) - cos(A))*cos(t)", "p0*sin(t) + p1*(1 - 2*sin(A))*cos(t)",
                        "p0*sin(t) + p1*(sin(A) - 2*cos(A))*cos(t)",
                        "p0*sin(t) + p1*(3*sin(A)^3 - cos(A) + 1/5)*cos(t)",
                        "p0*(sin(A) - sqrt(2)/2)*sin(t) + p1*(cos(A) - sqrt(2)/2)*cos(t)",
                        "p0*sin(t) + p1*(sin(A) + cos(A) - sqrt(2))*cos(t)",
                        "p0*sin(t)*sin(A) + p1*cos(phi)*cos(t)"}) {
    INFO(y);
    const Model m = load_model_text(std::string("name: points\nangles: {t: {}, A: {fixed: true}}\n"
                                                "constants: {phi: {value: 55.75, unit: deg}}\n"
                                                "parameters: {p: [p0, p1]}\nmeasurements: {y: '") +
                                        y + "'}\n",
                                    "points.yaml");
    const Analysis a = analyze(m);
    std::size_t listed = 0;
    for (const auto& c : a.identifiability.degenerate_when) {
      if (c.at_degrees.empty()) continue;
      INFO(to_model_syntax(c.factor));
      listed += c.at_degrees.size();
      const auto value = [&](double deg) {
        return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c.factor.subs(c.angle == GiNaC::numeric(deg) * GiNaC::Pi / 180)))
            .to_double();
      };
      for (double d : c.at_degrees) {
        CHECK(d >= 0);
        CHECK(d < 360);
        CHECK(std::fabs(value(d)) < 1e-9);
      }
      // Every zero on a 0.05 deg scan, shifted off the round angles (a sign change, or a
      // local minimum of |f| below 1e-5: a double zero), is listed.
      constexpr int kSteps = 7200;
      std::vector<double> v(kSteps);
      for (int k = 0; k < kSteps; ++k) v[k] = value(k * 0.05 + 0.0123);
      for (int k = 0; k < kSteps; ++k) {
        const double v0 = v[k], v1 = v[(k + 1) % kSteps], vm = v[(k + kSteps - 1) % kSteps];
        const bool zero = v0 * v1 < 0 || (std::fabs(v0) < 1e-5 && std::fabs(v0) <= std::fabs(v1) &&
                                          std::fabs(v0) <= std::fabs(vm));
        if (!zero) continue;
        bool near = false;
        for (double d : c.at_degrees) near = near || std::fabs(std::remainder(d - (k * 0.05 + 0.0123), 360.0)) < 0.1;
        CHECK(near);
      }
    }
    CHECK(listed >= 1);
  }
}

TEST_CASE("norms over square roots: a common factor over the roots shows in the norms",
          "[symbolic][linear_algebra]") {
  const GiNaC::symbol x("x"), y("y"), z("z");
  const ex s2 = GiNaC::sqrt(ex(2)), s3 = GiNaC::sqrt(ex(3));
  // f0 = (y - sqrt(2)) z and f1 = y^2 - 2 share y - sqrt(2): their norms share y^2 - 2.
  const ex n0 = norm_over_roots(((y - s2) * z).expand(), {s2});
  const ex n1 = norm_over_roots(y * y - 2, {s2});
  CHECK_FALSE(has_root(n0));
  CHECK(GiNaC::normal(n0 - (y * y - 2) * z * z).is_zero());
  CHECK_FALSE(GiNaC::is_a<GiNaC::numeric>(GiNaC::gcd(n0, n1)));
  // (sqrt(2) + sqrt(3)) x has the norm ((2 - 3)^2) x^4 = x^4.
  CHECK(GiNaC::normal(norm_over_roots(((s2 + s3) * x).expand(), {s2, s3}) - GiNaC::pow(x, 4)).is_zero());
  // The symbols stand for the roots and go back.
  RootSymbols r;
  const ex e = split_square_roots(GiNaC::sqrt(ex(6)) * x + s2);
  const ex sym = r.to_symbols(e);
  CHECK_FALSE(has_root(sym));
  CHECK(sym.info(GiNaC::info_flags::rational_polynomial));
  CHECK(r.roots() == std::vector<ex>{s2, s3});
  CHECK((r.to_roots(sym) - e).expand().is_zero());
}

TEST_CASE("random models: symbolic results hold numerically", "[symbolic][identifiability][property]") {
  std::mt19937 gen(2024);
  harmonid::testing::RandomModelOptions opts;
  int models = 0;
  // Under the sanitizers the first twelve: every combination of program angles, fixed angle
  // and channels once.
  const int trials = harmonid::testing::kSanitized ? 12 : 24;
  for (int trial = 0; trial < trials; ++trial) {
    opts.program_angles = 1 + trial % 3;
    opts.fixed_angle = trial % 2 == 1;
    opts.parameters = 3 + trial % 5;
    opts.channels = 1 + (trial % 4 == 3);
    const std::string text = harmonid::testing::random_model_text(gen, opts);
    INFO(text);
    const Model m = load_model_text(text, "random.yaml");
    const Analysis a = analyze(m);
    // The integral criterion agrees with frequency separation on every model.
    CHECK(a.gramian.rank == a.identifiability.rank);
    check_numerically(a, m, 1 + trial);
    // The null space annihilates the regressors at fresh random positions.
    std::map<std::string, double> fixed;
    if (opts.fixed_angle) fixed["A"] = 33.3;
    const harmonid::numeric::Evaluator ev(a.problem, m.constant_values(), fixed);
    std::uniform_real_distribution<double> ang(-3, 3);
    std::vector<harmonid::numeric::Position> pos(30, harmonid::numeric::Position(opts.program_angles));
    for (auto& p : pos)
      for (auto& t : p) t = ang(gen);
    const Eigen::MatrixXd M = ev.matrix(pos);
    GiNaC::exmap values;
    for (const auto& c : m.constants) values[c.symbol] = GiNaC::numeric(m.constant_values().at(c.name));
    if (opts.fixed_angle) values[m.angles.back().symbol] = GiNaC::numeric(33.3 * M_PI / 180);
    for (const auto& v : a.identifiability.null_space) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(m.parameters.size());
      for (const auto& [q, coef] : v.terms)
        x(q) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(coef.subs(values))).to_double();
      CHECK((M * x).norm() <= 1e-9 * M.norm() * x.norm());
    }
    // Symbolic rank equals the numeric rank at random positions.
    CHECK(harmonid::numeric::numeric_rank(M).rank == a.identifiability.rank);
    ++models;
  }
  CHECK(models == trials);
}

TEST_CASE("invariance values restore identifiability", "[symbolic][invariance][property]") {
  // p1 shares p0's regressor unless cos(A) = 0; p2 shares p3's unless sin(A) = 0.
  const Model m = load_model_text(R"(name: inv
angles: {t: {}, A: {fixed: true}}
constants: {k: {value: 3}}
parameters: {p: [p0, p1, p2, p3]}
interest: [p0]
measurements: {y: p0*sin(t) + k*cos(A)*sin(t)*p1 + cos(2*t)*p2 + sin(A)*cos(2*t)*p3}
)", "inv.yaml");
  const Analysis a = analyze(m);
  REQUIRE(a.invariance.size() == 1);
  REQUIRE(a.invariance[0].values.size() == 2);
  CHECK(a.invariance[0].values[0].degrees == Approx(90));
  CHECK(a.invariance[0].values[1].degrees == Approx(270));
  for (const auto& v : a.invariance[0].values) {
    AnalysisOptions o;
    o.fix["A"] = v.degrees;
    CHECK(analyze(m, o).interest_identifiable);
  }
  AnalysisOptions other;
  other.fix["A"] = 0;
  CHECK_FALSE(analyze(m, other).interest_identifiable);
  // p0 and p2 keep their own rows at every A: nothing lowers the rank.
  CHECK(a.identifiability.rank == 2);
  CHECK(a.identifiability.degenerate_when.empty());
}

TEST_CASE("a condition on a fixed angle", "[symbolic][identifiability]") {
  // cos(A) = 0 merges p1 into nothing: its regressor vanishes at A = 90 and 270.
  const Model m = load_model_text(R"(name: cond
angles: {t: {}, A: {fixed: true}}
parameters: {p: [p0, p1]}
measurements: {y: p0*sin(t) + cos(A)*cos(t)*p1}
)", "cond.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 2);
  REQUIRE(a.identifiability.degenerate_when.size() == 1);
  CHECK(to_model_syntax(a.identifiability.degenerate_when[0].factor) == "cos(A)");
  CHECK(a.identifiability.degenerate_when[0].rank_when_zero == 1);
}

TEST_CASE("a condition on a fixed angle and a constant is confirmed at an exact point",
          "[symbolic][identifiability]") {
  // The regressor of p1 is 1 + sin(3A)(1 + K cos A), a function of the fixed angle alone:
  // it vanishes at A = 90 deg and on a curve in (A, K). The check places K on that curve; in
  // floating point the regressor left a residue of 1e-13 that the column-scaled rank counted
  // (found by fuzzing the analysis). On an exact point it is exactly zero.
  const Model m = load_model_text(R"(name: fixed-angle-condition
angles:
  t: {}
  A: {fixed: true}
constants:
  K: 2
parameters:
  p: [p0, p1]
measurements:
  y0: 'p1 + p1*sin(3*A)*(1 + K*cos(A))'
  y1: '0'
)", "fixed-angle-condition.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 1);
  CHECK(a.identifiability.degenerate_when.size() == 2);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    check_numerically(a, m, seed);
  }
}

}  // namespace HARMONID_TEST_UNIT
