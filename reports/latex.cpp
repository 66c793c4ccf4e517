#include "reports/latex.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>

#include "reports/checks.h"
#include "reports/claims.h"
#include "reports/format.h"
#include "reports/latex_math.h"
#include "reports/latex_references.h"
#include "reports/latex_source.h"
#include "reports/latex_stand.h"
#include "reports/notes.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

using GiNaC::ex;

namespace {

std::string preamble(Lang lang) {
  std::string s = "\\documentclass[11pt,a4paper]{article}\n";
  s += lang == Lang::Ru ? "\\usepackage[T1,T2A]{fontenc}\n" : "\\usepackage[T1]{fontenc}\n";
  s += "\\usepackage[utf8]{inputenc}\n";
  s += lang == Lang::Ru ? "\\usepackage[english,russian]{babel}\n" : "\\usepackage[english]{babel}\n";
  s += R"(\usepackage{amsmath,amssymb}
\usepackage{array,booktabs,longtable}
\usepackage{graphicx}
\usepackage[a4paper,margin=24mm]{geometry}
\usepackage{tikz}
\usetikzlibrary{arrows.meta,plotmarks}
\allowdisplaybreaks
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.6em}
\setlength{\emergencystretch}{2em}
\newsavebox{\fitbox}
\newcommand{\fitmath}[1]{\sbox{\fitbox}{$\displaystyle #1$}%
  \ifdim\wd\fitbox>\linewidth\resizebox{\linewidth}{!}{\usebox{\fitbox}}\else\usebox{\fitbox}\fi}
\newcommand{\fiteq}[1]{\sbox{\fitbox}{$\displaystyle #1$}%
  \ifdim\wd\fitbox>\dimexpr\linewidth-4em\relax\resizebox{\dimexpr\linewidth-4em\relax}{!}{\usebox{\fitbox}}%
  \else\usebox{\fitbox}\fi}
\newenvironment{fit}{\par\centering}{\par}
)";
  return s;
}

class Writer {
 public:
  Writer(const symbolic::Analysis& a, const numeric::NumericChecks* checks, const LatexOptions& o)
      : a_(a), m_(*a.model), p_(a.problem), checks_(checks), o_(o), L_(o.lang), tex_(tex_names(m_)) {
    src_.symbols = tex_;
    for (const auto& g : m_.groups) src_.vectors.insert(g.name);
    for (const auto& d : m_.definitions) (d.value.is_scalar() ? src_.scalars : src_.matrices).insert(d.name);
    for (const auto& ch : m_.channels) src_.symbols[ch.name] = channel_tex(ch.name);
    try {
      values_ = m_.constant_values(o.set);
    } catch (const InputError&) {
      // A constant without a value: the table shows the values as written only.
    }
  }

  std::string document() {
    std::string s = preamble(L_);
    s += "\\begin{document}\n";
    s += "\\title{" + tr(L_, "title") + "\\\\[0.4em]\\large " +
         escape_text(m_.title.empty() ? m_.name : in_language(m_.title, m_.title_ru)) + "}\n";
    s += "\\author{harmonid}\n\\date{}\n\\maketitle\n";
    s += say(L_, "generated", escape_text(m_.name)) + "\n";
    if (!m_.source.empty())
      s += say(L_, "source", escape_text(in_language(m_.source, m_.source_ru)), cite_source(m_)) + "\n";
    s += "\n" + summary();
    s += model_section();
    s += regressor_section();
    s += modulation_section();
    s += block_section();
    s += identifiability_section();
    s += invariance_section();
    s += grid_section();
    for (const auto& e : o_.extra) s += "\\section{" + e.title + "}\n" + e.body + "\n";
    if (o_.claims) s += claims_latex(m_, *o_.claims, L_);
    s += checks_section();
    s += references_latex(m_, L_);
    if (!o_.appendix.empty()) s += "\\appendix\n";
    for (const auto& e : o_.appendix) s += "\\section{" + e.title + "}\n" + e.body + "\n";
    s += "\\end{document}\n";
    return s;
  }

 private:
  const symbolic::Analysis& a_;
  const symbolic::Model& m_;
  const symbolic::Problem& p_;
  const numeric::NumericChecks* checks_;
  const LatexOptions& o_;
  Lang L_;
  TexNames tex_;
  SourceNames src_;
  std::optional<std::map<std::string, double>> values_;  // the constants' numbers, when all have one

  // I_Y -> I_{Y}; other names as the symbol table has them.
  static std::string channel_tex(const std::string& n) {
    // A mounting copy (W_X@M=90): the written channel at the discrete angle's value.
    if (const auto at = n.find('@'); at != std::string::npos && n.find('=', at) != std::string::npos) {
      const auto eq = n.find('=', at);
      return channel_tex(n.substr(0, at)) + "\\big|_{" + name_math(n.substr(at + 1, eq - at - 1)) + "=" +
             name_math(n.substr(eq + 1)) + "^\\circ}";
    }
    const auto u = n.find('_');
    if (u != std::string::npos && u > 0 && u + 1 < n.size() && n.find('_', u + 1) == std::string::npos)
      return (u == 1 ? n.substr(0, 1) : name_math(n.substr(0, u))) + "_{" + name_math(n.substr(u + 1)) + "}";
    return name_math(n);
  }

  // A numbered display equation, scaled down to the line (less the number) where it is wider.
  static std::string numbered(const std::string& label, const std::string& body) {
    return "\\begin{equation}\\label{" + label + "}\\fiteq{" + body + "}\\end{equation}\n";
  }
  static std::string channel_label(std::size_t ch) { return "eq:channel" + std::to_string(ch + 1); }
  // The channels' equations as referred to in the text: "(1)", or "(1)--(3)".
  std::string model_ref() const {
    std::vector<std::size_t> written;
    for (std::size_t ch = 0; ch < m_.channels.size(); ++ch)
      if (!m_.channels[ch].mounting || m_.channels[ch].mounting->value == 0) written.push_back(ch);
    if (written.empty()) return "";
    std::string s = "\\eqref{" + channel_label(written.front()) + "}";
    if (written.size() > 1) s += "--\\eqref{" + channel_label(written.back()) + "}";
    return s;
  }

  std::string param(std::size_t q) const { return tex_.at(m_.parameters[q].name); }
  std::string angle(std::size_t j) const { return tex_.at(m_.angles[j].name); }
  std::string math(const ex& e) const { return latex_math(e, tex_); }
  std::string note_latex(const symbolic::Note& n) const {
    return note_tex(
        L_, n, [this](const ex& e) { return math(e); }, [this](std::size_t q) { return param(q); },
        [](const std::string& q) { return "\\texttt{" + escape_text(q) + "}"; });
  }
  // The model's own text as typeset, with the report's decimal sign.
  std::string source_tex(const std::string& text) const { return decimal_comma(L_, latex_source(text, src_)); }
  // A description of the model file in the report's language (the English one where the
  // file gives no Russian).
  const std::string& in_language(const std::string& en, const std::string& ru) const {
    return L_ == Lang::Ru && !ru.empty() ? ru : en;
  }
  // Between values in degrees in running math: ", " (Russian: "; ", the comma being decimal).
  const char* value_separator() const { return L_ == Lang::Ru ? ";\\ " : ", "; }
  // The column of a table's descriptions: one that breaks its lines, since a model's
  // descriptions may be of any length.
  std::string meaning_column(const char* width = "0.55") const {
    return std::string(">{\\raggedright\\arraybackslash}p{") + width + "\\linewidth}";
  }
  std::string degrees(double d) const { return decimal_comma(L_, degrees_text(d)); }
  // Values in degrees to two decimals, as a list inside math.
  std::string degree_list(const std::vector<double>& ds) const {
    std::string w;
    for (double d : ds) w += (w.empty() ? "" : number_separator(L_)) + decimal_comma(L_, fmt::format("{:.2f}", d));
    return w;
  }

