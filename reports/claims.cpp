#include "reports/claims.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "reports/format.h"
#include "reports/json.h"
#include "reports/latex_math.h"
#include "reports/latex_references.h"

namespace harmonid::reports {

namespace {

using numeric::ClaimCheck;
using numeric::ClaimReason;
using numeric::ClaimVerdict;
using symbolic::Claim;
using symbolic::Model;

// The words of the claims, English and Russian (the field's terms, as the paper writes them).
// Placeholders are fmt's; the arguments are already typeset for the output at hand.
const std::map<std::string, std::pair<std::string, std::string>>& claim_phrases() {
  static const std::map<std::string, std::pair<std::string, std::string>> t = {
      {"title", {"Correspondence with the source", "Соответствие источнику"}},
      {"intro",
       {"Each statement of the source{} is checked against the results above, computed by "
        "harmonid, not taken from the source: the modulation table, the blocks, the invariance "
        "values, the minimum numbers of values with the aliasing of equally spaced ones, and the "
        "ranks of grid programs. A claim is confirmed when the results say the same, refined "
        "when it holds but the results say more (fewer values suffice, a block splits further, "
        "only well-chosen values work), not confirmed when the results contradict it, and "
        "undecided when they do not settle it (a minimum that is not proved).",
        "Каждое утверждение источника{} сопоставлено с полученными выше результатами, "
        "вычисленными программой harmonid, а не взятыми из источника: с таблицей модуляции, "
        "блоками, значениями инвариантности, минимальным числом значений углов с учётом "
        "наложения частот на равноотстоящих значениях и рангами сеточных программ. Утверждение "
        "подтверждено, если результаты говорят то же; уточнено, если оно верно, но результаты "
        "говорят больше (достаточно меньшего числа значений, блок распадается далее, подходят "
        "лишь удачно выбранные значения); не подтверждено, если результаты ему противоречат; не "
        "установлено, если результаты вопроса не решают (минимум не доказан)."}},
      {"col.claim", {"Claim of the source", "Утверждение источника"}},
      {"col.where", {"Where", "Где"}},
      {"col.verdict", {"Verdict", "Вывод"}},
      {"col.reason", {"Reason (harmonid's figures)", "Обоснование (результаты harmonid)"}},
      {"summary", {"{} claims: {} confirmed, {} refined, {} not confirmed.",
                   "Утверждений: {}; подтверждено: {}, уточнено: {}, не подтверждено: {}."}},
      {"summary.undecided", {"{} claims: {} confirmed, {} refined, {} not confirmed, {} undecided.",
                             "Утверждений: {}; подтверждено: {}, уточнено: {}, не подтверждено: {}, "
                             "не установлено: {}."}},
      {"v.confirmed", {"confirmed", "подтверждено"}},
      {"v.refined", {"refined", "уточнено"}},
      {"v.not_confirmed", {"not confirmed", "не подтверждено"}},
      {"v.undecided", {"undecided", "не установлено"}},
      {"and", {"and", "и"}},
      {"or", {"or", "или"}},
      {"at", {" (at {})", " (при {})"}},
      // Claims.
      {"c.mod.none.1", {"{} is not modulated by any angle", "{} не модулируется ни одним углом"}},
      {"c.mod.none.n", {"{} are not modulated by any angle", "{} не модулируются ни одним углом"}},
      {"c.mod.only.1", {"{} is modulated only by {}", "{} модулируется только углом {}"}},
      {"c.mod.only.n", {"{} are modulated only by {}", "{} модулируются только углом {}"}},
      {"c.mod.by.1", {"{} is modulated by {}", "{} модулируется углами {}"}},
      {"c.mod.by.n", {"{} are modulated by {}", "{} модулируются углами {}"}},
      {"c.block", {"{} is a block, identified independently of the other parameters",
                   "{} образует блок, идентифицируемый независимо от остальных параметров"}},
      {"c.inv", {"at {} the estimates are invariant to {}", "при {} оценки инвариантны относительно {}"}},
      {"c.inv.setting", {"the setting of {}", "ошибки установки угла {}"}},
      {"c.values", {"{} of {} suffice", "достаточно {} угла {}"}},
      {"c.values.min", {"{} of {} are the fewest that suffice", "минимально необходимо {} угла {}"}},
      {"c.program", {"programs of {} identify the parameters of interest",
                     "программы из {} обеспечивают идентификацию целевых параметров"}},
      // Reasons.
      {"r.mod.same", {"the modulation table says the same", "таблица модуляции даёт то же"}},
      {"r.mod.found", {"the modulation table: {} by {}", "по таблице модуляции {} модулируется {}"}},
      {"r.mod.nothing", {"no angle", "ни одним углом"}},
      {"r.mod.angles", {"{}", "углами {}"}},
      {"r.block.same", {"one block of frequency separation in {}, through {}",
                        "один блок частотного разделения по углу {} (гармоники {})"}},
      {"r.block.same.none", {"one block", "один блок"}},
      {"r.block.splits", {"it splits further into {}: {}", "распадается далее на {}: {}"}},
      {"r.block.through", {"{} through {}", "{} (гармоники {})"}},
      {"r.block.crosses", {"the block {} also holds {}", "блок {} содержит также {}"}},
      {"r.block.zero", {"the regressor of {} is zero", "регрессор {} равен нулю"}},
      {"r.inv.values", {"every parameter of interest is identifiable at {} = {} (rank {})",
                        "все целевые параметры идентифицируемы при {} = {} (ранг {})"}},
      {"r.inv.not_value", {"{} is not an invariance value (they are: {})",
                           "{} не является значением инвариантности (они: {})"}},
      {"r.inv.no_values", {"{} is not an invariance value (there is none)",
                           "{} не является значением инвариантности (таких значений нет)"}},
      {"r.inv.at_constants", {"the value at the constants' values is {}, where what follows is checked numerically",
                              "при значениях постоянных это {}; дальнейшее там проверено численно"}},
      {"r.inv.vanish", {"the regressors of {} vanish there", "регрессоры {} там обращаются в нуль"}},
      {"r.inv.vanish.1", {"the regressor of {} vanishes there", "регрессор {} там обращается в нуль"}},
      {"r.inv.stays", {"the regressors of {} do not vanish there", "регрессоры {} там не обращаются в нуль"}},
      {"r.inv.stationary",
       {"the known term and the regressors of interest are stationary in {} there, so a setting "
        "error enters only at second order",
        "известный член и регрессоры целевых параметров там стационарны по {}, поэтому ошибка "
        "установки входит лишь во втором порядке"}},
      {"r.inv.not_stationary", {"the measurements of {} are not stationary in {} there",
                                "измерения {} там не стационарны по {}"}},
      {"r.val.min.proved", {"{} suffice, and fewer never do (proved), e.g. {}",
                            "достаточно {}, а меньшего числа — никогда (доказано), например {}"}},
      {"r.val.min.witness", {"{} suffice, e.g. {}; fewer than {} never do (proved)",
                             "достаточно {}, например {}; меньше {} — никогда (доказано)"}},
      {"r.val.too_few", {"{} never suffice: fewer than the proved lower bound {}",
                         "{} недостаточно никогда: меньше доказанной нижней границы {}"}},
      {"r.val.no_witness", {"no witness with {}: the fewest found to suffice are {}",
                            "для {} подтверждения нет: найденный минимум {}"}},
      {"r.val.open", {"whether fewer than {} suffice is not proved", "достаточно ли меньше {}, не доказано"}},
      {"r.val.bound", {"fewer than {} never suffice (proved)", "меньше {} недостаточно никогда (доказано)"}},
      {"r.val.no_spaced", {"no {} work", "{} не подходят ни при каком начале отсчёта"}},
      {"r.val.spaced.one", {"equally spaced values need {}", "равноотстоящих значений нужно не менее {}"}},
      {"r.val.spaced.two", {"equally spaced values need {}, or {} starting at {}",
                            "равноотстоящих значений нужно {} или {}, если начинать с {}"}},
      {"r.val.spaced.works", {"equally spaced values {}: {} work{}", "равноотстоящие значения {}: подходят {}{}"}},
      {"r.val.spaced.fail", {", {} do not", ", не подходят {}"}},
      {"r.val.spaced.none", {"equally spaced values {}: none work", "равноотстоящие значения {}: не подходят никакие"}},
      {"r.val.from", {"from {}", "от {}"}},
      {"r.val.from_half", {"from half a step", "от половины шага"}},
      {"r.val.or_more", {"{} or more", "{} и более"}},
      {"r.val.any", {"any {} separate every harmonic up to order {}",
                     "любые {} разделяют все гармоники до порядка {}"}},
      {"r.val.spare", {"so {} leave room to spare", "так что {} — с запасом"}},
      {"r.prog.grids", {"grids of {} that identify everything identifiable: {}",
                        "сетки из {}, определяющие все идентифицируемые параметры: {}"}},
      {"r.prog.smallest", {"the smallest is {}, of {}{}", "наименьшая — {}, из {}{}"}},
      {"r.prog.proved", {", proved minimal", ", минимальность доказана"}},
      {"r.prog.spaced", {"equally spaced {} with {} (condition number {})",
                         "равномерная сетка {}: {} (число обусловленности {})"}},
      {"r.prog.spaced.start", {"equally spaced {} from {} (condition number {})",
                               "равномерная сетка {} от {} (число обусловленности {})"}},
      {"r.prog.spaced.none", {"no equally spaced {} identifies", "ни одна равномерная сетка {} не подходит"}},
      {"r.prog.from", {"{} from {}", "{} от {}"}},
      {"r.prog.not_from_start", {"not from {}", "но не от {}"}},
      {"r.prog.none", {"no grid of {} identifies everything identifiable", "ни одна сетка из {} не определяет все идентифицируемые параметры"}},
      {"r.prog.no_minimal", {"no grid search result to compare with", "нет результатов поиска сеток для сравнения"}},
  };
  return t;
}

const std::string& claim_phrase(Lang lang, const std::string& key) {
  auto it = claim_phrases().find(key);
  if (it == claim_phrases().end()) throw std::logic_error("no claims phrase '" + key + "'");
  return lang == Lang::En ? it->second.first : it->second.second;
}

// Sentences of one output: plain English for the text and the JSON, TeX in either language.
class ClaimWriter {
 public:
  ClaimWriter(const Model& m, Lang lang, bool tex) : m_(m), lang_(lang), tex_(tex), names_(tex_names(m)) {}

