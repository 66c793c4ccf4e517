#include "symbolic/analysis.h"

#include <chrono>

namespace harmonid::symbolic {

Analysis analyze(const Model& model, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Analysis a;
  a.model = &model;
  a.options = options;
  a.problem = prepare(model, extract_regressors(model), options.fix);
  a.matrix = coefficient_matrix(a.problem);
  const Problem& p = a.problem;

  const auto mod = modulation(p);
  a.parameters.resize(model.parameters.size());
  for (std::size_t q = 0; q < model.parameters.size(); ++q) {
    ParameterAnalysis& pa = a.parameters[q];
    pa.modulated_by = mod[q];
    for (std::size_t ch = 0; ch < p.reg.channels.size(); ++ch)
      for (const auto& [key, coef] :
           fold(p.reg.channels[ch].form[q], p.program, p.free_fixed, p.reg.angles))
        pa.harmonics.push_back({ch, key, coef});
  }
  a.blocks = decompose(p, a.matrix);
  for (std::size_t b = 0; b < a.blocks.size(); ++b)
    for (std::size_t q : a.blocks[b].parameters) a.parameters[q].block = b;

  a.identifiability = identify(p, a.matrix, options.conditions);
  for (std::size_t q = 0; q < model.parameters.size(); ++q)
    a.parameters[q].identifiable = a.identifiability.identifiable[q];
  a.interest_identifiable = interest_identifiable(p, a.identifiability);
  a.invariance = invariance(p, a.matrix, a.identifiability, options.set);
  if (options.grid) a.grid = grid_conditions(p, a.matrix, a.identifiability, options.seed);
  a.gramian = gramian(p, a.matrix, a.identifiability.rank);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a;
}

}  // namespace harmonid::symbolic
