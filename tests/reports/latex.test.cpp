#include "reports/latex.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/pdf.h"
#include "symbolic/model_file.h"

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

std::string pdf_text(const std::string& pdf) {
  const fs::path dir = fs::temp_directory_path() / "harmonid-test-pdf";
  fs::create_directories(dir);
  std::ofstream(dir / "r.pdf", std::ios::binary) << pdf;
  const std::string cmd = "pdftotext -layout " + (dir / "r.pdf").string() + " " + (dir / "r.txt").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  return slurp(dir / "r.txt");
}

}  // namespace

TEST_CASE("LaTeX of a small model matches its golden file", "[reports][latex][golden]") {
  const symbolic::Model m = symbolic::load_model_text(kTiny, "tiny-stand.yaml");
  const symbolic::Analysis a = symbolic::analyze(m);
  const auto checks = numeric::check_analysis(a, m.constant_values());
  check_golden("tiny-stand.en.tex", reports::analysis_latex(a, &checks));
  reports::LatexOptions ru;
  ru.lang = reports::Lang::Ru;
  ru.explain = true;
  check_golden("tiny-stand.ru.tex", reports::analysis_latex(a, &checks, ru));
}

TEST_CASE("the seed report compiles to PDF in English and Russian", "[reports][latex][pdf]") {
  if (!reports::tex_available()) FAIL("no TeX engine: run scripts/setup.sh");
  const symbolic::Analysis a = symbolic::analyze(testing::seed_model());
  const auto checks = numeric::check_analysis(a, testing::seed_model().constant_values());
  const std::string en = pdf_text(reports::compile_pdf(reports::analysis_latex(a, &checks), "seed.pdf"));
  CHECK_THAT(en, Catch::Contains("The rank is 8 of 10"));
  CHECK_THAT(en, Catch::Contains("A = 90"));
  CHECK_THAT(en, Catch::Contains("270"));
  CHECK_THAT(en, Catch::Contains("at least 3 distinct values"));
  CHECK_THAT(en, Catch::Contains("decomposes into 2 blocks"));
  CHECK_THAT(en, Catch::Contains("All checks passed"));
  reports::LatexOptions ru;
  ru.lang = reports::Lang::Ru;
  const std::string rus = pdf_text(reports::compile_pdf(reports::analysis_latex(a, &checks, ru), "seed-ru.pdf"));
  CHECK_THAT(rus, Catch::Contains("Ранг равен 8 из 10"));
  CHECK_THAT(rus, Catch::Contains("Идентифицируемость"));
  CHECK_THAT(rus, Catch::Contains("не менее 3 различных значений"));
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
