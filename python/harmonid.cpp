// The extension module harmonid._harmonid: the library layers for Python. Each call takes a
// model and plain values and returns what the command's --json writes (reports/*.h), as
// text that harmonid/__init__.py parses, so the Python fields are the command's. The work
// is the command's functions below cli/: symbolic::analyze, numeric::verify_program,
// numeric::analysis_with_fixed_angles with numeric::run_design or numeric::compare_designs,
// numeric::simulate, numeric::estimate, numeric::report_study with reports::report_latex;
// so are the checks of the input that are not the reading of options (a model by name,
// the constants of set=, the bounds on starts and resolution, a report's file name), and
// analyze's numeric checks and claims (numeric::confirm_analysis): nothing here repeats
// what cli/ decides.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "numeric/checks.h"
#include "numeric/claims.h"
#include "numeric/criteria.h"
#include "numeric/design.h"
#include "numeric/estimate.h"
#include "numeric/fixed_angles.h"
#include "numeric/least_squares.h"
#include "numeric/program.h"
#include "numeric/report_study.h"
#include "numeric/simulate.h"
#include "numeric/truth.h"
#include "numeric/verify.h"
#include "reports/claims.h"
#include "reports/design.h"
#include "reports/estimate.h"
#include "reports/json.h"
#include "reports/language.h"
#include "reports/output.h"
#include "reports/report.h"
#include "reports/simulate.h"
#include "reports/verify.h"
#include "symbolic/analysis.h"
#include "symbolic/errors.h"
#include "symbolic/model.h"
#include "symbolic/model_file.h"

namespace py = pybind11;
using namespace harmonid;

namespace {

using Values = std::map<std::string, double>;

// GiNaC's expressions share reference counts without locks (its numbers 0 and 1 are shared
// by every expression): one call at a time, with the GIL released so that other Python
// threads run meanwhile, and a model is destroyed under the same lock.
std::mutex& engine() {
  static std::mutex m;
  return m;
}

class Call {
 public:
  Call() : lock_(engine()) {}

