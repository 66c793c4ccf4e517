#include "numeric/least_squares.h"
#include "numeric/verify.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "fixtures/models.h"
#include "symbolic/errors.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::seed_model;

namespace {

const std::string kPrograms = std::string(HARMONID_TEST_MODELS) + "/programs/";

using harmonid::testing::seed_at_90;

numeric::Verification verify_shipped(const std::string& name) {
  const numeric::Program p = numeric::read_program_csv(kPrograms + name, seed_model());
  return numeric::verify_program(seed_at_90(), p, seed_model().constant_values());
}

numeric::Verification verify_text(const symbolic::Analysis& a, const std::string& csv) {
  const numeric::Program p = numeric::parse_program_csv(csv, "test.csv", *a.model);
  return numeric::verify_program(a, p, a.model->constant_values());
}

std::size_t param(const symbolic::Model& m, const std::string& name) {
  return *m.find_parameter(name);
}

std::set<std::string> support(const symbolic::Model& m, const numeric::Direction& d) {
  std::set<std::string> s;
  for (const auto& [p, c] : d.terms) s.insert(m.parameters[p].name);
  return s;
}

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

std::string grid_csv(const std::string& a1, const std::vector<double>& v1, const std::string& a2,
                     const std::vector<double>& v2, int repeat = 1) {
  std::string s = a1 + "," + a2 + (repeat > 1 ? ",repeat" : "") + "\n";
  for (double y : v2)
    for (double x : v1)
      s += num(x) + "," + num(y) + (repeat > 1 ? "," + std::to_string(repeat) : "") + "\n";
  return s;
}

// The exact rank of the program matrix: the coefficient matrix C (exact, in the constants)
// times the exact values of the basis functions at each position.
std::size_t exact_program_rank(const symbolic::Analysis& a,
                               const std::vector<std::vector<double>>& positions_deg) {
  const symbolic::Problem& p = a.problem;
  const symbolic::CoefficientMatrix& c = a.matrix;
  const std::size_t np = p.parameter_count();
  symbolic::ExMatrix rows;
  for (const auto& pos : positions_deg) {
    std::vector<symbolic::AngleValue> vals;
    for (std::size_t jj = 0; jj < p.program.size(); ++jj) {
      vals.push_back(symbolic::angle_value_degrees(
          pos[jj], std::max(1, symbolic::max_harmonic(p.reg, p.program[jj]))));
      REQUIRE_FALSE(vals.back().approximated);
    }
    for (std::size_t ch = 0; ch < p.reg.channels.size(); ++ch) {
      std::vector<GiNaC::ex> row(np, 0);
      for (std::size_t r = 0; r < c.row_key.size(); ++r) {
        if (c.row_channel[r] != ch) continue;
        GiNaC::ex basis = 1;
        for (std::size_t jj = 0; jj < c.row_key[r].size(); ++jj) {
          const int h = c.row_key[r][jj];
          if (h > 0) basis *= vals[jj].cos_k[static_cast<std::size_t>(h)];
          if (h < 0) basis *= vals[jj].sin_k[static_cast<std::size_t>(-h)];
        }
        for (std::size_t q = 0; q < np; ++q) row[q] += c.field[r][q] / c.row_scale[r] * basis;
      }
      rows.push_back(row);
    }
  }
  return symbolic::exact_rank(rows, np);
}

std::vector<std::vector<double>> rows_deg(const numeric::Program& p) {
  std::vector<std::vector<double>> out;
  for (const auto& r : p.rows) out.push_back(r.angles_deg);
  return out;
}

const char* kFourier =
    "name: fourier\n"
    "angles:\n  t: {}\n"
    "parameters:\n  p: [p0, p1, p2]\n"
    "measurements:\n  y: p0 + p1*cos(t) + p2*sin(t)\n"
    "noise:\n  y: 0.5\n";

}  // namespace

