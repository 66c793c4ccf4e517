#include "reports/json.h"

#include <algorithm>
#include <cmath>

#include "reports/checks.h"
#include "reports/format.h"
#include "reports/notes.h"
#include "symbolic/printing.h"

namespace harmonid::reports {

using symbolic::harmonic_name;
using symbolic::harmonic_term;
using symbolic::to_model_syntax;

namespace {

Json combination_json(const symbolic::Model& m, const symbolic::Combination& c) {
  Json j = Json::object();
  for (const auto& [q, coef] : c.terms) j[m.parameters[q].name] = to_model_syntax(coef);
  return j;
}

}  // namespace

// The notes as English sentences (the interface's strings) and as data: each note's kind
// and its figures, the factors in the model's syntax.
Json notes_json(const std::vector<symbolic::Note>& notes, const symbolic::Model& m) {
  Json out = Json::array();
  for (const auto& n : notes) out.push_back(note_text(Lang::En, n, m));
  return out;
}

Json note_details_json(const std::vector<symbolic::Note>& notes, const symbolic::Model& m) {
  Json out = Json::array();
  for (const auto& n : notes) {
    Json e = {{"kind", symbolic::note_kind_name(n.kind)}};
    Json fs = Json::array();
    for (const auto& f : n.factors) fs.push_back(to_model_syntax(f));
    e["factors"] = fs;
    if (n.kind == symbolic::Note::Kind::RankAtValues) {
      e["rank"] = n.rank;
      e["parameter"] = m.parameters.at(n.parameter).name;
    }
    if (n.kind == symbolic::Note::Kind::OpaqueQuantity) e["quantity"] = n.quantity;
    out.push_back(e);
  }
  return out;
}

Json integral_json(double x) {
  if (x == std::floor(x) && std::fabs(x) < 1e15) return static_cast<long long>(x);
  return x;
}

Json degrees_json(double d) { return integral_json(clean_degrees(d)); }

Json analysis_json(const symbolic::Analysis& a, const numeric::NumericChecks* checks) {
  const symbolic::Model& m = *a.model;
  const auto& p = a.problem;
  const std::vector<std::string> names = program_angle_names(a);
  Json j;
  j["model"] = m.name;
  Json fixed = Json::object();
  for (const auto& [angle, v] : p.fixed) fixed[m.angles[angle].name] = degrees_json(v.degrees);
  j["fixed"] = fixed;
  j["program_angles"] = names;
  if (const auto d = m.discrete_angle()) {  // only for a model with mountings
    Json da = Json::object();
    Json v = Json::array();
    for (double x : m.angles[*d].values_deg) v.push_back(degrees_json(x));
    Json copies = Json::array();
    for (const auto& ch : m.channels) copies.push_back(ch.name);
    da["values"] = v;
    da["channels"] = copies;
    da["channels_per_position"] = m.channels_per_position();
    Json o = Json::object();
    o[m.angles[*d].name] = da;
    j["discrete_angles"] = o;
  }

  Json params = Json::array();
  for (std::size_t q = 0; q < m.parameters.size(); ++q) {
    const auto& pa = a.parameters[q];
    Json e;
    e["name"] = m.parameters[q].name;
    e["group"] = m.parameters[q].group;
    e["interest"] = m.parameters[q].interest;
    Json mod = Json::array();
    for (std::size_t angle : pa.modulated_by) mod.push_back(m.angles[angle].name);
    e["modulated_by"] = mod;
    Json hs = Json::array();
    for (const auto& t : pa.harmonics) {
      Json h;
      h["term"] = harmonic_term(t.key, names);
      h["coefficient"] = to_model_syntax(t.coefficient);
      h["channel"] = m.channels[t.channel].name;
      hs.push_back(h);
    }
    e["harmonics"] = hs;
    e["identifiable"] = pa.identifiable;
    e["block"] = pa.block ? Json(*pa.block) : Json(nullptr);
    params.push_back(e);
  }
  j["parameters"] = params;

  Json blocks = Json::array();
  for (const auto& b : a.blocks) {
    Json e;
    e["angle"] = b.angle ? Json(m.angles[*b.angle].name) : Json(nullptr);
    Json hs = Json::array();
    for (int h : b.harmonics) hs.push_back(harmonic_name(h, b.angle ? m.angles[*b.angle].name : ""));
    e["harmonics"] = hs;
    Json ps = Json::array();
    for (std::size_t q : b.parameters) ps.push_back(m.parameters[q].name);
    e["parameters"] = ps;
    blocks.push_back(e);
  }
  j["blocks"] = blocks;

  const auto& id = a.identifiability;
  j["rank"] = id.rank;
  Json ns = Json::array();
  for (const auto& v : id.null_space) ns.push_back(combination_json(m, v));
  j["null_space"] = ns;
  Json combos = Json::array();
  for (const auto& c : id.combinations) combos.push_back(combination_json(m, c));
  j["identifiable_combinations"] = combos;
  Json deg = Json::array();
  Json conds = Json::array();
  for (const auto& c : id.degenerate_when) {
    deg.push_back(to_model_syntax(c.factor));
    Json cond = {{"factor", to_model_syntax(c.factor)}, {"rank_when_zero", c.rank_when_zero}};
    if (!c.at_degrees.empty()) {
      cond["angle"] = to_model_syntax(c.angle);
      Json at = Json::array();
      for (double d : c.at_degrees) at.push_back(degrees_json(d));
      cond["at_degrees"] = at;
    }
    conds.push_back(cond);
  }
  j["degenerate_when"] = deg;
  j["interest_identifiable"] = a.interest_identifiable;

  Json inv = Json::array();
  for (const auto& v : a.invariance) {
    Json e;
    e["angle"] = m.angles[v.angle].name;
    Json vals = Json::array();
    bool approx = false;
    for (const auto& x : v.values) {
      vals.push_back(degrees_json(x.degrees));
      approx = approx || x.approximated;
    }
    // Values that depend on the constants: their degrees at the constants' values, and
    // the condition on the angle beside them.
    Json ics = Json::array();
    std::vector<double> all;
    for (const auto& x : v.values) all.push_back(x.degrees);
    for (const auto& ic : v.conditions) {
      Json d = Json::array();
      for (double x : ic.degrees) {
        d.push_back(degrees_json(x));
        all.push_back(x);
      }
      Json c = {{"condition", to_model_syntax(ic.factor)}, {"degrees", d}, {"at_values", ic.at_values}};
      if (!ic.closed_form.empty()) c["closed_form"] = ic.closed_form;
      ics.push_back(c);
    }
    if (!v.conditions.empty()) {
      // A condition's zero may also be a value for every constant (180 deg): listed once.
      std::sort(all.begin(), all.end());
      all.erase(std::unique(all.begin(), all.end(), [](double x, double y) { return std::fabs(x - y) < 1e-9; }),
                all.end());
      vals = Json::array();
      for (double x : all) vals.push_back(degrees_json(x));
      e["condition"] = to_model_syntax(v.conditions.front().factor);
      e["conditions"] = ics;
    }
    e["values"] = vals;
    e["generic"] = v.generic;
    e["none_proved"] = v.none_proved;
    if (!v.notes.empty()) {
      e["notes"] = notes_json(v.notes, m);
      e["note_details"] = note_details_json(v.notes, m);
    }
    // Both halves of the invariance at each value: the regressors that vanish there, and
    // the derivatives of the known terms and the regressors in the angle.
    Json effects = Json::array();
    for (std::size_t i = 0; i < v.effects.size() && i < v.values.size(); ++i) {
      const auto& f = v.effects[i];
      Json vanishing = Json::array();
      for (std::size_t q : f.vanishing) vanishing.push_back(m.parameters[q].name);
      Json chs = Json::array();
      for (std::size_t ch = 0; ch < f.channels.size(); ++ch) {
        const auto& c = f.channels[ch];
        Json slopes = Json::object();
        for (const auto& [q, h] : c.slopes_at) slopes[m.parameters[q].name] = to_model_syntax(h);
        chs.push_back({{"channel", m.channels[ch].name},
                       {"known_slope", to_model_syntax(c.known_slope)},
                       {"known_slope_at", to_model_syntax(c.known_slope_at)},
                       {"known_curvature_at", to_model_syntax(c.known_curvature_at)},
                       {"regressor_slopes_at", slopes}});
      }
      effects.push_back({{"degrees", degrees_json(v.values[i].degrees)},
                         {"vanishing", vanishing},
                         {"first_order_free", f.first_order_free()},
                         {"channels", chs}});
    }
    if (!effects.empty()) e["effects"] = effects;
    inv.push_back(e);
  }
  j["invariance"] = inv;

  Json mins = Json::object();
  Json grid = Json::object();
  for (const auto& mv : a.grid.per_angle) {
    const std::string angle = m.angles[mv.angle].name;
    mins[angle] = mv.minimum;
    Json e;
    e["minimum"] = mv.minimum;
    e["lower_bound"] = mv.lower_bound;
    e["certified"] = mv.certified;
    Json w = Json::array();
    for (double d : mv.witness_degrees) w.push_back(degrees_json(d));
    e["witness_degrees"] = w;
    Json reason;
    reason["channel"] = m.channels.empty() ? "" : m.channels[mv.witness_channel].name;
    Json other = Json::array();
    std::size_t k = 0;
    for (std::size_t jj = 0; jj < p.program.size(); ++jj) {
      if (p.program[jj] == mv.angle) continue;
      if (k < mv.witness_other.size()) other.push_back(harmonic_name(mv.witness_other[k++], names[jj]));
    }
    reason["through"] = other;
    Json wp = Json::array();
    for (std::size_t q : mv.witness_parameters) wp.push_back(m.parameters[q].name);
    reason["parameters"] = wp;
    Json wh = Json::array();
    for (int h : mv.witness_harmonics) wh.push_back(harmonic_name(h, angle));
    reason["functions"] = wh;
    if (mv.discrete) {  // the bound is by exhaustion over the choices of values
      Json v = Json::array();
      for (double d : m.angles[mv.angle].values_deg) v.push_back(degrees_json(d));
      e["values"] = v;
      reason = Json::object();
      reason["fewer_values_rank_at_most"] = mv.short_rank;
    }
    e["reason"] = reason;
    e["exact_bound"] = mv.exact_bound;
    grid[angle] = e;
  }
  // One grid of the Pareto set that identifies: the fewest positions, ties in program
  // order (the per-angle minima where no grid was found).
  if (!a.grid.minimal.empty())
    for (std::size_t jj = 0; jj < names.size(); ++jj) mins[names[jj]] = a.grid.minimal.front().sizes[jj];
  j["min_distinct_values"] = mins;
  auto sizes_json = [&names](const std::vector<int>& sizes) {
    Json o = Json::object();
    for (std::size_t jj = 0; jj < names.size() && jj < sizes.size(); ++jj) o[names[jj]] = sizes[jj];
    return o;
  };
  auto shortfall_json = [&](const symbolic::GridShortfall& sf) {
    static const char* const kinds[] = {"none", "counting", "per_angle", "exact", "values"};
    Json o;
    o["sizes"] = sizes_json(sf.sizes);
    o["proved"] = sf.proved();
    o["proof"] = kinds[static_cast<int>(sf.proof)];
    o["reason"] = shortfall_text(a, sf);
    return o;
  };
  Json minimal = Json::array();
  for (const auto& mg : a.grid.minimal) {
    Json e;
    e["sizes"] = sizes_json(mg.sizes);
    Json w = Json::object();
    for (std::size_t jj = 0; jj < names.size() && jj < mg.witness.size(); ++jj) {
      Json d = Json::array();
      for (double x : mg.witness[jj]) d.push_back(degrees_json(x));
      w[names[jj]] = d;
    }
    e["witness"] = w;
    e["proved_minimal"] = mg.proved_minimal;
    e["positions"] = mg.positions;
    std::string why;
    for (const auto& sf : mg.smaller)
      why += (why.empty() ? "" : "; ") + grid_size_text(sf.sizes) +
             (sf.proved() ? " is not enough: " : " falls short: ") + shortfall_text(a, sf);
    e["reason"] = mg.smaller.empty() ? std::string("one value of every angle: no smaller grid")
                  : mg.proved_minimal ? "minimal (proved): " + why
                                      : "minimality not proved: " + why;
    e["equally_spaced"] = mg.equally_spaced;
    e["condition_number"] = mg.condition > 0 ? Json(mg.condition) : Json();
    Json smaller = Json::array();
    for (const auto& sf : mg.smaller) smaller.push_back(shortfall_json(sf));
    e["smaller"] = smaller;
    minimal.push_back(e);
  }
  j["minimal_grids"] = minimal;

  // Beyond the fixed interface.
  j["conditions"] = conds;
  Json joint = Json::array();
  for (const auto& c : id.joint_conditions) {
    Json fs = Json::array();
    for (const auto& f : c.factors) fs.push_back(to_model_syntax(f));
    joint.push_back({{"factors", fs}, {"rank_when_zero", c.rank_when_zero}});
  }
  j["joint_conditions"] = joint;
  j["exact"] = id.exact;
  if (!id.notes.empty()) {
    j["condition_notes"] = notes_json(id.notes, m);
    j["condition_note_details"] = note_details_json(id.notes, m);
  }
  Json g;
  g["per_angle"] = grid;
  g["joint"] = a.grid.joint;
  Json jw = Json::object();
  for (std::size_t jj = 0; jj < a.grid.joint_witness.size(); ++jj) {
    Json w = Json::array();
    for (double d : a.grid.joint_witness[jj]) w.push_back(degrees_json(d));
    jw[names[jj]] = w;
  }
  g["joint_witness"] = jw;
  if (!a.grid.joint && !a.grid.joint_shortfall.sizes.empty())
    g["joint_shortfall"] = shortfall_json(a.grid.joint_shortfall);
  g["caps"] = sizes_json(a.grid.caps);
  g["search_complete"] = a.grid.search_complete;
  g["sizes_tested"] = a.grid.sizes_tested;
  if (!a.grid.search_note.empty()) g["search_note"] = a.grid.search_note;
  j["grid_conditions"] = g;
  j["gramian_rank"] = a.gramian.rank;
  if (checks) {
    Json cs = Json::array();
    for (const auto& c : checks->checks) cs.push_back(Json(check_json(c)));
    Json e;
    e["seed"] = checks->seed;
    Json fa = Json::object();
    for (const auto& [n, v] : checks->fixed_angles) fa[n] = v;
    e["fixed_angles"] = fa;
    e["all_passed"] = checks->all_passed();
    e["undecided"] = checks->undecided();
    e["checks"] = cs;
    j["numeric_checks"] = e;
    if (checks->linearization) {
      const auto& l = *checks->linearization;
      Json lin;
      lin["points"] = l.points;
      lin["derivative_error"] = l.derivative_error;
      Json dropped = Json::array();
      for (const auto& d : l.dropped) {
        Json x = {{"channel", d.channel}, {"max_dropped", d.max_dropped}, {"max_linear", d.max_linear}};
        x["noise"] = d.noise ? Json(*d.noise) : Json();
        dropped.push_back(x);
      }
      lin["dropped"] = dropped;
      lin["untypical"] = l.untypical;
      j["linearization"] = lin;
    }
  }
  return j;
}

}  // namespace harmonid::reports
