#include "reports/latex_stand.h"

#include <cctype>
#include <map>
#include <set>

#include "reports/format.h"
#include "reports/latex_math.h"
#include "symbolic/expression.h"

namespace harmonid::reports {

using GiNaC::ex;

namespace {

// ---- The shape of the model's text: a product's factors, a call's arguments, names. ----

std::string stand_trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// `text` split at `sep` outside parentheses and brackets; empty when they do not balance.
std::vector<std::string> stand_split(const std::string& text, char sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t from = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (depth < 0) return {};
    if (depth == 0 && c == sep) {
      out.push_back(stand_trim(text.substr(from, i - from)));
      from = i + 1;
    }
  }
  if (depth != 0) return {};
  out.push_back(stand_trim(text.substr(from)));
  return out;
}

// The factors of a product written as f1 * f2 * ...; empty unless the whole text is one
// (a sum, a quotient, a power or a sign at the top is no chain of rotations).
std::vector<std::string> stand_factors(const std::string& text) {
  std::vector<std::string> factors = stand_split(text, '*');
  for (const auto& f : factors) {
    if (f.empty() || f[0] == '-' || f[0] == '+') return {};
    int depth = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const char c = f[i];
      if (c == '(' || c == '[') ++depth;
      if (c == ')' || c == ']') --depth;
      const bool exponent = i > 0 && (f[i - 1] == 'e' || f[i - 1] == 'E') && i > 1 &&
                            std::isdigit(static_cast<unsigned char>(f[i - 2]));
      if (depth == 0 && (c == '+' || (c == '-' && !exponent) || c == '/' || c == '^')) return {};
    }
  }
  return factors;
}

bool stand_identifier(const std::string& s) { return symbolic::is_identifier(s); }

// (text) -> text, when the parentheses enclose the whole of it.
std::string stand_unwrap(std::string text) {
  for (;;) {
    if (text.size() < 2 || text.front() != '(' || text.back() != ')') return text;
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '(' || text[i] == '[') ++depth;
      if (text[i] == ')' || text[i] == ']') --depth;
      if (depth == 0 && i + 1 != text.size()) return text;  // (a) * (b)
    }
    text = stand_trim(text.substr(1, text.size() - 2));
  }
}

// f(a, b, ...) as its name and arguments, when the whole text is one call.
bool stand_call(const std::string& text, std::string& f, std::vector<std::string>& args) {
  const auto open = text.find('(');
  if (open == std::string::npos || text.back() != ')') return false;
  f = stand_trim(text.substr(0, open));
  if (!stand_identifier(f)) return false;
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    if (text[i] == '(' || text[i] == '[') ++depth;
    if (text[i] == ')' || text[i] == ']') --depth;
    if (depth == 0 && i + 1 != text.size()) return false;  // f(a) * g(b)
  }
  args = stand_split(text.substr(open + 1, text.size() - open - 2), ',');
  return !args.empty();
}

