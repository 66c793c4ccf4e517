#include "reports/language.h"

#include <catch2/catch.hpp>

namespace HARMONID_TEST_UNIT {

using namespace harmonid::reports;

TEST_CASE("nouns agree with their counts in both languages", "[reports][language]") {
  const std::pair<unsigned long long, const char*> ru[] = {
      {0, "0 блоков"},   {1, "1 блок"},    {2, "2 блока"},    {5, "5 блоков"},     {11, "11 блоков"},
      {21, "21 блок"},   {22, "22 блока"}, {25, "25 блоков"}, {101, "101 блок"}, {111, "111 блоков"}};
  for (const auto& [n, text] : ru) CHECK(count(Lang::Ru, "block", n) == text);
  const std::pair<unsigned long long, const char*> en[] = {
      {0, "0 blocks"},   {1, "1 block"},    {2, "2 blocks"},   {5, "5 blocks"},     {11, "11 blocks"},
      {21, "21 blocks"}, {22, "22 blocks"}, {25, "25 blocks"}, {101, "101 blocks"}, {111, "111 blocks"}};
  for (const auto& [n, text] : en) CHECK(count(Lang::En, "block", n) == text);
  // Cases after prepositions: "не менее 1 различного значения", "при 2 значениях".
  CHECK(noun(Lang::Ru, "distinct value.gen", 1) == "различного значения");
  CHECK(noun(Lang::Ru, "distinct value.gen", 21) == "различного значения");
  CHECK(noun(Lang::Ru, "distinct value.gen", 3) == "различных значений");
  CHECK(noun(Lang::Ru, "distinct value.gen", 11) == "различных значений");
  CHECK(noun(Lang::Ru, "value.prep", 1) == "значении");
  CHECK(noun(Lang::Ru, "value.prep", 2) == "значениях");
  CHECK(noun(Lang::Ru, "function.acc", 1) == "линейно независимую функцию");
  CHECK(noun(Lang::Ru, "function.acc", 3) == "линейно независимые функции");
  CHECK(noun(Lang::Ru, "function.acc", 5) == "линейно независимых функций");
  CHECK(noun(Lang::En, "is identifiable", 1) == "is");
  CHECK(noun(Lang::Ru, "is identifiable", 8) == "идентифицируемы");
  CHECK(noun(Lang::Ru, "is identifiable", 21) == "идентифицируем");
}

TEST_CASE("small counts in words, in the noun's gender", "[reports][language]") {
  CHECK(count(Lang::Ru, "block", 2, true) == "два блока");
  CHECK(count(Lang::Ru, "block", 5, true) == "пять блоков");
  CHECK(count(Lang::Ru, "block", 1, true) == "один блок");
  CHECK(count(Lang::Ru, "position", 1, true) == "одно положение");
  CHECK(count(Lang::Ru, "combination", 2, true) == "две комбинации");
  CHECK(count(Lang::Ru, "block", 10, true) == "десять блоков");
  CHECK(count(Lang::Ru, "block", 12, true) == "12 блоков");
  CHECK(count(Lang::En, "block", 10, true) == "10 blocks");
  // The numeral takes the case of the noun's key.
  CHECK(count(Lang::Ru, "distinct value.gen", 3, true) == "трёх различных значений");
  CHECK(count(Lang::Ru, "distinct value.gen", 1, true) == "одного различного значения");
  CHECK(count(Lang::Ru, "value.prep", 2, true) == "двух значениях");
  CHECK(count(Lang::Ru, "value.prep", 1, true) == "одном значении");
  CHECK(count(Lang::Ru, "function.acc", 3, true) == "три линейно независимые функции");
  CHECK(count(Lang::Ru, "function.acc", 1, true) == "одну линейно независимую функцию");
  CHECK(count(Lang::Ru, "function.acc", 5, true) == "пять линейно независимых функций");
  CHECK(count(Lang::Ru, "random start.gen", 1, true) == "одной случайной начальной программы");
  CHECK(count(Lang::Ru, "support point.acc", 4, true) == "четыре точки спектра плана");
  CHECK(count(Lang::En, "block", 2, true) == "two blocks");
  CHECK(count(Lang::En, "block", 1, true) == "one block");
  CHECK(label(Lang::Ru, "parameters", 1) == "параметр");
  CHECK(label(Lang::Ru, "parameters", 3) == "параметры");
  CHECK(label(Lang::En, "parameters", 2) == "parameters");
  CHECK_THROWS(noun(Lang::En, "no such noun", 1));
}

TEST_CASE("numbers with the decimal comma in Russian", "[reports][language]") {
  CHECK(decimal_comma(Lang::Ru, "0.01") == "0{,}01");
  CHECK(decimal_comma(Lang::Ru, "\\{0.00,\\ 120.50\\}") == "\\{0{,}00,\\ 120{,}50\\}");
  CHECK(decimal_comma(Lang::Ru, "v1.2 and 3, 4.") == "v1.2 and 3, 4.");  // names and sentences stay
  CHECK(decimal_comma(Lang::En, "0.01") == "0.01");
  CHECK(numbers_tex(Lang::Ru, "max = 1.5e-07, cond 3e+03") ==
        "max = $1{,}5\\cdot 10^{-7}$, cond $3\\cdot 10^{3}$");
  CHECK(numbers_tex(Lang::Ru, "\\sigma = 2.5e-05", true) == "\\sigma = 2{,}5\\cdot 10^{-5}");
  CHECK(numbers_tex(Lang::Ru, "the 2x2 grid, x1e3") == "the 2x2 grid, x1e3");
  CHECK(numbers_tex(Lang::En, "1.5e-07") == "1.5e-07");
  // A number begins after anything but a letter, digit, '_', '.' or backslash; its exponent
  // loses its leading zeros but keeps one digit.
  CHECK(decimal_comma(Lang::Ru, "1.5.2 (2.25) x_1.5 \\1.5 -3.75") == "1{,}5.2 (2{,}25) x_1.5 \\1.5 -3{,}75");
  CHECK(decimal_comma(Lang::Ru, "12.") == "12.");
  CHECK(numbers_tex(Lang::Ru, "1e+00; 2.50e-10, 7e") == "$1\\cdot 10^{0}$; $2{,}50\\cdot 10^{-10}$, 7e");
  CHECK(numbers_tex(Lang::Ru, "0.5") == "0{,}5");
  CHECK(std::string(number_separator(Lang::Ru)) == ";\\allowbreak\\ ");
  CHECK(std::string(number_separator(Lang::En)) == ",\\allowbreak\\ ");
}

}  // namespace HARMONID_TEST_UNIT
