// True parameter values for a simulation (`harmonid simulate --truth T.yaml`): a YAML
// mapping of parameter names to numbers,
//     w0: 0.5          # in the model's units
//     gP: -1.5e-3
//     w: [0.5, 0.2, -0.3, 0.1, 0.05]   # a group: one value per member, in order
// A value is a number or an expression without names (`30/3600*deg`, `pi/2000`). A
// parameter the file does not name is 0, and is listed as defaulted. Unknown names, values
// that are not numbers, a group of the wrong length and a parameter given twice are
// InputErrors naming the file, the key and the line and column.
#pragma once

#include <string>
#include <vector>

#include "symbolic/model.h"

namespace harmonid::numeric {

struct Truth {
  std::string file;
  std::vector<double> values;  ///< per parameter, model order
  std::vector<bool> given;     ///< per parameter: named in the file

  /// The parameters the file leaves out (taken as 0), in model order.
  std::vector<std::string> defaulted(const symbolic::Model& m) const;
};

/// The truth file that belongs to a model file: truth/NAME.yaml beside it
/// (models/truth/dtg-horizontal-stand.yaml for the shipped seed); empty when there is none.
std::string truth_file_beside(const std::string& model_file);

/// Reads a truth file for `model`.
Truth read_truth_file(const std::string& path, const symbolic::Model& model);
/// The same from text; `file` is the name used in messages.
Truth parse_truth(const std::string& text, const std::string& file, const symbolic::Model& model);

}  // namespace harmonid::numeric
