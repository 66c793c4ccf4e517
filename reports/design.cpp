#include "reports/design.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "reports/format.h"
#include "reports/json.h"
#include "symbolic/plural.h"

namespace harmonid::reports {

using numeric::ComparisonRow;
using numeric::CriterionKind;
using numeric::DesignSetup;
using numeric::ExactDesign;

namespace {

// Grid values nearer than this to a neighbour are named in the output.
constexpr double kCloseValuesDeg = 1;

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::vector<std::string> interest_names(const DesignSetup& s) {
  std::vector<std::string> out;
  for (std::size_t q : s.interest_parameters) out.push_back(s.model().parameters[q].name);
  return out;
}

std::vector<std::string> coordinate_names(const DesignSetup& s) {
  std::vector<std::string> out;
  for (const auto& c : s.coordinates)
    out.push_back(c.parameter ? s.model().parameters[*c.parameter].name
                              : combination_text(s.model(), s.analysis->identifiability.combinations[*c.combination]));
  return out;
}

std::string criterion_description(const DesignSetup& s) {
  const auto& c = s.criterion;
  const std::string interest = list_text(interest_names(s));
  switch (c.kind) {
    case CriterionKind::D: return "maximize log det M over the identifiable coordinates";
    case CriterionKind::Ds: return "maximize log det of the information on " + interest +
                                   ", the other coordinates estimated alongside";
    case CriterionKind::A: return "minimize the sum of the scaled variances of " + interest;
    case CriterionKind::E: return "maximize the least eigenvalue of the scaled information on " + interest;
    case CriterionKind::Minimax: return "minimize the largest scaled standard deviation of " + interest;
  }
  return "";
}

Json fixed_json(const DesignSetup& s) {
  Json f = Json::object();
  for (const auto& [j, v] : s.analysis->problem.fixed) f[s.model().angles[j].name] = degrees_json(v.degrees);
  return f;
}

Json positions_json(const DesignSetup& s, const ExactDesign& e) {
  Json out = Json::array();
  for (const auto& row : numeric::design_program(s, e).rows) {
    Json p;
    for (std::size_t j = 0; j < row.angles_deg.size(); ++j) p[s.candidates.angles[j]] = degrees_json(row.angles_deg[j]);
    p["repeat"] = row.repeat;
    out.push_back(p);
  }
  return out;
}

Json parameters_json(const DesignSetup& s, const ExactDesign& e) {
  Json out = Json::array();
  for (std::size_t i = 0; i < s.interest_parameters.size(); ++i) {
    Json p;
    p["name"] = s.model().parameters[s.interest_parameters[i]].name;
    p["std"] = e.std[i] ? Json(*e.std[i]) : Json(nullptr);
    out.push_back(p);
  }
  for (std::size_t q : s.hidden_interest) {
    Json p;
    p["name"] = s.model().parameters[q].name;
    p["std"] = nullptr;
    out.push_back(p);
  }
  return out;
}

Json grid_values_json(const DesignSetup& s, const std::vector<std::vector<double>>& values) {
  Json v = Json::object();
  for (std::size_t j = 0; j < values.size(); ++j) {
    Json a = Json::array();
    for (double d : values[j]) a.push_back(degrees_json(d));
    v[s.candidates.angles[j]] = a;
  }
  return v;
}

// One exact design in brief: for the comparison and the equally spaced reference.
Json summary_json(const DesignSetup& s, const ExactDesign& e) {
  Json j;
  j["measurements"] = e.positions_deg.size();
  if (!e.grid_deg.empty()) j["values"] = grid_values_json(s, e.grid_deg);
  else j["positions"] = positions_json(s, e);
  j["parameters"] = parameters_json(s, e);
  j["value"] = e.estimable ? number_or_null(e.value) : Json(nullptr);
  j["efficiency_bound"] = e.efficiency_bound;
  j["efficiency_bound_candidates"] = e.efficiency_bound_candidates;
  j["estimable"] = e.estimable;
  return j;
}

// What efficiency_bound is against, and the bound on the sensitivity over the continuum.
Json certificate_json(const DesignSetup& s, const numeric::ApproximateDesign& a) {
  const auto& c = a.continuum;
  Json j;
  j["efficiency_bound_against"] = c.obtained ? "continuum" : "candidates";
  j["max_sensitivity_candidates"] = a.max_sensitivity;
  j["max_sensitivity_bound"] = c.obtained ? Json(c.max_sensitivity) : Json(nullptr);
  j["max_sensitivity_largest_found"] = c.obtained ? Json(c.largest_found) : Json(nullptr);
  Json at = Json::object();
  for (std::size_t k = 0; k < c.argmax_deg.size() && k < s.candidates.angles.size(); ++k)
    at[s.candidates.angles[k]] = c.argmax_deg[k];
  j["largest_found_at"] = at;
  Json deg = Json::object();
  for (std::size_t k = 0; k < c.degrees.size() && k < s.candidates.angles.size(); ++k)
    deg[s.candidates.angles[k]] = c.degrees[k];
  j["sensitivity_degrees"] = deg;
  j["evaluations"] = c.evaluations;
  j["tolerance"] = c.tolerance;
  j["tight"] = c.tight;
  j["reason"] = c.reason.empty() ? Json(nullptr) : Json(c.reason);
  return j;
}

Json approximate_json(const DesignSetup& s, const numeric::ApproximateDesign& a, std::size_t n) {
  Json j;
  j["value"] = number_or_null(numeric::approximate_value(s, a, n));
  j["efficiency_bound"] = a.efficiency_bound;
  j["efficiency_bound_candidates"] = a.efficiency_bound_candidates;
  j["continuum"] = certificate_json(s, a);
  j["max_sensitivity_at"] = Json::object();
  const auto at = s.candidates.position_deg(a.argmax);
  for (std::size_t k = 0; k < at.size(); ++k) j["max_sensitivity_at"][s.candidates.angles[k]] = degrees_json(at[k]);
  Json support = Json::array();
  for (std::size_t i = 0; i < a.support.size(); ++i) {
    Json p;
    const auto pos = s.candidates.position_deg(a.support[i]);
    for (std::size_t k = 0; k < pos.size(); ++k) p[s.candidates.angles[k]] = degrees_json(pos[k]);
    p["weight"] = a.weights[i];
    support.push_back(p);
  }
  j["support"] = support;
  j["rounds"] = a.rounds;
  j["exchanges"] = a.exchanges;
  return j;
}

void setup_json(const DesignSetup& s, Json& j) {
  j["model"] = s.model().name;
  j["fixed"] = fixed_json(s);
  j["fixed_by_invariance"] = s.fixed_by_invariance;
  j["coordinates"] = coordinate_names(s);
  Json hidden = Json::array();
  for (std::size_t q = 0; q < s.model().parameters.size(); ++q)
    if (!s.analysis->identifiability.identifiable[q]) hidden.push_back(s.model().parameters[q].name);
  j["unidentifiable"] = hidden;
  j["sense"] = numeric::maximized(s.criterion.kind) ? "maximize" : "minimize";
  if (s.criterion.kind != CriterionKind::D && s.criterion.kind != CriterionKind::Ds) {
    Json sc = Json::object();
    for (std::size_t i = 0; i < s.interest_parameters.size(); ++i)
      sc[s.model().parameters[s.interest_parameters[i]].name] = s.criterion.scale(static_cast<Eigen::Index>(i));
    j["scaling"] = sc;
  }
  j["step"] = s.step_deg;
  j["step_chosen"] = s.step_chosen;
  j["special_values"] = Json::array();
  for (const auto& [angle, deg] : s.special_values) j["special_values"].push_back(Json{{"angle", angle}, {"deg", degrees_json(deg)}});
  j["candidates"] = s.candidates.size();
  Json noise = Json::object();
  for (std::size_t c = 0; c < s.noise.size(); ++c) noise[s.model().channels[c].name] = s.noise[c];
  j["noise"] = noise;
  j["projection_residual"] = s.projection_residual;
}

std::string std_text(const std::optional<double>& x) { return x ? fmt::format("{:.4g}", *x) : "-"; }

std::string ratio_text(bool defined, double x) { return defined ? fmt::format("{:.5f}", x) : "-"; }

std::string value_text(const ExactDesign& e) { return e.estimable ? fmt::format("{:.6g}", e.value) : "singular"; }

std::string program_table(const DesignSetup& s, const ExactDesign& e) {
  const auto p = numeric::design_program(s, e);
  bool repeats = false;
  for (const auto& r : p.rows) repeats = repeats || r.repeat > 1;
  std::string o = " ";
  for (const auto& a : s.candidates.angles) o += fmt::format(" {:>9}", a);
  if (repeats) o += "  repeat";
  o += "\n";
  for (const auto& r : p.rows) {
    o += " ";
    for (double d : r.angles_deg) o += fmt::format(" {:>9}", degrees_text(d));
    if (repeats) o += fmt::format("  {:>6}", r.repeat);
    o += "\n";
  }
  return o;
}

std::string grid_values_text(const DesignSetup& s, const std::vector<std::vector<double>>& values) {
  std::string o;
  for (std::size_t j = 0; j < values.size(); ++j) {
    std::vector<std::string> v;
    for (double d : values[j]) v.push_back(degrees_text(d));
    o += (o.empty() ? "" : "; ") + s.candidates.angles[j] + ": " + list_text(v);
  }
  return o;
}

// Grid values within a degree of each other, per angle (numeric::close_values).
std::vector<std::pair<std::string, std::vector<double>>> close_grid_values(const DesignSetup& s,
                                                                           const std::vector<std::vector<double>>& values) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const symbolic::Angle& a = s.model().angles[s.analysis->problem.program[j]];
    for (auto& run : numeric::close_values(values[j], numeric::full_circle(a), kCloseValuesDeg))
      out.emplace_back(s.candidates.angles[j], std::move(run));
  }
  return out;
}

