#include "reports/pdf.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fixtures/command.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;
using harmonid::testing::read_file;
using harmonid::testing::TempDir;
namespace fs = std::filesystem;

namespace {

// Every page of a PDF as grey pixels, one string.
std::string pixels(const std::string& pdf, const fs::path& dir) {
  std::ofstream(dir / "p.pdf", std::ios::binary) << pdf;
  const std::string cmd = "pdftoppm -r 40 -gray " + (dir / "p.pdf").string() + " " + (dir / "page").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::string out;
  for (int page = 1;; ++page) {
    const fs::path png = dir / ("page-" + std::to_string(page) + ".pgm");
    if (!fs::exists(png)) break;
    out += read_file(png.string());
    fs::remove(png);
  }
  REQUIRE_FALSE(out.empty());
  return out;
}

// The PDF of two plain pdflatex passes, as TeX's users run it.
std::string two_passes(const std::string& latex, const fs::path& dir) {
  const fs::path d = dir / "plain";
  fs::create_directories(d);
  std::ofstream(d / "doc.tex", std::ios::binary) << latex;
  const std::string pass = "cd " + d.string() + " && pdflatex -interaction=nonstopmode -halt-on-error doc.tex >/dev/null";
  REQUIRE(std::system((pass + " && " + pass).c_str()) == 0);
  return read_file((d / "doc.pdf").string());
}

// A document with what makes a second pass necessary: references forward to an equation and a
// figure, a citation, and a long table over pages whose header is wider than its body, so that
// its columns line up only with the widths of a first pass. `extra` goes into the text.
std::string document(const std::string& extra) {
  std::string rows;
  for (int i = 0; i < 70; ++i) rows += std::to_string(i) + " & row " + std::to_string(i * i) + " & $x^{" + std::to_string(i) + "}$\\\\\n";
  return "\\documentclass{article}\n\\usepackage{amsmath,longtable,booktabs}\n\\usepackage{pgfplots}\n"
         "\\usetikzlibrary{arrows.meta}\n\\pgfplotsset{compat=1.18}\n\\begin{document}\n"
         "Equation~\\eqref{eq:late}, Figure~\\ref{fig:pic} and~\\cite{b2}, in \\textcolor{blue}{blue}. " + extra + "\n\n"
         "\\begin{longtable}{lll}\n\\toprule A very wide first heading & B & C\\\\\n\\midrule\\endfirsthead\n"
         "A very wide first heading & B & C\\\\\n\\midrule\\endhead\n" + rows + "\\bottomrule\n\\end{longtable}\n"
         "\\begin{figure}[htbp]\\centering\\begin{tikzpicture}\\draw (0,0) -- (4,2);\\node at (2,1) {a picture};"
         "\\end{tikzpicture}\\caption{A picture.\\label{fig:pic}}\\end{figure}\n"
         "\\begin{equation}\\label{eq:first} a = b \\end{equation}\n"
         "\\begin{equation}\\label{eq:late} x = 1 \\end{equation}\n"
         "\\begin{thebibliography}{9}\\bibitem{b1} One.\\bibitem{b2} Two.\\end{thebibliography}\n\\end{document}\n";
}

}  // namespace

// compile_pdf's first pass typesets the source without its pictures (reports/pdf.cpp); the
// pages must be those of two full passes, pixel for pixel, whatever the source holds.
TEST_CASE("PDF: the passes of compile_pdf give the pages of two full passes", "[reports][pdf]") {
  if (!reports::tex_available()) FAIL("no TeX engine: run scripts/setup.sh");
  const TempDir dir;
  const std::string label_in_picture =
      "And~(\\ref{eq:drawn}), numbered in a picture: "
      "\\begin{tikzpicture}\\node{\\refstepcounter{equation}\\label{eq:drawn}(\\theequation)};\\end{tikzpicture}";
  // TikZ outside a picture: the skeleton, which does not load it, fails, and full passes follow.
  const std::string tikz_in_text = "An inline \\tikz\\draw (0,0) -- (1,0.2); drawing.";
  for (const std::string& extra :
       {std::string(), label_in_picture, std::string("Page~\\pageref{eq:late}."), tikz_in_text}) {
    INFO(extra);
    const std::string latex = document(extra);
    const bool same = pixels(reports::compile_pdf(latex, "passes.pdf"), dir.path()) == pixels(two_passes(latex, dir.path()), dir.path());
    CHECK(same);
  }
}

}  // namespace HARMONID_TEST_UNIT
