#include "reports/notes.h"

#include "symbolic/printing.h"

namespace harmonid::reports {

namespace {

std::string note_key(symbolic::Note::Kind k) { return std::string("note.") + symbolic::note_kind_name(k); }

// The sentence with its pieces already written: factors f0, f1, the parameter, the quantity.
std::string note_sentence(Lang lang, const symbolic::Note& n, const std::vector<std::string>& f,
                          const std::string& parameter, const std::string& quantity) {
  using K = symbolic::Note::Kind;
  const std::string key = note_key(n.kind);
  const auto factor = [&](std::size_t i) { return i < f.size() ? f[i] : std::string("?"); };
  switch (n.kind) {
    case K::JointUndecided: return say(lang, key, factor(0), factor(1));
    case K::ConditionUndecided:
    case K::NoRealSolutions:
    case K::InterestUndecided: return say(lang, key, factor(0));
    case K::RankAtValues: return say(lang, key, n.rank, parameter, factor(0));
    case K::OpaqueQuantity: return say(lang, key, quantity);
  }
  return "";
}

}  // namespace

std::string note_text(Lang lang, const symbolic::Note& n, const symbolic::Model& m) {
  std::vector<std::string> f;
  for (const auto& e : n.factors) f.push_back(symbolic::to_model_syntax(e));
  const std::string parameter = n.parameter < m.parameters.size() ? m.parameters[n.parameter].name : "";
  return note_sentence(lang, n, f, parameter, n.quantity);
}

std::string note_tex(Lang lang, const symbolic::Note& n, const std::function<std::string(const GiNaC::ex&)>& math,
                     const std::function<std::string(std::size_t)>& param,
                     const std::function<std::string(const std::string&)>& quantity) {
  std::vector<std::string> f;
  for (const auto& e : n.factors) f.push_back("$" + math(e) + "$");
  const std::string parameter = n.kind == symbolic::Note::Kind::RankAtValues ? "$" + param(n.parameter) + "$" : "";
  const std::string q = n.kind == symbolic::Note::Kind::OpaqueQuantity ? quantity(n.quantity) : "";
  return note_sentence(lang, n, f, parameter, q);
}

}  // namespace harmonid::reports