TEST_CASE("verify: the seed's working programs at A = 90", "[numeric][verify][seed]") {
  const symbolic::Model& m = seed_model();
  for (const std::string name : {"dtg-3x6.csv", "dtg-3x5.csv", "dtg-3x4-from45.csv"}) {
    INFO(name);
    const auto v = verify_shipped(name);
    CHECK(v.rank == 8);
    CHECK(v.continuum_rank == 8);
    CHECK(v.aliasing.continuum_rank == 8);
    CHECK(v.interest_identifiable);
    CHECK(v.grid);
    CHECK(v.aliasing.hidden.empty());
    CHECK_FALSE(v.svd.near_singular);
    CHECK(v.svd.condition_number < 100);
    CHECK(v.fixed_deg == std::map<std::string, double>{{"A", 90}});
    for (std::size_t q = 0; q < m.parameters.size(); ++q) {
      const bool hidden = m.parameters[q].name == "er3" || m.parameters[q].name == "gP";
      CHECK(v.parameters[q].identifiable == !hidden);
      CHECK(v.parameters[q].continuum_identifiable == !hidden);
      CHECK(v.parameters[q].std.has_value() == !hidden);
      if (!hidden) CHECK(*v.parameters[q].std > 0);
    }
  }
  CHECK(verify_shipped("dtg-3x6.csv").positions == 18);
  CHECK(verify_shipped("dtg-3x4-from45.csv").positions == 12);
}

TEST_CASE("verify: 3 equal steps of alpha2 merge wZ and wYZ", "[numeric][verify][seed]") {
  const symbolic::Model& m = seed_model();
  const auto v = verify_shipped("dtg-3x3.csv");
  CHECK(v.positions == 9);
  CHECK(v.rank == 7);
  CHECK_FALSE(v.interest_identifiable);
  CHECK_FALSE(v.parameters[param(m, "wZ")].identifiable);
  CHECK_FALSE(v.parameters[param(m, "wYZ")].identifiable);
  CHECK_FALSE(v.parameters[param(m, "wZ")].std);
  CHECK(v.parameters[param(m, "w0")].identifiable);
  REQUIRE(v.aliasing.hidden.size() == 1);
  CHECK(support(m, v.aliasing.hidden[0]) == std::set<std::string>{"wZ", "wYZ"});
  // wZ*sin(alpha2) - wYZ*sin(2*alpha2)/2 = (wZ + wYZ/2)*sin(alpha2) on the grid: wZ - 2 wYZ hides.
  REQUIRE(v.aliasing.hidden[0].terms.size() == 2);
  CHECK(v.aliasing.hidden[0].terms[1].second == Approx(-2));
  const auto& alpha2 = v.aliasing.angles[1];
  CHECK(m.angles[alpha2.angle].name == "alpha2");
  CHECK(alpha2.values_deg == std::vector<double>{0, 120, 240});
  CHECK(alpha2.full_circle);
  REQUIRE(alpha2.relations.size() == 1);
  CHECK(alpha2.relations[0].harmonic == -2);
  REQUIRE(alpha2.relations[0].equals.size() == 1);
  CHECK(alpha2.relations[0].equals[0].first == -1);
  CHECK(alpha2.relations[0].equals[0].second == Approx(-1));
  CHECK(alpha2.relations[0].rank == 7);
  REQUIRE(alpha2.relations[0].hidden.size() == 1);
  CHECK(support(m, alpha2.relations[0].hidden[0]) == std::set<std::string>{"wZ", "wYZ"});
  CHECK(v.aliasing.angles[0].relations.empty());  // 3 values of alpha1 separate 1, sin, cos
  CHECK(v.aliasing.hidden_jointly.empty());
}

TEST_CASE("verify: 4 equal steps of alpha2 from 0 lose wYZ", "[numeric][verify][seed]") {
  const symbolic::Model& m = seed_model();
  const auto v = verify_shipped("dtg-3x4-from0.csv");
  CHECK(v.rank == 7);
  CHECK_FALSE(v.interest_identifiable);
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    const std::string& n = m.parameters[q].name;
    CHECK(v.parameters[q].identifiable == (n != "wYZ" && n != "er3" && n != "gP"));
  }
  REQUIRE(v.aliasing.hidden.size() == 1);
  CHECK(support(m, v.aliasing.hidden[0]) == std::set<std::string>{"wYZ"});
  const auto& rels = v.aliasing.angles[1].relations;
  REQUIRE(rels.size() == 1);
  CHECK(rels[0].harmonic == -2);
  CHECK(rels[0].equals.empty());  // sin(2*alpha2) vanishes on 0, 90, 180, 270
}

