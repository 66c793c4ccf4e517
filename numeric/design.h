// Optimal measurement programs (exact designs) for the suppression of measurement noise.
//
// The design works on the r coordinates eta = T theta that the measurements over the
// continuum of positions determine (the row space of the coefficient matrix C, as found by
// the exact analysis): the identifiable parameters themselves (rows e_p of T) and, where
// only combinations are identifiable, the identifiable combinations (rows c_k); parameters
// whose regressors vanish (er3 and gP of the seed at A = 90) have no coordinate. Every
// regressor row lies in that row space, h(x) = T^T z(x) with z(x) = (T T^T)^-1 T h(x),
// and the information matrix of N measurements is M = sum_i H_i^T H_i over the rows
// z_c(x_i) / sigma_c (sigma_c the channel's noise, 1 when the model gives none).
// The parameters of interest that are identifiable are the interest coordinates of the
// criteria (criteria.h); the other coordinates are nuisance parameters, estimated alongside.
//
// Design spaces (candidates on the stand's step within each angle's range; a range of 360
// degrees is the full circle, where the first and last value coincide):
//  - free programs of N positions (repeats allowed): coordinate exchange (one angle of one
//    position at a time over all its candidate values) and point exchange over the
//    approximate optimum's support and leading candidates, with the determinant lemma
//        det(M + z z^T - y y^T) / det M = (1 + z^T M^-1 z)(1 - y^T M^-1 y) + (z^T M^-1 y)^2
//    (and its nuisance-block twin for Ds, Woodbury for A, E and minimax, whose exchanges
//    first follow the power sums (sum mu^q)^(1/q), q = 8, 32, past ties of the worst
//    variances); starts: the efficient rounding of the approximate optimum and random
//    programs, seeded;
//  - grid programs with n_j values of program angle j, every combination measured: exchange
//    of one value of one angle at a time (it moves prod_{k != j} n_k positions at once),
//    from equally spaced and random value sets.
// Every exact design is certified with the approximate optimum on the candidates
// (approximate.h) and its majorizing matrix G: efficiency_bound_candidates =
// u(M/N) / max_x tr(G H_x^T H_x) over the candidates, and efficiency_bound = u(M/N) / D with
// D a rigorous bound on max_x tr(G H(x)^T H(x)) over the continuum of positions
// (continuum.h), a lower bound on the efficiency against every design of N measurements at
// any angles, grids included (a grid cannot beat the free optimum, so its bound also says
// how much the grid structure costs). The programs are then refined off the candidates
// (continuum.h: local ascent in every position's angles, or a grid's values, rounded to the
// stand's resolution, kept only where no worse).
#pragma once

#include <Eigen/Dense>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "numeric/approximate.h"
#include "numeric/criteria.h"
#include "numeric/evaluator.h"
#include "numeric/fixed_angles.h"
#include "numeric/program.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

/// The candidate values of one program angle: min + k step up to max (the full circle
/// without its end point when max - min is 360 degrees). Throws InputError for a step that
/// is not positive.
std::vector<double> candidate_values(const symbolic::Angle& a, double step_deg);

/// Whether a continuous angle turns through the full circle (its range spans 360 deg).
bool full_circle(const symbolic::Angle& a);

/// Degrees rounded to 1e-9 deg, without a negative zero: the values a design prints and
/// compares, free of the last bits of the arithmetic that produced them.
double clean_degrees(double deg);

/// Equally spaced values: min + k 360/n on the full circle, else min .. max in n - 1 steps.
std::vector<double> equally_spaced_values(const symbolic::Angle& a, std::size_t n, bool half_step = false);

/// One identifiable coordinate eta_i = t^T theta.
struct Coordinate {
  std::optional<std::size_t> parameter;    ///< t = e_p
  std::optional<std::size_t> combination;  ///< else Identifiability::combinations index
  Eigen::VectorXd t;                       ///< over the model's parameters
};

struct DesignSetup {
  const symbolic::Analysis* analysis = nullptr;  ///< every fixed angle has a value
  double step_deg = 1;
  bool step_chosen = false;  ///< step_deg was chosen by modest_step, not given
  /// Candidate values added to the step's (criteria other than D): where every nuisance
  /// regressor vanishes whatever the other angles (angle name, degrees).
  std::vector<std::pair<std::string, double>> special_values;
  std::vector<Coordinate> coordinates;            ///< r
  std::vector<std::size_t> interest_parameters;   ///< identifiable, of interest (model order)
  std::vector<Eigen::Index> interest_coordinates; ///< their coordinates
  std::vector<std::size_t> hidden_interest;       ///< of interest but not identifiable
  std::vector<double> noise;                      ///< per channel
  Candidates candidates;
  Criterion criterion;
  /// max over a sample of candidates of |h - T^T z| / |h| (h from the evaluator, z from
  /// the grid evaluation): the exact row space and the grid evaluation, checked.
  double projection_residual = 0;
  /// Fixed angles whose value was taken from the invariance analysis (no --fix given).
  std::vector<std::string> fixed_by_invariance;

