// New stand geometries written from physics, each with its analysis derived independently
// of harmonid (tests/models/derivations/*.py, sympy: regressors from rotation matrices,
// the coefficient matrix of the harmonics, exact ranks over the field of the constants;
// run by the CTest test models.derivations). The tests assert harmonid's symbolic results
// against those expectations, and cross-check each model file numerically: the regressors
// d(channel)/d(parameter) of the loaded model, evaluated in double at random angles, have
// the derived rank, kernel and ranks on the conditions.
//
// Expectations (rank of the continuum of program angles, constants generic):
//
// | model                         | rank  | hidden                          | conditions (rank there)                                  | invariance            | grid minima      |
// |-------------------------------|-------|---------------------------------|-----------------------------------------------------------|-----------------------|------------------|
// | gyro-tilted-stand             | 7/8   | wY : PsiX = 1 : -cos(th)/Wn      | Wn = U_L cos(th) - U_N sin(th) (6), U_N (5); both 4 or 3   | -                     | alpha1 3, alpha2 3 |
// | dtg-input-axis-beta (A free)  | 10/10 | -                               | sin(beta) (8), cos(beta) (9), U_N (8), U_L (7), cos(A) (9), sin(A) (9) | generic     | alpha1 3, alpha2 4 |
// | gyro-dividing-head (A free)   | 2/3   | b : delta = -(Om.d) : 1          | -                                                         | Om.d = 0: 105.009, 254.991 deg | t 2     |
// | accelerometer-triad-levelling | 14/14 | -                               | -                                                         | -                     | alpha1 2, alpha2 2 |
// | gyro-triad-table-mountings    | 14/14 | -                               | U_L (13), U_N (11); both 3                                 | -                     | t 2              |
// | constant-invariance (B free)  | 2/3   | b : n = 1 : -1/(K1 cos B - K2 sin B) | -                                                    | K1 cos B = K2 sin B: 26.565051, 206.565051 deg | alpha1 2 |
// | pythagoras-constant           | 1/2   | a : c = 1 : -1                  | -                                                         | -                     | t 1              |
// | earth-rate-phase (T free)     | 2/2   | -                               | U_N cos(T) - U_L sin(T) (1); zero at T = 34.25 deg at the values | generic        | t 2              |
//
// (th = theta, Om.d = U_N cos(A) cos(eps) + U_L sin(eps).) The minimal grid sizes of the
// two-angle geometries: tilted stand 3 x 3, beta channel 3 x 4, accelerometer triad 2 x 3 and
// 3 x 2 (harmonic_rank.py, minimal_grids).
#include <Eigen/SVD>
#include <algorithm>
#include <ginac/ginac.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "numeric/checks.h"
#include "numeric/evaluator.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"
#include "reports/checks.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string geometry_path(const std::string& name) {
  return std::string(HARMONID_TEST_FIXTURES) + "/../models/" + name + ".yaml";
}

/// A loaded geometry, its analysis and harmonid's own numeric checks.
struct Run {
  std::map<std::string, double> fix;  ///< fixed angles given values, degrees
  std::unique_ptr<symbolic::Model> model;
  symbolic::Analysis a;
  numeric::NumericChecks checks;
};

Run run(const std::string& name, const std::map<std::string, double>& fix = {}) {
  Run r;
  r.fix = fix;
  r.model = std::make_unique<symbolic::Model>(symbolic::load_model_file(geometry_path(name)));
  symbolic::AnalysisOptions o;
  o.fix = fix;
  r.a = symbolic::analyze(*r.model, o);
  r.checks = numeric::check_analysis(r.a, r.model->constant_values(), 1);
  return r;
}

std::size_t param(const symbolic::Model& m, const std::string& name) {
  const auto p = m.find_parameter(name);
  REQUIRE(p.has_value());
  return *p;
}