TEST_CASE("verify: too few values of alpha1", "[numeric][verify][seed]") {
  const symbolic::Model& m = seed_model();
  const auto v = verify_text(seed_at_90(),
                             grid_csv("alpha1", {0, 180}, "alpha2", {0, 60, 120, 180, 240, 300}));
  CHECK(v.rank < 8);
  const auto& alpha1 = v.aliasing.angles[0];
  CHECK(alpha1.values_deg.size() == 2);
  CHECK(alpha1.lower_bound == 3);
  // On {0, 180}: sin(alpha1) vanishes.
  bool sin_vanishes = false;
  for (const auto& r : alpha1.relations)
    sin_vanishes = sin_vanishes || (r.harmonic == -1 && r.equals.empty());
  CHECK(sin_vanishes);
  CHECK(v.aliasing.hidden.size() == 8 - v.rank);
  CHECK_FALSE(v.parameters[param(m, "wX")].identifiable);
}

TEST_CASE("verify: positions that combine the values too sparsely", "[numeric][verify][seed]") {
  // 3 values of alpha1 and 6 of alpha2, but only 6 of the 18 combinations: rank <= 6.
  const auto v =
      verify_text(seed_at_90(), "alpha1,alpha2\n0,0\n120,60\n240,120\n0,180\n120,240\n240,300\n");
  CHECK_FALSE(v.grid);
  CHECK(v.rank <= 6);
  for (const auto& aa : v.aliasing.angles) CHECK(aa.rank == 8);
  CHECK(v.aliasing.hidden.size() == 8 - v.rank);
  CHECK(v.aliasing.hidden_jointly.size() == 8 - v.rank);
}

