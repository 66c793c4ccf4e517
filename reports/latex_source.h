// The measurement equation as the user wrote it, typeset: `H*hcat(Hw, Hg)*vcat(w, gamma) + UB`
// becomes  H [Hw | Hg] [w; gamma] + U_B  in the paper's block-matrix form. Only the
// shape of the text is read here; its values come from the symbolic layer.
#pragma once

#include <set>
#include <string>

#include "reports/latex_math.h"

namespace harmonid::reports {

struct SourceNames {
  TexNames symbols;               ///< angles, constants, parameters
  std::set<std::string> vectors;  ///< parameter groups: bold
  std::set<std::string> matrices; ///< matrix definitions: bold upright
  std::set<std::string> scalars;  ///< scalar definitions
};

/// A name as the reports typeset it: greek names as greek letters, matrices bold.
std::string source_name(const std::string& name, const SourceNames& names);

/// The expression text as LaTeX math; text that does not parse is set verbatim (escaped).
std::string latex_source(const std::string& text, const SourceNames& names);

}  // namespace harmonid::reports
