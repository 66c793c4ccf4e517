#include "numeric/estimate.h"
#include "numeric/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harmonid::numeric {

namespace {
}  // namespace

Estimate estimate(const symbolic::Model& model, const Program& data,
                  const EstimatorOptions& options) {
  if (data.channels != model.written_channels())
    throw std::invalid_argument("the data must hold every channel (DataColumns::Required)");
  Estimate out;
  out.data_file = data.file;
  out.rows = data.rows.size();
  std::vector<Position> positions;
  std::vector<double> repeat;
  for (const auto& r : data.rows) {
    Position p;
    for (double d : r.angles_deg) p.push_back(radians(d));
    positions.push_back(p);
    repeat.push_back(r.repeat);
  }
  out.estimator = make_estimator(model, positions, repeat,
                                 fixed_angle_values(model, data, options.fix), options);
  const Estimator& e = out.estimator;
  const std::size_t nc = e.channels(), np = model.parameters.size();
  // The data columns come in the order of the channels a position measures (program.h).
  Eigen::VectorXd y(e.full.rows());
  for (std::size_t i = 0; i < data.rows.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c)
      y(static_cast<Eigen::Index>(i * nc + c)) = data.rows[i].data[c];
  const Eigen::VectorXd ym = y - e.known;
  const Eigen::VectorXd xk = e.estimate_kept(ym);
  const Eigen::MatrixXd mk = e.full(Eigen::all, e.kept);
  const Eigen::VectorXd res = ym - mk * xk;

  out.measurements = static_cast<std::size_t>(e.full.rows());
  out.dof = out.measurements - e.reduced.rank;
  out.weighted_rss = e.reduced.weighted_rss(ym, xk);
  out.unit_sigma = out.dof > 0 ? std::sqrt(out.weighted_rss / static_cast<double>(out.dof)) : kNaN;
  for (std::size_t c = 0; c < nc; ++c) out.channel_sigma.push_back(out.unit_sigma * e.noise[c]);

  out.parameters.resize(np);
  for (std::size_t q = 0; q < np; ++q) {
    ParameterEstimate& pe = out.parameters[q];
    pe.parameter = q;
    pe.target = e.targets[q];
    const auto it = std::find(e.kept.begin(), e.kept.end(), q);
    pe.omitted = it == e.kept.end();
    pe.value = pe.std = kNaN;
    if (pe.omitted || pe.target.kind == Target::kNone) continue;
    const auto j = static_cast<Eigen::Index>(it - e.kept.begin());
    pe.value = xk(j);
    pe.std = out.unit_sigma * std::sqrt(std::max(e.reduced.covariance(j, j), 0.0));
  }
  for (std::size_t i = 0; i < e.combinations.size(); ++i) {
    const auto& ce = e.combinations[i];
    if (!ce.estimable) continue;
    const Eigen::VectorXd ck = ce.coefficients(e.kept);
    const double var = ck.dot(e.reduced.covariance * ck);
    out.combinations.push_back({i, ck.dot(xk), out.unit_sigma * std::sqrt(std::max(var, 0.0))});
  }
  for (std::size_t i = 0; i < data.rows.size(); ++i) {
    Residual r;
    r.line = data.rows[i].line;
    r.angles_deg = data.rows[i].angles_deg;
    for (std::size_t c = 0; c < nc; ++c) {
      const double v = res(static_cast<Eigen::Index>(i * nc + c));
      r.residuals.push_back(v);
      out.max_abs_residual = std::max(out.max_abs_residual, std::fabs(v));
    }
    out.residuals.push_back(std::move(r));
  }
  out.interest_estimated = true;
  for (std::size_t q = 0; q < np; ++q)
    if (model.parameters[q].interest && std::isnan(out.parameters[q].value))
      out.interest_estimated = false;
  return out;
}

}  // namespace harmonid::numeric
