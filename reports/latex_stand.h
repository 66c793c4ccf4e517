// The figure of the stand in the report's model section: the kinematic chain from the base
// to the instrument, derived from the model itself. The chain is the definition that is a
// product of rotations rot(axis, angle) in the angles (after expanding factors that are
// themselves such products); each factor is evaluated by the symbolic layer: its angle
// (a stand angle, a discrete mounting, or small parameters only, a stand error), its axis
// at zero angles in the base frame, the instrument's axes (the columns of the chain at zero
// angles), and each channel's input axis, found by re-evaluating the channel with the chain
// replaced by a general matrix: a nominal measurement p^T C-linear in its entries with
// C = v b^T of rank one measures the vector v along the instrument's axis b.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/language.h"
#include "reports/latex_source.h"
#include "symbolic/model.h"

namespace harmonid::reports {

struct StandLink {
  enum class Kind {
    Rotation,  ///< by a stand angle (program or fixed)
    Mounting,  ///< by the discrete angle: a mounting of the instrument
    Small,     ///< by parameters only: a stand or mounting error
    Fixed,     ///< a factor without angles or parameters (a mounting matrix, a fixed turn)
  };
  Kind kind = Kind::Fixed;
  std::string text;                      ///< the factor as written
  std::string angle;                     ///< the angle's LaTeX (Rotation, Mounting, Small)
  std::vector<std::string> angle_names;  ///< the model's angles in it (Rotation, Mounting)
  bool fixed_angle = false;              ///< every angle in it is a fixed angle
  std::string axis;                      ///< the axis as written, LaTeX (a rot factor)
  std::string direction;                 ///< the axis in the base frame at zero angles, LaTeX
  bool written_is_direction = false;     ///< the factors before it leave the axis as written
  bool axis_is_direction = false;        ///< ... and it is written as a literal vector
};

/// A channel's input axis: the instrument's axis it measures along and the base vector.
struct StandInput {
  std::string channel;  ///< the written channel's name
  std::string axis;     ///< "X", "Y", "Z" (or "-X"), else the axis in the instrument's frame, LaTeX
  std::string sensed;   ///< the measured vector: a base vector's LaTeX name, else its value
};

struct StandChain {
  std::string definition;            ///< the chain's name as written (P)
  std::vector<StandLink> links;      ///< from the base to the instrument
  std::vector<std::string> base;     ///< the base frame's vectors, LaTeX "name = value"
  std::vector<std::string> axes;     ///< the instrument's axes X, Y, Z at zero angles, LaTeX
  std::vector<StandInput> inputs;    ///< the channels whose input axis could be derived
};

/// The model's rotation chain, or nothing for a model without one (regressors written
/// directly). `lang` only chooses the separator of vector entries.
std::optional<StandChain> stand_chain(const symbolic::Model& m, const SourceNames& names, Lang lang);

/// The model section's paragraph and TikZ figure of the stand (label fig:stand), or the
/// sentence saying why a model without kinematics has none.
std::string stand_figure_latex(const symbolic::Model& m, const SourceNames& names, Lang lang);

}  // namespace harmonid::reports
