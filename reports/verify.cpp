#include "reports/verify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/format.h"
#include "reports/json.h"
#include "symbolic/plural.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

using numeric::Direction;
using numeric::Verification;

namespace {

// Coefficients found numerically: within rounding of an integer, they are that integer.
double snap(double c) {
  const double r = std::round(c);
  return std::fabs(c - r) < 1e-9 * std::max(1.0, std::fabs(c)) ? r : c;
}

std::string number_text(double c) { return fmt::format("{:.6g}", snap(c) == 0 ? 0.0 : snap(c)); }

// "name", "-name", "2*name", "0.5*name", and for the name "1" the number alone.
std::string scaled_term(double c, const std::string& name) {
  c = snap(c);
  if (name == "1") return number_text(c);
  if (c == 1) return name;
  if (c == -1) return "-" + name;
  return number_text(c) + "*" + name;
}

std::string sum_text(const std::vector<std::string>& terms) {
  std::string s;
  for (const auto& t : terms) {
    if (s.empty())
      s = t;
    else if (t[0] == '-')
      s += " - " + t.substr(1);
    else
      s += " + " + t;
  }
  return s.empty() ? "0" : s;
}

std::string values_list(const std::vector<double>& vs) {
  std::string s;
  for (double d : vs) s += (s.empty() ? "" : ", ") + degrees_text(d);
  return s;
}

// "3 equally spaced alpha2 values from 0 deg (0, 120, 240)".
std::string values_text(const numeric::AngleAliasing& aa, const std::string& angle) {
  const std::size_t n = aa.values_deg.size();
  if (n == 1)
    return fmt::format("a single {} value ({} deg)", angle, degrees_text(aa.values_deg[0]));
  if (aa.step_deg && aa.full_circle)
    return fmt::format("{} equally spaced {} values from {} deg ({})", n, angle,
                       degrees_text(aa.values_deg[0]), values_list(aa.values_deg));
  if (aa.step_deg)
    return fmt::format("{} {} values in steps of {} deg from {} deg ({})", n, angle,
                       degrees_text(*aa.step_deg), degrees_text(aa.values_deg[0]),
                       values_list(aa.values_deg));
  return fmt::format("{} {} values ({} deg)", n, angle, values_list(aa.values_deg));
}

// "wZ and wYZ merge; wX unidentifiable".
std::string consequences_text(const symbolic::Model& m, const std::vector<Direction>& ds) {
  std::vector<std::string> parts, alone;
  for (const auto& d : ds) {
    std::vector<std::string> names;
    for (const auto& [p, c] : d.terms) names.push_back(m.parameters[p].name);
    if (names.size() == 1)
      alone.push_back(names[0]);
    else
      parts.push_back(
          fmt::format("{} merge ({} is hidden)", and_list(names), direction_text(m, d)));
  }
  if (!alone.empty()) parts.insert(parts.begin(), and_list(alone) + " unidentifiable");
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
  return s;
}

std::string angle_name(const Verification& v, const numeric::AngleAliasing& aa) {
  return v.analysis->model->angles[aa.angle].name;
}

Json direction_json(const symbolic::Model& m, const Direction& d) {
  Json j = Json::object();
  for (const auto& [p, c] : d.terms) j[m.parameters[p].name] = integral_json(snap(c));
  return j;
}

Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

}  // namespace

std::string relation_text(const numeric::HarmonicRelation& r, const std::string& angle) {
  const std::string lhs = symbolic::harmonic_name(r.harmonic, angle);
  if (r.equals.empty()) return lhs + " vanishes";
  std::vector<std::string> terms;
  for (const auto& [h, c] : r.equals)
    terms.push_back(scaled_term(c, symbolic::harmonic_name(h, angle)));
  return lhs + " = " + sum_text(terms);
}

std::string direction_text(const symbolic::Model& m, const Direction& d) {
  std::vector<std::string> terms;
  for (const auto& [p, c] : d.terms) terms.push_back(scaled_term(c, m.parameters[p].name));
  return sum_text(terms);
}