std::string counts_text(const std::vector<std::size_t>& counts) {
  std::string o;
  for (std::size_t k : counts) o += (o.empty() ? "" : "x") + std::to_string(k);
  return o;
}

std::string header_text(const DesignSetup& s) {
  const auto& m = s.model();
  std::string o = fmt::format("Design for {}{}\n", m.name, m.title.empty() ? "" : ": " + m.title);
  std::vector<std::string> fixed;
  for (const auto& [j, v] : s.analysis->problem.fixed) {
    const std::string name = m.angles[j].name;
    bool inv = false;
    for (const auto& f : s.fixed_by_invariance) inv = inv || f == name;
    fixed.push_back(fmt::format("{} = {} deg{}", name, degrees_text(v.degrees),
                                inv ? " (an invariance value of the analysis)" : ""));
  }
  if (!fixed.empty()) o += "Fixed: " + list_text(fixed) + "\n";
  o += fmt::format("Criterion {}: {}\n", numeric::criterion_name(s.criterion.kind), criterion_description(s));
  std::vector<std::string> hidden;
  for (std::size_t q = 0; q < m.parameters.size(); ++q)
    if (!s.analysis->identifiability.identifiable[q]) hidden.push_back(m.parameters[q].name);
  o += fmt::format("Identifiable coordinates ({}): {}{}\n", s.coordinates.size(), list_text(coordinate_names(s)),
                   hidden.empty() ? "" : "; not identifiable: " + list_text(hidden));
  std::vector<std::string> sizes;
  for (const auto& v : s.candidates.values_deg) sizes.push_back(std::to_string(v.size()));
  o += fmt::format("Candidates: every combination of {} values on a {} deg step ({}){}\n",
                   fmt::format("{}", fmt::join(sizes, " x ")), degrees_text(s.step_deg),
                   count_en(s.candidates.size(), "position", "positions"),
                   s.step_chosen ? "; the finest step within the default budget (--step sets another)" : "");
  if (const auto d = m.discrete_angle()) {
    std::vector<std::string> v;
    for (double x : m.angles[*d].values_deg) v.push_back(degrees_text(x));
    o += fmt::format("  {} takes its values {} deg (mountings), whatever the step; a position measures its "
                     "mounting's copy of each channel\n",
                     m.angles[*d].name, list_text(v));
  }
  if (!s.special_values.empty()) {
    std::vector<std::string> sv;
    for (const auto& [angle, deg] : s.special_values) sv.push_back(fmt::format("{} = {}", angle, degrees_text(deg)));
    o += "  with the values where every nuisance regressor vanishes: " + list_text(sv) + "\n";
  }
  if (s.criterion.kind != CriterionKind::D && s.criterion.kind != CriterionKind::Ds) {
    std::vector<std::string> sc;
    for (std::size_t i = 0; i < s.interest_parameters.size(); ++i)
      sc.push_back(fmt::format("{} {:.4g}", m.parameters[s.interest_parameters[i]].name,
                               s.criterion.scale(static_cast<Eigen::Index>(i))));
    o += "Scaling (RMS of each regressor over the candidates, noise-weighted): " + list_text(sc) + "\n";
  }
  return o;
}

