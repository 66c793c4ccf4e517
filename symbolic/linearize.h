// First-order Taylor expansion in the parameters x about x = 0 (how eq. (1) of the seed
// paper arises from the kinematics of the stand):
//     f(x) = f(0) + sum_p  df/dx_p(0) x_p  +  O(|x|^2).
// It is computed as one pass of forward-mode differentiation over the expression's DAG
// (a first-order jet (f0, df0) per node, memoized on shared subexpressions), so a product
// of eight rotation matrices costs a few thousand node visits instead of the expansion of
// the product. Each jet's parts are expanded as they are built.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <stdexcept>
#include <vector>

namespace harmonid::symbolic {

/// f0 + sum_p coefficients[p] * x_p.
struct Linearization {
  GiNaC::ex known;                      ///< f(0)
  std::vector<GiNaC::ex> coefficients;  ///< df/dx_p at 0, one per parameter

  GiNaC::ex expression(const std::vector<GiNaC::ex>& parameters) const;
};

/// An expression that has no first-order expansion at zero (sqrt(x) or 1/x at x = 0, a
/// parameter in an exponent); `offending()` is the subexpression.
class NotLinearizable : public std::runtime_error {
 public:
  NotLinearizable(const std::string& what, GiNaC::ex offending)
      : std::runtime_error(what), offending_(std::move(offending)) {}
  const GiNaC::ex& offending() const { return offending_; }

 private:
  GiNaC::ex offending_;
};

/// The first-order expansion of `e` in `parameters` (symbols) about zero.
Linearization linearize(const GiNaC::ex& e, const std::vector<GiNaC::ex>& parameters);

/// Values of symbols for numeric evaluation.
using SymbolValues = std::map<GiNaC::ex, double, GiNaC::ex_is_less>;

/// Evaluates `e` in floating point, memoized on shared subexpressions (fast on DAGs whose
/// tree form is huge). Throws std::domain_error for a symbol without a value or a function
/// it does not know.
double evaluate_double(const GiNaC::ex& e, const SymbolValues& values);

/// `e` compiled for evaluation at many values of its symbols: its DAG as a list of
/// operations, each shared subexpression once, evaluated without GiNaC. The arithmetic is
/// evaluate_double's (sums and products of the operands in sum_in_order's and
/// product_in_order's order), so the two give the same bits.
class CompiledExpression {
 public:
  /// Throws std::domain_error as evaluate_double does: a symbol not among `symbols`, a
  /// function it does not know.
  CompiledExpression(const GiNaC::ex& e, const std::vector<GiNaC::ex>& symbols);
  /// The value at `values`, one per symbol in the constructor's order.
  double operator()(const std::vector<double>& values) const;

 private:
  enum class Op { number, symbol, copy, add, mul, power, sin, cos, tan, exp, abs };
  struct Node {
    Op op;
    double value;       // number
    std::size_t slot;   // symbol
    std::size_t first;  // add, mul, power: the first operand in operands_; copy and functions: the operand's node
    std::size_t count;  // add, mul, power: the number of operands
  };
  std::size_t push(const Node& n);
  std::vector<Node> nodes_;
  std::vector<std::size_t> operands_;
  std::size_t widest_ = 0;
};

}  // namespace harmonid::symbolic
