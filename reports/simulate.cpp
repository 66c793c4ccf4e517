#include "reports/simulate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/estimate.h"
#include "reports/format.h"
#include "symbolic/plural.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

namespace {

constexpr const char* kGenerator = "SplitMix64, Box-Muller";

// The omitted part of a target f: f^T x - x_k, written in the model language.
std::string bias_text(const numeric::Estimator& e, std::size_t q) {
  const numeric::Target& t = e.targets[q];
  if (t.kind != numeric::Target::kCombination) return "";
  symbolic::Combination rest;
  if (t.combination) {
    for (const auto& term : t.combination->terms)
      if (term.first != q) rest.terms.push_back(term);
  } else {
    for (Eigen::Index p = 0; p < t.functional.size(); ++p)
      if (static_cast<std::size_t>(p) != q && t.functional(p) != 0)
        rest.terms.emplace_back(static_cast<std::size_t>(p), GiNaC::numeric(t.functional(p)));
  }
  return combination_text(*e.model, rest);
}

void add_statistics(Json& j, const numeric::Statistics& s) {
  j["mean"] = s.mean;
  j["mean_error"] = s.mean_error;
  j["std"] = number_json(s.std);
  j["predicted_std"] = s.predicted_std;
  j["standard_error"] = s.standard_error;
  j["predicted_bias"] = number_json(s.predicted_bias);
  j["program_bias"] = s.program_bias;
  j["z"] = s.z;
}

}  // namespace

std::string simulate_text(const numeric::Simulation& s) {
  const numeric::Estimator& e = s.estimator;
  const symbolic::Model& m = *e.model;
  std::string o;
  auto line = [&](const std::string& t) { o += t + "\n"; };
  const std::string fixed = fixed_text(e);
  line(fmt::format("Simulated calibration of {} on {}: {}, {} per channel{}",
                   m.name, s.program_file, count_en(s.positions, "position", "positions"),
                   count_en(s.measurements, "measurement", "measurements"),
                   fixed.empty() ? "" : "; " + fixed));
  const auto defaulted = s.truth.defaulted(m);
  line(fmt::format(
      "True values: {}{}", s.truth.file,
      defaulted.empty() ? "" : "; taken as 0: " + fmt::format("{}", fmt::join(defaulted, ", "))));
  std::string noise;
  for (std::size_t c = 0; c < e.channels(); ++c)
    noise += fmt::format("{}{} {}{}", c ? ", " : "", e.channel_names[c], short_number(e.noise[c]),
                         e.noise_given[c] ? "" : " (none in the model)");
  line("Noise (standard deviation): " + noise);
  line(fmt::format("{}, seed {} ({})", count_en(s.trials, "trial", "trials"), s.seed, kGenerator));
  std::vector<std::size_t> hidden;
  for (std::size_t j = 0; j < e.kept.size(); ++j)
    if (!e.reduced.identifiable[j]) hidden.push_back(e.kept[j]);
  line(fmt::format(
      "Estimator: least squares on {} of {} (omitted: {}), rank {}, "
      "condition number {:.4g}; not identifiable with this program: {}",
      e.kept.size(), count_en(m.parameters.size(), "parameter", "parameters"), e.omitted.empty() ? "none" : names_text(m, e.omitted),
      e.reduced.rank, e.reduced.condition_number, hidden.empty() ? "none" : names_text(m, hidden)));
  line("");
  std::size_t width = 9;
  for (const auto& p : m.parameters) width = std::max(width, p.name.size());
  line(fmt::format("{:<{}}  {:>11}  {:>12}  {:>11}  {:>11}  {:>12}  {:>6}", "parameter", width,
                   "true", "mean error", "std", "pred. std", "pred. bias", "z"));
  for (const auto& ps : s.parameters) {
    const std::string name = m.parameters[ps.parameter].name;
    if (!ps.stats) {
      line(fmt::format("{:<{}}  {:>11}  {}", name, width, short_number(ps.truth),
                       status_text(e, ps.parameter)));
      continue;
    }
    const auto& st = *ps.stats;
    const double bias = std::isnan(st.predicted_bias) ? st.program_bias : st.predicted_bias;
    line(fmt::format("{:<{}}  {:>11}  {:>12}  {:>11}  {:>11}  {:>12}{} {:>6.2f}", name, width,
                     short_number(ps.truth), short_number(st.mean_error), short_number(st.std), short_number(st.predicted_std),
                     short_number(bias), std::isnan(st.predicted_bias) ? "*" : " ", st.z));
  }
  bool program_only = false;
  std::vector<std::string> notes;
  for (const auto& ps : s.parameters) {
    if (!ps.stats) continue;
    if (std::isnan(ps.stats->predicted_bias)) program_only = true;
    const std::string b = bias_text(e, ps.parameter);
    if (!b.empty())
      notes.push_back(fmt::format("  {} measures {}: predicted bias {} = {}",
                                  m.parameters[ps.parameter].name, target_text(e, ps.parameter), b,
                                  short_number(ps.stats->predicted_bias)));
  }
  line("");
  line("std: over the trials; pred. std: sqrt((M^T W M)^+) of the estimator; pred. bias: from the");
  line(
      "identifiable combinations at the true values; z = (mean error - pred. bias) / (pred. std / "
      "sqrt(trials))");
  if (program_only)
    line(
        "*: the omitted parameters are not confounded with kept ones, so the bias depends on the "
        "program: this is the program's exact bias");
  if (!notes.empty()) {
    line("Estimates biased by omitted parameters:");
    for (const auto& n : notes) line(n);
  }
  if (!s.combinations.empty()) {
    line("Identifiable combinations:");
    for (const auto& cs : s.combinations)
      line(fmt::format("  {}: true {}, mean error {}, std {} (predicted {}), z {:.2f}",
                       combination_text(m, e.combinations[cs.combination].combination),
                       short_number(cs.stats.truth), short_number(cs.stats.mean_error), short_number(cs.stats.std),
                       short_number(cs.stats.predicted_std), cs.stats.z));
  }
  line("");
  const bool any =
      !s.combinations.empty() ||
      std::any_of(s.parameters.begin(), s.parameters.end(),
                  [](const numeric::ParameterSimulation& p) { return p.stats.has_value(); });
  if (!any) {
    line("Verdict: nothing can be estimated with this program.");
    return o;
  }
  std::string verdict = s.interest_estimated
                            ? "every parameter of interest is estimated"
                            : "some parameters of interest cannot be estimated with this program";
  verdict += fmt::format("; the simulation {} the predictions (max |z| = {:.2f}",
                         s.consistent ? "agrees with" : "DISAGREES with", s.max_abs_z);
  if (s.trials > 1)
    verdict += fmt::format(", std within {:.1f}% of predicted", 100 * s.max_std_deviation);
  line("Verdict: " + verdict + ").");
  return o;
}