std::string noise_text(const DesignSetup& s) {
  std::vector<std::string> n;
  for (std::size_t c = 0; c < s.noise.size(); ++c) {
    const auto& ch = s.model().channels[c];
    n.push_back(fmt::format("{} {}{}", ch.name, fmt::format("{:g}", s.noise[c]), ch.noise ? "" : " (none given)"));
  }
  return list_text(n);
}


std::string certificate_text(const numeric::ApproximateDesign& a, double bound, double candidates,
                             std::size_t measurements) {
  const auto& c = a.continuum;
  const std::string n = count_en(measurements, "measurement", "measurements");
  if (!c.obtained)
    return fmt::format("Certified efficiency bound: {:.6f} (against the best approximate design on the candidates "
                       "only; the bound over the continuum of positions was not obtained: {})\n",
                       bound, c.reason);
  std::string o = fmt::format("Certified efficiency bound: {:.6f} (against every design of {} over the continuum of "
                              "positions; {:.6f} against the best approximate design on the candidates)\n",
                              bound, n, candidates);
  if (!c.tight) o += fmt::format("  The bound over the continuum is not as tight as asked: {}\n", c.reason);
  return o;
}

std::string refinement_text(const numeric::DesignResult& r) {
  const auto& f = r.refinement;
  const bool grid = !r.request.grid.empty();
  if (!(f.resolution_deg > 0)) return "Positions: on the candidates (--resolution 0)\n";
  if (!f.refined) {
    std::string o = "Positions: kept on the candidates (" + f.note;
    if (f.utility_rounded > 0)
      o += fmt::format("; refined off them to {:g} deg, u {:.6g} against {:.6g}", f.resolution_deg,
                       f.utility_rounded, f.utility_candidates);
    return o + ")\n";
  }
  if (f.moved == 0)
    return fmt::format("Positions: the candidate {}; the local ascent off the candidates (to {:g} deg) did not "
                       "improve it\n",
                       grid ? "grid" : "program", f.resolution_deg);
  std::size_t values = 0;
  for (const auto& v : r.design.grid_deg) values += v.size();
  const std::string of = grid ? count_en(values, "grid value", "grid values") : std::to_string(r.measurements);
  return fmt::format("Positions: refined off the candidates and rounded to {:g} deg ({} of {} moved; u(M/N) {:.6g}, "
                     "the candidate {}'s {:.6g})\n",
                     f.resolution_deg, f.moved, of, f.utility_rounded, grid ? "grid" : "program",
                     f.utility_candidates);
}

}  // namespace

