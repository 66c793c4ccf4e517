// The in-process stages of harmonid, one benchmark each, on the shipped seed model (A left
// symbolic, and A = 90 deg where a stage needs every fixed angle to have a value):
// model loading, harmonic normal form, block decomposition, exact identifiability,
// invariance, minimum distinct values, the whole analysis, fast numeric evaluation, the
// numeric checks, verify, design (grid and free, 1 deg candidates) and report generation
// (text, JSON, LaTeX; PDF through TeX when installed).
//
// Extra model files given after the benchmark flags (`harmonid_bench [flags] a.yaml ...`)
// get a load and a whole-analysis benchmark each: bench/run.sh uses this for the scaling
// family.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "numeric/checks.h"
#include "numeric/design.h"
#include "numeric/evaluator.h"
#include "numeric/program.h"
#include "numeric/verify.h"
#include "reports/json.h"
#include "reports/latex.h"
#include "reports/pdf.h"
#include "reports/text.h"
#include "symbolic/analysis.h"
#include "symbolic/model_file.h"

namespace {

using namespace harmonid;

const std::string kModels = HARMONID_MODELS_DIR;
const std::string kSeed = kModels + "/dtg-horizontal-stand.yaml";

const symbolic::Model& seed() {
  static const symbolic::Model m = symbolic::load_model_file(kSeed);
  return m;
}

symbolic::AnalysisOptions at(double a_deg) {
  symbolic::AnalysisOptions o;
  o.fix["A"] = a_deg;
  return o;
}

// A symbolic (the full analysis with invariance) and A = 90 (the numeric stages).
const symbolic::Analysis& seed_symbolic() {
  static const symbolic::Analysis a = symbolic::analyze(seed());
  return a;
}
const symbolic::Analysis& seed_a90() {
  static const symbolic::Analysis a = symbolic::analyze(seed(), at(90));
  return a;
}
const std::map<std::string, double>& constants() {
  static const auto c = seed().constant_values();
  return c;
}

void BM_LoadModel(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(symbolic::load_model_file(kSeed));
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMicrosecond);

// Regressors (affine split) and the harmonic normal form of every regressor.
void BM_HarmonicNormalForm(benchmark::State& st) {
  const symbolic::Model& m = seed();
  for (auto _ : st) {
    const symbolic::Problem p = symbolic::prepare(m, symbolic::extract_regressors(m), {});
    benchmark::DoNotOptimize(symbolic::coefficient_matrix(p));
  }
}
BENCHMARK(BM_HarmonicNormalForm)->Unit(benchmark::kMicrosecond);

void BM_Decomposition(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  for (auto _ : st) {
    benchmark::DoNotOptimize(symbolic::modulation(a.problem));
    benchmark::DoNotOptimize(symbolic::decompose(a.problem, a.matrix));
  }
}
BENCHMARK(BM_Decomposition)->Unit(benchmark::kMicrosecond);

// Rank, null space, identifiable combinations, and (Arg 1) the conditions on the constants.
void BM_Identifiability(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  const bool conditions = st.range(0) != 0;
  for (auto _ : st) benchmark::DoNotOptimize(symbolic::identify(a.problem, a.matrix, conditions));
}
BENCHMARK(BM_Identifiability)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Invariance(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  for (auto _ : st) benchmark::DoNotOptimize(symbolic::invariance(a.problem, a.matrix, a.identifiability));
}
BENCHMARK(BM_Invariance)->Unit(benchmark::kMicrosecond);

void BM_MinimumDistinctValues(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  for (auto _ : st)
    benchmark::DoNotOptimize(symbolic::grid_conditions(a.problem, a.matrix, a.identifiability, 1));
}
BENCHMARK(BM_MinimumDistinctValues)->Unit(benchmark::kMicrosecond);

void BM_Gramian(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  for (auto _ : st) benchmark::DoNotOptimize(symbolic::gramian(a.problem, a.matrix, a.identifiability.rank));
}
BENCHMARK(BM_Gramian)->Unit(benchmark::kMicrosecond);

// The whole symbolic analysis (what `harmonid analyze` computes before the numeric checks):
// Arg 0 with A symbolic, Arg 90 at A = 90 deg.
void BM_Analysis(benchmark::State& st) {
  const symbolic::Model& m = seed();
  const symbolic::AnalysisOptions o = st.range(0) == 0 ? symbolic::AnalysisOptions{} : at(90);
  for (auto _ : st) benchmark::DoNotOptimize(symbolic::analyze(m, o));
}
BENCHMARK(BM_Analysis)->Arg(0)->Arg(90)->Unit(benchmark::kMicrosecond);

// The regressor matrix of a full 1 deg grid (360 x 360 positions) from the normal form.
void BM_NumericEvaluation(benchmark::State& st) {
  const numeric::Evaluator ev(seed_a90().problem, constants());
  std::vector<numeric::Position> positions;
  for (int i = 0; i < 360; ++i)
    for (int j = 0; j < 360; ++j) positions.push_back({numeric::radians(i), numeric::radians(j)});
  for (auto _ : st) benchmark::DoNotOptimize(ev.matrix(positions));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * positions.size()));
}
BENCHMARK(BM_NumericEvaluation)->Unit(benchmark::kMillisecond);

void BM_NumericChecks(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  for (auto _ : st) benchmark::DoNotOptimize(numeric::check_analysis(a, constants(), 1));
}
BENCHMARK(BM_NumericChecks)->Unit(benchmark::kMicrosecond);