  const symbolic::Model& model() const { return *analysis->model; }
  /// Noise-weighted regressor rows in the coordinates at arbitrary positions (degrees); with
  /// `bound`, a bound on each entry's rounding (the evaluator's, through |projector|).
  Eigen::MatrixXd rows(const std::vector<std::vector<double>>& positions_deg,
                       Eigen::MatrixXd* bound = nullptr) const;

  std::shared_ptr<const Evaluator> evaluator;
  Eigen::MatrixXd projector;  ///< (T T^T)^-1 T
};

/// Limits the candidate set to keep memory bounded (candidates x channels x r doubles).
constexpr std::size_t kMaxCandidateEntries = 24u << 20;
/// The budget of the default step of `design`: candidates x channels x r^2 (the work of
/// one sweep of the approximate solver's sensitivities), 1e7: the seed's 1 deg step,
/// 5 deg for the accelerometer triad (3 channels, 18 coordinates).
constexpr std::size_t kDefaultDesignWork = 10000000;

/// Builds the setup. `constants` as from Model::constant_values. Throws InputError when
/// the analysis leaves a fixed angle symbolic, the step is bad, the candidate set is too
/// large, or no parameter of interest is identifiable (criteria other than D).
DesignSetup design_setup(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                         CriterionKind criterion, double step_deg);

/// The setup of `harmonid design` (and of its Python twin): design_setup on the analysis with
/// every fixed angle at a value (`f`, which must outlive the setup), at `step_deg`, or, when it
/// is NaN, at the default step modest_step(a, 1, kDefaultDesignWork / rank) (step_chosen);
/// the angles fixed by invariance recorded.
DesignSetup design_setup(const FixedAngleAnalysis& f, const std::map<std::string, double>& constants,
                         CriterionKind criterion, double step_deg);

/// The counts of grid programs, one per program angle in the model's order, from NAME=COUNT
/// assignments (`option` names them in messages: "--grid"); 0 where not given when
/// `partial`. Throws InputError for a name that is not a program angle, a count that is not a
/// positive integer (at most 1e6), and, unless `partial`, a program angle without a count.
std::vector<std::size_t> grid_counts(const symbolic::Model& m, const std::map<std::string, double>& counts,
                                     bool partial, const std::string& option);

/// The fewest positions whose measurements can determine what the criterion needs: every
/// identifiable coordinate (D) or those of interest (the others; the nuisance parameters
/// need not be estimable), each position giving one measurement per channel.
std::size_t fewest_positions(const DesignSetup& s);

/// An exact design and its figures.
struct ExactDesign {
  std::vector<std::vector<double>> positions_deg;  ///< N measurements, repeats as copies
  std::vector<std::vector<double>> grid_deg;       ///< grid designs: the values per angle
  Eigen::MatrixXd information;                     ///< sum over the N measurements
  bool estimable = false;                          ///< D: M positive definite; else the interest estimable
  double utility = 0;                              ///< u(M / N)
  double value = 0;                                ///< criterion_value(M); NaN if singular
  /// Against every design over the continuum (efficiency_bound_candidates where the
  /// continuum bound was not obtained, ApproximateDesign::continuum).
  double efficiency_bound = 0;
  double efficiency_bound_candidates = 0;          ///< against the optimum on the candidates
  std::vector<std::optional<double>> std;          ///< per DesignSetup::interest_parameters
};

/// The program of a design: distinct positions in increasing order with their repeats, and
/// the fixed angles' values.
Program design_program(const DesignSetup& s, const ExactDesign& e);

/// The positions of a grid, every combination of the values per program angle (the last
/// angle's varying fastest).
std::vector<std::vector<double>> grid_positions(const std::vector<std::vector<double>>& values);

/// The runs of a grid angle's sorted values that lie within `within_deg` of their neighbours
/// (on a full circle, across 360 too), those of two values or more: where the criterion
/// would rather measure fewer distinct values, the refinement brings values together.
std::vector<std::vector<double>> close_values(const std::vector<double>& sorted_deg, bool full_circle,
                                              double within_deg);

