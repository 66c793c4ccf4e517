#include "cli/simulate.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/program.h"
#include "numeric/simulate.h"
#include "numeric/truth.h"
#include "reports/output.h"
#include "reports/simulate.h"

namespace harmonid::cli {

void setup_simulate(CLI::App& app, SimulateOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("simulate", "Monte Carlo calibration of a program with known true values");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  cmd->add_option("--program", o.program, "Program CSV (positions)")->required();
  cmd->add_option("--truth", o.truth, "YAML mapping of parameter names to true values")->required();
  cmd->add_option("--trials", o.trials, "Number of trials (default 1000)");
  cmd->add_option("--seed", o.seed, "Seed of the noise generator (default 1)");
  cmd->add_option("--fix", o.fix, "Give a fixed angle a value in degrees: NAME=DEG")
      ->allow_extra_args(false);
  cmd->add_option("--set", o.set, "Override a constant's value: NAME=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--omit", o.omit, "Leave parameters (or groups) out of the estimator: er3,gP")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
  cmd->add_option("--write-data", o.write_data,
                  "Write the first trial's measurements as a data CSV");
}

int run_simulate(const SimulateOptions& o, std::ostream& out) {
  const symbolic::Model model = load_model(o.model);
  const numeric::Program program =
      numeric::read_program_csv(o.program, model, numeric::DataColumns::Optional);
  const numeric::Truth truth = numeric::read_truth_file(o.truth, model);
  numeric::SimulateOptions so;
  so.estimator.fix = parse_assignments(o.fix, "--fix");
  so.estimator.set = parse_assignments(o.set, "--set");
  model.check_overrides(so.estimator.set);
  so.estimator.omit = o.omit;
  so.trials = o.trials;
  so.seed = o.seed;
  const numeric::Simulation s = numeric::simulate(model, program, truth, so);

  if (!o.write_data.empty()) reports::write_output(o.write_data, numeric::first_trial_csv(s, program));
  if (!o.json.empty()) reports::write_output(o.json, reports::simulate_json(s).dump(2) + "\n");
  if (o.json != "-") out << reports::simulate_text(s);
  return s.interest_estimated ? kOk : kNegative;
}

}  // namespace harmonid::cli
