// The source's claims (symbolic/claim.h) checked against harmonid's own results, each with
// a verdict and the figures behind it. Nothing here is typed in: every figure comes from the
// analysis at the claim's fixed angles (modulation, blocks, invariance values, the grid
// conditions and minimal grids of symbolic/grid_conditions.h), from the aliasing of equally
// spaced values (numeric/aliasing.h) or from the rank of programs (numeric/verify.h).
//
//  - modulation: the set of angles whose non-constant harmonics occur in h_{c,p} equals the
//    claimed one, per parameter.
//  - block: the claimed set S is one block of frequency separation (confirmed), a union of
//    several (refined: it splits further), or cuts a block (not confirmed).
//  - invariance at A = A0: A0 is among the invariance values (every parameter of interest
//    identifiable there); each claimed parameter's regressor vanishes at A0 (the
//    measurements do not depend on it); for the angle itself, the known terms u_c and the
//    regressors of interest are stationary, d/dA (u_c + sum_{p of interest} h_{c,p} x_p) = 0
//    at A0 for every position, so an error dA of the setting enters only at second order
//    (dA^2, or dA times a nuisance parameter).
//  - values: n values of t_j against the proved lower bound L_j and the witnessed minimum;
//    equally spaced values by the aliasing rules (from the start and from half a step), and
//    any 2K+1 distinct values separate every harmonic up to K (a non-zero trigonometric
//    polynomial of degree K has at most 2K zeros on the circle).
//  - program of N positions: the grid sizes with N positions that identify everything the
//    continuum identifies (those above a minimal grid, counts capped at 2K_j+1), and whether
//    an equally spaced grid of such a size does (its rank by numeric/verify.h).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numeric/checks.h"
#include "symbolic/analysis.h"
#include "symbolic/claim.h"

namespace harmonid::numeric {

/// undecided: the results neither confirm nor contradict the claim (a minimum between the
/// proved lower bound and the fewest values found to suffice).
enum class ClaimVerdict { confirmed, refined, not_confirmed, undecided };

/// Why the verdict is what it is; the figures of ClaimCheck say how much.
enum class ClaimReason {
  modulation_same,       ///< confirmed: the angles found are those claimed
  modulation_differs,    ///< not confirmed: `modulation` lists the parameters that differ
  block_same,            ///< confirmed: one block, separated through `harmonics`
  block_splits,          ///< refined: a union of `blocks`
  block_crosses,         ///< not confirmed: `blocks` reach parameters outside the claim
  invariance_holds,      ///< confirmed
  invariance_fails,      ///< not confirmed: a value not found, or something not invariant
  values_minimum,        ///< confirmed: the claimed count is the minimum (or every count works
                         ///< with equally spaced values)
  values_fewer_suffice,  ///< refined: `minimum` values suffice
  values_chosen,         ///< refined: some count works only with well-chosen values
  values_too_few,        ///< not confirmed: a count below the proved lower bound
  values_not_minimal,    ///< not confirmed (sense minimal): the minimum is another count
  values_minimum_unproved,  ///< undecided: the count is at or above the proved lower bound
                            ///< but below the fewest values found to suffice (or, sense
                            ///< minimal, is that fewest while fewer are not proved short)
  program_equal_grid,    ///< confirmed: an equally spaced grid of N positions identifies
  program_chosen_values, ///< refined: grids of N positions identify, none equally spaced
  program_no_grid,       ///< not confirmed: no grid of N positions identifies
};

/// The angles found to modulate one parameter.
struct ModulationFinding {
  std::size_t parameter = 0;
  std::vector<std::size_t> found;    ///< Model::angles indices
  std::vector<std::size_t> claimed;
};

/// One block of the analysis that meets the claimed set.
struct BlockFinding {
  std::vector<std::size_t> parameters;
  std::vector<int> harmonics;          ///< of the separating angle
  std::vector<std::size_t> outside;    ///< its parameters not in the claim
};

/// n equally spaced values of a program angle from `offset_deg` (0 or half a step).
struct SpacingFinding {
  int count = 0;
  double offset_deg = 0;
  bool full_rank = false;
};

/// A grid size of the claimed number of positions that identifies, and its equally spaced
/// grids (each angle from the start or from half a step).
struct GridFinding {
  std::vector<int> sizes;  ///< per program angle
  struct Spaced {
    std::vector<double> offsets_deg;  ///< per program angle
    bool identifies = false;
    std::size_t rank = 0;
    double condition = 0;             ///< when it identifies
  };
  std::vector<Spaced> spaced;
};

struct ClaimCheck {
  std::size_t index = 0;  ///< into Model::claims
  ClaimVerdict verdict = ClaimVerdict::not_confirmed;
  ClaimReason reason = ClaimReason::modulation_differs;
  std::map<std::string, double> fixed_deg;  ///< the fixed angles it was checked at