/// The figures of a given program.
ExactDesign evaluate_design(const DesignSetup& s, const std::vector<std::vector<double>>& positions_deg,
                            const ApproximateDesign& approx);

struct ExchangeOptions {
  std::uint64_t seed = 1;
  int starts = 8;  ///< random starts, besides the deterministic ones
};

/// Throws InputError (place: `where`, the option as given) unless 0 <= starts <= 100000, the
/// random starts a design or a comparative study takes.
void check_starts(int starts, const std::string& where);

/// Throws InputError (place: `where`) unless `degrees` is a resolution of programs
/// (DesignRequest::resolution_deg): 0, or above 0 and below 360.
void check_resolution(double degrees, const std::string& where);

/// The best free program of n positions found: the exchanges start from the efficient
/// rounding of the approximate optimum, from each program of `also_from` (n positions on
/// the candidates, in degrees) and from o.starts random programs.
ExactDesign free_design(const DesignSetup& s, std::size_t n, const ApproximateDesign& approx,
                        const ExchangeOptions& o = {},
                        const std::vector<std::vector<std::vector<double>>>& also_from = {});

/// The best grid with counts[j] distinct values of program angle j found. Throws
/// InputError when a count exceeds the candidate values of its angle.
ExactDesign grid_design(const DesignSetup& s, const std::vector<std::size_t>& counts,
                        const ApproximateDesign& approx, const ExchangeOptions& o = {});

/// The grid of equally spaced values (equally_spaced_values) with these counts.
/// With `half_step`, every full-circle angle starts half a step on, at 180/n deg (the seed's
/// 45, 135, 225, 315 for four values of alpha2, where from 0 the term sin 2 alpha2 vanishes).
ExactDesign equally_spaced_grid(const DesignSetup& s, const std::vector<std::size_t>& counts,
                                const ApproximateDesign& approx, bool half_step = false);

/// The approximate optimum on the setup's candidates, with the bound on its sensitivity over
/// the continuum of positions (continuum_max_sensitivity) and the certificate from it.
/// `block_line_search` and `tolerance` as ApproximateOptions'; tolerance 0 takes
/// kApproximateTolerance, or kApproximateTolerancePerChannels for several channels with the
/// block line search.
ApproximateDesign approximate_optimum(const DesignSetup& s, std::uint64_t seed, bool block_line_search = true,
                                      double tolerance = 0);

/// The approximate optimum's default tolerance: the certificate of a program against it is
/// at most this much weaker than against the exact optimum.
inline constexpr double kApproximateTolerance = 1e-6;
/// The same with several channels per position (D and Ds): every exchange of the solver is
/// then a 2c x 2c determinant problem, and the last decades cost most of its time (the
/// strapdown block: 0.67 s to 1e-5, 2.4 s to 1e-7). The programs' certificates lose at most
/// 1e-5 by it (the strapdown block's 18-position Ds program: 0.999987 against 0.999997).
inline constexpr double kApproximateTolerancePerChannels = 1e-5;

/// The criterion value of the approximate design scaled to n measurements.
double approximate_value(const DesignSetup& s, const ApproximateDesign& a, std::size_t n);

/// What the refinement of a program's positions (a grid's values) off the candidates did
/// (refine_design, refine_grid).
struct Refinement {
  double resolution_deg = 0;     ///< 0: not refined (candidates only)
  bool refined = false;          ///< the rounded refined program replaced the candidate one
  double utility_candidates = 0; ///< u(M/N) of the candidate program
  double utility_continuous = 0; ///< after the local ascent, before rounding
  double utility_rounded = 0;    ///< after rounding to the resolution
  std::size_t moved = 0;         ///< positions (grids: values) that left the candidate program
  int sweeps = 0;
  std::string note;              ///< why the candidate program was kept
};

struct DesignRequest {
  std::vector<std::size_t> grid;  ///< counts per program angle; empty for a free program
  std::size_t positions = 0;      ///< free programs
  ExchangeOptions exchange;
  /// Refine the positions (a grid's values) off the candidates and round their angles to
  /// multiples of this many degrees (refine_design); 0: the candidate program as found.
  double resolution_deg = 0.01;
};

