#include "reports/estimate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/format.h"
#include "reports/json.h"
#include "symbolic/plural.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

namespace {

std::string names(const symbolic::Model& m, const std::vector<std::size_t>& qs) {
  return qs.empty() ? "none" : names_text(m, qs);
}

Json combination_coefficients(const symbolic::Model& m, const symbolic::Combination& c) {
  Json j = Json::object();
  for (const auto& [q, coef] : c.terms) j[m.parameters[q].name] = symbolic::to_model_syntax(coef);
  return j;
}

}  // namespace

Json number_json(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

std::string target_text(const numeric::Estimator& e, std::size_t q) {
  const numeric::Target& t = e.targets[q];
  const symbolic::Model& m = *e.model;
  if (t.kind == numeric::Target::kParameter) return m.parameters[q].name;
  if (t.kind != numeric::Target::kCombination) return "";
  if (t.combination) return combination_text(m, *t.combination);
  symbolic::Combination c;
  for (Eigen::Index p = 0; p < t.functional.size(); ++p)
    if (t.functional(p) != 0)
      c.terms.emplace_back(static_cast<std::size_t>(p), GiNaC::numeric(t.functional(p)));
  return combination_text(m, c);
}

std::string status_text(const numeric::Estimator& e, std::size_t q) {
  if (std::find(e.omitted.begin(), e.omitted.end(), q) != e.omitted.end()) return "omitted";
  return e.targets[q].kind == numeric::Target::kNone ? "not identifiable" : "estimated";
}

std::string fixed_text(const numeric::Estimator& e) {
  std::string s;
  for (const auto& [name, v] : e.fixed_deg)
    s += (s.empty() ? "" : ", ") + name + " = " + degrees_text(v) + " deg";
  return s;
}

namespace {

}  // namespace

Json fixed_json(const numeric::Estimator& e) {
  Json j = Json::object();
  for (const auto& [name, v] : e.fixed_deg) j[name] = degrees_json(v);
  return j;
}

std::string estimate_text(const numeric::Estimate& r) {
  const numeric::Estimator& e = r.estimator;
  const symbolic::Model& m = *e.model;
  std::string o;
  auto line = [&](const std::string& s) { o += s + "\n"; };
  const std::string fixed = fixed_text(e);
  line(fmt::format("Estimates of {} from {}: {}, {}{}", m.name, r.data_file,
                   count_en(r.rows, "position", "positions"),
                   count_en(r.measurements, "measurement", "measurements"), fixed.empty() ? "" : "; " + fixed));
  std::vector<std::size_t> hidden;
  for (std::size_t j = 0; j < e.kept.size(); ++j)
    if (!e.reduced.identifiable[j]) hidden.push_back(e.kept[j]);
  line(
      fmt::format("Estimator: least squares on {} of {} (omitted: {}), rank {}, "
                  "condition number {:.4g}; not identifiable with this data: {}",
                  e.kept.size(), count_en(m.parameters.size(), "parameter", "parameters"), names(m, e.omitted), e.reduced.rank,
                  e.reduced.condition_number, names(m, hidden)));
  std::string noise;
  for (std::size_t c = 0; c < e.channels(); ++c)
    noise += fmt::format("{}{} {} ({})", c ? ", " : "", e.channel_names[c], short_number(r.channel_sigma[c]),
                         e.noise_given[c] ? "model: " + short_number(e.noise[c]) : "no noise in the model");
  line(
      fmt::format("Residuals: weighted sum of squares {}, {}; noise estimated "
                  "from them: {}",
                  short_number(r.weighted_rss), count_en(r.dof, "degree of freedom", "degrees of freedom"), r.dof ? noise : "unknown (no redundancy)"));
  line("");
  std::size_t width = 9;
  for (const auto& p : m.parameters) width = std::max(width, p.name.size());
  line(
      fmt::format("{:<{}}  {:>13}  {:>11}  {}", "parameter", width, "estimate", "std", "measures"));
  for (const auto& pe : r.parameters) {
    const std::string name = m.parameters[pe.parameter].name;
    const std::string status = status_text(e, pe.parameter);
    if (status != "estimated") {
      line(fmt::format("{:<{}}  {}", name, width, status));
      continue;
    }
    const std::string t = target_text(e, pe.parameter);
    const std::string measures = t.empty()
                                     ? "biased by the omitted parameters (depends on the program)"
                                 : t == name ? ""
                                             : t;
    line(fmt::format("{:<{}}  {:>13}  {:>11}  {}", name, width, short_number(pe.value), short_number(pe.std),
                     measures));
  }
  if (!r.combinations.empty()) {
    line("");
    line("Identifiable combinations:");
    for (const auto& cv : r.combinations)
      line(fmt::format("  {} = {} (std {})",
                       combination_text(m, e.combinations[cv.combination].combination),
                       short_number(cv.value), short_number(cv.std)));
  }
  line("");
  std::string header = "line";
  for (const auto& a : r.estimator.analysis.problem.program)
    header += fmt::format("  {:>10}", m.angles[a].name);
  for (const auto& ch : e.channel_names) header += fmt::format("  {:>12}", ch);
  line(fmt::format("Residuals by position (largest |e| = {}):", short_number(r.max_abs_residual)));
  line(header);
  for (const auto& res : r.residuals) {
    std::string s = fmt::format("{:>4}", res.line);
    for (double d : res.angles_deg) s += fmt::format("  {:>10}", degrees_text(d));
    for (double v : res.residuals) s += fmt::format("  {:>12.4e}", v);
    line(s);
  }
  line("");
  line(r.interest_estimated
           ? "Verdict: every parameter of interest is estimated."
           : "Verdict: some parameters of interest cannot be estimated from this data.");
  return o;
}

Json estimate_json(const numeric::Estimate& r) {
  const numeric::Estimator& e = r.estimator;
  const symbolic::Model& m = *e.model;
  Json j;
  j["model"] = m.name;
  j["data"] = r.data_file;
  j["positions"] = r.rows;
  j["measurements"] = r.measurements;
  j["fixed"] = fixed_json(e);
  Json omitted = Json::array();
  for (std::size_t q : e.omitted) omitted.push_back(m.parameters[q].name);
  j["omitted"] = omitted;
  j["rank"] = e.reduced.rank;
  j["condition_number"] = number_json(
      std::isfinite(e.reduced.condition_number) ? e.reduced.condition_number : std::nan(""));
  j["dof"] = r.dof;
  j["weighted_rss"] = r.weighted_rss;
  j["unit_sigma"] = number_json(r.unit_sigma);
  Json sigma = Json::object(), model_noise = Json::object();
  for (std::size_t c = 0; c < e.channels(); ++c) {
    sigma[e.channel_names[c]] = number_json(r.channel_sigma[c]);
    model_noise[e.channel_names[c]] = e.noise_given[c] ? Json(e.noise[c]) : Json(nullptr);
  }
  j["sigma"] = sigma;
  j["model_noise"] = model_noise;
  Json params = Json::array();
  for (const auto& pe : r.parameters) {
    const auto& p = m.parameters[pe.parameter];
    Json q;
    q["name"] = p.name;
    q["group"] = p.group;
    q["interest"] = p.interest;
    q["status"] = status_text(e, pe.parameter);
    const std::string t = target_text(e, pe.parameter);
    q["measures"] = t.empty() ? Json(nullptr) : Json(t);
    q["estimate"] = number_json(pe.value);
    q["std"] = number_json(pe.std);
    params.push_back(q);
  }
  j["parameters"] = params;
  Json combos = Json::array();
  for (const auto& cv : r.combinations) {
    const auto& c = e.combinations[cv.combination].combination;
    Json q;
    q["combination"] = combination_coefficients(m, c);
    q["text"] = combination_text(m, c);
    q["estimate"] = number_json(cv.value);
    q["std"] = number_json(cv.std);
    combos.push_back(q);
  }
  j["combinations"] = combos;
  Json res = Json::array();
  for (const auto& rr : r.residuals) {
    Json q;
    q["line"] = rr.line;
    for (std::size_t a = 0; a < rr.angles_deg.size(); ++a)
      q[m.angles[e.analysis.problem.program[a]].name] = degrees_json(rr.angles_deg[a]);
    for (std::size_t c = 0; c < rr.residuals.size(); ++c) q[e.channel_names[c]] = rr.residuals[c];
    res.push_back(q);
  }
  j["residuals"] = res;
  j["interest_estimated"] = r.interest_estimated;
  return j;
}

}  // namespace harmonid::reports
