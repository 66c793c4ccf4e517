// The studies of designs (numeric/design.h): optimal grids against free programs and
// equally spaced grids over a range of sizes, the grids compared, the modest default step,
// and the report's program study.
#include "numeric/design.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "numeric/rank.h"
#include "symbolic/errors.h"
#include "symbolic/plural.h"

namespace harmonid::numeric {

Comparison compare_designs(const DesignSetup& s, const std::vector<std::vector<std::size_t>>& grids,
                           const ExchangeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Comparison out;
  out.exchange = o;
  out.approximate = approximate_optimum(s, o.seed);
  for (const auto& counts : grids) {
    ComparisonRow row;
    row.counts = counts;
    row.grid = grid_design(s, counts, out.approximate, o);
    row.positions = row.grid.positions_deg.size();
    // The grid is a program of that size: the free search starts from it too.
    row.free = free_design(s, row.positions, out.approximate, o, {row.grid.positions_deg});
    row.equal = equally_spaced_grid(s, counts, out.approximate);
    row.grid_vs_free = row.grid.utility / row.free.utility;
    row.equal_vs_free = row.equal.utility / row.free.utility;
    row.equal_vs_grid = row.equal.utility / row.grid.utility;
    row.equal_half = equally_spaced_grid(s, counts, out.approximate, true);
    row.equal_half_vs_free = row.equal_half.utility / row.free.utility;
    row.equal_half_vs_grid = row.equal_half.utility / row.grid.utility;
    out.rows.push_back(std::move(row));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<std::vector<std::size_t>> comparison_grids(const symbolic::Analysis& a,
                                                       const std::vector<std::size_t>& counts,
                                                       std::size_t min_positions) {
  const auto& per = a.grid.per_angle;
  const symbolic::Model& m = *a.model;
  if (per.empty()) throw InputError(Place{m.file, "angles", 0, 0}, "the model has no program angle");
  std::vector<std::size_t> base(per.size());
  // The compared sizes grow in the last program angle; a discrete angle's count is bounded
  // by its values, so the last continuous one where there is one.
  std::size_t last = per.size() - 1;
  for (std::size_t j = per.size(); j-- > 0;)
    if (!m.angles[a.problem.program[j]].discrete()) {
      last = j;
      break;
    }
  // The minimal grid that identifies with fewest positions (min_distinct_values); the
  // per-angle minima where the search found none.
  const auto& minimal = a.grid.minimal;
  for (std::size_t j = 0; j < per.size(); ++j) {
    base[j] = static_cast<std::size_t>(std::max(1, minimal.empty() ? per[j].minimum : minimal.front().sizes[j]));
    if (j < counts.size() && counts[j] > 0 && j != last) base[j] = counts[j];
  }
  const std::size_t first = base[last];
  const std::size_t top = last < counts.size() && counts[last] > 0 ? counts[last] : first + 3;
  const std::string& name = m.angles[a.problem.program[last]].name;
  if (top < first)
    throw InputError(Place{"", fmt::format("--grid {}={}", name, top), 0, 0},
                     fmt::format("a grid needs at least {} of {}", count_en(first, "value", "values"), name));
  std::size_t others = 1;
  for (std::size_t j = 0; j < base.size(); ++j)
    if (j != last) others *= base[j];
  std::size_t from = first, to = top;
  while (others * from < min_positions) ++from, ++to;  // too few positions for the coordinates
  std::vector<std::vector<std::size_t>> grids;
  for (std::size_t k = from; k <= to; ++k) {
    grids.push_back(base);
    grids.back()[last] = k;
  }
  return grids;
}

double modest_step(const symbolic::Analysis& a, double finest, std::size_t entries) {
  const symbolic::Model& m = *a.model;
  const std::size_t per = m.channels.size() * static_cast<std::size_t>(std::max<std::size_t>(1, a.identifiability.rank));
  double step = 45;
  for (double s : {1.0, 2.0, 3.0, 5.0, 10.0, 15.0, 30.0, 45.0}) {
    if (s < finest) continue;
    double n = 1;
    for (std::size_t j : a.problem.program) n *= static_cast<double>(candidate_values(m.angles[j], s).size());
    if (n * static_cast<double>(per) <= static_cast<double>(entries)) {
      step = s;
      break;
    }
  }
  return step;
}

DesignSetup design_setup(const FixedAngleAnalysis& f, const std::map<std::string, double>& constants,
                         CriterionKind criterion, double step_deg) {
  const symbolic::Analysis& a = f.analysis;
  // Three-axis stands have a cube of candidates, multi-channel models many rows per
  // candidate: the default step keeps the solver's work within a budget.
  const bool chosen = std::isnan(step_deg);
  const std::size_t rank = std::max<std::size_t>(1, a.identifiability.rank);
  DesignSetup s =
      design_setup(a, constants, criterion, chosen ? modest_step(a, 1, kDefaultDesignWork / rank) : step_deg);
  s.step_chosen = chosen;
  s.fixed_by_invariance = f.by_invariance;
  return s;
}

std::vector<std::size_t> grid_counts(const symbolic::Model& m, const std::map<std::string, double>& counts,
                                     bool partial, const std::string& option) {
  const auto program = m.program_angles();
  std::string names;
  for (std::size_t j : program) names += (names.empty() ? "" : ", ") + m.angles[j].name;
  std::vector<std::size_t> out(program.size(), 0);
  for (const auto& [name, value] : counts) {
    const Place at{"", fmt::format("{} {}={}", option, name, value), 0, 0};
    const auto j = m.find_angle(name);
    if (!j)
      throw InputError(at, fmt::format("'{}' is not an angle of {} (program angles: {})", name, m.name, names));
    if (m.angles[*j].fixed)
      throw InputError(at, fmt::format("'{}' is a fixed angle: it keeps one value (give it with --fix)", name));
    if (!(value >= 1) || value != std::floor(value) || value > 1e6)
      throw InputError(at, "a count must be a positive integer");
    for (std::size_t k = 0; k < program.size(); ++k)
      if (program[k] == *j) out[k] = static_cast<std::size_t>(value);
  }
  if (!partial)
    for (std::size_t k = 0; k < program.size(); ++k)
      if (out[k] == 0)
        throw InputError(Place{"", option, 0, 0},
                         fmt::format("no count for the program angle '{}'", m.angles[program[k]].name));
  return out;
}

ProgramStudy program_study(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                           const StudyRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  ProgramStudy out;
  const double step = r.step_deg > 0 ? r.step_deg : modest_step(a, 2, 300000);
  out.step_chosen = !(r.step_deg > 0);
  out.compare_setup = design_setup(a, constants, r.compare, step);
  const auto grids = comparison_grids(a, r.counts, fewest_positions(out.compare_setup));
  out.comparison = compare_designs(out.compare_setup, grids, r.exchange);
  for (CriterionKind kind : r.criteria) {
    const auto t1 = std::chrono::steady_clock::now();
    CriterionPrograms p;
    p.counts = grids.back();
    if (kind == r.compare) {
      p.setup = out.compare_setup;
      p.approximate = out.comparison.approximate;
      p.grid = out.comparison.rows.back().grid;
      p.free = out.comparison.rows.back().free;
    } else {
      p.setup = design_setup(a, constants, kind, step);
      p.approximate = approximate_optimum(p.setup, r.exchange.seed);
      p.grid = grid_design(p.setup, p.counts, p.approximate, r.exchange);
      p.free = free_design(p.setup, p.grid.positions_deg.size(), p.approximate, r.exchange,
                           {p.grid.positions_deg});
    }
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    out.criteria.push_back(std::move(p));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace harmonid::numeric
