#include "numeric/continuum.h"
#include "numeric/numbers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace harmonid::numeric {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

RowField::RowField(const DesignSetup& s) : s_(&s) {
  const auto& program = s.analysis->problem.program;
  const symbolic::Model& m = s.model();
  const std::size_t k = program.size();
  channels_ = s.noise.size();
  parameters_ = static_cast<std::size_t>(s.projector.cols());
  r_ = s.projector.rows();
  kmax_.assign(k, 0);
  discrete_.assign(k, false);
  for (std::size_t j = 0; j < k; ++j)
    if (m.angles[program[j]].discrete()) discrete_[j] = true, has_discrete_ = true, discrete_index_ = j;
  const Eigen::Index ch = static_cast<Eigen::Index>(channels_), np = static_cast<Eigen::Index>(parameters_);
  Eigen::MatrixXd hmax = Eigen::MatrixXd::Zero(ch, np), herr = hmax;
  Eigen::MatrixXd dhmax = Eigen::MatrixXd::Zero(ch * static_cast<Eigen::Index>(k), np), dherr = dhmax;
  for (const auto& c : s.evaluator->coefficients()) {
    if (c.parameter >= parameters_) continue;  // the known term
    terms_.push_back({c.key, c.channel, c.parameter, c.value});
    int harmonics = 0;
    for (std::size_t j = 0; j < k; ++j) {
      kmax_[j] = std::max(kmax_[j], std::abs(c.key[j]));
      harmonics += std::abs(c.key[j]);
    }
    const Eigen::Index ci = static_cast<Eigen::Index>(c.channel), pi = static_cast<Eigen::Index>(c.parameter);
    // |phi| <= 1; a table entry cos(k t) is rounded within (1 + 8 k) eps (its argument k t
    // with |t| below 8 radians, and the function), the product over the angles and the sum
    // within (k + 2) eps each.
    const double table = (1.0 + 8.0 * harmonics + static_cast<double>(k) + 2.0) * kEps;
    hmax(ci, pi) += std::fabs(c.value);
    herr(ci, pi) += c.bound + std::fabs(c.value) * table;
    for (std::size_t j = 0; j < k; ++j) {
      const double kj = std::abs(c.key[j]);
      const Eigen::Index row = static_cast<Eigen::Index>(j) * ch + ci;
      dhmax(row, pi) += kj * std::fabs(c.value);
      dherr(row, pi) += kj * (c.bound + std::fabs(c.value) * (table + kEps));
    }
  }
  const Eigen::MatrixXd pabs = s.projector.cwiseAbs().transpose();
  auto weighted = [&](const Eigen::MatrixXd& h) {
    Eigen::MatrixXd z = h * pabs;
    for (Eigen::Index i = 0; i < z.rows(); ++i) z.row(i) /= s.noise[static_cast<std::size_t>(i % ch)];
    return z;
  };
  zmax_ = weighted(hmax);
  dzmax_ = weighted(dhmax);
  // The projection's rounding: (parameters + 1) eps |h| |P|^T, and the noise division.
  zerr_ = weighted(herr + (static_cast<double>(np) + 2) * kEps * hmax);
  dzerr_ = weighted(dherr + (static_cast<double>(np) + 2) * kEps * dhmax);
}

