#include "numeric/claims.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "fixtures/command.h"
#include "fixtures/models.h"
#include "numeric/design.h"
#include "numeric/program.h"
#include "numeric/verify.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

namespace {

using namespace harmonid;
using numeric::ClaimCheck;
using numeric::ClaimReason;
using numeric::ClaimVerdict;

const numeric::ClaimChecks& seed_checks() {
  static const symbolic::Analysis a = symbolic::analyze(testing::seed_model());
  static const numeric::ClaimChecks c = numeric::check_claims(a, testing::seed_model().constant_values(), 1);
  return c;
}

const ClaimCheck& check_of(std::size_t i) {
  REQUIRE(i < seed_checks().checks.size());
  return seed_checks().checks[i];
}

// The full spacing finding for n values from the start (half: from half a step).
bool spaced(const ClaimCheck& k, int n, bool half) {
  for (const auto& s : k.spacing)
    if (s.count == n && (s.offset_deg != 0) == half) return s.full_rank;
  FAIL("no spacing finding for " << n << " values");
  return false;
}

std::string names(const symbolic::Model& m, const std::vector<std::size_t>& ps) {
  std::string s;
  for (std::size_t p : ps) s += (s.empty() ? "" : ",") + m.parameters[p].name;
  return s;
}

// The rank of the grid of these values per program angle (every combination), against the
// continuum's.
std::pair<std::size_t, std::size_t> grid_rank(const symbolic::Analysis& a, const std::vector<std::vector<double>>& values) {
  numeric::Program prog;
  for (std::size_t j : a.problem.program) prog.angles.push_back(a.model->angles[j].name);
  std::vector<std::size_t> idx(values.size(), 0);
  for (;;) {
    numeric::ProgramRow row;
    for (std::size_t jj = 0; jj < values.size(); ++jj) row.angles_deg.push_back(values[jj][idx[jj]]);
    prog.rows.push_back(row);
    std::size_t jj = values.size();
    while (jj > 0 && ++idx[jj - 1] == values[jj - 1].size()) idx[--jj] = 0;
    if (jj == 0) break;
  }
  const numeric::Verification v = numeric::verify_program(a, prog, a.model->constant_values());
  return {v.rank, v.continuum_rank};
}

// The accelerometer triad on a single-axis tumble table, its block turned on a fixture by M
// (three mountings): 14 unknowns, 3 channels.
const char* const kTumbleMountings =
    "name: tumble\n"
    "angles:\n"
    "  t: {}\n"
    "  M: {values: [0, 90, 225]}\n"
    "parameters:\n"
    "  b: [bX, bY, bZ]\n"
    "  s: [sX, sY, sZ]\n"
    "  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]\n"
    "  lev: [l1, l2]\n"
    "interest: [b, s, m]\n"
    "linearize: true\n"
    "definitions:\n"
    "  f_L: [0, 0, 1]\n"
    "  e: [1, 0, 0]\n"
    "  n: [0, 1, 0]\n"
    "  P: rot(e, l1) * rot(n, l2) * rot(n, t) * rot(e, M)\n"
    "  f: transpose(P) * f_L\n"
    "  N: [[1 + sX, mXY, mXZ], [mYX, 1 + sY, mYZ], [mZX, mZY, 1 + sZ]]\n"
    "  a: N * f + b\n"
    "measurements:\n"
    "  a_X: entry(a, 1)\n"
    "  a_Y: entry(a, 2)\n"
    "  a_Z: entry(a, 3)\n";

}  // namespace