  std::string param_list(const std::vector<std::size_t>& qs) const {
    std::string s;
    for (std::size_t q : qs) s += (s.empty() ? "" : ", ") + ("$" + param(q) + "$");
    return s.empty() ? tr(L_, "id.none") : s;
  }

  std::string angle_list(const std::vector<std::size_t>& js) const {
    std::string s;
    for (std::size_t i = 0; i < js.size(); ++i) {
      if (i) s += i + 1 == js.size() ? " " + tr(L_, "and") + " " : ", ";
      s += "$" + angle(js[i]) + "$";
    }
    return s;
  }

  std::string term(const ex& coef, const std::string& factor) const {
    const TermStyle style{[this](const ex& e) { return math(e); }, "\\,", "\\left(", "\\right)"};
    return term_text(coef, factor, style);
  }

  std::string linear_form(const symbolic::Combination& c) const {
    std::string s;
    for (const auto& [q, coef] : c.terms) append_term(s, term(coef, param(q)));
    return s;
  }

  std::string summary() const {
    const auto& id = a_.identifiability;
    std::size_t yes = 0;
    for (bool b : id.identifiable) yes += b ? 1 : 0;
    std::string s = "\\section*{" + tr(L_, "summary") + "}\n\\begin{itemize}\n";
    s += "\\item " + say(L_, a_.interest_identifiable ? "verdict.yes" : "verdict.no", yes, m_.parameters.size(),
                         noun(L_, "parameter.gen", m_.parameters.size()), noun(L_, "is identifiable", yes)) +
         "\n";
    s += "\\item " + say(L_, "id.rank", id.rank, m_.parameters.size()) + "\n";
    if (!id.combinations.empty()) {
      s += "\\item " + tr(L_, id.combinations.size() == 1 ? "id.combinations.one" : "id.combinations") + " ";
      for (std::size_t i = 0; i < id.combinations.size(); ++i)
        s += (i ? ", " : "") + ("$" + linear_form(id.combinations[i]) + "$");
      s += ".\n";
    }
    if (!id.degenerate_when.empty()) {
      std::string f;
      for (const auto& c : id.degenerate_when) f += (f.empty() ? "" : ", ") + ("$" + math(c.factor) + " \\neq 0$");
      s += "\\item " + f + ".\n";
    }
    for (const auto& v : a_.invariance) {
      if (v.generic || v.values.empty()) continue;
      std::string vals;
      for (const auto& x : v.values) vals += (vals.empty() ? "" : value_separator()) + degrees(x.degrees) + "^\\circ";
      s += "\\item " + say(L_, "inv.values", angle(v.angle), vals) + "\n";
    }
    if (!a_.grid.per_angle.empty()) {
      std::string g;
      for (const auto& mv : a_.grid.per_angle) {
        std::string one = say(L_, "grid.minimum", angle(mv.angle), mv.minimum,
                              noun(L_, "distinct value.gen", static_cast<unsigned>(mv.minimum)), "",
                              count(L_, "distinct value.gen", static_cast<unsigned>(mv.minimum), true));
        if (!one.empty() && one.back() == '.') one.pop_back();
        g += (g.empty() ? "" : "; ") + one;
      }
      g += ".";
      s += "\\item " + g + "\n";
      if (p_.program.size() > 1 && !a_.grid.minimal.empty())
        s += "\\item " + say(L_, "grid.summary", axes(), minimal_sizes()) + "\n";
    }
    s += "\\end{itemize}\n";
    return s;
  }

  // "\alpha_1 \times \alpha_2" and "2 \times 3".
  std::string axes() const {
    std::string s;
    for (std::size_t j : p_.program) s += (s.empty() ? "" : " \\times ") + angle(j);
    return "$" + s + "$";
  }
  static std::string size_tex(const std::vector<int>& n) { return grid_size_text(n, " \\times "); }
  std::string minimal_sizes() const {
    const auto& mg = a_.grid.minimal;
    std::string s;
    for (std::size_t i = 0; i < mg.size(); ++i)
      s += (i == 0 ? "" : i + 1 == mg.size() ? " " + tr(L_, "or") + " " : ", ") + "$" + size_tex(mg[i].sizes) + "$";
    return s;
  }
  // The program angles (program indices) in S, or not in S.
  std::string angles_of(const std::vector<std::size_t>& S, bool complement) const {
    std::vector<std::size_t> js;
    for (std::size_t jj = 0; jj < p_.program.size(); ++jj)
      if ((std::find(S.begin(), S.end(), jj) != S.end()) != complement) js.push_back(p_.program[jj]);
    return angle_list(js);
  }

  // Why a grid size is short, in the report's language.
  std::string shortfall_tex(const symbolic::GridShortfall& sf) const {
    using Proof = symbolic::GridShortfall::Proof;
    std::string block;
    if (sf.channels.size() != m_.channels.size()) {
      std::string c;
      for (std::size_t ch : sf.channels) c += (c.empty() ? "" : ", ") + ("$" + channel_tex(m_.channels[ch].name) + "$");
      block = say(L_, "grid.why.block", c);
    }
    switch (sf.proof) {
      case Proof::counting:
        if (sf.counted.size() == p_.program.size())
          return say(L_, "grid.why.positions", sf.combinations, sf.groups, sf.at_most, sf.needed) + block +
                 (sf.at_most < sf.combinations * sf.groups ? tr(L_, "grid.why.fewer") : "");
        return say(L_, "grid.why.combinations", sf.combinations, angles_of(sf.counted, false), sf.groups,
                   angles_of(sf.counted, true), sf.at_most, sf.needed) +
               block;
      case Proof::per_angle:
        return say(L_, "grid.why.per_angle", "$" + angle(p_.program[sf.angle]) + "$", sf.sizes[sf.angle], sf.lower_bound);
      case Proof::exact:
        if (sf.counted.size() == p_.program.size()) return say(L_, "grid.why.exact", sf.at_most, sf.needed) + block;
        return say(L_, "grid.why.exact_some", angles_of(sf.counted, false), sf.at_most, sf.needed) + block;
      case Proof::values:
        if (sf.groups > 0)
          return say(L_, "grid.why.values_grid", sf.combinations, sf.sizes[sf.angle], "$" + angle(p_.program[sf.angle]) + "$") +
                 (sf.groups == sf.combinations ? "" : say(L_, "grid.why.values_rest", sf.at_most, sf.needed));
        return say(L_, "grid.why.values", sf.sizes[sf.angle], "$" + angle(p_.program[sf.angle]) + "$", sf.combinations,
                   sf.at_most, sf.needed);
      case Proof::none:
        break;
    }
    return say(L_, "grid.why.none", sf.rank_seen, a_.identifiability.rank);
  }

