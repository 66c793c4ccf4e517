// Discrete program angles (mountings): a gyro triad on a single-axis table, turned about
// its X axis on a fixture by M, analyzed with M as a discrete angle and, as the reference,
// with the mountings written out as channel sets (tests/models/gyro-triad-table-two-mountings
// .yaml and the pairs generated below). The discrete model must give the reference's rank,
// null space, combinations, conditions, blocks and minimal grids, its copies the
// reference's regressors exactly, and the numeric layer (checks, verify, design) the same
// figures with a program that picks one value of M per position.
#include <ginac/ginac.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fixtures/command.h"
#include "numeric/checks.h"
#include "numeric/evaluator.h"
#include "numeric/program.h"
#include "numeric/verify.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string test_model(const std::string& name) {
  return std::string(HARMONID_TEST_FIXTURES) + "/../models/" + name + ".yaml";
}

// The common part of both forms of the model.
const char* const kHead = R"(
angles:
  t: {description: rotation of the table about its vertical axis}
ANGLE_M
constants:
  Omega: {value: 15.041067}
  phi:   {value: 55.75*deg}
  U_N:   {value: Omega*cos(phi)}
  U_L:   {value: Omega*sin(phi)}
parameters:
  b: [bX, bY, bZ]
  s: [sX, sY, sZ]
  m: [mXY, mXZ, mYX, mYZ, mZX, mZY]
  lev: [l1, l2]
interest: [b, s, m]
linearize: true
definitions:
  Omega_L: [0, U_N, U_L]
  T: rot([1, 0, 0], l1) * rot([0, 1, 0], l2) * rot([0, 0, 1], t)
  N: [[1 + sX, mXY, mXZ], [mYX, 1 + sY, mYZ], [mZX, mZY, 1 + sZ]]
)";

std::string replaced(std::string s, const std::string& what, const std::string& with) {
  s.replace(s.find(what), what.size(), with);
  return s;
}

// The discrete form: one angle M with `values`, three channels.
std::string discrete_text(const std::string& values) {
  return "name: discrete\n" +
         replaced(kHead, "ANGLE_M", "  M: {values: [" + values + "]}") +
         "  W: N * transpose(T * rot([1, 0, 0], M)) * Omega_L + b\n"
         "measurements:\n  W_X: entry(W, 1)\n  W_Y: entry(W, 2)\n  W_Z: entry(W, 3)\n";
}

// The reference: one channel set per value, the rotation about X written as a matrix of
// the value's cos and sin in the model language (exact, as the expressions are).
std::string reference_text(const std::vector<std::string>& values) {
  std::string defs, meas;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string c = "cos((" + values[i] + ")*deg)", s = "sin((" + values[i] + ")*deg)";
    const std::string k = std::to_string(i + 1);
    defs += "  R" + k + ": [[1, 0, 0], [0, " + c + ", -" + s + "], [0, " + s + ", " + c + "]]\n";
    defs += "  W" + k + ": N * transpose(T * R" + k + ") * Omega_L + b\n";
    for (int a = 0; a < 3; ++a)
      meas += "  W" + k + "_" + std::string(1, "XYZ"[a]) + ": entry(W" + k + ", " + std::to_string(a + 1) + ")\n";
  }
  return "name: reference\n" + replaced(kHead, "ANGLE_M", "") + defs + "measurements:\n" + meas;
}

// The discrete model's symbols replaced by the reference's of the same names.
GiNaC::exmap to_reference(const symbolic::Model& d, const symbolic::Model& r) {
  GiNaC::exmap m;
  for (std::size_t i = 0; i < r.constants.size(); ++i) m[d.constants[i].symbol] = r.constants[i].symbol;
  for (std::size_t i = 0; i < r.parameters.size(); ++i) m[d.parameters[i].symbol] = r.parameters[i].symbol;
  m[d.angles[*d.find_angle("t")].symbol] = r.angles[*r.find_angle("t")].symbol;
  return m;
}

bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return GiNaC::normal(GiNaC::expand(a - b)).is_zero(); }

