// Invariance conditions: the values A0 of a free fixed angle at which every parameter of
// interest becomes identifiable (for the seed, A = 90 and 270 deg: the regressors of the
// stand errors er3 and gP vanish, so the drift no longer shares their directions).
//
// If x_p is unidentifiable for generic A, then rank C_{-p} = rank C there (C_{-p} is C
// without column p); x_p becomes identifiable at A0 only if rank C_{-p}(A0) < rank C, so
// every maximal minor of C_{-p} vanishes at A0, in particular the one found by
// elimination. Its factors in u = tan(A/2) alone give the candidates (plus A = 180 deg,
// u = infinity); each candidate is then confirmed by an exact analysis at A0.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "symbolic/identifiability.h"

namespace harmonid::symbolic {

/// Values of the angle that depend on the constants: the zeros of a factor f(A; k), where
/// every parameter of interest is identifiable (confirmed exactly on the hypersurface f = 0,
/// the constants generic), e.g. K1*cos(B) - K2*sin(B) = 0, tan(B) = K1/K2.
struct InvarianceCondition {
  GiNaC::ex factor;        ///< in the angle and the constants
  GiNaC::ex field_factor;  ///< in the half-angle tangents and the constants
  std::string closed_form; ///< "B = atan2(K1, K2) + k*180 deg", where it is solvable
  std::vector<double> degrees;  ///< its zeros in [0, 360) at the constants' values, each once
  bool at_values = true;   ///< the values of the constants in it were known (degrees may be empty)
};

/// What a confirmed value A0 does besides making the interest identifiable: the two halves
/// of the invariance. The regressors that vanish at A0 (at every position, in every
/// channel) take their parameters out of the measurements, so the estimates are free of
/// them. And an error dA in setting the angle changes each channel's measurement by
///   dy = u'(A0) dA + sum_p h_p'(A0) x_p dA + u''(A0) dA^2 / 2 + O(dA^2 x, dA^3),
/// u the known term and h_p the regressors; where u'(A0) = 0 at every position the setting
/// error enters only at second order: through the products dA x_p with the (small)
/// parameters, and through dA^2.
struct InvarianceEffect {
  std::vector<std::size_t> vanishing;  ///< regressors non-zero for generic A, zero at A0
  struct Channel {
    GiNaC::ex known_slope;         ///< du/dA for generic values, in all the angles
    GiNaC::ex known_slope_at;      ///< du/dA at A0, in the remaining angles
    GiNaC::ex known_curvature_at;  ///< d2u/dA2 at A0
    /// dh_p/dA at A0 for the parameters where it does not vanish, in declaration order.
    std::vector<std::pair<std::size_t, GiNaC::ex>> slopes_at;
  };
  std::vector<Channel> channels;
  /// u'(A0) = 0 in every channel: a setting error enters at second order only.
  bool first_order_free() const;
};

struct Invariance {
  std::size_t angle = 0;
  bool generic = false;            ///< interest already identifiable for generic values
  std::vector<AngleValue> values;  ///< confirmed, in increasing degrees in [0, 360)
  std::vector<InvarianceEffect> effects;  ///< one per value, in the same order
  std::vector<InvarianceCondition> conditions;  ///< values that depend on the constants
  std::vector<Note> notes;  ///< candidates that could not be confirmed exactly
  /// No value exists (every candidate was refuted exactly); false when some could not be
  /// decided.
  bool none_proved = false;

  /// The zeros of every condition at the constants' values, in increasing degrees.
  std::vector<double> degrees_at_constants() const;
};

/// `constants` (name -> value) replaces the constants' written values (--set) for the zeros
/// of the conditions at the constants' values (InvarianceCondition::degrees).
std::vector<Invariance> invariance(const Problem& p, const CoefficientMatrix& c,
                                   const Identifiability& id,
                                   const std::map<std::string, double>& constants = {});

/// The effect of the value `v` of the free fixed angle `angle` (see InvarianceEffect).
InvarianceEffect invariance_effect(const Problem& p, std::size_t angle, const AngleValue& v);

/// Whether every parameter of interest is identifiable.
bool interest_identifiable(const Problem& p, const Identifiability& id);

}  // namespace harmonid::symbolic