TEST_CASE("verify: std in closed form for an orthogonal design", "[numeric][verify]") {
  const symbolic::Model m = symbolic::load_model_text(kFourier, "fourier.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const double s = 0.5;
  for (int n : {3, 4, 5, 6, 8, 9, 10, 12}) {
    for (int repeat : {1, 4}) {
      INFO("N = " << n << ", repeat " << repeat);
      std::string csv = repeat > 1 ? "t,repeat\n" : "t\n";
      for (int i = 0; i < n; ++i)
        csv +=
            std::to_string(360.0 * i / n) + (repeat > 1 ? "," + std::to_string(repeat) : "") + "\n";
      const auto v = verify_text(a, csv);
      CHECK(v.rank == 3);
      CHECK(v.positions == static_cast<std::size_t>(n));
      CHECK(v.measurements == static_cast<std::size_t>(n * repeat));
      const double nn = n * repeat;
      CHECK(*v.parameters[0].std == Approx(s / std::sqrt(nn)).epsilon(1e-12));
      CHECK(*v.parameters[1].std == Approx(s * std::sqrt(2 / nn)).epsilon(1e-12));
      CHECK(*v.parameters[2].std == Approx(s * std::sqrt(2 / nn)).epsilon(1e-12));
      // Orthogonal columns of equal norm (after scaling): the condition number is 1.
      CHECK(v.svd.condition_number == Approx(1).epsilon(1e-12));
    }
  }
  // Without a noise in the model, the noise is 1.
  std::string text = kFourier;
  text = text.substr(0, text.find("noise:"));
  const symbolic::Model m1 = symbolic::load_model_text(text, "fourier1.yaml");
  const symbolic::Analysis a1 = symbolic::analyze(m1);
  const auto v1 = verify_text(a1, "t\n0\n90\n180\n270\n");
  CHECK(*v1.parameters[0].std == Approx(0.5));
  CHECK(*v1.parameters[1].std == Approx(std::sqrt(0.5)));
  CHECK_FALSE(v1.noise_given[0]);
  // One position and 360 deg are the same; their repeats add up.
  const auto v2 = verify_text(a, "t,repeat\n0,1\n360,1\n90,2\n180,2\n270,2\n");
  CHECK(v2.positions == 4);
  CHECK(*v2.parameters[0].std == Approx(s / std::sqrt(8.0)));
}

TEST_CASE("verify: std is the pseudo-inverse of the information matrix", "[numeric][verify]") {
  // p0 and q0 share a regressor; the others are identifiable but correlated.
  const symbolic::Model m = symbolic::load_model_text(
      "name: merged\nangles:\n  t: {}\n  u: {}\nconstants:\n  k: {value: 1e4}\n"
      "parameters:\n  p: [p0, q0, p1, p2, p3]\n"
      "measurements:\n  y: p0 + q0 + p1*cos(t) + p2*sin(t)*cos(u) + k*p3*(cos(t) + 2*sin(2*u))\n"
      "  z: 2*p0 + 2*q0 + p2*sin(u) - p1\n"
      "noise:\n  y: 0.1\n  z: 3\n",
      "merged.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const std::string csv = "t,u,repeat\n0,10,1\n30,100,2\n100,200,1\n200,250,3\n250,20,1\n";
  const auto v = verify_text(a, csv);
  CHECK(v.rank == 4);
  CHECK_FALSE(v.parameters[0].identifiable);
  CHECK_FALSE(v.parameters[1].identifiable);
  // J = M^T W M directly, and its Moore-Penrose inverse.
  const numeric::Program p = numeric::parse_program_csv(csv, "test.csv", m);
  const numeric::Evaluator ev(a.problem, m.constant_values());
  std::vector<double> w;
  const auto pos = p.distinct_positions(&w);
  const Eigen::MatrixXd mm = ev.matrix(pos);
  Eigen::MatrixXd wm = mm;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    wm.row(static_cast<Eigen::Index>(2 * i)) *= std::sqrt(w[i]) / 0.1;
    wm.row(static_cast<Eigen::Index>(2 * i + 1)) *= std::sqrt(w[i]) / 3;
  }
  const Eigen::MatrixXd j = wm.transpose() * wm;
  const Eigen::MatrixXd jp = j.completeOrthogonalDecomposition().pseudoInverse();
  for (std::size_t q = 2; q < 5; ++q) {
    INFO(m.parameters[q].name);
    REQUIRE(v.parameters[q].identifiable);
    CHECK(*v.parameters[q].std ==
          Approx(std::sqrt(jp(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(q))))
              .epsilon(1e-6));
  }
  // p3's regressor is 1e4 times larger than the others: its std is 1e4 times smaller than
  // with k = 1, and nothing else changes.
  const symbolic::Model m1 = symbolic::load_model_text(
      std::string("name: merged\nangles:\n  t: {}\n  u: {}\nconstants:\n  k: {value: 1}\n") +
          "parameters:\n  p: [p0, q0, p1, p2, p3]\n"
          "measurements:\n  y: p0 + q0 + p1*cos(t) + p2*sin(t)*cos(u) + k*p3*(cos(t) + "
          "2*sin(2*u))\n"
          "  z: 2*p0 + 2*q0 + p2*sin(u) - p1\n"
          "noise:\n  y: 0.1\n  z: 3\n",
      "merged1.yaml");
  const symbolic::Analysis a1 = symbolic::analyze(m1);
  const auto v1 = verify_text(a1, csv);
  CHECK(v1.rank == 4);
  CHECK(*v1.parameters[4].std == Approx(*v.parameters[4].std * 1e4).epsilon(1e-9));
  CHECK(*v1.parameters[2].std == Approx(*v.parameters[2].std).epsilon(1e-9));
  CHECK(v1.svd.condition_number == Approx(v.svd.condition_number).epsilon(1e-9));
  // p0 and q0 are hidden over the continuum already: nothing is lost to the program.
  CHECK(v.aliasing.hidden.empty());
  CHECK(v.continuum_rank == 4);
}

TEST_CASE("verify: the seed in other units", "[numeric][verify][seed]") {
  const numeric::Program p = numeric::read_program_csv(kPrograms + "dtg-3x6.csv", seed_model());
  auto values = seed_model().constant_values();
  const auto deg_h = numeric::verify_program(seed_at_90(), p, values);
  const double k = 7.292115e-5 / 15.041067;  // the Earth rate in rad/s
  values["U_N"] *= k;
  values["U_L"] *= k;
  values["Omega"] *= k;
  const auto rad_s = numeric::verify_program(seed_at_90(), p, values);
  CHECK(rad_s.rank == deg_h.rank);
  CHECK(rad_s.svd.condition_number == Approx(deg_h.svd.condition_number).epsilon(1e-9));
  const symbolic::Model& m = seed_model();
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    INFO(m.parameters[q].name);
    REQUIRE(rad_s.parameters[q].std.has_value() == deg_h.parameters[q].std.has_value());
    if (!deg_h.parameters[q].std) continue;
    // The drift is in the output's units; the stand errors multiply the Earth rate.
    const double f = m.parameters[q].group == "w" ? 1 : 1 / k;
    CHECK(*rad_s.parameters[q].std == Approx(*deg_h.parameters[q].std * f).epsilon(1e-9));
  }
}

