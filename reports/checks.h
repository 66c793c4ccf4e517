// The numeric checks (numeric/checks.h), rendered: each check's name and the sentence of
// its figures, made per language from its kind and figures (not translated from English),
// in plain text (the analysis text, JSON's `detail`) or in TeX (the report's section
// "Numeric verification"); and the JSON of a check with its figures as numbers.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "numeric/checks.h"
#include "reports/language.h"

namespace harmonid::reports {

/// How a check is written: the language, and for TeX how a name or a factor (as the model
/// writes it) is typeset, "$\alpha_1$" (with its dollars); empty: plain text.
struct CheckStyle {
  Lang lang = Lang::En;
  std::function<std::string(const std::string&)> tex;
};

/// "generic_rank", "condition", ...: the kind's name in JSON.
const char* check_kind_name(numeric::CheckKind kind);

/// "generic rank", "condition K-1", "ранг в общем положении", ...
std::string check_name(const numeric::Check& c, const CheckStyle& style = {});

/// The sentence of the figures: "SVD rank 8 of 40 random positions (symbolic 8), ...".
std::string check_detail(const numeric::Check& c, const CheckStyle& style = {});

/// The check's JSON: name, kind, passed, outcome, undecided, detail (the English sentence)
/// and figures (numbers as numbers; names, factors and sizes as they are).
nlohmann::json check_json(const numeric::Check& c);

}  // namespace harmonid::reports
