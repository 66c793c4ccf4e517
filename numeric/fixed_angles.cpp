#include "numeric/fixed_angles.h"

#include <fmt/format.h>

#include "symbolic/errors.h"

namespace harmonid::numeric {

FixedAngleAnalysis analysis_with_fixed_angles(const symbolic::Model& m, std::map<std::string, double> fix,
                                              const symbolic::Analysis* with_fix) {
  symbolic::AnalysisOptions ao;
  ao.fix = fix;
  ao.conditions = false;
  FixedAngleAnalysis out;
  if (!with_fix) out.analysis = symbolic::analyze(m, ao);
  const symbolic::Analysis& a = with_fix ? *with_fix : out.analysis;
  if (a.problem.free_fixed.empty()) {
    if (with_fix) out.analysis = symbolic::analyze(m, ao);
    return out;
  }
  for (std::size_t j : a.problem.free_fixed) {
    const std::string& name = m.angles[j].name;
    const symbolic::Invariance* inv = nullptr;
    for (const auto& v : a.invariance)
      if (v.angle == j) inv = &v;
    if (!inv || inv->values.empty()) {
      // Values that depend on the constants are known at the constants' values only: the user
      // gives the one the stand will be set to.
      const std::vector<double> at_constants = inv ? inv->degrees_at_constants() : std::vector<double>();
      std::string why;
      if (!at_constants.empty()) {
        std::string list;
        for (double d : at_constants) list += (list.empty() ? "" : ", ") + fmt::format("{:.3f}", d);
        why = fmt::format(" (every parameter of interest is identifiable at values that depend on the constants: "
                          "{} = {} deg at their values)", name, list);
      } else if (!(inv && inv->generic)) {
        why = " (the analysis finds no value at which every parameter of interest is identifiable)";
      }
      throw InputError(Place{"", "--fix", 0, 0},
                       fmt::format("a design needs a value of the fixed angle {}: give --fix {}=DEG{}", name, name, why));
    }
    fix[name] = inv->values.front().degrees;
    out.by_invariance.push_back(name);
  }
  ao.fix = fix;
  symbolic::Analysis fixed = symbolic::analyze(m, ao);
  out.analysis = std::move(fixed);
  return out;
}

}  // namespace harmonid::numeric
