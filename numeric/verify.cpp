#include "numeric/verify.h"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace harmonid::numeric {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Verification verify_program(const symbolic::Analysis& a, const Program& program,
                            const std::map<std::string, double>& constants) {
  const symbolic::Model& m = *a.model;
  const symbolic::Problem& pr = a.problem;
  if (!pr.free_fixed.empty())
    throw std::invalid_argument("verify_program: the analysis leaves a fixed angle symbolic");
  Verification v;
  v.analysis = &a;
  v.program_file = program.file;
  for (const auto& [j, val] : pr.fixed) v.fixed_deg[m.angles[j].name] = val.degrees;
  for (const auto& [name, deg] : program.fixed_deg)
    if (!v.fixed_deg.count(name) || std::fabs(v.fixed_deg[name] - deg) > 1e-9)
      throw std::invalid_argument("verify_program: the analysis has other fixed angles");

  // Distinct positions, angles modulo 360 deg (360 is 0), in Problem::program order; the
  // program's columns are in Model::program_angles order, which is the same.
  std::map<std::vector<double>, std::size_t> index;
  std::vector<std::vector<double>> deg;
  std::vector<double> weight;
  for (const auto& row : program.rows) {
    std::vector<double> key;
    for (double d : row.angles_deg) key.push_back(std::round(reduce_degrees(d) * 1e9) / 1e9);
    auto [it, fresh] = index.emplace(key, deg.size());
    if (fresh) {
      std::vector<double> exact;
      for (double d : row.angles_deg) exact.push_back(reduce_degrees(d));
      deg.push_back(exact);
      weight.push_back(0);
    }
    weight[it->second] += row.repeat;
  }
  v.positions = deg.size();
  v.measurements = program.measurements();
  std::size_t combinations = 1;
  for (std::size_t jj = 0; jj < pr.program.size(); ++jj) {
    std::set<double> values;
    for (const auto& [key, i] : index) values.insert(key[jj]);
    combinations *= values.size();
  }
  v.grid = combinations == v.positions;

  for (const auto& ch : m.channels) {
    v.noise.push_back(ch.noise.value_or(1.0));
    v.noise_given.push_back(ch.noise.has_value());
  }

  const Evaluator ev(pr, constants);
  std::vector<Position> pos;
  for (const auto& d : deg) {
    Position t;
    for (double x : d) t.push_back(radians(x));
    pos.push_back(t);
  }
  MatrixXd bound;
  MatrixXd b = ev.matrix(pos, &bound);
  const std::size_t nc = ev.channels();
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c) {
      const auto row = static_cast<Index>(i * nc + c);
      const double w = std::sqrt(weight[i]) / v.noise[c];
      b.row(row) *= w;
      bound.row(row) *= w;
    }

  v.svd = numeric_rank(b, bound);
  v.rank = v.svd.rank;
  v.continuum_rank = a.identifiability.rank;
  v.vanishing_conditions = vanishing_conditions(a, constants);

  const Index np = b.cols();
  v.interest_identifiable = true;
  for (Index p = 0; p < np; ++p) {
    const auto q = static_cast<std::size_t>(p);
    ParameterVerdict pv;
    pv.near_singular = v.svd.near_singular_column[q];
    pv.identifiable = v.svd.identifiable[q] && !pv.near_singular;
    pv.continuum_identifiable = a.identifiability.identifiable[q];
    pv.rounding_ratio = v.svd.rounding_ratio(p);
    if (v.svd.identifiable[q]) pv.std = v.svd.std_of(p);
    if (pv.near_singular)
      v.warnings.push_back(fmt::format(
          "{} is near-singular, not counted as identifiable: std {:.4g}; the rounding of its "
          "regressor is {:.2g} of what separates it from the others' (near-singular above {:g}, "
          "or along a singular value below {:g} sigma_max)",
          m.parameters[q].name, *pv.std, pv.rounding_ratio, kNearSingularRounding,
          kNearSingularSigma));
    if (m.parameters[q].interest && !pv.identifiable) v.interest_identifiable = false;
    v.parameters.push_back(pv);
  }

  v.aliasing = explain_aliasing(a, ev, deg, v.svd.null_space, v.svd.scale, v.noise, v.rank);
  return v;
}

}  // namespace harmonid::numeric
