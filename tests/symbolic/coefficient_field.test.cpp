// Angles inside the coefficients: constants under sin/cos/tan and angle values without a
// closed form are exact in the field (fixed examples derived by hand, and properties on
// random models checked against floating point).
#include "symbolic/coefficient_field.h"

#include <catch2/catch.hpp>

#include "numeric/checks.h"
#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "symbolic/printing.h"
#include "symbolic/random.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

void all_checks_pass(const Analysis& a, const Model& m, unsigned seed = 1) {
  const auto checks = harmonid::numeric::check_analysis(a, m.constant_values(), seed);
  for (const auto& c : checks.checks) {
    INFO(c.name << ": " << harmonid::reports::check_detail(c));
    CHECK(c.passed);
  }
}

// The expression `text` in the model's symbols.
ex parse(const Model& m, const std::string& text) {
  GiNaC::symtab table;
  for (const auto& c : m.constants) table[c.name] = c.symbol;
  for (const auto& a : m.angles) table[a.name] = a.symbol;
  GiNaC::parser reader(table);
  return reader(text);
}

// Whether a factor equals `text` up to a non-zero numeric factor.
bool same_factor(const Model& m, const ex& f, const std::string& text) {
  const ex q = GiNaC::normal(f / parse(m, text));
  return GiNaC::is_a<GiNaC::numeric>(q) && !q.is_zero();
}

bool has_condition(const Model& m, const Identifiability& id, const std::string& text, std::size_t rank) {
  for (const auto& c : id.degenerate_when)
    if (same_factor(m, c.factor, text)) return c.rank_when_zero == rank;
  return false;
}

}  // namespace

TEST_CASE("cos(eps)^2 + sin(eps)^2 is 1 for a constant eps", "[symbolic][coefficient_field]") {
  const Model m = load_model_text(R"(name: pythagoras
angles: {t: {}}
constants: {eps: {value: 10*deg}}
parameters: {x: [a, c]}
measurements: {y: 'a + c*(1 + (cos(eps)^2 + sin(eps)^2 - 1)*cos(t))'}
)", "pythagoras.yaml");
  const Analysis a = analyze(m);
  // y = a + c: one constant regressor shared by both.
  CHECK(a.identifiability.rank == 1);
  CHECK(a.identifiability.identifiable == std::vector<bool>{false, false});
  CHECK(a.identifiability.exact);
  // c is not modulated: the cos(t) term vanishes identically.
  CHECK(a.parameters[1].modulated_by.empty());
  CHECK_FALSE(a.interest_identifiable);
  all_checks_pass(a, m);
}

TEST_CASE("a constant angle's conditions are stated in its own terms", "[symbolic][coefficient_field]") {
  // y = p0 + sin(beta)*cos(t)*p1 + cos(beta)*sin(t)*p2: p1 vanishes where sin(beta) = 0
  // (beta = 0, 180 deg), p2 where cos(beta) = 0 (90, 270 deg); each costs one rank.
  const Model m = load_model_text(R"(name: beta
angles: {t: {}}
constants: {beta: {value: 30*deg}}
parameters: {p: [p0, p1, p2]}
measurements: {y: 'p0 + sin(beta)*cos(t)*p1 + cos(beta)*sin(t)*p2'}
)", "beta.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 3);
  CHECK(a.identifiability.degenerate_when.size() == 2);
  CHECK(has_condition(m, a.identifiability, "cos(beta)", 2));
  CHECK(has_condition(m, a.identifiability, "sin(beta)", 2));
  CHECK(a.identifiability.exact);
  all_checks_pass(a, m);
}

TEST_CASE("a condition in a tilt and the Earth rate: the polar axis", "[symbolic][coefficient_field]") {
  // The rate about an axis tilted by theta from the north towards the vertical:
  //   U_N*cos(theta) + U_L*sin(theta); about the perpendicular axis in the meridian,
  //   U_N*sin(theta) - U_L*cos(theta) (zero when the axis is the Earth's: polar stand).
  // y = b + (U_N*sin(theta) - U_L*cos(theta))*cos(t)*s + (U_N*cos(theta))*sin(t)*m
  const Model m = load_model_text(R"(name: polar
angles: {t: {}}
constants:
  phi: {value: 55.75*deg}
  theta: {value: 20*deg}
  U_N: {value: cos(phi)}
  U_L: {value: sin(phi)}
parameters: {x: [b, s, m]}
measurements: {y: 'b + (U_N*sin(theta) - U_L*cos(theta))*cos(t)*s + U_N*cos(theta)*sin(t)*m'}
)", "polar.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 3);
  CHECK(a.identifiability.degenerate_when.size() == 3);
  CHECK(has_condition(m, a.identifiability, "U_N*sin(theta) - U_L*cos(theta)", 2));
  CHECK(has_condition(m, a.identifiability, "cos(theta)", 2));
  CHECK(has_condition(m, a.identifiability, "U_N", 2));
  // U_N = 0 with cos(theta) = 0 hides m and s (U_L cos(theta) = 0): rank 1; U_N = 0 with the
  // polar condition means U_L cos(theta) = 0 as well: U_L = 0 (rank 1) or cos(theta) = 0.
  bool joint = false;
  for (const auto& j : a.identifiability.joint_conditions) joint = joint || j.rank_when_zero == 1;
  CHECK(joint);
  all_checks_pass(a, m);
  // At theta = phi the constants sit on the polar condition: the checks say so (rank 2
  // there) and do not read it as a disagreement.
  auto values = m.constant_values({{"theta", 55.75 * M_PI / 180}});
  const auto checks = harmonid::numeric::check_analysis(a, values, 1);
  for (const auto& c : checks.checks) {
    INFO(c.name << ": " << harmonid::reports::check_detail(c));
    CHECK(c.passed);
  }
  CHECK(checks.checks.front().name == "constants on a condition");
}

