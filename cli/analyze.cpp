#include "cli/analyze.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/checks.h"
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
  // The source's claims, each checked against the results (they need the constants' values).
  std::optional<numeric::ClaimChecks> claims;
  std::string claims_skipped;
  if (!model.claims.empty()) {
    try {
      claims = numeric::check_claims(a, model.constant_values(set), o.seed);
    } catch (const InputError& e) {
      claims_skipped = std::string("claims not checked: ") + e.what();
    }
  }
  const numeric::NumericChecks* c = checks ? &*checks : nullptr;
  if (!o.json.empty()) {
    nlohmann::json j = reports::analysis_json(a, c);
    if (!skipped.empty()) j["numeric_checks_skipped"] = skipped;
    if (claims) j["claims"] = reports::claims_json(model, *claims);
    if (!claims_skipped.empty()) j["claims_skipped"] = claims_skipped;
    reports::write_output(o.json, j.dump(2) + "\n");
  }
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
    if (!skipped.empty()) out << skipped << "\n";
    if (claims) out << reports::claims_text(model, *claims);
    if (!claims_skipped.empty()) out << claims_skipped << "\n";
  }
  return c && !c->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
