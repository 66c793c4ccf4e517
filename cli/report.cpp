#include "cli/report.h"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <optional>
#include <ostream>

#include "cli/common.h"
#include "numeric/aliasing.h"
#include "numeric/checks.h"
#include "numeric/claims.h"
#include "numeric/design.h"
#include "numeric/evaluator.h"
#include "reports/latex.h"
#include "reports/latex_programs.h"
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
  cmd->add_option("--criteria", o.criteria, "Criteria of the optimal-programs tables (default D,Ds)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--compare", o.compare, "Criterion of the comparative study (default Ds)");
  cmd->add_option("--step", o.step, "Angular step of the candidate positions, degrees (default 2, coarser when the candidates would be too many)");
  cmd->add_option("--starts", o.starts, "Random starts of the exchange algorithms (default 8)");
  cmd->add_flag("!--no-programs", o.programs, "Leave out the optimal-programs section");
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
  lo.set = set;
  lo.lang = lang;
  lo.explain = o.explain;
  // The source's claims with their verdicts: a section of their own.
  std::optional<numeric::ClaimChecks> claims;
  if (!model.claims.empty()) {
    try {
      claims = numeric::check_claims(a, model.constant_values(set), o.seed);
      lo.claims = &*claims;
    } catch (const InputError&) {
      // Constants without values: the claims need them, as the numeric part does.
    }
  }

  // The numeric layer's part: aliasing of equally spaced values and the optimal programs,
  // with every fixed angle at its value (given, or the first invariance value). A model
  // whose constants lack values, or whose fixed angle has no such value, gets neither.
  std::vector<numeric::EqualSpacingRule> spacing;
  std::optional<symbolic::Analysis> fixed;
  std::optional<numeric::ProgramStudy> study;
  std::vector<std::string> by_invariance;
  numeric::StudyRequest request;
  request.criteria.clear();
  for (const auto& c : o.criteria) request.criteria.push_back(numeric::parse_criterion(c));
  if (request.criteria.empty()) throw InputError(Place{"", "--criteria", 0, 0}, "give at least one criterion");
  request.compare = numeric::parse_criterion(o.compare);
  request.step_deg = o.step;
  if (o.starts < 0 || o.starts > 1000)
    throw InputError(Place{"", fmt::format("--starts {}", o.starts), 0, 0}, "expected 0 to 1000 random starts");
  request.exchange.starts = o.starts;
  request.exchange.seed = o.seed;
  if (checks && !a.problem.program.empty()) {
    try {
      fixed = analysis_with_fixed_angles(model, ao.fix, by_invariance, &a);
    } catch (const InputError&) {
      fixed.reset();
    }
  }
  if (fixed) {
    const auto constants = model.constant_values(set);
    // The angles the analysis leaves symbolic, at the values the programs use.
    std::map<std::string, double> free_fixed;
    for (std::size_t j : a.problem.free_fixed) free_fixed[model.angles[j].name] = fixed->problem.fixed.at(j).degrees;
    const numeric::Evaluator ev(a.problem, constants, free_fixed);
    std::vector<double> noise;
    for (const auto& ch : model.channels) noise.push_back(ch.noise && *ch.noise > 0 ? *ch.noise : 1.0);
    spacing = numeric::equal_spacing_rules(a, ev, noise);
    lo.spacing = &spacing;
    lo.spacing_fixed_deg = free_fixed;
    if (o.programs) {
      if (!(o.step >= 0) || o.step > 360)
        throw InputError(Place{"", fmt::format("--step {}", o.step), 0, 0}, "the step must be positive");
      try {
        study = numeric::program_study(*fixed, constants, request);
        study->compare_setup.fixed_by_invariance = by_invariance;
        lo.extra.push_back(reports::programs_section(*study, lo));
      } catch (const InputError& e) {
        // Said in the report, not hidden: e.g. a candidate set too large for an explicit --step.
        if (o.step > 0) throw;
        lo.extra.push_back(reports::programs_unavailable(e.what(), lo));
      }
    }
  }
  write_latex_output(o.output, reports::analysis_latex(a, checks ? &*checks : nullptr, lo));
  out << "Wrote " << o.output << "\n";
  return checks && !checks->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
