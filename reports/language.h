// The words of the reports, in English and in Russian (the field's own terms, as in the
// seed paper: идентифицируемость, модулируется углом, критерий частотного разделения, ...).
#pragma once

#include <string>

namespace harmonid::reports {

enum class Lang { En, Ru };

/// "en" or "ru"; throws InputError otherwise.
Lang parse_lang(const std::string& s);

/// The phrase for `key` in `lang`. Phrases may hold fmt-style {} placeholders.
const std::string& tr(Lang lang, const std::string& key);

/// The name of a numeric check ("generic rank", "condition U_L", ...) in `lang`.
std::string check_name(Lang lang, const std::string& name);

/// The figures of a numeric check (numeric::Check::detail) in `lang`: the phrases of the
/// numeric layer translated, the numbers and names kept; plain text, not yet escaped.
std::string check_detail(Lang lang, const std::string& detail);

}  // namespace harmonid::reports
