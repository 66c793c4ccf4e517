// The plural rules of the report languages, for every sentence that carries a count (used by
// every layer that words a result; reports/language.h holds the nouns of both languages).
//   English: one (n = 1), other.
//   Russian: one (n mod 10 = 1, n mod 100 != 11: 1, 21, 101), few (n mod 10 in 2..4, n mod 100
//            not in 12..14: 2-4, 22-24), many (the rest: 0, 5-20, 25-30, 111). The form after a
//            numeral in the nominative (and inanimate accusative): 1 значение, 2 значения,
//            5 значений, 21 значение.
//   Russian numerals one to ten in words, in the case the sentence governs and the noun's
//   gender: "три значения", "не менее трёх значений", "при двух значениях", "одну функцию".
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

enum class RussianCase { Nominative, Accusative, Genitive, Prepositional, Instrumental };
enum class RussianGender { Masculine, Feminine, Neuter };

/// n from 1 to 10 in Russian words, in case `c` and, for one and two, gender `g`; any
/// other n in digits. The accusative is that of an inanimate noun: "одну", "две", "три".
/// After a numeral in the nominative or accusative the noun takes the form of
/// russian_plural(n) ("две функции", "пять функций"); in the other cases its plural in that
/// case ("трёх значений", "при двух значениях"), the singular after one.
inline std::string russian_number(unsigned long long n, RussianCase c, RussianGender g) {
  if (n == 0 || n > 10) return std::to_string(n);
  const bool f = g == RussianGender::Feminine, m = g == RussianGender::Masculine;
  switch (c) {
    case RussianCase::Nominative:
    case RussianCase::Accusative: {
      if (n == 1) return f ? (c == RussianCase::Accusative ? "одну" : "одна") : m ? "один" : "одно";
      if (n == 2) return f ? "две" : "два";
      static const char* w[] = {"три", "четыре", "пять", "шесть", "семь", "восемь", "девять", "десять"};
      return w[n - 3];
    }
    case RussianCase::Genitive:
    case RussianCase::Prepositional: {
      if (n == 1) return c == RussianCase::Genitive ? (f ? "одной" : "одного") : (f ? "одной" : "одном");
      static const char* w[] = {"двух", "трёх", "четырёх", "пяти", "шести", "семи", "восьми", "девяти", "десяти"};
      return w[n - 2];
    }
    case RussianCase::Instrumental: {
      if (n == 1) return f ? "одной" : "одним";
      static const char* w[] = {"двумя", "тремя", "четырьмя", "пятью", "шестью", "семью", "восемью", "девятью", "десятью"};
      return w[n - 2];
    }
  }
  return std::to_string(n);
}

}  // namespace harmonid
