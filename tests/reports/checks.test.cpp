#include "reports/checks.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "fixtures/models.h"
#include "reports/latex_math.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using numeric::Check;
using numeric::CheckFigures;
using numeric::CheckKind;
using reports::CheckStyle;
using reports::Lang;

namespace {

constexpr int kKinds = static_cast<int>(CheckKind::linearization) + 1;

Check make(CheckKind kind, const std::string& name, bool passed, CheckFigures f, bool undecided = false) {
  Check c;
  c.kind = kind;
  c.name = name;
  c.passed = passed;
  c.undecided = undecided;
  c.figures = std::move(f);
  return c;
}

CheckFigures ranks(std::size_t rank, std::size_t symbolic) {
  CheckFigures f;
  f.rank = rank;
  f.symbolic = symbolic;
  return f;
}

numeric::RankSpan span() { return {7.8e-13, 1000, 2, 3}; }

// Every kind, passed, and failed and undecided where the kind can be; figures as
// numeric/checks.cpp sets them.
std::vector<Check> every_kind() {
  std::vector<Check> v;
  {
    CheckFigures f = ranks(8, 8);
    f.positions = 40;
    f.sigma_ratio = 0.1234;
    v.push_back(make(CheckKind::generic_rank, "generic rank", true, f));
    f.rank = 7;
    f.span = span();
    v.push_back(make(CheckKind::generic_rank, "generic rank", false, f, true));
    f.positions = 1;
    f.span.reset();
    v.push_back(make(CheckKind::generic_rank, "generic rank", false, f));
  }
  v.push_back(make(CheckKind::identifiable_parameters, "identifiable parameters", true, {}));
  {
    CheckFigures f;
    f.parameters = {"wX", "gP"};
    v.push_back(make(CheckKind::identifiable_parameters, "identifiable parameters", false, f));
    f.parameters.clear();
    f.near_singular = {"er1"};
    v.push_back(make(CheckKind::identifiable_parameters, "identifiable parameters", false, f, true));
  }
  for (std::size_t n : {0, 1, 2, 5, 21}) {
    CheckFigures f;
    f.count = n;
    f.residual = n == 5 ? 0.25 : 1.5e-17;
    v.push_back(make(CheckKind::null_space, "null space", n != 5, f));
    v.push_back(make(CheckKind::combinations, "identifiable combinations", n != 5, f));
  }
  {
    CheckFigures f = ranks(5, 5);
    f.subject = "K-1";
    f.generic = 7;
    v.push_back(make(CheckKind::condition, "condition K-1", true, f));
    f.rank = 4;
    f.span = span();
    v.push_back(make(CheckKind::condition, "condition K-1", false, f, true));
    f.span.reset();
    v.push_back(make(CheckKind::condition, "condition K-1", false, f));
    v.push_back(make(CheckKind::condition_bisection, "condition K-1", true, f));
    f.rank = 5;
    f.constants = {{"K", 1.0134}, {"L", 0.203}};
    f.rank_at_model = 3;
    v.push_back(make(CheckKind::condition_moved, "condition K-1", true, f));
    CheckFigures u;
    u.subject = "cos(A) + 1";
    v.push_back(make(CheckKind::condition_unplaced, "condition cos(A) + 1", false, u));
  }
  {
    CheckFigures f;
    f.subject = "A";
    f.degrees = 90;
    f.rank = 6;
    v.push_back(make(CheckKind::invariance, "invariance A = 90", true, f));
    f.degrees = 22.5;
    f.rank.reset();
    f.parameters = {"wX"};
    v.push_back(make(CheckKind::invariance, "invariance A = 22.5", false, f));
    f.parameters.clear();
    f.near_singular = {"wX", "wY"};
    v.push_back(make(CheckKind::invariance, "invariance A = 22.5", false, f, true));
    CheckFigures g;
    g.subject = "U_N*cos(A) - U_L";
    g.rank = 6;
    v.push_back(make(CheckKind::invariance_condition, "invariance U_N*cos(A) - U_L", true, g));
    g.rank.reset();
    g.parameters = {"gP"};
    v.push_back(make(CheckKind::invariance_condition, "invariance U_N*cos(A) - U_L", false, g));
    g.parameters.clear();
    g.near_singular = {"gP"};
    v.push_back(make(CheckKind::invariance_condition, "invariance U_N*cos(A) - U_L", false, g, true));
    CheckFigures u;
    u.subject = "U_N*cos(A) - U_L";
    v.push_back(make(CheckKind::invariance_unplaced, "invariance U_N*cos(A) - U_L", true, u));
  }
  {
    CheckFigures f = ranks(6, 6);
    f.sizes = {2, 3};
    f.condition_number = 12.5;
    v.push_back(make(CheckKind::minimal_grid, "minimal grid 2x3", true, f));
    v.push_back(make(CheckKind::grid_witness, "grid witness", true, f));
    f.rank = 5;
    f.span = span();
    v.push_back(make(CheckKind::minimal_grid, "minimal grid 2x3", false, f, true));
    v.push_back(make(CheckKind::grid_witness, "grid witness", false, f, true));
    f.span.reset();
    f.condition_number = 3.2e16;
    v.push_back(make(CheckKind::grid_witness, "grid witness", false, f));
    CheckFigures s = ranks(5, 6);
    s.sizes = {1, 3};
    s.count = 4;
    v.push_back(make(CheckKind::short_grid, "short grid 1x3", true, s));
    s.rank = 6;
    v.push_back(make(CheckKind::short_grid, "short grid 1x3", false, s, true));
    v.push_back(make(CheckKind::short_grid, "short grid 1x3", false, s));
  }
  for (std::size_t n : {1, 2, 5}) {
    CheckFigures f = ranks(n, n + 1);
    f.subject = "alpha1";
    f.count = n;
    f.instead_of = n + 1;
    v.push_back(make(CheckKind::grid_minimum, "grid minimum alpha1", true, f));
    f.rank = n + 1;
    f.span = span();
    v.push_back(make(CheckKind::grid_minimum, "grid minimum alpha1", false, f, true));
  }
  {
    CheckFigures f;
    f.rank = 2;
    f.more = {"p2"};
    f.constants = {{"K", 1.0175}};
    v.push_back(make(CheckKind::special_point, "constants at a special point", true, f));
    f.fewer = {"p0", "p1"};
    v.push_back(make(CheckKind::special_point, "constants at a special point", true, f));
    f.more.clear();
    v.push_back(make(CheckKind::special_point, "constants at a special point", true, f));
  }
  {
    CheckFigures f;
    f.factors = {"K-1"};
    f.rank = 1;
    f.generic = 2;
    f.constants = {{"K", 1.0134}, {"L", 0.3367}};
    v.push_back(make(CheckKind::on_condition, "constants on a condition", true, f));
    f.factors.push_back("L");
    f.rank = 2;
    f.span = span();
    v.push_back(make(CheckKind::on_condition, "constants on a condition", false, f, true));
    f.span.reset();
    v.push_back(make(CheckKind::on_condition, "constants on a condition", false, f));
  }
  {
    CheckFigures f;
    f.difference = 6.9e-17;
    f.rank = 8;
    f.exact = 8;
    f.symbolic = 8;
    v.push_back(make(CheckKind::gramian, "Gramian", true, f));
    f.difference = 0.031;
    v.push_back(make(CheckKind::gramian, "Gramian", false, f));
    f.difference = 1e-16;
    f.rank = 7;
    f.span = span();
    v.push_back(make(CheckKind::gramian, "Gramian", false, f, true));
  }
  {
    CheckFigures f;
    f.positions = 1;
    f.difference = 3.25e-9;
    v.push_back(make(CheckKind::linearization, "linearization", true, f));
    f.positions = 24;
    f.difference = 0.5;
    v.push_back(make(CheckKind::linearization, "linearization", false, f));
  }
  return v;
}

// The checks of real models: the shipped seed, a special point of the constants, and
// constants on a condition.
std::vector<Check> from_models() {
  std::vector<Check> v;
  const auto add = [&v](const symbolic::Model& m) {
    const symbolic::Analysis a = symbolic::analyze(m);
    for (const auto& c : numeric::check_analysis(a, m.constant_values()).checks) v.push_back(c);
  };
  add(symbolic::load_model_file(testing::shipped_model_path("dtg-two-channel")));
  add(symbolic::load_model_text(
      "name: special\nangles:\n  t: {}\nconstants:\n  K: 1\nparameters:\n  p: [p0, p1, p2, p3]\n"
      "measurements:\n  y0: 'p0 + p0*cos(t) + p1*(1 + K*cos(t)) + p2 + p2'\n  y1: '0'\n",
      "special.yaml"));
  add(symbolic::load_model_text(
      "name: on\nangles:\n  t: {}\n  u: {}\nconstants:\n  K: 1\n  L: 1/3\nparameters:\n  p: [p0, p1]\n"
      "measurements:\n  y0: '0 + p0 + p0*sin(1*t)*K + p1 + p1*sin(1*t)'\n  y1: '0'\n",
      "on.yaml"));
  add(symbolic::load_model_text(
      "name: special\nangles:\n  t: {}\n  u: {}\n  A: {fixed: true}\nconstants:\n  K: 1\n"
      "parameters:\n  p: [p0, p1]\nmeasurements:\n  y0: 'p1*(1 + K*cos(A))'\n  y1: 'p0*cos(A)^3 + p0'\n",
      "special.yaml"));
  return v;
}

// TeX as the report typesets names and factors (upright, as any name it has no symbol for).
CheckStyle tex_style(Lang lang) {
  CheckStyle s;
  s.lang = lang;
  s.tex = [](const std::string& t) { return reports::name_math(t); };
  return s;
}

// The text with its math ($...$) and TeX commands (\textless{}) taken out.
std::string words_of_tex(const std::string& tex) {
  std::string out;
  bool math = false;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    if (tex[i] == '$') {
      math = !math;
      continue;
    }
    if (math) continue;
    if (tex[i] == '\\') {
      while (i + 1 < tex.size() && std::isalpha(static_cast<unsigned char>(tex[i + 1]))) ++i;
      continue;
    }
    out += tex[i];
  }
  CHECK_FALSE(math);  // balanced
  return out;
}