/// An expression of the test in the model's names (constants, angles, parameters).
GiNaC::ex parse(const symbolic::Model& m, const std::string& text) {
  GiNaC::symtab table;
  for (const auto& c : m.constants) table[c.name] = c.symbol;
  for (const auto& a : m.angles) table[a.name] = a.symbol;
  for (const auto& p : m.parameters) table[p.name] = p.symbol;
  GiNaC::parser reader(table, true);
  return reader(text);
}

/// Values of the constants and of the fixed angles (radians), by name.
using Point = std::map<std::string, double>;

GiNaC::exmap exmap_of(const symbolic::Model& m, const Point& pt) {
  GiNaC::exmap v;
  for (const auto& c : m.constants)
    if (pt.count(c.name)) v[c.symbol] = GiNaC::numeric(pt.at(c.name));
  for (const auto& a : m.angles)
    if (pt.count(a.name)) v[a.symbol] = GiNaC::numeric(pt.at(a.name));
  return v;
}

double value(const GiNaC::ex& e, const GiNaC::exmap& v) {
  const GiNaC::ex r = e.subs(v).evalf();
  REQUIRE(GiNaC::is_a<GiNaC::numeric>(r));
  return GiNaC::ex_to<GiNaC::numeric>(r).to_double();
}

/// The model's constants at their values and `fixed` angles (degrees) in radians.
Point at_values(const symbolic::Model& m, const std::map<std::string, double>& fixed = {},
                const Point& constants = {}) {
  Point pt = m.constant_values();
  for (const auto& [k, v] : constants) pt[k] = v;
  for (const auto& [k, d] : fixed) pt[k] = d * kPi / 180;
  return pt;
}

/// Random values for every constant and every free fixed angle (generic, away from zero);
/// the fixed angles in `fix` (degrees) at their values.
Point random_point(const symbolic::Model& m, std::mt19937_64& gen,
                   const std::map<std::string, double>& fix) {
  std::uniform_real_distribution<double> c(0.4, 1.7), ang(0.1, 2 * kPi - 0.1);
  Point pt;
  for (const auto& k : m.constants) pt[k.name] = c(gen);
  for (const auto& a : m.angles)
    if (a.fixed) pt[a.name] = fix.count(a.name) ? fix.at(a.name) * kPi / 180 : ang(gen);
  return pt;
}

/// The regressor matrix of the loaded model, from its channels (d/dx_p of the linearized
/// expression), at `positions` random values of the program angles: rows (position, channel).
Eigen::MatrixXd regressor_matrix(const symbolic::Model& m, const Point& pt, std::size_t positions,
                                 std::mt19937_64& gen) {
  const GiNaC::exmap base = exmap_of(m, pt);
  const std::size_t np = m.parameters.size(), nc = m.channels.size();
  std::vector<std::vector<GiNaC::ex>> h(nc, std::vector<GiNaC::ex>(np));
  for (std::size_t c = 0; c < nc; ++c)
    for (std::size_t p = 0; p < np; ++p)
      h[c][p] = m.channels[c].expression.diff(m.parameters[p].symbol).subs(base);
  std::uniform_real_distribution<double> ang(0, 2 * kPi);
  Eigen::MatrixXd out(positions * nc, np);
  for (std::size_t i = 0; i < positions; ++i) {
    GiNaC::exmap v;
    for (const auto& a : m.angles)
      if (!a.fixed) v[a.symbol] = GiNaC::numeric(ang(gen));
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t p = 0; p < np; ++p) out(i * nc + c, p) = value(h[c][p], v);
  }
  return out;
}

/// Singular values above 1e-9 of the largest, after scaling every column to unit norm; a
/// column below 1e-12 of the largest is rounding (a regressor that vanishes) and counts as 0.
std::size_t rank_of(Eigen::MatrixXd m) {
  double largest = 0;
  for (Eigen::Index j = 0; j < m.cols(); ++j) largest = std::max(largest, m.col(j).norm());
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    const double n = m.col(j).norm();
    if (n > 1e-12 * largest) m.col(j) /= n;
    else m.col(j).setZero();
  }
  if (m.size() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& s = svd.singularValues();
  std::size_t r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > 1e-9 * s(0)) ++r;
  return r;
}

