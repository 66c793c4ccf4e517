#include "numeric/verify.h"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace harmonid::numeric {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

}  // namespace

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
  MatrixXd b = ev.matrix(pos);
  const std::size_t nc = ev.channels();
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c)
      b.row(static_cast<Index>(i * nc + c)) *= std::sqrt(weight[i]) / v.noise[c];

  v.svd = numeric_rank(b);
  v.rank = v.svd.rank;
  v.continuum_rank = a.identifiability.rank;
  v.vanishing_conditions = vanishing_conditions(a, constants);

  // The same column scaling and SVD as numeric_rank, for the right singular vectors.
  const Index np = b.cols();
  VectorXd dscale = VectorXd::Ones(np);
  MatrixXd scaled = b;
  for (Index p = 0; p < np; ++p) {
    const double n = b.col(p).norm();
    if (n == 0 || !std::isfinite(n)) {
      scaled.col(p).setZero();
    } else {
      dscale(p) = 1 / n;
      scaled.col(p) /= n;
    }
  }
  Eigen::BDCSVD<MatrixXd> svd(scaled, Eigen::ComputeFullV);
  const MatrixXd& vv = svd.matrixV();
  const VectorXd& s = svd.singularValues();
  v.interest_identifiable = true;
  for (Index p = 0; p < np; ++p) {
    ParameterVerdict pv;
    pv.identifiable = v.svd.identifiable[static_cast<std::size_t>(p)];
    pv.continuum_identifiable = a.identifiability.identifiable[static_cast<std::size_t>(p)];
    if (pv.identifiable) {
      double var = 0;
      for (Index k = 0; k < static_cast<Index>(v.rank); ++k) {
        const double t = dscale(p) * vv(p, k) / s(k);
        var += t * t;
      }
      pv.std = std::sqrt(var);
    }
    if (m.parameters[static_cast<std::size_t>(p)].interest && !pv.identifiable)
      v.interest_identifiable = false;
    v.parameters.push_back(pv);
  }

  v.aliasing = explain_aliasing(a, ev, deg, v.svd.null_space, dscale, v.noise, v.rank);
  return v;
}

}  // namespace harmonid::numeric
