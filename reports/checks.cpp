#include "reports/checks.h"

#include <fmt/format.h>

#include <map>
#include <stdexcept>
#include <utility>

#include "reports/latex_math.h"

namespace harmonid::reports {

namespace {

using numeric::Check;
using numeric::CheckKind;

// The words of the checks, English and Russian. Placeholders are fmt's; the arguments are
// already written for the output at hand (numbers with the language's decimal sign, names
// and formulas typeset in TeX). The phrases hold no TeX: it is escaped for a report.
const std::map<std::string, std::pair<std::string, std::string>>& check_phrases() {
  static const std::map<std::string, std::pair<std::string, std::string>> t = {
      // Names.
      {"n.generic_rank", {"generic rank", "ранг в общем положении"}},
      {"n.identifiable_parameters", {"identifiable parameters", "идентифицируемые параметры"}},
      {"n.null_space", {"null space", "ядро"}},
      {"n.combinations", {"identifiable combinations", "идентифицируемые комбинации"}},
      {"n.condition", {"condition {}", "условие {}"}},
      {"n.invariance", {"invariance {}", "инвариантность при {}"}},
      {"n.invariance_condition", {"invariance {}", "инвариантность при {}"}},
      {"n.minimal_grid", {"minimal grid {}", "минимальная сетка {}"}},
      {"n.short_grid", {"short grid {}", "недостаточная сетка {}"}},
      {"n.grid_witness", {"grid witness", "проверочная сетка"}},
      {"n.grid_minimum", {"grid minimum {}", "минимальное число значений {}"}},
      {"n.special_point", {"constants at a special point", "константы в особой точке"}},
      {"n.on_condition", {"constants on a condition", "константы на условии"}},
      {"n.gramian", {"Gramian", "грамиан"}},
      {"n.linearization", {"linearization", "линеаризация"}},
      // Figures.
      {"d.generic_rank", {"SVD rank {0} of {1} (symbolic {2}), {3} = {4}",
                          "ранг по сингулярному разложению {0} в {1} (символьный {2}), {3} = {4}"}},
      {"d.agree", {"numeric and symbolic agree for every parameter",
                   "численный и символьный результаты совпадают для всех параметров"}},
      {"d.near_singular", {"near-singular, so undecided, for {}",
                           "не решено из-за почти вырожденных столбцов для {}"}},
      {"d.disagree", {"they disagree for {}", "результаты расходятся для {}"}},
      {"d.null_space", {"{0}, max {1} = {2}", "{0}, наибольшее {1} = {2}"}},
      {"d.combinations", {"{0}, max {1} over numeric null directions = {2}",
                          "{0}, наибольшее {1} по численным направлениям ядра = {2}"}},
      {"d.condition", {"rank {0} where it vanishes (symbolic {1}), generic {2}",
                       "ранг {0} там, где множитель равен нулю (символьный {1}), в общем положении {2}"}},
      {"d.condition_moved",
       {"rank {0} where it vanishes (symbolic {1}), generic {2}, at {3}; at the model's values of the "
        "constants, a special point of them, rank {4}",
        "ранг {0} там, где множитель равен нулю (символьный {1}), в общем положении {2}, при {3}; при "
        "значениях констант модели, особой точке для них, ранг {4}"}},
      {"d.bisection", {"; the point is placed by bisection (reported, not compared)",
                       "; точка найдена бисекцией (ранг приводится, но не сравнивается)"}},
      {"d.condition_unplaced", {"could not place a numeric point on the condition",
                                "точку на условии не удалось найти численно"}},
      {"d.invariance", {"every parameter of interest identifiable (rank {})",
                        "все целевые параметры идентифицируемы (ранг {})"}},
      {"d.invariance_condition", {"every parameter of interest identifiable where it vanishes (rank {})",
                                  "все целевые параметры идентифицируемы там, где множитель равен нулю (ранг {})"}},
      {"d.missing", {"not identifiable there: {}", "там не идентифицируемы: {}"}},
      {"d.open", {"near-singular there, so undecided: {}",
                  "не решено из-за почти вырожденных столбцов: {}"}},
      {"d.invariance_unplaced", {"no point of the condition could be placed exactly; not checked",
                                 "точку на условии не удалось задать точно; проверка не проводилась"}},
      {"d.witness", {"the {0} witness grid has rank {1} (symbolic {2}), condition {3}",
                     "проверочная сетка {0} имеет ранг {1} (символьный {2}), число обусловленности {3}"}},
      {"d.witness_moved", {"; at {0}: at the model's values of the constants, a special point of this grid, rank {1}",
                           "; при {0}: при значениях констант модели, особой точке для этой сетки, ранг {1}"}},
      {"d.short_grid", {"random {0} grids reach rank {1} of {2} at most ({3} grids)",
                        "случайные сетки {0} достигают ранга не более {1} из {2} (проверено сеток: {3})"}},
      {"d.grid_minimum", {"with {0} instead of {1}: rank {2} {4} {3}", "при {0} вместо {1}: ранг {2} {4} {3}"}},
      {"d.special_point",
       {"at the model's values the SVD finds, at the same rank {0}, {1} (a special point of the constants: "
        "the symbolic result is generic, and holds at {2}, where the other checks run)",
        "при значениях модели сингулярное разложение при том же ранге {0} даёт: {1} (особая точка "
        "констант: символьный результат относится к общему положению и выполняется при {2}, где "
        "проводятся остальные проверки)"}},
      {"d.more", {"identifiable as well: {}", "идентифицируемы также {}"}},
      {"d.fewer", {"not identifiable: {}", "не идентифицируемы {}"}},
      {"d.on_condition",
       {"the model's values make {0} vanish: rank {1} there (random positions), generic {2}; the other "
        "checks use {3}",
        "при значениях модели обращается в нуль {0}: там ранг {1} (случайные положения), в общем "
        "положении {2}; остальные проверки выполнены при {3}"}},
      {"d.on_condition.n",
       {"the model's values make {0} vanish: rank {1} there (random positions), generic {2}; the other "
        "checks use {3}",
        "при значениях модели обращаются в нуль {0}: там ранг {1} (случайные положения), в общем "
        "положении {2}; остальные проверки выполнены при {3}"}},
      {"d.gramian", {"quadrature vs exact: relative difference {0}; rank {1} (exact {2}, frequency separation {3})",
                     "квадратура и точный расчёт: относительное расхождение {0}; ранг {1} (точный {2}, по "
                     "частотному разделению {3})"}},
      {"d.linearization",
       {"regressors against central differences of the exact measurement at {0}: largest relative "
        "difference {1}",
        "регрессоры в сравнении с центральными разностями точного измерения в {0}: наибольшее "
        "относительное расхождение {1}"}},
      {"d.span",
       {"; undecided: within the rounding of the entries (tolerance {0}, a factor {1} either way) ranks {2} "
        "to {3} are possible",
        "; не решено: в пределах округления элементов (допуск {0}, множитель {1} в обе стороны) возможны "
        "ранги от {2} до {3}"}},
  };
  return t;
}

const std::string& check_phrase(Lang lang, const std::string& key) {
  auto it = check_phrases().find(key);
  if (it == check_phrases().end()) throw std::logic_error("no check phrase '" + key + "'");
  return lang == Lang::En ? it->second.first : it->second.second;
}

// A phrase's text escaped for TeX, its placeholders kept.
std::string escape_phrase(const std::string& p) {
  std::string out, text;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '{') {
      text += p[i];
      continue;
    }
    const std::size_t close = p.find('}', i);
    out += escape_text(text) + p.substr(i, close - i + 1);
    text.clear();
    i = close;
  }
  return out + escape_text(text);
}