  Lang lang() const { return lang_; }

  template <typename... Args>
  std::string say(const std::string& key, Args&&... args) const {
    return fmt::format(fmt::runtime(claim_phrase(lang_, key)), std::forward<Args>(args)...);
  }

  std::string math(const std::string& s) const { return tex_ ? "$" + s + "$" : s; }
  std::string text(const std::string& s) const { return tex_ ? escape_text(s) : s; }

  std::string symbol(const std::string& name) const {
    if (!tex_) return name;
    auto it = names_.find(name);
    return it != names_.end() ? it->second : name_math(name);
  }
  std::string param(std::size_t p) const { return math(symbol(m_.parameters[p].name)); }
  std::string angle(std::size_t j) const { return math(symbol(m_.angles[j].name)); }

  // Lists in TeX hold one formula per item, so that a narrow column can break between them.
  std::string params(const std::vector<std::size_t>& ps) const {
    std::vector<std::string> s;
    for (std::size_t p : ps) s.push_back(param(p));
    return join(s, ", ");
  }
  // "X2 = [w0, wY]": the source's name of a set (an identifier) before it.
  std::string named(const std::string& name, const std::vector<std::size_t>& ps) const {
    return math(tex_ ? auto_math(name) : name) + " = " + vector_of(ps);
  }
  std::string channel(std::size_t c) const { return tex_ ? math(name_math(m_.channels[c].name)) : m_.channels[c].name; }
  std::string vector_of(const std::vector<std::size_t>& ps) const { return "[" + params(ps) + "]"; }
  // "alpha1 and alpha2", "alpha1, alpha2 and A".
  std::string angles_and(const std::vector<std::size_t>& js) const {
    std::vector<std::string> s;
    for (std::size_t j : js) s.push_back(angle(j));
    return conjunction(s, "and");
  }
  std::string conjunction(const std::vector<std::string>& s, const std::string& word) const {
    if (s.empty()) return "";
    if (s.size() == 1) return s[0];
    std::vector<std::string> head(s.begin(), s.end() - 1);
    return join(head, ", ") + " " + claim_phrase(lang_, word) + " " + s.back();
  }