  // Whether values (degrees, ascending) are equally spaced on the circle from 0 or from half a
  // step: such a witness is as well spread as values get.
  static bool circle_spaced(const std::vector<double>& ds) {
    if (ds.size() < 2) return false;
    const double step = 360.0 / static_cast<double>(ds.size());
    const double first = std::fmod(ds.front(), step);
    if (std::fabs(first) > 1e-9 && std::fabs(first - step / 2) > 1e-9) return false;
    for (std::size_t i = 1; i < ds.size(); ++i)
      if (std::fabs(ds[i] - ds[i - 1] - step) > 1e-9) return false;
    return true;
  }

  // A well-conditioned choice of `n` values of program angle jj: the best-conditioned minimal
  // grid with that many values of it (its witness has full exact rank too), with its values
  // and condition number; empty when no minimal grid has n values of the angle.
  std::string well_conditioned_tex(std::size_t jj, int n) const {
    const symbolic::MinimalGrid* best = nullptr;
    for (const auto& mg : a_.grid.minimal)
      if (jj < mg.sizes.size() && mg.sizes[jj] == n && mg.condition > 0 && jj < mg.witness.size() &&
          (!best || mg.condition < best->condition))
        best = &mg;
    if (!best || p_.program.size() < 2) return "";
    std::string values;
    for (std::size_t i = 0; i < best->witness.size() && i < p_.program.size(); ++i)
      values += (values.empty() ? "" : ", ") + ("$" + angle(p_.program[i]) + " \\in \\{" + degree_list(best->witness[i]) + "\\}$");
    return " " + say(L_, "grid.well_conditioned", size_tex(best->sizes), values,
                     numbers_tex(L_, fmt::format("{:.3g}", best->condition), true),
                     best->equally_spaced ? tr(L_, "grid.spaced") : "");
  }

  // The grid of the per-angle minima, and the Pareto set of all angles together.
  std::string joint_and_minimal() const {
    const auto& g = a_.grid;
    std::vector<int> minima;
    for (const auto& mv : g.per_angle) minima.push_back(mv.minimum);
    std::string s;
    if (g.joint)
      s += tr(L_, "grid.joint") + "\n";
    else if (g.joint_shortfall.proved())
      s += say(L_, "grid.joint_short", size_tex(minima), shortfall_tex(g.joint_shortfall)) + "\n";
    else
      s += tr(L_, "grid.joint_no") + "\n";
    if (p_.program.size() < 2 || g.minimal.empty()) return s;
    s += "\n" + say(L_, "grid.pareto", axes(), minimal_sizes()) + "\n\\begin{itemize}\n";
    for (const auto& mg : g.minimal) {
      std::string values;
      for (std::size_t jj = 0; jj < mg.witness.size() && jj < p_.program.size(); ++jj)
        values += (values.empty() ? "" : ", ") +
                  ("$" + angle(p_.program[jj]) + " \\in \\{" + degree_list(mg.witness[jj]) + "\\}$");
      s += "\\item " + say(L_, "grid.pareto_witness", size_tex(mg.sizes), mg.positions, a_.identifiability.rank, values);
      if (mg.equally_spaced) s += tr(L_, "grid.spaced");
      if (mg.condition > 0) s += say(L_, "grid.condition", numbers_tex(L_, fmt::format("{:.3g}", mg.condition), true));
      s += tr(L_, mg.smaller.empty() ? "grid.minimal_trivial"
                  : mg.proved_minimal ? "grid.minimal_proved"
                                      : "grid.minimal_unproved") +
           "\n";
    }
    s += "\\end{itemize}\n";
    std::vector<std::vector<int>> seen;
    std::string why;
    for (const auto& mg : g.minimal)
      for (const auto& sf : mg.smaller) {
        if (std::find(seen.begin(), seen.end(), sf.sizes) != seen.end()) continue;
        seen.push_back(sf.sizes);
        why += "\\item " + say(L_, sf.proved() ? "grid.not_enough" : "grid.falls_short", size_tex(sf.sizes),
                                shortfall_tex(sf)) + "\n";
      }
    if (!why.empty()) s += tr(L_, "grid.smaller_intro") + "\n\\begin{itemize}\n" + why + "\\end{itemize}\n";
    if (!g.search_complete) s += tr(L_, "grid.search_incomplete") + "\n";
    return s;
  }

  std::string model_section() const {
    std::string s = "\\section{" + tr(L_, "s.model") + "}\n";
    std::vector<std::size_t> fixed;
    for (std::size_t j = 0; j < m_.angles.size(); ++j)
      if (m_.angles[j].fixed) fixed.push_back(j);
    s += say(L_, "model.intro", angle_list(p_.program),
             fixed.empty() ? "" : say(L_, "model.fixed", angle_list(fixed), label(L_, "fixed angle", fixed.size())),
             label(L_, "program angle", p_.program.size())) +
         "\n";
    s += "\\begin{center}\\begin{tabular}{>{$}l<{$}" + meaning_column() + "}\\toprule\n\\text{" + tr(L_, "angle") + "} & " +
         tr(L_, "meaning") + "\\\\\\midrule\n";
    for (std::size_t j = 0; j < m_.angles.size(); ++j)
      s += angle(j) + " & " + escape_text(in_language(m_.angles[j].description, m_.angles[j].description_ru)) + "\\\\\n";
    s += "\\bottomrule\\end{tabular}\\end{center}\n";
    for (const auto& [j, v] : p_.fixed)
      s += say(L_, "model.fixed_at", "$" + angle(j) + "$", "$" + degrees(v.degrees) + "^\\circ$") + "\n";
    if (const auto d = m_.discrete_angle()) {
      std::string v;
      for (double x : m_.angles[*d].values_deg) v += (v.empty() ? "" : value_separator()) + degrees(x) + "^\\circ";
      s += say(L_, "model.discrete", "$" + angle(*d) + "$", "$" + v + "$") + "\n";
    }
    for (std::size_t c = 0; c < m_.channels.size(); ++c) {
      const auto& ch = m_.channels[c];
      if (ch.mounting && ch.mounting->value != 0) continue;  // the copies share the written equation
      const std::string& name = ch.mounting ? ch.base : ch.name;
      s += "\n" + say(L_, "model.equation", "$" + channel_tex(name) + "$") + "\n";
      s += numbered(channel_label(c), channel_tex(name) + " = " + source_tex(ch.text));
    }
    if (!m_.definitions.empty()) {
      s += tr(L_, "model.where") + "\n";
      for (const auto& d : m_.definitions) {
        const std::string lhs = source_name(d.name, src_);
        std::string rhs;
        if (!d.text.empty()) {
          rhs = source_tex(d.text);
        } else {
          rhs = "\\begin{bmatrix}";
          for (std::size_t i = 0; i < d.value.rows; ++i) {
            for (std::size_t k = 0; k < d.value.cols; ++k) rhs += (k ? " & " : "") + entry_tex(d, i, k);
            rhs += i + 1 < d.value.rows ? " \\\\ " : "";
          }
          rhs += "\\end{bmatrix}";
        }
        s += "\\begin{fit}\\fitmath{" + lhs + " = " + rhs + "}\\end{fit}\n";
      }
      s += notation_text();
    }
    s += stand_figure_latex(m_, src_, L_);
    s += linearization_text();
    s += tr(L_, "model.vectors") + "\n";
    for (const auto& g : m_.groups) {
      std::string v;
      for (std::size_t q : g.members) v += (v.empty() ? "" : ", ") + param(q);
      bool interest = true;
      for (std::size_t q : g.members) interest = interest && m_.parameters[q].interest;
      s += "\\[" + source_name(g.name, src_) + " = \\left[" + v + "\\right]^{\\mathsf T}\\quad\\text{(" +
           tr(L_, interest ? "interest" : "nuisance") + ")}\\]\n";
    }
    // What the groups are, where the model says.
    std::string what;
    for (const auto& g : m_.groups)
      if (const std::string& d = in_language(g.description, g.description_ru); !d.empty())
        what += source_name(g.name, src_) + " & " + escape_text(d) + "\\\\\n";
    if (!what.empty())
      s += "\\begin{center}\\begin{tabular}{>{$}l<{$}" + meaning_column() + "}\\toprule\n\\text{" + tr(L_, "vector") +
           "} & " + tr(L_, "meaning") + "\\\\\\midrule\n" + what + "\\bottomrule\\end{tabular}\\end{center}\n";
    s += glossary();
    if (!m_.constants.empty()) {
      s += tr(L_, "model.constants") + "\n\\begin{center}\\small\\begin{tabular}{>{$}l<{$}" + meaning_column("0.36") +
           meaning_column("0.44") + "}\\toprule\n" + "\\text{" + tr(L_, "constant") + "} & " + tr(L_, "value") + " & " +
           tr(L_, "meaning") + "\\\\\\midrule\n";
      for (const auto& c : m_.constants)
        s += tex_.at(c.name) + " & " + constant_value(c) + " & " + escape_text(in_language(c.description, c.description_ru)) +
             "\\\\\n";
      s += "\\bottomrule\\end{tabular}\\end{center}\n";
    }
    return s;
  }