// Plain Russian numbers with the decimal comma: a point between digits.
std::string plain_comma(Lang lang, std::string s) {
  if (lang == Lang::En) return s;
  for (std::size_t i = 1; i + 1 < s.size(); ++i)
    if (s[i] == '.' && std::isdigit(static_cast<unsigned char>(s[i - 1])) &&
        std::isdigit(static_cast<unsigned char>(s[i + 1])))
      s[i] = ',';
  return s;
}

class CheckWriter {
 public:
  explicit CheckWriter(const CheckStyle& s) : s_(s) {}

  bool tex() const { return static_cast<bool>(s_.tex); }

  template <typename... Args>
  std::string say(const std::string& key, Args&&... args) const {
    const std::string& p = check_phrase(s_.lang, key);
    return fmt::format(fmt::runtime(tex() ? escape_phrase(p) : p), std::forward<Args>(args)...);
  }

  // A name or a factor as the model writes it.
  std::string name(const std::string& n) const { return tex() ? "$" + s_.tex(n) + "$" : n; }
  std::string names(const std::vector<std::string>& ns) const {
    std::string s;
    for (const auto& n : ns) s += (s.empty() ? "" : ", ") + name(n);
    return s;
  }
  // A factor that vanishes: "K-1" in English, "K - 1 = 0" in Russian (the name of the check
  // says that it vanishes in English, the equation in Russian).
  std::string vanishing(const std::string& factor) const {
    if (s_.lang == Lang::En) return name(factor);
    return tex() ? "$" + s_.tex(factor) + " = 0$" : factor + " = 0";
  }
  std::string integer(std::size_t n) const { return std::to_string(n); }
  std::string real(double v, const char* spec) const {
    const std::string s = fmt::format(fmt::runtime(spec), v);
    return tex() ? numbers_tex(s_.lang, s) : plain_comma(s_.lang, s);
  }
  std::string count(const std::string& key, std::size_t n) const { return reports::count(s_.lang, key, n); }
  std::string sizes(const std::vector<int>& ns) const {
    std::string s;
    const char* times = tex() ? " \\times " : s_.lang == Lang::Ru ? "\u00d7" : "x";
    for (int x : ns) s += (s.empty() ? "" : times) + std::to_string(x);
    return tex() ? "$" + s + "$" : s;
  }
  // "A = 90": an angle at a value in degrees.
  std::string angle_at(const std::string& angle, double degrees) const {
    const std::string v = fmt::format("{:g}", degrees);
    return tex() ? "$" + s_.tex(angle) + " = " + decimal_comma(s_.lang, v) + "^\\circ$" : angle + " = " + v;
  }
  // "K = 1.01, L = 0.203" (Russian TeX: "$K = 1{,}01$; $L = 0{,}203$").
  std::string constants(const std::map<std::string, double>& cs) const {
    std::string s;
    const char* sep = s_.lang == Lang::Ru && tex() ? "; " : ", ";
    for (const auto& [n, v] : cs) {
      const std::string x = fmt::format("{:.6g}", v);
      s += (s.empty() ? "" : sep) +
           (tex() ? "$" + s_.tex(n) + " = " + numbers_tex(s_.lang, x, true) + "$" : n + " = " + plain_comma(s_.lang, x));
    }
    return s;
  }
  std::string formula(const std::string& plain, const std::string& math) const {
    return tex() ? "$" + math + "$" : plain;
  }

