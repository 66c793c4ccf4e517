// The position table (numeric::position_table) against independent evaluations: the
// quantities against their physics (a unit input axis, the Earth rate and gravity along
// it), the seed's explicit model against the one derived from the stand's kinematics, and
// the excited parameters against the symbolic regressors evaluated by GiNaC.
#include "numeric/positions.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "fixtures/models.h"
#include "numeric/program.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::symbolic::Analysis;
using harmonid::symbolic::Model;

namespace {

std::vector<std::vector<double>> program_3x6() {
  std::vector<std::vector<double>> p;
  for (double a2 : {0, 60, 120, 180, 240, 300})
    for (double a1 : {0, 120, 240}) p.push_back({a1, a2});
  return p;
}

Analysis at_azimuth(const Model& m, double deg) {
  symbolic::AnalysisOptions o;
  o.fix["A"] = deg;
  o.grid = false;
  return symbolic::analyze(m, o);
}

}  // namespace

TEST_CASE("position table: the seed's quantities follow the physics", "[numeric][positions]") {
  const Model& m = testing::seed_model();
  const Analysis a = at_azimuth(m, 90);
  const auto constants = m.constant_values();
  const numeric::PositionTable t = numeric::position_table(a, constants, program_3x6());
  REQUIRE(t.rows.size() == 18);
  REQUIRE(m.quantities.size() == 3);
  const double UN = constants.at("U_N"), UL = constants.at("U_L");
  for (const auto& r : t.rows) {
    const double a2 = r.degrees[1] * M_PI / 180;
    REQUIRE(r.quantities.size() == 3);
    const auto& e = r.quantities[0];
    REQUIRE(e.size() == 3);
    CHECK(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] == Approx(1));
    // The Earth rate (0, U_N, U_L) along the axis, and gravity (0, 0, -1) along it.
    CHECK(r.quantities[1][0] == Approx(UN * e[1] + UL * e[2]).margin(1e-12));
    CHECK(r.quantities[2][0] == Approx(-e[2]).margin(1e-12));
    CHECK(r.quantities[2][0] == Approx(-std::cos(a2)).margin(1e-12));
    // The known term is the Earth rate along the input axis.
    REQUIRE(r.known.size() == 1);
    CHECK(r.known[0] == Approx(r.quantities[1][0]).margin(1e-12));
  }
  // At A = 90 deg the regressors of er3 and gP vanish: no position excites them.
  std::vector<std::string> never;
  for (std::size_t q = 0; q < t.never_excited.size(); ++q)
    if (t.never_excited[q]) never.push_back(m.parameters[q].name);
  CHECK(never == std::vector<std::string>{"er3", "gP"});
  // Elsewhere every parameter is excited somewhere.
  const numeric::PositionTable t60 = numeric::position_table(at_azimuth(m, 60), constants, program_3x6());
  for (bool n : t60.never_excited) CHECK_FALSE(n);
}

TEST_CASE("position table: the explicit and the kinematic seed agree position by position", "[numeric][positions]") {
  const Model& explicit_model = testing::seed_model();
  const Model kinematic = symbolic::load_model_file(testing::shipped_model_path("dtg-horizontal-stand-kinematic"));
  for (double azimuth : {90.0, 60.0}) {
    const auto t1 = numeric::position_table(at_azimuth(explicit_model, azimuth), explicit_model.constant_values(), program_3x6());
    const auto t2 = numeric::position_table(at_azimuth(kinematic, azimuth), kinematic.constant_values(), program_3x6());
    REQUIRE(t1.rows.size() == t2.rows.size());
    for (std::size_t i = 0; i < t1.rows.size(); ++i) {
      REQUIRE(t1.rows[i].quantities.size() == t2.rows[i].quantities.size());
      for (std::size_t k = 0; k < t1.rows[i].quantities.size(); ++k)
        for (std::size_t c = 0; c < t1.rows[i].quantities[k].size(); ++c)
          CHECK(t1.rows[i].quantities[k][c] == Approx(t2.rows[i].quantities[k][c]).margin(1e-12));
      CHECK(t1.rows[i].excited == t2.rows[i].excited);
      CHECK(t1.rows[i].known[0] == Approx(t2.rows[i].known[0]).margin(1e-12));
    }
  }
}

TEST_CASE("position table: excited parameters are the non-zero symbolic regressors", "[numeric][positions][property]") {
  for (const char* name : {"dtg-horizontal-stand", "dtg-two-channel", "accelerometer-triad-six-position",
                           "gyro-triad-three-axis"}) {
    const Model m = symbolic::load_model_file(testing::shipped_model_path(name));
    symbolic::AnalysisOptions o;
    o.grid = false;
    for (const auto& an : m.angles)
      if (an.fixed) o.fix[an.name] = 90;
    const Analysis a = symbolic::analyze(m, o);
    const auto constants = m.constant_values();
    // Multiples of 45 deg make many regressors vanish exactly.
    std::vector<std::vector<double>> positions;
    const std::size_t n = a.problem.program.size();
    for (int k = 0; k < 16; ++k) {
      std::vector<double> x;
      for (std::size_t jj = 0; jj < n; ++jj) x.push_back(45.0 * ((k * (jj + 3) + jj) % 8));
      positions.push_back(x);
    }
    const auto t = numeric::position_table(a, constants, positions);
    for (const auto& r : t.rows) {
      GiNaC::exmap at;
      for (const auto& c : m.constants) at[c.symbol] = constants.at(c.name);
      for (std::size_t jj = 0; jj < n; ++jj) at[m.angles[a.problem.program[jj]].symbol] = GiNaC::Pi * GiNaC::numeric(static_cast<long>(r.degrees[jj])) / 180;
      for (const auto& [j, v] : a.problem.fixed) at[m.angles[j].symbol] = GiNaC::Pi * GiNaC::numeric(static_cast<long>(v.degrees)) / 180;
      for (std::size_t q = 0; q < m.parameters.size(); ++q) {
        bool nonzero = false;
        for (const auto& ch : a.problem.reg.channels) {
          const GiNaC::ex v = GiNaC::evalf(ch.regressor[q].subs(at));
          nonzero = nonzero || std::fabs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) > 1e-12;
        }
        INFO(name << " " << m.parameters[q].name << " at " << r.degrees[0]);
        CHECK(r.excited[q] == nonzero);
      }
    }
  }
}

TEST_CASE("position table: repeats are merged and counted", "[numeric][positions]") {
  const Model& m = testing::seed_model();
  const Analysis a = at_azimuth(m, 90);
  const auto t = numeric::position_table(a, m.constant_values(), {{0, 0}, {0, 90}, {0, 0}});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0].repeats == 2);
  CHECK(t.rows[1].repeats == 1);
  CHECK_THROWS_AS(numeric::position_table(a, m.constant_values(), {{0}}), std::invalid_argument);
}

}  // namespace HARMONID_TEST_UNIT