  // What the vector algebra's notation means, for the functions the model's text uses.
  std::string notation_text() const {
    std::vector<std::string> texts;
    for (const auto& d : m_.definitions) {
      texts.push_back(d.text);
      texts.insert(texts.end(), d.entry_texts.begin(), d.entry_texts.end());
    }
    for (const auto& ch : m_.channels) texts.push_back(ch.text);
    std::string parts;
    for (const char* f : {"rot", "col", "row", "entry"}) {
      bool used = false;
      for (const auto& t : texts) used = used || uses_function(t, f);
      if (used) parts += (parts.empty() ? "" : ", ") + tr(L_, std::string("notation.") + f);
    }
    return parts.empty() ? "" : say(L_, "model.notation", parts) + "\n";
  }
  static bool uses_function(const std::string& text, const std::string& f) {
    for (std::size_t at = text.find(f); at != std::string::npos; at = text.find(f, at + 1)) {
      const bool start = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_');
      std::size_t k = at + f.size();
      while (k < text.size() && text[k] == ' ') ++k;
      if (start && k < text.size() && text[k] == '(') return true;
    }
    return false;
  }

  // A constant's value as the file writes it, typeset, and where it is computed from other
  // constants (or given with --set) the number it comes to; then its unit.
  std::string constant_value(const symbolic::Constant& c) const {
    const std::string& unit = in_language(c.unit, c.unit_ru);
    const std::string with_unit = unit.empty() ? "" : "~" + escape_text(unit);
    if (auto it = o_.set.find(c.name); it != o_.set.end())
      return "$" + decimal_comma(L_, fmt::format("{:.6g}", it->second)) + "$" + with_unit + " (" + tr(L_, "model.set") + ")";
    if (c.value_text.empty()) return "---";
    std::string v = "$" + source_tex(c.value_text);
    bool derived = false;
    for (const auto& k : m_.constants) derived = derived || (k.name != c.name && c.value.has(k.symbol));
    if (derived && values_) {
      if (auto it = values_->find(c.name); it != values_->end())
        v += " = " + decimal_comma(L_, fmt::format("{:.4g}", it->second));
    }
    return v + "$" + with_unit;
  }

  // The glossary of the parameters: symbol, description, unit, group and role, one row each.
  std::string glossary() const {
    std::vector<std::string> group_of(m_.parameters.size());
    for (const auto& g : m_.groups)
      for (std::size_t q : g.members) group_of[q] = source_name(g.name, src_);
    std::string s = tr(L_, "glossary.intro") + "\n{\\small\\begin{longtable}{@{}>{$}l<{$}" + meaning_column("0.42") +
                    ">{\\raggedright\\arraybackslash}p{0.15\\linewidth}>{$}l<{$}l@{}}\\toprule\n";
    const std::string header = "\\text{" + tr(L_, "glossary.symbol") + "} & " + tr(L_, "glossary.description") + " & " +
                               tr(L_, "glossary.unit") + " & \\text{" + tr(L_, "glossary.group") + "} & " +
                               tr(L_, "glossary.role") + "\\\\\\midrule\n";
    s += header + "\\endfirsthead\n\\toprule\n" + header + "\\endhead\n";
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) {
      const auto& p = m_.parameters[q];
      const std::string& d = in_language(p.description, p.description_ru);
      const std::string& u = in_language(p.unit, p.unit_ru);
      s += param(q) + " & " + (d.empty() ? "---" : escape_text(d)) + " & " + (u.empty() ? "---" : escape_text(u)) + " & " +
           group_of[q] + " & " + tr(L_, p.interest ? "glossary.interest" : "glossary.nuisance") + "\\\\\n";
    }
    return s + "\\bottomrule\\end{longtable}}\n";
  }

  std::string entry_tex(const symbolic::Definition& d, std::size_t i, std::size_t k) const {
    if (i * d.value.cols + k < d.entry_texts.size()) return source_tex(d.entry_texts[i * d.value.cols + k]);
    return math(d.value.at(i, k));
  }

  std::string form_tex(std::size_t q, std::size_t channel) const {
    std::string s;
    for (const auto& t : a_.parameters[q].harmonics) {
      if (t.channel != channel) continue;
      std::string bt;  // the basis product in the angles' order: \sin\alpha_1 \sin\alpha_2
      for (std::size_t jj = 0; jj < t.key.size(); ++jj)
        if (t.key[jj] != 0)
          bt += (bt.empty() ? "" : "\\,") + math(symbolic::basis_function(t.key[jj], m_.angles[p_.program[jj]].symbol));
      append_term(s, term(t.coefficient, bt));
    }
    return s.empty() ? "0" : s;
  }