std::vector<AliasingMessage> aliasing_messages(const Verification& v) {
  const symbolic::Model& m = *v.analysis->model;
  const numeric::Aliasing& al = v.aliasing;
  std::vector<AliasingMessage> out;
  if (al.continuum_rank < v.continuum_rank) {
    std::vector<std::string> factors;
    for (std::size_t k : v.vanishing_conditions)
      factors.push_back(
          symbolic::to_model_syntax(v.analysis->identifiability.degenerate_when[k].factor));
    AliasingMessage msg;
    msg.kind = "constants";
    msg.rank_lost = v.continuum_rank - al.continuum_rank;
    msg.conditions = factors;
    msg.text = fmt::format(
        "at these values of the constants the model has rank {} even over the continuum of "
        "positions (generic rank {}){}",
        al.continuum_rank, v.continuum_rank,
        factors.empty() ? std::string()
                        : ": " + and_list(factors) + english_form(factors.size(), " is 0", " are 0"));
    out.push_back(msg);
  }
  for (const auto& aa : al.angles) {
    const std::string angle = angle_name(v, aa);
    const int n = static_cast<int>(aa.values_deg.size());
    if (n < aa.lower_bound || n < aa.minimum) {
      AliasingMessage msg;
      msg.kind = "too few values";
      msg.angle = angle;
      msg.text = n < aa.lower_bound
                     ? fmt::format(
                           "only {} distinct {} {}: any program needs at least {} "
                           "(a proved lower bound; see harmonid analyze)",
                           n, angle, english_form(n, "value", "values"), aa.lower_bound)
                     : fmt::format(
                           "{} distinct {} {}: fewer than the {} of the analysis' "
                           "witness grid (at least {} {} needed, proved)",
                           n, angle, english_form(n, "value", "values"), aa.minimum, aa.lower_bound,
                           english_form(aa.lower_bound, "is", "are"));
      out.push_back(msg);
    }
    for (const auto& r : aa.relations) {
      if (r.hidden.empty()) continue;
      AliasingMessage msg;
      msg.kind = "relation";
      msg.angle = angle;
      msg.relation = relation_text(r, angle);
      msg.rank_lost = al.continuum_rank > r.rank ? al.continuum_rank - r.rank : 0;
      msg.hidden = &r.hidden;
      msg.text = fmt::format("{}: {} on these values; {}", values_text(aa, angle), msg.relation,
                             consequences_text(m, r.hidden));
      out.push_back(msg);
    }
    if (!aa.hidden_together.empty()) {
      std::vector<std::string> rels, vanish;
      for (const auto& r : aa.relations) {
        rels.push_back(relation_text(r, angle));
        if (r.equals.empty()) vanish.push_back(symbolic::harmonic_name(r.harmonic, angle));
      }
      AliasingMessage msg;
      msg.kind = "relations together";
      msg.angle = angle;
      msg.relation = vanish.size() == rels.size()
                         ? and_list(vanish) + english_form(vanish.size(), " vanishes", " vanish")
                         : and_list(rels);
      msg.hidden = &aa.hidden_together;
      msg.rank_lost = aa.hidden_together.size();
      msg.text = fmt::format("{}: {} on these values, together; {}", values_text(aa, angle),
                             msg.relation, consequences_text(m, aa.hidden_together));
      out.push_back(msg);
    }
  }
  if (!al.hidden_jointly.empty()) {
    std::vector<std::string> angles;
    for (const auto& aa : al.angles) angles.push_back(angle_name(v, aa));
    AliasingMessage msg;
    msg.kind = "joint";
    msg.hidden = &al.hidden_jointly;
    msg.rank_lost = al.hidden_jointly.size();
    std::size_t combinations = 1;
    for (const auto& aa : al.angles) combinations *= aa.values_deg.size();
    msg.text = fmt::format(
        "{}: {}",
        v.grid ? "the grid of these values of " + and_list(angles) +
                     " together (no single angle's values alone)"
               : fmt::format("the positions use {} of the {} of these values of {}", v.positions,
                             count_en(combinations, "combination", "combinations"), and_list(angles)),
        consequences_text(m, al.hidden_jointly));
    out.push_back(msg);
  }
  if (v.rank < al.continuum_rank && al.hidden.empty()) {
    AliasingMessage msg;
    msg.kind = "numerical";
    msg.rank_lost = al.continuum_rank - v.rank;
    msg.text =
        "no aliasing of the angles' values explains it: the loss is numerical "
        "(the smallest singular values are at rounding level)";
    out.push_back(msg);
  }
  return out;
}

