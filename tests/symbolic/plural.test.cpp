#include "symbolic/plural.h"

#include <catch2/catch.hpp>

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
