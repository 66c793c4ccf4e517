// A canonical order on expressions, for everything harmonid prints or evaluates term by
// term. GiNaC keeps the operands of a sum or a product in the order of its hash values,
// which derive from addresses (the type information of each class), so that order changes
// from run to run under address-space randomization and between compilers. The order here
// depends only on the structure of an expression, on the values of its numbers, on the
// names of its functions and constants, and on the order in which its symbols were created
// (for a model: the order of declaration in the model file: angles, constants, parameters).
//
// Printed order of a sum (sum_terms): terms of higher degree first (the sum of the exponents
// of the symbols and functions in a term), then lexicographically by their factors (a term
// with an earlier-declared symbol first, a higher power of it first), then by coefficient;
// when that order leads with a negative term and some term is positive, the first positive
// term moves to the front ("1 - cos(A)", not "-cos(A) + 1").
//
// Printed form of a product (product_parts): the rational coefficient, then the factors
// (numbers under roots, constants, symbols and their powers, sums, functions, each group in
// the canonical order), the factors with negative exponents as a denominator. A sum among
// the factors is made primitive with a positive leading term (canonical order), its content
// and sign moved to the coefficient, so that -(a - b)/(c - d) and (b - a)/(c - d), which GiNaC
// may build either way, print the same.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace harmonid::symbolic {

/// A total order (negative, 0, positive as a < b, a == b, a > b structurally) that does not
/// depend on addresses or GiNaC's hash values.
int canonical_compare(const GiNaC::ex& a, const GiNaC::ex& b);

/// Strict weak order for containers whose order reaches the output.
struct CanonicalLess {
  bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const { return canonical_compare(a, b) < 0; }
};

/// The operands of `e` in canonical order (for traversals that report the first hit).
std::vector<GiNaC::ex> ordered_operands(const GiNaC::ex& e);

/// The terms of a sum (`e` itself when it is not a sum) in printed order.
std::vector<GiNaC::ex> sum_terms(const GiNaC::ex& e);

/// One factor base^exponent of a printed product, kept apart: GiNaC would renormalize a
/// power of a sum by its own order ((x - y)^2 may become (y - x)^2).
struct PrintedFactor {
  GiNaC::ex base;
  GiNaC::ex exponent;  ///< 1 for the base alone
};

/// A product split for printing: value = coefficient * prod(numerator) / prod(denominator).
struct ProductParts {
  GiNaC::numeric coefficient = 1;
  std::vector<PrintedFactor> numerator;    ///< factors with positive exponents, printed order
  std::vector<PrintedFactor> denominator;  ///< the others with their exponents negated
};

/// `e` (a product, a power or any single factor) as coefficient, numerator and denominator.
ProductParts product_parts(const GiNaC::ex& e);

/// `e` divided by its rational content and by the sign of its first term in canonical order:
/// the one representative of the polynomials c*e (c a non-zero rational) that GiNaC's
/// factorization, whose normalization follows its own order of the variables, may return.
GiNaC::ex unit_normal(const GiNaC::ex& e);

/// The sum and the product of the values of a sum's or a product's operands, in an order
/// that depends only on the values (increasing magnitude for the sum, which also keeps the
/// rounding error small), so that floating-point evaluation does not follow GiNaC's order
/// of the operands. NaN when a value is NaN.
double sum_in_order(std::vector<double> values);
double product_in_order(std::vector<double> values);
/// The same on n values in place (they are reordered).
double sum_in_order(double* values, std::size_t n);
double product_in_order(double* values, std::size_t n);

}  // namespace harmonid::symbolic