  std::string regressor_section() const {
    std::string s = "\\section{" + tr(L_, "s.regressors") + "}\n";
    s += say(L_, "regressors.intro", p_.free_fixed.empty() ? "" : tr(L_, "regressors.fixed"), model_ref()) + "\n";
    for (std::size_t ch = 0; ch < m_.channels.size(); ++ch) {
      if (m_.channels.size() > 1) s += "\\subsection*{$" + channel_tex(m_.channels[ch].name) + "$}\n";
      // The header is text in a column of math: a \\multicolumn of its own, so that it breaks.
      s += std::string("\\begin{longtable}{>{$}l<{$} >{\\raggedright\\arraybackslash$}p{0.78\\linewidth}<{$}}\\toprule\n") +
           "\\text{" + tr(L_, "parameter") + "} & \\multicolumn{1}{>{\\raggedright\\arraybackslash}p{0.78\\linewidth}}{" +
           tr(L_, "regressor") + "}\\\\\\midrule\\endhead\n";
      for (std::size_t q = 0; q < m_.parameters.size(); ++q) s += param(q) + " & " + form_tex(q, ch) + "\\\\\n";
      // The label on a line of its own: it is longer than any parameter's symbol.
      s += "\\midrule\n\\multicolumn{2}{l}{" + tr(L_, "known_term") + ":}\\\\*\n & " + known_tex(ch) + "\\\\\n";
      s += "\\bottomrule\\end{longtable}\n";
    }
    if (o_.explain) s += say(L_, "explain.separation") + "\n";
    return s;
  }

  std::string known_tex(std::size_t ch) const {
    std::vector<ex> angles;
    for (const auto& a : p_.reg.angles) angles.push_back(a);
    return math(symbolic::to_expression(p_.reg.channels[ch].known_form, angles));
  }