 private:
  py::gil_scoped_release release_;  // released before the lock is taken, taken back after it is let go
  std::lock_guard<std::mutex> lock_;
};

struct LockedDelete {
  void operator()(symbolic::Model* m) const {
    std::lock_guard<std::mutex> lock(engine());
    delete m;
  }
};
using ModelHolder = std::unique_ptr<symbolic::Model, LockedDelete>;

// `harmonid analyze --json`: the analysis and, unless `checks` is false, its numeric checks.
std::string analyze_json(const symbolic::Model& m, const Values& fix, const Values& set, unsigned seed,
                         bool checks) {
  Call call;
  m.check_overrides(set);
  symbolic::AnalysisOptions ao;
  ao.fix = fix;
  ao.seed = seed;
  ao.set = set;
  const symbolic::Analysis a = symbolic::analyze(m, ao);
  return reports::analyze_json(a, numeric::confirm_analysis(a, set, seed, checks)).dump(2);
}

// `harmonid verify --json` of a program CSV: a file (`is_path`) or its text.
std::string verify_json(const symbolic::Model& m, const std::string& program, bool is_path, const Values& fix,
                        const Values& set) {
  Call call;
  m.check_overrides(set);
  const numeric::Program p =
      is_path ? numeric::read_program_csv(program, m) : numeric::parse_program_csv(program, "<program>", m);
  symbolic::AnalysisOptions ao;
  ao.fix = numeric::fixed_angle_values(m, p, fix);
  const symbolic::Analysis a = symbolic::analyze(m, ao);
  const numeric::Verification v = numeric::verify_program(a, p, m.constant_values(set));
  return reports::verify_json(v).dump(2);
}

// `harmonid design --json` of a grid (a count per program angle) or of `positions` free
// positions; `step` NaN chooses the step as the command does; `resolution` as --resolution
// where `resolution_given` (the command's default, 0.01 deg, where not).
std::string design_json(const symbolic::Model& m, const Values& fix, const Values& set, const std::string& criterion,
                        long positions, const Values& grid, double step, unsigned seed, int starts,
                        bool resolution_given, double resolution) {
  Call call;
  m.check_overrides(set);
  const numeric::CriterionKind kind = numeric::parse_criterion(criterion);
  const bool free = positions >= 0;
  if (free == !grid.empty())
    throw InputError(Place{"", "design", 0, 0}, "give the design space: grid={NAME: COUNT, ...} (a count per "
                                                "program angle) or positions=N, not both");
  if (free && positions == 0) throw InputError(Place{"", "positions=0", 0, 0}, "a program needs at least one position");
  numeric::check_starts(starts, fmt::format("starts={}", starts));
  if (resolution_given) {
    const std::string at = fmt::format("resolution={}", resolution);
    numeric::check_resolution(resolution, at);
  }
  const std::vector<std::size_t> counts =
      free ? std::vector<std::size_t>{} : numeric::grid_counts(m, grid, false, "--grid");
  const numeric::FixedAngleAnalysis f = numeric::analysis_with_fixed_angles(m, fix);
  const numeric::DesignSetup setup = numeric::design_setup(f, m.constant_values(set), kind, step);
  numeric::DesignRequest request;
  request.grid = counts;
  request.positions = free ? static_cast<std::size_t>(positions) : 0;
  request.exchange.seed = seed;
  request.exchange.starts = starts;
  if (resolution_given) request.resolution_deg = resolution;
  const numeric::DesignResult r = numeric::run_design(setup, request);
  return reports::design_json(setup, r).dump(2);
}

// `harmonid design --compare --json`: the study of grid, free and equally spaced programs
// over the sizes of numeric::comparison_grids, from the counts given in `grid` (any angles);
// `resolution` as design_json's.
std::string compare_json(const symbolic::Model& m, const Values& fix, const Values& set, const std::string& criterion,
                         const Values& grid, double step, unsigned seed, int starts, bool resolution_given,
                         double resolution) {
  Call call;
  m.check_overrides(set);
  const numeric::CriterionKind kind = numeric::parse_criterion(criterion);
  numeric::check_starts(starts, fmt::format("starts={}", starts));
  if (resolution_given) numeric::check_resolution(resolution, fmt::format("resolution={}", resolution));
  const std::vector<std::size_t> counts =
      grid.empty() ? std::vector<std::size_t>{} : numeric::grid_counts(m, grid, true, "--grid");
  const numeric::FixedAngleAnalysis f = numeric::analysis_with_fixed_angles(m, fix);
  const numeric::DesignSetup setup = numeric::design_setup(f, m.constant_values(set), kind, step);
  numeric::ExchangeOptions eo;
  eo.seed = seed;
  eo.starts = starts;
  const numeric::Comparison c =
      numeric::compare_designs(setup, numeric::comparison_grids(f.analysis, counts), eo,
                               resolution_given ? resolution : numeric::DesignRequest{}.resolution_deg);
  return reports::comparison_json(setup, c).dump(2);
}

// The estimator's options as the commands read them: --fix, --set (checked), --omit.
numeric::EstimatorOptions estimator_options(const symbolic::Model& m, const Values& fix, const Values& set,
                                            const std::vector<std::string>& omit) {
  m.check_overrides(set);
  numeric::EstimatorOptions eo;
  eo.fix = fix;
  eo.set = set;
  eo.omit = omit;
  return eo;
}

// `harmonid simulate --json`: the program and the truth are files (`*_is_path`) or their
// text (named <program> and <truth>); `write_data` as --write-data (empty: none).
std::string simulate_json(const symbolic::Model& m, const std::string& program, bool program_is_path,
                          const std::string& truth, bool truth_is_path, const Values& fix, const Values& set,
                          const std::vector<std::string>& omit, long long trials, std::uint64_t seed,
                          const std::string& write_data) {
  Call call;
  const auto columns = numeric::DataColumns::Optional;
  const numeric::Program p = program_is_path ? numeric::read_program_csv(program, m, columns)
                                             : numeric::parse_program_csv(program, "<program>", m, columns);
  const numeric::Truth t = truth_is_path ? numeric::read_truth_file(truth, m) : numeric::parse_truth(truth, "<truth>", m);
  numeric::SimulateOptions so;
  so.estimator = estimator_options(m, fix, set, omit);
  so.trials = static_cast<std::size_t>(std::max(0LL, trials));  // below 1: the numeric layer's message
  so.seed = seed;
  const numeric::Simulation s = numeric::simulate(m, p, t, so);
  if (!write_data.empty()) reports::write_output(write_data, numeric::first_trial_csv(s, p));
  return reports::simulate_json(s).dump(2);
}

// `harmonid estimate --json` of a data CSV: a file (`is_path`) or its text (named <data>).
std::string estimate_json(const symbolic::Model& m, const std::string& data, bool is_path, const Values& fix,
                          const Values& set, const std::vector<std::string>& omit) {
  Call call;
  const auto columns = numeric::DataColumns::Required;
  const numeric::Program d =
      is_path ? numeric::read_program_csv(data, m, columns) : numeric::parse_program_csv(data, "<data>", m, columns);
  const numeric::Estimate e = numeric::estimate(m, d, estimator_options(m, fix, set, omit));
  return reports::estimate_json(e).dump(2);
}

// `harmonid report -o PATH`; false when a numeric check failed (the command's exit status 3).
bool report(const symbolic::Model& m, const std::string& path, const Values& fix, const Values& set, unsigned seed,
            const std::string& lang, bool explain, const std::vector<std::string>& criteria,
            const std::string& compare, double step, int starts, double resolution, bool programs,
            bool exercises) {
  Call call;
  const reports::Lang l = reports::parse_lang(lang);
  reports::check_report_path(path);
  numeric::check_resolution(resolution, fmt::format("resolution={}", resolution));
  m.check_overrides(set);
  symbolic::AnalysisOptions ao;
  ao.fix = fix;
  ao.seed = seed;
  ao.set = set;
  const symbolic::Analysis a = symbolic::analyze(m, ao);
  numeric::ReportStudyOptions o;
  o.criteria.clear();
  for (const auto& c : criteria) o.criteria.push_back(numeric::parse_criterion(c));
  o.compare = numeric::parse_criterion(compare);
  o.step_deg = step;
  o.starts = starts;
  o.seed = seed;
  o.resolution_deg = resolution;
  o.programs = programs;
  o.truth_file = numeric::truth_file_beside(m.file);
  const numeric::ReportStudy study = numeric::report_study(m, a, fix, set, o);
  reports::write_report(path, reports::report_latex(a, study, l, explain, exercises));
  return !study.checks || study.checks->all_passed();
}

ModelHolder load_file(const std::string& model, const std::string& models_dir) {
  Call call;
  return ModelHolder(new symbolic::Model(symbolic::load_model_file(symbolic::resolve_model_file(model, models_dir))));
}

ModelHolder load_text(const std::string& text, const std::string& file) {
  Call call;
  return ModelHolder(new symbolic::Model(symbolic::load_model_text(text, file)));
}

}  // namespace

