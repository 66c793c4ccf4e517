// Weighted linear least squares with rank handling, and the estimator of a model's
// parameters on a program that `simulate` and `estimate` share.
//
// For measurements y = M x + e with Var(e_i) = sigma^2 / w_i, the estimate is
//     x^ = D (A D)^+ W^(1/2) y,    A = W^(1/2) M,  W = diag(w),  D = diag(1/|a_p|),
// the pseudo-inverse taken on the numeric rank of A D (the rule of numeric/rank.h), so that
// units of the parameters do not matter. x^ is the minimum-norm solution in the scaled
// coordinates; for every estimable functional c^T x (c in the row space of M, in particular
// x_p for an identifiable parameter) c^T x^ is the unique best linear unbiased estimate, with
//     Var(c^T x^) = sigma^2 c^T (M^T W M)^+ c.
//
// The estimator of a model on a program: rows (position, channel) of M are the regressors
// h_{c,p}(t) at the program's positions, y the measurements minus the known terms u_c(t),
// w = repeat / noise_c^2 (noise_c from the model, 1 when not given). A position measures the
// channels as written; for a model with a discrete angle (mountings) channel c at a position
// is the copy of c for the angle's value there (W_X at M = 90 is W_X@M=90), so a row's
// regressor is that copy's h, and the rows of the other copies are not measured. Parameters may be left
// out (`omit`): they are then taken as zero, and the estimate of a kept x_k measures
//     f_k^T x = x_k + sum_{q omitted} a_{kq} x_q
// where f_k is the identifiable combination of the symbolic analysis that contains x_k and
// omitted parameters only (seed at A = 60: w0 measures w0 - U_N*cos(A)*gP). This holds for
// every program whose columns of the omitted parameters lie in the span of the kept ones.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "numeric/evaluator.h"
#include "numeric/program.h"
#include "symbolic/analysis.h"

namespace harmonid::numeric {

/// The solution operator of one weighted least-squares problem.
struct LeastSquares {
  std::size_t rows = 0, cols = 0, rank = 0;
  double condition_number = 0;  ///< of A D on its rank
  bool near_singular = false;
  std::vector<bool> identifiable;  ///< per column: e_p in the row space, not near-singular
  std::vector<bool> near_singular_columns;  ///< per column: within rounding (numeric/rank.h)
  Eigen::MatrixXd gain;            ///< cols x rows: x^ = gain * y
  Eigen::MatrixXd covariance;      ///< (M^T W M)^+, cols x cols (for sigma = 1)
  Eigen::MatrixXd matrix;          ///< M
  Eigen::VectorXd weights;         ///< w
  Eigen::VectorXd scale;           ///< D
  Eigen::MatrixXd row_basis;       ///< orthonormal basis of the row space of A D (columns)

