#include "cli/analyze.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/claims.h"
#include "reports/claims.h"
#include "reports/json.h"
#include "reports/latex.h"
#include "reports/pdf.h"
#include "reports/output.h"
#include "reports/text.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

void setup_analyze(CLI::App& app, AnalyzeOptions& o) {
  CLI::App* cmd = app.add_subcommand("analyze", "Symbolic identifiability analysis of a model");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  add_model_options(cmd, o.fix, o.set, o.seed);
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
  cmd->add_option("--latex", o.latex, "Write the analysis as a LaTeX document");
  cmd->add_option("--pdf", o.pdf, "Write the analysis as a PDF (through TeX)");
  cmd->add_option("--lang", o.lang, "Language of --latex and --pdf: en or ru");
  cmd->add_flag("--no-checks", o.no_checks, "Skip the numeric confirmation");
}

int run_analyze(const AnalyzeOptions& o, std::ostream& out) {
  const reports::Lang lang = reports::parse_lang(o.lang);
  const symbolic::Model model = load_model(o.model);
  symbolic::AnalysisOptions ao;
  ao.fix = parse_assignments(o.fix, "--fix");
  ao.seed = o.seed;
  const auto set = parse_assignments(o.set, "--set");
  model.check_overrides(set);
  ao.set = set;
  const symbolic::Analysis a = symbolic::analyze(model, ao);

  // The numeric checks and the source's claims, each checked against the results (they need
  // the constants' values).
  const numeric::AnalysisConfirmation confirmation = numeric::confirm_analysis(a, set, o.seed, !o.no_checks);
  const numeric::NumericChecks* c = confirmation.checks ? &*confirmation.checks : nullptr;
  const std::optional<numeric::ClaimChecks>& claims = confirmation.claims;
  if (!o.json.empty()) reports::write_output(o.json, reports::analyze_json(a, confirmation).dump(2) + "\n");
  if (!o.latex.empty() || !o.pdf.empty()) {
    reports::LatexOptions lo;
    lo.lang = lang;
    if (claims) lo.claims = &*claims;
    const std::string latex = reports::analysis_latex(a, c, lo);
    if (!o.latex.empty()) reports::write_output(o.latex, latex);
    if (!o.pdf.empty()) reports::write_output(o.pdf, reports::compile_pdf(latex, o.pdf));
  }
  if (o.json != "-") {
    out << reports::analysis_text(a, c);
    if (!confirmation.checks_skipped.empty()) out << confirmation.checks_skipped << "\n";
    if (claims) out << reports::claims_text(model, *claims);
    if (!confirmation.claims_skipped.empty()) out << confirmation.claims_skipped << "\n";
  }
  return c && !c->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
