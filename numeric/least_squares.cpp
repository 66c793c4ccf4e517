#include "numeric/least_squares.h"
#include "numeric/numbers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "numeric/rank.h"
#include "symbolic/errors.h"

namespace harmonid::numeric {

namespace {

constexpr double kEstimableTolerance = 1e-6;

bool contains(const std::vector<std::size_t>& v, std::size_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

LeastSquares least_squares(const Eigen::MatrixXd& m, const Eigen::VectorXd& weights,
                           const Eigen::MatrixXd& bound) {
  if (weights.size() != m.rows()) throw std::invalid_argument("one weight per row is needed");
  LeastSquares ls;
  ls.rows = static_cast<std::size_t>(m.rows());
  ls.cols = static_cast<std::size_t>(m.cols());
  ls.matrix = m;
  ls.weights = weights;
  const Eigen::VectorXd root = weights.cwiseSqrt();
  const Eigen::MatrixXd a = root.asDiagonal() * m;
  // Rank, identifiability and the SVD by the project's one rule, so that verify and
  // simulate agree: A D = U_r S_r V_r^T on the numeric rank.
  const RankResult r =
      numeric_rank(a, bound.size() ? Eigen::MatrixXd(root.asDiagonal() * bound) : Eigen::MatrixXd(), true);
  ls.rank = r.rank;
  ls.condition_number = r.condition_number;
  ls.near_singular = r.near_singular;
  ls.near_singular_columns = r.near_singular_column;
  ls.identifiable = r.identifiable;
  for (std::size_t j = 0; j < ls.cols; ++j)
    if (r.near_singular_column[j]) ls.identifiable[j] = false;
  ls.scale = r.scale;
  const Eigen::VectorXd inv = r.kept.cwiseInverse();
  ls.row_basis = r.row_basis;
  ls.gain = ls.scale.asDiagonal() * r.row_basis * inv.asDiagonal() * r.left_basis.transpose() *
            root.asDiagonal();
  ls.covariance = ls.scale.asDiagonal() * r.row_basis * inv.cwiseAbs2().asDiagonal() *
                  r.row_basis.transpose() * ls.scale.asDiagonal();
  return ls;
}

bool LeastSquares::estimable(const Eigen::VectorXd& c) const {
  // c^T x = (D c)^T (D^-1 x): the functional in the scaled coordinates of the SVD.
  const Eigen::VectorXd z = scale.asDiagonal() * c;
  const double n = z.norm();
  if (n == 0) return true;
  const Eigen::VectorXd off = z - row_basis * (row_basis.transpose() * z);
  return off.norm() <= kEstimableTolerance * n;
}

double LeastSquares::weighted_rss(const Eigen::VectorXd& y, const Eigen::VectorXd& x) const {
  return (weights.array() * (y - matrix * x).array().square()).sum();
}

double evaluate_constant_expression(const GiNaC::ex& e, const symbolic::Model& model,
                                    const std::map<std::string, double>& constants) {
  GiNaC::exmap values;
  for (const auto& c : model.constants) {
    auto it = constants.find(c.name);
    if (it != constants.end()) values[c.symbol] = GiNaC::numeric(it->second);
  }
  return value_at(e, values, model.file);
}

std::map<std::string, double> fixed_angle_values(const symbolic::Model& model,
                                                 const Program& program,
                                                 const std::map<std::string, double>& fix) {
  for (const auto& [name, v] : fix) {
    const Place place{model.file, "--fix " + name, 0, 0};
    const auto a = model.find_angle(name);
    if (!a) throw InputError(place, "'" + name + "' is not an angle of the model " + model.name);
    if (!model.angles[*a].fixed)
      throw InputError(place,
                       "'" + name + "' is a program angle: its values come from the program");
  }
  std::map<std::string, double> out;
  for (const auto& a : model.angles) {
    if (!a.fixed) continue;
    const auto f = fix.find(a.name);
    const auto p = program.fixed_deg.find(a.name);
    if (f != fix.end() && p != program.fixed_deg.end() && std::fabs(f->second - p->second) > 1e-9)
      throw InputError(Place{model.file, "--fix " + a.name, 0, 0},
                       fmt::format("--fix {}={} contradicts the program {}, where {} = {}", a.name,
                                   f->second, program.file, a.name, p->second));
    if (f != fix.end())
      out[a.name] = f->second;
    else if (p != program.fixed_deg.end())
      out[a.name] = p->second;
    else
      throw InputError(Place{program.file, "", 0, 0},
                       "the fixed angle " + a.name + " has no value: give --fix " + a.name +
                           "=DEG, or a column " + a.name + " in the program");
  }
  return out;
}

std::vector<std::size_t> parameter_indices(const symbolic::Model& model,
                                           const std::vector<std::string>& names,
                                           const std::string& option) {
  std::set<std::size_t> out;
  for (const std::string& name : names) {
    if (const auto p = model.find_parameter(name)) {
      out.insert(*p);
      continue;
    }
    bool group = false;
    for (const auto& g : model.groups)
      if (g.name == name) {
        out.insert(g.members.begin(), g.members.end());
        group = true;
      }
    if (!group)
      throw InputError(Place{model.file, option + " " + name, 0, 0},
                       "'" + name + "' is not a parameter or group of the model " + model.name);
  }
  return {out.begin(), out.end()};
}

Estimator make_estimator(const symbolic::Model& model, const std::vector<Position>& positions,
                         const std::vector<double>& repeat,
                         const std::map<std::string, double>& fixed_deg,
                         const EstimatorOptions& options) {
  if (repeat.size() != positions.size())
    throw std::invalid_argument("one repeat count per position is needed");
  for (const auto& [name, v] : options.set)
    if (!model.find_constant(name))
      throw InputError(Place{model.file, "--set " + name, 0, 0},
                       "'" + name + "' is not a constant of the model " + model.name);
  Estimator e;
  e.model = &model;
  e.fixed_deg = fixed_deg;
  e.positions = positions;
  e.repeat = repeat;
  symbolic::AnalysisOptions ao;
  ao.fix = fixed_deg;
  ao.grid = false;
  ao.conditions = false;
  e.analysis = symbolic::analyze(model, ao);
  e.constants = model.constant_values(options.set);
  const Evaluator ev(e.analysis.problem, e.constants);

  // The channels a position measures: the written ones; a model with mountings holds a
  // copy of each per value, the first value's copies first (with the written noise).
  e.channel_names = model.written_channels();
  const std::size_t nc = e.channel_names.size(), np = model.parameters.size();
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& ch = model.channels[c];
    e.noise.push_back(ch.noise.value_or(1.0));
    e.noise_given.push_back(ch.noise.has_value());
  }
  // The evaluator's rows are (position, model channel), a copy's row zero where the discrete
  // angle has another value; the estimator keeps the measured ones.
  const auto d = model.discrete_angle();
  const auto& program = e.analysis.problem.program;
  const std::size_t at = d ? static_cast<std::size_t>(std::find(program.begin(), program.end(), *d) - program.begin()) : 0;
  Eigen::MatrixXd all_bound;
  const Eigen::MatrixXd all_rows = ev.matrix(positions, &all_bound);
  const std::size_t nm = model.channels.size();
  const auto rows = static_cast<Eigen::Index>(positions.size() * nc);
  e.full.resize(rows, static_cast<Eigen::Index>(np));
  Eigen::MatrixXd bound(rows, static_cast<Eigen::Index>(np));
  e.known = Eigen::VectorXd::Zero(rows);
  Eigen::VectorXd w(rows);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Eigen::VectorXd u = ev.known(positions[i]);
    const double deg = d ? positions[i].at(at) * 180.0 / M_PI : 0.0;
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t mc = model.channel_copy(c, deg);
      const auto r = static_cast<Eigen::Index>(i * nc + c);
      const auto src = static_cast<Eigen::Index>(i * nm + mc);
      e.row_channel.push_back(mc);
      e.full.row(r) = all_rows.row(src);
      bound.row(r) = all_bound.row(src);
      e.known(r) = u(static_cast<Eigen::Index>(mc));
      w(r) = repeat[i] / (e.noise[c] * e.noise[c]);
    }
  }
  e.omitted = parameter_indices(model, options.omit, "--omit");
  for (std::size_t q = 0; q < np; ++q)
    if (!contains(e.omitted, q)) e.kept.push_back(q);
  if (e.kept.empty())
    throw InputError(Place{"", "--omit", 0, 0}, "every parameter is left out: nothing to estimate");
  e.all = least_squares(e.full, w, bound);
  e.reduced =
      e.omitted.empty() ? e.all : least_squares(e.full(Eigen::all, e.kept), w, bound(Eigen::all, e.kept));
  // The omitted columns lie in the span of the kept ones iff leaving them out keeps the rank.
  e.omitted_confounded = e.omitted.empty() || e.reduced.rank == e.all.rank;

