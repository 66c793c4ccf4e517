// The candidate positions of a design: every combination of the candidate values of each
// program angle, with the noise-weighted regressor block of each in the identifiable
// coordinates (design.h), and the sums over them that the approximate and exact designs
// share: the information of weights on candidates, and the sensitivities tr(G H_x^T H_x).
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <string>
#include <vector>

namespace harmonid::numeric {

/// Row-major: a candidate's rows are contiguous.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The candidate positions: every combination of the candidate values of each program angle
/// (the last angle varies fastest), with the regressor block of each in the identifiable
/// coordinates, noise-weighted.
struct Candidates {
  std::vector<std::string> angles;               ///< program angle names
  std::vector<std::vector<double>> values_deg;   ///< per program angle
  std::vector<bool> circular;                    ///< the values close a full circle
  std::size_t channels = 1;
  RowMatrix z;  ///< (size() * channels) x r; rows x*channels .. x*channels+channels-1

  std::size_t size() const;
  std::size_t dimension() const { return static_cast<std::size_t>(z.cols()); }
  /// Mixed-radix index of one value index per angle, and back.
  std::size_t index(const std::vector<std::size_t>& value_indices) const;
  std::vector<std::size_t> value_indices(std::size_t x) const;
  std::vector<double> position_deg(std::size_t x) const;
  /// The stride of angle j in the index (the product of the later angles' counts).
  std::size_t stride(std::size_t j) const;
  /// H_x^T H_x.
  Eigen::MatrixXd outer(std::size_t x) const;
  /// The candidates next to x: one value step along one angle (around a full circle).
  std::vector<std::size_t> neighbours(std::size_t x) const;
};

/// sum_x w_x H_x^T H_x over the listed candidates.
Eigen::MatrixXd information(const Candidates& c, const std::vector<std::size_t>& xs,
                            const std::vector<double>& w);

/// d_x = tr(G H_x^T H_x) for every candidate.
Eigen::VectorXd sensitivities(const Candidates& c, const Eigen::MatrixXd& g);

}  // namespace harmonid::numeric