TEST_CASE("verify: the exact rank of the program agrees", "[numeric][verify][seed]") {
  // (72 deg, of the 3x5 program, has no exact value in GiNaC.)
  for (const std::string name :
       {"dtg-3x6.csv", "dtg-3x4-from45.csv", "dtg-3x3.csv", "dtg-3x4-from0.csv"}) {
    INFO(name);
    const numeric::Program p = numeric::read_program_csv(kPrograms + name, seed_model());
    const auto v = numeric::verify_program(seed_at_90(), p, seed_model().constant_values());
    CHECK(exact_program_rank(seed_at_90(), rows_deg(p)) == v.rank);
  }
}

TEST_CASE("verify: random models and programs, numeric vs exact", "[numeric][verify][random]") {
  std::mt19937 gen(20240607);
  std::uniform_int_distribution<int> count(1, 5), step_index(0, 3), pick(0, 23), npos(2, 12);
  const double steps[] = {30, 45, 60, 90};
  int with_loss = 0, with_relation = 0, with_together = 0, with_joint = 0;
  for (int trial = 0; trial < 60; ++trial) {
    INFO("trial " << trial);
    testing::RandomModelOptions ro;
    ro.parameters = 5;
    const std::string text = testing::random_model_text(gen, ro);
    INFO(text);
    const symbolic::Model m = symbolic::load_model_text(text, "random.yaml");
    symbolic::AnalysisOptions ao;
    ao.conditions = false;
    const symbolic::Analysis a = symbolic::analyze(m, ao);
    // Equally spaced grids (prone to aliasing) or scattered positions at multiples of 15 deg.
    std::string csv = "t1,t2\n";
    if (trial % 2 == 0) {
      const double s1 = steps[step_index(gen)], s2 = steps[step_index(gen)];
      const int n1 = count(gen), n2 = count(gen);
      for (int i = 0; i < n1; ++i)
        for (int k = 0; k < n2; ++k)
          csv += std::to_string(s1 * i) + "," + std::to_string(s2 * k) + "\n";
    } else {
      const int n = npos(gen);
      for (int i = 0; i < n; ++i)
        csv += std::to_string(15 * pick(gen)) + "," + std::to_string(15 * pick(gen)) + "\n";
    }
    INFO(csv);
    const numeric::Program p = numeric::parse_program_csv(csv, "random.csv", m);
    const auto v = numeric::verify_program(a, p, m.constant_values());
    CHECK(exact_program_rank(a, rows_deg(p)) == v.rank);
    REQUIRE(v.aliasing.continuum_rank == a.identifiability.rank);
    // The hidden directions: as many as the rank lost, and each invisible on the program.
    CHECK(v.aliasing.hidden.size() == a.identifiability.rank - v.rank);
    if (v.rank < a.identifiability.rank) ++with_loss;
    if (!v.aliasing.hidden_jointly.empty()) ++with_joint;
    for (const auto& aa : v.aliasing.angles) {
      if (!aa.hidden_together.empty()) ++with_together;
      for (const auto& r : aa.relations)
        if (!r.hidden.empty()) ++with_relation;
    }
    const numeric::Evaluator ev(a.problem, m.constant_values());
    const Eigen::MatrixXd mm = ev.matrix(p.distinct_positions());
    for (const auto& d : v.aliasing.hidden) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(mm.cols());
      for (const auto& [q, c] : d.terms) x(static_cast<Eigen::Index>(q)) = c;
      Eigen::VectorXd col_norms(mm.cols());
      for (Eigen::Index q = 0; q < mm.cols(); ++q) col_norms(q) = mm.col(q).norm();
      CHECK((mm * x).norm() <= 1e-9 * col_norms.dot(x.cwiseAbs()));
    }
    // The explanations (each relation, each angle's relations together, the positions'
    // combination) are all invisible on the program, and together account for all it loses,
    // modulo the continuum's null space (from a dense program, columns scaled alike).
    std::vector<numeric::Direction> explained = v.aliasing.hidden_jointly;
    for (const auto& aa : v.aliasing.angles) {
      for (const auto& r : aa.relations)
        explained.insert(explained.end(), r.hidden.begin(), r.hidden.end());
      explained.insert(explained.end(), aa.hidden_together.begin(), aa.hidden_together.end());
    }
    std::mt19937 g2(static_cast<unsigned>(trial));
    std::uniform_real_distribution<double> ang(-M_PI, M_PI);
    std::vector<numeric::Position> dense(60);
    for (auto& d : dense) d = {ang(g2), ang(g2)};
    Eigen::MatrixXd md = ev.matrix(dense);
    Eigen::VectorXd s = Eigen::VectorXd::Ones(md.cols());
    for (Eigen::Index q = 0; q < md.cols(); ++q)
      if (md.col(q).norm() > 0) s(q) = md.col(q).norm();
    md = md * s.cwiseInverse().asDiagonal();
    const Eigen::Index np = md.cols();
    Eigen::MatrixXd ex = Eigen::MatrixXd::Zero(np, static_cast<Eigen::Index>(explained.size()));
    for (std::size_t k = 0; k < explained.size(); ++k) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(np);
      for (const auto& [q, c] : explained[k].terms) x(static_cast<Eigen::Index>(q)) = c;
      Eigen::VectorXd col_norms(np);
      for (Eigen::Index q = 0; q < np; ++q) col_norms(q) = mm.col(q).norm();
      CHECK((mm * x).norm() <= 1e-9 * col_norms.dot(x.cwiseAbs()) + 1e-300);
      ex.col(static_cast<Eigen::Index>(k)) = s.cwiseProduct(x);
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(md);
    const Eigen::Index base = np - lu.rank();
    Eigen::MatrixXd all(np, base + ex.cols());
    if (base > 0) all.leftCols(base) = lu.kernel();
    all.rightCols(ex.cols()) = ex;
    const Eigen::Index span = all.cols() ? Eigen::FullPivLU<Eigen::MatrixXd>(all).rank() : 0;
    CHECK(static_cast<std::size_t>(span - base) == a.identifiability.rank - v.rank);
    // Every relation holds on the angle's values.
    for (const auto& aa : v.aliasing.angles)
      for (const auto& r : aa.relations)
        for (double t : aa.values_deg) {
          double rhs = 0;
          for (const auto& [h, c] : r.equals) rhs += c * numeric::basis_value_degrees(h, t);
          CHECK(numeric::basis_value_degrees(r.harmonic, t) == Approx(rhs).margin(1e-9));
        }
    // The identifiable parameters have a standard deviation, the others none.
    for (const auto& pv : v.parameters) CHECK(pv.identifiable == pv.std.has_value());
  }
  // The trials do exercise lost rank, explained each way.
  CHECK(with_loss > 10);
  CHECK(with_relation > 2);
  CHECK(with_together > 2);
  CHECK(with_joint > 5);
}

