// Numeric companions of `linearize: true` (symbolic/linearize.h), at random positions of
// the stand and the constants' values:
//  - the regressors of the expansion equal the derivatives of the exact measurement at
//    x = 0, by central differences  (f(h e_p) - f(-h e_p)) / 2h,  h = 1e-5 (at the first 8
//    positions);
//  - the size of what the expansion drops: with every parameter at +-its `typical`
//    magnitude (random signs), max over the positions of |exact - linear| beside
//    max |linear - f(0)| (the parameters' own contribution) and the channel's noise.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "symbolic/model.h"

namespace harmonid::numeric {

struct DroppedTerms {
  std::string channel;
  double max_dropped = 0;      ///< max |exact - linear| at the typical magnitudes
  double max_linear = 0;       ///< max |linear - known term| at the same points
  std::optional<double> noise; ///< the channel's standard deviation, when given
};

struct LinearizationCheck {
  std::size_t points = 0;             ///< positions for the dropped terms
  std::size_t derivative_points = 0;  ///< positions for the central differences
  double derivative_error = 0;  ///< max |central difference - regressor| / (1 + scale)
  bool derivatives_agree = false;
  std::vector<DroppedTerms> dropped;   ///< empty when no parameter has a typical value
  std::vector<std::string> untypical;  ///< parameters without a typical value (taken as 0)
};

/// `fixed_deg` gives every fixed angle its value in degrees; a fixed angle missing from it
/// is drawn at random like the program angles. Requires model.linearize.
LinearizationCheck check_linearization(const symbolic::Model& model,
                                       const std::map<std::string, double>& constants,
                                       const std::map<std::string, double>& fixed_deg,
                                       unsigned seed = 1, std::size_t points = 64);

}  // namespace harmonid::numeric
