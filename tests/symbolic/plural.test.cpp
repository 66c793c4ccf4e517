#include "symbolic/plural.h"

#include <catch2/catch.hpp>

namespace HARMONID_TEST_UNIT {

using harmonid::Plural;

TEST_CASE("English and Russian plural categories", "[symbolic][plural]") {
  struct Case {
    unsigned long long n;
    Plural en, ru;
  };
  const Case cases[] = {
      {0, Plural::Many, Plural::Many},   {1, Plural::One, Plural::One},     {2, Plural::Many, Plural::Few},
      {4, Plural::Many, Plural::Few},    {5, Plural::Many, Plural::Many},   {11, Plural::Many, Plural::Many},
      {12, Plural::Many, Plural::Many},  {14, Plural::Many, Plural::Many},  {21, Plural::Many, Plural::One},
      {22, Plural::Many, Plural::Few},   {25, Plural::Many, Plural::Many},  {101, Plural::Many, Plural::One},
      {111, Plural::Many, Plural::Many}, {112, Plural::Many, Plural::Many}, {122, Plural::Many, Plural::Few},
      {1001, Plural::Many, Plural::One}};
  for (const Case& c : cases) {
    INFO("n = " << c.n);
    CHECK(harmonid::english_plural(c.n) == c.en);
    CHECK(harmonid::russian_plural(c.n) == c.ru);
  }
  CHECK(harmonid::count_en(1, "value", "values") == "1 value");
  CHECK(harmonid::count_en(0, "value", "values") == "0 values");
  CHECK(harmonid::count_en(21, "value", "values") == "21 values");
  CHECK(harmonid::english_form(1, "is", "are") == "is");
  CHECK(harmonid::english_form(2, "is", "are") == "are");
}

TEST_CASE("Russian numerals in words, by case and gender", "[symbolic][plural]") {
  using harmonid::russian_number;
  using C = harmonid::RussianCase;
  using G = harmonid::RussianGender;
  CHECK(russian_number(1, C::Nominative, G::Masculine) == "один");
  CHECK(russian_number(1, C::Nominative, G::Feminine) == "одна");
  CHECK(russian_number(1, C::Nominative, G::Neuter) == "одно");
  CHECK(russian_number(1, C::Accusative, G::Feminine) == "одну");
  CHECK(russian_number(2, C::Accusative, G::Feminine) == "две");
  CHECK(russian_number(2, C::Nominative, G::Neuter) == "два");
  CHECK(russian_number(3, C::Accusative, G::Feminine) == "три");
  CHECK(russian_number(10, C::Nominative, G::Masculine) == "десять");
  CHECK(russian_number(1, C::Genitive, G::Neuter) == "одного");
  CHECK(russian_number(1, C::Genitive, G::Feminine) == "одной");
  CHECK(russian_number(3, C::Genitive, G::Neuter) == "трёх");
  CHECK(russian_number(7, C::Genitive, G::Neuter) == "семи");
  CHECK(russian_number(1, C::Prepositional, G::Neuter) == "одном");
  CHECK(russian_number(2, C::Prepositional, G::Neuter) == "двух");
  CHECK(russian_number(4, C::Instrumental, G::Feminine) == "четырьмя");
  CHECK(russian_number(1, C::Instrumental, G::Masculine) == "одним");
  CHECK(russian_number(0, C::Nominative, G::Masculine) == "0");
  CHECK(russian_number(11, C::Genitive, G::Neuter) == "11");
}

}  // namespace HARMONID_TEST_UNIT