std::string design_text(const DesignSetup& s, const numeric::DesignResult& r, bool timing) {
  const auto& e = r.design;
  std::string o = header_text(s);
  if (!r.request.grid.empty())
    o += fmt::format("Design space: grid of {} values of {} ({})\n", counts_text(r.request.grid),
                     list_text(s.candidates.angles), count_en(r.measurements, "position", "positions"));
  else
    o += fmt::format("Design space: free programs of {} (repeats allowed)\n",
                     count_en(r.measurements, "position", "positions"));
  o += "\n";
  if (!e.grid_deg.empty()) {
    o += "Grid values: " + grid_values_text(s, e.grid_deg) + "\n";
    std::vector<std::string> close;
    for (const auto& [angle, run] : close_grid_values(s, e.grid_deg)) {
      std::vector<std::string> v;
      for (double d : run) v.push_back(degrees_text(d));
      close.push_back(angle + " " + list_text(v));
    }
    if (!close.empty())
      o += fmt::format("  Values within {:g} deg of each other ({}): the criterion would rather measure fewer "
                       "distinct values, each more often\n",
                       kCloseValuesDeg, fmt::join(close, "; "));
  }
  o += fmt::format("Program ({})\n", count_en(r.measurements, "measurement", "measurements"));
  o += program_table(s, e);
  o += "\n";
  o += fmt::format("Standard deviations of the parameters of interest (noise: {})\n", noise_text(s));
  std::size_t width = 4;
  for (const auto& n : interest_names(s)) width = std::max(width, n.size());
  for (std::size_t i = 0; i < s.interest_parameters.size(); ++i)
    o += fmt::format("  {:<{}}  {}\n", s.model().parameters[s.interest_parameters[i]].name, width, std_text(e.std[i]));
  for (std::size_t q : s.hidden_interest)
    o += fmt::format("  {:<{}}  not identifiable\n", s.model().parameters[q].name, width);
  o += "\n";
  o += fmt::format("Criterion value ({}): {}\n", numeric::criterion_name(s.criterion.kind), value_text(e));
  o += certificate_text(r.approximate, e.efficiency_bound, e.efficiency_bound_candidates, r.measurements);
  o += refinement_text(r);
  o += fmt::format("Approximate optimum: value {:.6g} for {}, {}, certified efficiency {:.8f} {}\n",
                   r.approximate_value, count_en(r.measurements, "measurement", "measurements"),
                   count_en(r.approximate.support.size(), "support point", "support points"),
                   r.approximate.efficiency_bound,
                   r.approximate.continuum.obtained
                       ? fmt::format("over the continuum ({:.8f} on the candidates)",
                                     r.approximate.efficiency_bound_candidates)
                       : "on the candidates");
  if (r.equally_spaced) {
    const auto& q = *r.equally_spaced;
    o += fmt::format("Equally spaced grid ({}): value {}, efficiency bound {:.6f}", grid_values_text(s, q.grid_deg),
                     value_text(q), q.efficiency_bound);
    if (r.equally_spaced_vs_best)
      o += fmt::format(", efficiency against the best grid found {:.6f}", *r.equally_spaced_vs_best);
    o += "\n";
  }
  o += fmt::format("Seed {}, {}", r.request.exchange.seed,
                   count_en(static_cast<unsigned>(r.request.exchange.starts), "random start", "random starts"));
  if (timing)
    o += fmt::format("; {:.3g} s (approximate {:.3g} s, of which the bound over the continuum {:.3g} s; exchange "
                     "and refinement {:.3g} s)",
                     r.seconds_approximate + r.seconds_exact, r.seconds_approximate, r.approximate.continuum.seconds,
                     r.seconds_exact);
  o += "\n";
  return o;
}

