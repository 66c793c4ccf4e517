// Least-squares estimates from measured data (`harmonid estimate`).
//
// The data is a program with one column per channel a position measures (docs/cli.md, "Program
// CSV files"; for a model with mountings the written channels, each row measuring the copies
// of its mounting); a row with
// `repeat` r holds the mean of r measurements, and weighs r times as much. With the
// estimator of numeric/least_squares.h (weights w = r / noise_c^2 from the model's relative
// noise), the estimates are x^ = G (y - u), the residuals e = y - u - M_K x^, and
//     s^2 = sum w e^2 / (n - rank)       (n rows times channels)
// the unit-variance factor: the noise of channel c is estimated as s * noise_c, and the
// standard deviation of x^_k as s sqrt([(M_K^T W M_K)^+]_kk). With n = rank there is no
// redundancy and the standard deviations are unknown (NaN).
#pragma once

#include <string>
#include <vector>

#include "numeric/least_squares.h"
#include "numeric/program.h"

namespace harmonid::numeric {

struct ParameterEstimate {
  std::size_t parameter = 0;
  bool omitted = false;
  Target target;     ///< what the estimate measures (kNone: not estimated)
  double value = 0;  ///< NaN when not estimated
  double std = 0;    ///< NaN when not estimated or without redundancy
};

struct CombinationValue {
  std::size_t combination = 0;  ///< index into Estimator::combinations
  double value = 0;
  double std = 0;
};

struct Residual {
  int line = 0;                    ///< in the data file
  std::vector<double> angles_deg;  ///< program angles
  std::vector<double> residuals;   ///< per channel, in the channel's units
};

struct Estimate {
  Estimator estimator;
  std::string data_file;
  std::size_t rows = 0;               ///< positions in the data file
  std::size_t measurements = 0;       ///< rows times channels
  std::size_t dof = 0;                ///< measurements - rank
  double weighted_rss = 0;            ///< sum w e^2
  double unit_sigma = 0;              ///< s (NaN when dof = 0)
  std::vector<double> channel_sigma;  ///< s * noise_c
  double max_abs_residual = 0;
  std::vector<ParameterEstimate> parameters;   ///< model order
  std::vector<CombinationValue> combinations;  ///< the estimable ones
  std::vector<Residual> residuals;             ///< per row
  bool interest_estimated = false;
};

/// Estimates the parameters of `model` from `data` (read with DataColumns::Required).
Estimate estimate(const symbolic::Model& model, const Program& data,
                  const EstimatorOptions& options);

}  // namespace harmonid::numeric
