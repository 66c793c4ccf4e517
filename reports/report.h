// The derivation report (`harmonid report`): the analysis as LaTeX with the numeric part of
// numeric/report_study.h (checks, aliasing of equally spaced values, optimal programs), and
// its output as LaTeX or PDF.
#pragma once

#include <string>

#include "numeric/report_study.h"
#include "reports/language.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

/// The report's LaTeX: `a` with the checks, rules and programs of `study`, its worked
/// calibration when it has one, and with `exercises` the appendix of exercises.
std::string report_latex(const symbolic::Analysis& a, const numeric::ReportStudy& study, Lang lang,
                         bool explain, bool exercises = false);

/// Writes `latex` to `path` as it is (.tex) or compiled through TeX (.pdf); InputError for
/// any other name.
void write_report(const std::string& path, const std::string& latex);

/// Throws InputError (place: `path`) unless `path` names a report write_report can write
/// (.tex or .pdf), so a command says so before the work.
void check_report_path(const std::string& path);

}  // namespace harmonid::reports
