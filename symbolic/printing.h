// Expressions written back in the model language (`pi`, `sqrt`, `a/2`), so that every
// expression harmonid prints can be pasted into a model file.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symbolic/harmonics.h"

namespace harmonid::symbolic {

std::string to_model_syntax(const GiNaC::ex& e);

/// The basis product of `key` over `names`: "1", "sin(alpha1)*cos(2*alpha2)".
std::string harmonic_term(const HarmonicKey& key, const std::vector<std::string>& names);

/// One factor: "1", "sin(alpha1)", "cos(2*alpha2)".
std::string harmonic_name(int h, const std::string& angle);

}  // namespace harmonid::symbolic