// Both analyses, and every conclusion of the discrete one against the reference.
void compare(const std::vector<std::string>& values) {
  std::string list;
  for (const auto& v : values) list += (list.empty() ? "" : ", ") + v;
  INFO("values: " << list);
  const symbolic::Model d = symbolic::load_model_text(discrete_text(list), "discrete.yaml");
  const symbolic::Model r = symbolic::load_model_text(reference_text(values), "reference.yaml");
  const GiNaC::exmap map = to_reference(d, r);
  REQUIRE(d.channels.size() == r.channels.size());
  REQUIRE(d.channels_per_position() == 3);
  CHECK(d.channels[3].name == "W_X@M=" + values[1]);
  CHECK(d.channels[3].base == "W_X");

  // The copies are the reference's channels, exactly (the value substituted).
  for (std::size_t c = 0; c < d.channels.size(); ++c)
    for (std::size_t q = 0; q < d.parameters.size(); ++q) {
      const GiNaC::ex hd = d.channels[c].expression.diff(d.parameters[q].symbol).subs(map);
      const GiNaC::ex hr = r.channels[c].expression.diff(r.parameters[q].symbol);
      INFO(d.channels[c].name << ", " << d.parameters[q].name);
      CHECK(same(hd, hr));
    }

  const symbolic::Analysis ad = symbolic::analyze(d);
  const symbolic::Analysis ar = symbolic::analyze(r);
  const auto& idd = ad.identifiability;
  const auto& idr = ar.identifiability;
  CHECK(idd.rank == idr.rank);
  CHECK(idd.identifiable == idr.identifiable);
  CHECK(ad.interest_identifiable == ar.interest_identifiable);
  REQUIRE(idd.null_space.size() == idr.null_space.size());
  for (std::size_t k = 0; k < idr.null_space.size(); ++k) {
    REQUIRE(idd.null_space[k].terms.size() == idr.null_space[k].terms.size());
    for (std::size_t i = 0; i < idr.null_space[k].terms.size(); ++i) {
      CHECK(idd.null_space[k].terms[i].first == idr.null_space[k].terms[i].first);
      CHECK(same(idd.null_space[k].terms[i].second.subs(map), idr.null_space[k].terms[i].second));
    }
  }
  REQUIRE(idd.combinations.size() == idr.combinations.size());
  for (std::size_t k = 0; k < idr.combinations.size(); ++k)
    for (std::size_t i = 0; i < idr.combinations[k].terms.size(); ++i)
      CHECK(same(idd.combinations[k].terms[i].second.subs(map), idr.combinations[k].terms[i].second));
  REQUIRE(idd.degenerate_when.size() == idr.degenerate_when.size());
  for (std::size_t k = 0; k < idr.degenerate_when.size(); ++k) {
    CHECK(same(idd.degenerate_when[k].factor.subs(map), idr.degenerate_when[k].factor));
    CHECK(idd.degenerate_when[k].rank_when_zero == idr.degenerate_when[k].rank_when_zero);
  }
  REQUIRE(ad.blocks.size() == ar.blocks.size());
  for (std::size_t k = 0; k < ar.blocks.size(); ++k) CHECK(ad.blocks[k].parameters == ar.blocks[k].parameters);
  CHECK(ad.gramian.rank == ar.gramian.rank);

  // Grids. A grid of the discrete model takes a set S of the values of M; the reference
  // written for S alone (its channel sets measured at every position) has S's rank and,
  // where that is full, the fewest values of t for S. The discrete model's fewest values of
  // M and its Pareto set over (t, M) follow from those references.
  const std::size_t dj = 1;  // M is the second program angle
  const auto& mv = ad.grid.per_angle.at(dj);
  CHECK(mv.discrete);
  CHECK(mv.certified);
  std::set<std::vector<int>> reachable;  // (t, |S|) of every S of full rank
  int fewest = static_cast<int>(values.size()) + 1;
  std::size_t short_rank = 0;
  std::vector<std::size_t> short_by_count(values.size() + 1, 0);
  for (unsigned mask = 1; mask < (1U << values.size()); ++mask) {
    std::vector<std::string> sub;
    for (std::size_t i = 0; i < values.size(); ++i)
      if ((mask >> i) & 1U) sub.push_back(values[i]);
    const symbolic::Model ms = symbolic::load_model_text(
        replaced(reference_text(sub), "name: reference", "name: subset"), "subset.yaml");
    const symbolic::Analysis as = symbolic::analyze(ms);
    const int n = static_cast<int>(sub.size());
    if (as.identifiability.rank < idd.rank) {
      short_by_count[sub.size()] = std::max(short_by_count[sub.size()], as.identifiability.rank);
      continue;
    }
    fewest = std::min(fewest, n);
    for (const auto& g : as.grid.minimal) reachable.insert({g.sizes[0], n});
  }
  short_rank = fewest > 1 ? short_by_count[static_cast<std::size_t>(fewest) - 1] : 0;
  CHECK(mv.minimum == fewest);
  CHECK(mv.short_rank == short_rank);
  std::set<std::vector<int>> pareto;
  for (const auto& a : reachable) {
    bool dominated = false;
    for (const auto& b : reachable) dominated = dominated || (b != a && b[0] <= a[0] && b[1] <= a[1]);
    if (!dominated) pareto.insert(a);
  }
  std::set<std::vector<int>> found;
  for (const auto& g : ad.grid.minimal) {
    found.insert(g.sizes);
    REQUIRE(g.witness.size() == 2);
    CHECK(g.witness[dj].size() == static_cast<std::size_t>(g.sizes[dj]));
    CHECK(g.positions == static_cast<std::size_t>(g.sizes[0] * g.sizes[1]));
  }
  CHECK(found == pareto);
  // With every value, the reference's own grid.
  REQUIRE(!ar.grid.minimal.empty());
  CHECK(reachable.count({ar.grid.minimal.front().sizes[0], static_cast<int>(values.size())}) == 1);

  // harmonid's own numeric confirmation of the discrete analysis.
  const numeric::NumericChecks checks = numeric::check_analysis(ad, d.constant_values(), 1);
  for (const auto& c : checks.checks) {
    INFO(c.name << ": " << harmonid::reports::check_detail(c));
    CHECK((c.passed || c.undecided));
  }
}

}  // namespace

