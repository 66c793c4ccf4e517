// The figure of the stand: derived from the model's rotation chain (its angles in chain
// order, the number of stand axes, the instrument's and the channels' input axes), and
// the sentence that says why a model without kinematics has none.
#include "reports/latex_stand.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "fixtures/models.h"
#include "reports/latex.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid;

namespace {

reports::SourceNames names_of(const symbolic::Model& m) {
  reports::SourceNames n;
  n.symbols = reports::tex_names(m);
  for (const auto& g : m.groups) n.vectors.insert(g.name);
  for (const auto& d : m.definitions) (d.value.is_scalar() ? n.scalars : n.matrices).insert(d.name);
  return n;
}

// The symbols of the stand's rotations (the circles' nodes), in the order of the figure.
std::vector<std::string> turn_symbols(const std::string& tex) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t a = tex.find("\\node[standturn]", at), b = tex.find("\\node[standmount]", at);
    const std::size_t n = std::min(a, b);
    if (n == std::string::npos) break;
    const std::size_t open = tex.find("{$", n), close = tex.find("$}", open);
    out.push_back(tex.substr(open + 2, close - open - 2));
    at = close;
  }
  return out;
}

// A column as the figure writes it, (a, b, c)^T, with the language's separator.
std::string column(const std::vector<std::string>& v, reports::Lang lang = reports::Lang::En) {
  std::string s = "\\left(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(reports::number_separator(lang)) : "") + v[i];
  return s + "\\right)^{\\mathsf T}";
}

std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

std::string figure(const std::string& model, reports::Lang lang = reports::Lang::En) {
  const symbolic::Model m = symbolic::load_model_file(testing::shipped_model_path(model));
  return reports::stand_figure_latex(m, names_of(m), lang);
}

}  // namespace

TEST_CASE("stand figure: the seed's kinematic chain, outer to inner", "[reports][stand]") {
  const symbolic::Model m = symbolic::load_model_file(testing::shipped_model_path("dtg-horizontal-stand-kinematic"));
  const auto chain = reports::stand_chain(m, names_of(m), reports::Lang::En);
  REQUIRE(chain);
  CHECK(chain->definition == "P");
  // rot(v, er3) rot(o, er1) rot(o, alpha2) rot(v, gP) rot(u, alpha1) P0 rot(X, PsiX) rot(Z, PsiZ)
  using K = reports::StandLink::Kind;
  const std::vector<K> kinds = {K::Small, K::Small, K::Rotation, K::Small, K::Rotation, K::Fixed, K::Small, K::Small};
  REQUIRE(chain->links.size() == kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) CHECK(chain->links[i].kind == kinds[i]);
  CHECK(chain->links[2].angle_names == std::vector<std::string>{"alpha2"});
  CHECK(chain->links[4].angle_names == std::vector<std::string>{"alpha1"});
  // The outer axis is o = (sin A, cos A, 0) at zero angles, the inner one u, up.
  CHECK(chain->links[2].direction == column({"\\sin A", "\\cos A", "0"}));
  CHECK(chain->links[4].direction == column({"0", "0", "1"}));
  // The mounting misalignments follow P0: their axes are the instrument's X and Z.
  CHECK(chain->links[6].direction == column({"\\sin A", "\\cos A", "0"}));
  CHECK(chain->links[7].direction == column({"\\cos A", "-\\sin A", "0"}));
  REQUIRE(chain->axes.size() == 3);
  CHECK(chain->axes[1] == column({"0", "0", "1"}));
  REQUIRE(chain->inputs.size() == 1);
  CHECK(chain->inputs[0].axis == "Y");
  CHECK(chain->inputs[0].sensed == "\\boldsymbol{\\Omega}_{L}");
}

