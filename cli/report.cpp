#include "cli/report.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "cli/common.h"
#include "numeric/criteria.h"
#include "numeric/report_study.h"
#include "numeric/truth.h"
#include "reports/language.h"
#include "reports/report.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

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
  cmd->add_option("--resolution", o.resolution,
                  "Refine the programs off the candidates and round their angles to multiples of DEG degrees "
                  "(default 0.01; 0: the programs on the candidates)");
  cmd->add_flag("!--no-programs", o.programs, "Leave out the optimal-programs section");
  cmd->add_flag("--exercises", o.exercises, "Add an appendix of exercises with their answers");
}


int run_report(const ReportOptions& o, std::ostream& out) {
  const reports::Lang lang = reports::parse_lang(o.lang);
  reports::check_report_path(o.output);
  numeric::check_resolution(o.resolution, fmt::format("--resolution {}", o.resolution));
  const std::string model_file = resolve_model(o.model);
  const symbolic::Model model = load_model(model_file);
  symbolic::AnalysisOptions ao;
  ao.fix = parse_assignments(o.fix, "--fix");
  ao.seed = o.seed;
  const auto set = parse_assignments(o.set, "--set");
  model.check_overrides(set);
  ao.set = set;
  const symbolic::Analysis a = symbolic::analyze(model, ao);
  numeric::ReportStudyOptions so;
  so.criteria.clear();
  for (const auto& c : o.criteria) so.criteria.push_back(numeric::parse_criterion(c));
  so.compare = numeric::parse_criterion(o.compare);
  so.step_deg = o.step;
  so.starts = o.starts;
  so.seed = o.seed;
  so.resolution_deg = o.resolution;
  so.programs = o.programs;
  so.truth_file = numeric::truth_file_beside(model_file);
  const numeric::ReportStudy study = numeric::report_study(model, a, ao.fix, set, so);
  reports::write_report(o.output, reports::report_latex(a, study, lang, o.explain, o.exercises));
  out << "Wrote " << o.output << "\n";
  return study.checks && !study.checks->all_passed() ? kInternal : kOk;
}

}  // namespace harmonid::cli