// The names a text uses (identifiers not followed by a parenthesis).
std::set<std::string> stand_names_used(const std::string& text) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = text[i];
    if (std::isalpha(c) || c == '_') {
      const bool after_digit = i > 0 && (std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.');
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      std::size_t k = j;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      if (!after_digit && (k >= text.size() || text[k] != '(')) out.insert(text.substr(i, j - i));
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

// ---- Values. ----

GiNaC::matrix stand_matrix(const symbolic::Value& v) {
  GiNaC::matrix m(static_cast<unsigned>(v.rows), static_cast<unsigned>(v.cols));
  for (std::size_t i = 0; i < v.rows; ++i)
    for (std::size_t j = 0; j < v.cols; ++j) m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = v.at(i, j);
  return m;
}

bool stand_is_zero(const ex& e) { return GiNaC::normal(GiNaC::expand(e)).is_zero(); }

class StandBuilder {
 public:
  StandBuilder(const symbolic::Model& m, const SourceNames& names, Lang lang) : m_(m), names_(names), lang_(lang) {
    for (const auto& a : m.angles) scope_[a.name] = symbolic::Value::scalar(a.symbol);
    for (const auto& c : m.constants) scope_[c.name] = symbolic::Value::scalar(c.symbol);
    for (const auto& p : m.parameters) {
      scope_[p.name] = symbolic::Value::scalar(p.symbol);
      nominal_[p.symbol] = 0;
      parameters_.push_back(p.symbol);
    }
    for (const auto& g : m.groups) {
      symbolic::Value column;
      column.rows = g.members.size();
      for (std::size_t q : g.members) column.entries.push_back(m.parameters[q].symbol);
      scope_[g.name] = column;
    }
    for (std::size_t d = 0; d < m.definitions.size(); ++d) {
      scope_[m.definitions[d].name] = m.definitions[d].value;
      definition_[m.definitions[d].name] = d;
    }
    for (const auto& a : m.angles) {
      if (a.fixed) continue;
      if (a.discrete())
        nominal_[a.symbol] = a.values_exact.front() * GiNaC::Pi / 180;
      else
        nominal_[a.symbol] = 0;
    }
  }

  std::optional<StandChain> build() {
    // The chain: the definition with the most rotations in the angles.
    std::optional<std::size_t> best;
    std::vector<std::string> best_factors;
    std::size_t best_turns = 0;
    for (std::size_t d = 0; d < m_.definitions.size(); ++d) {
      const auto& def = m_.definitions[d];
      if (def.text.empty() || def.value.rows != 3 || def.value.cols != 3) continue;
      std::vector<std::string> factors;
      if (!expand(def.text, factors, 0)) continue;
      std::size_t turns = 0;
      for (const auto& f : factors) turns += turns_by_angle(f) ? 1 : 0;
      if (turns > best_turns) {
        best = d;
        best_turns = turns;
        best_factors = factors;
      }
    }
    if (!best) return std::nullopt;
    StandChain chain;
    chain.definition = m_.definitions[*best].name;
    if (!links(best_factors, chain.links)) return std::nullopt;
    // The instrument's axes: the chain's columns at zero angles.
    GiNaC::matrix at_zero = nominal(m_.definitions[*best].value);
    for (unsigned k = 0; k < 3; ++k) chain.axes.push_back(vector_tex(column(at_zero, k)));
    base_vectors(*best, chain);
    inputs(*best, chain);
    return chain;
  }

 private:
  const symbolic::Model& m_;
  const SourceNames& names_;
  Lang lang_;
  symbolic::Scope scope_;
  GiNaC::exmap nominal_;  // parameters 0, program angles 0, a discrete angle at its first value
  std::vector<ex> parameters_;
  std::map<std::string, std::size_t> definition_;
  std::vector<std::pair<std::string, std::vector<ex>>> base_;  // name, value

  symbolic::Value eval(const std::string& text) const { return symbolic::evaluate_expression(text, scope_, m_.limits); }

  GiNaC::matrix nominal(const symbolic::Value& v) const {
    GiNaC::matrix m = stand_matrix(v);
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = GiNaC::normal(GiNaC::expand(m(i, j).subs(nominal_)));
    return m;
  }
  static std::vector<ex> column(const GiNaC::matrix& m, unsigned k) {
    std::vector<ex> v;
    for (unsigned i = 0; i < m.rows(); ++i) v.push_back(m(i, k));
    return v;
  }

  std::string vector_tex(const std::vector<ex>& v) const {
    std::string s = "\\left(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(number_separator(lang_)) : "") + latex_math(v[i], names_.symbols);
    return s + "\\right)^{\\mathsf T}";
  }

  // The factors of `text`, a name of a definition that is itself a product expanded.
  bool expand(const std::string& text, std::vector<std::string>& out, int depth) const {
    if (depth > 20) return false;
    const std::vector<std::string> factors = stand_factors(text);
    if (factors.empty()) return false;
    for (const auto& written : factors) {
      const std::string f = stand_unwrap(written);
      if (f != written) {  // a product in parentheses: its factors
        std::vector<std::string> inner;
        if (expand(f, inner, depth + 1)) {
          out.insert(out.end(), inner.begin(), inner.end());
          continue;
        }
      }
      auto it = definition_.find(f);
      if (it != definition_.end() && !m_.definitions[it->second].text.empty()) {
        std::vector<std::string> inner;
        if (expand(m_.definitions[it->second].text, inner, depth + 1) && inner.size() > 1) {
          out.insert(out.end(), inner.begin(), inner.end());
          continue;
        }
        if (stand_factors(m_.definitions[it->second].text).size() == 1 && inner.size() == 1 &&
            turns_by_angle(inner.front())) {
          out.push_back(inner.front());
          continue;
        }
      }
      out.push_back(f);
    }
    return true;
  }

  // Whether a factor is rot(axis, angle) with an angle of the model in its angle.
  bool turns_by_angle(const std::string& factor) const {
    std::string f;
    std::vector<std::string> args;
    if (!stand_call(factor, f, args) || f != "rot" || args.size() != 2) return false;
    try {
      const symbolic::Value t = eval(args[1]);
      if (!t.is_scalar()) return false;
      for (const auto& a : m_.angles)
        if (t.entries[0].has(a.symbol)) return true;
    } catch (const std::exception&) {
    }
    return false;
  }

  bool has_parameter(const ex& e) const {
    for (const auto& p : parameters_)
      if (e.has(p)) return true;
    return false;
  }

  bool links(const std::vector<std::string>& factors, std::vector<StandLink>& out) const {
    GiNaC::matrix prefix = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));  // the factors before, at zero angles
    for (const auto& text : factors) {
      StandLink link;
      link.text = text;
      symbolic::Value value;
      try {
        value = eval(text);
      } catch (const std::exception&) {
        return false;
      }
      if (value.rows != 3 || value.cols != 3) return false;
      std::string f;
      std::vector<std::string> args;
      if (stand_call(text, f, args) && f == "rot" && args.size() == 2) {
        symbolic::Value axis, angle;
        try {
          axis = eval(args[0]);
          angle = eval(args[1]);
        } catch (const std::exception&) {
          return false;
        }
        const ex t = angle.entries[0];
        bool fixed = true, discrete = false;
        for (const auto& a : m_.angles) {
          if (!t.has(a.symbol)) continue;
          link.angle_names.push_back(a.name);
          fixed = fixed && a.fixed;
          discrete = discrete || a.discrete();
        }
        link.angle = latex_source(args[1], names_);
        link.axis = latex_source(args[0], names_);
        if (!link.angle_names.empty()) {
          link.kind = discrete ? StandLink::Kind::Mounting : StandLink::Kind::Rotation;
          link.fixed_angle = fixed;
        } else {
          link.kind = has_parameter(t) ? StandLink::Kind::Small : StandLink::Kind::Fixed;
        }
        const GiNaC::matrix direction = prefix.mul(nominal(axis));
        const GiNaC::matrix written = nominal(axis);
        link.direction = vector_tex(column(direction, 0));
        bool same = true;
        for (unsigned i = 0; i < 3; ++i) same = same && stand_is_zero(direction(i, 0) - written(i, 0));
        link.written_is_direction = same;
        link.axis_is_direction = same && args[0].find('[') != std::string::npos;
      } else {
        // A factor of another form: a mounting matrix, or small errors written as a matrix.
        bool angles = false;
        for (const auto& e : value.entries)
          for (const auto& a : m_.angles) angles = angles || (!a.fixed && e.has(a.symbol));
        if (angles) return false;  // a turn by a program angle not written as rot(): no chain to draw
        bool small = false;
        for (const auto& e : value.entries) small = small || has_parameter(e);
        link.kind = small ? StandLink::Kind::Small : StandLink::Kind::Fixed;
        link.angle = latex_source(text, names_);
      }
      prefix = prefix.mul(nominal(value));
      out.push_back(link);
    }
    return true;
  }

  // The base frame's vectors: constant 3-vectors (no angle, no parameter) that the chain
  // does not use (the chain's own axes are drawn with it): the Earth rate, gravity.
  void base_vectors(std::size_t chain, StandChain& out) {
    std::set<std::string> used;
    std::vector<std::string> todo = {m_.definitions[chain].name};
    while (!todo.empty()) {
      const std::string n = todo.back();
      todo.pop_back();
      if (!used.insert(n).second) continue;
      auto it = definition_.find(n);
      if (it == definition_.end()) continue;
      const auto& d = m_.definitions[it->second];
      std::vector<std::string> texts = d.entry_texts;
      if (!d.text.empty()) texts.push_back(d.text);
      for (const auto& t : texts)
        for (const auto& u : stand_names_used(t)) todo.push_back(u);
    }
    for (const auto& d : m_.definitions) {
      if (used.count(d.name) || d.value.rows != 3 || d.value.cols != 1) continue;
      bool constant = true;
      for (const auto& e : d.value.entries) {
        constant = constant && !has_parameter(e);
        for (const auto& a : m_.angles) constant = constant && !e.has(a.symbol);
      }
      if (!constant) continue;
      base_.push_back({d.name, d.value.entries});
      out.base.push_back(source_name(d.name, names_) + " = " + vector_tex(d.value.entries));
    }
  }

  // Each written channel's input axis: the channel evaluated with the chain a general
  // matrix p, the parameters zero. A measurement sum_jk C_jk p_jk (+ a constant) with C of
  // rank one, C = v b^T, measures the base vector v along the instrument's axis b.
  void inputs(std::size_t chain, StandChain& out) const {
    symbolic::Scope scope = scope_;
    symbolic::Value general;
    general.rows = general.cols = 3;
    std::vector<GiNaC::symbol> p;
    for (int i = 0; i < 9; ++i) {
      p.emplace_back("stand_p" + std::to_string(i));
      general.entries.push_back(p.back());
    }
    try {
      scope[m_.definitions[chain].name] = general;
      for (std::size_t d = chain + 1; d < m_.definitions.size(); ++d) {
        const auto& def = m_.definitions[d];
        symbolic::Value v;
        if (!def.text.empty()) {
          v = symbolic::evaluate_expression(def.text, scope, m_.limits);
        } else {
          v.rows = def.value.rows;
          v.cols = def.value.cols;
          for (const auto& t : def.entry_texts) v.entries.push_back(symbolic::evaluate_expression(t, scope, m_.limits).entries.at(0));
          if (v.entries.size() != v.rows * v.cols) return;
        }
        scope[def.name] = v;
      }
    } catch (const std::exception&) {
      return;
    }
    GiNaC::exmap zero;
    for (const auto& q : parameters_) zero[q] = 0;
    GiNaC::exmap no_p;
    for (const auto& s : p) no_p[s] = 0;
    for (const auto& ch : m_.channels) {
      if (ch.mounting && ch.mounting->value != 0) continue;
      ex h;
      try {
        const symbolic::Value v = symbolic::evaluate_expression(ch.text, scope, m_.limits);
        if (!v.is_scalar()) continue;
        h = GiNaC::expand(v.entries[0].subs(zero));
      } catch (const std::exception&) {
        continue;
      }
      GiNaC::matrix C(3, 3);
      ex rest = h;
      bool linear = true;
      for (unsigned i = 0; i < 9 && linear; ++i) {
        if (h.degree(p[i]) > 1) linear = false;
        const ex c = h.coeff(p[i], 1);
        for (const auto& s : p) linear = linear && !c.has(s);
        for (const auto& a : m_.angles) linear = linear && !c.has(a.symbol);
        C(i / 3, i % 3) = c;
        rest -= c * p[i];
      }
      rest = GiNaC::expand(rest);
      for (const auto& s : p) linear = linear && !rest.has(s);
      if (!linear) continue;
      // Rank one: a row with a non-zero entry gives b, every row a multiple of it.
      int j0 = -1, k0 = -1;
      for (unsigned j = 0; j < 3 && j0 < 0; ++j)
        for (unsigned k = 0; k < 3 && k0 < 0; ++k)
          if (!stand_is_zero(C(j, k))) j0 = static_cast<int>(j), k0 = static_cast<int>(k);
      if (j0 < 0) continue;  // the channel does not depend on the chain
      std::vector<ex> b(3), v(3);
      for (unsigned k = 0; k < 3; ++k) b[k] = GiNaC::normal(C(j0, k) / C(j0, k0));
      bool rank_one = true;
      for (unsigned j = 0; j < 3; ++j) {
        v[j] = C(j, k0);
        for (unsigned k = 0; k < 3; ++k) rank_one = rank_one && stand_is_zero(C(j, k) - v[j] * b[k]);
      }
      if (!rank_one) continue;
      StandInput in;
      in.channel = ch.mounting ? ch.base : ch.name;
      // The measured vector: a base vector it is a multiple of (its sign moved into b).
      for (const auto& [name, w] : base_) {
        ex ratio;
        for (unsigned j = 0; j < 3 && ratio.is_zero(); ++j)
          if (!stand_is_zero(w[j])) ratio = GiNaC::normal(v[j] / w[j]);
        if (ratio.is_zero()) continue;
        bool parallel = true;
        for (unsigned j = 0; j < 3; ++j) parallel = parallel && stand_is_zero(v[j] - ratio * w[j]);
        if (!parallel) continue;
        if (GiNaC::is_a<GiNaC::numeric>(ratio) && GiNaC::ex_to<GiNaC::numeric>(ratio).is_negative())
          for (auto& x : b) x = -x;
        in.sensed = source_name(name, names_);
        break;
      }
      if (in.sensed.empty()) in.sensed = vector_tex(v);
      static const char* const axis_names[] = {"X", "Y", "Z"};
      for (unsigned k = 0; k < 3 && in.axis.empty(); ++k) {
        bool unit = true, negative = true;
        for (unsigned i = 0; i < 3; ++i) {
          unit = unit && stand_is_zero(b[i] - (i == k ? 1 : 0));
          negative = negative && stand_is_zero(b[i] + (i == k ? 1 : 0));
        }
        if (unit) in.axis = axis_names[k];
        if (negative) in.axis = std::string("-") + axis_names[k];
      }
      if (in.axis.empty()) in.axis = vector_tex(b);
      out.inputs.push_back(in);
    }
  }
};

