// The set-up of a design (numeric/design.h): the coordinates and the criterion, the
// candidate positions with their noise-weighted regressor rows, and the special candidate
// values where every nuisance regressor vanishes.
#include "numeric/design.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "numeric/rank.h"
#include "symbolic/errors.h"
#include "symbolic/plural.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

namespace {

// A random value of an angle, degrees: within its range, or one of a discrete angle's
// values (the same draw either way, so the other angles' draws do not move).
double random_value(const symbolic::Angle& an, Random& gen) {
  const double u = full_circle(an) || an.discrete() ? gen.uniform(0, 360) : gen.uniform(an.min_deg, an.max_deg);
  if (!an.discrete()) return u;
  const auto k = an.values_deg.size();
  return an.values_deg[std::min(k - 1, static_cast<std::size_t>(u / 360.0 * static_cast<double>(k)))];
}

// The model channel of each row of the candidates' z: the written channels in order, or
// with mountings, each written channel's copy for the candidate's mounting (the copies of
// the other mountings measure nothing there, and take no rows).
std::vector<std::size_t> row_channels(const DesignSetup& s) {
  const Candidates& c = s.candidates;
  const symbolic::Model& m = s.model();
  const std::size_t n = c.size();
  std::vector<std::size_t> out(n * c.channels);
  const auto d = m.discrete_angle();
  std::size_t dj = 0;
  if (d) {
    const auto& program = s.analysis->problem.program;
    dj = static_cast<std::size_t>(std::find(program.begin(), program.end(), *d) - program.begin());
  }
  for (std::size_t x = 0; x < n; ++x) {
    const double deg = d ? c.position_deg(x)[dj] : 0.0;
    for (std::size_t w = 0; w < c.channels; ++w) out[x * c.channels + w] = d ? m.channel_copy(w, deg) : w;
  }
  return out;
}

// The noise-weighted rows z on the whole candidate grid, term by term from the evaluator's
// numeric coefficients: each term c_K prod_j phi_{K_j}(t_j) is an outer product of one
// table per angle, so no work is repeated per position. `channel` as row_channels.
RowMatrix grid_rows(const DesignSetup& s, const Eigen::MatrixXd& t, const std::vector<std::size_t>& channel) {
  const Candidates& c = s.candidates;
  const std::size_t n = c.size(), np = static_cast<std::size_t>(t.cols()), ch = c.channels;
  RowMatrix h = RowMatrix::Zero(static_cast<Eigen::Index>(n * ch), static_cast<Eigen::Index>(np));
  std::vector<double> f, next;
  for (const auto& term : s.evaluator->coefficients()) {
    if (term.parameter >= np) continue;  // the known term
    f.assign(1, term.value);
    for (std::size_t j = 0; j < c.values_deg.size(); ++j) {
      const int k = term.key[j];
      const auto& vals = c.values_deg[j];
      next.resize(f.size() * vals.size());
      for (std::size_t v = 0; v < vals.size(); ++v) {
        const double a = radians(vals[v]);
        const double phi = k == 0 ? 1.0 : k > 0 ? std::cos(k * a) : std::sin(-k * a);
        for (std::size_t i = 0; i < f.size(); ++i) next[i * vals.size() + v] = f[i] * phi;
      }
      f.swap(next);
    }
    // A mounting copy of a channel measures only at candidates of its value.
    const std::size_t w = term.channel % ch;
    for (std::size_t x = 0; x < n; ++x)
      if (channel[x * ch + w] == term.channel)
        h(static_cast<Eigen::Index>(x * ch + w), static_cast<Eigen::Index>(term.parameter)) += f[x];
  }
  RowMatrix z = h * s.projector.transpose();
  for (Eigen::Index i = 0; i < z.rows(); ++i) z.row(i) /= s.noise[channel[static_cast<std::size_t>(i)]];
  return z;
}
// The values of program angle j (degrees) at which every nuisance coordinate's regressor
// vanishes whatever the other angles, e.g. alpha2 = 90 deg + phi and 270 deg + phi of the
// seed at A = 90, where the inner axis is parallel to the Earth's axis. A design that puts
// its positions there determines the interest without the nuisance parameters (criteria
// other than D), and such values are seldom on a step. Found numerically: a random
// combination f of the nuisance regressors at random values of the other angles is a
// trigonometric polynomial in the angle; its sign changes on a fine scan are bisected to
// 1e-12 deg, rounded to 1e-9 deg, and a root is kept only where every nuisance regressor at
// every sample is at the rounding level of the regressors' scale.
std::vector<double> nuisance_zeros(const DesignSetup& s, std::size_t j) {
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  std::vector<Eigen::Index> nuisance;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.coordinates.size()); ++i)
    if (std::find(s.interest_coordinates.begin(), s.interest_coordinates.end(), i) == s.interest_coordinates.end())
      nuisance.push_back(i);
  if (nuisance.empty() || s.interest_coordinates.empty()) return {};
  if (m.angles[program[j]].discrete()) return {};  // its values are all candidates already
  Random gen(19700101 + j);
  constexpr int kSamples = 5;
  std::vector<std::vector<double>> others(kSamples);
  for (auto& o : others)
    for (std::size_t k : program) {
      const symbolic::Angle& an = m.angles[k];
      o.push_back(random_value(an, gen));
    }
  const std::size_t ch = s.noise.size();
  Eigen::MatrixXd weight(static_cast<Eigen::Index>(kSamples * ch), static_cast<Eigen::Index>(nuisance.size()));
  for (Eigen::Index a = 0; a < weight.rows(); ++a)
    for (Eigen::Index b = 0; b < weight.cols(); ++b) weight(a, b) = gen.uniform(-1, 1);
  // The nuisance regressors at angle value v: (samples x channels) x nuisance.
  auto at = [&](double v) {
    std::vector<std::vector<double>> pos = others;
    for (auto& p : pos) p[j] = v;
    const Eigen::MatrixXd z = s.rows(pos);
    return Eigen::MatrixXd(z(Eigen::all, nuisance));
  };
  auto f = [&](double v) { return at(v).cwiseProduct(weight).sum(); };
  const symbolic::Angle& an = m.angles[program[j]];
  const double lo = an.min_deg, hi = full_circle(an) ? an.min_deg + 360 : an.max_deg;
  constexpr int kScan = 1440;
  double scale = 0;
  std::vector<double> xs, fs;
  for (int i = 0; i <= kScan; ++i) {
    const double v = lo + (hi - lo) * i / kScan;
    const Eigen::MatrixXd z = at(v);
    scale = std::max(scale, z.cwiseAbs().maxCoeff());
    xs.push_back(v);
    fs.push_back((z.cwiseProduct(weight)).sum());
  }
  std::vector<double> roots;
  if (!(scale > 0)) return roots;
  for (int i = 0; i < kScan; ++i) {
    double a = xs[i], b = xs[i + 1], fa = fs[i], fb = fs[i + 1];
    double root;
    if (fa == 0) root = a;
    else if (fa * fb > 0) continue;
    else {
      for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
        const double c = 0.5 * (a + b), fc = f(c);
        if (fc == 0) a = b = c;
        else if ((fc > 0) == (fa > 0)) a = c, fa = fc;
        else b = c;
      }
      root = 0.5 * (a + b);
    }
    root = clean_degrees(std::round(root * 1e9) / 1e9);
    if (full_circle(an) && root >= lo + 360 - 1e-9) root = lo;
    if (at(root).cwiseAbs().maxCoeff() > 1e-13 * scale) continue;
    if (roots.empty() || std::fabs(roots.back() - root) > 1e-9) roots.push_back(root);
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}
}  // namespace

