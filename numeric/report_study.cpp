#include "numeric/report_study.h"

#include <fmt/format.h>

#include "numeric/evaluator.h"
#include "numeric/fixed_angles.h"
#include "numeric/truth.h"
#include "symbolic/errors.h"

namespace harmonid::numeric {

ReportStudy report_study(const symbolic::Model& model, const symbolic::Analysis& a,
                         const std::map<std::string, double>& fix, const std::map<std::string, double>& set,
                         const ReportStudyOptions& o) {
  if (o.criteria.empty()) throw InputError(Place{"", "--criteria", 0, 0}, "give at least one criterion");
  if (o.starts < 0 || o.starts > 1000)
    throw InputError(Place{"", fmt::format("--starts {}", o.starts), 0, 0}, "expected 0 to 1000 random starts");
  ReportStudy out;
  try {
    out.checks = check_analysis(a, model.constant_values(set), o.seed);
  } catch (const InputError&) {
    // Constants without values: the report says what was derived, without the numeric part.
  }
  out.set = set;
  if (!model.claims.empty()) {
    try {
      out.claims = check_claims(a, model.constant_values(set), o.seed);
    } catch (const InputError&) {
      // Constants without values: the claims need them, as the numeric part does.
    }
  }
  StudyRequest request;
  request.criteria = o.criteria;
  request.compare = o.compare;
  request.step_deg = o.step_deg;
  request.exchange.starts = o.starts;
  request.exchange.seed = o.seed;
  request.resolution_deg = o.resolution_deg;
  std::vector<std::string> by_invariance;
  if (out.checks && !a.problem.program.empty()) {
    try {
      FixedAngleAnalysis f = analysis_with_fixed_angles(model, fix, &a);
      out.fixed = std::make_unique<const symbolic::Analysis>(std::move(f.analysis));
      by_invariance = std::move(f.by_invariance);
    } catch (const InputError&) {
      out.fixed.reset();
      // A fixed angle with neither a value given nor an invariance value: the report says so.
      if (o.programs)
        for (std::size_t j : a.problem.free_fixed) {
          ReportStudy::NeedsFix need{model.angles[j].name, false, {}};
          bool valued = fix.count(need.angle) > 0;
          for (const auto& v : a.invariance)
            if (v.angle == j) {
              valued = valued || !v.values.empty();
              need.generic = v.generic;
              need.at_constants = v.degrees_at_constants();
            }
          if (!valued) out.programs_need_fix.push_back(std::move(need));
        }
    }
  }
  if (!out.fixed) return out;
  const symbolic::Analysis& fixed = *out.fixed;
  const auto constants = model.constant_values(set);
  for (std::size_t j : a.problem.free_fixed) out.spacing_fixed_deg[model.angles[j].name] = fixed.problem.fixed.at(j).degrees;
  const Evaluator ev(a.problem, constants, out.spacing_fixed_deg);
  std::vector<double> noise;
  for (const auto& ch : model.channels) noise.push_back(ch.noise && *ch.noise > 0 ? *ch.noise : 1.0);
  out.spacing = equal_spacing_rules(a, ev, noise);
  if (o.programs) {
    if (!(o.step_deg >= 0) || o.step_deg > 360)
      throw InputError(Place{"", fmt::format("--step {}", o.step_deg), 0, 0}, "the step must be positive");
    try {
      out.study = program_study(fixed, constants, request);
      out.study->compare_setup.fixed_by_invariance = by_invariance;
      if (!out.study->criteria.empty()) {
        const CriterionPrograms& c = out.study->criteria.front();
        out.positions_of_grid = c.grid.estimable || !c.free.estimable;
        const ExactDesign& e = out.positions_of_grid ? c.grid : c.free;
        if (!e.positions_deg.empty()) out.positions = position_table(fixed, constants, e.positions_deg);
      }
    } catch (const InputError& e) {
      // Said in the report, not hidden: e.g. a candidate set too large for an explicit --step.
      if (o.step_deg > 0) throw;
      out.programs_unavailable = e.what();
    }
  }
  if (out.study && !o.truth_file.empty() && !out.study->comparison.rows.empty()) {
    const Truth truth = read_truth_file(o.truth_file, model);
    const ComparisonRow& largest = out.study->comparison.rows.back();
    const bool equal = largest.equal.estimable;
    const Program program = equal ? design_program(out.study->compare_setup, largest.equal)
                                  : design_program(out.study->criteria.front().setup, out.study->criteria.front().grid);
    out.worked = worked_calibration(model, a, program, equal, truth, set, o.seed);
  }
  return out;
}

}  // namespace harmonid::numeric
