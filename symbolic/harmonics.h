// Harmonic normal form: a trigonometric polynomial in angles t_1..t_m written exactly as
//     f(t) = sum_K  c_K  prod_j phi_{K_j}(t_j),
//     phi_0 = 1,  phi_{+k}(t) = cos(k t),  phi_{-k}(t) = sin(k t)   (k = 1, 2, ...)
// with coefficients c_K free of the angles (expressions in the constants). The product
// basis is linearly independent over the coefficients, so the form is unique: two
// expressions are equal as functions of the angles iff their forms are equal.
//
// The form is built by structural recursion with the product-to-sum identities
//     cos a cos b = (cos(a-b) + cos(a+b))/2,  sin a sin b = (cos(a-b) - cos(a+b))/2,
//     sin a cos b = (sin(a+b) + sin(a-b))/2,
// and sin/cos of an argument  sum_j k_j t_j + c  (integer k_j, c free of the angles) by the
// angle-addition formulas: phase shifts, powers and products of several angles are exact.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "symbolic/expression.h"

namespace harmonid::symbolic {

/// One harmonic index per angle: 0 is 1, +k is cos(k t), -k is sin(k t).
using HarmonicKey = std::vector<int>;

/// Orders 1, sin t, cos t, sin 2t, cos 2t, ... (the paper's H = [1, sin, cos]).
int harmonic_rank(int h);
/// Lexicographic in harmonic_rank, first angle first.
struct HarmonicKeyLess {
  bool operator()(const HarmonicKey& a, const HarmonicKey& b) const;
};

/// A trigonometric polynomial over a fixed list of angle symbols.
struct TrigPoly {
  std::map<HarmonicKey, GiNaC::ex, HarmonicKeyLess> terms;  ///< no zero coefficients

  bool is_zero() const { return terms.empty(); }
};

/// A regressor that is not a trigonometric polynomial: which angle, and the offending
/// subexpression (for messages such as "depends on alpha1 not through sin/cos: alpha1^2").
class NotTrigonometric : public std::runtime_error {
 public:
  NotTrigonometric(const std::string& what, GiNaC::ex offending)
      : std::runtime_error(what), offending_(std::move(offending)) {}
  const GiNaC::ex& offending() const { return offending_; }

 private:
  GiNaC::ex offending_;
};

/// Builds the normal form of `e` over `angles`. Throws NotTrigonometric.
TrigPoly to_trig_poly(const GiNaC::ex& e, const std::vector<GiNaC::ex>& angles,
                      const std::vector<std::string>& angle_names, const Limits& limits = {});

/// The product of two forms (over the same angles).
TrigPoly multiply(const TrigPoly& a, const TrigPoly& b);
/// a + s*b.
void add_scaled(TrigPoly& a, const TrigPoly& b, const GiNaC::ex& s);
/// Expands the coefficients and removes the zero ones.
void canonicalize(TrigPoly& p);
/// The derivative with respect to angle `j`: d/dt cos kt = -k sin kt, d/dt sin kt = k cos kt.
TrigPoly derivative(const TrigPoly& p, std::size_t j);

/// The expression of a basis element phi_h(t).
GiNaC::ex basis_function(int h, const GiNaC::ex& t);
/// The expression prod_j phi_{K_j}(t_j).
GiNaC::ex basis_product(const HarmonicKey& key, const std::vector<GiNaC::ex>& angles);
/// The expression sum_K c_K prod_j phi_{K_j}(t_j).
GiNaC::ex to_expression(const TrigPoly& p, const std::vector<GiNaC::ex>& angles);

/// The mean of phi_K^2 over full turns of every angle: prod_j (K_j == 0 ? 1 : 1/2).
GiNaC::numeric mean_square(const HarmonicKey& key);

/// Splits the angles of a form into two sets: the key over `outer` indices stays a key;
/// the rest is folded into the coefficient as an expression of `inner_angles`.
std::map<HarmonicKey, GiNaC::ex, HarmonicKeyLess> fold(
    const TrigPoly& p, const std::vector<std::size_t>& outer,
    const std::vector<std::size_t>& inner, const std::vector<GiNaC::ex>& angles);

}  // namespace harmonid::symbolic