std::size_t fewest_positions(const DesignSetup& s) {
  const std::size_t need = s.criterion.kind == CriterionKind::D ? s.candidates.dimension()
                                                                : s.interest_coordinates.size();
  const std::size_t ch = std::max<std::size_t>(1, s.model().channels_per_position());
  return std::max<std::size_t>(1, (need + ch - 1) / ch);
}

bool full_circle(const symbolic::Angle& a) { return a.max_deg - a.min_deg >= 360 - 1e-9 && !a.discrete(); }

double clean_degrees(double deg) {
  const double r = std::round(deg * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}

std::vector<double> candidate_values(const symbolic::Angle& a, double step) {
  const Place at{"", fmt::format("--step {}", step), 0, 0};
  if (!(step > 0) || !std::isfinite(step)) throw InputError(at, "the step must be a positive number of degrees");
  if (a.discrete()) {  // its own values, whatever the step
    std::vector<double> v = a.values_deg;
    std::sort(v.begin(), v.end());
    return v;
  }
  const bool circle = full_circle(a);
  const double span = circle ? 360.0 : a.max_deg - a.min_deg;
  if (span / step > 1e6) throw InputError(at, "more than 1000000 values of " + a.name + " on this step");
  std::vector<double> v;
  for (long k = 0;; ++k) {
    const double x = a.min_deg + static_cast<double>(k) * step;
    if (circle ? x >= a.min_deg + 360 - 1e-9 : x > a.max_deg + 1e-9) break;
    v.push_back(clean_degrees(x));
  }
  return v;
}

std::vector<double> equally_spaced_values(const symbolic::Angle& a, std::size_t n, bool half_step) {
  std::vector<double> v;
  if (a.discrete()) {  // n of its values, spread evenly over their list
    const std::vector<double> all = candidate_values(a, 1);
    for (std::size_t k = 0; k < n && k < all.size(); ++k) v.push_back(all[k * all.size() / n]);
    return v;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (full_circle(a))
      v.push_back(clean_degrees(a.min_deg + 360.0 * (static_cast<double>(k) + (half_step ? 0.5 : 0.0)) / static_cast<double>(n)));
    else
      v.push_back(clean_degrees(n == 1 ? a.min_deg
                               : a.min_deg + (a.max_deg - a.min_deg) * static_cast<double>(k) /
                                                 static_cast<double>(n - 1)));
  }
  return v;
}

Eigen::MatrixXd DesignSetup::rows(const std::vector<std::vector<double>>& positions_deg,
                                  Eigen::MatrixXd* bound) const {
  std::vector<Position> pos;
  pos.reserve(positions_deg.size());
  for (const auto& p : positions_deg) {
    Position t;
    for (double d : p) t.push_back(radians(d));
    pos.push_back(t);
  }
  Eigen::MatrixXd hb;
  const Eigen::MatrixXd h = evaluator->matrix(pos, bound ? &hb : nullptr);
  Eigen::MatrixXd z = h * projector.transpose();
  // The product's own rounding: about (parameters) eps |h| |P|^T.
  if (bound)
    *bound = (hb + static_cast<double>(h.cols()) * std::numeric_limits<double>::epsilon() *
                       h.cwiseAbs()) *
             projector.cwiseAbs().transpose();
  const std::size_t ch = noise.size();
  for (Eigen::Index i = 0; i < z.rows(); ++i) {
    z.row(i) /= noise[static_cast<std::size_t>(i) % ch];
    if (bound) bound->row(i) /= noise[static_cast<std::size_t>(i) % ch];
  }
  return z;
}

DesignSetup design_setup(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                         CriterionKind kind, double step_deg) {
  const symbolic::Model& m = *a.model;
  const symbolic::Problem& p = a.problem;
  if (!p.free_fixed.empty())
    throw InputError(Place{"", "--fix", 0, 0},
                     "a design needs a value for every fixed angle: give --fix " +
                         m.angles[p.free_fixed.front()].name + "=DEG");
  const auto& id = a.identifiability;
  DesignSetup s;
  s.analysis = &a;
  s.step_deg = step_deg;
  const std::size_t np = m.parameters.size();
  for (std::size_t q = 0; q < np; ++q)
    if (id.identifiable[q]) s.coordinates.push_back({q, std::nullopt, Eigen::VectorXd::Unit(np, q)});
  GiNaC::exmap values;
  for (const auto& c : m.constants) values[c.symbol] = GiNaC::numeric(constants.at(c.name));
  for (std::size_t k = 0; k < id.combinations.size(); ++k) {
    Coordinate co;
    co.combination = k;
    co.t = Eigen::VectorXd::Zero(np);
    for (const auto& [q, coef] : id.combinations[k].terms) co.t(q) = value_at(coef, values, m.file);
    s.coordinates.push_back(co);
  }
  const Eigen::Index r = static_cast<Eigen::Index>(s.coordinates.size());
  if (r == 0) throw InputError(Place{m.file, "", 0, 0}, "no parameter is identifiable: nothing to design for");
  for (std::size_t q = 0; q < np; ++q) {
    if (!m.parameters[q].interest) continue;
    if (!id.identifiable[q]) {
      s.hidden_interest.push_back(q);
      continue;
    }
    s.interest_parameters.push_back(q);
    for (Eigen::Index i = 0; i < r; ++i)
      if (s.coordinates[static_cast<std::size_t>(i)].parameter == q) s.interest_coordinates.push_back(i);
  }
  if (s.interest_coordinates.empty() && kind != CriterionKind::D)
    throw InputError(Place{m.file, "interest", 0, 0},
                     "no parameter of interest is identifiable: only the D criterion applies");

  Eigen::MatrixXd t(r, static_cast<Eigen::Index>(np));
  for (Eigen::Index i = 0; i < r; ++i) t.row(i) = s.coordinates[static_cast<std::size_t>(i)].t.transpose();
  s.projector = (t * t.transpose()).ldlt().solve(t);
  s.evaluator = std::make_shared<Evaluator>(p, constants);
  for (const auto& ch : m.channels) s.noise.push_back(ch.noise && *ch.noise > 0 ? *ch.noise : 1.0);
  // The coordinates are those of the generic rank. At constants on a condition of the
  // analysis (U_L = 0 at the equator) the rank is lower and every program's information
  // matrix singular: random positions, which reach the rank of the continuum, show it.
  {
    Random gen(20050101);
    std::vector<std::vector<double>> probe(2 * static_cast<std::size_t>(r) + 8);
    for (auto& pos : probe)
      for (std::size_t j : p.program) {
        const symbolic::Angle& an = m.angles[j];
        pos.push_back(random_value(an, gen));
      }
    Eigen::MatrixXd bound;
    const Eigen::MatrixXd rows = s.rows(probe, &bound);
    const RankResult probe_rank = numeric_rank(rows, bound);
    if (probe_rank.rank < static_cast<std::size_t>(r))
      throw InputError(Place{m.file, "constants", 0, 0},
                       fmt::format("at these values of the constants the regressors have rank {} < {}, the "
                                   "generic rank (`harmonid analyze` lists the conditions on the constants): "
                                   "no program identifies every coordinate, so there is nothing to design",
                                   probe_rank.rank, r));
  }

  auto& c = s.candidates;
  c.channels = m.channels_per_position();
  std::size_t n = 1;
  for (std::size_t j : p.program) {
    c.angles.push_back(m.angles[j].name);
    c.values_deg.push_back(candidate_values(m.angles[j], step_deg));
    if (kind != CriterionKind::D) {
      // The values that free a design of the nuisance parameters join the step's.
      auto& vals = c.values_deg.back();
      for (double v : nuisance_zeros(s, c.angles.size() - 1)) {
        if (std::any_of(vals.begin(), vals.end(), [&](double w) { return std::fabs(w - v) < 1e-9; })) continue;
        vals.push_back(v);
        s.special_values.push_back({m.angles[j].name, v});
      }
      std::sort(vals.begin(), vals.end());
    }
    c.circular.push_back(full_circle(m.angles[j]));
    n *= c.values_deg.back().size();
    if (n * c.channels * static_cast<std::size_t>(r) > kMaxCandidateEntries)
      throw InputError(Place{"", fmt::format("--step {}", step_deg), 0, 0},
                       "too many candidate positions on this step; use a larger --step");
  }
  const std::vector<std::size_t> channel = row_channels(s);
  c.z = grid_rows(s, t, channel);
  // Two checks in one: the exact row space (every regressor row is T^T z) and the grid
  // evaluation, against the evaluator at a sample of the candidates (which has a row for
  // every model channel; with mountings the other mountings' copies are zero there).
  std::vector<Position> sample;
  std::vector<std::size_t> sample_x;
  for (std::size_t x = 0; x < n; x += std::max<std::size_t>(1, n / 997)) {
    Position q;
    for (double d : c.position_deg(x)) q.push_back(radians(d));
    sample.push_back(q);
    sample_x.push_back(x);
  }
  const Eigen::MatrixXd h = s.evaluator->matrix(sample);
  const std::size_t all = m.channels.size();
  for (std::size_t i = 0; i < sample_x.size(); ++i)
    for (std::size_t w = 0; w < c.channels; ++w) {
      const std::size_t ch = channel[sample_x[i] * c.channels + w];
      const Eigen::Index row = static_cast<Eigen::Index>(i * all + ch);
      const Eigen::RowVectorXd hz =
          c.z.row(static_cast<Eigen::Index>(sample_x[i] * c.channels + w)) * s.noise[ch] * t;
      const double norm = h.row(row).norm();
      if (norm > 0)
        s.projection_residual = std::max(s.projection_residual, (h.row(row) - hz).norm() / norm);
    }

  Criterion& crit = s.criterion;
  crit.kind = kind;
  crit.dimension = static_cast<std::size_t>(r);
  if (kind == CriterionKind::D) {
    for (Eigen::Index i = 0; i < r; ++i) crit.interest.push_back(i);
  } else {
    crit.interest = s.interest_coordinates;
  }
  crit.reference.resize(r);
  for (Eigen::Index i = 0; i < r; ++i) crit.reference(i) = std::sqrt(c.z.col(i).squaredNorm() / static_cast<double>(n));
  crit.scale.resize(static_cast<Eigen::Index>(crit.interest.size()));
  for (std::size_t i = 0; i < crit.interest.size(); ++i) {
    const double ms = c.z.col(crit.interest[i]).squaredNorm() / static_cast<double>(n);
    crit.scale(static_cast<Eigen::Index>(i)) = ms > 0 ? std::sqrt(ms) : 1.0;
  }
  return s;
}

}  // namespace harmonid::numeric
