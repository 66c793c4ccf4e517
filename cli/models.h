// harmonid models: the models shipped in models/, with their titles.
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>

namespace harmonid::cli {

struct ModelsOptions {};

void setup_models(CLI::App& app, ModelsOptions& options);
int run_models(const ModelsOptions& options, std::ostream& out);

}  // namespace harmonid::cli
