// harmonid design MODEL [--fix ...] [--set ...] --grid alpha1=3,alpha2=6 | --positions N
//                 [--criterion D|Ds|A|E|minimax] [--step 1] [--out P.csv] [--json OUT|-]
//                 [--seed S] [--starts K] [--resolution DEG] [--compare]
//
// Synthesizes the measurement program that suppresses the measurement noise best by the
// criterion (numeric/design.h), certified against the approximate optimum over the continuum
// of positions; free programs are refined off the candidates to --resolution degrees. --compare runs
// the comparative study instead: optimal grids with the minimum number of values of every
// angle but the last, and 0..3 values more of the last (up to the --grid counts when
// given), the best free programs of the same sizes, and the equally spaced grids.
// A fixed angle without --fix takes its first invariance value from the analysis.
#pragma once

#include <cstdint>
#include <limits>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct DesignOptions {
  std::string model;
  std::vector<std::string> fix;   ///< NAME=DEG
  std::vector<std::string> set;   ///< NAME=VALUE
  std::vector<std::string> grid;  ///< NAME=COUNT per program angle
  long positions = -1;            ///< free programs; negative when not given
  std::string criterion = "Ds";
  double step = std::numeric_limits<double>::quiet_NaN();  ///< degrees; NaN: not given, chosen
  std::string out;                ///< program CSV, empty for none
  std::string json;               ///< output path, "-" for standard output, empty for none
  std::uint64_t seed = 1;
  int starts = 8;                 ///< random starts of the exchange algorithms
  /// Free programs: refine off the candidates, angles rounded to this many degrees (0: the
  /// candidate program). NaN: not given, 0.01.
  double resolution = std::numeric_limits<double>::quiet_NaN();
  bool resolution_given = false;  ///< set by the command line (a NaN given is an error)
  bool compare = false;
  bool timing = false;            ///< also print the wall times of the search (they vary)
};

void setup_design(CLI::App& app, DesignOptions& options);

/// Runs the command; text goes to `out` (unless the JSON goes to standard output).
/// Returns the exit status.
int run_design(const DesignOptions& options, std::ostream& out);

}  // namespace harmonid::cli