TEST_CASE("the seed paper's claims: modulation, blocks and invariance", "[numeric][claims][seed]") {
  const symbolic::Model& m = testing::seed_model();
  REQUIRE(m.claims.size() == 15);
  REQUIRE(seed_checks().checks.size() == 15);
  // The six modulation statements after eq. (3) are the modulation table's.
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("claim " << i);
    CHECK(m.claims[i].kind == symbolic::Claim::Kind::modulation);
    CHECK(check_of(i).verdict == ClaimVerdict::confirmed);
    CHECK(check_of(i).modulation.empty());
  }
  // X2 and X3 are the blocks of frequency separation in alpha1, A left symbolic.
  for (std::size_t i : {6u, 7u}) {
    const ClaimCheck& k = check_of(i);
    CHECK(k.verdict == ClaimVerdict::confirmed);
    CHECK(k.reason == ClaimReason::block_same);
    REQUIRE(k.separating_angle);
    CHECK(m.angles[*k.separating_angle].name == "alpha1");
    REQUIRE(k.blocks.size() == 1);
  }
  CHECK(check_of(6).blocks[0].harmonics == std::vector<int>{0});
  CHECK(check_of(7).blocks[0].harmonics.size() == 2);
  // A = 90 deg: an invariance value (90 and 270 found), er3 and gP drop out, and the
  // measurement is stationary in A there.
  const ClaimCheck& inv = check_of(8);
  CHECK(inv.verdict == ClaimVerdict::confirmed);
  CHECK(inv.value_found);
  REQUIRE(inv.invariance_values.size() == 2);
  CHECK(inv.invariance_values[0] == Approx(90));
  CHECK(inv.invariance_values[1] == Approx(270));
  CHECK(names(m, inv.vanishing) == "er3,gP");
  CHECK(inv.not_vanishing.empty());
  CHECK(inv.stationary);
  CHECK(inv.rank_at_value == 8);
}

TEST_CASE("the seed paper's claims: values of the angles and program sizes", "[numeric][claims][seed]") {
  // Three values of alpha1: the proved minimum, and three equally spaced ones work.
  const ClaimCheck& a1 = check_of(9);
  CHECK(a1.verdict == ClaimVerdict::confirmed);
  CHECK(a1.minimum == 3);
  CHECK(a1.certified);
  CHECK(a1.highest_harmonic == 1);
  CHECK(spaced(a1, 3, false));
  CHECK(a1.fixed_deg.at("A") == 90);

  // Six values of alpha2 suffice, but three well-chosen ones are the minimum; no three
  // equally spaced ones work, four do from 45 deg only, five always (2K+1, K = 2).
  const ClaimCheck& six = check_of(10);
  CHECK(six.verdict == ClaimVerdict::refined);
  CHECK(six.reason == ClaimReason::values_fewer_suffice);
  CHECK(six.minimum == 3);
  CHECK(six.lower_bound == 3);
  CHECK(six.certified);
  CHECK(six.witness_deg.size() == 3);
  CHECK(six.highest_harmonic == 2);
  CHECK_FALSE(spaced(six, 3, false));
  CHECK_FALSE(spaced(six, 3, true));
  CHECK_FALSE(spaced(six, 4, false));
  CHECK(spaced(six, 4, true));
  CHECK(spaced(six, 5, false));
  CHECK(spaced(six, 6, false));

  // Three, four or five: three is the minimum, but three must be chosen.
  const ClaimCheck& sub = check_of(11);
  CHECK(sub.verdict == ClaimVerdict::refined);
  CHECK(sub.reason == ClaimReason::values_chosen);

  // 18 positions: 3 x 6 and 6 x 3 identify, the equally spaced 3 x 6 from 0 deg among them.
  const ClaimCheck& p18 = check_of(12);
  CHECK(p18.verdict == ClaimVerdict::confirmed);
  REQUIRE(p18.grids.size() == 2);
  CHECK(p18.grids[0].sizes == std::vector<int>{3, 6});
  CHECK(p18.grids[1].sizes == std::vector<int>{6, 3});
  REQUIRE(!p18.grids[0].spaced.empty());
  CHECK(p18.grids[0].spaced[0].offsets_deg == std::vector<double>{0, 0});
  CHECK(p18.grids[0].spaced[0].identifies);
  CHECK(p18.minimal_grid == std::vector<int>{3, 3});
  CHECK(p18.minimal_positions == 9);

  // 12 positions: the equally spaced 3 x 4 grid loses rank from 0 deg (sin 2 alpha2
  // vanishes there) and identifies from 45 deg.
  const ClaimCheck& p12 = check_of(13);
  CHECK(p12.verdict == ClaimVerdict::confirmed);
  const auto g34 = std::find_if(p12.grids.begin(), p12.grids.end(),
                                [](const numeric::GridFinding& g) { return g.sizes == std::vector<int>{3, 4}; });
  REQUIRE(g34 != p12.grids.end());
  bool from0 = true, from45 = false;
  for (const auto& sp : g34->spaced) {
    if (sp.offsets_deg[1] == 0) from0 = from0 && sp.identifies;
    if (sp.offsets_deg[1] == Approx(45)) from45 = from45 || sp.identifies;
  }
  CHECK_FALSE(from0);
  CHECK(from45);

  // 9 positions: the proved minimal 3 x 3 grid, but no equally spaced one.
  const ClaimCheck& p9 = check_of(14);
  CHECK(p9.verdict == ClaimVerdict::refined);
  CHECK(p9.reason == ClaimReason::program_chosen_values);
  REQUIRE(p9.grids.size() == 1);
  CHECK(p9.grids[0].sizes == std::vector<int>{3, 3});
  CHECK(p9.minimal_proved);
  for (const auto& sp : p9.grids[0].spaced) CHECK_FALSE(sp.identifies);
  CHECK(seed_checks().count(ClaimVerdict::confirmed) + seed_checks().count(ClaimVerdict::refined) == 15);
}

