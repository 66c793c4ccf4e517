// PDF through a real TeX engine: pdflatex, as many passes as the references and long tables
// need (the first on the source without its pictures, see pdf.cpp), run non-interactively in
// a fresh temporary directory with shell escape off and file access restricted to that
// directory (openin_any = openout_any = p), with a time limit.
#pragma once

#include <string>

namespace harmonid::reports {

/// Whether a TeX engine is installed.
bool tex_available();

/// Compiles `latex` and returns the PDF's bytes. Throws InputError (naming `target`) when
/// no engine is installed or TeX fails; the message quotes the relevant log lines.
std::string compile_pdf(const std::string& latex, const std::string& target);

}  // namespace harmonid::reports