void RowField::rows(const std::vector<double>& deg, Eigen::MatrixXd& z, Eigen::MatrixXd* dz) const {
  const std::size_t k = kmax_.size();
  const Eigen::Index ch = static_cast<Eigen::Index>(channels_), np = static_cast<Eigen::Index>(parameters_);
  // cos(q t), sin(q t) for q = 0..K_j per angle.
  thread_local std::vector<std::vector<double>> cs, sn;
  cs.resize(k), sn.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    const double t = radians(deg[j]);
    cs[j].resize(static_cast<std::size_t>(kmax_[j]) + 1);
    sn[j].resize(static_cast<std::size_t>(kmax_[j]) + 1);
    for (int q = 0; q <= kmax_[j]; ++q) {
      cs[j][static_cast<std::size_t>(q)] = q == 0 ? 1.0 : std::cos(q * t);
      sn[j][static_cast<std::size_t>(q)] = q == 0 ? 0.0 : std::sin(q * t);
    }
  }
  thread_local Eigen::MatrixXd h, dh;
  h.setZero(ch, np);
  if (dz) dh.setZero(ch * static_cast<Eigen::Index>(k), np);
  double phi[8], dphi[8];
  for (const Term& term : terms_) {
    double prod = term.value;
    for (std::size_t j = 0; j < k; ++j) {
      const int q = term.key[j];
      const std::size_t a = static_cast<std::size_t>(std::abs(q));
      phi[j] = q == 0 ? 1.0 : q > 0 ? cs[j][a] : sn[j][a];
      dphi[j] = q == 0 ? 0.0 : q > 0 ? -q * sn[j][a] : -q * cs[j][a];
      prod *= phi[j];
    }
    const Eigen::Index ci = static_cast<Eigen::Index>(term.channel), pi = static_cast<Eigen::Index>(term.parameter);
    h(ci, pi) += prod;
    if (!dz) continue;
    for (std::size_t j = 0; j < k; ++j) {
      if (term.key[j] == 0) continue;
      double d = term.value * dphi[j];
      for (std::size_t i = 0; i < k; ++i)
        if (i != j) d *= phi[i];
      dh(static_cast<Eigen::Index>(j) * ch + ci, pi) += d;
    }
  }
  if (has_discrete_) {
    const symbolic::Model& m = s_->model();
    for (std::size_t c = 0; c < channels_; ++c)
      if (!m.measures_at(c, deg[discrete_index_])) {
        h.row(static_cast<Eigen::Index>(c)).setZero();
        if (dz)
          for (std::size_t j = 0; j < k; ++j) dh.row(static_cast<Eigen::Index>(j) * ch + static_cast<Eigen::Index>(c)).setZero();
      }
  }
  z.noalias() = h * s_->projector.transpose();
  for (Eigen::Index i = 0; i < ch; ++i) z.row(i) /= s_->noise[static_cast<std::size_t>(i)];
  if (dz) {
    dz->noalias() = dh * s_->projector.transpose();
    for (Eigen::Index i = 0; i < dz->rows(); ++i) dz->row(i) /= s_->noise[static_cast<std::size_t>(i % ch)];
  }
}

namespace {

// One angle of the region searched: a continuous range [lo, lo + span] (degrees), or the
// values of a discrete angle.
struct Axis {
  bool discrete = false;
  std::vector<double> values;  // discrete
  double lo = 0, span = 360;
  int degree = 0;  // n_j
  long cells = 1;  // initial boxes
};

struct Search {
  const RowField& f;
  const Eigen::MatrixXd& g;
  Eigen::MatrixXd gabs;
  double err_d = 0;
  std::vector<double> err_grad;
  ContinuumOptions o;
  long evaluations = 0;

  Search(const RowField& field, const Eigen::MatrixXd& gm, const ContinuumOptions& opt)
      : f(field), g(gm), gabs(gm.cwiseAbs()), o(opt) {
    const Eigen::Index ch = static_cast<Eigen::Index>(f.channels()), r = f.dimension();
    const auto& zm = f.magnitude();
    const auto& ze = f.rounding();
    const auto& dm = f.derivative_magnitude();
    const auto& de = f.derivative_rounding();
    for (Eigen::Index c = 0; c < ch; ++c) {
      const Eigen::RowVectorXd zmc = zm.row(c), zec = ze.row(c);
      err_d += ((2 * zmc + zec) * gabs).dot(zec) + (static_cast<double>(r) + 3) * kEps * (zmc * gabs).dot(zmc);
    }
    err_grad.assign(f.angles(), 0.0);
    for (std::size_t j = 0; j < f.angles(); ++j)
      for (Eigen::Index c = 0; c < ch; ++c) {
        const Eigen::Index row = static_cast<Eigen::Index>(j) * ch + c;
        const Eigen::RowVectorXd zmc = zm.row(c), zec = ze.row(c), dmc = dm.row(row), dec = de.row(row);
        err_grad[j] += 2 * (((dmc + dec) * gabs).dot(zec) + (dec * gabs).dot(zmc) +
                            (static_cast<double>(r) + 3) * kEps * (dmc * gabs).dot(zmc));
      }
    // Headroom for the rounding of these bounds themselves.
    err_d *= 1.01;
    for (double& e : err_grad) e *= 1.01;
  }

  // d and |grad d| . h at a position (degrees), with their rounding bounds added to the latter.
  double value(const std::vector<double>& deg, const std::vector<double>& h_rad, double& slope) {
    thread_local Eigen::MatrixXd z, dz, zg;
    f.rows(deg, z, &dz);
    zg.noalias() = z * g;
    ++evaluations;
    const Eigen::Index ch = static_cast<Eigen::Index>(f.channels());
    slope = 0;
    for (std::size_t j = 0; j < f.angles(); ++j) {
      if (h_rad[j] == 0) continue;
      const double gj = 2 * dz.middleRows(static_cast<Eigen::Index>(j) * ch, ch).cwiseProduct(zg).sum();
      slope += (std::fabs(gj) + err_grad[j]) * h_rad[j];
    }
    return zg.cwiseProduct(z).sum();
  }