 private:
  const CheckStyle& s_;
};

std::string span_text(const CheckWriter& w, const numeric::CheckFigures& f) {
  if (!f.span) return "";
  const auto& s = *f.span;
  return w.say("d.span", w.real(s.tolerance, "{:.2g}"), w.real(s.factor, "{:g}"), w.integer(s.rank_min),
               w.integer(s.rank_max));
}

// The parameters of interest at an invariance point.
std::string interest_text(const CheckWriter& w, const numeric::CheckFigures& f, const char* ok) {
  if (!f.parameters.empty()) return w.say("d.missing", w.names(f.parameters));
  if (!f.near_singular.empty()) return w.say("d.open", w.names(f.near_singular));
  return w.say(ok, w.integer(f.rank.value_or(0)));
}

std::string detail(const Check& c, const CheckWriter& w) {
  const auto& f = c.figures;
  const auto n = [](const std::optional<std::size_t>& x) { return x.value_or(0); };
  switch (c.kind) {
    case CheckKind::generic_rank:
      return w.say("d.generic_rank", w.integer(n(f.rank)), w.count("random position.prep", n(f.positions)),
                   w.integer(n(f.symbolic)),
                   w.formula("sigma_min/sigma_max", "\\sigma_{\\min}/\\sigma_{\\max}"),
                   w.real(f.sigma_ratio.value_or(0), "{:.3g}")) +
             span_text(w, f);
    case CheckKind::identifiable_parameters:
      if (!f.parameters.empty()) return w.say("d.disagree", w.names(f.parameters));
      if (!f.near_singular.empty()) return w.say("d.near_singular", w.names(f.near_singular));
      return w.say("d.agree");
    case CheckKind::null_space:
      return w.say("d.null_space", w.count("direction", n(f.count)),
                   w.formula("|M v|/(|M||v|)", "|\\mathbf{M}v|/(|\\mathbf{M}|\\,|v|)"),
                   w.real(f.residual.value_or(0), "{:.2g}"));
    case CheckKind::combinations:
      return w.say("d.combinations", w.count("combination", n(f.count)),
                   w.formula("|c.v|/(|c||v|)", "|c \\cdot v|/(|c|\\,|v|)"), w.real(f.residual.value_or(0), "{:.2g}"));
    case CheckKind::condition:
      return w.say("d.condition", w.integer(n(f.rank)), w.integer(n(f.symbolic)), w.integer(n(f.generic))) +
             span_text(w, f);
    case CheckKind::condition_moved:
      return w.say("d.condition_moved", w.integer(n(f.rank)), w.integer(n(f.symbolic)), w.integer(n(f.generic)),
                   w.constants(f.constants), w.integer(n(f.rank_at_model)));
    case CheckKind::condition_bisection:
      return w.say("d.condition", w.integer(n(f.rank)), w.integer(n(f.symbolic)), w.integer(n(f.generic))) +
             w.say("d.bisection");
    case CheckKind::condition_unplaced:
      return w.say("d.condition_unplaced");
    case CheckKind::invariance:
      return interest_text(w, f, "d.invariance");
    case CheckKind::invariance_condition:
      return interest_text(w, f, "d.invariance_condition");
    case CheckKind::invariance_unplaced:
      return w.say("d.invariance_unplaced");
    case CheckKind::minimal_grid:
    case CheckKind::grid_witness:
      return w.say("d.witness", w.sizes(f.sizes), w.integer(n(f.rank)), w.integer(n(f.symbolic)),
                   w.real(f.condition_number.value_or(0), "{:.3g}")) +
             (f.constants.empty() ? std::string()
                                  : w.say("d.witness_moved", w.constants(f.constants), w.integer(n(f.rank_at_model)))) +
             span_text(w, f);
    case CheckKind::short_grid:
      return w.say("d.short_grid", w.sizes(f.sizes), w.integer(n(f.rank)), w.integer(n(f.symbolic)),
                   w.integer(n(f.count)));
    case CheckKind::grid_minimum:
      return w.say("d.grid_minimum", w.count("value.prep", n(f.count)), w.integer(n(f.instead_of)),
                   w.integer(n(f.rank)), w.integer(n(f.symbolic)), w.tex() ? "$<$" : "<") +
             span_text(w, f);
    case CheckKind::special_point: {
      std::string what;
      if (!f.more.empty()) what = w.say("d.more", w.names(f.more));
      if (!f.fewer.empty()) what += (what.empty() ? "" : "; ") + w.say("d.fewer", w.names(f.fewer));
      return w.say("d.special_point", w.integer(n(f.rank)), what, w.constants(f.constants));
    }
    case CheckKind::on_condition:
      return w.say(f.factors.size() == 1 ? "d.on_condition" : "d.on_condition.n", w.names(f.factors),
                   w.integer(n(f.rank)), w.integer(n(f.generic)), w.constants(f.constants)) +
             span_text(w, f);
    case CheckKind::gramian:
      return w.say("d.gramian", w.real(f.difference.value_or(0), "{:.2g}"), w.integer(n(f.rank)),
                   w.integer(n(f.exact)), w.integer(n(f.symbolic))) +
             span_text(w, f);
    case CheckKind::linearization:
      return w.say("d.linearization", w.count("position.prep", n(f.positions)),
                   w.real(f.difference.value_or(0), "{:.2e}"));
  }
  throw std::logic_error("unknown check kind");
}

}  // namespace

