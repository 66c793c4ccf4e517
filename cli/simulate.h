// harmonid simulate MODEL --program P.csv --truth T.yaml [--trials 1000] [--seed 1]
//                  [--fix ...] [--set ...] [--omit er3,gP] [--json OUT|-] [--write-data D.csv]
//
// Monte Carlo calibration of a program with known true values: the mean error and spread
// of every estimate beside the predicted standard deviation and bias (numeric/simulate.h).
// Exit status 1 when a parameter of interest cannot be estimated with the program.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct SimulateOptions {
  std::string model;
  std::string program;  ///< program CSV
  std::string truth;    ///< truth YAML
  std::size_t trials = 1000;
  std::uint64_t seed = 1;
  std::vector<std::string> fix;   ///< NAME=DEG
  std::vector<std::string> set;   ///< NAME=VALUE
  std::vector<std::string> omit;  ///< parameters or groups left out of the estimator
  std::string json;               ///< output path, "-" for standard output, empty for none
  std::string write_data;         ///< the first trial as a data CSV, empty for none
};

void setup_simulate(CLI::App& app, SimulateOptions& options);

/// Runs the command; text goes to `out` (unless the JSON goes to standard output).
int run_simulate(const SimulateOptions& options, std::ostream& out);

}  // namespace harmonid::cli