  // Branch and bound over the region. `w`: a bound on half the oscillation of d over the
  // torus, (max - min) / 2; negative: the region is the whole torus, and w is bounded from
  // the boxes themselves (below). `w_out`: the half oscillation bound used.
  //
  // Every leaf box c (centre g, sigma_c = sum_j n_j h_j) gives, with a_c = d(g) + rounding
  // + sum_j |d_j(g)| h_j and a'_c = d(g) - rounding - sum_j |d_j(g)| h_j,
  //     a'_c - sigma_c^2 w / 2 <= d <= a_c + sigma_c^2 w / 2   on the box.
  // On the torus the leaves cover every position, so with A = max a_c, A' = min a'_c,
  // s = max sigma_c^2: 2w <= A - A' + s w, w <= (A - A') / (2 - s); and w <= D / 2 (d >= 0)
  // gives D <= a_c / (1 - sigma_c^2 / 4) for the box holding the maximizer. The smaller
  // bound is taken.
  ContinuumBound run(const std::vector<Axis>& axes, double w, double* w_out = nullptr) {
    ContinuumBound out;
    const std::size_t k = axes.size();
    for (const auto& a : axes) out.degrees.push_back(a.degree);
    out.tolerance = o.tolerance;
    std::vector<double> h0(k, 0.0);  // half-widths, radians
    long initial = 1;
    for (std::size_t j = 0; j < k; ++j) {
      initial *= axes[j].discrete ? static_cast<long>(axes[j].values.size()) : axes[j].cells;
      if (!axes[j].discrete) h0[j] = radians(axes[j].span) / (2.0 * static_cast<double>(axes[j].cells));
    }
    if (initial > o.max_evaluations) {
      out.reason = fmt::format("the first subdivision needs {} evaluations, beyond the budget of {}", initial,
                               o.max_evaluations);
      return out;
    }
    std::vector<double> level_cells;
    level_cells.reserve(static_cast<std::size_t>(initial) * k);
    for (long x = 0; x < initial; ++x) {
      long rest = x;
      std::vector<double> c(k);
      for (std::size_t j = k; j-- > 0;) {
        const long n = axes[j].discrete ? static_cast<long>(axes[j].values.size()) : axes[j].cells;
        const long i = rest % n;
        rest /= n;
        c[j] = axes[j].discrete ? axes[j].values[static_cast<std::size_t>(i)]
                                : axes[j].lo + axes[j].span * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
      }
      level_cells.insert(level_cells.end(), c.begin(), c.end());
    }
    std::size_t continuous = 0;
    for (std::size_t j = 0; j < k; ++j)
      if (!axes[j].discrete && axes[j].degree > 0) ++continuous;
    // Per level: sigma^2 and the extremes of a_c and a'_c over its settled boxes.
    std::vector<double> s2, hi, lo;
    double lower = -1;
    std::vector<double> h = h0, pos(k), ap, am;
    // w (fixed or from the leaves) and the bound on D from the leaves.
    auto estimate = [&](double& wv, double& u) {
      double a = -kInf, am_min = kInf, smax = 0, u2 = 0;
      for (std::size_t l = 0; l < s2.size(); ++l) {
        if (hi[l] == -kInf) continue;
        a = std::max(a, hi[l]);
        am_min = std::min(am_min, lo[l]);
        smax = std::max(smax, s2[l]);
        u2 = std::max(u2, s2[l] < 4 ? hi[l] / (1 - s2[l] / 4) : kInf);
      }
      if (w >= 0) {
        wv = w;
      } else {
        const double osc = smax < 2 ? std::max(0.0, a - am_min) / (2 - smax) : kInf;
        wv = std::min(u2 / 2, osc);
      }
      u = 0;
      for (std::size_t l = 0; l < s2.size(); ++l)
        if (hi[l] != -kInf) u = std::max(u, hi[l] + s2[l] * wv / 2);
      if (w < 0) u = std::min(u, u2);
    };
    for (int level = 0;; ++level) {
      const std::size_t count = level_cells.size() / k;
      // The half-widths a little wider than the boxes: the centres are rounded.
      std::vector<double> hw(k);
      double sigma = 0;
      for (std::size_t j = 0; j < k; ++j) {
        hw[j] = h[j] == 0 ? 0.0 : h[j] * (1 + 1e-12) + 1e-15;
        sigma += axes[j].degree * hw[j];
      }
      s2.push_back(sigma * sigma);
      hi.push_back(-kInf);
      lo.push_back(kInf);
      ap.resize(count);
      am.resize(count);
      for (std::size_t x = 0; x < count; ++x) {
        std::copy(level_cells.begin() + static_cast<std::ptrdiff_t>(x * k),
                  level_cells.begin() + static_cast<std::ptrdiff_t>((x + 1) * k), pos.begin());
        double slope = 0;
        const double d = value(pos, hw, slope);
        if (d > lower) lower = d, out.argmax_deg = pos;
        ap[x] = d + err_d + slope;
        am[x] = d - err_d - slope;
      }
      // The estimate with this level's boxes as leaves, to decide which to split.
      const std::size_t here = s2.size() - 1;
      const double saved_hi = hi[here], saved_lo = lo[here];
      for (std::size_t x = 0; x < count; ++x) hi[here] = std::max(hi[here], ap[x]), lo[here] = std::min(lo[here], am[x]);
      double wv = 0, u = 0;
      estimate(wv, u);
      hi[here] = saved_hi, lo[here] = saved_lo;
      const double threshold = lower * (1 + o.tolerance);
      const double extra = s2[here] * wv / 2;
      std::size_t split = 0;
      for (std::size_t x = 0; x < count; ++x)
        if (ap[x] + extra > threshold) ++split;
      const long children = static_cast<long>(split) << continuous;
      const bool stop = split == 0 || continuous == 0 || evaluations + children > o.max_evaluations;
      std::vector<double> next;
      if (!stop) next.reserve(static_cast<std::size_t>(children) * k);
      for (std::size_t x = 0; x < count; ++x) {
        if (stop || ap[x] + extra <= threshold) {
          hi[here] = std::max(hi[here], ap[x]);
          lo[here] = std::min(lo[here], am[x]);
          continue;
        }
        for (long m = 0; m < (1L << continuous); ++m) {
          std::size_t bit = 0;
          for (std::size_t j = 0; j < k; ++j) {
            double c = level_cells[x * k + j];
            if (!axes[j].discrete && axes[j].degree > 0) {
              const double q = h[j] / 2 * 180 / kPi;
              c += (m >> bit) & 1 ? q : -q;
              ++bit;
            }
            next.push_back(c);
          }
        }
      }
      if (stop) {
        estimate(wv, u);
        if (w_out) *w_out = wv;
        out.obtained = std::isfinite(u);
        out.max_sensitivity = std::max(u, lower);
        out.largest_found = lower;
        out.evaluations = evaluations;
        out.tight = out.obtained && out.max_sensitivity <= threshold;
        if (!out.obtained)
          out.reason = fmt::format("the budget of {} evaluations left no finite bound", o.max_evaluations);
        else if (!out.tight)
          out.reason = fmt::format("the budget of {} evaluations left the bound {:.3g} above the largest value found",
                                   o.max_evaluations, out.max_sensitivity / lower - 1);
        return out;
      }
      for (std::size_t j = 0; j < k; ++j)
        if (!axes[j].discrete && axes[j].degree > 0) h[j] /= 2;
      level_cells.swap(next);
    }
  }
};

}  // namespace

