// The harmonid command: one subcommand per file, each an Options struct, a setup_ and a
// run_ function; errors are caught once here and mapped to exit codes.
#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <map>

#include "cli/analyze.h"
#include "cli/common.h"
#include "cli/models.h"
#include "symbolic/errors.h"
// [subcommand headers]
#include "cli/design.h"
#include "cli/verify.h"
#include "cli/report.h"
#include "cli/simulate.h"
#include "cli/estimate.h"

int main(int argc, char** argv) {
  using namespace harmonid::cli;
  CLI::App app{"harmonid: symbolic identifiability analysis for the calibration of inertial "
               "instruments on test stands"};
  app.require_subcommand(1);
  add_limit_options(app);
  std::map<std::string, std::function<int()>> commands;
  AnalyzeOptions analyze;
  setup_analyze(app, analyze);
  commands["analyze"] = [&] { return run_analyze(analyze, std::cout); };
  // [subcommand setup]
  DesignOptions design;
  setup_design(app, design);
  commands["design"] = [&] { return run_design(design, std::cout); };
  VerifyOptions verify;
  setup_verify(app, verify);
  commands["verify"] = [&] { return run_verify(verify, std::cout); };
  ReportOptions report;
  setup_report(app, report);
  commands["report"] = [&] { return run_report(report, std::cout); };
  SimulateOptions simulate;
  setup_simulate(app, simulate);
  commands["simulate"] = [&] { return run_simulate(simulate, std::cout); };
  EstimateOptions estimate;
  setup_estimate(app, estimate);
  commands["estimate"] = [&] { return run_estimate(estimate, std::cout); };
  ModelsOptions models;
  setup_models(app, models);
  commands["models"] = [&] { return run_models(models, std::cout); };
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
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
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