const char* check_kind_name(CheckKind kind) {
  switch (kind) {
    case CheckKind::generic_rank: return "generic_rank";
    case CheckKind::identifiable_parameters: return "identifiable_parameters";
    case CheckKind::null_space: return "null_space";
    case CheckKind::combinations: return "combinations";
    case CheckKind::condition: return "condition";
    case CheckKind::condition_moved: return "condition_moved";
    case CheckKind::condition_bisection: return "condition_bisection";
    case CheckKind::condition_unplaced: return "condition_unplaced";
    case CheckKind::invariance: return "invariance";
    case CheckKind::invariance_condition: return "invariance_condition";
    case CheckKind::invariance_unplaced: return "invariance_unplaced";
    case CheckKind::minimal_grid: return "minimal_grid";
    case CheckKind::short_grid: return "short_grid";
    case CheckKind::grid_witness: return "grid_witness";
    case CheckKind::grid_minimum: return "grid_minimum";
    case CheckKind::special_point: return "special_point";
    case CheckKind::on_condition: return "on_condition";
    case CheckKind::gramian: return "gramian";
    case CheckKind::linearization: return "linearization";
  }
  throw std::logic_error("unknown check kind");
}

std::string check_name(const Check& c, const CheckStyle& style) {
  const CheckWriter w(style);
  const auto& f = c.figures;
  switch (c.kind) {
    case CheckKind::condition:
    case CheckKind::condition_moved:
    case CheckKind::condition_bisection:
    case CheckKind::condition_unplaced:
      return w.say("n.condition", w.vanishing(f.subject));
    case CheckKind::invariance:
      return w.say("n.invariance", w.angle_at(f.subject, f.degrees.value_or(0)));
    case CheckKind::invariance_condition:
    case CheckKind::invariance_unplaced:
      return w.say("n.invariance_condition", w.vanishing(f.subject));
    case CheckKind::minimal_grid:
    case CheckKind::short_grid:
      return w.say(std::string("n.") + check_kind_name(c.kind), w.sizes(f.sizes));
    case CheckKind::grid_minimum:
      return w.say("n.grid_minimum", w.name(f.subject));
    default:
      return w.say(std::string("n.") + check_kind_name(c.kind));
  }
}