  std::string number(const std::string& plain) const { return tex_ ? decimal_comma(lang_, plain) : plain; }
  std::string deg(double d) const {
    const std::string n = degrees_text(d);
    return tex_ ? "$" + decimal_comma(lang_, n) + "^\\circ$" : n + " deg";
  }
  std::string degs(const std::vector<double>& ds, int decimals) const {
    std::vector<std::string> s;
    for (double d : ds) {
      std::string x = decimals < 0 ? degrees_text(d) : fmt::format("{:.{}f}", d, decimals);
      // Whole degrees without the zeros: 120, not 120.00.
      if (decimals > 0 && x.size() > 3 && x.compare(x.size() - 3, 3, ".00") == 0) x.resize(x.size() - 3);
      s.push_back(x);
    }
    if (!tex_) return join(s, ", ") + " deg";
    for (auto& x : s) x = "$" + decimal_comma(lang_, x) + "^\\circ$";
    return join(s, lang_ == Lang::Ru ? "; " : ", ");
  }
  std::string assignment(std::size_t angle, double d) const {
    if (!tex_) return m_.angles[angle].name + " = " + deg(d);
    return "$" + symbol(m_.angles[angle].name) + " = " + decimal_comma(lang_, degrees_text(d)) + "^\\circ$";
  }
  std::string fixed(const std::map<std::string, double>& at) const {
    std::vector<std::string> s;
    for (const auto& [name, d] : at) s.push_back(assignment(*m_.find_angle(name), d));
    return join(s, ", ");
  }
  std::string grid(const std::vector<int>& sizes) const {
    std::vector<std::string> s;
    for (int n : sizes) s.push_back(std::to_string(n));
    return tex_ ? "$" + join(s, "\\times ") + "$" : join(s, " x ");
  }
  std::string harmonic(int h, std::size_t j) const {
    const std::string a = tex_ ? symbol(m_.angles[j].name) : m_.angles[j].name;
    if (h == 0) return "1";
    const int k = std::abs(h);
    const std::string f = h > 0 ? "cos" : "sin";
    if (tex_) return "\\" + f + (k == 1 ? " " : " " + std::to_string(k)) + a;
    return f + "(" + (k == 1 ? "" : std::to_string(k) + "*") + a + ")";
  }
  std::string harmonics(const std::vector<int>& hs, std::size_t j) const {
    std::vector<std::string> s;
    for (int h : hs) s.push_back(math(harmonic(h, j)));
    return join(s, ", ");
  }
  std::string count(const std::string& key, unsigned long long n, bool words = true) const {
    // English running text writes small counts in words too; the plain text keeps digits.
    return reports::count(lang_, key, n, words && tex_);
  }

  static std::string join(const std::vector<std::string>& s, const std::string& sep) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) out += (i ? sep : "") + s[i];
    return out;
  }