std::size_t numeric_rank(const symbolic::Model& m, const Point& pt, unsigned seed = 7) {
  std::mt19937_64 gen(seed);
  return rank_of(regressor_matrix(m, pt, 4 * m.parameters.size() + 4, gen));
}

/// Vectors over the parameters, given by name -> expression, evaluated at pt.
using Vectors = std::vector<std::map<std::string, std::string>>;

Eigen::MatrixXd vectors_at(const symbolic::Model& m, const Vectors& vs, const Point& pt) {
  const GiNaC::exmap v = exmap_of(m, pt);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(vs.size()),
                                              static_cast<Eigen::Index>(m.parameters.size()));
  for (std::size_t i = 0; i < vs.size(); ++i)
    for (const auto& [name, e] : vs[i]) out(i, param(m, name)) = value(parse(m, e), v);
  return out;
}

Eigen::MatrixXd combinations_at(const symbolic::Model& m,
                                const std::vector<symbolic::Combination>& cs, const Point& pt) {
  const GiNaC::exmap v = exmap_of(m, pt);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(cs.size()),
                                              static_cast<Eigen::Index>(m.parameters.size()));
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (const auto& [p, e] : cs[i].terms) out(i, p) = value(e, v);
  return out;
}

std::size_t plain_rank(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& s = svd.singularValues();
  std::size_t r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > 1e-9 * std::max(1.0, s(0))) ++r;
  return r;
}

/// Two sets of vectors span the same space (each of rank its size).
bool same_span(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows()) return false;
  Eigen::MatrixXd ab(a.rows() + b.rows(), a.cols());
  ab << a, b;
  return plain_rank(a) == static_cast<std::size_t>(a.rows()) &&
         plain_rank(b) == static_cast<std::size_t>(b.rows()) &&
         plain_rank(ab) == static_cast<std::size_t>(a.rows());
}

/// The hidden directions, as the derivation gives them: harmonid's null space spans the
/// same space at `pt`, and the vectors are in the kernel of the model's regressor matrix.
void check_null_space(const Run& r, const Vectors& expected, const Point& pt) {
  const symbolic::Model& m = *r.model;
  const Eigen::MatrixXd e = vectors_at(m, expected, pt);
  std::mt19937_64 gen(11);
  const Eigen::MatrixXd h = regressor_matrix(m, pt, 2 * m.parameters.size() + 4, gen);
  for (Eigen::Index i = 0; i < e.rows(); ++i) {
    INFO("expected hidden direction " << i);
    CHECK((h * e.row(i).transpose()).norm() <= 1e-9 * h.norm() * e.row(i).norm());
  }
  const auto& ns = r.a.identifiability.null_space;
  REQUIRE(ns.size() == expected.size());
  CHECK(same_span(combinations_at(m, ns, pt), e));
}

/// The identifiable combinations of the unidentifiable parameters: the same span.
void check_combinations(const Run& r, const Vectors& expected, const Point& pt) {
  const auto& cs = r.a.identifiability.combinations;
  REQUIRE(cs.size() == expected.size());
  CHECK(same_span(combinations_at(*r.model, cs, pt), vectors_at(*r.model, expected, pt)));
}

/// A condition as the derivation gives it: a point of its zero set (random values for
/// every constant and fixed angle, then `solve` sets names to expressions of the others,
/// in order), and the rank there.
struct Condition {
  std::string what;
  std::vector<std::pair<std::string, std::string>> solve;
  std::size_t rank = 0;
};

Point point_on(const Run& r, const Condition& c, std::mt19937_64& gen) {
  const symbolic::Model& m = *r.model;
  Point pt = random_point(m, gen, r.fix);
  for (const auto& [name, e] : c.solve) pt[name] = value(parse(m, e), exmap_of(m, pt));
  return pt;
}

