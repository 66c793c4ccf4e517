// The harmonid command: one subcommand per file, each an Options struct, a setup_ and a
// run_ function; errors are caught once here and mapped to exit codes.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/analyze.h"
#include "cli/common.h"
#include "cli/models.h"
#include "symbolic/errors.h"

int main(int argc, char** argv) {
  using namespace harmonid::cli;
  CLI::App app{"harmonid: symbolic identifiability analysis for the calibration of inertial "
               "instruments on test stands"};
  app.require_subcommand(1);
  AnalyzeOptions analyze;
  ModelsOptions models;
  setup_analyze(app, analyze);
  setup_models(app, models);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "harmonid: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    if (app.got_subcommand("analyze")) return run_analyze(analyze, std::cout);
    if (app.got_subcommand("models")) return run_models(models, std::cout);
  } catch (const harmonid::InputError& e) {
    std::cerr << "harmonid: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "harmonid: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "harmonid: internal error: " << e.what() << "\n";
    return kInternal;
  }
  return kInternal;
}