// The names a check's figures hold (identifiers, not words).
std::vector<std::string> identifiers(const Check& c) {
  const auto& f = c.figures;
  std::vector<std::string> v = f.parameters;
  for (const auto* l : {&f.near_singular, &f.more, &f.fewer, &f.factors}) v.insert(v.end(), l->begin(), l->end());
  if (!f.subject.empty()) v.push_back(f.subject);
  for (const auto& [n, x] : f.constants) v.push_back(n);
  // Longest first, so that a name inside another goes with it.
  std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  return v;
}

std::string without(std::string s, const std::vector<std::string>& names) {
  for (const auto& n : names)
    for (std::size_t at = s.find(n); at != std::string::npos; at = s.find(n)) s.erase(at, n.size());
  return s;
}

// Plain text with its formulas and the exponents of its numbers (1,5e-17) taken out: the
// math of plain text.
std::string plain_words(std::string s) {
  s = without(s, {"sigma_min/sigma_max", "|M v|/(|M||v|)", "|c.v|/(|c||v|)"});
  for (std::size_t i = 1; i + 1 < s.size(); ++i)
    if (s[i] == 'e' && std::isdigit(static_cast<unsigned char>(s[i - 1])) &&
        (s[i + 1] == '-' || s[i + 1] == '+' || std::isdigit(static_cast<unsigned char>(s[i + 1]))))
      s[i] = ' ';
  return s;
}

