#include "reports/latex.h"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "fixtures/command.h"
#include "fixtures/models.h"
#include "numeric/aliasing.h"
#include "numeric/checks.h"
#include "numeric/claims.h"
#include "numeric/design.h"
#include "numeric/evaluator.h"
#include "reports/latex_programs.h"
#include "reports/pdf.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
namespace fs = std::filesystem;

namespace {

const char* kTiny = R"(name: tiny-stand
title: A one-angle toy stand
angles:
  t: {latex: '\theta', description: rotation of the table}
constants:
  k: {value: 2, latex: 'k', description: a gain}
parameters:
  b: [b0, b1, b2]
  s: [s0]
interest: [b]
measurements:
  y: b0 + b1*cos(t) + b2*sin(t) + k*s0
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Golden files are regenerated only on request: HARMONID_UPDATE_GOLDEN=1.
void check_golden(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(HARMONID_TEST_GOLDEN) / name;
  if (const char* u = std::getenv("HARMONID_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(path, std::ios::binary) << text;
    WARN("rewrote " << path.string());
  }
  REQUIRE(fs::exists(path));
  CHECK(slurp(path) == text);
}

// The text of a PDF, through pdftotext, in a directory of this process alone (CTest runs
// the PDF tests in parallel).
std::string pdf_text(const std::string& pdf) {
  const fs::path dir = fs::temp_directory_path() / ("harmonid-test-pdf-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "r.pdf", std::ios::binary) << pdf;
  const std::string cmd = "pdftotext " + (dir / "r.pdf").string() + " " + (dir / "r.txt").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::string text = slurp(dir / "r.txt");
  std::error_code ec;
  fs::remove_all(dir, ec);
  // One line: words that the layout breaks over lines are found all the same.
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

}  // namespace

TEST_CASE("LaTeX of a small model matches its golden file", "[reports][latex][golden]") {
  // Without the numeric checks, whose floating-point figures may differ in the last digits
  // between machines; the aliasing rules print integers and exact relations only.
  const symbolic::Model m = symbolic::load_model_text(kTiny, "tiny-stand.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::Evaluator ev(a.problem, m.constant_values());
  const auto spacing = numeric::equal_spacing_rules(a, ev, {1.0});
  REQUIRE(spacing.size() == 2);
  reports::LatexOptions en;
  en.spacing = &spacing;
  check_golden("tiny-stand.en.tex", reports::analysis_latex(a, nullptr, en));
  reports::LatexOptions ru;
  ru.lang = reports::Lang::Ru;
  ru.explain = true;
  ru.spacing = &spacing;
  check_golden("tiny-stand.ru.tex", reports::analysis_latex(a, nullptr, ru));
}

TEST_CASE("the LaTeX of a model is the same on every call", "[reports][latex]") {
  const symbolic::Model m = symbolic::load_model_text(kTiny, "tiny-stand.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto checks = numeric::check_analysis(a, m.constant_values());
  const std::string first = reports::analysis_latex(a, &checks);
  CHECK(reports::analysis_latex(a, &checks) == first);
  CHECK_THAT(first, Catch::Contains("All checks passed"));
}

TEST_CASE("the seed report compiles to PDF in English and Russian", "[reports][latex][pdf]") {
  if (!reports::tex_available()) FAIL("no TeX engine: run scripts/setup.sh");
  const symbolic::Model& m = testing::seed_model();
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto checks = numeric::check_analysis(a, m.constant_values());
  // The numeric part at the invariance value A = 90, on a coarse step to keep the test short.
  symbolic::AnalysisOptions ao;
  ao.fix["A"] = 90;
  ao.conditions = false;
  const symbolic::Analysis at90 = symbolic::analyze(m, ao);
  const numeric::Evaluator ev(a.problem, m.constant_values(), {{"A", 90}});
  const auto spacing = numeric::equal_spacing_rules(a, ev, {0.01});
  numeric::StudyRequest request;
  request.step_deg = 10;
  request.exchange = {1, 1};
  const auto study = numeric::program_study(at90, m.constant_values(), request);
  const auto claims = numeric::check_claims(a, m.constant_values(), 1);
  for (const auto lang : {reports::Lang::En, reports::Lang::Ru}) {
    reports::LatexOptions o;
    o.lang = lang;
    o.claims = &claims;
    o.spacing = &spacing;
    o.spacing_fixed_deg = {{"A", 90}};
    o.extra.push_back(reports::programs_section(study, o));
    const std::string text =
        pdf_text(reports::compile_pdf(reports::analysis_latex(a, &checks, o), lang == reports::Lang::En ? "seed.pdf" : "seed-ru.pdf"));
    if (lang == reports::Lang::En) {
      CHECK_THAT(text, Catch::Contains("The rank is 8 of 10"));
      CHECK_THAT(text, Catch::Contains("A = 90"));
      CHECK_THAT(text, Catch::Contains("270"));
      CHECK_THAT(text, Catch::Contains("at least 3 distinct values"));
      CHECK_THAT(text, Catch::Contains("decomposes into two blocks"));
      CHECK_THAT(text, Catch::Contains("All checks passed"));
      CHECK_THAT(text, Catch::Contains("Aliasing of equally spaced values"));
      CHECK_THAT(text, Catch::Contains("Optimal programs"));
      CHECK_THAT(text, Catch::Contains("The optimal programs of 18 positions"));
      CHECK_THAT(text, Catch::Contains("Comparative study"));
      CHECK_THAT(text, Catch::Contains("rank lost"));
      CHECK_THAT(text, Catch::Contains("Correspondence with the source"));
      CHECK_THAT(text, Catch::Contains("three well-chosen values suffice"));
      // The glossary's rows, the numbered model equation and the reference list.
      CHECK_THAT(text, Catch::Contains("drift independent of acceleration (bias)"));
      CHECK_THAT(text, Catch::Contains("g-sensitive drift coefficient along X"));
      CHECK_THAT(text, Catch::Contains("non-orthogonality of the stand axes"));
      CHECK_THAT(text, Catch::Contains("mounting misalignment of the instrument on the stand about its X axis"));
      CHECK_THAT(text, Catch::Contains("g²-sensitive (anisoelastic) drift coefficient"));
      CHECK_THAT(text, Catch::Contains("measurement equation (1)"));
      CHECK_THAT(text, Catch::Contains("References"));
      CHECK_THAT(text, Catch::Contains("[1] Yu. G. Yegorov, G. Mahmoud Al-Hussein."));
      CHECK_THAT(text, Catch::Contains("2005."));
      CHECK_THAT(text, Catch::Contains("Each statement of the source [1]"));
    } else {
      CHECK_THAT(text, Catch::Contains("Ранг равен 8 из 10"));
      CHECK_THAT(text, Catch::Contains("Идентифицируемость"));
      CHECK_THAT(text, Catch::Contains("не менее трёх различных значений"));
      CHECK_THAT(text, Catch::Contains("Канал Y ДНГ БИНС на двухосном стенде"));
      CHECK_THAT(text, Catch::Contains("азимутальная выставка стенда"));
      CHECK_THAT(text, Catch::Contains("распадается на два блока"));
      CHECK_THAT(text, Catch::Contains("Наложение частот на равномерных значениях"));
      CHECK_THAT(text, Catch::Contains("Оптимальные программы из 18 положений"));
      CHECK_THAT(text, Catch::Contains("Сравнительный анализ программ"));
      CHECK_THAT(text, Catch::Contains("Соответствие источнику"));
      CHECK_THAT(text, Catch::Contains("уточнено"));
      CHECK_THAT(text, Catch::Contains("уход ДНГ, не зависящий от ускорения"));
      CHECK_THAT(text, Catch::Contains("неортогональность осей стенда"));
      CHECK_THAT(text, Catch::Contains("перекос ДНГ при установке на стенде"));
      CHECK_THAT(text, Catch::Contains("мешающий"));
      CHECK_THAT(text, Catch::Contains("уравнения измерений (1)"));
      CHECK_THAT(text, Catch::Contains("Список литературы"));
      CHECK_THAT(text, Catch::Contains("[1] Ю. Г. Егоров, Г. Махмуд Аль-Хусейн."));
      CHECK_THAT(text, Catch::Contains("Вестник МГТУ им. Н. Э. Баумана"));
    }
  }
}

TEST_CASE("LaTeX: the glossary, the numbered equations and the references", "[reports][latex]") {
  const symbolic::Model& m = testing::seed_model();
  const symbolic::Analysis a = symbolic::analyze(m);
  const std::string tex = reports::analysis_latex(a, nullptr);
  // One glossary row per parameter: symbol, description, unit, group, role.
  CHECK_THAT(tex, Catch::Contains("\\omega_0 & drift independent of acceleration (bias) & deg/h & "));
  CHECK_THAT(tex, Catch::Contains("& of interest\\\\"));
  CHECK_THAT(tex, Catch::Contains("\\gamma_P & non-orthogonality of the stand axes (the inner axis to the outer) & rad & "));
  CHECK_THAT(tex, Catch::Contains("& nuisance\\\\"));
  std::size_t rows = 0;
  for (auto at = tex.find("& of interest\\\\"); at != std::string::npos; at = tex.find("& of interest\\\\", at + 1)) ++rows;
  CHECK(rows == 5);
  // The model's equation numbered and referred to; the blocks numbered after it.
  CHECK_THAT(tex, Catch::Contains("\\begin{equation}\\label{eq:channel1}\\fiteq{I_{\\mathrm{Y}} = "));
  CHECK_THAT(tex, Catch::Contains("measurement equation \\eqref{eq:channel1}"));
  CHECK_THAT(tex, Catch::Contains("\\label{eq:block2}"));
  // The reference list, and the source cited as [1].
  CHECK_THAT(tex, Catch::Contains("\\begin{thebibliography}"));
  CHECK_THAT(tex, Catch::Contains("\\bibitem{ref1} Yu. G. Yegorov, G. Mahmoud Al-Hussein. \\emph{Identifiability conditions"));
  CHECK_THAT(tex, Catch::Contains("eq. (1)~\\cite{ref1}."));
  // Without references, the source text is the one entry; without a source, no list.
  symbolic::Model plain = m;
  plain.references.clear();
  const std::string tp = reports::analysis_latex(symbolic::analyze(plain), nullptr);
  CHECK_THAT(tp, Catch::Contains("\\bibitem{ref1} Yegorov \\& Al-Hussein (2005), eq. (1)."));
  plain.source.clear();
  plain.source_ru.clear();
  const std::string none = reports::analysis_latex(symbolic::analyze(plain), nullptr);
  CHECK(none.find("thebibliography") == std::string::npos);
  CHECK(none.find("\\cite") == std::string::npos);
}

TEST_CASE("hostile names cannot inject TeX", "[reports][latex][pdf]") {
  if (!reports::tex_available()) FAIL("no TeX engine: run scripts/setup.sh");
  const symbolic::Model m = symbolic::load_model_text(R"(name: evil
title: '\input{/etc/hostname} } \end{document} $ & % # ~ ^ _'
angles: {t: {latex: '\write18{touch /tmp/owned}', description: '\immediate\write18{touch /tmp/owned}'}}
constants: {k: {value: 1, description: '}\def\x{'}}
parameters: {p: [p0, p1]}
latex: {p0: '\input{/etc/passwd}', p1: '}{'}
measurements: {y: p0*sin(t) + k*p1*cos(t)}
)", "evil.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const std::string latex = reports::analysis_latex(a, nullptr);
  CHECK(latex.find("\\input{") == std::string::npos);
  CHECK(latex.find("\\write18") == std::string::npos);
  CHECK(latex.find("\\def\\x") == std::string::npos);
  const std::string text = pdf_text(reports::compile_pdf(latex, "evil.pdf"));
  CHECK_THAT(text, Catch::Contains("input{/etc/hostname}"));  // printed, not executed
  CHECK_FALSE(fs::exists("/tmp/owned"));
}

TEST_CASE("a TeX failure is a clear error", "[reports][pdf]") {
  if (!reports::tex_available()) FAIL("no TeX engine: run scripts/setup.sh");
  try {
    reports::compile_pdf("\\documentclass{article}\\begin{document}\\undefinedcommand\\end{document}", "x.pdf");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("x.pdf"));
    CHECK_THAT(e.what(), Catch::Contains("Undefined control sequence"));
  }
}

TEST_CASE("LaTeX: singular and Russian plural forms in real outputs", "[reports][latex]") {
  const symbolic::Model m = symbolic::load_model_text(
      "name: one-block\nangles:\n  t: {}\nparameters:\n  p: [p0, p1, p2]\n"
      "measurements:\n  y: p0 + p1 + p2*(1 + sin(t))\n",
      "one.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const numeric::NumericChecks checks = numeric::check_analysis(a, m.constant_values());
  const std::string en = reports::analysis_latex(a, &checks);
  reports::LatexOptions ru_options;
  ru_options.lang = reports::Lang::Ru;
  const std::string ru = reports::analysis_latex(a, &checks, ru_options);
  INFO(en);
  CHECK(en.find("Verdict: 1 of 3 parameters is identifiable;") != std::string::npos);
  CHECK(en.find("The model forms a single block:") != std::string::npos);
  CHECK(en.find("The hidden direction (a basis") != std::string::npos);
  CHECK(en.find("The identifiable combination of the parameters") != std::string::npos);
  CHECK(en.find("$t$: at least $2$ distinct values") != std::string::npos);
  CHECK(en.find("the terms carry $2$ linearly independent functions of $t$ alone") != std::string::npos);
  CHECK(en.find("1 direction, max") != std::string::npos);
  INFO(ru);
  CHECK(ru.find("Вывод: идентифицируем 1 из 3 параметров;") != std::string::npos);
  CHECK(ru.find("Задача образует один блок:") != std::string::npos);
  CHECK(ru.find("Ненаблюдаемое направление (базис") != std::string::npos);
  CHECK(ru.find("Идентифицируемая комбинация параметров") != std::string::npos);
  CHECK(ru.find("$t$: не менее двух различных значений") != std::string::npos);
  CHECK(ru.find("слагаемые содержат две линейно независимые функции только угла $t$") != std::string::npos);
  CHECK(ru.find("1 направление, наибольшее") != std::string::npos);
  CHECK(ru.find("1 комбинация, наибольшее") != std::string::npos);
  CHECK(ru.find("при 1 значении вместо 2") != std::string::npos);
  CHECK(en.find("the terms  carry") == std::string::npos);
}

TEST_CASE("LaTeX: blocks counted in words", "[reports][latex]") {
  const symbolic::Model m = symbolic::load_model_text(kTiny, "tiny.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  reports::LatexOptions o;
  o.lang = reports::Lang::Ru;
  CHECK(reports::analysis_latex(a, nullptr, o).find("Задача распадается на три блока:") != std::string::npos);
  CHECK(reports::analysis_latex(a, nullptr).find("The model decomposes into three blocks:") != std::string::npos);
}

namespace {

using harmonid::testing::has;

}  // namespace

TEST_CASE("LaTeX: the Russian report of the seed speaks the field's language", "[reports][latex]") {
  const symbolic::Model& m = testing::seed_model();
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto checks = numeric::check_analysis(a, m.constant_values());
  symbolic::AnalysisOptions ao;
  ao.fix["A"] = 90;
  ao.conditions = false;
  const symbolic::Analysis at90 = symbolic::analyze(m, ao);
  const numeric::Evaluator ev(a.problem, m.constant_values(), {{"A", 90}});
  const auto spacing = numeric::equal_spacing_rules(a, ev, {0.01});
  numeric::StudyRequest request;
  request.step_deg = 10;
  request.exchange = {1, 1};
  const auto study = numeric::program_study(at90, m.constant_values(), request);
  reports::LatexOptions o;
  o.lang = reports::Lang::Ru;
  o.explain = true;
  o.spacing = &spacing;
  o.spacing_fixed_deg = {{"A", 90}};
  o.extra.push_back(reports::programs_section(study, o));
  const std::string ru = reports::analysis_latex(a, &checks, o);
  INFO(ru);
  // The terms of the field, from the model's Russian texts and the report's own.
  for (const char* term : {"ДНГ", "БИНС", "ухода", "азимутальная выставка", "перекос", "погрешности стенда",
                           "целевые", "мешающие", "Известная составляющая", "начальное значение генератора",
                           "с плавающей запятой", "функцию дисперсии", "спектра плана",
                           "Канал Y ДНГ БИНС на двухосном стенде с горизонтальной внешней осью",
                           "поворот вокруг внутренней оси стенда", "широта места"}) {
    INFO(term);
    CHECK(has(ru, term));
  }
  // Phrasings a reader rejected, and English left in the Russian text.
  for (const char* phrase : {"зерно", "в плавающей точке", "с плавающей точкой", "функция чувствительности",
                             "функцией чувствительности", "НЕ показан", "блок(а", "(а/ов)", "(ов)", "оцениваем",
                             "Известное слагаемое", "точки носителя", "точек носителя", "несут",
                             "слагаемые не зависящие", "не менее $", "rotation about", "Earth rate",
                             "latitude", "DTG channel", "drift coefficients"}) {
    INFO(phrase);
    CHECK_FALSE(has(ru, phrase));
  }
  // Small counts in words, in the case the sentence governs; participial phrases in commas.
  CHECK(has(ru, "Задача распадается на два блока"));
  CHECK(has(ru, "не менее трёх различных значений"));
  CHECK(has(ru, "слагаемые, не зависящие от $\\alpha_1$, содержат три линейно независимые функции"));
  CHECK(has(ru, "слагаемые при $\\sin\\alpha_2$ содержат три линейно независимые функции"));
  // Decimal commas: the noise, the witness grids, the efficiencies.
  CHECK(has(ru, "\\sigma = 0{,}01"));
  CHECK_FALSE(has(ru, "\\sigma = 0.01"));
  CHECK(has(ru, "0{,}00;\\allowbreak\\ "));
  CHECK_FALSE(has(ru, "0.00,\\allowbreak"));
  // The plots' tick labels too.
  const std::regex comma(R"(font=\\scriptsize\] at \([-0-9.,]+\) \{\$-?[0-9]+\{,\}[0-9]+\$\};)");
  const std::regex dot(R"(\{\$-?[0-9]+\.[0-9]+\$\};)");
  CHECK(std::regex_search(ru, comma));
  CHECK_FALSE(std::regex_search(ru, dot));
}

}  // namespace HARMONID_TEST_UNIT