bool vanishes_at(const symbolic::Model& m, const GiNaC::ex& factor, const Point& pt) {
  const auto [v, mag] = numeric::value_and_magnitude(factor, exmap_of(m, pt), m.file);
  return std::abs(v) <= 1e-9 * std::max(mag, 1e-300);
}

/// harmonid's conditions are exactly the expected ones: each expected condition (at two
/// random points of its zero set) is a factor of harmonid's with the same rank, and each
/// factor of harmonid's vanishes on some expected condition. The model file's numeric rank
/// on each condition is the expected one. `joint` conditions (two factors at once) are not
/// reported by harmonid one by one; only the numeric rank of the model file is checked.
void check_conditions(const Run& r, const std::vector<Condition>& expected,
                      const std::vector<Condition>& joint = {}) {
  const symbolic::Model& m = *r.model;
  const auto& got = r.a.identifiability.degenerate_when;
  std::mt19937_64 gen(5);
  std::vector<std::vector<Point>> points;
  for (const auto& c : expected) {
    INFO("expected condition " << c.what << ", rank " << c.rank);
    points.push_back({point_on(r, c, gen), point_on(r, c, gen)});
    CHECK(numeric_rank(m, points.back()[0]) == c.rank);
    bool found = false;
    for (const auto& g : got)
      if (vanishes_at(m, g.factor, points.back()[0]) && vanishes_at(m, g.factor, points.back()[1])) {
        found = true;
        CHECK(g.rank_when_zero == c.rank);
      }
    CHECK(found);
  }
  for (const auto& g : got) {
    INFO("harmonid's condition " << g.factor << " = 0, rank " << g.rank_when_zero);
    bool matched = false;
    for (const auto& ps : points)
      matched = matched || (vanishes_at(m, g.factor, ps[0]) && vanishes_at(m, g.factor, ps[1]));
    CHECK(matched);
  }
  for (const auto& c : joint) {
    INFO("joint condition " << c.what);
    CHECK(numeric_rank(m, point_on(r, c, gen)) == c.rank);
  }
}

/// harmonid's invariance values of `angle` (degrees) are the expected ones; at each of them
/// every parameter of interest is identifiable with the model's constants (numerically).
void check_invariance(const Run& r, const std::string& angle, const std::vector<double>& degrees) {
  const symbolic::Model& m = *r.model;
  const symbolic::Invariance* inv = nullptr;
  for (const auto& v : r.a.invariance)
    if (m.angles[v.angle].name == angle) inv = &v;
  REQUIRE(inv != nullptr);
  CHECK_FALSE(inv->generic);
  // Values in closed form, and the zeros of conditions that depend on the constants (in
  // degrees at the constants' values).
  std::vector<double> got;
  for (const auto& v : inv->values) got.push_back(v.degrees);
  for (const auto& c : inv->conditions) got.insert(got.end(), c.degrees.begin(), c.degrees.end());
  std::sort(got.begin(), got.end());
  INFO("harmonid's invariance values: " << Catch::Detail::stringify(got));
  REQUIRE(got.size() == degrees.size());
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == Approx(degrees[i]).margin(1e-4));
  for (double d : degrees) {
    INFO(angle << " = " << d << " deg");
    const Point pt = at_values(m, {{angle, d}});
    std::mt19937_64 gen(3);
    const Eigen::MatrixXd h = regressor_matrix(m, pt, 4 * m.parameters.size() + 4, gen);
    const std::size_t full = rank_of(h);
    for (std::size_t p = 0; p < m.parameters.size(); ++p) {
      if (!m.parameters[p].interest) continue;
      Eigen::MatrixXd without(h.rows(), h.cols() - 1);
      for (Eigen::Index j = 0, k = 0; j < h.cols(); ++j)
        if (j != static_cast<Eigen::Index>(p)) without.col(k++) = h.col(j);
      INFO(m.parameters[p].name);
      CHECK(rank_of(without) + 1 == full);
    }
  }
}

