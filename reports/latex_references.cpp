#include "reports/latex_references.h"

#include <cctype>

#include "reports/latex_math.h"

namespace harmonid::reports {

namespace {

const char* kSourceKey = "ref1";

const std::string& in_language(Lang lang, const std::string& en, const std::string& ru) {
  return lang == Lang::Ru && !ru.empty() ? ru : en;
}

// A field closed by a full stop, unless it already ends with punctuation.
std::string sentence(const std::string& s) {
  if (s.empty()) return s;
  const char last = s.back();
  return s + (last == '.' || last == '?' || last == '!' ? "" : ".");
}

}  // namespace

bool has_references(const symbolic::Model& m) { return !m.references.empty() || !m.source.empty(); }

std::string cite_source(const symbolic::Model& m) {
  return has_references(m) ? std::string("~\\cite{") + kSourceKey + "}" : "";
}

std::string cite_source_at(const symbolic::Model& m, const std::string& where_tex) {
  if (!has_references(m)) return where_tex;
  return "\\cite[{" + where_tex + "}]{" + kSourceKey + "}";
}

std::string references_latex(const symbolic::Model& m, Lang lang) {
  if (!has_references(m)) return "";
  std::string s = "\\begin{thebibliography}{9}\n";
  if (m.references.empty()) {
    s += std::string("\\bibitem{") + kSourceKey + "} " +
         escape_text(sentence(in_language(lang, m.source, m.source_ru))) + "\n";
  }
  for (std::size_t i = 0; i < m.references.size(); ++i) {
    const symbolic::Reference& r = m.references[i];
    // Authors. \emph{Title}. Where, year.  (Russian: Авторы. Название // Где. --- год.)
    // The Russian style sets the title off by "//" instead of a full stop.
    const std::string& title = in_language(lang, r.title, r.title_ru);
    std::string item = escape_text(sentence(in_language(lang, r.authors, r.authors_ru))) + " \\emph{" +
                       escape_text(lang == Lang::Ru && !r.where.empty() ? title : sentence(title)) + "}";
    const std::string& where = in_language(lang, r.where, r.where_ru);
    std::string tail;
    if (lang == Lang::Ru) {
      if (!where.empty()) tail += " // " + escape_text(sentence(where));
      if (!r.year.empty()) tail += " --- " + r.year + ".";
    } else {
      if (!where.empty()) tail += " " + escape_text(where) + (r.year.empty() ? "." : ",");
      if (!r.year.empty()) tail += " " + r.year + ".";
    }
    s += "\\bibitem{ref" + std::to_string(i + 1) + "} " + item + tail + "\n";
  }
  return s + "\\end{thebibliography}\n";
}

}  // namespace harmonid::reports
