#include "numeric/positions.h"

#include <cmath>
#include <stdexcept>

#include "numeric/evaluator.h"

namespace harmonid::numeric {

namespace {

constexpr double kDeg = M_PI / 180;

// Every symbol of the model at its value at one position: the angles, the constants, and
// the parameters at zero.
GiNaC::exmap values_at(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                       const std::vector<double>& degrees, const std::map<std::string, double>& free_fixed_deg) {
  const symbolic::Model& m = *a.model;
  GiNaC::exmap at;
  for (const auto& c : m.constants) {
    auto it = constants.find(c.name);
    if (it != constants.end()) at[c.symbol] = it->second;
  }
  for (const auto& p : m.parameters) at[p.symbol] = 0;
  for (std::size_t jj = 0; jj < a.problem.program.size(); ++jj)
    at[m.angles[a.problem.program[jj]].symbol] = degrees[jj] * kDeg;
  for (const auto& [j, v] : a.problem.fixed) at[m.angles[j].symbol] = v.degrees * kDeg;
  for (std::size_t j : a.problem.free_fixed) {
    auto it = free_fixed_deg.find(m.angles[j].name);
    if (it != free_fixed_deg.end()) at[m.angles[j].symbol] = it->second * kDeg;
  }
  return at;
}

double number(const GiNaC::ex& e, const GiNaC::exmap& at) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(at));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nan("");
  const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(v);
  if (!n.is_real()) return std::nan("");
  const double d = n.to_double();
  return std::fabs(d) < 1e-14 ? 0.0 : d;  // cos(pi/2) evaluates to 6e-17
}

}  // namespace

PositionTable position_table(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                             const std::vector<std::vector<double>>& positions_deg,
                             const std::map<std::string, double>& free_fixed_deg) {
  const symbolic::Model& m = *a.model;
  const std::size_t np = m.parameters.size();
  PositionTable t;
  t.never_excited.assign(np, true);
  std::vector<std::vector<double>> distinct;
  for (const auto& x : positions_deg) {
    if (x.size() != a.problem.program.size())
      throw std::invalid_argument("position_table: a position has the wrong number of angles");
    bool seen = false;
    for (std::size_t r = 0; r < distinct.size() && !seen; ++r)
      if (distinct[r] == x) {
        ++t.rows[r].repeats;
        seen = true;
      }
    if (seen) continue;
    distinct.push_back(x);
    PositionTable::Row row;
    row.degrees = x;
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty()) return t;

  const Evaluator ev(a.problem, constants, free_fixed_deg);
  std::vector<Position> radians;
  for (const auto& x : distinct) {
    Position p;
    for (double d : x) p.push_back(d * kDeg);
    radians.push_back(std::move(p));
  }
  Eigen::MatrixXd bound;
  const Eigen::MatrixXd h = ev.matrix(radians, &bound);
  const std::size_t nc = ev.channels();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    PositionTable::Row& row = t.rows[r];
    const Eigen::VectorXd u = ev.known(radians[r]);
    row.known.assign(u.data(), u.data() + u.size());
    row.excited.assign(np, false);
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t p = 0; p < np; ++p) {
        const auto i = static_cast<Eigen::Index>(r * nc + c), k = static_cast<Eigen::Index>(p);
        if (std::fabs(h(i, k)) > bound(i, k)) row.excited[p] = true;
      }
    for (std::size_t p = 0; p < np; ++p)
      if (row.excited[p]) t.never_excited[p] = false;
    if (!m.quantities.empty()) {
      const GiNaC::exmap at = values_at(a, constants, row.degrees, free_fixed_deg);
      for (const auto& q : m.quantities) {
        std::vector<double> v;
        for (const auto& e : q.value.entries) v.push_back(number(e, at));
        row.quantities.push_back(std::move(v));
      }
    }
  }
  return t;
}

}  // namespace harmonid::numeric
