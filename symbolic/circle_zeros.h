// The real zeros of a trigonometric polynomial in one angle with numeric coefficients.
//
// A polynomial f of degree D in u = tan(A/2) (a condition on a fixed angle A with the
// constants at their values, or with rational coefficients) vanishes at A exactly where the
// form f(tan t) cos(t)^D in t = A/2 does; the form is bounded and keeps A = 180 deg, where f
// drops degree, as an ordinary zero. Its zeros of every multiplicity are found, each once.
#pragma once

#include <vector>

namespace harmonid::symbolic {

/// The zeros in [0, 360) deg of f(tan(A/2)), f = sum_k coef[k] u^k, each once whatever its
/// multiplicity, rounded to 1e-9 deg, sorted.
std::vector<double> zeros_degrees(const std::vector<double>& coef);

}  // namespace harmonid::symbolic
