// The words of the reports, in English and in Russian (the field's own terms, as in the
// seed paper: идентифицируемость, модулируется углом, критерий частотного разделения, ...).
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <utility>

namespace harmonid::reports {

enum class Lang { En, Ru };

/// "en" or "ru"; throws InputError otherwise.
Lang parse_lang(const std::string& s);

/// The phrase for `key` in `lang`. Phrases may hold fmt-style {} placeholders.
const std::string& tr(Lang lang, const std::string& key);

/// The phrase for `key` in `lang` with its placeholders filled in.
template <class... Args>
std::string say(Lang lang, const std::string& key, Args&&... args) {
  return fmt::format(fmt::runtime(tr(lang, key)), std::forward<Args>(args)...);
}

/// The form of the noun (or noun phrase) `key` that agrees with the count n, by the plural
/// rules of symbolic/plural.h: noun(En, "block", 1) = "block", noun(Ru, "block", 2) = "блока",
/// noun(Ru, "block", 5) = "блоков", noun(Ru, "block", 21) = "блок". Keys whose name ends in
/// a case (".gen", ".acc", ".prep") hold the Russian forms that case takes after a numeral
/// ("не менее 1 различного значения", "при 2 значениях").
const std::string& noun(Lang lang, const std::string& key, unsigned long long n);

/// The count and its noun: "1 block", "3 blocks", "21 блок", "5 блоков". With `words`,
/// small counts are written out (English one to nine, Russian one to ten), in Russian in the
/// noun's gender and in the case its key names (".gen": "не менее трёх различных значений",
/// ".prep": "при двух значениях", ".acc": "одну функцию"; no suffix: the nominative, "два
/// блока", "одно значение", "две комбинации"); for running text, where a journal writes
/// small numbers that count things in words.
std::string count(Lang lang, const std::string& key, unsigned long long n, bool words = false);

/// A list's label: the singular for one item, the plural otherwise ("parameter wX",
/// "parameters wX, wZ"; "параметр", "параметры").
const std::string& label(Lang lang, const std::string& key, std::size_t items);

/// Numbers as the language writes them, in TeX that fmt or degrees_text produced: English
/// unchanged; Russian with the decimal comma, "0.01" -> "0{,}01" (the braces keep TeX from
/// spacing it as punctuation in math; in text they are invisible). Only digits on both sides
/// of a point make a number, so names and sentences are left alone.
std::string decimal_comma(Lang lang, const std::string& tex);

/// The same for running text or a table cell that may hold numbers in exponent notation:
/// in Russian "1.5e-07" becomes "$1{,}5\cdot 10^{-7}$" (with `math`, without the dollars,
/// for text already inside math); English unchanged.
std::string numbers_tex(Lang lang, const std::string& tex, bool math = false);

/// The separator of a list of numbers in math, where a line may break: ",\ " in English;
/// ";\ " in Russian, where the comma is the decimal sign.
const char* number_separator(Lang lang);

}  // namespace harmonid::reports
