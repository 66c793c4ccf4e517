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

#include "numeric/continuum.h"
#include "numeric/parallel.h"
#include "numeric/rank.h"
#include "symbolic/errors.h"
#include "symbolic/plural.h"

namespace harmonid::numeric {

namespace {

// A grid and the free program of its size refined off the candidates (nothing where
// `resolution` is 0). The free program is also refined from the refined grid, which can
// leave it behind: a free program is never worse than the grid of its size.
void refine_pair(const DesignSetup& s, const ApproximateDesign& approximate, double resolution, ExactDesign& grid,
                 ExactDesign& free, Refinement& grid_info, Refinement& free_info) {
  if (!(resolution > 0)) return;
  grid = refine_design(s, grid, approximate, resolution, &grid_info);
  free = refine_design(s, free, approximate, resolution, &free_info);
  if (!(grid.utility > free.utility)) return;
  ExactDesign from = grid;
  from.grid_deg.clear();
  Refinement f;
  ExactDesign e = refine_design(s, from, approximate, resolution, &f);
  if (!(e.utility > free.utility)) return;
  free = std::move(e);
  f.utility_candidates = free_info.utility_candidates;
  f.refined = true;
  free_info = f;
}

// One row of the comparison: the optimal grid, the free program from it, the equally
// spaced grids. Numeric work only, on its own generators: the rows run side by side.
ComparisonRow comparison_row(const DesignSetup& s, const std::vector<std::size_t>& counts,
                             const ApproximateDesign& approximate, const ExchangeOptions& o, double resolution) {
  ComparisonRow row;
  row.counts = counts;
  row.grid = grid_design(s, counts, approximate, o);
  row.positions = row.grid.positions_deg.size();
  // The grid is a program of that size: the free search starts from it too.
  row.free = free_design(s, row.positions, approximate, o, {row.grid.positions_deg});
  refine_pair(s, approximate, resolution, row.grid, row.free, row.grid_refinement, row.free_refinement);
  row.equal = equally_spaced_grid(s, counts, approximate);
  row.grid_vs_free = row.grid.utility / row.free.utility;
  row.equal_vs_free = row.equal.utility / row.free.utility;
  row.equal_vs_grid = row.equal.utility / row.grid.utility;
  row.equal_half = equally_spaced_grid(s, counts, approximate, true);
  row.equal_half_vs_free = row.equal_half.utility / row.free.utility;
  row.equal_half_vs_grid = row.equal_half.utility / row.grid.utility;
  return row;
}

}  // namespace

Comparison compare_designs(const DesignSetup& s, const std::vector<std::vector<std::size_t>>& grids,
                           const ExchangeOptions& o, double resolution_deg) {
  const auto t0 = std::chrono::steady_clock::now();
  Comparison out;
  out.exchange = o;
  out.resolution_deg = resolution_deg;
  out.approximate = approximate_optimum(s, o.seed);
  out.rows.resize(grids.size());
  parallel_for(grids.size(),
               [&](std::size_t k) { out.rows[k] = comparison_row(s, grids[k], out.approximate, o, resolution_deg); });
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
  const std::size_t per = m.channels_per_position() * static_cast<std::size_t>(std::max<std::size_t>(1, a.identifiability.rank));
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
  // The setups first, on this thread (they evaluate the model with GiNaC); then every
  // search side by side: the approximate optima, then the comparison's rows and each other
  // criterion's grid and free program.
  std::vector<CriterionPrograms> programs(r.criteria.size());
  std::vector<std::size_t> others;  // criteria other than the compared one
  for (std::size_t i = 0; i < r.criteria.size(); ++i) {
    programs[i].counts = grids.back();
    if (r.criteria[i] == r.compare) continue;
    programs[i].setup = design_setup(a, constants, r.criteria[i], step);
    others.push_back(i);
  }
  Comparison& cmp = out.comparison;
  cmp.exchange = r.exchange;
  cmp.resolution_deg = r.resolution_deg;
  std::vector<double> seconds(r.criteria.size(), 0.0);
  parallel_for(1 + others.size(), [&](std::size_t k) {
    const auto t1 = std::chrono::steady_clock::now();
    if (k == 0) {
      cmp.approximate = approximate_optimum(out.compare_setup, r.exchange.seed);
      return;
    }
    CriterionPrograms& p = programs[others[k - 1]];
    p.approximate = approximate_optimum(p.setup, r.exchange.seed);
    seconds[others[k - 1]] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  });
  cmp.rows.resize(grids.size());
  parallel_for(grids.size() + others.size(), [&](std::size_t k) {
    if (k < grids.size()) {
      cmp.rows[k] = comparison_row(out.compare_setup, grids[k], cmp.approximate, r.exchange, r.resolution_deg);
      return;
    }
    const auto t1 = std::chrono::steady_clock::now();
    const std::size_t i = others[k - grids.size()];
    CriterionPrograms& p = programs[i];
    p.grid = grid_design(p.setup, p.counts, p.approximate, r.exchange);
    p.free = free_design(p.setup, p.grid.positions_deg.size(), p.approximate, r.exchange, {p.grid.positions_deg});
    Refinement grid_info, free_info;
    refine_pair(p.setup, p.approximate, r.resolution_deg, p.grid, p.free, grid_info, free_info);
    seconds[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  });
  cmp.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < r.criteria.size(); ++i) {
    CriterionPrograms& p = programs[i];
    if (r.criteria[i] == r.compare) {
      p.setup = out.compare_setup;
      p.approximate = cmp.approximate;
      p.grid = cmp.rows.back().grid;
      p.free = cmp.rows.back().free;
    }
    p.seconds = seconds[i];
    out.criteria.push_back(std::move(p));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace harmonid::numeric
