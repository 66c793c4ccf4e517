// The report's reference list and its citations of the source: the model's `references:`
// (the source first), or, when the file gives none, its `source:` text as the one entry.
#pragma once

#include <string>

#include "reports/language.h"
#include "symbolic/model.h"

namespace harmonid::reports {

/// Whether the model has a reference list (references, or at least a source).
bool has_references(const symbolic::Model& m);

/// "~\cite{ref1}", the source as cited in running text; empty without a reference list.
std::string cite_source(const symbolic::Model& m);

/// "\cite[where]{ref1}": a place in the source (escaped text) as cited; the place alone
/// without a reference list.
std::string cite_source_at(const symbolic::Model& m, const std::string& where_tex);

/// The thebibliography environment of the model's references in the report's language;
/// empty without a reference list.
std::string references_latex(const symbolic::Model& m, Lang lang);

}  // namespace harmonid::reports