  const auto& id = e.analysis.identifiability;
  for (const auto& c : id.combinations) {
    CombinationEstimate ce;
    // Scaled so that the first parameter's coefficient is 1: its value then reads in that
    // parameter's units (w0 - U_N*cos(A)*gP, not 2*w0 - ...).
    const GiNaC::ex lead = c.terms.empty() ? GiNaC::ex(1) : c.terms.front().second;
    for (const auto& [q, coef] : c.terms)
      ce.combination.terms.emplace_back(q, GiNaC::normal(coef / lead));
    ce.coefficients = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(np));
    for (const auto& [q, coef] : ce.combination.terms)
      ce.coefficients(static_cast<Eigen::Index>(q)) =
          evaluate_constant_expression(coef, model, e.constants);
    ce.estimable =
        e.all.estimable(ce.coefficients) && e.reduced.estimable(ce.coefficients(e.kept));
    e.combinations.push_back(std::move(ce));
  }

  e.targets.assign(np, Target{});
  for (std::size_t j = 0; j < e.kept.size(); ++j) {
    const std::size_t k = e.kept[j];
    Target& t = e.targets[k];
    if (!e.reduced.identifiable[j]) continue;
    if (!e.omitted_confounded) {
      t.kind = Target::kProgram;
      continue;
    }
    if (e.all.identifiable[k]) {
      t.kind = Target::kParameter;
      t.functional =
          Eigen::VectorXd::Unit(static_cast<Eigen::Index>(np), static_cast<Eigen::Index>(k));
      continue;
    }
    // x_k is hidden in the full model: its estimate measures the identifiable combination
    // made of x_k and omitted parameters only.
    for (const auto& ce : e.combinations) {
      if (!e.all.estimable(ce.coefficients)) continue;
      bool fits = false, other = false;
      GiNaC::ex ck;
      for (const auto& [q, coef] : ce.combination.terms) {
        if (q == k) {
          fits = true;
          ck = coef;
        } else if (!contains(e.omitted, q)) {
          other = true;
        }
      }
      if (!fits || other) continue;
      symbolic::Combination f;
      for (const auto& [q, coef] : ce.combination.terms)
        f.terms.emplace_back(q, q == k ? GiNaC::ex(1) : GiNaC::normal(coef / ck));
      t.kind = Target::kCombination;
      t.functional = ce.coefficients / ce.coefficients(static_cast<Eigen::Index>(k));
      t.combination = f;
      break;
    }
    if (t.kind == Target::kCombination) continue;
    // Not one of the basis combinations: solve for it in their span.
    std::vector<const CombinationEstimate*> usable;
    for (const auto& ce : e.combinations)
      if (e.all.estimable(ce.coefficients)) usable.push_back(&ce);
    if (!usable.empty()) {
      Eigen::MatrixXd basis(static_cast<Eigen::Index>(np),
                            static_cast<Eigen::Index>(usable.size()));
      for (std::size_t i = 0; i < usable.size(); ++i)
        basis.col(static_cast<Eigen::Index>(i)) = usable[i]->coefficients;
      const Eigen::MatrixXd on_kept = basis(e.kept, Eigen::all);
      const Eigen::VectorXd rhs = Eigen::VectorXd::Unit(static_cast<Eigen::Index>(e.kept.size()),
                                                        static_cast<Eigen::Index>(j));
      const Eigen::VectorXd lambda = on_kept.completeOrthogonalDecomposition().solve(rhs);
      if ((on_kept * lambda - rhs).norm() <= 1e-9) {
        t.kind = Target::kCombination;
        t.functional = basis * lambda;
        continue;
      }
    }
    t.kind = Target::kProgram;
  }
  return e;
}

Eigen::VectorXd Estimator::estimate(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd xk = reduced.solve(y - known);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(parameters()), kNaN);
  for (std::size_t j = 0; j < kept.size(); ++j)
    if (reduced.identifiable[j])
      x(static_cast<Eigen::Index>(kept[j])) = xk(static_cast<Eigen::Index>(j));
  return x;
}

Eigen::VectorXd Estimator::program_bias(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd xk = reduced.solve(full * x);
  Eigen::VectorXd b = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(parameters()), kNaN);
  for (std::size_t j = 0; j < kept.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(kept[j]);
    if (reduced.identifiable[j]) b(k) = xk(static_cast<Eigen::Index>(j)) - x(k);
  }
  return b;
}

}  // namespace harmonid::numeric
