#include "cli/estimate.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/estimate.h"
#include "numeric/program.h"
#include "reports/estimate.h"
#include "reports/output.h"

namespace harmonid::cli {

void setup_estimate(CLI::App& app, EstimateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "estimate", "Least-squares estimates of the parameters from measured data");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  cmd->add_option("--program-data", o.data, "Program CSV with one column per channel")->required();
  cmd->add_option("--fix", o.fix, "Give a fixed angle a value in degrees: NAME=DEG")
      ->allow_extra_args(false);
  cmd->add_option("--set", o.set, "Override a constant's value: NAME=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--omit", o.omit, "Leave parameters (or groups) out of the estimator: er3,gP")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
}

int run_estimate(const EstimateOptions& o, std::ostream& out) {
  const symbolic::Model model = load_model(o.model);
  const numeric::Program data =
      numeric::read_program_csv(o.data, model, numeric::DataColumns::Required);
  numeric::EstimatorOptions eo;
  eo.fix = parse_assignments(o.fix, "--fix");
  eo.set = parse_assignments(o.set, "--set");
  model.check_overrides(eo.set);
  eo.omit = o.omit;
  const numeric::Estimate e = numeric::estimate(model, data, eo);
  if (!o.json.empty()) reports::write_output(o.json, reports::estimate_json(e).dump(2) + "\n");
  if (o.json != "-") out << reports::estimate_text(e);
  return e.interest_estimated ? kOk : kNegative;
}

}  // namespace harmonid::cli
