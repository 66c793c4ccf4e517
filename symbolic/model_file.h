// Model files (YAML): the format of docs/model-format.md, loaded into a Model.
//
// Every error is an InputError naming the file, the key path (0-based indices, e.g.
// `definitions.Hg[1][2]`) and, where the YAML parser knows it, the line and column.
// Loading also checks that each measurement is a scalar, affine in the parameters, with
// regressors that are trigonometric polynomials in the angles.
#pragma once

#include <string>

#include "symbolic/expression.h"
#include "symbolic/model.h"

namespace harmonid::symbolic {

/// Loads and checks the model file at `path`.
Model load_model_file(const std::string& path, const Limits& limits = {});

/// The model file that `model` names: a path to a regular file as it is, or else the name
/// of a shipped model (letters, digits, '_' and '-'), `models_dir`/NAME.yaml. Throws
/// InputError (place: `model`) when neither is found.
std::string resolve_model_file(const std::string& model, const std::string& models_dir);

/// Loads a model from YAML text; `file` is the name used in messages.
Model load_model_text(const std::string& text, const std::string& file,
                      const Limits& limits = {});

}  // namespace harmonid::symbolic