  std::string modulation_section() const {
    std::string s = "\\section{" + tr(L_, "s.modulation") + "}\n" + tr(L_, "modulation.intro") + "\n";
    std::vector<std::size_t> cols = p_.program;
    cols.insert(cols.end(), p_.free_fixed.begin(), p_.free_fixed.end());
    std::sort(cols.begin(), cols.end());
    s += "\\begin{center}\\begin{tabular}{>{$}l<{$}" + std::string(cols.size(), 'c') + "}\\toprule\n" + "\\text{" +
         tr(L_, "parameter") + "}";
    for (std::size_t j : cols) s += " & $" + angle(j) + "$";
    s += "\\\\\\midrule\n";
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) {
      s += param(q);
      for (std::size_t j : cols) {
        const auto& mod = a_.parameters[q].modulated_by;
        s += std::find(mod.begin(), mod.end(), j) != mod.end() ? " & $\\checkmark$" : " & ---";
      }
      s += "\\\\\n";
    }
    s += "\\bottomrule\\end{tabular}\\end{center}\n\\begin{itemize}\n";
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) {
      const auto& mod = a_.parameters[q].modulated_by;
      std::string line;
      if (a_.parameters[q].harmonics.empty())
        line = say(L_, "mod.zero", param(q));
      else if (mod.empty())
        line = say(L_, "mod.none", param(q));
      else if (mod.size() == 1)
        line = say(L_, "mod.only", param(q), angle(mod[0]));
      else
        line = say(L_, "mod.many", param(q), angle_list(mod));
      s += "\\item " + line + "\n";
    }
    return s + "\\end{itemize}\n";
  }

  // A block's name from the source as a vector: X2 as X_2 in bold, others upright.
  static std::string source_block_tex(const std::string& name) {
    std::size_t k = name.size();
    while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
    const std::string head = name.substr(0, k), digits = name.substr(k);
    if (head.size() == 1 && std::isalpha(static_cast<unsigned char>(head[0])) && !digits.empty())
      return "\\mathbf{" + head + "}_{" + digits + "}";
    return "\\mathrm{" + escape_text(name) + "}";
  }

  std::string block_section() const {
    std::string s = "\\section{" + tr(L_, "s.blocks") + "}\n";
    if (a_.blocks.empty() || !a_.blocks[0].angle) return s;
    const std::size_t first = *a_.blocks[0].angle;
    s += say(L_, "blocks.intro", angle(first), angle(first), angle(first), model_ref()) + "\n";
    s += (a_.blocks.size() == 1 ? tr(L_, "blocks.single") : say(L_, "blocks.count", count(L_, "block", a_.blocks.size(), true))) +
         "\n";
    // The other angles: remaining program angles, then free fixed ones, folded into entries.
    std::vector<ex> rest;
    for (std::size_t jj = 1; jj < p_.program.size(); ++jj) rest.push_back(m_.angles[p_.program[jj]].symbol);
    s += tr(L_, "blocks.table") + "\n";
    for (std::size_t b = 0; b < a_.blocks.size(); ++b) {
      const auto& blk = a_.blocks[b];
      std::string hs;
      for (std::size_t i = 0; i < blk.harmonics.size(); ++i)
        hs += (i ? ", " : "") + ("$" + math(symbolic::basis_function(blk.harmonics[i], m_.angles[first].symbol)) + "$");
      std::string vec;
      // Plain brackets, not \\left[ \\right]: a long block's vector then breaks after a comma.
      for (std::size_t q : blk.parameters) vec += (vec.empty() ? "" : ",\\allowbreak\\ ") + param(q);
      // The source's name of the block, where one of its claims names exactly these
      // parameters (the seed's X2 and X3); else the block's number.
      std::string X = "\\mathbf{X}_{" + std::to_string(b + 1) + "}", named;
      for (const auto& c : m_.claims) {
        if (c.kind != symbolic::Claim::Kind::block || c.name.empty()) continue;
        std::vector<std::size_t> a = c.parameters, z = blk.parameters;
        std::sort(a.begin(), a.end());
        std::sort(z.begin(), z.end());
        if (a != z) continue;
        X = source_block_tex(c.name);
        named = say(L_, "blocks.source_name", escape_text(in_language(c.where, c.where_ru)));
        break;
      }
      s += "\\par " + say(L_, blk.parameters.size() == 1 ? "blocks.alone" : "blocks.one", b + 1,
                         X + " = [" + vec + "]^{\\mathsf T}", hs,
                         label(L_, "harmonic.ins", blk.harmonics.size())) +
           named + "\n";
      // Rows: (channel, harmonic of the first angle); columns: the block's parameters;
      // entries: functions of the other angles.
      std::string table = "\\begin{array}{" + std::string(m_.channels.size() > 1 ? "ll" : "l") + "|" +
                          std::string(blk.parameters.size(), 'c') + "}\n";
      table += m_.channels.size() > 1 ? " & " : "";
      for (std::size_t q : blk.parameters) table += " & " + param(q);
      table += " \\\\ \\hline\n";
      for (std::size_t ch = 0; ch < m_.channels.size(); ++ch) {
        for (int h : blk.harmonics) {
          std::string row;
          bool any = false;
          for (std::size_t q : blk.parameters) {
            ex e = 0;
            for (const auto& t : a_.parameters[q].harmonics) {
              if (t.channel != ch || t.key[0] != h) continue;
              symbolic::HarmonicKey k(t.key.begin() + 1, t.key.end());
              e += t.coefficient * symbolic::basis_product(k, rest);
            }
            e = e.expand();
            any = any || !e.is_zero();
            row += " & " + math(e);
          }
          if (!any) continue;
          if (m_.channels.size() > 1) table += channel_tex(m_.channels[ch].name) + " & ";
          table += math(symbolic::basis_function(h, m_.angles[first].symbol)) + row + " \\\\\n";
        }
      }
      s += numbered("eq:block" + std::to_string(b + 1), table + "\\end{array}");
    }
    return s;
  }

  std::string identifiability_section() const {
    const auto& id = a_.identifiability;
    std::string s = "\\section{" + tr(L_, "s.identifiability") + "}\n";
    if (o_.explain) s += say(L_, "explain.identifiability") + "\n\n";
    s += tr(L_, "id.intro") + "\n\n" + say(L_, "id.rank", id.rank, m_.parameters.size()) + " ";
    std::vector<std::size_t> yes, no;
    for (std::size_t q = 0; q < m_.parameters.size(); ++q) (id.identifiable[q] ? yes : no).push_back(q);
    if (no.empty())
      s += tr(L_, "id.all") + "\n";
    else
      s += say(L_, "id.identifiable", param_list(yes)) + " " + say(L_, "id.unidentifiable", param_list(no)) + "\n";
    if (!id.null_space.empty()) {
      s += "\n" + tr(L_, id.null_space.size() == 1 ? "id.null.one" : "id.null") + "\n\\begin{itemize}\n";
      for (const auto& v : id.null_space) {
        std::string d;
        for (const auto& [q, c] : v.terms) d += (d.empty() ? "" : ",\\ ") + param(q) + " = " + math(c);
        s += "\\item $" + d + "$\n";
      }
      s += "\\end{itemize}\n";
    }
    if (!id.combinations.empty()) {
      s += tr(L_, id.combinations.size() == 1 ? "id.combinations.one" : "id.combinations") + "\n\\begin{itemize}\n";
      for (const auto& c : id.combinations) s += "\\item $" + linear_form(c) + "$\n";
      s += "\\end{itemize}\n";
    }
    if (id.degenerate_when.empty()) {
      s += tr(L_, "id.no_conditions") + "\n";
    } else {
      s += tr(L_, id.degenerate_when.size() == 1 ? "id.conditions.one" : "id.conditions") + "\n\\begin{center}\\begin{tabular}{>{$}l<{$}" + meaning_column("0.42") + "c}\\toprule\n" +
           "\\text{" + tr(L_, "id.factor") + "} & " + tr(L_, "meaning") + " & " + tr(L_, "id.rank_when_zero") + "\\\\\\midrule\n";
      for (const auto& c : id.degenerate_when) {
        std::string meaning;
        if (auto k = m_.find_constant(symbolic::to_model_syntax(c.factor)))
          meaning = escape_text(in_language(m_.constants[*k].description, m_.constants[*k].description_ru));
        if (meaning.empty() && !c.at_degrees.empty()) {  // the points: A = 135, 315 deg
          std::string at;
          for (double d : c.at_degrees) at += (at.empty() ? "" : value_separator()) + degrees(d) + "^\\circ";
          meaning = "$" + math(c.angle) + " = " + at + "$";
        }
        s += math(c.factor) + " & " + meaning + " & " + std::to_string(c.rank_when_zero) + "\\\\\n";
      }
      for (const auto& c : id.joint_conditions) {
        std::string fs;
        for (const auto& f : c.factors) fs += (fs.empty() ? "" : ",\\ ") + math(f) + " = 0";
        s += fs + " & " + tr(L_, "id.joint") + " & " + std::to_string(c.rank_when_zero) + "\\\\\n";
      }
      s += "\\bottomrule\\end{tabular}\\end{center}\n";
    }
    for (const auto& n : id.notes) s += "\\textit{" + note_latex(n) + "}\n\n";
    s += say(L_, "id.gramian", a_.gramian.rank,
             tr(L_, a_.gramian.rank == id.rank ? "id.agrees" : "id.disagrees")) + "\n";
    if (m_.parameters.size() <= 6) {
      std::string g = "\\begin{bmatrix}";
      for (std::size_t i = 0; i < a_.gramian.matrix.size(); ++i) {
        for (std::size_t k = 0; k < a_.gramian.matrix[i].size(); ++k) g += (k ? " & " : "") + math(a_.gramian.matrix[i][k]);
        g += i + 1 < a_.gramian.matrix.size() ? " \\\\ " : "";
      }
      s += numbered("eq:gramian", "\\mathbf{G} = " + g + "\\end{bmatrix}");
    }
    s += "\n\\textbf{" + tr(L_, a_.interest_identifiable ? "id.interest_yes" : "id.interest_no") + "}\n";
    return s;
  }

  std::string invariance_section() const {
    if (a_.invariance.empty()) return "";
    std::string s = "\\section{" + tr(L_, "s.invariance") + "}\n";
    for (const auto& v : a_.invariance) {
      if (v.generic) {
        s += say(L_, "inv.generic", angle(v.angle)) + "\n";
        continue;
      }
      for (const auto& ic : v.conditions) {
        std::string vals;
        for (double d : ic.degrees) vals += (vals.empty() ? "" : value_separator()) + degrees(d) + "^\\circ";
        const std::string closed = ic.closed_form.empty() ? "" : ": \\texttt{" + escape_text(ic.closed_form) + "}";
        s += say(L_, "inv.condition", math(ic.factor),
                 !vals.empty() ? say(L_, "inv.at_values", closed, angle(v.angle), vals)
                 : ic.at_values ? say(L_, "inv.no_real_at_values", closed, angle(v.angle))
                                : closed) +
             "\n\n";
      }
      if (v.values.empty() && v.conditions.empty()) {
        s += say(L_, v.none_proved ? "inv.none" : "inv.undecided", angle(v.angle)) + "\n";
      } else if (!v.values.empty()) {
        std::string vals;
        for (const auto& x : v.values) vals += (vals.empty() ? "" : value_separator()) + degrees(x.degrees) + "^\\circ";
        s += say(L_, "inv.values", angle(v.angle), vals) + "\n\n";
      }
      s += say(L_, "inv.method", angle(v.angle)) + "\n";
      if (!v.effects.empty()) s += "\n" + say(L_, "inv.setting", angle(v.angle)) + "\n";
      for (std::size_t i = 0; i < v.effects.size() && i < v.values.size(); ++i)
        s += invariance_effect_tex(v.angle, v.values[i].degrees, v.effects[i]);
      for (const auto& n : v.notes) s += "\n\\textit{" + note_latex(n) + "}\n";
    }
    return s;
  }

  // Both halves of the invariance at one value: the regressors that vanish there, and the
  // order at which an error in setting the angle enters each channel (computed derivatives).
  static std::string invariance_label(std::size_t j, double deg, std::size_t ch) {
    return fmt::format("eq:setting{}at{:.6g}ch{}", j, deg, ch);
  }
  std::string invariance_effect_tex(std::size_t j, double deg, const symbolic::InvarianceEffect& e) const {
    const std::string A = angle(j);
    const std::string at = A + " = " + degrees(deg) + "^\\circ";
    std::string s = "\n\\textbf{" + say(L_, "inv.at", at) + "}\n";
    if (!e.vanishing.empty()) {
      std::string names;
      for (std::size_t i = 0; i < e.vanishing.size(); ++i)
        names += (i == 0 ? "" : i + 1 == e.vanishing.size() ? " " + tr(L_, "and") + " " : ", ") + "$" + param(e.vanishing[i]) + "$";
      s += say(L_, "inv.vanish", names) + "\n";
    }
    for (std::size_t ch = 0; ch < e.channels.size(); ++ch) {
      const auto& c = e.channels[ch];
      const std::string y = channel_tex(m_.channels[ch].name);
      const std::string dA = "\\delta " + A;
      if (!c.known_slope_at.is_zero()) {
        s += say(L_, "inv.first_order", y, A, math(c.known_slope), at, math(c.known_slope_at)) + "\n";
        s += numbered(invariance_label(j, deg, ch), "\\delta " + y + " = \\left(" + math(c.known_slope_at) + "\\right)" + dA +
                                                        " + O(" + dA + "\\,x, " + dA + "^2)");
        continue;
      }
      std::string sum;
      for (const auto& [q, h] : c.slopes_at) append_term(sum, term(h, param(q)));
      std::string rhs;
      if (!sum.empty()) rhs = dA + "\\left(" + sum + "\\right)";
      if (!c.known_curvature_at.is_zero())
        rhs += std::string(rhs.empty() ? "" : " + ") + "\\tfrac12\\," + dA + "^2\\left(" + math(c.known_curvature_at) + "\\right)";
      rhs += std::string(rhs.empty() ? "" : " + ") + "O(" + dA + "^2 x, " + dA + "^3)";
      s += say(L_, c.known_slope.is_zero() ? "inv.no_slope" : "inv.second_order", y, A, math(c.known_slope), at) + "\n";
      s += numbered(invariance_label(j, deg, ch), "\\delta " + y + " = " + rhs);
    }
    return s;
  }

  std::string grid_section() const {
    if (a_.grid.per_angle.empty()) return "";
    std::string s = "\\section{" + tr(L_, "s.grid") + "}\n" + tr(L_, "grid.intro") + "\n\\begin{itemize}\n";
    std::vector<std::string> names = program_angle_names(a_);
    for (std::size_t jj = 0; jj < a_.grid.per_angle.size(); ++jj) {
      const auto& mv = a_.grid.per_angle[jj];
      s += "\\item " + say(L_, "grid.minimum", angle(mv.angle), mv.minimum,
                           noun(L_, "distinct value.gen", static_cast<unsigned>(mv.minimum)),
                           mv.certified ? tr(L_, "grid.proved") : "",
                           count(L_, "distinct value.gen", static_cast<unsigned>(mv.minimum), true));
      if (mv.discrete) {
        if (mv.lower_bound > 1)
          s += " " + say(L_, "grid.values_bound", mv.lower_bound - 1, m_.angles[mv.angle].values_deg.size(),
                         mv.short_rank, a_.identifiability.rank);
      } else if (mv.exact_bound) {
        s += " " + say(L_, "grid.exact_bound", mv.lower_bound - 1, angle(mv.angle), a_.identifiability.rank,
                       count(L_, "value.prep", static_cast<unsigned>(mv.lower_bound - 1), true));
      } else if (mv.lower_bound > 1 && !mv.witness_parameters.empty()) {
        std::vector<std::string> through;
        std::vector<std::size_t> constant_in;  // the angles the terms do not depend on
        std::size_t k = 0;
        for (std::size_t i = 0; i < p_.program.size(); ++i) {
          if (i == jj || k >= mv.witness_other.size()) continue;
          const int h = mv.witness_other[k++];
          if (m_.angles[p_.program[i]].discrete()) continue;  // its values are the channels' copies
          if (h == 0) constant_in.push_back(p_.program[i]);
          if (h == 0 && L_ == Lang::Ru) continue;
          through.push_back(h == 0 ? say(L_, "grid.constant_in", angle(p_.program[i]))
                                   : say(L_, "grid.in", math(symbolic::basis_function(h, m_.angles[p_.program[i]].symbol))));
        }
        std::string t;
        for (const auto& x : through) t += (t.empty() ? "" : ", ") + x;
        // In Russian the angles the terms do not depend on make one participial phrase,
        // set off by commas: "слагаемые при $\sin\alpha_2$, не зависящие от $A$, содержат".
        if (L_ == Lang::Ru && !constant_in.empty())
          t += ", " + say(L_, "grid.constant_in", angle_list(constant_in)) + ",";
        std::string fs;
        for (int h : mv.witness_harmonics) fs += (fs.empty() ? "" : ",\\ ") + math(symbolic::basis_function(h, m_.angles[mv.angle].symbol));
        s += " " + say(L_, "grid.reason", "$" + channel_tex(m_.channels[mv.witness_channel].name) + "$",
                       t.empty() || t[0] == ',' ? t : " " + t, mv.lower_bound,
                       noun(L_, "function.acc", static_cast<unsigned>(mv.lower_bound)), angle(mv.angle), fs,
                       label(L_, "parameters", mv.witness_parameters.size()), param_list(mv.witness_parameters),
                       count(L_, "function.acc", static_cast<unsigned>(mv.lower_bound), true));
      }
      if (!mv.witness_degrees.empty())
        s += " " + say(L_, "grid.witness", a_.identifiability.rank, angle(mv.angle), degree_list(mv.witness_degrees));
      if (!circle_spaced(mv.witness_degrees)) s += well_conditioned_tex(jj, mv.minimum);
      s += "\n";
    }
    s += "\\end{itemize}\n" + joint_and_minimal();
    if (o_.explain) s += "\n" + say(L_, "explain.grid") + "\n";
    s += spacing_rules();
    return s;
  }

  // A coefficient as typeset: integral values exactly, others to 4 digits.
  static std::string coefficient_text(double c) {
    const double r = std::round(c);
    if (std::fabs(c - r) <= 1e-9 * std::max(1.0, std::fabs(c))) return fmt::format("{:g}", r == 0 ? 0.0 : r);
    return fmt::format("{:.4g}", c);
  }

  // c*x as a term of a sum: "x", "-x", "2\,x", "-0.5\,x".
  static std::string scaled(double c, const std::string& x) {
    const std::string t = coefficient_text(c);
    if (t == "1") return x;
    if (t == "-1") return "-" + x;
    return t + "\\," + x;
  }

  std::string relation_tex(const numeric::HarmonicRelation& r, std::size_t angle_index) const {
    const ex t = m_.angles[angle_index].symbol;
    std::string rhs;
    for (const auto& [h, c] : r.equals) append_term(rhs, scaled(c, math(symbolic::basis_function(h, t))));
    return "$" + math(symbolic::basis_function(r.harmonic, t)) + " = " + (rhs.empty() ? "0" : decimal_comma(L_, rhs)) + "$";
  }

  std::string direction_tex(const numeric::Direction& d) const {
    std::string s;
    for (const auto& [q, c] : d.terms) append_term(s, scaled(c, param(q)));
    return "\\mbox{$" + decimal_comma(L_, s) + "$}";  // one direction is not broken over lines
  }

  // The aliasing rules for equally spaced values: which harmonics coincide or vanish on n
  // values from 0 and from half a step, and what that hides.
  std::string spacing_rules() const {
    if (!o_.spacing || o_.spacing->empty()) return "";
    std::string at;
    for (const auto& [n, v] : o_.spacing_fixed_deg) {
      const auto j = m_.find_angle(n);
      if (j) at += (at.empty() ? "" : ", ") + ("$" + angle(*j) + " = " + degrees(v) + "^\\circ$");
    }
    std::string s = "\n\\paragraph{" + tr(L_, "spacing.title") + "} " + say(L_, "spacing.rule") +
                    (at.empty() ? "" : " " + say(L_, "spacing.at", at)) + "\n";
    s += "{\\small\\begin{longtable}{>{$}c<{$}>{$}c<{$}>{\\raggedright\\arraybackslash}p{0.19\\linewidth}>{\\raggedright\\arraybackslash}p{0.24\\linewidth}>{\\raggedright\\arraybackslash}p{0.35\\linewidth}}\\toprule\n";
    s += "\\text{" + tr(L_, "angle") + "} & n & " + tr(L_, "spacing.values") + " & " + tr(L_, "spacing.relations") + " & " +
         tr(L_, "spacing.hidden") + "\\\\\\midrule\\endhead\n";
    std::size_t last_angle = static_cast<std::size_t>(-1);
    for (const auto& r : *o_.spacing) {
      const auto& aa = r.aliasing;
      if (last_angle != static_cast<std::size_t>(-1) && last_angle != aa.angle) s += "\\midrule\n";
      last_angle = aa.angle;
      std::string values;
      const std::string sep = L_ == Lang::Ru ? "; " : ", ";
      if (aa.values_deg.size() <= 6) {
        for (double v : aa.values_deg) values += (values.empty() ? "" : sep) + degrees(v);
      } else {
        values = degrees(aa.values_deg[0]) + sep + degrees(aa.values_deg[1]) + sep + "\\ldots" + sep +
                 degrees(aa.values_deg.back());
      }
      std::string rels;
      for (const auto& hr : aa.relations) rels += (rels.empty() ? "" : "; ") + relation_tex(hr, aa.angle);
      std::vector<numeric::Direction> hidden;
      for (const auto& hr : aa.relations) hidden.insert(hidden.end(), hr.hidden.begin(), hr.hidden.end());
      hidden.insert(hidden.end(), aa.hidden_together.begin(), aa.hidden_together.end());
      std::string lost;
      if (r.full_rank) {
        lost = tr(L_, "spacing.nothing");
      } else {
        for (const auto& d : hidden) lost += (lost.empty() ? "" : "; ") + direction_tex(d);
        lost = say(L_, "spacing.lost", aa.rank, lost.empty() ? tr(L_, "spacing.jointly") : lost);
      }
      s += angle(aa.angle) + " & " + std::to_string(r.count) + " & " + values + " & " +
           (rels.empty() ? tr(L_, "spacing.none") : rels) + " & " + lost + "\\\\\n";
    }
    s += "\\bottomrule\\end{longtable}}\n";
    return s;
  }

  // How the checks' names and figures are typeset: a name of the model as everywhere in the
  // report, a factor (in model syntax) as the condition or invariance factor it is.
  CheckStyle check_style() const {
    CheckStyle st;
    st.lang = L_;
    st.tex = [this](const std::string& text) -> std::string {
      if (auto it = tex_.find(text); it != tex_.end()) return it->second;
      for (const auto& c : a_.identifiability.degenerate_when)
        if (symbolic::to_model_syntax(c.factor) == text) return math(c.factor);
      for (const auto& v : a_.invariance)
        for (const auto& ic : v.conditions)
          if (symbolic::to_model_syntax(ic.factor) == text) return math(ic.factor);
      return name_math(text);
    };
    return st;
  }

  // With `linearize`: what the expansion does, and the size of what it dropped.
  std::string linearization_text() const {
    if (!m_.linearize) return "";
    std::string s = "\n" + tr(L_, "model.linearized") + "\n";
    if (!checks_ || !checks_->linearization || checks_->linearization->dropped.empty()) return s + "\n";
    const auto& l = *checks_->linearization;
    s += say(L_, "model.dropped", count(L_, "random position", l.points, L_ == Lang::Ru)) + "\n";
    s += "\\begin{center}\\begin{tabular}{lrrr}\\toprule\n" + tr(L_, "dropped.channel") + " & " +
         tr(L_, "dropped.dropped") + " & " + tr(L_, "dropped.linear") + " & " + tr(L_, "dropped.noise") +
         "\\\\\\midrule\n";
    for (const auto& d : l.dropped)
      s += "$" + channel_tex(d.channel) + "$ & " + numbers_tex(L_, fmt::format("{:.3g}", d.max_dropped)) + " & " +
           numbers_tex(L_, fmt::format("{:.3g}", d.max_linear)) + " & " +
           (d.noise ? numbers_tex(L_, fmt::format("{:.3g}", *d.noise)) : "---") + "\\\\\n";
    s += "\\bottomrule\\end{tabular}\\end{center}\n\n";
    return s;
  }

  std::string checks_section() const {
    if (!checks_) return "";
    std::string s = "\\section{" + tr(L_, "s.checks") + "}\n";
    if (o_.explain) s += say(L_, "explain.checks") + "\n\n";
    std::string fixed;
    for (const auto& [n, v] : checks_->fixed_angles) {
      auto j = m_.find_angle(n);
      fixed += (fixed.empty() ? "" : ", ") + ("$" + angle(*j) + decimal_comma(L_, fmt::format(" = {:.4f}^\\circ", v)) + "$");
    }
    s += say(L_, "checks.intro", fixed.empty() ? "" : say(L_, "checks.fixed", fixed), checks_->seed) + "\n";
    s += "{\\small\\begin{longtable}{>{\\raggedright\\arraybackslash}p{0.26\\linewidth}l>{\\raggedright\\arraybackslash}p{0.56\\linewidth}}\\toprule\n" + tr(L_, "check") + " & " +
         tr(L_, "result") + " & " + tr(L_, "figures") + "\\\\\\midrule\\endhead\n";
    const CheckStyle style = check_style();
    for (const auto& c : checks_->checks)
      s += check_name(c, style) + " & " + (c.passed      ? tr(L_, "passed")
                                          : c.undecided ? tr(L_, "undecided")
                                                        : "\\textbf{" + tr(L_, "failed") + "}") + " & " +
           check_detail(c, style) + "\\\\\n";
    s += "\\bottomrule\\end{longtable}}\n";
    s += "\\textbf{" +
         tr(L_, !checks_->all_passed() ? "checks.some" : checks_->undecided() ? "checks.undecided" : "checks.all") +
         "}\n";
    return s;
  }
};

}  // namespace

std::string analysis_latex(const symbolic::Analysis& a, const numeric::NumericChecks* checks,
                           const LatexOptions& options) {
  return Writer(a, checks, options).document();
}

}  // namespace harmonid::reports