 private:
  const Model& m_;
  Lang lang_;
  bool tex_;
  TexNames names_;
};

std::string verdict_key(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::confirmed: return "confirmed";
    case ClaimVerdict::refined: return "refined";
    case ClaimVerdict::not_confirmed: return "not_confirmed";
    case ClaimVerdict::undecided: return "undecided";
  }
  return "";
}

std::string kind_key(Claim::Kind k) {
  switch (k) {
    case Claim::Kind::modulation: return "modulation";
    case Claim::Kind::block: return "block";
    case Claim::Kind::invariance: return "invariance";
    case Claim::Kind::values: return "values";
    case Claim::Kind::program: return "program";
  }
  return "";
}

std::string reason_key(ClaimReason r) {
  switch (r) {
    case ClaimReason::modulation_same: return "modulation_same";
    case ClaimReason::modulation_differs: return "modulation_differs";
    case ClaimReason::block_same: return "block_same";
    case ClaimReason::block_splits: return "block_splits";
    case ClaimReason::block_crosses: return "block_crosses";
    case ClaimReason::invariance_holds: return "invariance_holds";
    case ClaimReason::invariance_fails: return "invariance_fails";
    case ClaimReason::values_minimum: return "values_minimum";
    case ClaimReason::values_fewer_suffice: return "values_fewer_suffice";
    case ClaimReason::values_chosen: return "values_chosen";
    case ClaimReason::values_too_few: return "values_too_few";
    case ClaimReason::values_not_minimal: return "values_not_minimal";
    case ClaimReason::values_minimum_unproved: return "values_minimum_unproved";
    case ClaimReason::program_equal_grid: return "program_equal_grid";
    case ClaimReason::program_chosen_values: return "program_chosen_values";
    case ClaimReason::program_no_grid: return "program_no_grid";
  }
  return "";
}

// "6 values", "3, 4 or 5 values", in the case `key` names.
std::string counts_phrase(const ClaimWriter& w, const std::vector<int>& counts, const std::string& key) {
  if (counts.size() == 1) return w.count(key, static_cast<unsigned long long>(counts[0]));
  std::vector<std::string> s;
  for (int n : counts) s.push_back(std::to_string(n));
  const std::string last = s.back();
  s.pop_back();
  return ClaimWriter::join(s, ", ") + " " + claim_phrase(w.lang(), "or") + " " + last + " " +
         noun(w.lang(), key, static_cast<unsigned long long>(counts.back()));
}

// The claim itself, made from its terms.
std::string statement(const ClaimWriter& w, const Model& m, const Claim& c) {
  std::string s;
  const std::string n = c.parameters.size() == 1 ? ".1" : ".n";
  switch (c.kind) {
    case Claim::Kind::modulation:
      if (c.angles.empty())
        s = w.say("c.mod.none" + n, w.params(c.parameters));
      else if (c.angles.size() == 1)
        s = w.say("c.mod.only" + n, w.params(c.parameters), w.angle(c.angles[0]));
      else
        s = w.say("c.mod.by" + n, w.params(c.parameters), w.angles_and(c.angles));
      break;
    case Claim::Kind::block: {
      std::string v = w.vector_of(c.parameters);
      if (!c.name.empty()) v = w.named(c.name, c.parameters);
      s = w.say("c.block", v);
      break;
    }
    case Claim::Kind::invariance: {
      std::vector<std::string> to;
      for (std::size_t j : c.invariant_angles) to.push_back(w.say("c.inv.setting", w.angle(j)));
      for (std::size_t p : c.invariant_parameters) to.push_back(w.param(p));
      s = w.say("c.inv", w.assignment(c.angle, c.value_deg), w.conjunction(to, "and"));
      break;
    }
    case Claim::Kind::values:
      // Russian: "достаточно шести значений" (genitive), "необходимо шесть значений" (accusative).
      s = c.sense == Claim::Sense::minimal
              ? w.say("c.values.min", counts_phrase(w, c.counts, "value"), w.angle(c.angle))
              : w.say("c.values", counts_phrase(w, c.counts, "value.gen"), w.angle(c.angle));
      break;
    case Claim::Kind::program:
      s = w.say("c.program", w.count("position.gen", c.positions, false));
      break;
  }
  if (!c.at.empty()) s += w.say("at", w.fixed(c.at));
  const std::string note = w.lang() == Lang::Ru ? c.note_ru : c.note;
  if (!note.empty()) s += "; " + w.text(note);
  (void)m;
  return s;
}

std::string modulation_reason(const ClaimWriter& w, const ClaimCheck& k) {
  if (k.modulation.empty()) return w.say("r.mod.same");
  std::vector<std::string> parts;
  for (const auto& f : k.modulation)
    parts.push_back(w.say("r.mod.found", w.param(f.parameter),
                          f.found.empty() ? w.say("r.mod.nothing") : w.say("r.mod.angles", w.angles_and(f.found))));
  return ClaimWriter::join(parts, "; ");
}

