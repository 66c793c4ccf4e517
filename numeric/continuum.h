// The continuum of stand positions: the certificate of a design against every design over
// all angles (not only the candidate grid), and the refinement of a program's positions
// off the grid.
//
// Every regressor is a trigonometric polynomial of degree K_j in program angle j (the
// harmonic normal form, symbolic/harmonics.h), so for a fixed positive semidefinite G the
// sensitivity
//     d(x) = tr(G H(x)^T H(x)) = sum_c z_c(x)^T G z_c(x)     (summed over the channels)
// is a non-negative trigonometric polynomial of degree n_j = 2 K_j in angle j. Along any
// line x(t) = g + t u it is an entire function of exponential type sigma = sum_j n_j |u_j|,
// bounded on the real line by D = max over the torus, so by Bernstein's inequality (applied
// twice, to d - D/2, whose sup norm is at most D/2)
//     |d''(t)| <= sigma^2 D / 2.
// Taylor's formula at the centre g of a box of half-widths h_j then bounds d on the box:
//     max_box d <= d(g) + sum_j |d_j(g)| h_j + (sum_j n_j h_j)^2 D / 4,
// and, taking the box that holds the maximizer, D <= (d(g) + sum_j |d_j(g)| h_j) / (1 - b),
// b = (sum_j n_j h_j)^2 / 4. The bound is refined by branch and bound: boxes whose bound can
// exceed the largest value found by more than the tolerance are split in two along every
// angle. A discrete angle (mountings) contributes each of its values; an angle with a
// limited range uses boxes within the range, and D there is that of the full torus, bounded
// first. The rounding of the evaluation is bounded from the coefficients' magnitudes and
// added to every value and derivative.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "numeric/design.h"

namespace harmonid::numeric {

/// The sensitivity function's rows with their derivatives at arbitrary positions, from the
/// evaluator's harmonic coefficients.
class RowField {
 public:
  explicit RowField(const DesignSetup& s);
  std::size_t angles() const { return kmax_.size(); }
  std::size_t channels() const { return channels_; }
  Eigen::Index dimension() const { return r_; }
  /// K_j: the largest harmonic of program angle j over the regressors.
  const std::vector<int>& degrees() const { return kmax_; }
  /// z (channels x r, noise-weighted, in the coordinates) at a position in degrees, and
  /// with `dz` its derivatives in radians, one channels x r block per angle, stacked.
  void rows(const std::vector<double>& deg, Eigen::MatrixXd& z, Eigen::MatrixXd* dz = nullptr) const;
  /// Bounds on |z| and |dz/dt_j| over all positions and on their rounding (channels x r;
  /// the derivative ones stacked per angle).
  const Eigen::MatrixXd& magnitude() const { return zmax_; }
  const Eigen::MatrixXd& derivative_magnitude() const { return dzmax_; }
  const Eigen::MatrixXd& rounding() const { return zerr_; }
  const Eigen::MatrixXd& derivative_rounding() const { return dzerr_; }

 private:
  struct Term {
    std::vector<int> key;
    std::size_t channel, parameter;
    double value;
  };
  const DesignSetup* s_;
  std::vector<Term> terms_;
  std::vector<int> kmax_;
  std::size_t channels_ = 0, parameters_ = 0;
  Eigen::Index r_ = 0;
  Eigen::MatrixXd zmax_, dzmax_, zerr_, dzerr_;
  std::vector<bool> discrete_;
  std::size_t discrete_index_ = 0;
  bool has_discrete_ = false;
};

struct ContinuumOptions {
  double tolerance = 1e-5;          ///< stop when the bound is within this of the largest value
  long max_evaluations = 4000000;   ///< budget of evaluations of d and its gradient
};

ContinuumBound continuum_max_sensitivity(const DesignSetup& s, const Eigen::MatrixXd& g,
                                         const ContinuumOptions& o = {});

/// Local ascent of the criterion in every position's continuous angles from `e` (gradients
/// exact, from the harmonic form; a step is taken only where it raises u), then the angles
/// rounded to multiples of `resolution_deg` (within the angles' ranges). The rounded program
/// is returned when its utility is no less than e's, else e itself; `info` says which.
/// A grid design (e.grid_deg not empty) is refined as a grid (refine_grid).
ExactDesign refine_design(const DesignSetup& s, const ExactDesign& e, const ApproximateDesign& approx,
                          double resolution_deg, Refinement* info = nullptr);

/// The same for a grid program, which stays a grid of the same counts: each value of each
/// continuous angle moves, at every position of the grid that has it, along the gradient
/// summed over those positions. The refined grid is kept only when its rounded values stay
/// distinct and its utility is no less than e's; `info->moved` counts the values that moved.
ExactDesign refine_grid(const DesignSetup& s, const ExactDesign& e, const ApproximateDesign& approx,
                        double resolution_deg, Refinement* info = nullptr);

/// An angle value rounded to a multiple of the resolution, within the angle's range (the
/// full circle wrapped to [min, min + 360)).
double round_to_resolution(const symbolic::Angle& a, double deg, double resolution_deg);

}  // namespace harmonid::numeric
