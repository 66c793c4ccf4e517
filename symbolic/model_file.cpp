#include "symbolic/model_file.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "symbolic/linearize.h"
#include "symbolic/regressors.h"

namespace harmonid::symbolic {

namespace {

constexpr std::size_t kMaxFileBytes = 16u << 20;

// Records where the second YAML document of a text starts (its first node, else the
// document start); ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark second = YAML::Mark::null_mark();
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count_ == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (count_ == 2 && !node_seen_) {
      node_seen_ = true;
      if (!mark.is_null()) second = mark;
    }
  }
  int count_ = 0;
  bool node_seen_ = false;
};


class Loader {
 public:
  Loader(std::string file, const Limits& limits) : file_(std::move(file)), limits_(limits) {}

  Model load(const std::string& text) {
    text_ = text;
    line_starts_.assign(1, 0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
    YAML::Node root;
    std::size_t documents = 0;
    YAML::Mark second_document;
    try {
      root = YAML::Load(text);
      // Count the documents with a bounded number of parser steps: YAML::LoadAll never ends
      // on some malformed text (a stray `]` at document level yields empty documents forever).
      std::istringstream in(text);
      YAML::Parser parser(in);
      DocumentStarts starts;
      while (documents < 2 && parser.HandleNextDocument(starts)) ++documents;
      second_document = starts.second;
    } catch (const YAML::ParserException& e) {
      const bool known = !e.mark.is_null();
      throw InputError(Place{file_, "", known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0},
                       "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
      throw InputError(Place{file_, "", 0, 0}, std::string("cannot read YAML: ") + e.what());
    }
    if (documents == 0) throw InputError(Place{file_, "", 0, 0}, "the model file is empty");
    if (documents > 1)
      throw InputError(Place{file_, "", second_document.line + 1,
                             second_document.column + 1},
                       "a model file holds one YAML document; another one (or text the YAML "
                       "parser reads as one, such as an unmatched bracket) starts here");
    if (!root.IsMap()) fail(root, "", "a model file must be a YAML mapping of keys");
    check_keys(root, "",
               {"name", "title", "source", "angles", "constants", "parameters", "interest", "latex",
                "definitions", "measurements", "noise", "linearize", "typical", "descriptions", "units",
                "claims", "quantities", "references"});
    m_.file = file_;
    m_.limits = limits_;
    load_header(root);
    load_angles(require(root, "angles", ""));
    if (root["constants"]) load_constants(root["constants"]);
    load_parameters(require(root, "parameters", ""));
    if (root["interest"]) load_interest(root["interest"]);
    if (root["latex"]) load_latex(root["latex"]);
    if (root["linearize"]) m_.linearize = boolean(root["linearize"], "linearize");
    if (root["typical"]) load_typical(root["typical"]);
    if (root["descriptions"]) load_descriptions(root["descriptions"]);
    if (root["units"]) load_units(root["units"]);
    load_constant_values();
    if (root["definitions"]) load_definitions(root["definitions"]);
    load_measurements(require(root, "measurements", ""));
    if (root["noise"]) load_noise(root["noise"]);
    if (root["claims"]) load_claims(root["claims"]);
    if (root["quantities"]) load_quantities(root["quantities"]);
    expand_mountings();
    extract_regressors(m_, limits_);  // affine and trigonometric, or an InputError
    return std::move(m_);
  }

 private:
  std::string file_;
  const Limits& limits_;
  std::string text_;                      // the file's text, to place errors in expressions
  std::vector<std::size_t> line_starts_;  // offsets of the lines of text_
  Model m_;
  Scope scope_;
  std::map<std::string, std::string> taken_;  // name -> key path where it was defined

  Place at(const YAML::Node& n, const std::string& path) const {
    const YAML::Mark mk = n.Mark();
    const bool known = mk.line >= 0 && !mk.is_null();
    return Place{file_, path, known ? mk.line + 1 : 0, known ? mk.column + 1 : 0};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& path,
                         const std::string& msg) const {
    throw InputError(at(n, path), msg);
  }
  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) {
    YAML::Node n = map[key];
    if (!n) fail(map, path, "missing required key '" + join(path, key) + "'");
    return n;
  }

  // Rejects unknown and duplicate keys of a mapping.
  void check_keys(const YAML::Node& map, const std::string& path,
                  const std::set<std::string>& allowed) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = scalar_key(it->first, path);
      if (!seen.insert(key).second) fail(it->first, join(path, key), "duplicate key '" + key + "'");
      if (!allowed.empty() && !allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(it->first, join(path, key),
             "unknown key '" + key + "' (expected one of: " + list + ")");
      }
    }
  }

  std::string scalar_key(const YAML::Node& key, const std::string& path) const {
    if (!key.IsScalar()) fail(key, path, "a key must be a plain name");
    return key.Scalar();
  }

  std::string scalar(const YAML::Node& n, const std::string& path) const {
    if (n.IsNull()) fail(n, path, "expected a value, found none");
    if (!n.IsScalar()) fail(n, path, "expected a single value, not a list or mapping");
    check_closed(n, path);
    return n.Scalar();
  }

  // A text for the reports: one string for both languages, or {en: ..., ru: ...} (either
  // may be left out; the other stands in for it).
  void wording(const YAML::Node& n, const std::string& path, std::string& en, std::string& ru) {
    if (!n.IsMap()) {
      en = ru = scalar(n, path);
      return;
    }
    check_keys(n, path, {"en", "ru"});
    if (n["en"]) en = scalar(n["en"], path + ".en");
    if (n["ru"]) ru = scalar(n["ru"], path + ".ru");
    if (!n["en"] && !n["ru"]) fail(n, path, "expected a text, or a mapping such as {en: latitude, ru: широта}");
    if (!n["en"]) en = ru;
    if (!n["ru"]) ru = en;
  }

  bool boolean(const YAML::Node& n, const std::string& path) const {
    const std::string s = scalar(n, path);
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
    fail(n, path, "expected true or false, not '" + s + "'");
  }

  double number(const YAML::Node& n, const std::string& path) const {
    const std::string s = scalar(n, path);
    try {
      Value v = evaluate_expression(s, {}, limits_);
      const GiNaC::ex e = GiNaC::evalf(v.entries[0]);
      if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real()) {
        const double d = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
        if (std::isfinite(d)) return d;
      }
    } catch (const ExpressionError&) {
    }
    fail(n, path, "expected a number, not '" + s + "'");
  }

  void claim(const std::string& name, const YAML::Node& n, const std::string& path) {
    if (!is_identifier(name))
      fail(n, path,
           "'" + name +
               "' is not a valid name (letters, digits and '_', not starting with a digit)");
    if (is_reserved_name(name))
      fail(n, path, "'" + name + "' is reserved: it names a function or a built-in constant");
    auto it = taken_.find(name);
    if (it != taken_.end()) fail(n, path, "'" + name + "' is already defined at " + it->second);
    taken_[name] = path;
  }

  void load_header(const YAML::Node& root) {
    const YAML::Node name = require(root, "name", "");
    m_.name = scalar(name, "name");
    static const std::regex ok("[A-Za-z0-9_-]+");
    if (!std::regex_match(m_.name, ok))
      fail(name, "name", "a model name may hold only letters, digits, '-' and '_'");
    if (root["title"]) wording(root["title"], "title", m_.title, m_.title_ru);
    if (root["source"]) wording(root["source"], "source", m_.source, m_.source_ru);
    if (root["references"]) load_references(root["references"]);
  }

  void load_angles(const YAML::Node& node) {
    if (!node.IsMap() || node.size() == 0)
      fail(node, "angles", "'angles' must map at least one angle name to its description");
    check_keys(node, "angles", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      Angle a;
      a.name = it->first.Scalar();
      const std::string path = "angles." + a.name;
      claim(a.name, it->first, path);
      a.symbol = GiNaC::realsymbol(a.name);
      a.latex = a.name;
      const YAML::Node v = it->second;
      if (v && !v.IsNull()) {
        if (!v.IsMap()) fail(v, path, "expected a mapping such as {latex: '\\alpha_1'}");
        check_keys(v, path, {"latex", "description", "fixed", "range", "values"});
        if (v["latex"]) a.latex = scalar(v["latex"], path + ".latex");
        if (v["description"]) wording(v["description"], path + ".description", a.description, a.description_ru);
        if (v["fixed"]) a.fixed = boolean(v["fixed"], path + ".fixed");
        if (v["range"]) {
          const YAML::Node r = v["range"];
          if (!r.IsSequence() || r.size() != 2)
            fail(r, path + ".range", "a range is [min, max] in degrees");
          a.min_deg = number(r[0], path + ".range[0]");
          a.max_deg = number(r[1], path + ".range[1]");
          if (!(a.min_deg < a.max_deg))
            fail(r, path + ".range", "the range's minimum must be below its maximum");
        }
        if (v["values"]) load_values(v["values"], path + ".values", a);
      }
      scope_[a.name] = Value::scalar(a.symbol);
      m_.angles.push_back(std::move(a));
    }
  }

  // The values of a discrete angle (the mountings of the block): exact numbers of degrees,
  // distinct modulo 360, within the range, on a program angle, one such angle per model.
  static constexpr std::size_t kMaxValues = 8;
  std::vector<std::string> value_texts_;  // as written, for the copies' channel names

  void load_values(const YAML::Node& n, const std::string& path, Angle& a) {
    if (a.fixed)
      fail(n, path, "a fixed angle keeps one value for a whole program; values are for a program angle");
    for (const auto& other : m_.angles)
      if (other.discrete())
        fail(n, path, "only one angle may have values; '" + other.name + "' has them already");
    if (!n.IsSequence() || n.size() < 2)
      fail(n, path, "values is a list of at least two angles in degrees, such as [0, 90, 180]");
    if (n.size() > kMaxValues)
      fail(n, path, "at most " + std::to_string(kMaxValues) + " values, not " + std::to_string(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      const std::string s = scalar(n[i], p);
      GiNaC::numeric exact;
      bool ok = false;
      try {
        const Value v = evaluate_expression(s, {}, limits_);
        if (v.is_scalar() && GiNaC::is_a<GiNaC::numeric>(v.entries[0])) {
          exact = GiNaC::ex_to<GiNaC::numeric>(v.entries[0]);
          ok = exact.is_rational();
        }
      } catch (const ExpressionError&) {
      }
      if (!ok) fail(n[i], p, "expected a rational number of degrees, not '" + s + "'");
      const double d = exact.to_double();
      if (d < a.min_deg - 1e-9 || d > a.max_deg + 1e-9)
        fail(n[i], p, "the value " + s + " is outside the angle's range");
      if (const auto k = a.value_index(d))
        fail(n[i], p, "the value " + s + " is given twice (as " + path + "[" + std::to_string(*k) + "], modulo 360 deg)");
      a.values_deg.push_back(d);
      a.values_exact.push_back(exact);
      value_texts_.push_back(s);
    }
  }

  // One copy of each written channel per value of the discrete angle, value by value, the
  // value substituted exactly (90 deg gives sin 1, cos 0; 30 deg gives cos sqrt(3)/2).
  void expand_mountings() {
    const auto d = m_.discrete_angle();
    if (!d) return;
    const Angle& a = m_.angles[*d];
    std::vector<Channel> written = std::move(m_.channels);
    m_.channels.clear();
    for (std::size_t i = 0; i < a.values_deg.size(); ++i) {
      const GiNaC::ex value = a.values_exact[i] * GiNaC::Pi / 180;
      for (const Channel& w : written) {
        Channel ch = w;
        ch.base = w.name;
        ch.name = w.name + "@" + a.name + "=" + value_texts_[i];
        ch.expression = w.expression.subs(a.symbol == value);
        if (m_.linearize) ch.exact = w.exact.subs(a.symbol == value);
        ch.mounting = Channel::Mounting{*d, i};
        m_.channels.push_back(std::move(ch));
      }
    }
  }

  std::map<std::string, YAML::Node> constant_nodes_;
  std::map<std::string, std::string> constant_paths_;

  void load_constants(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsMap()) fail(node, "constants", "'constants' must be a mapping of names");
    check_keys(node, "constants", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      Constant c;
      c.name = it->first.Scalar();
      const std::string path = "constants." + c.name;
      claim(c.name, it->first, path);
      c.symbol = GiNaC::realsymbol(c.name);
      c.latex = c.name;
      const YAML::Node v = it->second;
      if (v.IsScalar()) {
        c.value_text = v.Scalar();
        constant_nodes_[c.name] = v;
        constant_paths_[c.name] = path;
      } else if (v.IsMap()) {
        check_keys(v, path, {"value", "latex", "description", "unit"});
        if (v["value"]) {
          c.value_text = scalar(v["value"], path + ".value");
          constant_nodes_[c.name] = v["value"];
          constant_paths_[c.name] = path + ".value";
        }
        if (v["latex"]) c.latex = scalar(v["latex"], path + ".latex");
        if (v["description"]) wording(v["description"], path + ".description", c.description, c.description_ru);
        if (v["unit"]) wording(v["unit"], path + ".unit", c.unit, c.unit_ru);
      } else if (!v.IsNull()) {
        fail(v, path, "expected a value or a mapping such as {value: 15.04, latex: '\\Omega'}");
      }
      scope_[c.name] = Value::scalar(c.symbol);
      m_.constants.push_back(std::move(c));
    }
  }

  void load_parameters(const YAML::Node& node) {
    if (!node.IsMap() || node.size() == 0)
      fail(node, "parameters", "'parameters' must map group names to lists of parameter names");
    check_keys(node, "parameters", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      Group g;
      g.name = it->first.Scalar();
      const std::string path = "parameters." + g.name;
      claim(g.name, it->first, path);
      const YAML::Node list = it->second;
      if (!list.IsSequence())
        fail(list, path, "a group is a list of parameter names, e.g. [w0, wX]");
      if (list.size() == 0) fail(list, path, "a group needs at least one parameter");
      Value column{list.size(), 1, {}};
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string ppath = path + "[" + std::to_string(i) + "]";
        Parameter p;
        p.name = scalar(list[i], ppath);
        claim(p.name, list[i], ppath);
        if (m_.parameters.size() >= limits_.max_parameters)
          fail(list[i], ppath,
               "more than " + std::to_string(limits_.max_parameters) +
                   " parameters (the limit; raise it with --max-parameters)");
        p.group = g.name;
        p.latex = p.name;
        p.symbol = GiNaC::realsymbol(p.name);
        scope_[p.name] = Value::scalar(p.symbol);
        column.entries.push_back(p.symbol);
        g.members.push_back(m_.parameters.size());
        m_.parameters.push_back(std::move(p));
      }
      scope_[g.name] = column;
      m_.groups.push_back(std::move(g));
    }
  }

  void load_interest(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, "interest", "'interest' is a list of groups or parameters, e.g. [w]");
    for (auto& p : m_.parameters) p.interest = false;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "interest[" + std::to_string(i) + "]";
      const std::string name = scalar(node[i], path);
      bool found = false;
      for (const auto& g : m_.groups)
        if (g.name == name) {
          for (std::size_t k : g.members) m_.parameters[k].interest = true;
          found = true;
        }
      if (auto k = m_.find_parameter(name)) {
        m_.parameters[*k].interest = true;
        found = true;
      }
      if (!found)
        fail(node[i], path, "'" + name + "' is neither a parameter group nor a parameter");
    }
  }

  void load_latex(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "latex", "'latex' maps names to their LaTeX form");
    check_keys(node, "latex", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = "latex." + name;
      const std::string tex = scalar(it->second, path);
      if (auto k = m_.find_parameter(name))
        m_.parameters[*k].latex = tex;
      else if (auto a = m_.find_angle(name))
        m_.angles[*a].latex = tex;
      else if (auto c = m_.find_constant(name))
        m_.constants[*c].latex = tex;
      else
        fail(it->first, path, "'" + name + "' is not a parameter, angle or constant of this model");
    }
  }

  void load_typical(const YAML::Node& node) {
    if (!m_.linearize)
      fail(node, "typical",
           "'typical' sizes the terms that linearization drops: it needs 'linearize: true'");
    if (!node.IsMap())
      fail(node, "typical", "'typical' maps parameters (or groups) to typical magnitudes");
    check_keys(node, "typical", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = "typical." + name;
      const double v = number(it->second, path);
      if (!(v > 0)) fail(it->second, path, "a typical magnitude must be positive");
      std::vector<std::size_t> members;
      for (const auto& g : m_.groups)
        if (g.name == name) members = g.members;
      if (auto k = m_.find_parameter(name)) members = {*k};
      if (members.empty())
        fail(it->first, path, "'" + name + "' is neither a parameter group nor a parameter");
      for (std::size_t k : members) m_.parameters[k].typical = v;
    }
  }

  // What the parameter groups and the parameters are: group or parameter name -> text (or
  // {en: ..., ru: ...}).
  void load_descriptions(const YAML::Node& node) {
    if (!node.IsMap())
      fail(node, "descriptions",
           "'descriptions' maps parameter groups and parameters to what they are, e.g. {w: drift coefficients}");
    check_keys(node, "descriptions", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = "descriptions." + name;
      if (auto k = m_.find_parameter(name)) {
        wording(it->second, path, m_.parameters[*k].description, m_.parameters[*k].description_ru);
        continue;
      }
      Group* g = nullptr;
      for (auto& x : m_.groups)
        if (x.name == name) g = &x;
      if (!g) fail(it->first, path, "'" + name + "' is neither a parameter group nor a parameter");
      wording(it->second, path, g->description, g->description_ru);
    }
  }

  // The reference list: a list of {authors, title, where, year}, the source first.
  void load_references(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, "references",
           "'references' is a list of entries such as {authors: ..., title: ..., where: ..., year: 2005}");
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node r = node[i];
      const std::string path = "references[" + std::to_string(i) + "]";
      if (!r.IsMap()) fail(r, path, "a reference is a mapping with 'authors' and 'title', and optional 'where' and 'year'");
      check_keys(r, path, {"authors", "title", "where", "year"});
      Reference ref;
      wording(require(r, "authors", path), path + ".authors", ref.authors, ref.authors_ru);
      wording(require(r, "title", path), path + ".title", ref.title, ref.title_ru);
      if (r["where"]) wording(r["where"], path + ".where", ref.where, ref.where_ru);
      if (r["year"]) {
        ref.year = scalar(r["year"], path + ".year");
        static const std::regex year("[0-9]{4}");
        if (!std::regex_match(ref.year, year)) fail(r["year"], path + ".year", "a year is four digits, not '" + ref.year + "'");
      }
      m_.references.push_back(std::move(ref));
    }
  }

  // The units of the parameters: group or parameter name -> unit (or {en: ..., ru: ...}); a
  // parameter's own entry wins over its group's.
  void load_units(const YAML::Node& node) {
    if (!node.IsMap())
      fail(node, "units", "'units' maps parameters (or groups) to their units, e.g. {w: deg/h}");
    check_keys(node, "units", {});
    std::vector<bool> own(m_.parameters.size(), false);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = "units." + name;
      std::string en, ru;
      wording(it->second, path, en, ru);
      if (auto k = m_.find_parameter(name)) {
        m_.parameters[*k].unit = en;
        m_.parameters[*k].unit_ru = ru;
        own[*k] = true;
        continue;
      }
      const Group* g = nullptr;
      for (const auto& x : m_.groups)
        if (x.name == name) g = &x;
      if (!g) fail(it->first, path, "'" + name + "' is neither a parameter group nor a parameter");
      for (std::size_t k : g->members)
        if (!own[k]) {
          m_.parameters[k].unit = en;
          m_.parameters[k].unit_ru = ru;
        }
    }
  }

  // Where the character at `index` of the scalar `text` written at node `n` is in the
  // file's text: follows the source from the node's mark, allowing for quotes and for the
  // folding of line breaks (a plain or quoted scalar written over several lines). Empty
  // when the source does not match the text (escape sequences, block scalars, tags).
  // `quote` is set to the quote character of a quoted scalar, else to 0.
  std::optional<std::size_t> source_offset(const YAML::Node& n, const std::string& text,
                                           std::size_t index, char& quote) const {
    quote = 0;
    const YAML::Mark mk = n.Mark();
    if (mk.is_null() || mk.line < 0 || static_cast<std::size_t>(mk.line) >= line_starts_.size())
      return std::nullopt;
    std::size_t j = line_starts_[mk.line] + static_cast<std::size_t>(mk.column);
    if (j > text_.size()) return std::nullopt;
    if (n.Tag() == "!") {
      if (j >= text_.size() || (text_[j] != '\'' && text_[j] != '"')) return std::nullopt;
      quote = text_[j++];
    } else if (n.Tag() != "?") {
      return std::nullopt;
    }
    auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    std::size_t i = 0;
    while (i < index) {
      if (j >= text_.size()) return std::nullopt;
      const char t = text[i];
      const char c = text_[j];
      if (t == ' ' || t == '\n') {
        // A line break in the source folds into one space (or into newlines).
        std::size_t k = j;
        while (k < text_.size() && is_blank(text_[k])) ++k;
        if (k < text_.size() && text_[k] == '\n') {
          while (k < text_.size() && (is_blank(text_[k]) || text_[k] == '\n')) ++k;
          j = k;
          while (i < text.size() && (text[i] == ' ' || text[i] == '\n')) ++i;
          continue;
        }
      }
      if (quote == '\'' && t == '\'') {
        if (text_.compare(j, 2, "''") != 0) return std::nullopt;
        j += 2;
        ++i;
        continue;
      }
      if (t != c || (quote && c == quote) || (quote == '"' && c == '\\')) return std::nullopt;
      ++i;
      ++j;
    }
    return j;
  }

  // The 1-based line and column of the character at `index` of the scalar `text` at `n`.
  bool locate(const YAML::Node& n, const std::string& text, std::size_t index, int& line,
              int& column) const {
    char quote = 0;
    const auto j = source_offset(n, text, index, quote);
    if (!j) return false;
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), *j);
    const std::size_t l = static_cast<std::size_t>(it - line_starts_.begin()) - 1;
    line = static_cast<int>(l) + 1;
    column = static_cast<int>(*j - line_starts_[l]) + 1;
    return true;
  }

  // yaml-cpp 0.7 accepts a quoted scalar left open at the end of the file.
  void check_closed(const YAML::Node& n, const std::string& path) const {
    char quote = 0;
    const auto j = source_offset(n, n.Scalar(), n.Scalar().size(), quote);
    if (j && quote && (*j >= text_.size() || text_[*j] != quote))
      fail(n, path, std::string("the quoted value has no closing ") + quote);
  }

  // Translates an expression error into the file's line and column.
  [[noreturn]] void expression_failed(const YAML::Node& n, const std::string& path,
                                      const std::string& text, const ExpressionError& e) const {
    Place p = at(n, path);
    const std::size_t index = e.column() > 0 ? static_cast<std::size_t>(e.column() - 1) : 0;
    int line = 0, column = 0;
    if (index <= text.size() && locate(n, text, index, line, column)) {
      p.line = line;
      p.column = column;
      throw InputError(p, e.what());
    }
    throw InputError(p, std::string(e.what()) + " (character " + std::to_string(e.column()) +
                            " of the expression)");
  }

  Value expression(const YAML::Node& n, const std::string& path, const Scope& scope) const {
    const std::string text = scalar(n, path);
    try {
      return evaluate_expression(text, scope, limits_);
    } catch (const ExpressionError& e) {
      expression_failed(n, path, text, e);
    }
  }

  // The name written at the 1-based `column` of `text`, if an identifier starts there.
  static std::string name_at(const std::string& text, int column) {
    std::size_t i = column > 0 ? static_cast<std::size_t>(column - 1) : text.size();
    std::size_t j = i;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
      ++j;
    return j > i ? text.substr(i, j - i) : std::string();
  }

  void load_constant_values() {
    Scope cscope;
    for (const auto& c : m_.constants) cscope[c.name] = Value::scalar(c.symbol);
    for (auto& c : m_.constants) {
      if (c.value_text.empty()) continue;
      const YAML::Node& n = constant_nodes_.at(c.name);
      const std::string& path = constant_paths_.at(c.name);
      Value v;
      try {
        v = evaluate_expression(c.value_text, cscope, limits_);
      } catch (const ExpressionError& e) {
        // A constant's value may use only constants: say so when it names something else.
        const std::string name = name_at(c.value_text, e.column());
        const auto it = taken_.find(name);
        if (!name.empty() && it != taken_.end() && !cscope.count(name)) {
          const std::string what = it->second.rfind("angles.", 0) == 0 ? "an angle"
                                   : it->second.find('[') != std::string::npos
                                       ? "a parameter"
                                       : "a parameter group";
          expression_failed(
              n, path, c.value_text,
              ExpressionError(e.column(), "'" + name + "' is " + what +
                                              ": a constant's value may use only "
                                              "numbers, pi, deg and other constants"));
        }
        expression_failed(n, path, c.value_text, e);
      }
      if (!v.is_scalar()) fail(n, path, "a constant's value must be a scalar");
      c.value = v.entries[0];
    }
    // Cycles: a constant may use others written anywhere, but not itself through them.
    const std::size_t count = m_.constants.size();
    std::vector<std::vector<std::size_t>> uses(count);
    for (std::size_t i = 0; i < count; ++i) {
      const Constant& c = m_.constants[i];
      if (c.value_text.empty()) continue;
      for (std::size_t j = 0; j < count; ++j)
        if (c.value.has(m_.constants[j].symbol)) uses[i].push_back(j);
    }
    std::vector<int> state(count, 0);  // 0 unvisited, 1 on the path, 2 done
    for (std::size_t root = 0; root < count; ++root) {
      if (state[root] != 0) continue;
      std::vector<std::pair<std::size_t, std::size_t>> path{{root, 0}};  // constant, next use
      state[root] = 1;
      while (!path.empty()) {
        auto& [i, next] = path.back();
        if (next == uses[i].size()) {
          state[i] = 2;
          path.pop_back();
          continue;
        }
        const std::size_t j = uses[i][next++];
        if (state[j] == 1) {
          std::string cycle;
          bool on = false;
          for (const auto& step : path) {
            on = on || step.first == j;
            if (on) cycle += m_.constants[step.first].name + " -> ";
          }
          cycle += m_.constants[j].name;
          const std::string& name = m_.constants[j].name;
          fail(constant_nodes_.at(name), constant_paths_.at(name),
               "the value of '" + name + "' depends on itself: " + cycle);
        }
        if (state[j] == 0) {
          state[j] = 1;
          path.push_back({j, 0});
        }
      }
    }
  }

  void load_definitions(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsMap()) fail(node, "definitions", "'definitions' is a mapping of names to values");
    check_keys(node, "definitions", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      Definition d;
      d.name = it->first.Scalar();
      const std::string path = "definitions." + d.name;
      claim(d.name, it->first, path);
      const YAML::Node v = it->second;
      if (v.IsScalar()) {
        d.text = v.Scalar();
        d.value = expression(v, path, scope_);
      } else if (v.IsSequence()) {
        d.value = matrix(v, path);
        for (std::size_t i = 0; i < v.size(); ++i) {  // the entries as written, for reports
          if (!v[i].IsSequence()) {
            d.entry_texts.push_back(v[i].Scalar());
            continue;
          }
          for (std::size_t j = 0; j < v[i].size(); ++j) d.entry_texts.push_back(v[i][j].Scalar());
        }
      } else {
        fail(v, path, "a definition is an expression, a list of rows, or a flat list (a column)");
      }
      scope_[d.name] = d.value;
      m_.definitions.push_back(std::move(d));
    }
  }

  GiNaC::ex entry(const YAML::Node& n, const std::string& path) const {
    Value v = expression(n, path, scope_);
    if (!v.is_scalar())
      fail(n, path, "a matrix entry must be a scalar, not a " + v.shape() + " value");
    return v.entries[0];
  }

  Value matrix(const YAML::Node& v, const std::string& path) const {
    if (v.size() == 0) fail(v, path, "an empty list is not a matrix");
    const bool rows = v[0].IsSequence();
    if (v.size() > limits_.max_entries) fail(v, path, "matrix too large");
    Value out;
    if (!rows) {  // a column vector
      out.rows = v.size();
      out.cols = 1;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string p = path + "[" + std::to_string(i) + "]";
        if (v[i].IsSequence())
          fail(v[i], p, "mixes rows and single entries: write every row as a list");
        out.entries.push_back(entry(v[i], p));
      }
      return out;
    }
    out.rows = v.size();
    out.cols = v[0].size();
    if (out.cols == 0) fail(v[0], path + "[0]", "an empty row");
    if (out.rows * out.cols > limits_.max_entries) fail(v, path, "matrix too large");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      if (!v[i].IsSequence())
        fail(v[i], p, "mixes rows and single entries: write every row as a list");
      if (v[i].size() != out.cols)
        fail(v[i], p,
             "row " + std::to_string(i) + " has " + std::to_string(v[i].size()) +
                 " entries, row 0 has " + std::to_string(out.cols));
      for (std::size_t j = 0; j < v[i].size(); ++j)
        out.entries.push_back(entry(v[i][j], p + "[" + std::to_string(j) + "]"));
    }
    return out;
  }

  // The source's claims (symbolic/claim.h): a list of mappings, each with its `kind`, the
  // source's `where`, and the keys of that kind; nothing else.
  void load_claims(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, "claims", "'claims' is a list of the source's statements, e.g. [{kind: block, parameters: [w0, wY], where: eq. (3)}]");
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "claims[" + std::to_string(i) + "]";
      const YAML::Node c = node[i];
      if (!c.IsMap()) fail(c, path, "a claim is a mapping such as {kind: values, angle: alpha2, count: 6, where: p. 3}");
      Claim cl;
      cl.line = at(c, path).line;
      const std::string kind = scalar(require(c, "kind", path), path + ".kind");
      static const std::map<std::string, std::set<std::string>> keys = {
          {"modulation", {"parameters", "by"}},
          {"block", {"name", "parameters"}},
          {"invariance", {"angle", "value", "to"}},
          {"values", {"angle", "count", "counts", "sense"}},
          {"program", {"positions"}},
      };
      const auto k = keys.find(kind);
      if (k == keys.end())
        fail(c["kind"], path + ".kind",
             "unknown kind '" + kind + "' (expected one of: block, invariance, modulation, program, values)");
      std::set<std::string> allowed = k->second;
      allowed.insert({"kind", "where", "note"});
      if (kind != "invariance") allowed.insert("at");
      check_keys(c, path, allowed);
      wording(require(c, "where", path), path + ".where", cl.where, cl.where_ru);
      if (c["note"]) wording(c["note"], path + ".note", cl.note, cl.note_ru);
      if (c["at"]) cl.at = claim_fixed_angles(c["at"], path + ".at");
      if (kind == "modulation") {
        cl.kind = Claim::Kind::modulation;
        cl.parameters = claim_parameters(require(c, "parameters", path), path + ".parameters");
        const YAML::Node by = require(c, "by", path);
        if (!by.IsSequence()) fail(by, path + ".by", "'by' is a list of angles, [] for none");
        cl.angles = claim_angles(by, path + ".by", false);
      } else if (kind == "block") {
        cl.kind = Claim::Kind::block;
        if (c["name"]) {
          cl.name = scalar(c["name"], path + ".name");
          if (!is_identifier(cl.name))
            fail(c["name"], path + ".name", "'" + cl.name + "' is not a valid name (letters, digits and '_', not starting with a digit)");
        }
        cl.parameters = claim_parameters(require(c, "parameters", path), path + ".parameters");
      } else if (kind == "invariance") {
        cl.kind = Claim::Kind::invariance;
        const YAML::Node a = require(c, "angle", path);
        cl.angle = claim_angle(a, path + ".angle");
        if (!m_.angles[cl.angle].fixed)
          fail(a, path + ".angle", "'" + m_.angles[cl.angle].name + "' is a program angle; invariance is a value of a fixed angle");
        cl.value_deg = number(require(c, "value", path), path + ".value");
        const YAML::Node to = require(c, "to", path);
        if (!to.IsSequence() || to.size() == 0)
          fail(to, path + ".to", "'to' lists what the estimates are invariant to: the angle itself (its setting) or parameters, e.g. [A, er3, gP]");
        for (std::size_t j = 0; j < to.size(); ++j) {
          const std::string tp = path + ".to[" + std::to_string(j) + "]";
          const std::string name = scalar(to[j], tp);
          if (auto p = m_.find_parameter(name))
            cl.invariant_parameters.push_back(*p);
          else if (name == m_.angles[cl.angle].name)
            cl.invariant_angles.push_back(cl.angle);
          else
            fail(to[j], tp, "'" + name + "' is neither a parameter nor the angle '" + m_.angles[cl.angle].name + "'");
        }
      } else if (kind == "values") {
        cl.kind = Claim::Kind::values;
        const YAML::Node a = require(c, "angle", path);
        cl.angle = claim_angle(a, path + ".angle");
        if (m_.angles[cl.angle].fixed)
          fail(a, path + ".angle", "'" + m_.angles[cl.angle].name + "' is a fixed angle; values are counted for a program angle");
        if (c["count"] && c["counts"]) fail(c["counts"], path + ".counts", "give 'count' or 'counts', not both");
        if (c["count"]) {
          cl.counts.push_back(claim_count(c["count"], path + ".count"));
        } else if (c["counts"]) {
          const YAML::Node l = c["counts"];
          if (!l.IsSequence() || l.size() == 0) fail(l, path + ".counts", "'counts' is a list of numbers of values, e.g. [3, 4, 5]");
          for (std::size_t j = 0; j < l.size(); ++j) {
            const int n = claim_count(l[j], path + ".counts[" + std::to_string(j) + "]");
            if (!cl.counts.empty() && n <= cl.counts.back())
              fail(l[j], path + ".counts[" + std::to_string(j) + "]", "the counts must increase");
            cl.counts.push_back(n);
          }
        } else {
          fail(c, path, "missing required key '" + path + ".count' (or '" + path + ".counts')");
        }
        if (c["sense"]) {
          const std::string s = scalar(c["sense"], path + ".sense");
          if (s == "sufficient")
            cl.sense = Claim::Sense::sufficient;
          else if (s == "minimal")
            cl.sense = Claim::Sense::minimal;
          else
            fail(c["sense"], path + ".sense", "expected sufficient or minimal, not '" + s + "'");
        }
        claim_every_fixed_angle(c, cl, path);
      } else {
        cl.kind = Claim::Kind::program;
        const YAML::Node n = require(c, "positions", path);
        cl.positions = static_cast<std::size_t>(claim_count(n, path + ".positions"));
        claim_every_fixed_angle(c, cl, path);
      }
      m_.claims.push_back(std::move(cl));
    }
  }

  std::size_t claim_angle(const YAML::Node& n, const std::string& path) const {
    const std::string name = scalar(n, path);
    auto a = m_.find_angle(name);
    if (!a) fail(n, path, "'" + name + "' is not an angle of this model");
    return *a;
  }

  std::vector<std::size_t> claim_angles(const YAML::Node& l, const std::string& path, bool nonempty) const {
    if (!l.IsSequence() || (nonempty && l.size() == 0)) fail(l, path, "expected a list of angles, e.g. [alpha1, alpha2]");
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < l.size(); ++j) {
      const std::string p = path + "[" + std::to_string(j) + "]";
      const std::size_t a = claim_angle(l[j], p);
      if (std::find(out.begin(), out.end(), a) != out.end()) fail(l[j], p, "'" + m_.angles[a].name + "' is listed twice");
      out.push_back(a);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // A list of parameters and groups (a group stands for its members), each at most once.
  std::vector<std::size_t> claim_parameters(const YAML::Node& l, const std::string& path) const {
    if (!l.IsSequence() || l.size() == 0) fail(l, path, "expected a list of parameters or groups, e.g. [w0, wY]");
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < l.size(); ++j) {
      const std::string p = path + "[" + std::to_string(j) + "]";
      const std::string name = scalar(l[j], p);
      std::vector<std::size_t> members;
      for (const auto& g : m_.groups)
        if (g.name == name) members = g.members;
      if (auto k = m_.find_parameter(name)) members = {*k};
      if (members.empty()) fail(l[j], p, "'" + name + "' is neither a parameter nor a parameter group");
      for (std::size_t k : members) {
        if (std::find(out.begin(), out.end(), k) != out.end())
          fail(l[j], p, "'" + m_.parameters[k].name + "' is listed twice");
        out.push_back(k);
      }
    }
    return out;
  }

  int claim_count(const YAML::Node& n, const std::string& path) const {
    const double d = number(n, path);
    if (!(d >= 1) || d > 100000 || d != std::floor(d)) fail(n, path, "expected a whole number from 1 to 100000");
    return static_cast<int>(d);
  }

  std::map<std::string, double> claim_fixed_angles(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n, path, "'at' maps fixed angles to their values in degrees, e.g. {A: 90}");
    std::map<std::string, double> out;
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string name = scalar_key(it->first, path);
      const std::string p = join(path, name);
      if (!seen.insert(name).second) fail(it->first, p, "duplicate key '" + name + "'");
      auto a = m_.find_angle(name);
      if (!a || !m_.angles[*a].fixed) fail(it->first, p, "'" + name + "' is not a fixed angle of this model");
      out[name] = number(it->second, p);
    }
    return out;
  }

  // Claims about numbers of values and positions are checked on programs, which need every
  // fixed angle at a value.
  void claim_every_fixed_angle(const YAML::Node& c, const Claim& cl, const std::string& path) const {
    for (const auto& a : m_.angles)
      if (a.fixed && !cl.at.count(a.name))
        fail(c, path, "a program is set up at one value of each fixed angle: give '" + a.name + "' in 'at', e.g. at: {" + a.name + ": 90}");
  }

  void load_measurements(const YAML::Node& node) {
    if (!node.IsMap() || node.size() == 0)
      fail(node, "measurements",
           "'measurements' must map at least one channel name to its expression");
    check_keys(node, "measurements", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      Channel ch;
      ch.name = it->first.Scalar();
      const std::string path = "measurements." + ch.name;
      claim(ch.name, it->first, path);
      const YAML::Node v = it->second;
      ch.text = scalar(v, path);
      Value val = expression(v, path, scope_);
      if (!val.is_scalar())
        fail(v, path, "a measurement must be a scalar, but this is a " + val.shape() + " matrix");
      ch.expression = val.entries[0];
      if (m_.linearize) {
        std::vector<GiNaC::ex> params;
        for (const auto& prm : m_.parameters) params.push_back(prm.symbol);
        ch.exact = ch.expression;
        try {
          ch.expression = linearize(ch.exact, params).expression(params);
        } catch (const NotLinearizable& e) {
          fail(v, path, std::string("cannot linearize: ") + e.what());
        }
      }
      const Place p = at(v, path);
      ch.line = p.line;
      ch.column = p.column;
      m_.channels.push_back(std::move(ch));
    }
  }

  // Quantities for the position table: a mapping of new names to {value, latex,
  // description, unit}; the value is a scalar or a column of at most 6 entries.
  void load_quantities(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "quantities", "'quantities' maps names to {value, latex, description, unit}");
    check_keys(node, "quantities", {});
    if (node.size() > 16) fail(node, "quantities", "at most 16 quantities");
    for (auto it = node.begin(); it != node.end(); ++it) {
      Quantity q;
      q.name = it->first.Scalar();
      const std::string path = "quantities." + q.name;
      claim(q.name, it->first, path);
      const YAML::Node v = it->second;
      if (!v.IsMap()) fail(v, path, "a quantity is a mapping with a 'value' and optional latex, description, unit");
      check_keys(v, path, {"value", "latex", "description", "unit"});
      const YAML::Node value = require(v, "value", path);
      if (value.IsSequence()) {  // a column written as a list, as a definition may be
        q.value = matrix(value, path + ".value");
      } else {
        q.text = scalar(value, path + ".value");
        q.value = expression(value, path + ".value", scope_);
      }
      if (!q.value.is_scalar() && q.value.cols != 1)
        fail(value, path + ".value", "a quantity is a scalar or a column, not a " + q.value.shape() + " matrix");
      if (q.value.rows > 6) fail(value, path + ".value", "a quantity's column has at most 6 entries");
      if (v["latex"]) q.latex = scalar(v["latex"], path + ".latex");
      if (v["description"]) wording(v["description"], path + ".description", q.description, q.description_ru);
      if (v["unit"]) wording(v["unit"], path + ".unit", q.unit, q.unit_ru);
      m_.quantities.push_back(std::move(q));
    }
  }

  void load_noise(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "noise", "'noise' maps channel names to standard deviations");
    check_keys(node, "noise", {});
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string path = "noise." + name;
      Channel* ch = nullptr;
      for (auto& c : m_.channels)
        if (c.name == name) ch = &c;
      if (!ch) fail(it->first, path, "'" + name + "' is not a measurement channel");
      const double s = number(it->second, path);
      if (!(s > 0)) fail(it->second, path, "a standard deviation must be positive");
      ch->noise = s;
    }
  }
};

}  // namespace

Model load_model_text(const std::string& text, const std::string& file, const Limits& limits) {
  Loader loader(file, limits);
  return loader.load(text);
}

std::string resolve_model_file(const std::string& model, const std::string& models_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(model, ec)) return model;
  static const std::regex name("[A-Za-z0-9_-]+");
  if (std::regex_match(model, name)) {
    const fs::path shipped = fs::path(models_dir) / (model + ".yaml");
    if (fs::is_regular_file(shipped, ec)) return shipped.string();
    throw InputError(Place{model, "", 0, 0},
                     "no such model file, and no shipped model of that name (see 'harmonid models')");
  }
  throw InputError(Place{model, "", 0, 0}, "no such model file");
}

Model load_model_file(const std::string& path, const Limits& limits) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(Place{path, "", 0, 0}, "is a directory, not a model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Place{path, "", 0, 0}, "cannot open the model file");
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw InputError(Place{path, "", 0, 0}, "the model file is larger than 16 MiB");
  }
  if (in.bad()) throw InputError(Place{path, "", 0, 0}, "cannot read the model file");
  return load_model_text(text, path, limits);
}

}  // namespace harmonid::symbolic