TEST_CASE("mountings: two mountings equal the channel sets written out", "[models][mountings]") {
  SECTION("a quarter turn (sin 1, cos 0)") { compare({"0", "90"}); }
  SECTION("a half turn: the rank falls short of the full set") { compare({"0", "180"}); }
  SECTION("30 deg: cos sqrt(3)/2, exact") { compare({"0", "30"}); }
  SECTION("20 deg, no closed form, and three values not equally spaced") { compare({"0", "20", "90"}); }
}

TEST_CASE("mountings: the shipped test pair analyzes alike", "[models][mountings]") {
  const symbolic::Model d = symbolic::load_model_file(test_model("gyro-triad-table-discrete"));
  const symbolic::Model r = symbolic::load_model_file(test_model("gyro-triad-table-two-mountings"));
  const symbolic::Analysis ad = symbolic::analyze(d), ar = symbolic::analyze(r);
  CHECK(ad.identifiability.rank == ar.identifiability.rank);
  CHECK(ad.identifiability.identifiable == ar.identifiability.identifiable);
  CHECK(ad.identifiability.rank == 14);  // as three mountings (derivations/triad_mountings.py)
}

TEST_CASE("mountings: regressors at random points, symbolic against numeric", "[models][mountings]") {
  const symbolic::Model d = symbolic::load_model_file(test_model("gyro-triad-table-discrete"));
  const symbolic::Analysis a = symbolic::analyze(d);
  const auto constants = d.constant_values();
  const numeric::Evaluator ev(a.problem, constants);
  GiNaC::exmap values;
  for (const auto& c : d.constants) values[c.symbol] = GiNaC::numeric(constants.at(c.name));
  const GiNaC::ex t = d.angles[*d.find_angle("t")].symbol;
  const GiNaC::ex m = d.angles[*d.find_angle("M")].symbol;
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int trial = 0; trial < 12; ++trial) {
    const double tv = ang(gen);
    const std::size_t vi = static_cast<std::size_t>(trial % 2);
    const double mdeg = d.angles[1].values_deg[vi];
    const Eigen::MatrixXd h = ev.regressors({tv, mdeg * kPi / 180});
    GiNaC::exmap at = values;
    at[t] = GiNaC::numeric(tv);
    for (const auto& p : d.parameters) at[p.symbol] = 0;
    for (std::size_t c = 0; c < d.channels.size(); ++c) {
      const bool active = d.channels[c].mounting->value == vi;
      for (std::size_t q = 0; q < d.parameters.size(); ++q) {
        // The copy's exact regressor; it does not hold M any more.
        const GiNaC::ex e = d.channels[c].expression.diff(d.parameters[q].symbol);
        CHECK(!e.has(m));
        const double exact = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
        INFO(d.channels[c].name << ", " << d.parameters[q].name);
        if (active)
          CHECK(h(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(q)) ==
                Approx(exact).margin(1e-12 * (1 + std::fabs(exact))));
        else
          CHECK(h(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(q)) == 0);
      }
    }
  }
}

