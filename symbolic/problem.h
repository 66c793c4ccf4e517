// The model made ready for analysis: regressors in normal form with the values of fixed
// angles substituted where given, and the coefficient matrix
//     C[(c, K), p] = coefficient of prod_j phi_{K_j}(t_j) in h_{c,p}
// over the program angles t. Since the product basis is linearly independent, the
// measurements over the continuum of positions determine exactly the x with C x known:
// the generic rank of the model is rank C (the frequency-separation criterion).
//
// Free fixed angles A enter C through cos(kA), sin(kA); exact work uses the half-angle
// tangent u = tan(A/2), cos A = (1-u^2)/(1+u^2), sin A = 2u/(1+u^2), which maps
// trigonometric polynomials in A one-to-one onto rational functions of u.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "symbolic/coefficient_field.h"
#include "symbolic/harmonics.h"
#include "symbolic/linear_algebra.h"
#include "symbolic/model.h"
#include "symbolic/regressors.h"

namespace harmonid::symbolic {

/// cos(k A0), sin(k A0) for k = 0..max_k, exactly.
struct AngleValue {
  double degrees = 0;
  bool approximated = false;  ///< replaced by a nearby rational point of the unit circle
  std::vector<GiNaC::ex> cos_k, sin_k;
  /// The value as an exact number of degrees, where it is one (from --fix, a program, a
  /// model file); empty for a point placed by its half-angle tangent.
  std::optional<GiNaC::numeric> exact_degrees;
};

/// Exact: the closed form where GiNaC knows one (multiples of 15 and 18 degrees among
/// others), otherwise cos(k r pi), sin(k r pi) kept as such for r = degrees/180 (the degrees
/// as the shortest rational within 1e-9), which the coefficient field writes through the
/// tangent of the half angle. Never approximated.
AngleValue angle_value_degrees(double degrees, int max_k);
/// The point with half-angle tangent u0 (rational), exactly.
AngleValue angle_value_half_tangent(const GiNaC::numeric& u0, int max_k);

struct Problem {
  const Model* model = nullptr;
  Regressors reg;                         ///< forms over all angles, fixed values substituted
  std::vector<std::size_t> program;       ///< indices of program angles
  std::vector<std::size_t> free_fixed;    ///< fixed angles left symbolic
  std::map<std::size_t, AngleValue> fixed;  ///< fixed angles with a value
  std::map<std::size_t, GiNaC::realsymbol> half_tangent;  ///< u for each free fixed angle
  /// Angles inside the coefficients (constants under sin/cos, values without a closed
  /// form) and their half-angle tangents.
  CoefficientField atoms;

  std::size_t parameter_count() const { return model->parameters.size(); }
  /// Every constant symbol, u of each free fixed angle, and the tangent of each atom: the
  /// field's generators.
  std::vector<GiNaC::ex> field_symbols() const;
  /// The field symbols that a condition may solve for: the constants, the free fixed
  /// angles' tangents and the tangents of angles made of constants. The tangents of angles
  /// given by numbers without a closed form (a fixed angle at 20 deg: tan(pi/18)) are
  /// transcendental numbers, fixed, not unknowns.
  std::vector<GiNaC::ex> unknown_symbols() const;
  /// Those numbers' tangents with their exact values (tan(pi/18)), for evaluation.
  GiNaC::exmap number_tangents() const;

  /// A half-angle tangent of the field and the angle it stands for.
  struct CircleVariable {
    GiNaC::ex tangent;
    GiNaC::ex angle;                       ///< A, eps, beta/2, 137/720*Pi
    std::optional<std::size_t> fixed_angle;  ///< a free fixed angle's index
    std::optional<std::size_t> atom;       ///< an index into atoms.atoms()
  };
  /// Every half-angle tangent: the free fixed angles', then the atoms'.
  std::vector<CircleVariable> circle_variables() const;
};

/// Prepares the model; `fix` maps fixed-angle names to degrees. Throws InputError for an
/// unknown or program angle.
Problem prepare(const Model& model, const Regressors& reg,
                const std::map<std::string, double>& fix_degrees);

/// The largest |k| of cos(k t), sin(k t) of angle `j` in the regressors and known terms.
int max_harmonic(const Regressors& reg, std::size_t j);

/// The form with angle `j` given a value (a table of at least its highest harmonic).
void substitute(TrigPoly& p, std::size_t j, const AngleValue& v);

/// The same problem with one more fixed angle given a value (a table of at least
/// max_harmonic entries).
Problem with_fixed_value(const Problem& p, std::size_t angle, const AngleValue& v);

struct CoefficientMatrix {
  std::vector<std::size_t> row_channel;
  std::vector<HarmonicKey> row_key;  ///< over the program angles, in Problem::program order
  ExMatrix trig;   ///< entries in the constants and free fixed angles (for display)
  ExMatrix field;  ///< entries in the constants and half-angle tangents, each row
                   ///< multiplied through by its denominator (a power of 1 + u^2)
  std::vector<GiNaC::ex> row_scale;  ///< that denominator: field row = scale * C row
};

CoefficientMatrix coefficient_matrix(const Problem& p);

/// A rational function of the half-angle tangents back to a trigonometric expression of
/// the fixed angles (numerator and denominator each a trigonometric polynomial).
GiNaC::ex field_to_trig(const GiNaC::ex& e, const Problem& p);

/// A polynomial factor f of the half-angle tangents as a trigonometric polynomial with the
/// same real zeros: f(u) cos(A/2)^deg f, in harmonics of A (even degree) or of A/2 (odd).
GiNaC::ex factor_to_trig(const GiNaC::ex& f, const Problem& p);

/// A vector of rational functions of the half-angle tangents, up to a common non-zero
/// factor, as trigonometric polynomials of the fixed angles (denominators cleared first).
std::vector<GiNaC::ex> vector_to_trig(const std::vector<GiNaC::ex>& v, const Problem& p);

/// The rational value of phi_h(A) in terms of u = tan(A/2).
GiNaC::ex half_tangent_basis(int h, const GiNaC::ex& u);

}  // namespace harmonid::symbolic