  Eigen::VectorXd solve(const Eigen::VectorXd& y) const { return gain * y; }
  /// Whether c^T x is estimable (c in the row space of M, relative tolerance 1e-6).
  bool estimable(const Eigen::VectorXd& c) const;
  /// sum_i w_i (y_i - m_i^T x)^2.
  double weighted_rss(const Eigen::VectorXd& y, const Eigen::VectorXd& x) const;
};

/// Builds the solution operator; `weights` positive, one per row; `bound` the rounding
/// bounds of m's entries (numeric/rank.h; empty: eps |m_ij|).
LeastSquares least_squares(const Eigen::MatrixXd& m, const Eigen::VectorXd& weights,
                           const Eigen::MatrixXd& bound = Eigen::MatrixXd());

struct EstimatorOptions {
  std::map<std::string, double> fix;  ///< fixed angle -> degrees (--fix)
  std::map<std::string, double> set;  ///< constant -> value (--set)
  std::vector<std::string> omit;      ///< parameters (or groups) left out of the estimator
};

/// What the estimate of one parameter measures.
struct Target {
  enum Kind {
    kParameter,    ///< the parameter itself: unbiased
    kCombination,  ///< an identifiable combination with omitted parameters
    kProgram,      ///< biased by omitted parameters in a way only the program determines
    kNone          ///< not estimated (omitted, or not identifiable with this program)
  };
  Kind kind = kNone;
  Eigen::VectorXd functional;                        ///< f over all parameters (kParameter,
                                                     ///< kCombination)
  std::optional<symbolic::Combination> combination;  ///< f symbolically, when it is one of
                                                     ///< the analysis's combinations
};

/// An identifiable combination of the symbolic analysis, evaluated for this program.
struct CombinationEstimate {
  symbolic::Combination combination;  ///< the analysis's, scaled to a leading coefficient 1
  Eigen::VectorXd coefficients;       ///< over all parameters, at the constants' values
  bool estimable = false;             ///< with this program and estimator
};

/// The estimator of a model on a program (see the top of this file).
struct Estimator {
  const symbolic::Model* model = nullptr;
  symbolic::Analysis analysis;              ///< at the fixed angles' values
  std::map<std::string, double> constants;  ///< values used
  std::map<std::string, double> fixed_deg;  ///< every fixed angle's value
  std::vector<Position> positions;          ///< one per measurement row
  std::vector<double> repeat;               ///< per position: how many measurements it
                                            ///< averages (1 in simulation)
  std::vector<std::string> channel_names;   ///< the channels a position measures
                                            ///< (Model::written_channels): the data's columns
  std::vector<std::size_t> row_channel;     ///< per row: the model channel it measures (a
                                            ///< mounting copy for a model with mountings)
  std::vector<double> noise;                ///< per channel a position measures: standard
                                            ///< deviation
  std::vector<bool> noise_given;            ///< per such channel: from the model
  std::vector<std::size_t> kept, omitted;   ///< parameter indices
  Eigen::MatrixXd full;                     ///< rows (position, channel a position
                                            ///< measures), all parameters
  Eigen::VectorXd known;                    ///< u per row
  LeastSquares all;                         ///< on every parameter (identifiability)
  LeastSquares reduced;                     ///< on the kept parameters (the estimator)
  bool omitted_confounded = true;           ///< omitted columns in the span of kept ones
  std::vector<Target> targets;              ///< per parameter
  std::vector<CombinationEstimate> combinations;

  std::size_t channels() const { return noise.size(); }
  std::size_t parameters() const { return model->parameters.size(); }
  /// Estimates of all parameters (NaN for those not estimated) from measurements
  /// y (rows (position, channel)), the known terms not yet subtracted.
  Eigen::VectorXd estimate(const Eigen::VectorXd& y) const;
  /// Estimates of the kept parameters only, from y - u.
  Eigen::VectorXd estimate_kept(const Eigen::VectorXd& y_minus_u) const {
    return reduced.solve(y_minus_u);
  }
  /// The exact expected error of every estimate for the true values x (NaN where not
  /// estimated): E x^ - x = G_K M_O x_O for the kept ones.
  Eigen::VectorXd program_bias(const Eigen::VectorXd& x) const;
};

/// The values of the fixed angles: from `fix`, else from the program file; an InputError
/// when one has none, or the two disagree.
std::map<std::string, double> fixed_angle_values(const symbolic::Model& model,
                                                 const Program& program,
                                                 const std::map<std::string, double>& fix);

/// Parameter indices named by `names` (parameters or groups); InputError for others.
std::vector<std::size_t> parameter_indices(const symbolic::Model& model,
                                           const std::vector<std::string>& names,
                                           const std::string& option);

/// Builds the estimator; `model` must outlive it. `repeat` gives the measurements each
/// position averages.
Estimator make_estimator(const symbolic::Model& model, const std::vector<Position>& positions,
                         const std::vector<double>& repeat,
                         const std::map<std::string, double>& fixed_deg,
                         const EstimatorOptions& options);

/// A constant expression (in the model's constants) at the given values.
double evaluate_constant_expression(const GiNaC::ex& e, const symbolic::Model& model,
                                    const std::map<std::string, double>& constants);

}  // namespace harmonid::numeric
