// Typesetting for LaTeX: expressions in the paper's notation (\sin 2\alpha_2, \frac12,
// symbols from the model's `latex` keys), and escaping of every string a model file
// supplies, so that no name can inject TeX commands.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

#include "symbolic/model.h"

namespace harmonid::reports {

/// Symbol name -> LaTeX, from a model's angles, constants and parameters (`latex` keys,
/// vetted by safe_latex_math; a name without one is typeset upright).
using TexNames = std::map<std::string, std::string>;
TexNames tex_names(const symbolic::Model& m);

/// An expression as LaTeX math (without $...$).
std::string latex_math(const GiNaC::ex& e, const TexNames& names);

/// Text escaped for LaTeX's text mode: \ { } $ & # ^ _ % ~ and control characters.
std::string escape_text(const std::string& s);

/// A name as math, upright: `w0` -> \mathrm{w0}.
std::string name_math(const std::string& s);

/// A name typeset as a symbol: `alpha1` -> \alpha_{1}, `U_N` -> U_{N}, `w0` -> w_{0}, `F` -> F;
/// anything else upright.
std::string auto_math(const std::string& name);

/// The user's LaTeX for a symbol if it is plainly math (letters, digits, _ ^ { } ' and a
/// whitelist of symbol commands such as \alpha, \omega, \varepsilon, \mathrm, \bar, \hat),
/// with balanced braces; otherwise empty, and the caller falls back to name_math.
std::string safe_latex_math(const std::string& tex);

}  // namespace harmonid::reports