TEST_CASE("stand figure: every kinematic model names its angles in chain order", "[reports][stand]") {
  struct Case {
    const char* model;
    std::vector<std::string> turns;  // the angles' LaTeX, outer to inner
    std::vector<std::string> inputs;  // channel: axis
  };
  const std::vector<Case> cases = {
      {"dtg-horizontal-stand-kinematic", {"\\alpha_2", "\\alpha_1"}, {"I_Y:Y"}},
      {"dtg-two-channel", {"\\alpha_2", "\\alpha_1"}, {"I_Y:Y", "I_Z:Z"}},
      {"dtg-vertical-stand", {"\\alpha_2", "\\alpha_1"}, {"I_Y:Y"}},
      {"gyro-triad-three-axis", {"\\alpha_3", "\\alpha_2", "\\alpha_1"}, {"W_X:X", "W_Y:Y", "W_Z:Z"}},
      {"strapdown-two-axis", {"\\alpha_2", "\\alpha_1"}, {"W_X:X", "W_Y:Y", "W_Z:Z", "F_X:X", "F_Y:Y", "F_Z:Z"}},
      {"accelerometer-triad-six-position", {"\\alpha_2", "\\alpha_1"}, {"a_X:X", "a_Y:Y", "a_Z:Z"}},
      {"gyro-triad-single-axis-mountings", {"t", "M"}, {"W_X:X", "W_Y:Y", "W_Z:Z"}},
  };
  for (const auto& c : cases) {
    INFO(c.model);
    const symbolic::Model m = symbolic::load_model_file(testing::shipped_model_path(c.model));
    const auto chain = reports::stand_chain(m, names_of(m), reports::Lang::En);
    REQUIRE(chain);
    std::vector<std::string> inputs;
    for (const auto& in : chain->inputs) inputs.push_back(in.channel + ":" + in.axis);
    CHECK(inputs == c.inputs);
    for (const auto lang : {reports::Lang::En, reports::Lang::Ru}) {
      const std::string tex = figure(c.model, lang);
      CHECK(turn_symbols(tex) == c.turns);
      CHECK(occurrences(tex, "\\node[standturn]") + occurrences(tex, "\\node[standmount]") == c.turns.size());
      CHECK(occurrences(tex, "\\begin{tikzpicture}") == 1);
      CHECK_THAT(tex, Catch::Contains("\\label{fig:stand}"));
      CHECK_THAT(tex, Catch::Contains("\\ref{fig:stand}"));
      CHECK_THAT(tex, Catch::Contains("\\caption{"));
    }
  }
}

TEST_CASE("stand figure: the roles and directions of the axes", "[reports][stand]") {
  // Three axes: outer, middle, inner; the vertical stand's inner axis along east at zero.
  const std::string three = figure("gyro-triad-three-axis");
  CHECK(three.find("outer axis") < three.find("middle axis"));
  CHECK(three.find("middle axis") < three.find("inner axis"));
  const std::string vertical = figure("dtg-vertical-stand");
  CHECK_THAT(vertical, Catch::Contains("\\mathbf{e} = " + column({"1", "0", "0"})));
  CHECK_THAT(vertical, Catch::Contains("\\mathbf{u} = " + column({"0", "0", "1"})));
  // The base vectors, and the measured vector of each channel.
  CHECK_THAT(vertical, Catch::Contains("\\boldsymbol{\\Omega}_{L} = " + column({"0", "U_{N}", "U_{L}"})));
  CHECK_THAT(vertical, Catch::Contains("\\mathbf{g}_{L} = " + column({"0", "0", "-1"})));
  CHECK_THAT(vertical, Catch::Contains("$I_{Y}$ ($\\boldsymbol{\\Omega}_{L}$)"));
  // The mounting: a double circle with the discrete angle's values.
  const std::string mountings = figure("gyro-triad-single-axis-mountings", reports::Lang::Ru);
  CHECK(occurrences(mountings, "\\node[standmount]") == 1);
  const std::string sep = reports::number_separator(reports::Lang::Ru);
  CHECK_THAT(mountings, Catch::Contains("M \\in \\{0^\\circ" + sep + "120^\\circ" + sep + "240^\\circ\\}"));
  CHECK_THAT(mountings, Catch::Contains("ось стенда"));
  // The accelerometers measure f_L; the seed's small errors are marked, not drawn as axes.
  CHECK_THAT(figure("accelerometer-triad-six-position"), Catch::Contains("$a_{X}$ ($\\mathbf{f}_{L}$)"));
  const std::string seed = figure("dtg-horizontal-stand-kinematic");
  CHECK(occurrences(seed, "\\node[standsmall]") == 3);
  CHECK_THAT(seed, Catch::Contains("\\varepsilon_{r3}$ about $\\mathbf{v}$"));
  // The misalignments after every turn turn with the instrument: about its axes X and Z by
  // name (their directions at zero angles are those axes'). The stand's error about o lies
  // along X at zero angles too, but stays with the base: named o, never X.
  CHECK_THAT(seed, Catch::Contains("$\\Psi_X$ about $X$, $\\Psi_Z$ about $Z$"));
  CHECK_THAT(seed, Catch::Contains("\\varepsilon_{r1}$ about $\\mathbf{o}$"));
  CHECK_THAT(figure("dtg-vertical-stand", reports::Lang::Ru), Catch::Contains("$\\Psi_X$ вокруг $X$"));
}

