// The notes of the analysis (what an exact step could not decide, symbolic/note.h) as
// sentences in each language: plain text with the model's syntax for the text output and
// JSON, LaTeX with typeset factors for the reports.
#pragma once

#include <functional>
#include <string>

#include <ginac/ginac.h>

#include "reports/language.h"
#include "symbolic/model.h"
#include "symbolic/note.h"

namespace harmonid::reports {

/// The note in `lang`, factors in the model's syntax (English for the text output and JSON).
std::string note_text(Lang lang, const symbolic::Note& n, const symbolic::Model& m);

/// The note in `lang` as LaTeX text: `math` typesets a factor and `param` a parameter
/// (both without dollars), `quantity` the opaque quantity's model text.
std::string note_tex(Lang lang, const symbolic::Note& n, const std::function<std::string(const GiNaC::ex&)>& math,
                     const std::function<std::string(std::size_t)>& param,
                     const std::function<std::string(const std::string&)>& quantity);

}  // namespace harmonid::reports