void check_minima(const Run& r, const std::map<std::string, int>& expected) {
  const symbolic::Model& m = *r.model;
  REQUIRE(r.a.grid.per_angle.size() == expected.size());
  for (const auto& mv : r.a.grid.per_angle) {
    const std::string& name = m.angles[mv.angle].name;
    INFO(name << ": minimum " << mv.minimum << ", lower bound " << mv.lower_bound);
    REQUIRE(expected.count(name));
    CHECK(mv.minimum == expected.at(name));
    CHECK(mv.lower_bound <= mv.minimum);
  }
}

/// The Pareto set of minimal grid sizes (values per program angle, in program order) is
/// `expected` (the derivation's minimal_grids), every one proved minimal.
void check_minimal_grids(const Run& r, const std::vector<std::vector<int>>& expected) {
  std::vector<std::vector<int>> got;
  for (const auto& g : r.a.grid.minimal) {
    got.push_back(g.sizes);
    CHECK(g.proved_minimal);
  }
  std::sort(got.begin(), got.end());
  CHECK(got == expected);
}

void check_identifiable(const Run& r, const std::vector<std::string>& unidentifiable) {
  const symbolic::Model& m = *r.model;
  for (std::size_t p = 0; p < m.parameters.size(); ++p) {
    INFO(m.parameters[p].name);
    const bool hidden = std::find(unidentifiable.begin(), unidentifiable.end(),
                                  m.parameters[p].name) != unidentifiable.end();
    CHECK(r.a.identifiability.identifiable[p] == !hidden);
  }
}

void checks_pass(const Run& r) {
  for (const auto& c : r.checks.checks) {
    INFO(c.name << ": " << harmonid::reports::check_detail(c));
    CHECK(c.passed);
  }
}

}  // namespace

// 1. tests/models/derivations/tilted_stand.py
TEST_CASE("geometry: single-axis gyro on a stand with a tilted outer axis", "[models][geometry]") {
  const Run r = run("gyro-tilted-stand");
  const symbolic::Model& m = *r.model;
  const Point values = at_values(m);
  CHECK(numeric_rank(m, values) == 7);
  CHECK(r.a.identifiability.rank == 7);
  CHECK(r.a.gramian.rank == 7);
  check_identifiable(r, {"wY", "PsiX"});
  check_null_space(r, {{{"wY", "1"}, {"PsiX", "-cos(theta)/(U_L*cos(theta)-U_N*sin(theta))"}}}, values);
  check_combinations(r, {{{"wY", "1"}, {"PsiX", "(U_L*cos(theta)-U_N*sin(theta))/cos(theta)"}}}, values);
  CHECK_FALSE(r.a.interest_identifiable);
  // The polar configuration (outer axis parallel to the Earth's axis) and the pole.
  check_conditions(r,
                   {{"U_L*cos(theta) - U_N*sin(theta) (polar)", {{"U_N", "U_L*cos(theta)/sin(theta)"}}, 6},
                    {"U_N (pole)", {{"U_N", "0"}}, 5}},
                   {{"no Earth rate", {{"U_N", "0"}, {"U_L", "0"}}, 4},
                    {"the pole, outer axis vertical", {{"U_N", "0"}, {"theta", "Pi/2"}}, 3}});
  check_minima(r, {{"alpha1", 3}, {"alpha2", 3}});
  check_minimal_grids(r, {{3, 3}});  // 2 x 3, 3 x 2: 6 rows for rank 7
  CHECK(r.a.grid.joint);
  checks_pass(r);
}

