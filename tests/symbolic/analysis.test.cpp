// The seed paper's results and the facts of seed-model.md, asserted from the analysis.
#include "symbolic/analysis.h"

#include <catch2/catch.hpp>

#include <set>

#include "fixtures/models.h"
#include "symbolic/expression.h"
#include "symbolic/printing.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using harmonid::testing::seed_model;
using GiNaC::ex;

namespace {

std::size_t param(const Model& m, const std::string& name) { return *m.find_parameter(name); }

std::set<std::string> names(const Model& m, const std::vector<std::size_t>& qs) {
  std::set<std::string> s;
  for (auto q : qs) s.insert(m.parameters[q].name);
  return s;
}

// Whether combination c is proportional to the expected coefficients (by name).
bool proportional(const Model& m, const Combination& c, const std::map<std::string, ex>& expected) {
  if (c.terms.size() != expected.size()) return false;
  ex ratio;
  for (const auto& [q, coef] : c.terms) {
    auto it = expected.find(m.parameters[q].name);
    if (it == expected.end()) return false;
    const ex r = GiNaC::normal(coef / it->second);
    if (ratio.is_zero() && !r.is_zero()) ratio = r;
    if (!GiNaC::normal(r - ratio).is_zero()) return false;
  }
  return true;
}

ex symbol_of(const Model& m, const std::string& name) {
  if (auto k = m.find_constant(name)) return m.constants[*k].symbol;
  return m.angles[*m.find_angle(name)].symbol;
}

}  // namespace

TEST_CASE("seed: regressors and modulation as in the paper", "[symbolic][analysis][seed]") {
  const Model& m = seed_model();
  const Analysis a = analyze(m);
  // The regressor table of seed-model.md, as expressions.
  Scope scope;
  for (const auto& x : m.angles) scope[x.name] = Value::scalar(x.symbol);
  for (const auto& x : m.constants) scope[x.name] = Value::scalar(x.symbol);
  const std::string F = "(U_L*sin(alpha2) + U_N*cos(alpha2)*sin(A))";
  const std::map<std::string, std::string> table = {
      {"w0", "1"},
      {"wX", "-sin(alpha1)*sin(alpha2)"},
      {"wY", "-cos(alpha2)"},
      {"wZ", "cos(alpha1)*sin(alpha2)"},
      {"wYZ", "-cos(alpha1)*sin(2*alpha2)/2"},
      {"er1", "-" + F},
      {"er3", "-U_N*cos(alpha2)*cos(A)"},
      {"gP", "-U_N*cos(A)"},
      {"PsiX", "U_N*cos(A)*sin(alpha1) - " + F + "*cos(alpha1)"},
      {"PsiZ", "-U_N*cos(A)*cos(alpha1) - " + F + "*sin(alpha1)"}};
  const std::map<std::string, std::set<std::string>> modulated = {
      {"w0", {}},
      {"wX", {"alpha1", "alpha2"}},
      {"wY", {"alpha2"}},
      {"wZ", {"alpha1", "alpha2"}},
      {"wYZ", {"alpha1", "alpha2"}},
      {"er1", {"alpha2", "A"}},
      {"er3", {"alpha2", "A"}},
      {"gP", {"A"}},
      {"PsiX", {"alpha1", "alpha2", "A"}},
      {"PsiZ", {"alpha1", "alpha2", "A"}}};
  for (const auto& [name, text] : table) {
    INFO(name);
    const std::size_t q = param(m, name);
    const ex expected = evaluate_expression(text, scope).entries[0];
    const ex got = a.problem.reg.channels[0].regressor[q];
    const TrigPoly diff = to_trig_poly(got - expected, a.problem.reg.angles, a.problem.reg.angle_names);
    CHECK(diff.is_zero());
    std::set<std::string> by;
    for (auto j : a.parameters[q].modulated_by) by.insert(m.angles[j].name);
    CHECK(by == modulated.at(name));
  }
  // The known term UB.
  const ex ub = evaluate_expression("-U_N*sin(alpha2)*sin(A) + U_L*cos(alpha2)", scope).entries[0];
  CHECK(to_trig_poly(a.problem.reg.channels[0].known - ub, a.problem.reg.angles,
                     a.problem.reg.angle_names)
            .is_zero());
}