std::string verify_text(const Verification& v) {
  const symbolic::Analysis& a = *v.analysis;
  const symbolic::Model& m = *a.model;
  std::string o;
  auto line = [&](const std::string& s) { o += s + "\n"; };

  line(fmt::format("Model {}{}", m.name, m.title.empty() ? "" : ": " + m.title));
  std::string fixed;
  for (const auto& [name, d] : v.fixed_deg)
    fixed += (fixed.empty() ? "; " : ", ") + fmt::format("{} = {} deg", name, degrees_text(d));
  std::vector<std::string> counts;
  for (const auto& aa : v.aliasing.angles) counts.push_back(std::to_string(aa.values_deg.size()));
  std::string shape;
  for (std::size_t i = 0; i < counts.size(); ++i) shape += (i ? " x " : "") + counts[i];
  line(fmt::format("Program {}: {}, {}; {}{}", v.program_file,
                   count_en(v.positions, "distinct position", "distinct positions"),
                   count_en(v.measurements, "measurement", "measurements"),
                   counts.empty() ? "no program angles"
                   : v.grid       ? "a grid of " + shape + " values"
                                  : "not a grid",
                   fixed));
  for (const auto& aa : v.aliasing.angles) line("  " + values_text(aa, angle_name(v, aa)));

  line("");
  const bool lost = v.rank < v.continuum_rank;
  line(fmt::format("Rank {} of {}; over the continuum of positions {}{}", v.rank,
                   count_en(m.parameters.size(), "parameter", "parameters"), v.continuum_rank,
                   lost ? ": RANK LOST" : ""));
  line(
      fmt::format("  singular values of the regressor matrix with rows weighted by "
                  "sqrt(repeat)/noise and columns scaled to unit norm (unit-invariant), "
                  "counted above max(rows, cols)*eps*sigma_max and the entries' rounding "
                  "bound, per independent block: {:.3g}",
                  v.svd.tolerance));
  if (v.rank > 0)
    line(
        fmt::format("  condition number {:.4g} (sigma_max/sigma_min of that matrix), smallest "
                    "singular value {:.4g}{}",
                    v.svd.condition_number, v.svd.singular_values(v.rank - 1),
                    v.svd.near_singular ? "; NEAR-SINGULAR (sigma_min < 1e-8 sigma_max)" : ""));

  line("");
  std::string noise;
  for (std::size_t c = 0; c < m.channels.size(); ++c)
    noise += (noise.empty() ? "" : ", ") +
             fmt::format("{} {:g}{}", m.channels[c].name, v.noise[c],
                         v.noise_given[c] ? "" : " (the model gives none)");
  line("Parameters (std: standard deviation of the least-squares estimate for the noise " + noise +
       ")");
  std::size_t width = 4;
  for (const auto& q : m.parameters) width = std::max(width, q.name.size());
  // "near-singular" is one character wider than the column's heading.
  const std::size_t idw =
      std::any_of(v.parameters.begin(), v.parameters.end(), [](const auto& pv) { return pv.near_singular; })
          ? 13
          : 12;
  line(fmt::format("  {:<{}}  {:<8}  {:<{}}  {}", "name", width, "interest", "identifiable", idw, "std"));
  std::vector<std::string> lost_names, unident_interest;
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    const auto& pv = v.parameters[q];
    std::string note;
    if (!pv.identifiable && !pv.continuum_identifiable) note = "  (not over the continuum either)";
    if (!pv.identifiable && pv.continuum_identifiable) lost_names.push_back(m.parameters[q].name);
    if (!pv.identifiable && m.parameters[q].interest)
      unident_interest.push_back(m.parameters[q].name);
    line(fmt::format("  {:<{}}  {:<8}  {:<{}}  {}{}", m.parameters[q].name, width,
                     m.parameters[q].interest ? "yes" : "no",
                     pv.identifiable ? "yes" : pv.near_singular ? "near-singular" : "no", idw,
                     pv.std ? fmt::format("{:.4g}", *pv.std) : std::string("-"), note));
  }

  if (!v.warnings.empty()) {
    line("");
    line("Warnings");
    for (const auto& w : v.warnings) line("  " + w);
  }

  const auto messages = aliasing_messages(v);
  if (lost || !messages.empty()) {
    line("");
    line(lost ? "Why the rank is lost" : "Notes on the program");
    if (!lost_names.empty())
      line("  identifiable over the continuum, not with this program: " + and_list(lost_names));
    for (const auto& msg : messages) line("  " + msg.text);
  }

  line("");
  line(fmt::format("Verdict: {} of {} identifiable; parameters of interest {}{}.",
                   std::count_if(v.parameters.begin(), v.parameters.end(),
                                 [](const auto& pv) { return pv.identifiable; }),
                   count_en(m.parameters.size(), "parameter", "parameters"),
                   v.interest_identifiable
                       ? "identifiable"
                       : "NOT identifiable (" + and_list(unident_interest) + ")",
                   v.svd.near_singular ? ", but the program is near-singular" : ""));
  return o;
}