TEST_CASE("a tilted dividing head: bias and scale factor merge, invariance depends on the tilt",
          "[symbolic][coefficient_field][invariance]") {
  // Derived by hand. The head's axis r has elevation eps and azimuth A (ENU):
  //   r = [cos(eps) sin(A), cos(eps) cos(A), sin(eps)],  e1 = [cos(A), -sin(A), 0],
  //   e2 = r x e1 = [sin(eps) sin(A), sin(eps) cos(A), -cos(eps)].
  // The input axis is r, tilted by the mounting errors d1, d2 towards n1 = cos(t) e1 +
  // sin(t) e2 and n2 = -sin(t) e1 + cos(t) e2; the Earth rate is [0, U_N, U_L]:
  //   y = b + (1 + k) W.r + d1 W.n1 + d2 W.n2   (first order),
  //   W.r = U_N cos(eps) cos(A) + U_L sin(eps),  W.e1 = -U_N sin(A),
  //   W.e2 = U_N sin(eps) cos(A) - U_L cos(eps).
  // b and k share the constant regressor: rank 3 of 4, b + W.r k identifiable. Where
  // W.r = 0 the scale factor drops out and b is identifiable: cos(A) = -tan(eps) U_L/U_N,
  // A = acos(-tan(10 deg) tan(55.75 deg)) = 105.0054 deg and 254.9946 deg.
  const Model m = load_model_text(R"(name: dividing-head
angles:
  t: {}
  A: {fixed: true}
constants:
  phi: {value: 55.75*deg}
  eps: {value: 10*deg}
  U_N: {value: cos(phi)}
  U_L: {value: sin(phi)}
parameters: {x: [b], e: [k, d1, d2]}
interest: [x]
definitions:
  We1: -U_N*sin(A)
  We2: U_N*sin(eps)*cos(A) - U_L*cos(eps)
  Wr: U_N*cos(eps)*cos(A) + U_L*sin(eps)
measurements:
  y: 'b + (1 + k)*Wr + d1*(cos(t)*We1 + sin(t)*We2) + d2*(-sin(t)*We1 + cos(t)*We2)'
)", "dividing-head.yaml");
  const Analysis a = analyze(m);
  CHECK(a.identifiability.rank == 3);
  CHECK(a.identifiability.identifiable == std::vector<bool>{false, false, true, true});
  REQUIRE(a.invariance.size() == 1);
  const auto& inv = a.invariance[0];
  CHECK_FALSE(inv.generic);
  REQUIRE(inv.conditions.size() == 1);
  CHECK(same_factor(m, inv.conditions[0].factor, "U_L*sin(eps) + U_N*cos(eps)*cos(A)"));
  REQUIRE(inv.conditions[0].degrees.size() == 2);
  const double a0 = std::acos(-std::tan(10 * M_PI / 180) * std::tan(55.75 * M_PI / 180)) * 180 / M_PI;
  CHECK(inv.conditions[0].degrees[0] == Approx(a0).epsilon(1e-9));
  CHECK(inv.conditions[0].degrees[1] == Approx(360 - a0).epsilon(1e-9));
  CHECK_FALSE(inv.none_proved);
  all_checks_pass(a, m);
}

TEST_CASE("a constant-dependent invariance: tan(B) = K1/K2", "[symbolic][invariance]") {
  const Model m = load_model_text(R"(name: tangent-invariance
angles: {alpha1: {}, B: {fixed: true}}
constants: {K1: {value: 1}, K2: {value: 2}}
parameters: {x: [a, b], s: [n]}
interest: [x]
measurements: {y: 'a + b*cos(alpha1) + n*(K1*cos(B) - K2*sin(B))*cos(alpha1)'}
)", "tangent-invariance.yaml");
  const Analysis a = analyze(m);
  REQUIRE(a.invariance.size() == 1);
  const auto& inv = a.invariance[0];
  REQUIRE(inv.conditions.size() == 1);
  CHECK(same_factor(m, inv.conditions[0].factor, "K1*cos(B) - K2*sin(B)"));
  CHECK(inv.conditions[0].closed_form == "B = atan2(K1, K2) + k*180 deg");
  REQUIRE(inv.conditions[0].degrees.size() == 2);
  const double b0 = std::atan2(1.0, 2.0) * 180 / M_PI;
  CHECK(inv.conditions[0].degrees[0] == Approx(b0));
  CHECK(inv.conditions[0].degrees[1] == Approx(b0 + 180));
  all_checks_pass(a, m);
}