TEST_CASE("seed at generic azimuth: rank 8, two hidden combinations", "[symbolic][analysis][seed]") {
  const Model& m = seed_model();
  const Analysis a = analyze(m);
  const auto& id = a.identifiability;
  CHECK(id.rank == 8);
  CHECK(a.gramian.rank == 8);
  CHECK(id.null_space.size() == 2);
  std::set<std::string> hidden;
  for (std::size_t q = 0; q < m.parameters.size(); ++q)
    if (!id.identifiable[q]) hidden.insert(m.parameters[q].name);
  CHECK(hidden == std::set<std::string>{"w0", "wY", "er3", "gP"});
  CHECK_FALSE(a.interest_identifiable);

  // wY + U_N cos(A) er3 and w0 - U_N cos(A) gP, up to scaling.
  const ex UN = symbol_of(m, "U_N"), A = symbol_of(m, "A");
  REQUIRE(id.combinations.size() == 2);
  bool found_y = false, found_0 = false;
  for (const auto& c : id.combinations) {
    found_y = found_y || proportional(m, c, {{"wY", 1}, {"er3", UN * GiNaC::cos(A)}});
    found_0 = found_0 || proportional(m, c, {{"w0", 1}, {"gP", -UN * GiNaC::cos(A)}});
  }
  CHECK(found_y);
  CHECK(found_0);

  // The paper's blocks X2 and X3 (eq. (3)).
  REQUIRE(a.blocks.size() == 2);
  CHECK(names(m, a.blocks[0].parameters) == std::set<std::string>{"w0", "wY", "er1", "er3", "gP"});
  CHECK(names(m, a.blocks[1].parameters) ==
        std::set<std::string>{"wX", "PsiX", "PsiZ", "wZ", "wYZ"});
  CHECK(a.blocks[0].harmonics == std::vector<int>{0});
  CHECK(a.blocks[1].harmonics == std::vector<int>{-1, 1});

  // Invariance: A = 90 and 270 deg.
  REQUIRE(a.invariance.size() == 1);
  CHECK_FALSE(a.invariance[0].generic);
  REQUIRE(a.invariance[0].values.size() == 2);
  CHECK(a.invariance[0].values[0].degrees == Approx(90));
  CHECK(a.invariance[0].values[1].degrees == Approx(270));
  CHECK_FALSE(a.invariance[0].values[0].approximated);
}

TEST_CASE("seed at A = 90 deg: eight identifiable, conditions U_L and U_N",
          "[symbolic][analysis][seed]") {
  const Model& m = seed_model();
  AnalysisOptions o;
  o.fix["A"] = 90;
  const Analysis a = analyze(m, o);
  const auto& id = a.identifiability;
  CHECK(id.rank == 8);
  CHECK(a.gramian.rank == 8);
  CHECK(a.interest_identifiable);
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    const std::string& n = m.parameters[q].name;
    INFO(n);
    CHECK(id.identifiable[q] == (n != "er3" && n != "gP"));
  }
  // The hidden directions are er3 and gP themselves: their regressors vanish.
  REQUIRE(id.null_space.size() == 2);
  CHECK(id.null_space[0].terms.size() == 1);
  CHECK(id.null_space[1].terms.size() == 1);
  CHECK(id.combinations.empty());
  // Conditions: not at the equator (U_L != 0), not at a pole (U_N != 0).
  REQUIRE(id.degenerate_when.size() == 2);
  std::set<std::string> factors;
  for (const auto& c : id.degenerate_when) factors.insert(to_model_syntax(c.factor));
  CHECK(factors == std::set<std::string>{"U_L", "U_N"});
  for (const auto& c : id.degenerate_when) CHECK(c.rank_when_zero < 8);
  // The finer split of X3 at A = 90.
  REQUIRE(a.blocks.size() == 3);
  CHECK(names(m, a.blocks[0].parameters) == std::set<std::string>{"w0", "wY", "er1"});
  CHECK(names(m, a.blocks[1].parameters) == std::set<std::string>{"wX", "PsiZ"});
  CHECK(names(m, a.blocks[2].parameters) == std::set<std::string>{"wZ", "wYZ", "PsiX"});
  CHECK_FALSE(a.parameters[param(m, "er3")].block);
  CHECK(a.invariance.empty());
}

TEST_CASE("seed: grid programs need three values of each angle", "[symbolic][analysis][seed]") {
  for (bool fixed : {false, true}) {
    AnalysisOptions o;
    if (fixed) o.fix["A"] = 90;
    const Analysis a = analyze(seed_model(), o);
    REQUIRE(a.grid.per_angle.size() == 2);
    for (const auto& mv : a.grid.per_angle) {
      CHECK(mv.minimum == 3);
      CHECK(mv.lower_bound == 3);
      CHECK(mv.certified);
      CHECK(mv.witness_degrees.size() == 3);
    }
    CHECK(a.grid.joint);
  }
}

TEST_CASE("the same seed gives the same witnesses", "[symbolic][analysis]") {
  AnalysisOptions o;
  o.seed = 42;
  const Analysis a = analyze(seed_model(), o), b = analyze(seed_model(), o);
  CHECK(a.grid.joint_witness == b.grid.joint_witness);
}

}  // namespace HARMONID_TEST_UNIT