struct DesignResult {
  DesignRequest request;
  std::size_t measurements = 0;
  ExactDesign design;
  ApproximateDesign approximate;
  double approximate_value = 0;               ///< n * M(xi)
  /// The refinement (resolution 0 when not asked for) and, where it replaced it, the
  /// candidate program the exchange found.
  Refinement refinement;
  std::optional<ExactDesign> candidate_design;
  std::optional<ExactDesign> equally_spaced;  ///< grid requests
  /// Grid requests: u(equally spaced) / u(best grid found).
  std::optional<double> equally_spaced_vs_best;
  double seconds_approximate = 0, seconds_exact = 0;
};

DesignResult run_design(const DesignSetup& s, const DesignRequest& r);

/// The comparative study: for each grid, the best grid, the best free program of the same
/// size and the equally spaced grid.
struct ComparisonRow {
  std::vector<std::size_t> counts;
  std::size_t positions = 0;
  ExactDesign grid, free, equal;
  double grid_vs_free = 0;   ///< u(grid) / u(free)
  double equal_vs_free = 0;  ///< 0 when the equally spaced grid is singular
  double equal_vs_grid = 0;
  ExactDesign equal_half;         ///< the equally spaced grid from half a step
  double equal_half_vs_free = 0;  ///< 0 when it is singular
  double equal_half_vs_grid = 0;
  /// The refinements off the candidates of the grid and of the free program (resolution 0:
  /// none asked for).
  Refinement grid_refinement, free_refinement;
};

struct Comparison {
  std::vector<ComparisonRow> rows;
  ApproximateDesign approximate;
  ExchangeOptions exchange;
  double resolution_deg = 0;  ///< the refinement asked for; 0: the programs on the candidates
  double seconds = 0;
};

/// The comparative study over the grids' sizes. With `resolution_deg` > 0 the optimal grids
/// and the free programs are refined off the candidates (refine_design); a free program is
/// then also refined from its row's refined grid, so that it stays no worse than the grid.
Comparison compare_designs(const DesignSetup& s, const std::vector<std::vector<std::size_t>>& grids,
                           const ExchangeOptions& o = {}, double resolution_deg = 0);

/// The grids of the comparative study: every program angle but the last at its count in the
/// minimal grid of fewest positions (symbolic::GridConditions::minimal, else the per-angle
/// minimum; or counts[j] where non-zero), the last from that count up to counts.back()
/// (its minimum + 3 when zero or not given); for the seed 3x3, 3x4, 3x5, 3x6. Throws
/// InputError when the last count is below the minimum.
/// Grids of fewer than `min_positions` positions are skipped, and the last angle's counts
/// continue until there are four grids.
std::vector<std::vector<std::size_t>> comparison_grids(const symbolic::Analysis& a,
                                                       const std::vector<std::size_t>& counts = {},
                                                       std::size_t min_positions = 0);

/// The finest step of 1, 2, 3, 5, 10, 15, 30, 45 degrees, at least `finest`, whose candidate
/// set holds at most `entries` numbers (candidates x channels x identifiable coordinates);
/// `a` has every fixed angle given a value.
double modest_step(const symbolic::Analysis& a, double finest, std::size_t entries);

/// The optimal programs of one criterion at the study's largest size: the best grid, the
/// best free program of as many positions, and the approximate optimum that certifies them.
struct CriterionPrograms {
  DesignSetup setup;
  ApproximateDesign approximate;
  std::vector<std::size_t> counts;
  ExactDesign grid, free;
  double seconds = 0;
};

/// What the report's optimal-programs section shows: the programs of each criterion asked
/// for, and the comparative study under the criterion of the comparison.
struct ProgramStudy {
  bool step_chosen = false;  ///< the step was chosen by modest_step
  std::vector<CriterionPrograms> criteria;
  DesignSetup compare_setup;
  Comparison comparison;
  double seconds = 0;
};

struct StudyRequest {
  std::vector<CriterionKind> criteria = {CriterionKind::D, CriterionKind::Ds};
  CriterionKind compare = CriterionKind::Ds;
  double step_deg = 1;  ///< 0: modest_step(a, 2, 300000), 2 degrees for the seed
  std::vector<std::size_t> counts;  ///< as for comparison_grids
  ExchangeOptions exchange;
  /// Refine the programs off the candidates (compare_designs, refine_design); 0: none.
  double resolution_deg = 0;
};

/// `a` has every fixed angle given a value and must outlive the study; `constants` as for
/// design_setup. A criterion equal to the comparison's reuses the comparison's largest row.
ProgramStudy program_study(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                           const StudyRequest& r);

}  // namespace harmonid::numeric
