#include "cli/verify.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/least_squares.h"
#include "numeric/program.h"
#include "numeric/verify.h"
#include "reports/output.h"
#include "reports/verify.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

void setup_verify(CLI::App& app, VerifyOptions& o) {
  CLI::App* cmd = app.add_subcommand("verify",
                                     "Check a measurement program: rank, identifiability, "
                                     "standard deviations, aliasing");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  cmd->add_option("--program", o.program, "The program CSV (positions, repeat)")->required();
  cmd->add_option("--fix", o.fix, "Give a fixed angle a value in degrees: NAME=DEG")
      ->allow_extra_args(false);
  cmd->add_option("--set", o.set, "Override a constant's value: NAME=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
}

int run_verify(const VerifyOptions& o, std::ostream& out) {
  const symbolic::Model model = load_model(o.model);
  const auto fix = parse_assignments(o.fix, "--fix");
  const auto set = parse_assignments(o.set, "--set");
  model.check_overrides(set);
  const numeric::Program program = numeric::read_program_csv(o.program, model);
  symbolic::AnalysisOptions ao;
  ao.fix = numeric::fixed_angle_values(model, program, fix);
  const symbolic::Analysis a = symbolic::analyze(model, ao);
  const numeric::Verification v = numeric::verify_program(a, program, model.constant_values(set));
  if (!o.json.empty()) reports::write_output(o.json, reports::verify_json(v).dump(2) + "\n");
  if (o.json != "-") out << reports::verify_text(v);
  return v.interest_identifiable ? kOk : kNegative;
}

}  // namespace harmonid::cli