TEST_CASE("stand figure: factors in parentheses and through definitions", "[reports][stand]") {
  // The outer rotation a definition of its own, the rest in parentheses: the same chain.
  const symbolic::Model m = symbolic::load_model_text(R"(name: nested
angles:
  a: {latex: 'a', description: outer}
  b: {latex: 'b', description: inner}
parameters:
  x: [x0, x1]
linearize: true
definitions:
  e: [1, 0, 0]
  R: rot(e, a)
  P: R * (rot([0, 1, 0], x1) * rot([0, 0, 1], b))
measurements:
  y: x0 + dot(col(P, 1), [0, 0, 1])
)",
                                                      "nested.yaml");
  const auto chain = reports::stand_chain(m, names_of(m), reports::Lang::En);
  REQUIRE(chain);
  REQUIRE(chain->links.size() == 3);
  CHECK(chain->links[0].angle_names == std::vector<std::string>{"a"});
  CHECK(chain->links[1].kind == reports::StandLink::Kind::Small);
  CHECK(chain->links[2].angle_names == std::vector<std::string>{"b"});
  CHECK(chain->links[2].direction == column({"0", "0", "1"}));
  REQUIRE(chain->inputs.size() == 1);
  CHECK(chain->inputs[0].axis == "X");
  CHECK(chain->inputs[0].sensed == column({"0", "0", "1"}));  // no base vector named for it
  CHECK(turn_symbols(reports::stand_figure_latex(m, names_of(m), reports::Lang::En)) == std::vector<std::string>{"a", "b"});
}

TEST_CASE("stand figure: a model without kinematics says why it has none", "[reports][stand]") {
  for (const char* model : {"dtg-horizontal-stand"}) {
    INFO(model);
    const symbolic::Model m = symbolic::load_model_file(testing::shipped_model_path(model));
    CHECK_FALSE(reports::stand_chain(m, names_of(m), reports::Lang::En));
    const std::string en = figure(model), ru = figure(model, reports::Lang::Ru);
    CHECK_THAT(en, Catch::Contains("so the report has no figure of the stand"));
    CHECK_THAT(ru, Catch::Contains("кинематическая схема стенда не приводится"));
    CHECK_THAT(en, !Catch::Contains("tikzpicture"));
  }
  // A chain that is no product of rotations in the angles (a constant rotation only) is none.
  const symbolic::Model m = symbolic::load_model_text(R"(name: fixed-turn
angles:
  t: {description: table}
parameters:
  b: [b0]
definitions:
  P: rot([0, 0, 1], 30*deg)
measurements:
  y: b0 + cos(t) + entry(P, 1, 1)
)",
                                                      "fixed-turn.yaml");
  CHECK_FALSE(reports::stand_chain(m, names_of(m), reports::Lang::En));
}

TEST_CASE("stand figure: the report refers to it in both languages", "[reports][stand]") {
  const symbolic::Model m = symbolic::load_model_file(testing::shipped_model_path("gyro-triad-three-axis"));
  const symbolic::Analysis a = symbolic::analyze(m);
  for (const auto lang : {reports::Lang::En, reports::Lang::Ru}) {
    reports::LatexOptions o;
    o.lang = lang;
    const std::string tex = reports::analysis_latex(a, nullptr, o);
    CHECK_THAT(tex, Catch::Contains(lang == reports::Lang::En ? "Figure~\\ref{fig:stand}" : "рис.~\\ref{fig:stand}"));
    CHECK_THAT(tex, Catch::Contains("\\usetikzlibrary{arrows.meta,plotmarks}"));
    // The chain typeset as mathematics, not as the model's function names.
    CHECK_THAT(tex, Catch::Contains("\\mathbf{R}_{\\mathbf{u}}\\left(\\alpha_3\\right)"));
    CHECK_THAT(tex, !Catch::Contains("operatorname{rot}"));
    CHECK_THAT(tex, !Catch::Contains("operatorname{entry}"));
  }
}

}  // namespace HARMONID_TEST_UNIT
