#include "cli/models.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "cli/common.h"
#include "symbolic/model_file.h"

namespace harmonid::cli {

void setup_models(CLI::App& app, ModelsOptions&) {
  app.add_subcommand("models", "List the models shipped in models/");
}

int run_models(const ModelsOptions&, std::ostream& out) {
  namespace fs = std::filesystem;
  const std::string dir = models_directory();
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (ec) throw InputError(Place{dir, "", 0, 0}, "cannot list the models: " + ec.message());
  std::sort(files.begin(), files.end());
  std::size_t width = 0;
  for (const auto& f : files) width = std::max(width, f.stem().string().size());
  for (const auto& f : files) {
    std::string title;
    try {
      title = symbolic::load_model_file(f.string()).title;
    } catch (const InputError& e) {
      title = std::string("(does not load: ") + e.what() + ")";
    }
    out << f.stem().string() << std::string(width - f.stem().string().size() + 2, ' ') << title << "\n";
  }
  return kOk;
}

}  // namespace harmonid::cli
