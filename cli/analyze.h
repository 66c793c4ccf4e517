// harmonid analyze MODEL [--fix A=90] [--set U_N=8.46] [--json OUT|-] [--latex OUT.tex] [--pdf OUT.pdf]
//
// The symbolic identifiability analysis, checked numerically, as text for people and
// as JSON for scripts (docs/cli.md, "JSON output").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct AnalyzeOptions {
  std::string model;
  std::vector<std::string> fix;  ///< NAME=DEG
  std::vector<std::string> set;  ///< NAME=VALUE
  std::string json;              ///< output path, "-" for standard output, empty for none
  std::string latex;             ///< the analysis as a LaTeX document
  std::string pdf;               ///< the same through TeX
  std::string lang = "en";
  unsigned seed = 1;             ///< random points of the grid witnesses and numeric checks
  bool no_checks = false;
};

void setup_analyze(CLI::App& app, AnalyzeOptions& options);

/// Runs the command; text goes to `out` (unless the JSON goes to standard output).
/// Returns the exit status.
int run_analyze(const AnalyzeOptions& options, std::ostream& out);

}  // namespace harmonid::cli
