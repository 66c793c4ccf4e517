// The position table of a program, as the calibration tables of the textbooks give it: at
// each position the model's quantities (the Earth rate and gravity along the input axis,
// an instrument axis, ...; Model::quantities), the known term of each channel, and the
// parameters whose regressors are non-zero there, i.e. which errors the position excites.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "symbolic/analysis.h"

namespace harmonid::numeric {

struct PositionTable {
  struct Row {
    std::vector<double> degrees;  ///< the program angles, Problem::program order
    std::size_t repeats = 1;      ///< measurements of the position in the program
    std::vector<std::vector<double>> quantities;  ///< per Model::quantities, its entries
    std::vector<double> known;    ///< per channel
    std::vector<bool> excited;    ///< per parameter: a non-zero regressor in some channel
  };
  std::vector<Row> rows;           ///< distinct positions, in the program's order
  std::vector<bool> never_excited; ///< per parameter: zero at every position of the program
};

/// The table of `positions_deg` (one entry per measurement, program angles in degrees;
/// repeats are merged), with the constants' values and the degrees of the fixed angles the
/// analysis leaves symbolic. A regressor counts as zero within the bound of its rounding
/// (Evaluator::matrix). Throws std::invalid_argument for a position of the wrong size.
PositionTable position_table(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                             const std::vector<std::vector<double>>& positions_deg,
                             const std::map<std::string, double>& free_fixed_deg = {});

}  // namespace harmonid::numeric
