// The field of the coefficients: angles that hide inside the constants.
//
// The coefficients of the harmonic normal form are expressions in the constants. A constant
// that enters through sin, cos or tan (a tilt eps of the stand, the angle beta of an input
// axis in a plane, the latitude phi) is an angle of the geometry, and the algebra must know
// cos(eps)^2 + sin(eps)^2 = 1, or a rank is overestimated. Each such constant c is replaced,
// inside the trigonometric functions, by the half-angle tangent of its base angle b = c/d
// (d the least common denominator of c's multiples in the arguments):
//     w = tan(b/2),  cos b = (1 - w^2)/(1 + w^2),  sin b = 2 w/(1 + w^2)        (Weierstrass)
// which maps the trigonometric polynomials in b one-to-one onto rational functions of w, so a
// coefficient is zero exactly when its image is. An angle given by a number without a closed
// form (cos(34.25 deg): a fixed angle's value, or a tilt written as a number) becomes the
// tangent t of its half in the same way, and the algebra treats t as transcendental; that is
// exact unless a polynomial in t with rational coefficients vanishes at the value, which the
// analysis rules out at high precision (check_numeric_atoms). Angles whose ratio is rational
// share one base (10 deg and 25 deg are multiples of 5 deg), so their relations are exact.
//
// Anything else in which a constant hides (cos(K*eps), sqrt(K), exp(K)) stays an opaque
// quantity that the algebra treats as independent of the constants; the analysis says that
// its verdict is then not exact.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "symbolic/model.h"

namespace harmonid::symbolic {

/// A base angle and the half-angle tangent that stands for it.
struct CircleAtom {
  std::optional<std::size_t> constant;  ///< the constant c of b = c/divisor; none: a number
  int divisor = 1;
  GiNaC::ex angle;                      ///< b as an expression: eps, beta/2, 137/720*Pi
  GiNaC::numeric turns;                 ///< for a number: b/pi (rational)
  GiNaC::realsymbol tangent;            ///< tan(b/2)
  std::string name;                     ///< for messages: the constant's name, or the degrees
};

class CoefficientField {
 public:
  /// Registers every angle that `e` holds inside sin, cos and tan. Call it for every
  /// coefficient, then finalize() before any conversion.
  void collect(const GiNaC::ex& e, const Model& model);
  /// Registers a number of degrees (a fixed angle's value) as an angle to keep exact.
  void collect_degrees(const GiNaC::numeric& degrees);
  /// Chooses the base angles and their tangents.
  void finalize(const Model& model);

  const std::vector<CircleAtom>& atoms() const { return atoms_; }
  bool empty() const { return atoms_.empty(); }
  /// Subexpressions left opaque (printed in the model's syntax), in the order met.
  const std::vector<std::string>& opaque() const { return opaque_; }

  /// The image of `e` with every registered angle written through its tangent (not yet
  /// normalized). Parts that are not registered are left as they are.
  GiNaC::ex to_field(const GiNaC::ex& e) const;
  /// Whether `e` holds anything to_field would rewrite.
  bool touches(const GiNaC::ex& e) const;

 private:
  struct Argument {
    std::vector<std::pair<std::size_t, GiNaC::numeric>> multiples;  ///< constant, coefficient
    GiNaC::ex rest;  ///< the part free of the constants
  };
  bool split(const GiNaC::ex& arg, const Model& model, Argument& out) const;
  void collect_rest(const GiNaC::ex& rest);
  // cos and sin of an argument, through the tangents.
  std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& arg) const;
  std::pair<GiNaC::ex, GiNaC::ex> power_of(std::size_t atom, long k) const;

  // The same tangent for the same base angle when finalize() runs again (a problem derived
  // from another one keeps its symbols).
  GiNaC::realsymbol symbol(const std::string& name);

  const Model* model_ = nullptr;
  std::map<std::string, GiNaC::realsymbol> symbols_;
  std::map<std::size_t, std::vector<GiNaC::numeric>> constant_multiples_;
  std::vector<GiNaC::numeric> turns_;  ///< numbers met, as multiples of pi
  std::vector<std::string> opaque_;
  std::vector<CircleAtom> atoms_;
  std::map<std::size_t, std::size_t> atom_of_constant_;
  mutable std::map<std::pair<std::size_t, long>, std::pair<GiNaC::ex, GiNaC::ex>> powers_;
};

/// cos(k b), sin(k b) as rational functions of w = tan(b/2), k >= 0, in lowest terms.
std::pair<GiNaC::ex, GiNaC::ex> tangent_harmonic(long k, const GiNaC::ex& w);

}  // namespace harmonid::symbolic