TEST_CASE("verify: dense programs reach the symbolic rank", "[numeric][verify][random]") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ang(0, 360);
  for (int trial = 0; trial < 20; ++trial) {
    testing::RandomModelOptions ro;
    ro.channels = 1 + trial % 2;
    const symbolic::Model m =
        symbolic::load_model_text(testing::random_model_text(gen, ro), "r.yaml");
    symbolic::AnalysisOptions ao;
    ao.conditions = false;
    const symbolic::Analysis a = symbolic::analyze(m, ao);
    std::string csv = "t1,t2\n";
    for (int i = 0; i < 60; ++i)
      csv += std::to_string(ang(gen)) + "," + std::to_string(ang(gen)) + "\n";
    const auto v = verify_text(a, csv);
    CHECK(v.rank == a.identifiability.rank);
    for (std::size_t q = 0; q < m.parameters.size(); ++q)
      CHECK(v.parameters[q].identifiable == a.identifiability.identifiable[q]);
    CHECK(v.aliasing.hidden.empty());
  }
}

TEST_CASE("verify: nearly aliased values are near-singular", "[numeric][verify][seed]") {
  const symbolic::Model& m = seed_model();
  const auto v =
      verify_text(seed_at_90(), grid_csv("alpha1", {0, 120, 240}, "alpha2", {0, 120.0000001, 240}));
  CHECK(v.rank == 8);
  CHECK(v.svd.near_singular);
  // Identifiable in exact arithmetic, but along a direction with sigma < 1e-8 sigma_max:
  // never plainly identifiable, so the parameters of interest are not.
  CHECK_FALSE(v.interest_identifiable);
  for (const char* name : {"wZ", "wYZ"}) {
    INFO(name);
    const auto& pv = v.parameters[param(m, name)];
    CHECK(pv.near_singular);
    CHECK_FALSE(pv.identifiable);
    REQUIRE(pv.std);
    CHECK(*pv.std > 1e5);
  }
  CHECK(v.parameters[param(m, "w0")].identifiable);
  CHECK_FALSE(v.parameters[param(m, "w0")].near_singular);
  CHECK(v.warnings.size() >= 2);
  CHECK(v.aliasing.hidden.empty());
}

