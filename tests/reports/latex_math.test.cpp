#include "reports/latex_math.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "symbolic/expression.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

TEST_CASE("text from model files is escaped", "[reports][latex]") {
  CHECK(reports::escape_text("a_b & c%d $x$ #1 {y} ~ ^ \\input") ==
        "a\\_b \\& c\\%d \\$x\\$ \\#1 \\{y\\} \\textasciitilde{} \\textasciicircum{} "
        "\\textbackslash{}input");
  CHECK(reports::escape_text(std::string("bell\x07") + "\n") == "bell  ");
  CHECK(reports::name_math("U_N") == "\\mathrm{U\\_N}");
}

TEST_CASE("only plain math from latex keys is used", "[reports][latex]") {
  CHECK(reports::safe_latex_math("\\omega_{YZ}") == "\\omega_{YZ}");
  CHECK(reports::safe_latex_math("\\varepsilon_{r1}") == "\\varepsilon_{r1}");
  CHECK(reports::safe_latex_math("\\mathrm{U}_N") == "\\mathrm{U}_N");
  // Commands outside the whitelist, unbalanced braces and active characters are refused.
  CHECK(reports::safe_latex_math("\\input{/etc/passwd}").empty());
  CHECK(reports::safe_latex_math("\\immediate\\write18{rm -rf /}").empty());
  CHECK(reports::safe_latex_math("\\def\\x{y}").empty());
  CHECK(reports::safe_latex_math("x}\\end{document}").empty());
  CHECK(reports::safe_latex_math("a{").empty());
  CHECK(reports::safe_latex_math("a$b").empty());
  CHECK(reports::safe_latex_math("a%b").empty());
  CHECK(reports::safe_latex_math("a&b").empty());
  CHECK(reports::safe_latex_math("\\catcode").empty());
}

TEST_CASE("names without latex keys get a sensible form", "[reports][latex]") {
  CHECK(reports::auto_math("alpha1") == "\\alpha_{1}");
  CHECK(reports::auto_math("U_N") == "U_{N}");
  CHECK(reports::auto_math("w0") == "w_{0}");
  CHECK(reports::auto_math("phi") == "\\phi");
  CHECK(reports::auto_math("A") == "A");
  CHECK(reports::auto_math("PsiX") == "\\mathrm{PsiX}");
}

TEST_CASE("expressions are typeset in the paper's style", "[reports][latex]") {
  GiNaC::realsymbol a("a"), u("U_N");
  const reports::TexNames names = {{"a", "\\alpha_2"}, {"U_N", "U_N"}};
  CHECK(reports::latex_math(GiNaC::sin(2 * a), names) == "\\sin 2 \\alpha_2");
  CHECK(reports::latex_math(GiNaC::cos(a), names) == "\\cos\\alpha_2");
  CHECK(reports::latex_math(-GiNaC::sin(2 * a) / 2, names) == "-\\frac{1}{2} \\sin 2 \\alpha_2");
  CHECK(reports::latex_math(GiNaC::pow(GiNaC::sin(a), 2), names) == "\\sin^{2}\\alpha_2");
  CHECK(reports::latex_math(GiNaC::sqrt(GiNaC::ex(3)) / 2, names) == "\\frac{1}{2} \\sqrt{3}");
  CHECK(reports::latex_math(u / GiNaC::cos(a), names) == "\\frac{U_N}{\\cos\\alpha_2}");
  CHECK(reports::latex_math(GiNaC::Pi, names) == "\\pi");
}

TEST_CASE("hostile latex keys fall back to escaped names", "[reports][latex]") {
  const symbolic::Model m = symbolic::load_model_text(R"(name: hostile
angles: {t: {}}
parameters: {p: [p0]}
latex: {p0: '\input{/etc/passwd}'}
measurements: {y: p0*sin(t)}
)", "hostile.yaml");
  const auto names = reports::tex_names(m);
  CHECK(names.at("p0") == "p_{0}");
  CHECK(names.at("p0").find("input") == std::string::npos);
}

}  // namespace HARMONID_TEST_UNIT