TEST_CASE("mountings: verify takes M per row and checks its values", "[models][mountings][verify]") {
  const symbolic::Model d = symbolic::load_model_file(test_model("gyro-triad-table-discrete"));
  const symbolic::Analysis a = symbolic::analyze(d);
  const auto constants = d.constant_values();
  const std::string both = "t,M\n0,0\n90,0\n180,0\n0,90\n90,90\n180,90\n";
  const numeric::Verification v = numeric::verify_program(a, numeric::parse_program_csv(both, "p.csv", d), constants);
  CHECK(v.rank == 14);
  CHECK(v.interest_identifiable);
  CHECK(v.positions == 6);
  // One mounting only: the single mounting's rank (that of its own channel set).
  const std::string one = "t,M\n0,0\n90,0\n180,0\n270,0\n";
  const numeric::Verification v1 = numeric::verify_program(a, numeric::parse_program_csv(one, "p.csv", d), constants);
  const symbolic::Model single = symbolic::load_model_text(
      replaced(reference_text({"0"}), "name: reference", "name: single"), "single.yaml");
  CHECK(v1.rank == symbolic::analyze(single).identifiability.rank);
  CHECK(v1.rank < 14);
  CHECK(!v1.interest_identifiable);

  // A value of M that is not one of its values: the row's line named.
  try {
    numeric::parse_program_csv("t,M\n0,0\n90,45\n", "p.csv", d);
    FAIL("M = 45 was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("p.csv:3"));
    CHECK_THAT(what, Catch::Contains("M = 45 deg is not one of its values (0, 90)"));
  }
  // 360 is 0 (modulo 360 deg).
  CHECK(numeric::parse_program_csv("t,M\n0,360\n", "p.csv", d).rows.size() == 1);
}

TEST_CASE("mountings: the command line verifies and designs with M", "[models][mountings][cli]") {
  testing::TempDir dir;
  const std::string model = testing::quoted(test_model("gyro-triad-table-discrete"));
  const std::string bad = dir.write("bad.csv", "t,M\n0,0\n90,30\n");
  testing::expect_bad_input(testing::run_harmonid("verify " + model + " --program " + testing::quoted(bad)),
                            "bad.csv:3", "M = 30 deg is not one of its values");

  const std::string out = dir.file("designed.csv");
  const testing::Run r = testing::run_harmonid("design " + model + " --positions 6 --criterion D --step 30 --out " +
                                               testing::quoted(out) + " --json -");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::set<double> mounts;
  for (const auto& p : j["positions"]) mounts.insert(p["M"].get<double>());
  CHECK(mounts.size() >= 2);
  for (double mv : mounts) CHECK((mv == 0 || mv == 90));
  const testing::Run v = testing::run_harmonid("verify " + model + " --program " + testing::quoted(out) + " --json -");
  REQUIRE(v.status == 0);
  CHECK(nlohmann::json::parse(v.out)["rank"] == 14);

  const testing::Run g = testing::run_harmonid("design " + model + " --grid t=3,M=2 --criterion D --step 30 --json -");
  REQUIRE(g.status == 0);
  std::set<double> gm;
  const auto gj = nlohmann::json::parse(g.out);
  for (const auto& p : gj["positions"]) gm.insert(p["M"].get<double>());
  CHECK(gm.size() == 2);
  testing::expect_bad_input(testing::run_harmonid("design " + model + " --grid t=3,M=3 --criterion D --step 30"),
                            "--grid M=3", "more values than the 2 values of M");
}

}  // namespace HARMONID_TEST_UNIT
