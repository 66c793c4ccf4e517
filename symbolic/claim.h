// The claims of a model's source: checkable statements of the paper the model comes from
// (docs/model-format.md, "Claims"), as written in the model file's `claims:` list. They are
// data, not results: numeric/claims.h checks each against harmonid's own analysis.
//
// The seed paper's, for example (Yegorov, Al-Hussein 2005):
//  - modulation: "w0 is not modulated by A, alpha1, alpha2" (the text after eq. (3));
//  - block: X2 = [w0, wY, er1, er3, gP] is identified independently of X3 (eq. (3));
//  - invariance: at A = 90 deg the estimates are invariant to the azimuth setting and to
//    er3, gP;
//  - values: three values of alpha1 and six of alpha2 suffice (with A = 90 deg);
//  - program: an optimal program of 18 positions.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace harmonid::symbolic {

struct Claim {
  enum class Kind {
    modulation,  ///< the parameters are modulated by exactly the angles `angles`
    block,       ///< the parameters form an independent block of frequency separation
    invariance,  ///< at angle = value_deg, invariant to `invariant_to`
    values,      ///< `counts` distinct values of `angle` suffice (or are the minimum)
    program,     ///< programs of `positions` positions identify the parameters of interest
  };
  enum class Sense {
    sufficient,  ///< that many values suffice
    minimal,     ///< that many values are the fewest that suffice
  };

  Kind kind = Kind::modulation;
  std::string where;     ///< the source's equation or page, English
  std::string where_ru;  ///< the same in Russian
  std::string note;      ///< a qualification in the source's words (optional)
  std::string note_ru;
  std::map<std::string, double> at;  ///< fixed angles' values (degrees) it is stated for
  int line = 0;  ///< where the claim is written in the file (1-based; 0 unknown)

  std::string name;                     ///< block: the source's name of it (X2), optional
  std::vector<std::size_t> parameters;  ///< modulation, block: indices into Model::parameters
  std::vector<std::size_t> angles;      ///< modulation: the modulating angles (Model::angles)

  std::size_t angle = 0;   ///< invariance: the fixed angle; values: the program angle
  double value_deg = 0;    ///< invariance: its value
  /// invariance: the angles whose setting the estimates do not feel (the fixed angle itself:
  /// the azimuth setting) and the parameters whose regressors vanish there
  std::vector<std::size_t> invariant_angles;
  std::vector<std::size_t> invariant_parameters;

  std::vector<int> counts;  ///< values: the numbers of values (one, or alternatives)
  Sense sense = Sense::sufficient;

  std::size_t positions = 0;  ///< program: the number of positions
};

}  // namespace harmonid::symbolic