TEST_CASE("a fixed angle at a degree value without a closed form is exact", "[symbolic][problem]") {
  // c's regressor U_N cos(T) - U_L sin(T) = cos(phi + T) with phi = 55.75 deg: at T = 34.25 deg
  // it vanishes for these constants' values, and for generic U_N, U_L it does not.
  const Model m = load_model_text(R"(name: vanishing
angles: {t: {}, T: {fixed: true}}
constants:
  phi: {value: 55.75*deg}
  U_N: {value: cos(phi)}
  U_L: {value: sin(phi)}
parameters: {x: [a, c]}
measurements: {y: 'a*cos(t) + c*(U_N*cos(T) - U_L*sin(T))*sin(t)'}
)", "vanishing.yaml");
  AnalysisOptions o;
  o.fix["T"] = 34.25;
  const Analysis a = analyze(m, o);
  CHECK_FALSE(a.problem.fixed.at(1).approximated);
  CHECK(a.identifiability.rank == 2);
  CHECK(a.identifiability.exact);
  // The condition is stated exactly: U_N cos(137/720 pi) - U_L sin(137/720 pi).
  REQUIRE(a.identifiability.degenerate_when.size() >= 1);
  bool found = false;
  for (const auto& c : a.identifiability.degenerate_when) {
    const ex f = c.factor.subs(GiNaC::lst{m.constants[1].symbol == GiNaC::cos(GiNaC::Pi * 223 / 720),
                                   m.constants[2].symbol == GiNaC::sin(GiNaC::Pi * 223 / 720)});
    if (std::fabs(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(f)).to_double()) < 1e-12) found = true;
  }
  CHECK(found);
  // At the model's own values the constants are on that condition: rank 1 there.
  const auto checks = harmonid::numeric::check_analysis(a, m.constant_values(), 1);
  CHECK(checks.checks.front().name == "constants on a condition");
  for (const auto& c : checks.checks) {
    INFO(c.name << ": " << harmonid::reports::check_detail(c));
    CHECK(c.passed);
  }
}

TEST_CASE("random models with constants inside sin and cos agree with floating point",
          "[symbolic][coefficient_field][property]") {
  // Each parameter's regressor is a random product of harmonics of t and of sin/cos of small
  // combinations of the constants e1, e2, with some regressors rewritten through
  // cos^2 + sin^2 = 1 or the double-angle formulas, so that an algebra blind to those
  // identities would overestimate the rank.
  harmonid::Random rnd(7);
  const std::vector<std::string> trig = {"cos(e1)", "sin(e1)", "cos(e2)", "sin(e2)", "cos(e1 - e2)",
                                         "sin(2*e1)", "cos(e1/2)"};
  auto pick = [&](const std::vector<std::string>& v) { return v[rnd.below(v.size())]; };
  const std::vector<std::string> harm = {"1", "cos(t)", "sin(t)", "cos(2*t)"};
  for (int trial = 0; trial < 12; ++trial) {
    std::string y;
    const int np = 3 + trial % 3;
    std::vector<std::string> regs;
    for (int q = 0; q < np; ++q) {
      std::string r;
      switch (rnd.below(4)) {
        case 0:  // a repeat of an earlier regressor written another way
          if (!regs.empty()) {
            r = "(" + regs[rnd.below(regs.size())] + ")*(cos(e1)^2 + sin(e1)^2)";
            break;
          }
          [[fallthrough]];
        case 1:
          r = pick(trig) + "*" + pick(harm);
          break;
        case 2:
          r = "(2*sin(e1)*cos(e1) - sin(2*e1) + " + pick(trig) + ")*" + pick(harm);
          break;
        default:
          r = "(cos(e1)*cos(e2) + sin(e1)*sin(e2))*" + pick(harm) + " + " + pick(trig) + "*" + pick(harm);
      }
      regs.push_back(r);
      y += (q ? " + p" : "p") + std::to_string(q) + "*(" + r + ")";
    }
    std::string text = "name: random-angles\nangles: {t: {}}\nconstants: {e1: {value: 0.7}, e2: {value: -1.3}}\n"
                       "parameters: {p: [";
    for (int q = 0; q < np; ++q) text += (q ? ", p" : "p") + std::to_string(q);
    text += "]}\nmeasurements: {y: '" + y + "'}\n";
    INFO(text);
    const Model m = load_model_text(text, "random-angles.yaml");
    const Analysis a = analyze(m);
    CHECK(a.identifiability.exact);
    // The rank at random positions and at the constants' values in floating point.
    const harmonid::numeric::Evaluator ev(a.problem, m.constant_values());
    std::vector<harmonid::numeric::Position> pos;
    for (int i = 0; i < 40; ++i) pos.push_back({rnd.uniform(-3, 3)});
    CHECK(harmonid::numeric::numeric_rank(ev.matrix(pos)).rank == a.identifiability.rank);
    all_checks_pass(a, m, 1 + trial);
  }
}

}  // namespace HARMONID_TEST_UNIT