// The roles of the stand's rotations, outer to inner.
std::string stand_role(Lang lang, std::size_t k, std::size_t n) {
  if (n == 1) return tr(lang, "stand.axis.only");
  if (k == 0) return tr(lang, "stand.axis.outer");
  if (k + 1 == n) return tr(lang, "stand.axis.inner");
  if (n == 3) return tr(lang, "stand.axis.middle");
  return say(lang, "stand.axis.k", k + 1);
}

}  // namespace

std::optional<StandChain> stand_chain(const symbolic::Model& m, const SourceNames& names, Lang lang) {
  return StandBuilder(m, names, lang).build();
}

std::string stand_figure_latex(const symbolic::Model& m, const SourceNames& names, Lang lang) {
  const std::optional<StandChain> chain = stand_chain(m, names, lang);
  if (!chain) return "\n" + tr(lang, "stand.none") + "\n\n";
  const std::string P = source_name(chain->definition, names);
  std::size_t turns = 0;
  for (const auto& l : chain->links) turns += l.kind == StandLink::Kind::Rotation ? 1 : 0;

  // One row per link (consecutive small rotations share one), between the base and the
  // instrument: a symbol on the left, on the chain's arrow, and its description.
  struct Row {
    std::string style, symbol, text;
  };
  std::vector<Row> rows;
  std::string base = tr(lang, "stand.base");
  if (!chain->base.empty()) {
    std::string v;
    for (const auto& b : chain->base) v += (v.empty() ? "" : ", ") + ("$" + b + "$");
    base += "; " + v;
  }
  rows.push_back({"standbase", "$L$", base});
  // A link after every turn turns with the instrument: one whose axis lies along an
  // instrument's axis at zero angles is about that axis (Psi_X about X), whatever the angles.
  static const char* const axis_names[] = {"X", "Y", "Z"};
  std::size_t first_carried = 0;
  for (std::size_t i = 0; i < chain->links.size(); ++i)
    if (chain->links[i].kind == StandLink::Kind::Rotation || chain->links[i].kind == StandLink::Kind::Mounting)
      first_carried = i + 1;
  auto instrument_axis = [&](std::size_t i) -> std::string {
    if (i < first_carried) return "";
    for (std::size_t a = 0; a < chain->axes.size() && a < 3; ++a)
      if (chain->links[i].direction == chain->axes[a]) return axis_names[a];
    return "";
  };
  std::size_t k = 0;
  for (std::size_t i = 0; i < chain->links.size(); ++i) {
    const StandLink& l = chain->links[i];
    // The axis: a literal one by its direction; a named one with its direction; one that
    // the factors before it turn (written in the instrument's frame) with its direction
    // in the base at zero angles.
    auto axis = [&](const StandLink& x) {
      if (x.axis_is_direction) return "$" + x.direction + "$";
      if (x.written_is_direction) return "$" + x.axis + " = " + x.direction + "$";
      return say(lang, "stand.about", "$" + x.axis + "$", "$" + x.direction + "$");
    };
    switch (l.kind) {
      case StandLink::Kind::Rotation: {
        std::string t = "\\textbf{" + stand_role(lang, k++, turns) + "}: " + say(lang, "stand.turn", "$" + l.angle + "$", axis(l));
        if (l.fixed_angle) t += " " + tr(lang, "stand.fixed");
        rows.push_back({"standturn", "$" + l.angle + "$", t});
        break;
      }
      case StandLink::Kind::Mounting: {
        std::string values;
        for (const auto& a : m.angles)
          if (a.discrete() && !l.angle_names.empty() && a.name == l.angle_names.front())
            for (double d : a.values_deg)
              values += (values.empty() ? "" : std::string(number_separator(lang))) + decimal_comma(lang, degrees_text(d)) + "^\\circ";
        rows.push_back({"standmount", "$" + l.angle + "$",
                        "\\textbf{" + tr(lang, "stand.mounting") + "}: " + say(lang, "stand.turn", "$" + l.angle + "$", axis(l)) +
                            ", $" + l.angle + " \\in \\{" + values + "\\}$"});
        break;
      }
      case StandLink::Kind::Small: {
        std::string t, sym;
        std::size_t j = i;
        for (; j < chain->links.size() && chain->links[j].kind == StandLink::Kind::Small; ++j) {
          const StandLink& s = chain->links[j];
          const std::string named = instrument_axis(j);
          const std::string where = !named.empty() ? named
                                    : s.written_is_direction && !s.axis_is_direction ? s.axis
                                                                                      : s.direction;
          const std::string one = s.axis.empty() ? "$" + s.angle + "$"
                                                 : say(lang, "stand.small.one", "$" + s.angle + "$", "$" + where + "$");
          t += (t.empty() ? "" : ", ") + one;
        }
        i = j - 1;
        rows.push_back({"standsmall", "", tr(lang, "stand.small") + ": " + t});
        break;
      }
      case StandLink::Kind::Fixed:
      {
        // A named factor with its definition: P0 = [o | u | v].
        std::string t = latex_source(l.text, names);
        for (const auto& d : m.definitions)
          if (d.name == l.text && !d.text.empty()) t += " = " + latex_source(d.text, names);
        rows.push_back({"standfixed", "", tr(lang, "stand.fixedfactor") + ": $" + decimal_comma(lang, t) + "$"});
      }
        break;
    }
  }
  // The instrument: its axes at zero angles, and the channels along them.
  std::string inst = "\\textbf{" + tr(lang, "stand.instrument") + "}: " + tr(lang, "stand.axes") + " ";
  for (std::size_t a = 0; a < chain->axes.size(); ++a)
    inst += (a ? ", " : "") + std::string("\\mbox{$") + axis_names[a] + " = " + chain->axes[a] + "$}";
  if (!chain->inputs.empty()) {
    // Channels along the same axis together: X: W_X (Omega_L), F_X (f_L).
    std::vector<std::string> order;
    std::map<std::string, std::string> along;
    for (const auto& in : chain->inputs) {
      if (!along.count(in.axis)) order.push_back(in.axis);
      std::string& s = along[in.axis];
      s += (s.empty() ? "" : ", ") + ("$" + source_name(in.channel, names) + "$ ($" + in.sensed + "$)");
    }
    std::string list;
    for (const auto& a : order) list += (list.empty() ? "" : "; ") + ("$" + a + "$: " + along[a]);
    inst += ";\\\\ " + tr(lang, "stand.inputs") + ": " + list;
  }
  rows.push_back({"standinst", "$X\\,Y\\,Z$", inst});

  std::string s = "\n" + say(lang, "stand.intro", "$" + P + "$") + "\n";
  s += "\\begin{figure}[htbp]\n\\centering\n\\small\n\\begin{tikzpicture}[\n"
       "  standtext/.style={anchor=north west, text width=0.8\\linewidth, align=left, minimum height=9mm, inner sep=1pt},\n"
       "  standbase/.style={draw, thick, minimum width=9mm, minimum height=6mm, fill=black!15},\n"
       "  standturn/.style={draw, thick, circle, minimum size=9mm, inner sep=0pt},\n"
       "  standmount/.style={draw, thick, double, circle, minimum size=9mm, inner sep=0pt},\n"
       "  standsmall/.style={draw, dashed, circle, minimum size=4mm, inner sep=0pt},\n"
       "  standfixed/.style={draw, minimum width=5mm, minimum height=5mm, inner sep=0pt},\n"
       "  standinst/.style={draw, thick, fill=black!8, minimum width=11mm, minimum height=7mm, inner sep=1pt, font=\\scriptsize}]\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string n = std::to_string(r);
    if (r == 0)
      s += "\\node[standtext] (t0) at (1.2,0) {" + rows[r].text + "};\n";
    else
      s += "\\node[standtext] (t" + n + ") at ([yshift=-2.5mm]t" + std::to_string(r - 1) + ".south west) {" + rows[r].text + "};\n";
    s += "\\node[" + rows[r].style + "] (s" + n + ") at (0,0 |- t" + n + ".west) {" + rows[r].symbol + "};\n";
    if (r > 0) s += "\\draw[-{Stealth[length=2mm]}, thick] (s" + std::to_string(r - 1) + ") -- (s" + n + ");\n";
  }
  s += "\\end{tikzpicture}\n\\caption{" + say(lang, "stand.caption", "$" + P + "$") + "}\n\\label{fig:stand}\n\\end{figure}\n\n";
  return s;
}

}  // namespace harmonid::reports