Json design_json(const DesignSetup& s, const numeric::DesignResult& r) {
  Json j;
  j["criterion"] = numeric::criterion_name(s.criterion.kind);
  j["positions"] = positions_json(s, r.design);
  j["parameters"] = parameters_json(s, r.design);
  j["value"] = r.design.estimable ? number_or_null(r.design.value) : Json(nullptr);
  j["efficiency_bound"] = r.design.efficiency_bound;
  j["efficiency_bound_candidates"] = r.design.efficiency_bound_candidates;
  j["efficiency_bound_against"] = r.approximate.continuum.obtained ? "continuum" : "candidates";
  {
    const auto& f = r.refinement;
    Json rf;
    rf["resolution_deg"] = f.resolution_deg;
    rf["refined"] = f.refined;
    rf["moved"] = f.moved;
    rf["sweeps"] = f.sweeps;
    rf["utility_candidates"] = f.utility_candidates;
    rf["utility_continuous"] = f.utility_continuous;
    rf["utility_rounded"] = f.utility_rounded;
    rf["note"] = f.note.empty() ? Json(nullptr) : Json(f.note);
    if (r.candidate_design) {
      rf["candidate_value"] = number_or_null(r.candidate_design->value);
      rf["candidate_efficiency_bound"] = r.candidate_design->efficiency_bound;
    }
    j["refinement"] = rf;
  }
  j["seed"] = r.request.exchange.seed;
  j["starts"] = r.request.exchange.starts;
  j["measurements"] = r.measurements;
  j["estimable"] = r.design.estimable;
  Json space;
  if (!r.request.grid.empty()) {
    space["kind"] = "grid";
    Json counts = Json::object();
    for (std::size_t k = 0; k < r.request.grid.size(); ++k) counts[s.candidates.angles[k]] = r.request.grid[k];
    space["counts"] = counts;
    space["values"] = grid_values_json(s, r.design.grid_deg);
    Json close = Json::array();
    for (const auto& [angle, run] : close_grid_values(s, r.design.grid_deg)) close.push_back({{"angle", angle}, {"values", run}});
    space["close_values"] = close;
  } else {
    space["kind"] = "free";
    space["positions"] = r.request.positions;
  }
  j["design_space"] = space;
  j["approximate_value"] = number_or_null(r.approximate_value);
  j["approximate"] = approximate_json(s, r.approximate, r.measurements);
  if (r.equally_spaced) {
    Json e = summary_json(s, *r.equally_spaced);
    e["efficiency_vs_best_grid"] = r.equally_spaced_vs_best ? Json(*r.equally_spaced_vs_best) : Json(nullptr);
    j["equally_spaced"] = e;
  }
  setup_json(s, j);
  return j;
}

