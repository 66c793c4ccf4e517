// Why a measurement program loses rank against the continuum of positions: which harmonics
// of which angle alias on the program's values, and which parameters they merge.
//
// The regressors are h_{c,p}(t) = sum_K C[(c,K),p] prod_j phi_{K_j}(t_j) (problem.h), each
// row of C divided by its channel's noise. Take a program angle t_j, the set V_j of its
// distinct values in the program, the harmonics H_j of t_j that occur in C, and
//     E_j[v, h] = phi_h(v)         (v in V_j, h in H_j).
// A relation r in ker E_j, sum_h r_h phi_h(v) = 0 on V_j (on {0, 120, 240} deg,
// sin(2t) + sin(t) = 0), makes functions of t_j that differ by a multiple of r look alike.
// Group the rows of C by o = (channel, harmonics of the other angles), G_o[h, p]. With the
// relation r alone, x is hidden iff G_o x is a multiple of r for every o: the rank is that
// of the stack of Q_r G_o, Q_r = I - r r^T / |r|^2. With all of t_j's relations it is the
// rank of the stack of E_j G_o (t_j on V_j, the other angles over their continuum), computed
// as that of Q_j G_o with Q_j = I - N N^T, N an orthonormal basis of ker E_j. Every
// row of the program matrix is a combination of those rows (a position (v, w) gives
// sum_o phi_o(w) E_j[v,:] G_o), so a direction hidden there is hidden by the program too.
// What the program hides beyond every angle's own restriction comes from how its positions
// combine the angles' values (a grid, or fewer combinations).
//
// Ranks: numeric_rank's rule (numeric/rank.h): every column scaled to the unit norm of its
// column of C (so parameter units do not matter; a column of C within its coefficients'
// rounding is zero), the tolerance following the size and the rounding of the entries.
// Hidden directions are given modulo the continuum's null space, as a reduced echelon basis
// (few parameters each), in the parameters' own units with the leading coefficient 1.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <utility>
#include <vector>

#include "numeric/evaluator.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

/// A parameter direction sum_p c_p e_p (the first coefficient is 1).
struct Direction {
  std::vector<std::pair<std::size_t, double>> terms;  ///< parameter index, coefficient
};

/// phi_harmonic(v) = sum_h c_h phi_h(v) for every v in the angle's values.
struct HarmonicRelation {
  int harmonic = 0;                            ///< the one expressed (the highest involved)
  std::vector<std::pair<int, double>> equals;  ///< harmonic, coefficient; empty: it vanishes
  std::size_t rank = 0;                        ///< rank with this relation alone
  std::vector<Direction> hidden;               ///< what this relation alone hides
};

struct AngleAliasing {
  std::size_t angle = 0;           ///< index into Model::angles
  std::vector<double> values_deg;  ///< distinct values in [0, 360), increasing
  std::vector<int> harmonics;      ///< H_j, in harmonic_rank order
  std::optional<double> step_deg;  ///< when the values are equally spaced
  bool full_circle = false;        ///< equally spaced all round: step * count = 360
  int lower_bound = 1;             ///< fewest values any program needs (grid conditions)
  int minimum = 1;                 ///< fewest values of the analysis' witness grid
  bool certified = false;          ///< minimum == lower_bound
  std::vector<HarmonicRelation> relations;
  std::size_t rank = 0;  ///< with t_j on its values, the others over the continuum
  std::vector<Direction> hidden_together;  ///< hidden by the relations together, not singly
};

struct Aliasing {
  std::size_t continuum_rank = 0;  ///< numeric rank of C at the constants' values
  std::size_t program_rank = 0;
  std::vector<AngleAliasing> angles;      ///< one per program angle, Problem::program order
  std::vector<Direction> hidden;          ///< everything the program hides beyond the continuum
  std::vector<Direction> hidden_jointly;  ///< not explained by any single angle's values
};

/// `values_deg[i]` are the program angles (degrees, Problem::program order) of the i-th
/// distinct position; `program_null` an orthonormal basis of the null space of the program
/// matrix with columns scaled by `program_scale` (numeric_rank's coordinates: x = D z with
/// D = diag(program_scale)); `noise` the standard deviation per channel.
Aliasing explain_aliasing(const symbolic::Analysis& a, const Evaluator& ev,
                          const std::vector<std::vector<double>>& values_deg,
                          const Eigen::MatrixXd& program_null, const Eigen::VectorXd& program_scale,
                          const std::vector<double>& noise, std::size_t program_rank);

/// The aliasing of program angle `jj` (Problem::program order) alone on `values_deg`, the
/// other angles over their continuum (the per-angle part of explain_aliasing).
AngleAliasing explain_angle(const symbolic::Analysis& a, const Evaluator& ev, std::size_t jj,
                            const std::vector<double>& values_deg, const std::vector<double>& noise);

/// The aliasing rules of equally spaced values: n values 360/n apart around the full circle,
/// from the angle's start (`offset_deg` 0) and from half a step (`offset_deg` 180/n).
struct EqualSpacingRule {
  std::size_t angle = 0;  ///< Problem::program index
  std::size_t count = 0;
  double offset_deg = 0;
  AngleAliasing aliasing;
  bool full_rank = false;  ///< the values lose nothing against the continuum
};

/// For every full-circle program angle: n = its proved lower bound .. 2 kmax + 1 (kmax its
/// highest harmonic; from there on no two harmonics coincide on the values), each from the
/// start and from half a step.
std::vector<EqualSpacingRule> equal_spacing_rules(const symbolic::Analysis& a, const Evaluator& ev,
                                                  const std::vector<double>& noise);

/// An angle in degrees reduced to [0, 360) (within 1e-9 of 0 or 360 is 0).
double reduce_degrees(double d);

/// cos(k v) for h = k > 0, sin(k v) for h = -k, 1 for h = 0, with v in degrees reduced
/// exactly modulo 360 (so sin(180 deg) is 0, not 1.2e-16).
double basis_value_degrees(int h, double v_deg);

}  // namespace harmonid::numeric