PYBIND11_MODULE(_harmonid, mod) {
  mod.doc() = "harmonid's library layers; use the package harmonid";
  // Bad input: the one line the command prints after "harmonid: ".
  py::register_exception<InputError>(mod, "InputError", PyExc_ValueError);

  py::class_<symbolic::Model, ModelHolder>(mod, "Model")
      .def_readonly("name", &symbolic::Model::name)
      .def_readonly("title", &symbolic::Model::title)
      .def_readonly("file", &symbolic::Model::file)
      .def_property_readonly("angles",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (const auto& a : m.angles) out.push_back(a.name);
                               return out;
                             })
      .def_property_readonly("program_angles",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (std::size_t j : m.program_angles()) out.push_back(m.angles[j].name);
                               return out;
                             })
      .def_property_readonly("fixed_angles",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (const auto& a : m.angles)
                                 if (a.fixed) out.push_back(a.name);
                               return out;
                             })
      .def_property_readonly("parameters",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (const auto& p : m.parameters) out.push_back(p.name);
                               return out;
                             })
      .def_property_readonly("constants",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (const auto& c : m.constants) out.push_back(c.name);
                               return out;
                             })
      .def_property_readonly("channels",
                             [](const symbolic::Model& m) {
                               std::vector<std::string> out;
                               for (const auto& c : m.channels) out.push_back(c.name);
                               return out;
                             })
      .def_property_readonly("data_channels", &symbolic::Model::written_channels);

  mod.def("load_file", &load_file, py::arg("model"), py::arg("models_dir"));
  mod.def("load_text", &load_text, py::arg("text"), py::arg("file"));
  mod.def("analyze_json", &analyze_json, py::arg("model"), py::arg("fix"), py::arg("set"), py::arg("seed"),
          py::arg("checks"));
  mod.def("verify_json", &verify_json, py::arg("model"), py::arg("program"), py::arg("is_path"), py::arg("fix"),
          py::arg("set"));
  mod.def("design_json", &design_json, py::arg("model"), py::arg("fix"), py::arg("set"), py::arg("criterion"),
          py::arg("positions"), py::arg("grid"), py::arg("step"), py::arg("seed"), py::arg("starts"),
          py::arg("resolution_given"), py::arg("resolution"));
  mod.def("compare_json", &compare_json, py::arg("model"), py::arg("fix"), py::arg("set"), py::arg("criterion"),
          py::arg("grid"), py::arg("step"), py::arg("seed"), py::arg("starts"), py::arg("resolution_given"),
          py::arg("resolution"));
  mod.def("simulate_json", &simulate_json, py::arg("model"), py::arg("program"), py::arg("program_is_path"),
          py::arg("truth"), py::arg("truth_is_path"), py::arg("fix"), py::arg("set"), py::arg("omit"),
          py::arg("trials"), py::arg("seed"), py::arg("write_data"));
  mod.def("estimate_json", &estimate_json, py::arg("model"), py::arg("data"), py::arg("is_path"), py::arg("fix"),
          py::arg("set"), py::arg("omit"));
  mod.def("report", &report, py::arg("model"), py::arg("path"), py::arg("fix"), py::arg("set"), py::arg("seed"),
          py::arg("lang"), py::arg("explain"), py::arg("criteria"), py::arg("compare"), py::arg("step"),
          py::arg("starts"), py::arg("resolution"), py::arg("programs"), py::arg("exercises"));
}
