// The affine split of each measurement channel (seed paper, eq. (1) multiplied out):
//     I_c = sum_p h_{c,p} x_p + u_c,
// with every regressor h_{c,p} and the known term u_c in harmonic normal form over all
// angles (program and fixed alike; a fixed angle is folded into coefficients later).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "symbolic/harmonics.h"
#include "symbolic/model.h"

namespace harmonid::symbolic {

struct ChannelRegressors {
  std::vector<GiNaC::ex> regressor;  ///< h_{c,p}, per parameter (expanded)
  GiNaC::ex known;                   ///< u_c
  std::vector<TrigPoly> form;        ///< normal form of each h_{c,p}
  TrigPoly known_form;
};

struct Regressors {
  std::vector<GiNaC::ex> angles;        ///< the angle symbols, in declaration order
  std::vector<std::string> angle_names;
  std::vector<ChannelRegressors> channels;
};

/// Splits every channel and builds the normal forms. Throws InputError naming
/// `measurements.<channel>` when a parameter enters non-linearly or a regressor is not a
/// trigonometric polynomial in the angles.
/// Before multiplying a channel out, bounds the harmonic each angle can reach and the
/// number of terms, so that (sin(t1) + cos(t2))^200 is an error and not an hour's work.
Regressors extract_regressors(const Model& model, const Limits& limits);

/// The same with the limits the model was loaded with.
Regressors extract_regressors(const Model& model);

}  // namespace harmonid::symbolic
