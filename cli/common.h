// What every subcommand shares: finding a model by path or shipped name, the --fix and
// --set assignments, and the exit codes of docs/cli.md, "Exit status".
#pragma once

#include <map>
#include <string>
#include <vector>

#include "symbolic/analysis.h"
#include "symbolic/model.h"

// Only the .cpp files that define options include <CLI/CLI.hpp>: it costs about 10 s of
// compile time in every file that includes it, and the tests include these headers.
namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

enum ExitCode { kOk = 0, kNegative = 1, kBadInput = 2, kInternal = 3 };

/// The directory of the shipped models: $HARMONID_MODELS, else models/ beside the
/// installed program, else the source tree's.
std::string models_directory();

/// A path to a model file, or the name of a shipped model (symbolic::resolve_model_file in
/// models_directory()).
std::string resolve_model(const std::string& model);

/// The bounds on model files for this run (symbolic::Limits), the same for every command.
symbolic::Limits& model_limits();

/// Adds --max-exponent, --max-harmonic, --max-terms, --max-parameters, --max-depth and
/// --max-length to `app`, setting model_limits(). They may follow the subcommand.
void add_limit_options(CLI::App& app);

/// Loads the model named by `model` (path or shipped name) within model_limits().
symbolic::Model load_model(const std::string& model);

/// NAME=VALUE assignments (values are expressions without names, e.g. 7.29e-5, 90, pi/2).
std::map<std::string, double> parse_assignments(const std::vector<std::string>& items,
                                                const std::string& option);

/// Adds the options every model command takes: --fix NAME=DEG, --set NAME=VALUE, --seed N.
void add_model_options(CLI::App* cmd, std::vector<std::string>& fix, std::vector<std::string>& set,
                       unsigned& seed);

}  // namespace harmonid::cli
