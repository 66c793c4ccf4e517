// The report's optimal-programs section, typeset from the numeric layer's program study
// (numeric::program_study): the programs of each criterion with the standard deviations of
// the parameters of interest and their certified efficiency bounds, and the comparative
// study of optimal grids, best free programs and equally spaced grids against the number of
// positions, as plots (reports/plot.h) and a table. Nothing is recomputed here.
#pragma once

#include "numeric/design.h"
#include "numeric/positions.h"
#include "numeric/report_study.h"
#include "reports/latex.h"
#include "reports/plot.h"

namespace harmonid::reports {

LatexSection programs_section(const numeric::ProgramStudy& study, const LatexOptions& options);

/// The comparative study's plots: each parameter of interest's standard deviation against the
/// number of positions for the optimal grids, the best free programs and the two equally
/// spaced grids; one grid of plots per figure.
std::vector<PlotGrid> study_plots(const numeric::ProgramStudy& study, const LatexOptions& options);

/// The position table of the program the report recommends (numeric::ReportStudy::positions):
/// each position's quantities (Model::quantities) and the parameters it excites.
LatexSection positions_section(const numeric::ProgramStudy& study, const numeric::PositionTable& table, bool of_grid,
                               const LatexOptions& options);

/// The section when the programs could not be computed, with the reason.
LatexSection programs_unavailable(const std::string& reason, const LatexOptions& options);
/// The same when the programs need a value of these fixed angles (ReportStudy::programs_need_fix).
LatexSection programs_need_fix(const symbolic::Model& m, const std::vector<numeric::ReportStudy::NeedsFix>& angles,
                               const LatexOptions& options);

}  // namespace harmonid::reports
