// The plural rules of the report languages, for every sentence that carries a count (used by
// every layer that words a result; reports/language.h holds the nouns of both languages).
//   English: one (n = 1), other.
//   Russian: one (n mod 10 = 1, n mod 100 != 11: 1, 21, 101), few (n mod 10 in 2..4, n mod 100
//            not in 12..14: 2-4, 22-24), many (the rest: 0, 5-20, 25-30, 111). The form after a
//            numeral in the nominative (and inanimate accusative): 1 значение, 2 значения,
//            5 значений, 21 значение.
#pragma once

#include <string>

namespace harmonid {

enum class Plural { One, Few, Many };

inline Plural english_plural(unsigned long long n) { return n == 1 ? Plural::One : Plural::Many; }

inline Plural russian_plural(unsigned long long n) {
  const unsigned long long d = n % 10, h = n % 100;
  if (d == 1 && h != 11) return Plural::One;
  if (d >= 2 && d <= 4 && (h < 12 || h > 14)) return Plural::Few;
  return Plural::Many;
}

/// The English form that agrees with the count n: english_form(1, "value", "values") = "value".
inline std::string english_form(unsigned long long n, const std::string& one, const std::string& other) {
  return english_plural(n) == Plural::One ? one : other;
}

/// "1 direction", "2 directions": the count and the English noun that agrees with it.
inline std::string count_en(unsigned long long n, const std::string& one, const std::string& other) {
  return std::to_string(n) + " " + english_form(n, one, other);
}

}  // namespace harmonid
