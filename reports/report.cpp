#include "reports/report.h"

#include "reports/latex.h"
#include "reports/latex_programs.h"
#include "reports/latex_worked.h"
#include "reports/output.h"
#include "reports/pdf.h"
#include "symbolic/errors.h"

namespace harmonid::reports {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

std::string report_latex(const symbolic::Analysis& a, const numeric::ReportStudy& study, Lang lang,
                         bool explain, bool exercises) {
  LatexOptions lo;
  lo.lang = lang;
  lo.explain = explain;
  lo.set = study.set;
  if (study.claims) lo.claims = &*study.claims;
  if (study.spacing) {
    lo.spacing = &*study.spacing;
    lo.spacing_fixed_deg = study.spacing_fixed_deg;
  }
  if (study.study) {
    lo.extra.push_back(programs_section(*study.study, lo));
    if (study.positions && !study.study->criteria.empty())
      lo.extra.push_back(positions_section(*study.study, *study.positions, study.positions_of_grid, lo));
  }
  else if (!study.programs_unavailable.empty())
    lo.extra.push_back(programs_unavailable(study.programs_unavailable, lo));
  else if (!study.programs_need_fix.empty())
    lo.extra.push_back(programs_need_fix(*a.model, study.programs_need_fix, lo));
  if (study.worked) lo.extra.push_back(worked_section(*a.model, *study.worked, lo));
  if (exercises)
    if (auto e = exercises_section(a, study, lo)) lo.appendix.push_back(std::move(*e));
  return analysis_latex(a, study.checks ? &*study.checks : nullptr, lo);
}

void check_report_path(const std::string& path) {
  if (!ends_with(path, ".tex") && !ends_with(path, ".pdf"))
    throw InputError(Place{path, "", 0, 0}, "the report must be a .pdf or a .tex file");
}

void write_report(const std::string& path, const std::string& latex) {
  check_report_path(path);
  if (ends_with(path, ".tex"))
    write_output(path, latex);
  else
    write_output(path, compile_pdf(latex, path));
}

}  // namespace harmonid::reports
