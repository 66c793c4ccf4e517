#include "numeric/simulate.h"
#include "numeric/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "symbolic/errors.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

namespace {

constexpr std::size_t kMaxTrials = 100000000;

// Welford's running mean and variance: stable when the bias dwarfs the spread.
struct Running {
  double mean = 0, m2 = 0;
  std::size_t n = 0;
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
  }
  double std() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : kNaN; }
};

Statistics statistics(const Running& r, double truth, double predicted_var, double predicted_bias,
                      double program_bias, std::size_t trials) {
  Statistics s;
  s.truth = truth;
  s.mean = r.mean;
  s.mean_error = r.mean - truth;
  s.std = r.std();
  s.predicted_std = std::sqrt(std::max(predicted_var, 0.0));
  s.standard_error = s.predicted_std / std::sqrt(static_cast<double>(trials));
  s.predicted_bias = predicted_bias;
  s.program_bias = program_bias;
  const double expected = std::isnan(predicted_bias) ? program_bias : predicted_bias;
  const double off = s.mean_error - expected;
  // With no noise at all the estimate is exact: any deviation is rounding.
  s.z = s.standard_error > 0 ? off / s.standard_error : 0.0;
  return s;
}

}  // namespace

Simulation simulate(const symbolic::Model& model, const Program& program, const Truth& truth,
                    const SimulateOptions& options) {
  if (options.trials < 1 || options.trials > kMaxTrials)
    throw InputError(Place{"", "--trials", 0, 0}, "the number of trials must be 1 to 100000000");
  if (truth.values.size() != model.parameters.size())
    throw std::invalid_argument("the truth does not belong to this model");
  Simulation s;
  s.program_file = program.file;
  s.positions = program.rows.size();
  s.truth = truth;
  s.trials = options.trials;
  s.seed = options.seed;
  const std::vector<Position> positions = program.positions();
  s.measurements = positions.size();
  const std::map<std::string, double> fixed =
      fixed_angle_values(model, program, options.estimator.fix);
  s.estimator = make_estimator(model, positions, std::vector<double>(positions.size(), 1.0), fixed,
                               options.estimator);
  const Estimator& e = s.estimator;
  const std::size_t np = model.parameters.size(), nc = e.channels();
  const Eigen::Index rows = e.full.rows();

  Eigen::VectorXd x(static_cast<Eigen::Index>(np));
  for (std::size_t q = 0; q < np; ++q) x(static_cast<Eigen::Index>(q)) = truth.values[q];
  const Eigen::VectorXd clean = e.full * x + e.known;
  Eigen::VectorXd sigma(rows);
  for (Eigen::Index r = 0; r < rows; ++r) sigma(r) = e.noise[static_cast<std::size_t>(r) % nc];

  std::vector<const CombinationEstimate*> combos;
  std::vector<std::size_t> combo_index;
  std::vector<Eigen::VectorXd> combo_kept;
  for (std::size_t i = 0; i < e.combinations.size(); ++i) {
    const auto& ce = e.combinations[i];
    if (!ce.estimable) continue;
    combos.push_back(&ce);
    combo_index.push_back(i);
    combo_kept.emplace_back(ce.coefficients(e.kept));
  }

  std::vector<Running> run(e.kept.size()), run_combo(combos.size());
  Random gen(options.seed);
  Eigen::VectorXd y(rows);
  for (std::size_t t = 0; t < options.trials; ++t) {
    for (Eigen::Index r = 0; r < rows; ++r) y(r) = clean(r) + sigma(r) * gen.normal();
    if (t == 0) s.first_trial = y;
    const Eigen::VectorXd xk = e.estimate_kept(y - e.known);
    for (std::size_t j = 0; j < e.kept.size(); ++j) run[j].add(xk(static_cast<Eigen::Index>(j)));
    for (std::size_t i = 0; i < combos.size(); ++i) run_combo[i].add(combo_kept[i].dot(xk));
  }

  const Eigen::VectorXd program_bias = e.program_bias(x);
  const Eigen::VectorXd expected_kept = e.reduced.solve(e.full * x);
  s.parameters.resize(np);
  for (std::size_t q = 0; q < np; ++q) {
    ParameterSimulation& ps = s.parameters[q];
    ps.parameter = q;
    ps.truth = truth.values[q];
    ps.target = e.targets[q];
    const auto it = std::find(e.kept.begin(), e.kept.end(), q);
    ps.omitted = it == e.kept.end();
    if (ps.omitted || ps.target.kind == Target::kNone) continue;
    const auto j = static_cast<Eigen::Index>(it - e.kept.begin());
    double predicted_bias = kNaN;
    if (ps.target.kind == Target::kParameter || ps.target.kind == Target::kCombination)
      predicted_bias = ps.target.functional.dot(x) - ps.truth;
    ps.stats = statistics(run[static_cast<std::size_t>(j)], ps.truth, e.reduced.covariance(j, j),
                          predicted_bias, program_bias(static_cast<Eigen::Index>(q)), s.trials);
  }
  for (std::size_t i = 0; i < combos.size(); ++i) {
    const double value = combos[i]->coefficients.dot(x);
    const double var = combo_kept[i].dot(e.reduced.covariance * combo_kept[i]);
    const double prog = combo_kept[i].dot(expected_kept) - value;
    s.combinations.push_back(
        {combo_index[i],
         statistics(run_combo[i], value, var, e.omitted_confounded ? 0.0 : kNaN, prog, s.trials)});
  }

  s.interest_estimated = true;
  for (std::size_t q = 0; q < np; ++q)
    if (model.parameters[q].interest && !s.parameters[q].stats) s.interest_estimated = false;
  const double std_limit =
      s.trials > 1 ? 4 / std::sqrt(2.0 * static_cast<double>(s.trials - 1)) : kNaN;
  s.consistent = true;
  auto account = [&](const Statistics& st) {
    s.max_abs_z = std::max(s.max_abs_z, std::fabs(st.z));
    if (std::fabs(st.z) > 4) s.consistent = false;
    if (st.predicted_std > 0 && !std::isnan(st.std)) {
      const double dev = std::fabs(st.std / st.predicted_std - 1);
      s.max_std_deviation = std::max(s.max_std_deviation, dev);
      if (dev > std_limit) s.consistent = false;
    }
  };
  for (const auto& ps : s.parameters)
    if (ps.stats) account(*ps.stats);
  for (const auto& cs : s.combinations) account(cs.stats);
  return s;
}

Program first_trial_data(const Simulation& s, const Program& program) {
  Program d;
  d.file = program.file;
  d.angles = program.angles;
  for (const auto& [name, v] : s.estimator.fixed_deg) d.fixed_deg[name] = v;
  const std::size_t nc = s.estimator.channels();
  d.channels = s.estimator.channel_names;
  std::size_t i = 0;
  for (const auto& r : program.rows)
    for (int k = 0; k < r.repeat; ++k, ++i) {
      ProgramRow row;
      row.angles_deg = r.angles_deg;
      row.line = r.line;
      for (std::size_t c = 0; c < nc; ++c)
        row.data.push_back(s.first_trial(static_cast<Eigen::Index>(i * nc + c)));
      d.rows.push_back(std::move(row));
    }
  return d;
}

std::string first_trial_csv(const Simulation& s, const Program& program) {
  const std::string header = "# Measurements simulated by harmonid simulate (the first trial): model " +
                             s.estimator.model->name + ", program " + s.program_file + ", truth " + s.truth.file +
                             ", seed " + std::to_string(s.seed) + "\n";
  return header + program_csv(first_trial_data(s, program), true);
}

}  // namespace harmonid::numeric