std::string comparison_text(const DesignSetup& s, const numeric::Comparison& c, bool timing) {
  std::string o = header_text(s);
  const auto names = interest_names(s);
  o += fmt::format("\nComparative study: standard deviations (noise: {}) against the number of positions\n",
                   noise_text(s));
  const auto table = [&](const std::string& title, const ExactDesign ComparisonRow::*which) {
    o += "\n" + title + "\n";
    std::string head = fmt::format("  {:>4}  {:>7}", "N", "grid");
    for (const auto& n : names) head += fmt::format("  {:>10}", n);
    head += fmt::format("  {:>12}  {:>8}", "value", "bound");
    o += head + "\n";
    for (const auto& row : c.rows) {
      const ExactDesign& e = row.*which;
      std::string line = fmt::format("  {:>4}  {:>7}", e.positions_deg.size(),
                                     which == &ComparisonRow::free ? "-" : counts_text(row.counts));
      for (const auto& x : e.std) line += fmt::format("  {:>10}", std_text(x));
      line += fmt::format("  {:>12}  {:>8}", value_text(e), ratio_text(e.estimable, e.efficiency_bound));
      o += line + "\n";
    }
  };
  table("Optimal grids", &ComparisonRow::grid);
  table("Best free programs", &ComparisonRow::free);
  table("Equally spaced grids", &ComparisonRow::equal);
  table("Equally spaced grids from half a step", &ComparisonRow::equal_half);
  o += fmt::format("\nEfficiencies (u(M) per measurement; the bound is against the best approximate design {})\n",
                   c.approximate.continuum.obtained ? "over the continuum of positions" : "on the candidates");
  o += fmt::format("  {:>4}  {:>14}  {:>14}  {:>14}  {:>14}\n", "N", "grid / free", "equal / free", "equal / grid",
                   "half / grid");
  for (const auto& row : c.rows)
    o += fmt::format("  {:>4}  {:>14}  {:>14}  {:>14}  {:>14}\n", row.positions, ratio_text(true, row.grid_vs_free),
                     ratio_text(row.equal.estimable, row.equal_vs_free),
                     ratio_text(row.equal.estimable, row.equal_vs_grid),
                     ratio_text(row.equal_half.estimable, row.equal_half_vs_grid));
  o += "\nGrid values of the optimal grids\n";
  for (const auto& row : c.rows)
    o += fmt::format("  {:>4}  {}\n", row.positions, grid_values_text(s, row.grid.grid_deg));
  if (c.resolution_deg > 0) {
    std::size_t grids = 0, frees = 0;
    for (const auto& row : c.rows) grids += row.grid_refinement.refined, frees += row.free_refinement.refined;
    o += fmt::format("Positions refined off the candidates and rounded to {:g} deg: {} of {} optimal grids, {} of {} "
                     "free programs (the others as found on the candidates)\n",
                     c.resolution_deg, grids, c.rows.size(), frees, c.rows.size());
  } else {
    o += "Positions on the candidates (--resolution 0)\n";
  }
  o += fmt::format("\nApproximate optimum: certified efficiency {:.8f} {}, {}\n", c.approximate.efficiency_bound,
                   c.approximate.continuum.obtained
                       ? fmt::format("over the continuum ({:.8f} on the candidates)",
                                     c.approximate.efficiency_bound_candidates)
                       : "on the candidates (" + c.approximate.continuum.reason + ")",
                   count_en(c.approximate.support.size(), "support point", "support points"));
  o += fmt::format("Seed {}, {}", c.exchange.seed,
                   count_en(static_cast<unsigned>(c.exchange.starts), "random start", "random starts"));
  if (timing) o += fmt::format("; {:.3g} s", c.seconds);
  o += "\n";
  return o;
}

