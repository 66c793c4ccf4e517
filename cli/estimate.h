// harmonid estimate MODEL --program-data DATA.csv [--fix ...] [--set ...] [--omit ...]
//                  [--json OUT|-]
//
// Least-squares estimates of the parameters from measured data, with standard deviations
// from the residuals (numeric/estimate.h). Exit status 1 when a parameter of interest
// cannot be estimated from the data.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct EstimateOptions {
  std::string model;
  std::string data;               ///< program CSV with one column per channel
  std::vector<std::string> fix;   ///< NAME=DEG
  std::vector<std::string> set;   ///< NAME=VALUE
  std::vector<std::string> omit;  ///< parameters or groups left out of the estimator
  std::string json;               ///< output path, "-" for standard output, empty for none
};

void setup_estimate(CLI::App& app, EstimateOptions& options);

/// Runs the command; text goes to `out` (unless the JSON goes to standard output).
int run_estimate(const EstimateOptions& options, std::ostream& out);

}  // namespace harmonid::cli