ContinuumBound continuum_max_sensitivity(const DesignSetup& s, const Eigen::MatrixXd& g, const ContinuumOptions& o) {
  const RowField f(s);
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  std::vector<Axis> axes(program.size()), torus;
  std::size_t continuous = 0;
  bool limited = false;
  for (std::size_t j = 0; j < program.size(); ++j) {
    const symbolic::Angle& an = m.angles[program[j]];
    Axis& a = axes[j];
    a.degree = 2 * f.degrees()[j];
    if (an.discrete()) {
      a.discrete = true;
      a.values = an.values_deg;
      continue;
    }
    a.lo = an.min_deg;
    a.span = full_circle(an) ? 360.0 : an.max_deg - an.min_deg;
    if (!full_circle(an) && a.degree > 0) limited = true;
    if (a.degree > 0) ++continuous;
  }
  // First boxes: sum_j n_j h_j <= 1/2 (b <= 1/16), split evenly over the angles.
  for (auto& a : axes)
    if (!a.discrete)
      a.cells = a.degree == 0 ? 1
                              : std::max<long>(1, static_cast<long>(std::ceil(a.degree * radians(a.span) *
                                                                               static_cast<double>(continuous))));
  Search search(f, g, o);
  if (!limited) return search.run(axes, -1);
  // A limited range: the second derivative is bounded by the oscillation over the torus.
  torus = axes;
  for (auto& a : torus)
    if (!a.discrete && a.degree > 0) {
      a.span = 360;
      a.cells = static_cast<long>(std::ceil(a.degree * 2 * kPi * static_cast<double>(continuous)));
    }
  ContinuumOptions loose = o;
  loose.tolerance = std::max(o.tolerance, 1e-2);
  Search whole(f, g, loose);
  double w = 0;
  const ContinuumBound full = whole.run(torus, -1, &w);
  if (!full.obtained) return full;
  ContinuumBound out = search.run(axes, w);
  out.evaluations += full.evaluations;
  return out;
}

