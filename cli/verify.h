// harmonid verify MODEL --program P.csv [--fix A=90] [--set U_N=8.46] [--json OUT|-]
//
// Checks a measurement program: its rank against the continuum of positions, which
// parameters it identifies and with what standard deviation, and why rank is lost.
// Exit status 1 when a parameter of interest is unidentifiable.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct VerifyOptions {
  std::string model;
  std::string program;           ///< the program CSV
  std::vector<std::string> fix;  ///< NAME=DEG
  std::vector<std::string> set;  ///< NAME=VALUE
  std::string json;              ///< output path, "-" for standard output, empty for none
};

void setup_verify(CLI::App& app, VerifyOptions& options);

/// Runs the command; text goes to `out` (unless the JSON goes to standard output).
/// Returns the exit status.
int run_verify(const VerifyOptions& options, std::ostream& out);

}  // namespace harmonid::cli
