// Fast numeric evaluation of the regressors from the harmonic normal form:
//     h_{c,p}(t) = sum_K c_K prod_j phi_{K_j}(t_j)
// with the coefficients c_K evaluated once at the constants' values, and per position one
// table of cos(k t_j), sin(k t_j) per program angle (a recurrence, no GiNaC in the loop).
// This is the one bridge from the symbolic layer to numbers.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "symbolic/analysis.h"
#include "symbolic/problem.h"

namespace harmonid::numeric {

/// Program angles of one position, in radians, in Problem::program order.
using Position = std::vector<double>;

class Evaluator {
 public:
  /// `constants` gives every constant's value; `free_fixed_deg` a value (degrees) for each
  /// fixed angle the problem leaves symbolic.
  Evaluator(const symbolic::Problem& p, const std::map<std::string, double>& constants,
            const std::map<std::string, double>& free_fixed_deg = {});
  /// The same with exact values: `constant_values` maps every constant's symbol to a number,
  /// `fixed_values` gives each fixed angle the problem leaves symbolic its exact value (so
  /// that a point placed exactly on a condition makes the vanishing coefficients exactly 0).
  Evaluator(const symbolic::Problem& p, const GiNaC::exmap& constant_values,
            const std::map<std::size_t, symbolic::AngleValue>& fixed_values);

  std::size_t channels() const { return channels_; }
  std::size_t parameters() const { return parameters_; }
  std::size_t angles() const { return kmax_.size(); }

  /// h_{c,p} at one position: a channels x parameters matrix. A mounting copy of a channel
  /// (symbolic::Channel::mounting) measures only at positions that give the discrete angle
  /// its value; its row (and known term) is zero elsewhere.
  Eigen::MatrixXd regressors(const Position& t) const;
  /// The known terms u_c at one position.
  Eigen::VectorXd known(const Position& t) const;
  /// The stacked regressor matrix of a program: rows (position, channel). With `bound`, also
  /// a bound on the absolute error of every entry (same shape): the rounding of the
  /// coefficients (their magnitudes, value_and_magnitude), of the basis tables and of the
  /// sums. An entry within its bound is 0.
  Eigen::MatrixXd matrix(const std::vector<Position>& positions, Eigen::MatrixXd* bound = nullptr) const;

  /// One coefficient c_K of h_{c,p} as evaluated (parameter == parameters() for the known
  /// term u_c), K over the program angles: together, the numeric coefficient matrix C.
  struct Coefficient {
    std::vector<int> key;
    std::size_t channel = 0;
    std::size_t parameter = 0;
    double value = 0;
    double bound = 0;  ///< on its absolute error
  };
  std::vector<Coefficient> coefficients() const;

  /// The largest loss of relative accuracy in evaluating a coefficient: the sum of the
  /// absolute values of its terms over its value (1 - cos A near A = 0 cancels). Comparisons
  /// of evaluated regressors with exact results scale their tolerance by it.
  double cancellation() const { return cancellation_; }


 private:
  struct Term {
    std::vector<int> key;
    std::size_t channel;
    std::size_t parameter;  // == parameters_ for a known term
    double coefficient;
    double bound;           // on the coefficient's absolute error
  };
  std::size_t channels_ = 0, parameters_ = 0;
  std::vector<int> kmax_;
  int kmax_total_ = 0;
  double cancellation_ = 1;
  std::vector<Term> terms_;
  // A model with a discrete angle: its index in the position and, per channel, the value
  // index of the copy (none for a channel that measures everywhere). A copy's row is zero
  // at a position that gives the angle another value.
  const symbolic::Angle* discrete_ = nullptr;
  std::size_t discrete_index_ = 0;
  std::vector<std::optional<std::size_t>> copy_value_;

  void tables(const Position& t, std::vector<std::vector<double>>& tab) const;
  void accumulate(const Position& t, Eigen::Ref<Eigen::MatrixXd> h, Eigen::Ref<Eigen::VectorXd> u,
                  Eigen::MatrixXd* bound = nullptr, Eigen::Index row = 0) const;
};

/// The value of an expression in the constants at `values` (every constant's symbol, and
/// any fixed angle's, mapped to a number), in doubles. A pole (1/(K - 2) at K = 2), 0^0, a
/// value that is not real or beyond a double is an InputError naming `file` and its
/// constants. Evaluated by walking the expression, not by GiNaC's substitution.
double value_at(const GiNaC::ex& e, const GiNaC::exmap& values, const std::string& file);

/// value_at, and the magnitude: the same expression with every sum replaced by the sum of
/// the absolute values of its terms (and sin, cos given the argument's magnitude), which
/// bounds the rounding error of the value.
std::pair<double, double> value_and_magnitude(const GiNaC::ex& e, const GiNaC::exmap& values,
                                              const std::string& file);

/// Whether a factor of the constants vanishes at their values (`values` maps every constant's
/// symbol to its number), to rounding: its value is below 1e-9 of the sum of the absolute
/// values of its terms.
bool vanishes(const GiNaC::ex& factor, const GiNaC::exmap& values);

/// The conditions of `a` (indices into degenerate_when) whose factor vanishes at `constants`:
/// there the generic rank of the analysis does not hold.
std::vector<std::size_t> vanishing_conditions(const symbolic::Analysis& a,
                                              const std::map<std::string, double>& constants);

/// Degrees to radians.
inline double radians(double deg) { return deg * 3.14159265358979323846 / 180.0; }

}  // namespace harmonid::numeric
