// The report's teaching material, typeset from the numeric layer's results: the worked
// calibration (numeric/worked_calibration.h: one simulated run with its estimates and
// residuals, and the bias the invariance avoids), and the appendix of exercises whose
// answers the analysis gives for the model (`report --exercises`). Nothing is recomputed
// here.
#pragma once

#include <optional>

#include "numeric/report_study.h"
#include "numeric/worked_calibration.h"
#include "reports/latex.h"

namespace harmonid::reports {

LatexSection worked_section(const symbolic::Model& model, const numeric::WorkedCalibration& w,
                            const LatexOptions& options);

/// The exercises with their answers; none when the analysis answers no exercise for the
/// model.
std::optional<LatexSection> exercises_section(const symbolic::Analysis& a, const numeric::ReportStudy& study,
                                              const LatexOptions& options);

}  // namespace harmonid::reports