std::string block_reason(const ClaimWriter& w, const ClaimCheck& k) {
  std::vector<std::string> parts;
  if (k.reason == ClaimReason::block_same) {
    if (k.separating_angle && !k.blocks.empty())
      parts.push_back(w.say("r.block.same", w.angle(*k.separating_angle),
                            w.harmonics(k.blocks[0].harmonics, *k.separating_angle)));
    else
      parts.push_back(w.say("r.block.same.none"));
  } else if (k.reason == ClaimReason::block_splits) {
    std::vector<std::string> bs;
    for (const auto& b : k.blocks)
      bs.push_back(k.separating_angle ? w.say("r.block.through", w.vector_of(b.parameters),
                                              w.harmonics(b.harmonics, *k.separating_angle))
                                      : w.vector_of(b.parameters));
    if (!bs.empty()) parts.push_back(w.say("r.block.splits", w.count("block", bs.size()), ClaimWriter::join(bs, "; ")));
  } else {
    for (const auto& b : k.blocks)
      if (!b.outside.empty()) parts.push_back(w.say("r.block.crosses", w.vector_of(b.parameters), w.params(b.outside)));
  }
  if (!k.unregressed.empty()) parts.push_back(w.say("r.block.zero", w.params(k.unregressed)));
  return ClaimWriter::join(parts, "; ");
}

std::string invariance_reason(const ClaimWriter& w, const Claim& c, const ClaimCheck& k) {
  // (channels named through the writer)
  std::vector<std::string> parts;
  if (k.value_found) {
    parts.push_back(w.say("r.inv.values", w.angle(c.angle), w.degs(k.invariance_values, -1),
                          std::to_string(k.rank_at_value)));
  } else if (k.invariance_values.empty()) {
    parts.push_back(w.say("r.inv.no_values", w.assignment(c.angle, c.value_deg)));
  } else {
    parts.push_back(w.say("r.inv.not_value", w.assignment(c.angle, c.value_deg), w.degs(k.invariance_values, -1)));
  }
  if (k.value_at_constants)
    parts.push_back(w.say("r.inv.at_constants", w.assignment(c.angle, *k.value_at_constants)));
  if (!k.vanishing.empty())
    parts.push_back(w.say(k.vanishing.size() == 1 ? "r.inv.vanish.1" : "r.inv.vanish", w.params(k.vanishing)));
  if (!k.not_vanishing.empty()) parts.push_back(w.say("r.inv.stays", w.params(k.not_vanishing)));
  if (!c.invariant_angles.empty()) {
    if (k.stationary) {
      parts.push_back(w.say("r.inv.stationary", w.angle(c.angle)));
    } else {
      std::vector<std::string> chs;
      for (std::size_t ch : k.not_stationary_channels) chs.push_back(w.channel(ch));
      parts.push_back(w.say("r.inv.not_stationary", ClaimWriter::join(chs, ", "), w.angle(c.angle)));
    }
  }
  return ClaimWriter::join(parts, "; ");
}

// A list of counts: "1, 2 and 4", its last run "5 or more" when `open` (every larger count
// works too).
std::string counts_list(const ClaimWriter& w, const std::vector<int>& ns, bool open) {
  std::vector<std::string> s;
  std::size_t end = ns.size();
  if (open)
    while (end > 1 && ns[end - 2] + 1 == ns[end - 1]) --end;
  for (std::size_t i = 0; i < ns.size() && i < end; ++i) s.push_back(std::to_string(ns[i]));
  if (open && !ns.empty()) s.back() = w.say("r.val.or_more", s.back());
  return w.conjunction(s, "and");
}

// The equally spaced values: the counts at which none work, and the fewest that do. When a
// count works but a larger one does not (aliasing is not monotone in the count), the counts
// that work and those that do not, from the start and from half a step.
std::vector<std::string> spacing_parts(const ClaimWriter& w, const ClaimCheck& k) {
  std::vector<std::string> parts;
  if (!k.full_circle || k.spacing.empty()) return parts;
  std::map<int, std::pair<bool, bool>> by;  // count -> (from the start, from half a step)
  std::map<int, double> half_offset;
  for (const auto& s : k.spacing) {
    auto& e = by[s.count];
    (s.offset_deg == 0 ? e.first : e.second) = s.full_rank;
    if (s.offset_deg != 0) half_offset[s.count] = s.offset_deg;
  }
  // The fewest from which on every count works.
  auto fewest = [&](bool half) {
    int best = 0;
    for (auto it = by.rbegin(); it != by.rend(); ++it) {
      if (!(half ? it->second.second : it->second.first)) break;
      best = it->first;
    }
    return best;
  };
  // Whether every count above one that works works too.
  auto monotone = [&](bool half) {
    bool works = false;
    for (const auto& [n, e] : by) {
      if (half && !half_offset.count(n)) continue;
      const bool ok = half ? e.second : e.first;
      if (works && !ok) return false;
      works = works || ok;
    }
    return true;
  };
  if (!monotone(false) || !monotone(true)) {
    for (int half = 0; half < 2; ++half) {
      std::vector<int> work, fail;
      for (const auto& [n, e] : by) {
        if (half && !half_offset.count(n)) continue;
        ((half ? e.second : e.first) ? work : fail).push_back(n);
      }
      if (work.empty() && fail.empty()) continue;
      // The table ends with counts that all work: so does every larger count.
      const bool open = !work.empty() && (fail.empty() || work.back() > fail.back());
      const std::string from = half ? w.say("r.val.from_half") : w.say("r.val.from", w.deg(0));
      if (work.empty()) {
        parts.push_back(w.say("r.val.spaced.none", from));
        continue;
      }
      const std::string fails = fail.empty() ? "" : w.say("r.val.spaced.fail", counts_list(w, fail, false));
      parts.push_back(w.say("r.val.spaced.works", from, counts_list(w, work, open), fails));
    }
    return parts;
  }
  for (const auto& [n, e] : by) {
    if (e.first || e.second) break;
    parts.push_back(w.say("r.val.no_spaced", w.count("equally spaced value", static_cast<unsigned long long>(n))));
  }
  const int start = fewest(false), half = fewest(true);
  if (start > k.minimum) {
    if (half > 0 && half < start)
      parts.push_back(w.say("r.val.spaced.two", start, half, w.deg(half_offset[half])));
    else
      parts.push_back(w.say("r.val.spaced.one", start));
  }
  return parts;
}