  // modulation
  std::vector<ModulationFinding> modulation;  ///< the parameters whose angles differ

  // block
  std::optional<std::size_t> separating_angle;  ///< Model::angles index
  std::vector<BlockFinding> blocks;
  std::vector<std::size_t> unregressed;  ///< claimed parameters with a zero regressor

  // invariance
  std::vector<double> invariance_values;  ///< all the angle's invariance values, degrees
  bool value_found = false;               ///< the claimed value is one of them
  std::vector<std::size_t> vanishing;     ///< claimed parameters whose regressor vanishes
  std::vector<std::size_t> not_vanishing;
  bool stationary = true;                 ///< the setting: known terms and interest stationary
  std::vector<std::size_t> not_stationary_channels;
  std::size_t rank_at_value = 0;          ///< generic rank with the angle at the value
  /// The claimed value matched, within the rounding of a source (kClaimValueDegrees), a
  /// value that depends on the constants, at their values: this zero. The regressors'
  /// vanishing, the stationarity and the rank are then numeric, at the zero (no exact
  /// number to substitute).
  std::optional<double> value_at_constants;

  // values
  std::size_t program_angle = 0;  ///< Problem::program index of the claim's angle
  int minimum = 0;                ///< fewest values of the analysis' witness
  int lower_bound = 0;            ///< proved: fewer never suffice (per angle or by the grid
                                  ///< search's proofs, counting among them)
  bool certified = false;         ///< minimum == lower_bound
  std::vector<double> witness_deg;
  int highest_harmonic = 0;       ///< K of the angle; 2K+1 distinct values always suffice
  bool full_circle = false;       ///< the angle's range is 360 deg (equal spacing studied)
  std::vector<SpacingFinding> spacing;  ///< counts from lower_bound to max(2K+1, claimed)

  // program
  std::vector<GridFinding> grids;   ///< the sizes of N positions that identify
  std::size_t short_sizes = 0;      ///< sizes of N positions that do not
  std::vector<int> minimal_grid;    ///< the minimal grid of fewest positions
  std::size_t minimal_positions = 0;
  bool minimal_proved = false;
  std::size_t continuum_rank = 0;
};

struct ClaimChecks {
  std::vector<ClaimCheck> checks;  ///< one per claim, in the file's order
  std::size_t count(ClaimVerdict v) const;
};

/// Checks every claim of `a.model`. `a` is the analysis already made (reused when a claim's
/// fixed angles are those of `a`); `constants` the constants' values (Model::constant_values,
/// with --set applied); `seed` for the analyses at other fixed angles. Throws InputError when
/// a constant has no value or a claim's value is out of an analysis' reach.
ClaimChecks check_claims(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                         unsigned seed);

/// What `analyze` adds to an analysis: its numeric checks and the source's claims checked,
/// each with the reason why not when the constants' values are missing.
struct AnalysisConfirmation {
  std::optional<NumericChecks> checks;  ///< when asked for and the constants have values
  std::string checks_skipped;           ///< "not checked numerically: ..." (empty when checked or not asked for)
  std::optional<ClaimChecks> claims;    ///< when the model states claims and they could be checked
  std::string claims_skipped;           ///< "claims not checked: ..." (empty otherwise)
};

/// The numeric checks of `a` (check_analysis; unless `checks` is false) and its model's claims
/// (check_claims), with the constants' values `set` overrides (Model::constant_values) and
/// `seed`. An InputError of either (a constant without a value) becomes its skipped reason.
AnalysisConfirmation confirm_analysis(const symbolic::Analysis& a, const std::map<std::string, double>& set,
                                      unsigned seed, bool checks = true);

}  // namespace harmonid::numeric