double round_to_resolution(const symbolic::Angle& a, double deg, double res) {
  if (a.discrete() || !(res > 0)) return deg;
  if (full_circle(a)) {
    double v = clean_degrees(std::round(deg / res) * res);
    while (v >= a.min_deg + 360 - 1e-9) v = clean_degrees(v - 360);
    while (v < a.min_deg - 1e-9) v = clean_degrees(v + 360);
    // Wrapping by 360 keeps a multiple of res only when res divides 360.
    const double r = clean_degrees(std::round(v / res) * res);
    return r >= a.min_deg - 1e-9 && r < a.min_deg + 360 - 1e-9 ? r : v;
  }
  double v = clean_degrees(std::round(deg / res) * res);
  if (v > a.max_deg + 1e-9) v = clean_degrees(std::floor(a.max_deg / res + 1e-9) * res);
  if (v < a.min_deg - 1e-9) v = clean_degrees(std::ceil(a.min_deg / res - 1e-9) * res);
  return std::clamp(v, a.min_deg, a.max_deg);
}

namespace {

Criterion loose_criterion(Criterion c) {
  c.strict = false;
  return c;
}

// M = sum of z^T z over the positions, from the field's rows (noise-weighted coordinates).
Eigen::MatrixXd field_information(const RowField& f, const std::vector<std::vector<double>>& pos) {
  Eigen::MatrixXd mi = Eigen::MatrixXd::Zero(f.dimension(), f.dimension()), z;
  for (const auto& p : pos) {
    f.rows(p, z);
    mi += z.transpose() * z;
  }
  return mi;
}

// One continuous angle of a group of positions that share its value and move it together:
// one position's angle (free programs), or one value of one angle at every position of a
// grid that has it (grid programs, which stay grids).
struct Variable {
  std::size_t angle;
  std::vector<std::size_t> positions;
};

struct Ascent {
  double utility = 0;
  int iterations = 0;
  std::string note;
  /// The positions after each step taken, the last one first (wrapped only when rounded).
  std::vector<std::vector<std::vector<double>>> path;
};

// The local ascent of u(M/N) over the variables, in place: quasi-Newton (BFGS on the inverse
// Hessian, all variables at once, so that positions that move together are moved together)
// along the exact gradient du/dx_v = (2/N) sum over the variable's positions of
// <dz_j, z G> (G the supergradient at M/N, z and dz from the harmonic form), with a
// backtracking line search that takes a step only where u rises enough (Armijo). An angle
// with a limited range is held at its end while the gradient points out of the range.
Ascent ascend(const DesignSetup& s, const RowField& f, std::vector<std::vector<double>>& pos,
              const std::vector<Variable>& vars) {
  Ascent out;
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  const std::size_t n = pos.size(), nv = vars.size();
  const Eigen::Index ch = static_cast<Eigen::Index>(f.channels()), r = f.dimension();
  const Criterion crit = loose_criterion(s.criterion);
  Criterion strict = s.criterion;
  strict.strict = true;
  const double nn = static_cast<double>(n);
  Eigen::MatrixXd dz;
  auto u_of = [&](const Eigen::MatrixXd& mm) { return utility(crit, (mm + mm.transpose()) / (2 * nn)); };
  Eigen::MatrixXd mi = field_information(f, pos);
  double u = u_of(mi);
  out.utility = u;
  if (nv == 0) return out;
  // Where the program leaves nuisance parameters undetermined (M singular, the interest
  // estimable), the ascent direction is the supergradient at M + a small ridge; the steps
  // are still judged by u(M) itself.
  const Eigen::MatrixXd ridge = 1e-9 * std::max(mi.trace(), 1e-300) / nn / static_cast<double>(r) *
                                Eigen::MatrixXd::Identity(r, r);
  std::vector<std::vector<std::size_t>> of_position(n);
  for (std::size_t v = 0; v < nv; ++v)
    for (std::size_t i : vars[v].positions) of_position[i].push_back(v);
  // The gradient in radians; empty where there is no ascent direction.
  auto gradient = [&](const Eigen::MatrixXd& mm, const std::vector<std::vector<double>>& p) -> Eigen::VectorXd {
    const Eigen::MatrixXd a = (mm + mm.transpose()) / (2 * nn);
    Eigen::MatrixXd g;
    if (utility(strict, a) > 0) g = bound_matrix(strict, a);
    else if (utility(strict, a + ridge) > 0) g = bound_matrix(strict, a + ridge);
    else return Eigen::VectorXd();
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nv));
    Eigen::MatrixXd zi, zg;
    for (std::size_t i = 0; i < n; ++i) {
      if (of_position[i].empty()) continue;
      f.rows(p[i], zi, &dz);
      zg = zi * g;
      for (std::size_t v : of_position[i])
        grad[static_cast<Eigen::Index>(v)] +=
            2 / nn * dz.middleRows(static_cast<Eigen::Index>(vars[v].angle) * ch, ch).cwiseProduct(zg).sum();
    }
    return grad;
  };
  const Eigen::Index dim = static_cast<Eigen::Index>(nv);
  Eigen::VectorXd x(dim);
  std::vector<const symbolic::Angle*> angle(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    angle[v] = &m.angles[program[vars[v].angle]];
    x[static_cast<Eigen::Index>(v)] = radians(pos[vars[v].positions.front()][vars[v].angle]);
  }
  auto place = [&](const Eigen::VectorXd& y, std::vector<std::vector<double>>& p) {
    for (std::size_t v = 0; v < nv; ++v)
      for (std::size_t i : vars[v].positions) p[i][vars[v].angle] = y[static_cast<Eigen::Index>(v)] * 180 / kPi;
  };
  // Within a limited range (radians); a full circle is periodic.
  auto project = [&](Eigen::VectorXd& y) {
    for (std::size_t v = 0; v < nv; ++v)
      if (!full_circle(*angle[v]))
        y[static_cast<Eigen::Index>(v)] =
            std::clamp(y[static_cast<Eigen::Index>(v)], radians(angle[v]->min_deg), radians(angle[v]->max_deg));
  };
  Eigen::VectorXd g = gradient(mi, pos);
  if (g.size() == 0) {
    out.note = "no ascent direction: the information matrix is singular beyond the nuisance parameters";
    return out;
  }
  // The first step's largest angle change: the candidate step.
  const double trust = std::max(radians(s.step_deg), 1e-3);
  Eigen::MatrixXd h;  // the inverse Hessian of -u, approximated; empty: not yet scaled
  std::vector<std::vector<double>> trial_pos = pos;
  int flat = 0;
  std::vector<double> history;  // u after each step
  for (int it = 0; it < 1000; ++it) {
    ++out.iterations;
    // Held at a range's end while the gradient points out of it.
    std::vector<bool> held(nv, false);
    for (std::size_t v = 0; v < nv; ++v) {
      if (full_circle(*angle[v])) continue;
      const Eigen::Index e = static_cast<Eigen::Index>(v);
      held[v] = (x[e] <= radians(angle[v]->min_deg) && g[e] < 0) || (x[e] >= radians(angle[v]->max_deg) && g[e] > 0);
    }
    Eigen::VectorXd gf = g;
    for (std::size_t v = 0; v < nv; ++v)
      if (held[v]) gf[static_cast<Eigen::Index>(v)] = 0;
    const double gmax = gf.cwiseAbs().maxCoeff();
    if (!(gmax > 0)) break;
    Eigen::VectorXd d = h.size() ? Eigen::VectorXd(h * gf) : Eigen::VectorXd(gf * (trust / gmax));
    for (std::size_t v = 0; v < nv; ++v)
      if (held[v]) d[static_cast<Eigen::Index>(v)] = 0;
    if (!(gf.dot(d) > 0)) {  // not an ascent direction: start the curvature again
      h.resize(0, 0);
      d = gf * (trust / gmax);
    }
    // No step longer than the candidate step.
    const double longest = d.cwiseAbs().maxCoeff();
    if (longest > trust) d *= trust / longest;
    double t = 1;
    bool taken = false;
    Eigen::VectorXd xt;
    Eigen::MatrixXd mt;
    double ut = u;
    for (int tries = 0; tries < 40; ++tries, t /= 2) {
      xt = x + t * d;
      project(xt);
      place(xt, trial_pos);
      mt = field_information(f, trial_pos);
      ut = u_of(mt);
      if (ut > u && ut >= u + 1e-4 * gf.dot(xt - x)) {
        taken = true;
        break;
      }
    }
    if (!taken) {
      if (h.size() == 0) break;  // not even along the gradient: a local maximum, to rounding
      h.resize(0, 0);
      continue;
    }
    const Eigen::VectorXd gt = gradient(mt, trial_pos);
    const bool small = ut - u <= 1e-15 * std::fabs(u);
    const Eigen::VectorXd step = xt - x;
    x = xt;
    out.path.push_back(trial_pos);
    std::swap(pos, trial_pos);
    mi = mt;
    u = ut;
    if (gt.size() == 0) {
      out.note = "no ascent direction: the information matrix is singular beyond the nuisance parameters";
      break;
    }
    // BFGS on -u: y = grad(-u) change = g - gt.
    const Eigen::VectorXd y = g - gt;
    g = gt;
    const double sy = step.dot(y);
    if (sy > 1e-12 * step.norm() * y.norm()) {
      if (h.size() == 0) h = Eigen::MatrixXd::Identity(dim, dim) * (sy / y.squaredNorm());
      const Eigen::VectorXd hy = h * y;
      const double rho = 1 / sy;
      h += rho * ((1 + rho * y.dot(hy)) * step * step.transpose() - hy * step.transpose() - step * hy.transpose());
    }
    flat = small ? flat + 1 : 0;
    if (flat >= 3) break;
    // A crawl: the last 25 steps together gained less than 1e-9 of u (a fraction the
    // rounding to the stand's resolution does not keep).
    history.push_back(u);
    if (history.size() > 25 && u - history[history.size() - 26] <= 1e-9 * std::fabs(u)) break;
  }
  // The angles in degrees within their ranges (a full circle wrapped to [min, min + 360)).
  for (std::size_t v = 0; v < nv; ++v) {
    double deg = x[static_cast<Eigen::Index>(v)] * 180 / kPi;
    if (full_circle(*angle[v])) {
      deg = std::fmod(deg - angle[v]->min_deg, 360.0);
      if (deg < 0) deg += 360;
      deg += angle[v]->min_deg;
    } else {
      deg = std::clamp(deg, angle[v]->min_deg, angle[v]->max_deg);
    }
    for (std::size_t i : vars[v].positions) pos[i][vars[v].angle] = deg;
  }
  // u from the final positions' rows, in their wrapped angles.
  out.utility = u_of(field_information(f, pos));
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