std::string latin_letters(const std::string& s) {
  std::string out;
  for (char ch : s)
    if (std::isalpha(static_cast<unsigned char>(ch))) out += ch;
  return out;
}

// The numbers of a sentence, in English plain text or in Russian TeX ("1{,}5\cdot 10^{-7}").
std::vector<double> numbers_in(std::string s) {
  for (std::size_t at = s.find("{,}"); at != std::string::npos; at = s.find("{,}")) s.replace(at, 3, ".");
  for (std::size_t at = s.find("\\cdot 10^{"); at != std::string::npos; at = s.find("\\cdot 10^{")) {
    s.replace(at, 10, "e");
    s.erase(s.find('}', at), 1);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    const bool after_name = i > 0 && (std::isalpha(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
    if (!std::isdigit(ch) || after_name) {
      ++i;
      continue;
    }
    std::size_t used = 0;
    out.push_back(std::stod(s.substr(i), &used));
    i += used;
  }
  return out;
}

void figure_numbers(const nlohmann::json& j, std::vector<double>& out) {
  if (j.is_number()) out.push_back(j.get<double>());
  if (j.is_array() || j.is_object())
    for (const auto& x : j) figure_numbers(x, out);
}

bool printed_as(double printed, double figure) {
  // Two significant digits at least.
  return printed == figure || std::fabs(printed - figure) <= 0.051 * std::fabs(figure);
}

// Every number of the name and sentence is a figure of the JSON, and every figure is in the sentence
// (the sizes of a grid as one "2x3"; a count of nothing may be left out).
void same_numbers(const std::string& sentence, const Check& c) {
  const nlohmann::json j = reports::check_json(c);
  std::vector<double> figures;
  figure_numbers(j.at("figures"), figures);
  // The Russian name of a condition is its equation, "$K - 1 = 0$": that 0 is no figure.
  const std::vector<double> printed = numbers_in(without(without(sentence, identifiers(c)), {" = 0$", " = 0 "}));
  INFO(sentence);
  INFO(j.dump());
  for (double p : printed) {
    bool found = false;
    for (double f : figures) found = found || printed_as(p, f);
    INFO("printed " << p);
    CHECK(found);
  }
  for (std::size_t i = 0; i < figures.size(); ++i) {
    bool found = false;
    for (double p : printed) found = found || printed_as(p, figures[i]);
    // The grid sizes print as "2x3", whose later sizes follow a letter.
    const bool later_size = j.at("figures").contains("sizes") && figures[i] > 0 && !found &&
                            std::find(c.figures.sizes.begin() + 1, c.figures.sizes.end(),
                                      static_cast<int>(figures[i])) != c.figures.sizes.end();
    INFO("figure " << figures[i]);
    CHECK((found || later_size));
  }
}

}  // namespace

TEST_CASE("checks: every kind rendered in English and Russian", "[reports][checks]") {
  std::set<int> kinds;
  const auto all = every_kind();
  for (const Check& c : all) {
    kinds.insert(static_cast<int>(c.kind));
    INFO(reports::check_kind_name(c.kind) << " " << c.name);
    // The English name is the check's identifier.
    CHECK(reports::check_name(c) == c.name);
    const std::string en = reports::check_detail(c);
    CHECK_FALSE(en.empty());
    CHECK(en.find('{') == std::string::npos);
    const std::string ru_tex = reports::check_name(c, tex_style(Lang::Ru)) + " | " +
                               reports::check_detail(c, tex_style(Lang::Ru));
    const std::string ru_plain = reports::check_name(c, {Lang::Ru, {}}) + " | " +
                                 reports::check_detail(c, {Lang::Ru, {}});
    INFO(en);
    INFO(ru_tex);
    INFO(ru_plain);
    // No English word in the Russian: Latin letters only in math and in the model's names.
    CHECK(latin_letters(words_of_tex(ru_tex)).empty());
    CHECK(latin_letters(plain_words(without(ru_plain, identifiers(c)))).empty());
    // No decimal point in a Russian number.
    const std::string ru_words = words_of_tex(ru_tex);
    for (std::size_t i = 1; i + 1 < ru_words.size(); ++i)
      CHECK_FALSE((ru_words[i] == '.' && std::isdigit(static_cast<unsigned char>(ru_words[i - 1])) &&
                   std::isdigit(static_cast<unsigned char>(ru_words[i + 1]))));
    // The figures in the JSON are the numbers of the English and of the Russian sentence.
    same_numbers(c.name + " " + en, c);
    same_numbers(ru_tex, c);
    // The English TeX is the plain sentence typeset, not other words.
    CHECK(words_of_tex(reports::check_detail(c, tex_style(Lang::En))).size() > 0);
  }
  CHECK(kinds.size() == static_cast<std::size_t>(kKinds));
}

TEST_CASE("checks: the sentences of the figures", "[reports][checks]") {
  CheckFigures f = ranks(8, 8);
  f.positions = 40;
  f.sigma_ratio = 0.1;
  const Check rank = make(CheckKind::generic_rank, "generic rank", true, f);
  CHECK(reports::check_detail(rank) == "SVD rank 8 of 40 random positions (symbolic 8), sigma_min/sigma_max = 0.1");
  CHECK(reports::check_detail(rank, tex_style(Lang::Ru)) ==
        "ранг по сингулярному разложению 8 в 40 случайных положениях (символьный 8), "
        "$\\sigma_{\\min}/\\sigma_{\\max}$ = 0{,}1");
  CheckFigures d;
  d.count = 1;
  d.residual = 1e-17;
  const Check null = make(CheckKind::null_space, "null space", true, d);
  CHECK(reports::check_detail(null) == "1 direction, max |M v|/(|M||v|) = 1e-17");
  CHECK(reports::check_detail(null, tex_style(Lang::Ru)) ==
        "1 направление, наибольшее $|\\mathbf{M}v|/(|\\mathbf{M}|\\,|v|)$ = $1\\cdot 10^{-17}$");
  d.count = 2;
  CHECK(reports::check_detail(make(CheckKind::null_space, "null space", true, d), {Lang::Ru, {}}) ==
        "2 направления, наибольшее |M v|/(|M||v|) = 1e-17");
  CheckFigures w = ranks(2, 3);
  w.sizes = {2, 2};
  w.condition_number = 1;
  w.span = span();
  const Check grid = make(CheckKind::grid_witness, "grid witness", false, w, true);
  CHECK(reports::check_detail(grid) ==
        "the 2x2 witness grid has rank 2 (symbolic 3), condition 1; undecided: within the rounding of the "
        "entries (tolerance 7.8e-13, a factor 1000 either way) ranks 2 to 3 are possible");
  CHECK(reports::check_detail(grid, tex_style(Lang::Ru)) ==
        "проверочная сетка $2 \\times 2$ имеет ранг 2 (символьный 3), число обусловленности 1; не решено: в "
        "пределах округления элементов (допуск $7{,}8\\cdot 10^{-13}$, множитель 1000 в обе стороны) возможны "
        "ранги от 2 до 3");
  CheckFigures m = ranks(1, 2);
  m.subject = "t";
  m.count = 1;
  m.instead_of = 2;
  const Check fewer = make(CheckKind::grid_minimum, "grid minimum t", true, m);
  CHECK(reports::check_detail(fewer) == "with 1 value instead of 2: rank 1 < 2");
  CHECK(reports::check_detail(fewer, tex_style(Lang::Ru)) == "при 1 значении вместо 2: ранг 1 $<$ 2");
  CHECK(reports::check_name(fewer, tex_style(Lang::Ru)) == "минимальное число значений $\\mathrm{t}$");
  CheckFigures c = ranks(5, 5);
  c.subject = "K-1";
  c.generic = 7;
  const Check cond = make(CheckKind::condition_bisection, "condition K-1", true, c);
  CHECK(reports::check_detail(cond) ==
        "rank 5 where it vanishes (symbolic 5), generic 7; the point is placed by bisection (reported, not compared)");
  CHECK(reports::check_detail(cond, {Lang::Ru, {}}) ==
        "ранг 5 там, где множитель равен нулю (символьный 5), в общем положении 7; точка найдена бисекцией (ранг "
        "приводится, но не сравнивается)");
  CHECK(reports::check_name(cond, {Lang::Ru, {}}) == "условие K-1 = 0");
  CheckFigures inv;
  inv.subject = "A";
  inv.degrees = 22.5;
  inv.rank = 3;
  const Check at = make(CheckKind::invariance, "invariance A = 22.5", true, inv);
  CHECK(reports::check_name(at, tex_style(Lang::Ru)) == "инвариантность при $\\mathrm{A} = 22{,}5^\\circ$");
}

TEST_CASE("checks: the checks of models rendered in both languages, their figures in the JSON",
          "[reports][checks]") {
  const auto checks = from_models();
  std::set<int> kinds;
  for (const Check& c : checks) {
    kinds.insert(static_cast<int>(c.kind));
    INFO(c.name);
    CHECK(reports::check_name(c) == c.name);
    const nlohmann::json j = reports::check_json(c);
    CHECK(j.at("name") == c.name);
    CHECK(j.at("kind") == reports::check_kind_name(c.kind));
    CHECK(j.at("passed") == c.passed);
    CHECK(j.at("undecided") == c.undecided);
    CHECK(j.at("detail") == reports::check_detail(c));
    CHECK(j.at("outcome") == (c.passed ? "passed" : c.undecided ? "undecided" : "failed"));
    same_numbers(c.name + " " + reports::check_detail(c), c);
    const std::string ru = reports::check_name(c, tex_style(Lang::Ru)) + " " + reports::check_detail(c, tex_style(Lang::Ru));
    INFO(ru);
    CHECK(latin_letters(words_of_tex(ru)).empty());
    same_numbers(ru, c);
  }
  // The generic checks, the grids, a special point, constants on a condition, conditions
  // moved off a special point of them, the linearization.
  for (CheckKind k : {CheckKind::generic_rank, CheckKind::identifiable_parameters, CheckKind::null_space,
                      CheckKind::combinations, CheckKind::minimal_grid, CheckKind::grid_witness,
                      CheckKind::grid_minimum, CheckKind::special_point, CheckKind::on_condition,
                      CheckKind::condition_moved, CheckKind::gramian, CheckKind::linearization}) {
    INFO(reports::check_kind_name(k));
    CHECK(kinds.count(static_cast<int>(k)) == 1);
  }
}

}  // namespace HARMONID_TEST_UNIT
