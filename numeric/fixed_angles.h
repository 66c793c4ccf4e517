// The analysis that programs are designed for: every fixed angle at a value. An angle the
// caller gives no value takes the first of its invariance values (symbolic/invariance.h),
// at which every parameter of interest is identifiable, so that a design or a report's
// programs need no value the analysis can choose itself.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "symbolic/analysis.h"
#include "symbolic/model.h"

namespace harmonid::numeric {

struct FixedAngleAnalysis {
  symbolic::Analysis analysis;             ///< with every fixed angle at a value
  std::vector<std::string> by_invariance;  ///< the angles that took their first invariance value
};

/// The analysis of `m` with every fixed angle given a value: from `fix` (degrees), else the
/// first invariance value of the angle. `with_fix`, when given, is the analysis already made
/// with `fix` (its invariance values are used). Throws InputError when a fixed angle has no
/// such value.
FixedAngleAnalysis analysis_with_fixed_angles(const symbolic::Model& m, std::map<std::string, double> fix,
                                              const symbolic::Analysis* with_fix = nullptr);

}  // namespace harmonid::numeric
