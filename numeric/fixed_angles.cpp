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
    if (!inv || inv->values.empty())
      throw InputError(Place{"", "--fix", 0, 0},
                       fmt::format("a design needs a value of the fixed angle {}: give --fix {}=DEG{}", name,
                                   name, inv && inv->generic ? "" : " (the analysis finds no value at which every "
                                                                     "parameter of interest is identifiable)"));
    fix[name] = inv->values.front().degrees;
    out.by_invariance.push_back(name);
  }
  ao.fix = fix;
  symbolic::Analysis fixed = symbolic::analyze(m, ao);
  out.analysis = std::move(fixed);
  return out;
}

}  // namespace harmonid::numeric
