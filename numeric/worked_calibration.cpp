#include "numeric/worked_calibration.h"

#include <algorithm>
#include <cmath>

#include "numeric/aliasing.h"

namespace harmonid::numeric {

namespace {

Simulation run_program(const symbolic::Model& model, const Program& program, const Truth& truth,
                       const std::map<std::string, double>& set, const std::vector<std::string>& omit,
                       std::size_t trials, std::uint64_t seed) {
  SimulateOptions so;
  so.estimator.set = set;
  so.estimator.omit = omit;
  so.trials = trials;
  so.seed = seed;
  return simulate(model, program, truth, so);
}

bool same_degrees(double a, double b) { return std::fabs(reduce_degrees(a) - reduce_degrees(b)) < 1e-9; }

}  // namespace

std::vector<std::size_t> vanishing_parameters(const symbolic::Analysis& fixed) {
  std::vector<std::size_t> out;
  for (std::size_t q = 0; q < fixed.parameters.size(); ++q) {
    bool zero = true;
    for (const auto& h : fixed.parameters[q].harmonics) zero = zero && GiNaC::normal(h.coefficient).is_zero();
    if (zero) out.push_back(q);
  }
  return out;
}

WorkedCalibration worked_calibration(const symbolic::Model& model, const symbolic::Analysis& a,
                                     const Program& program, bool equally_spaced, const Truth& truth,
                                     const std::map<std::string, double>& set, std::uint64_t seed) {
  WorkedCalibration w;
  w.program = program;
  w.equally_spaced = equally_spaced;
  w.truth = truth;
  w.seed = seed;
  w.run = run_program(model, program, truth, set, {}, 1, seed);
  EstimatorOptions eo;
  eo.set = set;
  w.estimate = estimate(model, first_trial_data(w.run, program), eo);

  // The first fixed angle with an invariance value at which something vanishes.
  for (const auto& inv : a.invariance) {
    if (inv.generic || inv.values.empty()) continue;
    const std::string& name = model.angles[inv.angle].name;
    const auto it = program.fixed_deg.find(name);
    if (it == program.fixed_deg.end()) continue;
    const double v = inv.values.front().degrees;
    const auto is_invariance = [&](double d) {
      return std::any_of(inv.values.begin(), inv.values.end(), [&](const auto& x) { return same_degrees(x.degrees, d); });
    };
    // The analysis at v: the run's own when the program is there already.
    Program at_v = program;
    at_v.fixed_deg[name] = v;
    std::vector<std::size_t> vanishing;
    if (same_degrees(it->second, v))
      vanishing = vanishing_parameters(w.run.estimator.analysis);
    else
      vanishing = vanishing_parameters(run_program(model, at_v, truth, set, {}, 1, seed).estimator.analysis);
    std::vector<std::size_t> omitted;
    std::vector<std::string> omit;
    for (std::size_t q : vanishing)
      if (!model.parameters[q].interest) {
        omitted.push_back(q);
        omit.push_back(model.parameters[q].name);
      }
    if (omitted.empty()) continue;
    double off = reduce_degrees(v - 30);
    if (is_invariance(off)) off = reduce_degrees(v + 30);
    if (is_invariance(off)) continue;
    Program at_w = program;
    at_w.fixed_deg[name] = off;
    InvarianceBias b;
    b.angle = inv.angle;
    b.invariance_deg = v;
    b.vanishing = vanishing;
    b.omitted = omitted;
    b.off = {off, run_program(model, at_w, truth, set, omit, kBiasTrials, seed)};
    b.at = {v, run_program(model, at_v, truth, set, omit, kBiasTrials, seed)};
    w.bias = std::move(b);
    break;
  }
  return w;
}

}  // namespace harmonid::numeric