TEST_CASE("analyze's confirmation: the numeric checks and the claims, or why they were skipped",
          "[numeric][claims][seed]") {
  const symbolic::Model& m = testing::seed_model();
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::AnalysisConfirmation c = numeric::confirm_analysis(a, {}, 1);
  REQUIRE(c.checks);
  CHECK(c.checks->all_passed());
  CHECK(c.checks_skipped.empty());
  REQUIRE(c.claims);
  CHECK(c.claims->checks.size() == m.claims.size());
  CHECK(c.claims->checks.size() == seed_checks().checks.size());
  CHECK(c.claims_skipped.empty());
  const numeric::AnalysisConfirmation unchecked = numeric::confirm_analysis(a, {}, 1, false);
  CHECK_FALSE(unchecked.checks);
  CHECK(unchecked.checks_skipped.empty());
  CHECK(unchecked.claims);  // the claims are checked all the same

  // The Earth rate without a value: neither can be checked, and each says why.
  std::ifstream in(testing::shipped_model_path("dtg-horizontal-stand"), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string value = "value: 15.041067, ";
  REQUIRE(yaml.find(value) != std::string::npos);
  yaml.erase(yaml.find(value), value.size());
  const symbolic::Model bare = symbolic::load_model_text(yaml, "bare.yaml");
  std::string why;
  try {
    bare.constant_values();
  } catch (const InputError& e) {
    why = e.what();
  }
  REQUIRE(why.find("has no value") != std::string::npos);
  const symbolic::Analysis b = symbolic::analyze(bare);
  const numeric::AnalysisConfirmation skipped = numeric::confirm_analysis(b, {}, 1);
  CHECK_FALSE(skipped.checks);
  CHECK(skipped.checks_skipped == "not checked numerically: " + why);
  CHECK_FALSE(skipped.claims);
  CHECK(skipped.claims_skipped == "claims not checked: " + why);
  const numeric::AnalysisConfirmation given = numeric::confirm_analysis(b, {{"Omega", 15.041067}}, 1);
  CHECK(given.checks);
  CHECK(given.claims);
  CHECK(given.checks_skipped.empty());
}

TEST_CASE("false claims are not confirmed, and a block that splits is refined", "[numeric][claims]") {
  // The seed's model with claims that its analysis contradicts.
  std::string text = testing::read_file(testing::shipped_model_path("dtg-horizontal-stand"));
  text = text.substr(0, text.find("\nclaims:"));
  text +=
      "\nclaims:\n"
      "  - {kind: modulation, parameters: [wY], by: [alpha1, alpha2], where: x}\n"
      "  - {kind: block, parameters: [w0, wX], where: x}\n"
      "  - {kind: block, name: X3, parameters: [wX, PsiX, PsiZ, wZ, wYZ], at: {A: 90}, where: x}\n"
      "  - {kind: invariance, angle: A, value: 45, to: [A, er3], where: x}\n"
      "  - {kind: values, angle: alpha2, count: 2, at: {A: 90}, where: x}\n"
      "  - {kind: values, angle: alpha1, count: 4, sense: minimal, at: {A: 90}, where: x}\n"
      "  - {kind: program, positions: 8, at: {A: 90}, where: x}\n";
  const symbolic::Model m = symbolic::load_model_text(text, "false.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 7);
  CHECK(c.checks[0].verdict == ClaimVerdict::not_confirmed);
  REQUIRE(c.checks[0].modulation.size() == 1);
  CHECK(c.checks[0].modulation[0].found.size() == 1);
  CHECK(c.checks[1].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[1].reason == ClaimReason::block_crosses);
  // At A = 90 X3 splits into [wX, PsiZ] and [wZ, wYZ, PsiX].
  CHECK(c.checks[2].verdict == ClaimVerdict::refined);
  CHECK(c.checks[2].reason == ClaimReason::block_splits);
  CHECK(c.checks[2].blocks.size() == 2);
  // A = 45: not an invariance value, er3's regressor stays, UB is not stationary.
  CHECK(c.checks[3].verdict == ClaimVerdict::not_confirmed);
  CHECK_FALSE(c.checks[3].value_found);
  CHECK(c.checks[3].not_vanishing.size() == 1);
  CHECK_FALSE(c.checks[3].stationary);
  CHECK(c.checks[4].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[4].reason == ClaimReason::values_too_few);
  CHECK(c.checks[5].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[5].reason == ClaimReason::values_not_minimal);
  // 8 positions: 1 x 8, 2 x 4, 4 x 2, 8 x 1 all fall short of the 3 x 3 grid.
  CHECK(c.checks[6].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[6].reason == ClaimReason::program_no_grid);
  CHECK(c.checks[6].short_sizes == 4);
}

TEST_CASE("a program claim takes a discrete angle's own values for its equally spaced grids",
          "[numeric][claims][discrete]") {
  // M is a mounting of two values: the 2 x 2 grid of t 0 and 180 by M 0 and 90 identifies.
  const symbolic::Model m = symbolic::load_model_text(
      "name: c02\n"
      "angles:\n"
      "  t: {}\n"
      "  M: {values: [0, 90]}\n"
      "parameters:\n"
      "  p: [x0, x1, x2]\n"
      "measurements:\n"
      "  I: x0 + x1*cos(t) + x2*sin(M)\n"
      "claims:\n"
      "  - {kind: program, positions: 4, where: x}\n",
      "c02.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 1);
  const ClaimCheck& k = c.checks[0];
  CHECK(k.verdict == ClaimVerdict::confirmed);
  CHECK(k.reason == ClaimReason::program_equal_grid);
  // 1 x 4 would need four values of M: not a grid of 4 positions.
  REQUIRE(k.grids.size() == 1);
  CHECK(k.grids[0].sizes == std::vector<int>{2, 2});
  // Only from the start in M (it has no half step); t from 0 and from 90.
  for (const auto& sp : k.grids[0].spaced) CHECK(sp.offsets_deg[1] == 0);
  REQUIRE(!k.grids[0].spaced.empty());
  CHECK(k.grids[0].spaced[0].identifies);
  CHECK(k.grids[0].spaced[0].rank == 3);
  const symbolic::Angle& M = m.angles[*m.find_angle("M")];
  CHECK(numeric::equally_spaced_values(M, 2) == std::vector<double>{0, 90});
  const auto [rank, continuum] = grid_rank(a, {{0, 180}, {0, 90}});
  CHECK(rank == 3);
  CHECK(continuum == 3);

  // Three mountings: 6 and 9 positions identify with t equally spaced and M on its values.
  const symbolic::Model t = symbolic::load_model_text(std::string(kTumbleMountings) +
                                                          "claims:\n"
                                                          "  - {kind: program, positions: 6, where: x}\n"
                                                          "  - {kind: program, positions: 9, where: x}\n",
                                                      "tumble.yaml");
  const symbolic::Analysis ta = symbolic::analyze(t);
  const auto tc = numeric::check_claims(ta, t.constant_values(), 1);
  REQUIRE(tc.checks.size() == 2);
  for (const ClaimCheck& p : tc.checks) {
    CHECK(p.verdict == ClaimVerdict::confirmed);
    CHECK(p.reason == ClaimReason::program_equal_grid);
  }
  const auto g32 = std::find_if(tc.checks[0].grids.begin(), tc.checks[0].grids.end(),
                                [](const numeric::GridFinding& g) { return g.sizes == std::vector<int>{3, 2}; });
  REQUIRE(g32 != tc.checks[0].grids.end());
  REQUIRE(!g32->spaced.empty());
  CHECK(g32->spaced[0].identifies);
  CHECK(g32->spaced[0].rank == 14);
  const auto [trank, tcontinuum] = grid_rank(ta, {{0, 120, 240}, {0, 90}});
  CHECK(trank == 14);
  CHECK(tcontinuum == 14);

  // The shipped gyro triad in three mountings: 3 x 2 is t 0, 120, 240 by M 0, 120.
  std::string gyro = testing::read_file(testing::shipped_model_path("gyro-triad-single-axis-mountings"));
  gyro = gyro.substr(0, gyro.find("\nclaims:")) + "\nclaims:\n  - {kind: program, positions: 6, where: x}\n";
  const symbolic::Model g = symbolic::load_model_text(gyro, "mountings.yaml");
  const symbolic::Analysis ga = symbolic::analyze(g);
  const auto gc = numeric::check_claims(ga, g.constant_values(), 1);
  REQUIRE(gc.checks.size() == 1);
  CHECK(gc.checks[0].verdict == ClaimVerdict::confirmed);
  const auto gyro32 = std::find_if(gc.checks[0].grids.begin(), gc.checks[0].grids.end(),
                                   [](const numeric::GridFinding& f) { return f.sizes == std::vector<int>{3, 2}; });
  REQUIRE(gyro32 != gc.checks[0].grids.end());
  REQUIRE(!gyro32->spaced.empty());
  CHECK(gyro32->spaced[0].identifies);
  const auto [grank, gcontinuum] = grid_rank(ga, {{0, 120, 240}, {0, 120}});
  CHECK(grank == gcontinuum);
  CHECK(gyro32->spaced[0].rank == grank);
}

TEST_CASE("a minimal count proved by the grid search's counting is confirmed", "[numeric][claims]") {
  // One value of t: 3 mountings x 3 channels give 9 rows for 14 unknowns, whatever the
  // value; the per-angle bound alone is 1.
  const symbolic::Model m = symbolic::load_model_text(std::string(kTumbleMountings) +
                                                          "claims:\n"
                                                          "  - {kind: values, angle: t, count: 2, sense: minimal, where: x}\n"
                                                          "  - {kind: values, angle: t, count: 1, sense: minimal, where: x}\n"
                                                          "  - {kind: values, angle: t, count: 1, where: x}\n",
                                                      "tumble.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 3);
  const ClaimCheck& two = c.checks[0];
  CHECK(two.verdict == ClaimVerdict::confirmed);
  CHECK(two.reason == ClaimReason::values_minimum);
  CHECK(two.minimum == 2);
  CHECK(two.lower_bound == 2);
  CHECK(two.certified);
  // Below the proved bound: contradicted.
  CHECK(c.checks[1].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[1].reason == ClaimReason::values_not_minimal);
  CHECK(c.checks[2].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[2].reason == ClaimReason::values_too_few);
}

TEST_CASE("a minimal count the analysis does not prove is undecided and not contradicted", "[numeric][claims]") {
  // A gyro triad on a three-axis stand: two values of alpha1 suffice, one value reaches rank
  // 15 of 16 at random points, but nothing proves one value short.
  const symbolic::Model m = symbolic::load_model_text(
      "name: m03c\n"
      "angles:\n"
      "  alpha1: {}\n"
      "  alpha2: {}\n"
      "  alpha3: {}\n"
      "constants:\n"
      "  Omega: 15.041067\n"
      "  phi: 55.75*deg\n"
      "  U_N: Omega*cos(phi)\n"
      "  U_L: Omega*sin(phi)\n"
      "parameters:\n"
      "  b: [bX, bY, bZ]\n"
      "  s: [sX, sY, sZ]\n"
      "  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]\n"
      "  st: [l1, l2, gam, del]\n"
      "interest: [b, s, m]\n"
      "linearize: true\n"
      "definitions:\n"
      "  Omega_L: [0, U_N, U_L]\n"
      "  e: [1, 0, 0]\n"
      "  n: [0, 1, 0]\n"
      "  u: [0, 0, 1]\n"
      "  P: rot(e, l1) * rot(n, l2) * rot(n, alpha3) * rot(e, gam) * rot(u, alpha2) * rot(n, del) * rot(e, alpha1)\n"
      "  w_B: transpose(P) * Omega_L\n"
      "  N: [[1 + sX, mXY, mXZ], [mYX, 1 + sY, mYZ], [mZX, mZY, 1 + sZ]]\n"
      "  W: N * w_B + b\n"
      "measurements:\n"
      "  W_X: entry(W, 1)\n"
      "  W_Y: entry(W, 2)\n"
      "  W_Z: entry(W, 3)\n"
      "claims:\n"
      "  - {kind: values, angle: alpha1, count: 2, sense: minimal, where: x}\n"
      "  - {kind: values, angle: alpha1, count: 1, where: x}\n"
      "  - {kind: values, angle: alpha1, count: 3, sense: minimal, where: x}\n",
      "m03c.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 3);
  const ClaimCheck& two = c.checks[0];
  REQUIRE(two.minimum == 2);
  REQUIRE_FALSE(two.certified);
  CHECK(two.lower_bound < 2);
  CHECK(two.verdict == ClaimVerdict::undecided);
  CHECK(two.reason == ClaimReason::values_minimum_unproved);
  // One value: at or above the proved bound, below the witness.
  CHECK(c.checks[1].verdict == ClaimVerdict::undecided);
  CHECK(c.checks[1].reason == ClaimReason::values_minimum_unproved);
  // Three as the fewest: two are known to suffice, so that is contradicted.
  CHECK(c.checks[2].verdict == ClaimVerdict::not_confirmed);
  CHECK(c.checks[2].reason == ClaimReason::values_not_minimal);
}

TEST_CASE("an invariance claim at a value that depends on the constants is checked at their values",
          "[numeric][claims]") {
  // A two-axis stand whose outer axis, at azimuth A, is raised by eps above the horizontal.
  // The stand errors er3, gP leave the measurement where the outer axis is perpendicular to
  // the Earth rate, U_N cos(A) cos(eps) + U_L sin(eps) = 0: cos(A) = -tan(phi) tan(eps),
  // A = 122.3143 and 237.6857 deg at phi = 55.75, eps = 20 deg, numbers a source rounds.
  // The known term is not stationary in A there (its derivative is of the order of the
  // Earth rate), unlike the horizontal stand's at 90 deg.
  const std::string text = R"(name: tilted
angles:
  alpha1: {}
  alpha2: {}
  A: {fixed: true}
constants:
  Omega: 15.041067
  phi: 55.75*deg
  eps: 20*deg
  U_N: Omega*cos(phi)
  U_L: Omega*sin(phi)
parameters:
  w: [w0, wX, wY, wZ, wYZ]
  gamma: [er1, er3, gP]
interest: [w]
linearize: true
definitions:
  Omega_L: [0, U_N, U_L]
  g_L: [0, 0, -1]
  o: [sin(A)*cos(eps), cos(A)*cos(eps), sin(eps)]
  ww: [-sin(A)*sin(eps), -cos(A)*sin(eps), cos(eps)]
  v: cross(o, ww)
  P0: hcat(o, ww, v)
  P: rot(v, er3) * rot(o, er1) * rot(o, alpha2) * rot(v, gP) * rot(ww, alpha1) * P0
  g_B: transpose(P) * g_L
  gX: entry(g_B, 1)
  gY: entry(g_B, 2)
  gZ: entry(g_B, 3)
measurements:
  I_Y: dot(col(P, 2), Omega_L) + w0 + wX*gX + wY*gY + wZ*gZ + wYZ*gY*gZ
claims:
  - {kind: invariance, angle: A, value: 122.314, to: [gP, er3], where: a}
  - {kind: invariance, angle: A, value: 122.5, to: [gP, er3], where: b}
  - {kind: invariance, angle: A, value: 237.686, to: [A, gP, er3], where: c}
)";
  const symbolic::Model m = symbolic::load_model_text(text, "tilted.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto c = numeric::check_claims(a, m.constant_values(), 1);
  REQUIRE(c.checks.size() == 3);
  const double expected = std::acos(-std::tan(55.75 * M_PI / 180) * std::tan(20 * M_PI / 180)) * 180 / M_PI;
  CHECK(c.checks[0].verdict == ClaimVerdict::confirmed);
  REQUIRE(c.checks[0].value_at_constants);
  CHECK(*c.checks[0].value_at_constants == Approx(expected).epsilon(1e-9));
  CHECK(c.checks[0].vanishing.size() == 2);
  CHECK(c.checks[0].not_vanishing.empty());
  // 0.19 deg off: not the value, and the regressors stay.
  CHECK(c.checks[1].verdict == ClaimVerdict::not_confirmed);
  CHECK_FALSE(c.checks[1].value_found);
  CHECK(c.checks[1].not_vanishing.size() == 2);
  // The other zero: the regressors vanish, the known term is not stationary.
  CHECK(c.checks[2].verdict == ClaimVerdict::not_confirmed);
  REQUIRE(c.checks[2].value_at_constants);
  CHECK(*c.checks[2].value_at_constants == Approx(360 - expected).epsilon(1e-9));
  CHECK(c.checks[2].vanishing.size() == 2);
  CHECK_FALSE(c.checks[2].stationary);
}

}  // namespace HARMONID_TEST_UNIT