// u(M/N) of positions, from the field's rows.
double field_utility(const DesignSetup& s, const RowField& f, const std::vector<std::vector<double>>& pos) {
  const Eigen::MatrixXd mi = field_information(f, pos);
  const double nn = static_cast<double>(pos.size());
  return utility(loose_criterion(s.criterion), (mi + mi.transpose()) / (2 * nn));
}

// The program rounded from the ascent: its end, rounded by `round` (empty where that leaves
// no program), or where rounding the end loses against `floor`, the best rounded iterate of
// its path (rounding near a boundary of the criterion, such as positions where the nuisance
// regressors vanish, can cost more than the ascent gained).
template <class Round>
std::optional<std::vector<std::vector<double>>> rounded_program(const DesignSetup& s, const RowField& f,
                                                                const std::vector<std::vector<double>>& end,
                                                                const Ascent& a, double floor, Round round) {
  auto best = round(end);
  double best_u = best ? field_utility(s, f, *best) : -kInfinity;
  if (best_u >= floor) return best;
  for (const auto& p : a.path) {
    auto q = round(p);
    if (!q) continue;
    const double u = field_utility(s, f, *q);
    if (u > best_u) best_u = u, best = std::move(q);
  }
  return best;
}

// The program angles that a local ascent moves: continuous ones that some regressor depends on.
std::vector<std::size_t> movable_angles(const DesignSetup& s, const RowField& f) {
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  std::vector<std::size_t> movable;
  for (std::size_t j = 0; j < program.size(); ++j)
    if (!m.angles[program[j]].discrete() && f.degrees()[j] > 0) movable.push_back(j);
  return movable;
}

