// The model's text typeset: list literals and the vector algebra; the linearization
// paragraph of a kinematic model's report.
#include "reports/latex_source.h"

#include <catch2/catch.hpp>

#include "fixtures/models.h"
#include "numeric/checks.h"
#include "reports/latex.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

TEST_CASE("latex_source: lists and the vector algebra", "[reports][latex_source]") {
  reports::SourceNames names;
  names.matrices = {"P"};
  CHECK(reports::latex_source("[1, 0, 0]", names) == "\\begin{bmatrix}1 & 0 & 0\\end{bmatrix}^{\\mathsf T}");
  CHECK(reports::latex_source("[[1, 2], [3, 4]]", names) == "\\begin{bmatrix}1 & 2 \\\\ 3 & 4\\end{bmatrix}");
  CHECK(reports::latex_source("transpose(P)", names) == "\\mathbf{P}^{\\mathsf T}");
  CHECK(reports::latex_source("transpose(P*P)", names) ==
        "\\left(\\mathbf{P}\\,\\mathbf{P}\\right)^{\\mathsf T}");
  CHECK(reports::latex_source("eye(3)", names) == "\\mathbf{I}_{3}");
  CHECK(reports::latex_source("skew(P)", names) == "\\left[\\mathbf{P}\\right]_{\\times}");
  // rot, dot, cross, col, row and entry as mathematics, a script never doubled.
  CHECK(reports::latex_source("rot([0, 0, 1], x)", names) == "\\mathbf{R}_{(0,\\, 0,\\, 1)}\\left(x\\right)");
  names.matrices.insert({"o", "Omega_L", "g_B", "P0"});
  CHECK(reports::latex_source("rot(o, x)", names) == "\\mathbf{R}_{\\mathbf{o}}\\left(x\\right)");
  CHECK(reports::latex_source("dot(col(P, 2), Omega_L)", names) ==
        "\\mathbf{P}_{\\cdot 2}^{\\mathsf T}\\,\\boldsymbol{\\Omega}_{L}");
  CHECK(reports::latex_source("col(P0, 2)", names) == "\\left(\\mathbf{P}_{0}\\right)_{\\cdot 2}");
  CHECK(reports::latex_source("row(P, 1)", names) == "\\mathbf{P}_{1\\cdot}");
  CHECK(reports::latex_source("entry(g_B, 1)", names) == "\\left(\\mathbf{g}_{B}\\right)_{1}");
  CHECK(reports::latex_source("entry(P, 1, 2)", names) == "\\left(\\mathbf{P}\\right)_{1,2}");
  CHECK(reports::latex_source("cross(o, P*o)", names) == "\\mathbf{o} \\times \\left(\\mathbf{P}\\,\\mathbf{o}\\right)");
  CHECK(reports::latex_source("dot(P*o, o)", names) == "\\left(\\mathbf{P}\\,\\mathbf{o}\\right)^{\\mathsf T}\\,\\mathbf{o}");
  // Names with an underscore or trailing digits: the tail a subscript, no visible underscore.
  CHECK(reports::source_name("Omega_L", names) == "\\boldsymbol{\\Omega}_{L}");
  CHECK(reports::source_name("P0", names) == "\\mathbf{P}_{0}");
  names.scalars.insert("gX");
  CHECK(reports::source_name("gX", names) == "g_{X}");
  // Text that does not parse is set verbatim.
  CHECK_THAT(reports::latex_source("[1, 2", names), Catch::StartsWith("\\text{"));
}

TEST_CASE("report: the linearization and its dropped terms", "[reports][latex_source][kinematic]") {
  const symbolic::Model m =
      symbolic::load_model_file(testing::shipped_model_path("dtg-horizontal-stand-kinematic"));
  symbolic::AnalysisOptions o;
  o.fix = {{"A", 90}};
  const symbolic::Analysis a = symbolic::analyze(m, o);
  const numeric::NumericChecks c = numeric::check_analysis(a, m.constant_values(), 1);
  for (const auto lang : {reports::Lang::En, reports::Lang::Ru}) {
    reports::LatexOptions lo;
    lo.lang = lang;
    const std::string tex = reports::analysis_latex(a, &c, lo);
    CHECK_THAT(tex, Catch::Contains(lang == reports::Lang::En ? "first-order Taylor expansion"
                                                               : "разложением Тейлора первого порядка"));
    CHECK_THAT(tex, Catch::Contains("\\begin{tabular}{lrrr}"));
  }
}

}  // namespace HARMONID_TEST_UNIT
