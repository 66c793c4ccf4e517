// Small formatting helpers shared by the text, JSON and LaTeX renderers.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "numeric/checks.h"
#include "symbolic/analysis.h"

namespace harmonid::reports {

/// How a term coef*factor is written: the coefficient's printer, the product sign and the
/// parentheses around a sum.
struct TermStyle {
  std::function<std::string(const GiNaC::ex&)> print;
  std::string mul = "*";
  std::string open = "(", close = ")";
};
/// The model language's style.
const TermStyle& model_style();

/// coef*factor as a term: 1*x is x, -1*x is -x, a sum is parenthesized; an empty factor
/// leaves the coefficient alone.
std::string term_text(const GiNaC::ex& coef, const std::string& factor, const TermStyle& style);
/// Adds a term to a sum: "s + t", or "s - u" for a term "-u".
void append_term(std::string& sum, const std::string& term);

/// "w0 - U_N*cos(A)*gP": a combination written in the model language.
std::string combination_text(const symbolic::Model& m, const symbolic::Combination& c);

/// Names of the program angles, in Problem::program order.
std::vector<std::string> program_angle_names(const symbolic::Analysis& a);

/// A number of degrees: integral values without a fraction, others to 1e-9.
double clean_degrees(double d);
std::string degrees_text(double d);

/// The texts joined by ", ".
std::string list_text(const std::vector<std::string>& v);

/// The texts joined by ", ", the last two by `last`: "a, b and c".
std::string and_list(const std::vector<std::string>& v, const std::string& last = " and ");

/// A figure to 6 significant digits ("-" for NaN), for the plain-text tables.
std::string short_number(double v);

/// "1, sin(alpha1), cos(alpha1)".
std::string harmonics_text(const std::vector<int>& hs, const std::string& angle);

/// A list of parameter names.
std::string names_text(const symbolic::Model& m, const std::vector<std::size_t>& qs);

/// A grid size in program-angle order: "2 x 3".
std::string grid_size_text(const std::vector<int>& sizes, const std::string& times = " x ");

/// Why a grid size is short (plain English, for the text and the JSON): "4 positions x 3
/// channels give at most 12 of the 15 directions", or that this is not proved.
std::string shortfall_text(const symbolic::Analysis& a, const symbolic::GridShortfall& s);

/// The Pareto set in one line: "2 x 3 or 3 x 2; 2 x 2 is not enough: ...; 1 x 3 is not
/// enough: ..." (each distinct size one value smaller, with its reason).
std::string minimal_grids_text(const symbolic::Analysis& a);

}  // namespace harmonid::reports