// The refinement's record, reset for a refinement of `e` to `resolution_deg`; false where
// there is nothing to refine (resolution 0 or no positions).
bool start_refinement(Refinement& r, const ExactDesign& e, double resolution_deg) {
  r = Refinement{};
  r.resolution_deg = resolution_deg;
  r.utility_candidates = e.utility;
  return resolution_deg > 0 && !e.positions_deg.empty();
}

// Whether the rounded program `out` keeps the candidate program `e`'s utility; its
// utility recorded, and if not, why the candidate program is kept.
bool no_worse(Refinement& r, const ExactDesign& out, const ExactDesign& e) {
  r.utility_rounded = out.utility;
  if (out.utility >= e.utility) return true;
  r.note = fmt::format("rounding to {:g} deg made the program worse than the candidate program", r.resolution_deg);
  return false;
}

}  // namespace

ExactDesign refine_design(const DesignSetup& s, const ExactDesign& e, const ApproximateDesign& approx,
                          double resolution_deg, Refinement* info) {
  if (!e.grid_deg.empty()) return refine_grid(s, e, approx, resolution_deg, info);
  Refinement local;
  Refinement& r = info ? *info : local;
  if (!start_refinement(r, e, resolution_deg)) return e;
  const RowField f(s);
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  const std::size_t k = program.size(), n = e.positions_deg.size();
  const std::vector<std::size_t> movable = movable_angles(s, f);
  std::vector<Variable> vars;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : movable) vars.push_back({j, {i}});
  std::vector<std::vector<double>> pos = e.positions_deg;
  const Ascent a = ascend(s, f, pos, vars);
  r.sweeps = a.iterations;
  r.note = a.note;
  r.utility_continuous = a.utility;
  // Rounded to what the stand can set.
  const auto round = [&](std::vector<std::vector<double>> p) -> std::optional<std::vector<std::vector<double>>> {
    for (auto& q : p)
      for (std::size_t j = 0; j < k; ++j) q[j] = round_to_resolution(m.angles[program[j]], q[j], resolution_deg);
    return p;
  };
  const std::vector<std::vector<double>> rounded = *rounded_program(s, f, pos, a, e.utility, round);
  ExactDesign out = evaluate_design(s, rounded, approx);
  if (!no_worse(r, out, e)) return e;
  for (std::size_t i = 0; i < n; ++i)
    if (rounded[i] != e.positions_deg[i]) ++r.moved;
  r.refined = true;
  std::sort(out.positions_deg.begin(), out.positions_deg.end());
  return evaluate_design(s, out.positions_deg, approx);
}