namespace {

const std::string kFixtureModels = std::string(HARMONID_TEST_FIXTURES) + "/models/";

}  // namespace

TEST_CASE("verify: a regressor that vanishes at the fixed angle's value is not identifiable",
          "[numeric][verify][vanishing]") {
  // y = a cos(t) + c (U_N cos T - U_L sin T) sin(t) with U_N = cos(phi), U_L = sin(phi):
  // c's regressor is cos(phi + T) sin(t), zero at T = 90 deg - phi = 34.25 deg, where its
  // evaluated column holds nothing but rounding (and the error of T's value where the
  // symbolic layer approximates it).
  const symbolic::Model m = symbolic::load_model_file(kFixtureModels + "vanishing-regressor.yaml");
  const numeric::Program p = numeric::read_program_csv(kFixtureModels + "vanishing-regressor.csv", m);
  symbolic::AnalysisOptions o;
  o.fix = numeric::fixed_angle_values(m, p, {});
  REQUIRE(o.fix.at("T") == 34.25);
  const symbolic::Analysis a = symbolic::analyze(m, o);
  CHECK(a.identifiability.rank == 2);  // U_N and U_L are independent symbols
  const auto v = numeric::verify_program(a, p, m.constant_values());
  const auto& pa = v.parameters[param(m, "a")];
  const auto& pc = v.parameters[param(m, "c")];
  CHECK(pa.identifiable);
  CHECK_FALSE(pa.near_singular);
  REQUIRE(pa.std);
  CHECK(*pa.std == Approx(0.5).epsilon(1e-12));  // 1/sqrt(sum cos^2 t) over 8 values
  CHECK(pc.continuum_identifiable);
  CHECK_FALSE(pc.identifiable);
  CHECK_FALSE(v.interest_identifiable);
  // Either its column is zero (within the entries' rounding) or, where the fixed angle's
  // value carries an error above rounding, near-singular with a warning; never a std of
  // 1e13 read as identifiable.
  if (pc.near_singular) {
    CHECK(v.rank == 2);
    REQUIRE(v.warnings.size() == 1);
    CHECK_THAT(v.warnings[0], Catch::Contains("c is near-singular"));
  } else {
    CHECK(v.rank == 1);
    CHECK_FALSE(pc.std);
    CHECK(v.warnings.empty());
  }
  // Away from that value c is plainly identifiable: the rule flags only what rounding holds.
  const numeric::Program off = numeric::parse_program_csv(
      "t,T\n0,40\n45,40\n90,40\n135,40\n180,40\n225,40\n270,40\n315,40\n", "off.csv", m);
  symbolic::AnalysisOptions o40;
  o40.fix["T"] = 40;
  const symbolic::Analysis a40 = symbolic::analyze(m, o40);
  const auto w = numeric::verify_program(a40, off, m.constant_values());
  CHECK(w.rank == 2);
  CHECK(w.interest_identifiable);
  CHECK(w.warnings.empty());
  const auto& wc = w.parameters[param(m, "c")];
  CHECK(wc.identifiable);
  REQUIRE(wc.std);
  // cos(phi + 40 deg) = cos(95.75 deg): std = 1 / (|cos(95.75 deg)| * 2).
  CHECK(*wc.std == Approx(1 / (2 * std::fabs(std::cos(95.75 * M_PI / 180)))).epsilon(1e-9));
}