std::string check_detail(const Check& c, const CheckStyle& style) { return detail(c, CheckWriter(style)); }

nlohmann::json check_json(const Check& c) {
  using Json = nlohmann::json;
  const auto& f = c.figures;
  Json g = Json::object();
  if (!f.subject.empty()) g["subject"] = f.subject;
  if (f.degrees) g["degrees"] = *f.degrees;
  if (!f.sizes.empty()) g["sizes"] = f.sizes;
  const std::pair<const char*, const std::optional<std::size_t>*> counts[] = {
      {"rank", &f.rank},           {"symbolic", &f.symbolic},   {"generic", &f.generic},
      {"exact", &f.exact},         {"rank_at_model", &f.rank_at_model}, {"positions", &f.positions},
      {"count", &f.count},         {"instead_of", &f.instead_of}};
  for (const auto& [key, v] : counts)
    if (*v) g[key] = **v;
  const std::pair<const char*, const std::optional<double>*> reals[] = {{"sigma_ratio", &f.sigma_ratio},
                                                                        {"residual", &f.residual},
                                                                        {"condition_number", &f.condition_number},
                                                                        {"difference", &f.difference}};
  for (const auto& [key, v] : reals)
    if (*v) g[key] = **v;
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {{"parameters", &f.parameters},
                                                                           {"near_singular", &f.near_singular},
                                                                           {"more", &f.more},
                                                                           {"fewer", &f.fewer},
                                                                           {"factors", &f.factors}};
  for (const auto& [key, v] : lists)
    if (!v->empty()) g[key] = *v;
  if (!f.constants.empty()) g["constants"] = f.constants;
  if (f.span)
    g["undecided_span"] = {{"tolerance", f.span->tolerance},
                           {"factor", f.span->factor},
                           {"rank_min", f.span->rank_min},
                           {"rank_max", f.span->rank_max}};
  return {{"name", c.name},
          {"kind", check_kind_name(c.kind)},
          {"passed", c.passed},
          {"undecided", c.undecided},
          {"outcome", c.passed ? "passed" : c.undecided ? "undecided" : "failed"},
          {"detail", check_detail(c)},
          {"figures", g}};
}

}  // namespace harmonid::reports