ExactDesign refine_grid(const DesignSetup& s, const ExactDesign& e, const ApproximateDesign& approx,
                        double resolution_deg, Refinement* info) {
  Refinement local;
  Refinement& r = info ? *info : local;
  if (!start_refinement(r, e, resolution_deg) || e.grid_deg.empty()) return e;
  const RowField f(s);
  const symbolic::Model& m = s.model();
  const auto& program = s.analysis->problem.program;
  const std::size_t k = program.size();
  // The grid's positions in grid order, and a variable per value of each movable angle.
  const std::vector<std::size_t> movable = movable_angles(s, f);
  std::vector<std::vector<double>> pos = grid_positions(e.grid_deg);
  std::vector<Variable> vars;
  for (std::size_t j : movable)
    for (double v : e.grid_deg[j]) {
      Variable x{j, {}};
      for (std::size_t i = 0; i < pos.size(); ++i)
        if (pos[i][j] == v) x.positions.push_back(i);
      vars.push_back(std::move(x));
    }
  const Ascent a = ascend(s, f, pos, vars);
  r.sweeps = a.iterations;
  r.note = a.note;
  r.utility_continuous = a.utility;
  // The values, read back per variable, rounded to what the stand can set; they must stay
  // distinct for the program to remain a grid of these counts. Where the ascent merges two
  // values (the criterion would rather have fewer), they are set one resolution apart.
  std::string why;
  const auto grid_values = [&](const std::vector<std::vector<double>>& p) {
    std::vector<std::vector<double>> values = e.grid_deg;
    std::size_t vi = 0;
    for (std::size_t j : movable)
      for (double& v : values[j])
        v = round_to_resolution(m.angles[program[j]], p[vars[vi++].positions.front()][j], resolution_deg);
    for (std::size_t j = 0; j < k; ++j) {
      auto& vj = values[j];
      std::sort(vj.begin(), vj.end());
      const symbolic::Angle& an = m.angles[program[j]];
      for (std::size_t q = 1; q < vj.size(); ++q)
        if (vj[q] <= vj[q - 1] + 1e-9) vj[q] = clean_degrees(vj[q - 1] + resolution_deg);
      const bool fits =
          vj.empty() || (full_circle(an) ? vj.back() < vj.front() + 360 - 1e-9 : vj.back() <= an.max_deg + 1e-9);
      if (!fits) {
        why = fmt::format("the values of {} do not stay distinct at {:g} deg", an.name, resolution_deg);
        return std::optional<std::vector<std::vector<double>>>();
      }
    }
    return std::optional<std::vector<std::vector<double>>>(values);
  };
  const auto round = [&](const std::vector<std::vector<double>>& p) {
    const auto values = grid_values(p);
    return values ? std::optional<std::vector<std::vector<double>>>(grid_positions(*values)) : std::nullopt;
  };
  const auto rounded = rounded_program(s, f, pos, a, e.utility, round);
  if (!rounded) {
    r.note = why;
    return e;
  }
  // The values of the program chosen: every combination, the last angle's fastest.
  std::vector<std::vector<double>> values(k);
  for (std::size_t j = 0; j < k; ++j) {
    for (const auto& q : *rounded)
      if (std::find(values[j].begin(), values[j].end(), q[j]) == values[j].end()) values[j].push_back(q[j]);
    std::sort(values[j].begin(), values[j].end());
  }
  ExactDesign out = evaluate_design(s, grid_positions(values), approx);
  out.grid_deg = values;
  if (!no_worse(r, out, e)) return e;
  for (std::size_t j = 0; j < k; ++j)
    for (double v : values[j])
      if (std::find(e.grid_deg[j].begin(), e.grid_deg[j].end(), v) == e.grid_deg[j].end()) ++r.moved;
  r.refined = true;
  return out;
}

}  // namespace harmonid::numeric