Json comparison_json(const DesignSetup& s, const numeric::Comparison& c) {
  Json j;
  j["criterion"] = numeric::criterion_name(s.criterion.kind);
  j["parameters"] = interest_names(s);
  j["seed"] = c.exchange.seed;
  j["starts"] = c.exchange.starts;
  Json rows = Json::array();
  for (const auto& row : c.rows) {
    Json r;
    r["positions"] = row.positions;
    Json counts = Json::object();
    for (std::size_t k = 0; k < row.counts.size(); ++k) counts[s.candidates.angles[k]] = row.counts[k];
    r["counts"] = counts;
    r["grid"] = summary_json(s, row.grid);
    r["free"] = summary_json(s, row.free);
    r["equally_spaced"] = summary_json(s, row.equal);
    r["grid_vs_free"] = row.grid_vs_free;
    r["equal_vs_free"] = row.equal_vs_free;
    r["equal_vs_grid"] = row.equal_vs_grid;
    r["equally_spaced_half"] = summary_json(s, row.equal_half);
    r["equal_half_vs_free"] = row.equal_half_vs_free;
    r["equal_half_vs_grid"] = row.equal_half_vs_grid;
    r["grid_refined"] = row.grid_refinement.refined;
    r["free_refined"] = row.free_refinement.refined;
    rows.push_back(r);
  }
  j["rows"] = rows;
  j["resolution_deg"] = c.resolution_deg;
  j["approximate"] = approximate_json(s, c.approximate, 1);
  setup_json(s, j);
  return j;
}

}  // namespace harmonid::reports
