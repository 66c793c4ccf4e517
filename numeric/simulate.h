// Monte Carlo calibration of a program (`harmonid simulate`).
//
// Each trial measures every position of the program (repeats expanded) once:
//     y_{i,c} = sum_p h_{c,p}(t_i) x_p + u_c(t_i) + sigma_c z_{i,c},   z ~ N(0, 1) independent,
// with x the true values (instrument and stand errors alike), sigma_c the model's noise of
// channel c (1 when not given), and estimates x^ by the estimator of numeric/least_squares.h
// (parameters hidden with this program are not estimated; omitted ones are taken as zero).
// For a model with a discrete angle (mountings) c runs over the written channels, h_c and
// u_c those of c's copy for the angle's value at the position.
// Over N trials it reports, per estimated parameter, the mean error and the empirical
// standard deviation, beside their predictions:
//     predicted std   sqrt([(M_K^T W M_K)^+]_kk)                      (as `verify`)
//     predicted bias  f_k^T x - x_k, f_k the identifiable combination of the symbolic
//                     analysis that the estimate measures (0 when x_k is identifiable)
//     program bias    [G_K M_O x_O]_k, exact for this program
// and z = (mean error - predicted bias) / (predicted std / sqrt(N)).
//
// The generator is harmonid::Random (SplitMix64, symbolic/random.h) seeded with `seed`, and
// the noise comes from its Box-Muller normal draws, trial by trial, position by position,
// channel by channel: the same seed gives the same output with every compiler and standard
// library.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "numeric/least_squares.h"
#include "numeric/program.h"
#include "numeric/truth.h"

namespace harmonid::numeric {

struct SimulateOptions {
  EstimatorOptions estimator;
  std::size_t trials = 1000;
  std::uint64_t seed = 1;
};

/// Statistics of the estimates of one functional c^T x over the trials.
struct Statistics {
  double truth = 0;       ///< c^T x for the true x
  double mean = 0;        ///< mean of the estimates
  double mean_error = 0;  ///< mean - truth
  double std = 0;         ///< empirical standard deviation (NaN for one trial)
  double predicted_std = 0;
  double standard_error = 0;  ///< predicted_std / sqrt(N)
  double predicted_bias = 0;  ///< from the symbolic analysis; NaN when only the program says
  double program_bias = 0;    ///< exact for this program
  double z = 0;               ///< (mean_error - predicted bias) / standard_error
};

struct ParameterSimulation {
  std::size_t parameter = 0;
  double truth = 0;
  bool omitted = false;
  Target target;                    ///< what the estimate measures (kNone: not estimated)
  std::optional<Statistics> stats;  ///< when estimated
};

struct CombinationSimulation {
  std::size_t combination = 0;  ///< index into Estimator::combinations
  Statistics stats;
};

struct Simulation {
  Estimator estimator;
  std::string program_file;
  std::size_t positions = 0;     ///< rows of the program
  std::size_t measurements = 0;  ///< positions with repeats, per channel
  Truth truth;
  std::size_t trials = 0;
  std::uint64_t seed = 1;
  std::vector<ParameterSimulation> parameters;      ///< model order
  std::vector<CombinationSimulation> combinations;  ///< the estimable ones
  Eigen::VectorXd first_trial;  ///< the measurements of the first trial, rows (position, channel)
  bool interest_estimated = false;
  double max_abs_z = 0;          ///< over the estimated parameters and combinations
  double max_std_deviation = 0;  ///< max |std / predicted std - 1|
  /// Whether the simulation agrees with the predictions: every |z| <= 4 and every
  /// |std / predicted std - 1| <= 4 / sqrt(2 (N - 1)) (four standard errors of each).
  bool consistent = false;
};

/// Runs the simulation. Throws InputError for bad options (trials outside 1..1e8).
Simulation simulate(const symbolic::Model& model, const Program& program, const Truth& truth,
                    const SimulateOptions& options);

/// The first trial as measured data (docs/cli.md, "Program CSV files"): one row per measurement,
/// the fixed angles' values as columns, a column per channel a position measures (the
/// written channels of a model with mountings).
Program first_trial_data(const Simulation& s, const Program& program);

/// `simulate --write-data`: the first trial as a data CSV (program_csv with the data, 17
/// significant digits) under a comment naming the model, the program, the truth and the seed.
std::string first_trial_csv(const Simulation& s, const Program& program);

}  // namespace harmonid::numeric