TEST_CASE("geometry: the tilted stand in the polar configuration", "[models][geometry]") {
  // theta = phi = 55.75 deg counted from the horizontal: the constants' values lie on the
  // polar condition, where the numeric rank is 6.
  const Run r = run("gyro-tilted-stand");
  const symbolic::Model& m = *r.model;
  std::map<std::string, double> c = m.constant_values();
  c["theta"] = c.at("phi");
  CHECK(numeric_rank(m, at_values(m, {}, {{"theta", c.at("phi")}})) == 6);
  const std::vector<std::size_t> on = numeric::vanishing_conditions(r.a, c);
  REQUIRE(on.size() == 1);
  CHECK(r.a.identifiability.degenerate_when[on[0]].rank_when_zero == 6);
  // theta = 34.25 deg (the file's value) is off every condition.
  CHECK(numeric::vanishing_conditions(r.a, m.constant_values()).empty());
}

// 2. tests/models/derivations/beta_input_axis.py
TEST_CASE("geometry: DTG channel with its input axis at a constant angle beta", "[models][geometry]") {
  const Run r = run("dtg-input-axis-beta");
  const symbolic::Model& m = *r.model;
  CHECK(numeric_rank(m, at_values(m, {{"A", 37}})) == 10);
  CHECK(r.a.identifiability.rank == 10);
  CHECK(r.a.gramian.rank == 10);
  CHECK(r.a.identifiability.null_space.empty());
  CHECK(r.a.interest_identifiable);
  check_conditions(r,
                   {{"sin(beta) = 0: beta = 0 (the seed's channel)", {{"beta", "0"}}, 8},
                    {"sin(beta) = 0: beta = 180 deg", {{"beta", "Pi"}}, 8},
                    {"cos(beta) = 0: beta = 90 deg", {{"beta", "Pi/2"}}, 9},
                    {"cos(beta) = 0: beta = 270 deg", {{"beta", "3*Pi/2"}}, 9},
                    {"U_N = 0", {{"U_N", "0"}}, 8},
                    {"U_L = 0", {{"U_L", "0"}}, 7},
                    {"cos(A) = 0: A = 90 deg", {{"A", "Pi/2"}}, 9},
                    {"cos(A) = 0: A = 270 deg", {{"A", "3*Pi/2"}}, 9},
                    {"sin(A) = 0: A = 0", {{"A", "0"}}, 9},
                    {"sin(A) = 0: A = 180 deg", {{"A", "Pi"}}, 9}},
                   {{"U_N and U_L", {{"U_N", "0"}, {"U_L", "0"}}, 5},
                    {"U_N and beta = 0", {{"U_N", "0"}, {"beta", "0"}}, 6},
                    {"U_L and beta = 90 deg", {{"U_L", "0"}, {"beta", "Pi/2"}}, 6},
                    {"beta = 90 deg and A = 0", {{"beta", "Pi/2"}, {"A", "0"}}, 8}});
  const auto& inv = r.a.invariance;
  REQUIRE(inv.size() == 1);
  CHECK(inv[0].generic);
  check_minima(r, {{"alpha1", 3}, {"alpha2", 4}});
  check_minimal_grids(r, {{3, 4}});  // 2 x 4, 3 x 3: 8 and 9 rows for rank 10
  CHECK(r.a.grid.joint);
  checks_pass(r);
}

TEST_CASE("geometry: the beta channel at beta = 0 is the seed", "[models][geometry]") {
  // With beta = 0 the seed's hidden directions come back (rank 8): wY with er3, w0 with gP.
  const Run r = run("dtg-input-axis-beta");
  const symbolic::Model& m = *r.model;
  const Point pt = at_values(m, {{"A", 37}}, {{"beta", 0}});
  CHECK(numeric_rank(m, pt) == 8);
  std::mt19937_64 gen(2);
  const Eigen::MatrixXd h = regressor_matrix(m, pt, 30, gen);
  const Eigen::MatrixXd e = vectors_at(m, {{{"wY", "1"}, {"er3", "-1/(U_N*cos(A))"}},
                                           {{"w0", "1"}, {"gP", "1/(U_N*cos(A))"}}}, pt);
  CHECK((h * e.transpose()).norm() <= 1e-9 * h.norm() * e.norm());
}

