// Small formatting helpers shared by the text, JSON and (later) LaTeX renderers.
#pragma once

#include <string>
#include <vector>

#include "numeric/checks.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

/// "w0 - U_N*cos(A)*gP": a combination written in the model language.
std::string combination_text(const symbolic::Model& m, const symbolic::Combination& c);

/// Names of the program angles, in Problem::program order.
std::vector<std::string> program_angle_names(const symbolic::Analysis& a);

/// A number of degrees: integral values without a fraction, others to 1e-9.
double clean_degrees(double d);
std::string degrees_text(double d);

/// "1, sin(alpha1), cos(alpha1)".
std::string harmonics_text(const std::vector<int>& hs, const std::string& angle);

/// A list of parameter names.
std::string names_text(const symbolic::Model& m, const std::vector<std::size_t>& qs);

}  // namespace harmonid::reports
