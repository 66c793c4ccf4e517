#include "cli/design.h"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <cmath>
#include <ostream>

#include "cli/common.h"
#include "numeric/design.h"
#include "numeric/fixed_angles.h"
#include "numeric/program.h"
#include "reports/design.h"
#include "reports/output.h"
#include "symbolic/analysis.h"

namespace harmonid::cli {

void setup_design(CLI::App& app, DesignOptions& o) {
  CLI::App* cmd = app.add_subcommand("design", "Optimal measurement programs for noise suppression, "
                                               "with a certified efficiency bound");
  cmd->add_option("MODEL", o.model, "Model file, or the name of a shipped model")->required();
  cmd->add_option("--fix", o.fix, "Give a fixed angle a value in degrees: NAME=DEG")->allow_extra_args(false);
  cmd->add_option("--set", o.set, "Override a constant's value: NAME=VALUE")->allow_extra_args(false);
  cmd->add_option("--grid", o.grid, "Grid programs: the number of values per program angle, "
                                    "NAME=COUNT,...")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--positions", o.positions, "Free programs of N positions");
  cmd->add_option("--criterion", o.criterion, "D, Ds (default), A, E or minimax");
  cmd->add_option("--step", o.step, "Angular step of the candidate positions, degrees (default: the finest of 1, 2, 3, 5, 10, "
                  "15, 30, 45 whose candidates fit the budget of a quick search)");
  cmd->add_option("--out", o.out, "Write the program CSV");
  cmd->add_option("--json", o.json, "Write JSON to OUT ('-' for standard output)");
  cmd->add_option("--seed", o.seed, "Seed of the random starts and exchanges");
  cmd->add_option("--starts", o.starts, "Random starts of the exchange algorithm (default 8)");
  cmd->add_option("--resolution", o.resolution,
                  "Refine the positions (a grid's values) off the candidates and round their angles to multiples "
                  "of DEG degrees, what the stand can set (default 0.01; 0: the candidate program)")
      ->each([&o](const std::string&) { o.resolution_given = true; });
  cmd->add_flag("--compare", o.compare, "The comparative study of grid, free and equally spaced "
                                        "programs against the number of positions");
  cmd->add_flag("--timing", o.timing, "Also print the wall time of the search (which differs from "
                                      "run to run; the rest of the output does not)");
}

int run_design(const DesignOptions& o, std::ostream& out) {
  const symbolic::Model model = load_model(o.model);
  const auto fix = parse_assignments(o.fix, "--fix");
  const auto set = parse_assignments(o.set, "--set");
  model.check_overrides(set);
  const numeric::CriterionKind kind = numeric::parse_criterion(o.criterion);
  const bool grid = !o.grid.empty(), free = o.positions >= 0;
  if (grid && free)
    throw InputError(Place{"", "--grid, --positions", 0, 0}, "give either --grid or --positions, not both");
  if (o.compare && free)
    throw InputError(Place{"", "--compare", 0, 0},
                     "the study compares grids with free programs of the same sizes: give --grid, not --positions");
  if (o.compare && !o.out.empty())
    throw InputError(Place{"", "--out", 0, 0}, "--out writes one program; --compare makes many");
  if (!grid && !free && !o.compare)
    throw InputError(Place{"", "design", 0, 0},
                     "give the design space: --grid NAME=COUNT,... (a count per program angle) or --positions N");
  if (free && o.positions == 0)
    throw InputError(Place{"", "--positions 0", 0, 0}, "a program needs at least one position");
  numeric::check_starts(o.starts, fmt::format("--starts {}", o.starts));
  const bool resolution = o.resolution_given || !std::isnan(o.resolution);
  if (resolution) {
    const std::string at = fmt::format("--resolution {}", o.resolution);
    numeric::check_resolution(o.resolution, at);
  }
  const std::vector<std::size_t> counts =
      grid ? numeric::grid_counts(model, parse_assignments(o.grid, "--grid"), o.compare, "--grid")
           : std::vector<std::size_t>{};

  const numeric::FixedAngleAnalysis fixed = numeric::analysis_with_fixed_angles(model, fix);
  const symbolic::Analysis& a = fixed.analysis;
  const numeric::DesignSetup setup = numeric::design_setup(fixed, model.constant_values(set), kind, o.step);
  numeric::ExchangeOptions eo;
  eo.seed = o.seed;
  eo.starts = o.starts;

  if (o.compare) {
    const auto grids = numeric::comparison_grids(a, counts);
    const numeric::Comparison c = numeric::compare_designs(
        setup, grids, eo, resolution ? o.resolution : numeric::DesignRequest{}.resolution_deg);
    if (!o.json.empty()) reports::write_output(o.json, reports::comparison_json(setup, c).dump(2) + "\n");
    if (o.json != "-") out << reports::comparison_text(setup, c, o.timing);
    return kOk;
  }

  numeric::DesignRequest request;
  request.grid = counts;
  request.positions = free ? static_cast<std::size_t>(o.positions) : 0;
  request.exchange = eo;
  if (resolution) request.resolution_deg = o.resolution;
  const numeric::DesignResult r = numeric::run_design(setup, request);
  if (!o.out.empty())
    reports::write_output(o.out, numeric::program_csv(numeric::design_program(setup, r.design)));
  if (!o.json.empty()) reports::write_output(o.json, reports::design_json(setup, r).dump(2) + "\n");
  if (o.json != "-") out << reports::design_text(setup, r, o.timing);
  return kOk;
}

}  // namespace harmonid::cli