TEST_CASE("verify: random models with a regressor vanishing at the fixed angle's value",
          "[numeric][verify][vanishing][random]") {
  // Each model: parameters with distinct harmonics of t1, t2 (identifiable on the grid), and
  // one parameter v whose regressor carries the factor cos(T - T0) written through constants
  // (C0 cos T + S0 sin T, C0 = cos(T0 deg), S0 = sin(T0 deg), or the Earth-rate form
  // U_N cos T - U_L sin T = cos(T + phi)), with T fixed where that factor is exactly zero.
  // Its column is either its own harmonic or another parameter's (then within rounding of
  // the span of the others). v must never read as identifiable; the others must.
  std::mt19937 gen(20261218);
  std::uniform_int_distribution<int> hundredths(1, 35999), coin(0, 1), special(0, 4), nparams(2, 5);
  const std::vector<std::string> basis = {"cos(t1)", "sin(t1)", "cos(2*t1)", "sin(t2)",
                                          "cos(t1)*sin(t2)", "sin(2*t1)*cos(t2)", "cos(t2)"};
  int zero = 0, near = 0;
  for (int trial = 0; trial < 40; ++trial) {
    INFO("trial " << trial);
    // T0 in hundredths of a degree; now and then a multiple of 15 deg (exact values).
    double t0 = hundredths(gen) / 100.0;
    if (special(gen) == 0) t0 = 15.0 * std::round(t0 / 15.0);
    const bool earth = coin(gen) == 1;
    // The factor vanishes at T = T0 + 90 (C0 cos T + S0 sin T = cos(T - T0)); in the
    // Earth-rate form with phi = T0 - 180, at T = 90 - phi = 270 - T0.
    const double t_fixed = std::fmod(earth ? 270.0 - t0 + 720.0 : t0 + 90.0, 360.0);
    const int n = nparams(gen);
    std::vector<std::string> bs = basis;
    std::shuffle(bs.begin(), bs.end(), gen);
    const int own = coin(gen);  // v on a harmonic of its own, or on p0's
    const std::string vb = own ? bs[static_cast<std::size_t>(n)] : bs[0];
    std::ostringstream y;
    y << std::setprecision(17);
    y << "name: vanishing\nangles:\n  t1: {}\n  t2: {}\n  T: {fixed: true}\nconstants:\n"
      << "  T0: {value: " << t0 << "*deg}\n  C0: {value: cos(T0)}\n  S0: {value: sin(T0)}\n"
      << "  phi: {value: T0 - pi}\n  U_N: {value: cos(phi)}\n  U_L: {value: sin(phi)}\n"
      << "  k: {value: 1.7}\n"
      << "parameters:\n  p: [";
    for (int i = 0; i < n; ++i) y << "p" << i << ", ";
    y << "v]\ninterest: [p]\nmeasurements:\n  y: ";
    for (int i = 0; i < n; ++i)
      y << (i % 2 ? "k*" : "") << (i == 1 ? "(1 + cos(T))*" : "") << bs[static_cast<std::size_t>(i)]
        << "*p" << i << " + ";
    y << (earth ? "(U_N*cos(T) - U_L*sin(T))" : "(C0*cos(T) + S0*sin(T))") << "*" << vb << "*v\n";
    const std::string text = y.str();
    INFO(text);
    INFO("T = " << t_fixed);
    const symbolic::Model m = symbolic::load_model_text(text, "vanishing.yaml");
    symbolic::AnalysisOptions ao;
    ao.fix["T"] = t_fixed;
    ao.conditions = false;
    ao.grid = false;
    const symbolic::Analysis a = symbolic::analyze(m, ao);
    // A 5 x 5 grid from a random offset separates every harmonic up to 2.
    std::uniform_real_distribution<double> offset(0, 72);
    const double o1 = offset(gen), o2 = offset(gen);
    std::string csv = "t1,t2\n";
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 5; ++k) csv += num(o1 + 72 * i) + "," + num(o2 + 72 * k) + "\n";
    const auto v = verify_text(a, csv);
    const std::size_t iv = param(m, "v");
    const auto& pv = v.parameters[iv];
    CHECK_FALSE(pv.identifiable);
    CHECK_FALSE(v.interest_identifiable);
    const bool is_zero = v.svd.zero_column[iv];
    zero += is_zero ? 1 : 0;
    near += pv.near_singular ? 1 : 0;
    for (int i = 0; i < n; ++i) {
      INFO("p" << i);
      const auto& pi = v.parameters[param(m, "p" + std::to_string(i))];
      // 1 + cos(T) vanishes only at T = 180.
      if (i == 1 && std::fabs(t_fixed - 180) < 1e-9) continue;
      // A residue of v exactly proportional to p0's column (the error of an approximated
      // fixed angle's value, above rounding) hides p0 with it: conservative, never a false
      // identifiable.
      if (i == 0 && !own && !is_zero) {
        CHECK_FALSE(pi.identifiable);
        continue;
      }
      CHECK(pi.identifiable);
      CHECK_FALSE(pi.near_singular);
    }
  }
  // Exact zeros occur (closed forms at multiples of 15 deg at least).
  CHECK(zero > 0);
  CHECK(zero + near <= 40);
}

}  // namespace HARMONID_TEST_UNIT