TEST_CASE("geometry: the beta channel at A = 90 deg", "[models][geometry]") {
  // At the seed's invariance value the channel loses one direction: wX with gP and PsiZ.
  const Run r = run("dtg-input-axis-beta", {{"A", 90}});
  const symbolic::Model& m = *r.model;
  const Point pt = at_values(m, {{"A", 90}});
  CHECK(numeric_rank(m, pt) == 9);
  CHECK(r.a.identifiability.rank == 9);
  check_identifiable(r, {"wX", "gP", "PsiZ"});
  check_null_space(r, {{{"wX", "1"}, {"gP", "-U_N/(sin(beta)*(U_N^2 + U_L^2))"},
                        {"PsiZ", "-U_L/(cos(beta)*(U_N^2 + U_L^2))"}}}, pt);
  CHECK_FALSE(r.a.interest_identifiable);
  check_conditions(r, {{"U_N = 0", {{"U_N", "0"}}, 8},
                       {"U_L = 0", {{"U_L", "0"}}, 7},
                       {"sin(beta) = 0: beta = 0", {{"beta", "0"}}, 8},
                       {"sin(beta) = 0: beta = 180 deg", {{"beta", "Pi"}}, 8}});
  check_minima(r, {{"alpha1", 3}, {"alpha2", 3}});
  // each angle needs 3 values, and 3 x 3 gives 9 rows for rank 9 (the derivation's per-angle
  // minima, and counting)
  check_minimal_grids(r, {{3, 3}});
  checks_pass(r);
}

// 3. tests/models/derivations/dividing_head.py
TEST_CASE("geometry: single-axis gyro on a tilted dividing head", "[models][geometry]") {
  const Run r = run("gyro-dividing-head");
  const symbolic::Model& m = *r.model;
  const Point pt = at_values(m, {{"A", 37}});
  CHECK(numeric_rank(m, pt) == 2);
  CHECK(r.a.identifiability.rank == 2);
  check_identifiable(r, {"b", "delta"});
  const std::string od = "(U_N*cos(A)*cos(eps) + U_L*sin(eps))";
  check_null_space(r, {{{"b", "1"}, {"delta", "-1/" + od}}}, pt);
  check_combinations(r, {{{"b", "1"}, {"delta", od}}}, pt);
  check_conditions(r, {});
  // Where the Earth rate is perpendicular to the head's axis, delta's regressor vanishes
  // and b is identifiable: cos(A) = -tan(phi) tan(eps), A = 105.009 and 254.991 deg.
  const auto c = m.constant_values();
  const double a0 = std::acos(-std::tan(c.at("phi")) * std::tan(c.at("eps"))) * 180 / kPi;
  CHECK(a0 == Approx(105.009005).margin(1e-6));
  check_invariance(r, "A", {a0, 360 - a0});
  check_minima(r, {{"t", 2}});
  checks_pass(r);
}

// 4. tests/models/derivations/accel_triad.py
TEST_CASE("geometry: accelerometer triad with levelling errors of the base", "[models][geometry]") {
  const Run r = run("accelerometer-triad-levelling");
  const symbolic::Model& m = *r.model;
  CHECK(numeric_rank(m, at_values(m)) == 14);
  CHECK(r.a.identifiability.rank == 14);
  CHECK(r.a.identifiability.null_space.empty());
  CHECK(r.a.interest_identifiable);
  check_conditions(r, {});
  check_minima(r, {{"alpha1", 2}, {"alpha2", 2}});
  // 2 x 2 positions give 12 rows for 14 parameters.
  CHECK_FALSE(r.a.grid.joint);
  check_minimal_grids(r, {{2, 3}, {3, 2}});
  checks_pass(r);
}

