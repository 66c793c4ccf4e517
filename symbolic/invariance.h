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

#include <string>
#include <vector>

#include "symbolic/identifiability.h"

namespace harmonid::symbolic {

struct Invariance {
  std::size_t angle = 0;
  bool generic = false;            ///< interest already identifiable for generic values
  std::vector<AngleValue> values;  ///< confirmed, in increasing degrees in [0, 360)
  std::vector<std::string> notes;  ///< candidates that could not be confirmed exactly
};

std::vector<Invariance> invariance(const Problem& p, const CoefficientMatrix& c,
                                   const Identifiability& id);

/// Whether every parameter of interest is identifiable.
bool interest_identifiable(const Problem& p, const Identifiability& id);

}  // namespace harmonid::symbolic