std::string values_reason(const ClaimWriter& w, const Claim& c, const ClaimCheck& k) {
  std::vector<std::string> parts;
  const auto least = static_cast<unsigned long long>(c.counts.front());
  const auto minimum = static_cast<unsigned long long>(k.minimum);
  if (k.reason == ClaimReason::values_too_few && c.counts.front() < k.lower_bound) {
    parts.push_back(w.say("r.val.too_few", w.count("value", least), std::to_string(k.lower_bound)));
  } else if (k.reason == ClaimReason::values_minimum_unproved && c.counts.front() < k.minimum) {
    parts.push_back(w.say("r.val.no_witness", w.count("value.gen", least), std::to_string(k.minimum)));
    if (k.lower_bound > 1) parts.push_back(w.say("r.val.bound", std::to_string(k.lower_bound)));
  } else {
    // "Well-chosen" where equally spaced values of that count lose rank.
    bool spaced_minimum = k.minimum >= 2 * k.highest_harmonic + 1;
    for (const auto& sp : k.spacing) spaced_minimum = spaced_minimum || (sp.count == k.minimum && sp.full_rank);
    const std::string values = w.count(spaced_minimum ? "value.gen" : "chosen value.gen", minimum);
    if (k.certified)
      parts.push_back(w.say("r.val.min.proved", values, w.degs(k.witness_deg, 2)));
    else
      parts.push_back(w.say("r.val.min.witness", values, w.degs(k.witness_deg, 2), std::to_string(k.lower_bound)));
    if (k.reason == ClaimReason::values_minimum_unproved) parts.push_back(w.say("r.val.open", std::to_string(k.minimum)));
  }
  for (auto& s : spacing_parts(w, k)) parts.push_back(s);
  if (k.full_circle && k.highest_harmonic > 0) {
    const int any = 2 * k.highest_harmonic + 1;
    parts.push_back(w.say("r.val.any", w.count("distinct value", static_cast<unsigned long long>(any)),
                          std::to_string(k.highest_harmonic)));
    if (c.counts.back() > any)
      parts.back() += ", " + w.say("r.val.spare", w.number(std::to_string(c.counts.back())));
  }
  return ClaimWriter::join(parts, "; ");
}

std::string program_reason(const ClaimWriter& w, const Model& m, const Claim& c, const ClaimCheck& k) {
  (void)m;
  std::vector<std::string> parts;
  const std::string positions = w.count("position.gen", c.positions, false);
  std::string smallest;
  if (!k.minimal_grid.empty())
    smallest = w.say("r.prog.smallest", w.grid(k.minimal_grid), w.count("position.gen", k.minimal_positions, false),
                     k.minimal_proved ? claim_phrase(w.lang(), "r.prog.proved") : "");
  if (k.grids.empty()) {
    parts.push_back(w.say("r.prog.none", positions));
    parts.push_back(smallest.empty() ? w.say("r.prog.no_minimal") : smallest);
    return ClaimWriter::join(parts, "; ");
  }
  std::vector<std::string> sizes;
  for (const auto& g : k.grids) sizes.push_back(w.grid(g.sizes));
  parts.push_back(w.say("r.prog.grids", positions, ClaimWriter::join(sizes, ", ")));
  if (!smallest.empty()) parts.back() += " (" + smallest + ")";
  // The program angles, in Problem::program order (the model's program angles).
  const std::vector<std::size_t> program = m.program_angles();
  for (const auto& g : k.grids) {
    // From the start if that works, else the first that does, naming the angles moved.
    const numeric::GridFinding::Spaced* best = nullptr;
    bool from_start = false;
    for (const auto& sp : g.spaced) {
      if (!sp.identifies) continue;
      const bool start = std::all_of(sp.offsets_deg.begin(), sp.offsets_deg.end(), [](double d) { return d == 0; });
      if (!best || (start && !from_start)) {
        best = &sp;
        from_start = start;
      }
    }
    if (!best) {
      parts.push_back(w.say("r.prog.spaced.none", w.grid(g.sizes)));
      continue;
    }
    std::vector<std::string> from;
    for (std::size_t jj = 0; jj < best->offsets_deg.size(); ++jj)
      if (from_start ? jj == 0 : best->offsets_deg[jj] != 0)
        from.push_back(from_start ? w.deg(m.angles[program[jj]].min_deg)
                                  : w.say("r.prog.from", w.angle(program[jj]),
                                          w.deg(m.angles[program[jj]].min_deg + best->offsets_deg[jj])));
    std::string s = w.say(from_start ? "r.prog.spaced.start" : "r.prog.spaced", w.grid(g.sizes), ClaimWriter::join(from, ", "),
                          w.number(fmt::format("{:.3g}", best->condition)));
    if (!from_start) s += ", " + w.say("r.prog.not_from_start", w.deg(0));
    parts.push_back(s);
  }
  return ClaimWriter::join(parts, "; ");
}