void BM_Verify(benchmark::State& st) {
  const symbolic::Analysis& a = seed_a90();
  const numeric::Program prog =
      numeric::read_program_csv(kModels + "/programs/dtg-3x6.csv", seed());
  for (auto _ : st) benchmark::DoNotOptimize(numeric::verify_program(a, prog, constants()));
}
BENCHMARK(BM_Verify)->Unit(benchmark::kMicrosecond);

// Design setup on 1 deg candidates (360 x 360) and the approximate optimum, D criterion.
void BM_DesignSetup(benchmark::State& st) {
  for (auto _ : st)
    benchmark::DoNotOptimize(numeric::design_setup(seed_a90(), constants(), numeric::CriterionKind::D, 1));
}
BENCHMARK(BM_DesignSetup)->Unit(benchmark::kMillisecond);

const numeric::DesignSetup& setup(numeric::CriterionKind k) {
  static std::map<numeric::CriterionKind, numeric::DesignSetup> s;
  auto it = s.find(k);
  if (it == s.end()) it = s.emplace(k, numeric::design_setup(seed_a90(), constants(), k, 1)).first;
  return it->second;
}

void BM_ApproximateOptimum(benchmark::State& st) {
  const numeric::DesignSetup& s = setup(numeric::CriterionKind::D);
  for (auto _ : st) benchmark::DoNotOptimize(numeric::approximate_optimum(s, 1));
}
BENCHMARK(BM_ApproximateOptimum)->Unit(benchmark::kMillisecond);

// The 18-position designs of `harmonid design`: Arg 0 free, Arg 1 a 3 x 6 grid; D and Ds.
void design(benchmark::State& st, numeric::CriterionKind k) {
  const numeric::DesignSetup& s = setup(k);
  numeric::DesignRequest r;
  if (st.range(0) == 0)
    r.positions = 18;
  else
    r.grid = {3, 6};
  for (auto _ : st) benchmark::DoNotOptimize(numeric::run_design(s, r));
}
void BM_DesignD(benchmark::State& st) { design(st, numeric::CriterionKind::D); }
void BM_DesignDs(benchmark::State& st) { design(st, numeric::CriterionKind::Ds); }
BENCHMARK(BM_DesignD)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignDs)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ReportText(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  const numeric::NumericChecks c = numeric::check_analysis(a, constants(), 1);
  for (auto _ : st) benchmark::DoNotOptimize(reports::analysis_text(a, &c));
}
BENCHMARK(BM_ReportText)->Unit(benchmark::kMicrosecond);

void BM_ReportJson(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  const numeric::NumericChecks c = numeric::check_analysis(a, constants(), 1);
  for (auto _ : st) benchmark::DoNotOptimize(reports::analysis_json(a, &c).dump(2));
}
BENCHMARK(BM_ReportJson)->Unit(benchmark::kMicrosecond);

void BM_ReportLatex(benchmark::State& st) {
  const symbolic::Analysis& a = seed_symbolic();
  const numeric::NumericChecks c = numeric::check_analysis(a, constants(), 1);
  for (auto _ : st) benchmark::DoNotOptimize(reports::analysis_latex(a, &c));
}
BENCHMARK(BM_ReportLatex)->Unit(benchmark::kMicrosecond);

// The LaTeX source through pdflatex: skipped where no TeX is installed.
void BM_ReportPdf(benchmark::State& st) {
  if (!reports::tex_available()) {
    st.SkipWithError("no TeX engine installed");
    return;
  }
  const symbolic::Analysis& a = seed_symbolic();
  const numeric::NumericChecks c = numeric::check_analysis(a, constants(), 1);
  const std::string latex = reports::analysis_latex(a, &c);
  for (auto _ : st) benchmark::DoNotOptimize(reports::compile_pdf(latex, "bench.pdf"));
}
BENCHMARK(BM_ReportPdf)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

namespace {

// The work of the sympy peer alone (bench/peers/sympy_peer.py), for a like-for-like ratio:
// harmonic normal form, coefficient matrix, blocks, and the exact rank of every component by
// elimination over the field (no modular shortcut, no null space, conditions or the rest).
std::size_t peer_work(const symbolic::Model& m, const std::map<std::string, double>& fix) {
  const symbolic::Problem p = symbolic::prepare(m, symbolic::extract_regressors(m), fix);
  const symbolic::CoefficientMatrix c = symbolic::coefficient_matrix(p);
  benchmark::DoNotOptimize(symbolic::decompose(p, c));
  std::size_t rank = 0;
  for (const auto& comp : symbolic::components(c, p.parameter_count()))
    rank += symbolic::exact_rank(symbolic::restrict_columns(c.field, comp), comp.size());
  return rank;
}

void BM_PeerWork(benchmark::State& st) {
  const symbolic::Model& m = seed();
  std::map<std::string, double> fix;
  if (st.range(0) != 0) fix["A"] = static_cast<double>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(peer_work(m, fix));
}
BENCHMARK(BM_PeerWork)->Arg(0)->Arg(90)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // The remaining arguments are model files: load and whole analysis of each.
  for (int i = 1; i < argc; ++i) {
    const std::string path = argv[i];
    benchmark::RegisterBenchmark(("BM_LoadModel/" + path).c_str(), [path](benchmark::State& st) {
      for (auto _ : st) benchmark::DoNotOptimize(symbolic::load_model_file(path));
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_AnalyzeModel/" + path).c_str(), [path](benchmark::State& st) {
      const symbolic::Model m = symbolic::load_model_file(path);
      for (auto _ : st) benchmark::DoNotOptimize(symbolic::analyze(m));
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PeerWorkModel/" + path).c_str(), [path](benchmark::State& st) {
      const symbolic::Model m = symbolic::load_model_file(path);
      for (auto _ : st) benchmark::DoNotOptimize(peer_work(m, {}));
    })->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
