// Verification of a measurement program (docs/cli.md: program files, exit status, JSON): its rank, the
// parameters it identifies, and how precisely it estimates them.
//
// Distinct positions t_i (angles modulo 360 deg), each measured r_i times (the `repeat`
// column), channel noise sigma_c (the model's `noise`, 1 when it gives none):
//     B[(i,c), p] = sqrt(r_i) / sigma_c * h_{c,p}(t_i),        J = B^T B = M^T W M,
// J the information matrix of the weighted least-squares estimate. The rank of B is that of
// numeric_rank: the SVD of B D, D = diag(1 / |b_p|) scaling each column to unit norm (so the
// parameters' units do not matter; rows are in units of their channel's noise, so the
// channels' units do not matter either), singular values above max(rows, cols) eps s_1 and
// above the rounding bound of the evaluated entries (weighted alike); a column within its
// entries' rounding is zero. A parameter in the row space whose regressor's rounding could
// account for more than 1e-6 of its distance from the span of the others is near-singular:
// reported with a warning and its std, never as identifiable.
//
// x_p is identifiable iff e_p lies in the row space of B (no null direction touches it). The
// standard deviation of its estimate is
//     std_p = sqrt(e_p^T J^+ e_p) = sqrt(sum_{k<r} (D_pp V_pk / s_k)^2),      B D = U S V^T:
// for an estimable e_p^T x the value e_p^T G e_p is the same for every generalized inverse G
// of J, the Moore-Penrose one and D V_r S_r^-2 V_r^T D among them; at full rank it is
// (J^-1)_pp. The condition number is s_1 / s_r of B D (its square is that of D J D), and the
// program is near-singular when s_r < 1e-8 s_1.
//
// When the rank is below the continuum rank (the symbolic analysis with the same fixed
// angles), numeric/aliasing.h explains which harmonics alias and which parameters merge.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numeric/aliasing.h"
#include "numeric/program.h"
#include "numeric/rank.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

struct ParameterVerdict {
  /// In the row space and not near-singular.
  bool identifiable = false;
  /// In the row space of the evaluated numbers, but within rounding (numeric/rank.h:
  /// rho_p > 1e-6): never counted as identifiable.
  bool near_singular = false;
  double rounding_ratio = 0;            ///< rho_p of numeric/rank.h
  bool continuum_identifiable = false;  ///< over the continuum of positions (symbolic)
  std::optional<double> std;            ///< standard deviation (also when near-singular);
                                        ///< none when unidentifiable
};

struct Verification {
  const symbolic::Analysis* analysis = nullptr;
  std::string program_file;
  std::map<std::string, double> fixed_deg;  ///< the fixed angles' values used
  std::size_t positions = 0;                ///< distinct positions
  std::size_t measurements = 0;             ///< the sum of the repeats
  bool grid = false;          ///< every combination of the distinct values of the angles
  std::vector<double> noise;  ///< per channel, as used
  std::vector<bool> noise_given;
  std::size_t rank = 0;
  std::size_t continuum_rank = 0;  ///< generic rank of the symbolic analysis
  /// Indices into Identifiability::degenerate_when of the factors that vanish at the
  /// constants' values (they lower the rank even over the continuum).
  std::vector<std::size_t> vanishing_conditions;
  RankResult svd;  ///< of the weighted, column-scaled matrix B D
  std::vector<ParameterVerdict> parameters;
  bool interest_identifiable = false;
  std::vector<std::string> warnings;  ///< near-singular parameters, one sentence each
  Aliasing aliasing;
};

/// Verifies `program` with the analysis made at its fixed angles' values (every fixed angle
/// given, e.g. by fixed_angle_values of least_squares.h); `constants` as from
/// Model::constant_values (with --set applied).
Verification verify_program(const symbolic::Analysis& a, const Program& program,
                            const std::map<std::string, double>& constants);

}  // namespace harmonid::numeric
