// harmonid models: the models shipped in models/, with their titles.
#pragma once

#include <iosfwd>

namespace CLI {
class App;
}  // namespace CLI

namespace harmonid::cli {

struct ModelsOptions {};

void setup_models(CLI::App& app, ModelsOptions& options);
int run_models(const ModelsOptions& options, std::ostream& out);

}  // namespace harmonid::cli