Json verify_json(const Verification& v) {
  const symbolic::Analysis& a = *v.analysis;
  const symbolic::Model& m = *a.model;
  Json j;
  j["positions"] = v.positions;
  j["rank"] = v.rank;
  j["interest_identifiable"] = v.interest_identifiable;
  Json params = Json::array();
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    const auto& pv = v.parameters[q];
    Json p;
    p["name"] = m.parameters[q].name;
    p["identifiable"] = pv.identifiable;
    p["std"] = pv.std ? Json(*pv.std) : Json(nullptr);
    p["interest"] = m.parameters[q].interest;
    p["continuum_identifiable"] = pv.continuum_identifiable;
    p["near_singular"] = pv.near_singular;
    p["rounding_ratio"] = pv.rounding_ratio;
    params.push_back(p);
  }
  j["parameters"] = params;
  j["condition_number"] = v.rank > 0 ? finite_or_null(v.svd.condition_number) : Json(nullptr);

  j["model"] = m.name;
  j["program"] = v.program_file;
  j["fixed"] = Json::object();
  for (const auto& [name, d] : v.fixed_deg) j["fixed"][name] = degrees_json(d);
  j["measurements"] = v.measurements;
  j["grid"] = v.grid;
  Json values = Json::object();
  for (const auto& aa : v.aliasing.angles) {
    Json vs = Json::array();
    for (double d : aa.values_deg) vs.push_back(degrees_json(d));
    values[angle_name(v, aa)] = vs;
  }
  j["distinct_values"] = values;
  Json noise = Json::object();
  for (std::size_t c = 0; c < m.channels.size(); ++c) noise[m.channels[c].name] = v.noise[c];
  j["noise"] = noise;
  j["continuum_rank"] = v.continuum_rank;
  j["continuum_rank_at_values"] = v.aliasing.continuum_rank;
  j["smallest_singular_value"] =
      v.rank > 0 ? Json(v.svd.singular_values(v.rank - 1)) : Json(nullptr);
  j["near_singular"] = v.svd.near_singular;
  Json sv = Json::array();
  for (Eigen::Index i = 0; i < v.svd.singular_values.size(); ++i)
    sv.push_back(v.svd.singular_values(i));
  j["singular_values"] = sv;
  j["tolerance"] = v.svd.tolerance;
  j["rank_method"] =
      "SVD of the regressor matrix, rows weighted by sqrt(repeat)/noise, columns scaled to unit "
      "norm (a column within its entries' rounding bounds is zero), per independent block; "
      "singular values above max(rows, cols)*eps*sigma_max and the rounding bound of the "
      "block's entries";
  j["warnings"] = v.warnings;
  Json lost = Json::array();
  for (std::size_t q = 0; q < m.parameters.size(); ++q)
    if (v.parameters[q].continuum_identifiable && !v.parameters[q].identifiable)
      lost.push_back(m.parameters[q].name);
  j["lost"] = lost;
  Json hidden = Json::array();
  for (const auto& d : v.aliasing.hidden) hidden.push_back(direction_json(m, d));
  j["hidden"] = hidden;
  Json al = Json::array();
  for (const auto& msg : aliasing_messages(v)) {
    Json e;
    e["kind"] = msg.kind;
    if (!msg.angle.empty()) e["angle"] = msg.angle;
    if (!msg.relation.empty()) e["relation"] = msg.relation;
    if (!msg.conditions.empty()) e["conditions"] = msg.conditions;
    e["rank_lost"] = msg.rank_lost;
    if (msg.hidden) {
      Json hs = Json::array(), names = Json::array();
      for (const auto& d : *msg.hidden) {
        hs.push_back(direction_json(m, d));
        for (const auto& [p, c] : d.terms)
          if (std::find(names.begin(), names.end(), m.parameters[p].name) == names.end())
            names.push_back(m.parameters[p].name);
      }
      e["parameters"] = names;
      e["hidden"] = hs;
    }
    e["message"] = msg.text;
    al.push_back(e);
  }
  j["aliasing"] = al;
  return j;
}

}  // namespace harmonid::reports