Json simulate_json(const numeric::Simulation& s) {
  const numeric::Estimator& e = s.estimator;
  const symbolic::Model& m = *e.model;
  Json j;
  j["model"] = m.name;
  j["program"] = s.program_file;
  j["positions"] = s.positions;
  j["measurements"] = s.measurements;
  j["fixed"] = fixed_json(e);
  Json truth;
  truth["file"] = s.truth.file;
  truth["defaulted"] = s.truth.defaulted(m);
  j["truth"] = truth;
  j["trials"] = s.trials;
  j["seed"] = s.seed;
  j["generator"] = kGenerator;
  Json noise = Json::object();
  for (std::size_t c = 0; c < e.channels(); ++c) noise[e.channel_names[c]] = e.noise[c];
  j["noise"] = noise;
  Json omitted = Json::array();
  for (std::size_t q : e.omitted) omitted.push_back(m.parameters[q].name);
  j["omitted"] = omitted;
  j["rank"] = e.reduced.rank;
  j["condition_number"] = number_json(
      std::isfinite(e.reduced.condition_number) ? e.reduced.condition_number : std::nan(""));
  Json params = Json::array();
  for (const auto& ps : s.parameters) {
    const auto& p = m.parameters[ps.parameter];
    Json q;
    q["name"] = p.name;
    q["group"] = p.group;
    q["interest"] = p.interest;
    q["true"] = ps.truth;
    q["status"] = status_text(e, ps.parameter);
    const std::string t = target_text(e, ps.parameter);
    q["measures"] = t.empty() ? Json(nullptr) : Json(t);
    if (ps.stats) {
      add_statistics(q, *ps.stats);
    } else {
      for (const char* k : {"mean", "mean_error", "std", "predicted_std", "standard_error",
                            "predicted_bias", "program_bias", "z"})
        q[k] = nullptr;
    }
    params.push_back(q);
  }
  j["parameters"] = params;
  Json combos = Json::array();
  for (const auto& cs : s.combinations) {
    const auto& c = e.combinations[cs.combination].combination;
    Json q;
    Json coef = Json::object();
    for (const auto& [p, ex] : c.terms) coef[m.parameters[p].name] = symbolic::to_model_syntax(ex);
    q["combination"] = coef;
    q["text"] = combination_text(m, c);
    q["true"] = cs.stats.truth;
    add_statistics(q, cs.stats);
    combos.push_back(q);
  }
  j["combinations"] = combos;
  j["interest_estimated"] = s.interest_estimated;
  j["consistent"] = s.consistent;
  j["max_abs_z"] = s.max_abs_z;
  j["max_std_deviation"] = number_json(s.trials > 1 ? s.max_std_deviation : std::nan(""));
  return j;
}

}  // namespace harmonid::reports