std::string reason(const ClaimWriter& w, const Model& m, const ClaimCheck& k) {
  const Claim& c = m.claims.at(k.index);
  switch (c.kind) {
    case Claim::Kind::modulation: return modulation_reason(w, k);
    case Claim::Kind::block: return block_reason(w, k);
    case Claim::Kind::invariance: return invariance_reason(w, c, k);
    case Claim::Kind::values: return values_reason(w, c, k);
    case Claim::Kind::program: return program_reason(w, m, c, k);
  }
  return "";
}

// "15 claims: 12 confirmed, 3 refined, 0 not confirmed", and the undecided ones when there are.
std::string summary(const ClaimWriter& w, const numeric::ClaimChecks& checks) {
  const std::size_t undecided = checks.count(ClaimVerdict::undecided);
  if (undecided == 0)
    return w.say("summary", checks.checks.size(), checks.count(ClaimVerdict::confirmed),
                 checks.count(ClaimVerdict::refined), checks.count(ClaimVerdict::not_confirmed));
  return w.say("summary.undecided", checks.checks.size(), checks.count(ClaimVerdict::confirmed),
               checks.count(ClaimVerdict::refined), checks.count(ClaimVerdict::not_confirmed), undecided);
}

std::string where(const ClaimWriter& w, const Claim& c) { return w.text(w.lang() == Lang::Ru ? c.where_ru : c.where); }

nlohmann::json names_json(const Model& m, const std::vector<std::size_t>& ps) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t p : ps) a.push_back(m.parameters[p].name);
  return a;
}
nlohmann::json angles_json(const Model& m, const std::vector<std::size_t>& js) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t j : js) a.push_back(m.angles[j].name);
  return a;
}

}  // namespace

std::string verdict_text(Lang lang, ClaimVerdict v) { return claim_phrase(lang, "v." + verdict_key(v)); }

std::string claims_text(const Model& m, const numeric::ClaimChecks& checks) {
  if (checks.checks.empty()) return "";
  const ClaimWriter w(m, Lang::En, false);
  std::string s = "\nClaims of the source: " + summary(w, checks) + "\n";
  for (const auto& k : checks.checks) {
    const Claim& c = m.claims.at(k.index);
    s += fmt::format("  [{}] {}: {}\n", verdict_text(Lang::En, k.verdict), c.where, statement(w, m, c));
    s += "      " + reason(w, m, k) + "\n";
  }
  return s;
}

