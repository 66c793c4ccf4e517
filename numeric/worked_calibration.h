// The report's worked calibration (`harmonid report`, for a model with a truth file): one
// simulated run of a program with the model's noise and a stated seed, estimated as
// `harmonid estimate` would estimate its data, and the bias that the invariance avoids.
//
// The run: the first trial of numeric::simulate (one trial, the seed given) written as data
// (first_trial_data) and estimated by numeric::estimate, so that `simulate --trials 1 --seed S
// --write-data D.csv` and `estimate --program-data D.csv` on the same program give the same
// figures.
//
// The bias: for a fixed angle with an invariance value v (symbolic/invariance.h), the
// parameters whose regressors vanish at v are found in the analysis at v (every harmonic
// coefficient exactly zero). Leaving those that are not of interest out of the estimator
// costs nothing at v; at another value w the true stand errors they stand for then bias the
// estimates. Both are simulated with those parameters omitted: the exact bias of each
// estimate for the true values (Estimator::program_bias), its standard deviation, and the
// mean error over kBiasTrials trials that confirms it. w is v - 30 deg (v + 30 deg when that
// is an invariance value too).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numeric/estimate.h"
#include "numeric/program.h"
#include "numeric/simulate.h"
#include "numeric/truth.h"
#include "symbolic/analysis.h"
#include "symbolic/model.h"

namespace harmonid::numeric {

inline constexpr std::size_t kBiasTrials = 1000;

/// One simulation of the bias study: the program at `fixed_deg`, `omitted` left out.
struct BiasRun {
  double angle_deg = 0;  ///< the fixed angle's value
  Simulation simulation;
};

struct InvarianceBias {
  std::size_t angle = 0;            ///< index into Model::angles
  double invariance_deg = 0;        ///< v
  std::vector<std::size_t> vanishing;  ///< parameters whose regressors vanish at v
  std::vector<std::size_t> omitted;    ///< those of them not of interest
  BiasRun off;                      ///< at w, away from the invariance value
  BiasRun at;                       ///< at v
};

struct WorkedCalibration {
  Program program;   ///< with the fixed angles' values
  bool equally_spaced = false;  ///< the study's equally spaced grid (else its first optimal grid)
  Truth truth;
  std::uint64_t seed = 1;
  Simulation run;    ///< one trial
  Estimate estimate; ///< from the run's measurements
  std::optional<InvarianceBias> bias;  ///< when a fixed angle has an invariance value that omits something
};

/// The worked calibration of `program` (every fixed angle at a value) for `model`, whose
/// analysis with its fixed angles free is `a`. `set` overrides constants as --set does.
WorkedCalibration worked_calibration(const symbolic::Model& model, const symbolic::Analysis& a,
                                     const Program& program, bool equally_spaced, const Truth& truth,
                                     const std::map<std::string, double>& set, std::uint64_t seed);

/// The parameters whose regressors vanish identically in `fixed` (an analysis with every
/// fixed angle at a value): every harmonic coefficient is exactly zero.
std::vector<std::size_t> vanishing_parameters(const symbolic::Analysis& fixed);

}  // namespace harmonid::numeric