// 5. tests/models/derivations/triad_mountings.py
TEST_CASE("geometry: gyro triad on a single-axis table in three mountings", "[models][geometry]") {
  const Run r = run("gyro-triad-table-mountings");
  const symbolic::Model& m = *r.model;
  REQUIRE(m.channels.size() == 9);
  CHECK(numeric_rank(m, at_values(m)) == 14);
  CHECK(r.a.identifiability.rank == 14);
  CHECK(r.a.identifiability.null_space.empty());
  CHECK(r.a.interest_identifiable);
  check_conditions(r, {{"U_L = 0 (equator)", {{"U_L", "0"}}, 13}, {"U_N = 0 (pole)", {{"U_N", "0"}}, 11}},
                   {{"no Earth rate", {{"U_N", "0"}, {"U_L", "0"}}, 3}});
  check_minima(r, {{"t", 2}});
  checks_pass(r);
}

// 6. tests/models/derivations/small_cases.py
TEST_CASE("geometry: an invariance value that depends on the constants", "[models][geometry]") {
  const Run r = run("constant-invariance");
  const symbolic::Model& m = *r.model;
  const Point pt = at_values(m, {{"B", 37}});
  CHECK(numeric_rank(m, pt) == 2);
  CHECK(r.a.identifiability.rank == 2);
  check_identifiable(r, {"b", "n"});
  check_null_space(r, {{{"b", "1"}, {"n", "-1/(K1*cos(B) - K2*sin(B))"}}}, pt);
  check_conditions(r, {});
  // tan(B) = K1/K2 = 1/2.
  const double b0 = std::atan(0.5) * 180 / kPi;
  check_invariance(r, "B", {b0, b0 + 180});
  check_minima(r, {{"alpha1", 2}});
  checks_pass(r);
}

// 7. tests/models/derivations/small_cases.py
TEST_CASE("geometry: cos^2 + sin^2 = 1 of a constant angle", "[models][geometry]") {
  const Run r = run("pythagoras-constant");
  const symbolic::Model& m = *r.model;
  CHECK(numeric_rank(m, at_values(m)) == 1);
  CHECK(r.a.identifiability.rank == 1);
  check_null_space(r, {{{"a", "1"}, {"c", "-1"}}}, at_values(m));
  check_combinations(r, {{{"a", "1"}, {"c", "1"}}}, at_values(m));
  check_conditions(r, {});
  check_minima(r, {{"t", 1}});
  checks_pass(r);
}

TEST_CASE("geometry: a regressor that vanishes at the constants' values", "[models][geometry]") {
  {
    const Run r = run("earth-rate-phase");
    const symbolic::Model& m = *r.model;
    CHECK(numeric_rank(m, at_values(m, {{"T", 37}})) == 2);
    CHECK(r.a.identifiability.rank == 2);
    check_conditions(r, {{"U_N*cos(T) - U_L*sin(T)", {{"U_N", "U_L*sin(T)/cos(T)"}}, 1}});
    check_minima(r, {{"t", 2}});
    checks_pass(r);
  }
  // At T = 34.25 deg the factor is cos(phi + T) = 0 at the constants' values: c is not
  // identifiable there. Over independent constants the rank stays 2, with the condition
  // U_N cos(34.25 deg) - U_L sin(34.25 deg), which the constants' values satisfy.
  const Run r = run("earth-rate-phase", {{"T", 34.25}});
  const symbolic::Model& m = *r.model;
  CHECK(numeric_rank(m, at_values(m, {{"T", 34.25}})) == 1);
  CHECK(r.a.identifiability.rank == 2);
  const std::vector<std::size_t> on = numeric::vanishing_conditions(r.a, m.constant_values());
  REQUIRE(on.size() == 1);
  CHECK(r.a.identifiability.degenerate_when[on[0]].rank_when_zero == 1);
  // harmonid's numeric checks say so, with the rank at the values.
  bool flagged = false;
  for (const auto& c : r.checks.checks)
    if (c.name == "constants on a condition") {
      flagged = true;
      INFO(harmonid::reports::check_detail(c));
      CHECK_THAT(harmonid::reports::check_detail(c), Catch::Contains("rank 1 there"));
    }
  CHECK(flagged);
}

}  // namespace HARMONID_TEST_UNIT
