#include "numeric/rank.h"

#include <cmath>
#include <limits>

// The one instantiation that rank.h declares extern.
template class Eigen::BDCSVD<Eigen::MatrixXd>;

namespace harmonid::numeric {

RankResult numeric_rank(const Eigen::MatrixXd& m) {
  const Eigen::Index rows = m.rows(), cols = m.cols();
  Eigen::MatrixXd scaled = m;
  std::vector<bool> zero(cols, false);
  for (Eigen::Index j = 0; j < cols; ++j) {
    const double n = m.col(j).norm();
    if (n == 0 || !std::isfinite(n)) {
      zero[j] = true;
      scaled.col(j).setZero();
    } else {
      scaled.col(j) /= n;
    }
  }
  RankResult r;
  Eigen::BDCSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
  r.singular_values = svd.singularValues();
  const double smax = r.singular_values.size() ? r.singular_values(0) : 0.0;
  r.tolerance = static_cast<double>(std::max(rows, cols)) * std::numeric_limits<double>::epsilon() * smax;
  for (Eigen::Index i = 0; i < r.singular_values.size(); ++i)
    if (r.singular_values(i) > r.tolerance) ++r.rank;
  r.condition_number = r.rank ? smax / r.singular_values(r.rank - 1)
                              : std::numeric_limits<double>::infinity();
  r.near_singular = r.rank > 0 && r.singular_values(r.rank - 1) < 1e-8 * smax;
  const Eigen::MatrixXd& v = svd.matrixV();
  r.null_space = v.rightCols(cols - static_cast<Eigen::Index>(r.rank));
  r.identifiable.assign(cols, true);
  for (Eigen::Index j = 0; j < cols; ++j) {
    if (zero[j]) {
      r.identifiable[j] = false;
      continue;
    }
    for (Eigen::Index k = 0; k < r.null_space.cols(); ++k)
      if (std::fabs(r.null_space(j, k)) > 1e-6) r.identifiable[j] = false;
  }
  return r;
}

}  // namespace harmonid::numeric
