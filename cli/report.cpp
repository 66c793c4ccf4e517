#include "cli/report.h"

#include <ostream>

#include "cli/common.h"
#include "numeric/checks.h"
#include "reports/latex.h"
#include "reports/output.h"
#include "reports/pdf.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

void write_latex_output(const std::string& path, const std::string& latex) {
  if (ends_with(path, ".tex"))
    reports::write_output(path, latex);
  else if (ends_with(path, ".pdf"))
    reports::write_output(path, reports::compile_pdf(latex, path));
  else
    throw InputError(Place{path, "", 0, 0}, "the report must be a .pdf or a .tex file");
}

void setup_report(CLI::App& app, ReportOptions& o) {
  CLI::App* cmd = app.add_subcommand("report", "Write the derivation report (PDF or LaTeX)");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  add_model_options(cmd, o.fix, o.set, o.seed);
  cmd->add_option("--lang", o.lang, "Language of the report: en or ru");
  cmd->add_flag("--explain", o.explain, "Add the teaching text between the steps");
  cmd->add_option("-o,--output", o.output, "REPORT.pdf or REPORT.tex")->required();
}

int run_report(const ReportOptions& o, std::ostream& out) {
  const reports::Lang lang = reports::parse_lang(o.lang);
  if (!ends_with(o.output, ".tex") && !ends_with(o.output, ".pdf"))
    throw InputError(Place{o.output, "", 0, 0}, "the report must be a .pdf or a .tex file");
  const symbolic::Model model = load_model(o.model);
  symbolic::AnalysisOptions ao;
  ao.fix = parse_assignments(o.fix, "--fix");
  ao.seed = o.seed;
  const auto set = parse_assignments(o.set, "--set");
  check_constants(model, set);
  const symbolic::Analysis a = symbolic::analyze(model, ao);
  std::optional<numeric::NumericChecks> checks;
  try {
    checks = numeric::check_analysis(a, model.constant_values(set), o.seed);
  } catch (const InputError&) {
    // Constants without values: the report says what was derived, without the numeric part.
  }
  reports::LatexOptions lo;
  lo.lang = lang;
  lo.explain = o.explain;
  write_latex_output(o.output, reports::analysis_latex(a, checks ? &*checks : nullptr, lo));
  out << "Wrote " << o.output << "\n";
  return checks && !checks->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
