#include "cli/analyze.h"

#include <ostream>

#include "cli/common.h"
#include "numeric/checks.h"
#include "reports/json.h"
#include "reports/output.h"
#include "reports/text.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

void setup_analyze(CLI::App& app, AnalyzeOptions& o) {
  CLI::App* cmd = app.add_subcommand("analyze", "Symbolic identifiability analysis of a model");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  cmd->add_option("--fix", o.fix, "Give a fixed angle a value in degrees: NAME=DEG")->allow_extra_args(false);
  cmd->add_option("--set", o.set, "Override a constant's value: NAME=VALUE")->allow_extra_args(false);
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
  cmd->add_option("--seed", o.seed, "Seed of the random witness points and numeric checks");
  cmd->add_flag("--no-checks", o.no_checks, "Skip the numeric confirmation");
}

int run_analyze(const AnalyzeOptions& o, std::ostream& out) {
  const symbolic::Model model = load_model(o.model);
  symbolic::AnalysisOptions ao;
  ao.fix = parse_assignments(o.fix, "--fix");
  ao.seed = o.seed;
  const auto set = parse_assignments(o.set, "--set");
  check_constants(model, set);
  const symbolic::Analysis a = symbolic::analyze(model, ao);

  std::optional<numeric::NumericChecks> checks;
  std::string skipped;
  if (!o.no_checks) {
    try {
      checks = numeric::check_analysis(a, model.constant_values(set), o.seed);
    } catch (const InputError& e) {
      skipped = std::string("not checked numerically: ") + e.what();
    }
  }
  const numeric::NumericChecks* c = checks ? &*checks : nullptr;
  if (!o.json.empty()) reports::write_output(o.json, reports::analysis_json(a, c).dump(2) + "\n");
  if (o.json != "-") {
    out << reports::analysis_text(a, c);
    if (!skipped.empty()) out << skipped << "\n";
  }
  return c && !c->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
