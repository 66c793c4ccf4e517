// Numeric rank of a regressor matrix M (rows: measurements, columns: parameters),
// invariant to the units of the parameters.
//
// Columns are first scaled to unit Euclidean norm (M D, D = diag(1/|m_p|)), so that a
// parameter measured in rad/s and one in deg/h weigh alike; a zero column is a hidden
// parameter. The rank is the number of singular values of M D above
//     tol = max(rows, cols) * eps * sigma_max       (the LAPACK / MATLAB rule),
// and a matrix whose smallest kept singular value is below 1e-8 sigma_max is flagged as
// near-singular: identifiable in exact arithmetic, but not usefully.
#pragma once

#include <Eigen/Dense>

#include <vector>

// Eigen's divide-and-conquer SVD of dynamic double matrices is compiled once, in rank.cpp:
// every file that includes this header links to that copy instead of instantiating its own
// (a sixth of the build's time was three copies of it).
extern template class Eigen::BDCSVD<Eigen::MatrixXd>;

namespace harmonid::numeric {

struct RankResult {
  std::size_t rank = 0;
  Eigen::VectorXd singular_values;  ///< of the column-scaled matrix, decreasing
  double tolerance = 0;
  double condition_number = 0;      ///< sigma_max / sigma_rank (infinite when rank 0)
  bool near_singular = false;
  Eigen::MatrixXd null_space;       ///< orthonormal basis (in scaled coordinates), columns
  std::vector<bool> identifiable;   ///< per column: no null direction touches it
};

RankResult numeric_rank(const Eigen::MatrixXd& m);

}  // namespace harmonid::numeric