nlohmann::json claims_json(const Model& m, const numeric::ClaimChecks& checks) {
  const ClaimWriter w(m, Lang::En, false);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& k : checks.checks) {
    const Claim& c = m.claims.at(k.index);
    nlohmann::json j;
    j["kind"] = kind_key(c.kind);
    j["where"] = c.where;
    j["statement"] = statement(w, m, c);
    nlohmann::json at = nlohmann::json::object();
    for (const auto& [name, d] : c.at) at[name] = d;
    j["at"] = at;
    nlohmann::json figures = nlohmann::json::object();
    switch (c.kind) {
      case Claim::Kind::modulation: {
        j["parameters"] = names_json(m, c.parameters);
        j["by"] = angles_json(m, c.angles);
        nlohmann::json differs = nlohmann::json::array();
        for (const auto& f : k.modulation)
          differs.push_back({{"parameter", m.parameters[f.parameter].name}, {"found", angles_json(m, f.found)}});
        figures["differs"] = differs;
        break;
      }
      case Claim::Kind::block: {
        if (!c.name.empty()) j["name"] = c.name;
        j["parameters"] = names_json(m, c.parameters);
        figures["angle"] = k.separating_angle ? nlohmann::json(m.angles[*k.separating_angle].name) : nlohmann::json();
        nlohmann::json blocks = nlohmann::json::array();
        for (const auto& b : k.blocks)
          blocks.push_back({{"parameters", names_json(m, b.parameters)}, {"harmonics", b.harmonics},
                            {"outside", names_json(m, b.outside)}});
        figures["blocks"] = blocks;
        figures["zero_regressor"] = names_json(m, k.unregressed);
        break;
      }
      case Claim::Kind::invariance: {
        j["angle"] = m.angles[c.angle].name;
        j["value"] = c.value_deg;
        nlohmann::json to = angles_json(m, c.invariant_angles);
        for (std::size_t p : c.invariant_parameters) to.push_back(m.parameters[p].name);
        j["to"] = to;
        figures["invariance_values"] = k.invariance_values;
        figures["value_found"] = k.value_found;
        figures["rank_at_value"] = k.rank_at_value;
        if (k.value_at_constants) figures["value_at_constants"] = *k.value_at_constants;
        figures["vanishing"] = names_json(m, k.vanishing);
        figures["not_vanishing"] = names_json(m, k.not_vanishing);
        if (!c.invariant_angles.empty()) figures["stationary"] = k.stationary;
        break;
      }
      case Claim::Kind::values: {
        j["angle"] = m.angles[c.angle].name;
        j["counts"] = c.counts;
        j["sense"] = c.sense == Claim::Sense::minimal ? "minimal" : "sufficient";
        figures["minimum"] = k.minimum;
        figures["lower_bound"] = k.lower_bound;
        figures["certified"] = k.certified;
        figures["witness"] = k.witness_deg;
        figures["highest_harmonic"] = k.highest_harmonic;
        figures["any_distinct"] = 2 * k.highest_harmonic + 1;
        nlohmann::json spacing = nlohmann::json::array();
        for (const auto& s : k.spacing)
          spacing.push_back({{"count", s.count}, {"offset", s.offset_deg}, {"full_rank", s.full_rank}});
        figures["equally_spaced"] = spacing;
        break;
      }
      case Claim::Kind::program: {
        j["positions"] = c.positions;
        figures["continuum_rank"] = k.continuum_rank;
        figures["minimal_grid"] = k.minimal_grid;
        figures["minimal_positions"] = k.minimal_positions;
        figures["minimal_proved"] = k.minimal_proved;
        figures["short_sizes"] = k.short_sizes;
        nlohmann::json grids = nlohmann::json::array();
        for (const auto& g : k.grids) {
          nlohmann::json spaced = nlohmann::json::array();
          for (const auto& sp : g.spaced) {
            nlohmann::json e = {{"offsets", sp.offsets_deg}, {"identifies", sp.identifies}, {"rank", sp.rank}};
            if (sp.identifies) e["condition_number"] = sp.condition;
            spaced.push_back(e);
          }
          grids.push_back({{"sizes", g.sizes}, {"equally_spaced", spaced}});
        }
        figures["grids"] = grids;
        break;
      }
    }
    nlohmann::json fixed = nlohmann::json::object();
    for (const auto& [name, d] : k.fixed_deg) fixed[name] = d;
    figures["fixed"] = fixed;
    j["verdict"] = verdict_key(k.verdict);
    j["reason"] = reason_key(k.reason);
    j["figures"] = figures;
    j["text"] = reason(w, m, k);
    out.push_back(j);
  }
  return out;
}

std::string claims_latex(const Model& m, const numeric::ClaimChecks& checks, Lang lang) {
  if (checks.checks.empty()) return "";
  const ClaimWriter w(m, lang, true);
  std::string s = "\\section{" + claim_phrase(lang, "title") + "}\n";
  s += fmt::format(fmt::runtime(claim_phrase(lang, "intro")), cite_source(m)) + " " +
       summary(w, checks) + "\n\n";
  // p-columns that add up to the text width: the claim, where, the verdict, the reason.
  s += "{\\small\\setlength{\\tabcolsep}{3pt}\n";
  s += "\\begin{longtable}{@{}>{\\raggedright\\arraybackslash}p{0.28\\linewidth}"
       ">{\\raggedright\\arraybackslash}p{0.12\\linewidth}"
       ">{\\raggedright\\arraybackslash}p{0.14\\linewidth}"
       ">{\\raggedright\\arraybackslash}p{0.38\\linewidth}@{}}\n\\toprule\n";
  const std::string header = claim_phrase(lang, "col.claim") + " & " + claim_phrase(lang, "col.where") + " & " +
                             claim_phrase(lang, "col.verdict") + " & " + claim_phrase(lang, "col.reason") + "\\\\\\midrule\n";
  s += header + "\\endfirsthead\n\\toprule\n" + header + "\\endhead\n\\bottomrule\n\\endlastfoot\n";
  for (std::size_t i = 0; i < checks.checks.size(); ++i) {
    const ClaimCheck& k = checks.checks[i];
    const Claim& c = m.claims.at(k.index);
    if (i) s += "\\addlinespace\n";
    s += statement(w, m, c) + " & " + cite_source_at(m, where(w, c)) + " & " + verdict_text(lang, k.verdict) + " & " +
         reason(w, m, k) + "\\\\\n";
  }
  s += "\\end{longtable}}\n";
  return s;
}

nlohmann::json analyze_json(const symbolic::Analysis& a, const numeric::AnalysisConfirmation& c) {
  nlohmann::json j = analysis_json(a, c.checks ? &*c.checks : nullptr);
  if (!c.checks_skipped.empty()) j["numeric_checks_skipped"] = c.checks_skipped;
  if (c.claims) j["claims"] = claims_json(*a.model, *c.claims);
  if (!c.claims_skipped.empty()) j["claims_skipped"] = c.claims_skipped;
  return j;
}

}  // namespace harmonid::reports
