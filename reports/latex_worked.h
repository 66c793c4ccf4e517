// The report's worked calibration, typeset from the numeric layer's results
// (numeric/worked_calibration.h): one simulated run with its estimates and residuals, and
// the bias the invariance avoids. Nothing is recomputed here.
#pragma once

#include "numeric/worked_calibration.h"
#include "reports/latex.h"

namespace harmonid::reports {

LatexSection worked_section(const symbolic::Model& model, const numeric::WorkedCalibration& w,
                            const LatexOptions& options);

}  // namespace harmonid::reports
