#include "numeric/approximate.h"
#include "numeric/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "symbolic/errors.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

namespace {

// Maximizes a unimodal f on [a, b] (Brent's method: golden section with parabolic steps).
template <class F>
double brent_maximize(F f, double a, double b, double tol) {
  const double golden = 0.3819660112501051;
  double x = a + golden * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0, e = 0;
  for (int it = 0; it < 100; ++it) {
    const double m = (a + b) / 2, t1 = tol * std::fabs(x) + tol, t2 = 2 * t1;
    if (std::fabs(x - m) <= t2 - (b - a) / 2) break;
    bool golden_step = true;
    if (std::fabs(e) > t1) {
      double r = (x - w) * (fv - fx), q = (x - v) * (fw - fx);
      double p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::fabs(q);
      const double etemp = e;
      e = d;
      if (std::fabs(p) < std::fabs(q * etemp / 2) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < t2 || b - u < t2) d = x < m ? t1 : -t1;
        golden_step = false;
      }
    }
    if (golden_step) {
      e = (x < m ? b : a) - x;
      d = golden * e;
    }
    const double u = std::fabs(d) >= t1 ? x + d : x + (d > 0 ? t1 : -t1);
    const double fu = f(u);
    if (fu >= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu >= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu >= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

// The exchange of weight alpha from position l to position k with several channels:
// M(alpha) = M + U (alpha J) U^T, U = [Z_k^T Z_l^T] (r x 2c), J = diag(I_c, -I_c), so by the
// determinant lemma det M(alpha) / det M = det(I + alpha J G), G = U^T M^-1 U. G is positive
// semidefinite, G = R^T R (pivoted LDLT), and J G = (J R^T) R has the eigenvalues of the
// symmetric S = R J R^T: det M(alpha) / det M = det(I + alpha S) = det(I + alpha T), T the
// tridiagonal matrix similar to S (Householder), a determinant that the three-term
// recurrence of its leading minors gives with its derivatives in O(c) at any alpha:
// no eigenvalues are needed.
struct PencilWork {
  Eigen::MatrixXd p, g, r, t, perm;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::Tridiagonalization<Eigen::MatrixXd> tri;
};

// The determinant ratio's T: its diagonal and its squared subdiagonal, one vector of
// 2n - 1 entries.
void pencil_tridiagonal(const Eigen::MatrixXd& ainv, const Eigen::MatrixXd& u, Eigen::Index c,
                        PencilWork& w, Eigen::VectorXd& out) {
  const Eigen::Index n = u.cols();
  // The products are small (r x r by r x 2c): coefficient by coefficient, without the
  // packing of the blocked product.
  w.p.noalias() = ainv.lazyProduct(u);
  w.g.noalias() = u.transpose().lazyProduct(w.p);
  w.t = (w.g + w.g.transpose()) / 2;
  w.ldlt.compute(w.t);
  // G = P^T L D L^T P, so R = D^(1/2) L^T P (rounding-level negative pivots as 0).
  w.perm.setIdentity(n, n);
  w.perm = w.ldlt.transpositionsP() * w.perm;
  w.t = w.ldlt.matrixU();
  w.r.noalias() = w.t.lazyProduct(w.perm);
  w.r = w.ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().asDiagonal() * w.r;
  w.t = w.r;
  w.t.rightCols(n - c) *= -1;
  w.g.noalias() = w.t.lazyProduct(w.r.transpose());
  out.resize(2 * n - 1);
  if (n == 1) {
    out(0) = w.g(0, 0);
    return;
  }
  w.tri.compute(w.g);
  out.head(n) = w.tri.diagonal();
  out.tail(n - 1) = w.tri.subDiagonal().array().square();
}

// det(I + t T) and its first two derivatives in t, by the recurrence of the leading minors
//     p_k = (1 + t a_k) p_(k-1) - t^2 b_k^2 p_(k-2)
// (`tri` as pencil_tridiagonal gives it: a, then b^2).
void pencil_determinant(const Eigen::VectorXd& tri, double t, double& p, double& d1, double& d2) {
  const Eigen::Index n = (tri.size() + 1) / 2;
  double p2 = 0, q2 = 0, s2 = 0;  // p_(k-2) and its derivatives
  double p1 = 1, q1 = 0, s1 = 0;  // p_(k-1)
  for (Eigen::Index k = 0; k < n; ++k) {
    const double a = tri(k), f = 1 + t * a;
    double pk = f * p1, qk = a * p1 + f * q1, sk = 2 * a * q1 + f * s1;
    if (k > 0) {
      const double b2 = tri(n + k - 1);
      pk -= t * t * b2 * p2;
      qk -= b2 * (2 * t * p2 + t * t * q2);
      sk -= b2 * (2 * p2 + 4 * t * q2 + t * t * s2);
    }
    p2 = p1, q2 = q1, s2 = s1;
    p1 = pk, q1 = qk, s1 = sk;
  }
  p = p1, d1 = q1, d2 = s1;
}

// The step alpha in [lo, hi] (lo <= 0 <= hi) maximizing
//     f(alpha) = log p(alpha) - log q(alpha),
// the log-determinant ratio of M(alpha) (D; Ds: less that of the nuisance block, q; q = 1
// for an empty one), p and q from their tridiagonal matrices (pencil_determinant). f is concave on the segment (log det of M, and of its Schur complement
// on the interest, along a line; M(alpha) is a design there, so p and q stay nonnegative),
// so its maximum is an end point or the root of the decreasing f'; safeguarded Newton on f'
// (bisection whenever a Newton step leaves the bracket). 0 where no step gains.
double maximize_pencil(const Eigen::VectorXd& pe, const Eigen::VectorXd& qe, double lo, double hi) {
  // f'(0) = tr T_p - tr T_q.
  const Eigen::Index np = (pe.size() + 1) / 2, nq = (qe.size() + 1) / 2;
  const double d0 = pe.head(np).sum() - qe.head(nq).sum();
  if (!(d0 != 0) || !std::isfinite(d0)) return 0;
  // Search towards the ascent: alpha = sign t, t in (0, end].
  const double sign = d0 > 0 ? 1.0 : -1.0;
  const double end = d0 > 0 ? hi : -lo;
  if (!(end > 0)) return 0;
  // f, f' and f'' at t; false outside the domain (M(alpha) numerically singular).
  const auto eval = [&](double t, double& f, double& d1, double& d2) {
    const double a = sign * t;
    double p = 0, p1 = 0, p2 = 0;
    pencil_determinant(pe, a, p, p1, p2);
    if (!(p > 1e-12)) return false;
    double q = 1, q1 = 0, q2 = 0;
    if (qe.size() > 0) {
      pencil_determinant(qe, a, q, q1, q2);
      if (!(q > 0)) return false;
    }
    const double lp = sign * p1 / p, lq = sign * q1 / q;
    f = std::log(p) - std::log(q);
    d1 = lp - lq;
    d2 = (p2 / p - lp * lp) - (q2 / q - lq * lq);
    return std::isfinite(f) && std::isfinite(d1);
  };
  double f = 0, d1 = 0, d2 = 0;
  double best = 0, fbest = 0;
  if (eval(end, f, d1, d2) && d1 >= 0) {
    best = end, fbest = f;
  } else {
    // f'(0) > 0 and f'(end) < 0 (or end outside the domain): the root in between.
    double a = 0, b = end, t = 0, f0 = 0, dt = 0, d2t = 0;
    eval(0, f0, dt, d2t);
    double da = dt, d2a = d2t;
    for (int it = 0; it < 200; ++it) {
      double next = d2t < 0 ? t - dt / d2t : a - 1;
      if (!(next > a && next < b)) next = a + (b - a) / 2;
      double fn = 0, dn = 0, d2n = 0;
      if (!eval(next, fn, dn, d2n)) {
        b = next;  // beyond the domain: the root is below; Newton again from a
        t = a, dt = da, d2t = d2a;
        continue;
      }
      const double moved = std::fabs(next - t);
      t = next, dt = dn, d2t = d2n;
      if (fn > fbest) best = t, fbest = fn;
      if (dn > 0) a = t, da = dn, d2a = d2n;
      else if (dn < 0) b = t;
      else break;
      if (moved <= 1e-15 * end || b - a <= 1e-15 * end) break;
    }
  }
  return fbest > 1e-15 ? sign * best : 0;
}

// The matrix game max_beta min_t (P beta)_t over the simplices (P > 0), by the simplex
// method on  max sum x  s.t.  P^T x <= 1, x >= 0: lambda = x / sum x is the minimizer's
// strategy over the rows, and the dual prices of the columns give beta.
void solve_game(const Eigen::MatrixXd& p, Eigen::VectorXd& beta, Eigen::VectorXd& lambda) {
  const Eigen::Index rows = p.cols(), cols = p.rows();  // of P^T
  Eigen::MatrixXd tab = Eigen::MatrixXd::Zero(rows + 1, cols + rows + 1);
  tab.topLeftCorner(rows, cols) = p.transpose();
  tab.block(0, cols, rows, rows).setIdentity();
  tab.col(cols + rows).head(rows).setOnes();
  tab.row(rows).head(cols).setConstant(-1);
  std::vector<Eigen::Index> basis(static_cast<std::size_t>(rows));
  for (Eigen::Index i = 0; i < rows; ++i) basis[static_cast<std::size_t>(i)] = cols + i;
  for (int it = 0; it < 10000; ++it) {
    // Bland's rule: the first improving column, the first row of least ratio.
    Eigen::Index enter = -1;
    for (Eigen::Index j = 0; j < cols + rows; ++j)
      if (tab(rows, j) < -1e-12) {
        enter = j;
        break;
      }
    if (enter < 0) break;
    Eigen::Index leave = -1;
    double ratio = kInf;
    for (Eigen::Index i = 0; i < rows; ++i)
      if (tab(i, enter) > 1e-12) {
        const double q = tab(i, cols + rows) / tab(i, enter);
        if (q < ratio - 1e-15 || (q <= ratio + 1e-15 && leave >= 0 &&
                                   basis[static_cast<std::size_t>(i)] < basis[static_cast<std::size_t>(leave)]))
          ratio = q, leave = i;
      }
    if (leave < 0) break;  // unbounded: cannot happen for P > 0
    tab.row(leave) /= tab(leave, enter);
    for (Eigen::Index i = 0; i <= rows; ++i)
      if (i != leave && tab(i, enter) != 0) tab.row(i) -= tab(i, enter) * tab.row(leave);
    basis[static_cast<std::size_t>(leave)] = enter;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    if (basis[static_cast<std::size_t>(i)] < cols) x(basis[static_cast<std::size_t>(i)]) = tab(i, cols + rows);
  const Eigen::VectorXd y = tab.row(rows).segment(cols, rows).transpose().cwiseMax(0.0);
  lambda = x / x.sum();
  beta = y / y.sum();
}

Criterion loose(Criterion c) {
  c.strict = false;
  return c;
}

class Solver {
 public:
  Solver(const Candidates& c, const Criterion& crit, const ApproximateOptions& o)
      : c_(c), crit_(crit), o_(o), rng_(o.seed), n_(c.size()), r_(c.z.cols()), w_(n_, 0.0) {
    // The multiplicative and exchange steps need M^-1: the solver's designs stay positive
    // definite (an optimum with a singular nuisance block is approached from inside).
    crit_.strict = true;
    target_ = crit;
    target_.strict = true;
    if (crit.kind == CriterionKind::E || crit.kind == CriterionKind::Minimax) {
      crit_.kind = CriterionKind::A;
      crit_.weight.resize(0, 0);
    }
    closed_form_ = c.channels == 1 && (crit_.kind == CriterionKind::D ||
                                       crit_.kind == CriterionKind::Ds || crit_.kind == CriterionKind::A);
    // Several channels per position: the line search of D and Ds by the eigenvalues of the
    // rank-2c update (maximize_pencil).
    block_form_ = o.block_line_search && c.channels > 1 && (crit_.kind == CriterionKind::D || crit_.kind == CriterionKind::Ds);
    fast_ = closed_form_ || block_form_;
    if (crit_.kind == CriterionKind::Ds) nuisance_ = crit_.nuisance();
    // Criteria of the interest: where the optimum leaves nuisance parameters undetermined
    // (its support where every nuisance regressor vanishes), M itself tends to a singular
    // matrix, and the solver crawls along that boundary. It optimizes u(M + R) instead
    // (ApproximateOptions::nuisance_ridge): M + R stays positive definite, u(M + R) - u(M)
    // is of the order of R, and the supergradient at M + R still bounds every design
    // (bound_at). On the seed at A = 90, R = 1e-4 costs 2e-4 of the certificate; 1e-5 is
    // 20 times slower.
    if (o.nuisance_ridge > 0 && crit.kind != CriterionKind::D && !crit.nuisance().empty()) {
      const Eigen::MatrixXd& mean = uniform_information();
      ridge_ = Eigen::MatrixXd::Zero(r_, r_);
      for (Eigen::Index i : crit.nuisance()) ridge_(i, i) = o.nuisance_ridge * mean(i, i);
    }
    const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
    zk_.resize(r_), zl_.resize(r_), pk_.resize(r_), pl_.resize(r_);
    const Eigen::Index ns = static_cast<Eigen::Index>(crit.s());
    pki_.resize(ns), pli_.resize(ns), wp_.resize(ns);
    nk_.resize(k), nl_.resize(k), qk_.resize(k), ql_.resize(k);
    const Eigen::Index ch = static_cast<Eigen::Index>(c.channels);
    u_.resize(r_, 2 * ch), un_.resize(k, 2 * ch);
  }

  ApproximateDesign run() {
    start();
    rounds(o_.tolerance, o_.max_rounds);
    if (target_.kind == CriterionKind::E || target_.kind == CriterionKind::Minimax) return dual();
    return finish();
  }

 private:
  const Candidates& c_;
  Criterion crit_;
  ApproximateOptions o_;
  Random rng_;
  std::size_t n_;
  Eigen::Index r_;
  std::vector<double> w_;
  std::vector<std::size_t> support_;
  std::vector<std::size_t> work_;
  Eigen::MatrixXd m_, minv_, mnn_inv_;
  std::vector<Eigen::Index> nuisance_;
  bool closed_form_ = false;
  bool block_form_ = false;  // several channels, D or Ds
  bool fast_ = false;        // closed_form_ or block_form_: exchanges with M^-1 kept
  int rounds_ = 0;
  long exchanges_ = 0, since_refresh_ = 0;
  Eigen::VectorXd zk_, zl_, pk_, pl_, nk_, nl_, qk_, ql_, pki_, pli_, wp_, vt_;
  // Several channels: U = [Z_k^T Z_l^T], its nuisance rows, the tridiagonal matrices of the
  // update's determinant ratios (pencil_tridiagonal).
  Eigen::MatrixXd u_, un_;
  Eigen::VectorXd mu_, nu_;
  PencilWork pencil_;
  Criterion target_;  // E and minimax: what the A designs approach
  Eigen::MatrixXd mean_;   // uniform_information(), once computed
  Eigen::MatrixXd ridge_;  // the nuisance ridge R, or empty

  auto rows(std::size_t x) const {
    return c_.z.middleRows(static_cast<Eigen::Index>(x * c_.channels),
                           static_cast<Eigen::Index>(c_.channels));
  }

  double log_u(const Eigen::MatrixXd& m) const { return log_utility(crit_, m); }

  // The information per measurement of the uniform design on every candidate, computed
  // once when first needed.
  const Eigen::MatrixXd& uniform_information() {
    if (mean_.size() == 0) {
      mean_ = Eigen::MatrixXd::Zero(r_, r_);
      for (std::size_t x = 0; x < n_; ++x) mean_ += c_.outer(x);
      mean_ /= static_cast<double>(n_);
    }
    return mean_;
  }

  // A majorizing matrix near M. u is concave and positively homogeneous, so the
  // supergradient G at any positive definite N bounds every design: u(M') <= tr(G M').
  // Where the weights have left M (numerically) singular, as where the optimum leaves
  // nuisance parameters undetermined (every stand-error regressor vanishing at its
  // support), N = M + delta Mbar with Mbar the uniform design's information, delta as
  // small as keeps N positive definite; the certificate is then a little weaker, never
  // invalid.
  Eigen::MatrixXd bound_at(const Criterion& c, const Eigen::MatrixXd& m) {
    if (utility(c, m) > 0) return bound_matrix(c, m);
    const Eigen::MatrixXd& mean = uniform_information();
    const double scale = m.trace() / std::max(mean.trace(), 1e-300);
    for (double delta : {1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
      const Eigen::MatrixXd n = m + delta * scale * mean;
      if (utility(c, n) > 0) return bound_matrix(c, n);
    }
    throw std::logic_error("approximate design: no positive definite information near the design");
  }

  void rebuild() {
    std::sort(work_.begin(), work_.end());
    work_.erase(std::unique(work_.begin(), work_.end()), work_.end());
    support_.clear();
    double total = 0;
    for (std::size_t x : work_)
      if (w_[x] > 0) total += w_[x];
    for (std::size_t x : work_)
      if (w_[x] > 0) {
        w_[x] /= total;
        support_.push_back(x);
      }
    std::vector<double> ws;
    for (std::size_t x : support_) ws.push_back(w_[x]);
    m_ = information(c_, support_, ws);
    if (ridge_.size() > 0) m_ += ridge_;
    refresh_inverses();
  }

  // The design's own information, without the nuisance ridge.
  Eigen::MatrixXd plain() const { return ridge_.size() > 0 ? Eigen::MatrixXd(m_ - ridge_) : m_; }

  void refresh_inverses() {
    since_refresh_ = 0;
    if (!fast_) return;
    minv_ = m_.llt().solve(Eigen::MatrixXd::Identity(r_, r_));
    if (!nuisance_.empty()) {
      const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
      const Eigen::MatrixXd mnn = m_(nuisance_, nuisance_);
      mnn_inv_ = mnn.llt().solve(Eigen::MatrixXd::Identity(k, k));
    }
  }

  // A random subset with uniform weights, grown until M is positive definite.
  void start() {
    std::size_t size = std::min<std::size_t>(n_, std::max<Eigen::Index>(200, 20 * r_));
    for (;;) {
      std::vector<std::size_t> all(n_);
      std::iota(all.begin(), all.end(), 0);
      if (size < n_) {
        for (std::size_t i = 0; i < size; ++i) std::swap(all[i], all[i + rng_.below(n_ - i)]);
        all.resize(size);
      }
      std::fill(w_.begin(), w_.end(), 0.0);
      for (std::size_t x : all) w_[x] = 1.0;
      work_ = all;
      rebuild();
      if (utility(crit_, m_) > 0) break;
      if (size == n_)
        throw InputError(Place{"", "--step", 0, 0},
                         "no design on the candidate positions makes every identifiable "
                         "parameter estimable (the angle values alias); try a finer --step");
      size = std::min(n_, size * 4);
    }
    // A few multiplicative steps concentrate the weight before the exchanges.
    const double lambda = crit_.kind == CriterionKind::D ? 1.0 : 0.5;
    for (int it = 0; it < 30; ++it) {
      const Eigen::MatrixXd g = bound_at(crit_, m_);
      const double u = utility(crit_, m_);
      double total = 0;
      for (std::size_t x : support_) {
        const auto h = rows(x);
        const double d = (h * g).cwiseProduct(h).sum();
        w_[x] *= std::pow(std::max(d, 0.0) / u, lambda);
        total += w_[x];
      }
      for (std::size_t x : support_) w_[x] /= total;
      rebuild();
    }
    const std::vector<double> saved = w_;
    const double wmax = *std::max_element(w_.begin(), w_.end());
    for (std::size_t x : support_)
      if (w_[x] < 1e-6 * wmax) w_[x] = 0;
    rebuild();
    if (!(utility(crit_, m_) > 0)) {
      w_ = saved;
      rebuild();
    }
  }

  // The line search of one exchange: alpha in [-w_k, w_l] moved from l to k.
  double step(std::size_t k, std::size_t l) {
    const double lo = -w_[k], hi = w_[l];
    if (!(hi - lo > 0)) return 0;
    if (block_form_) {
      const Eigen::Index ch = static_cast<Eigen::Index>(c_.channels);
      u_.leftCols(ch) = rows(k).transpose();
      u_.rightCols(ch) = rows(l).transpose();
      pencil_tridiagonal(minv_, u_, ch, pencil_, mu_);
      if (nuisance_.empty()) {
        nu_.resize(0);
      } else {
        un_ = u_(nuisance_, Eigen::all);
        pencil_tridiagonal(mnn_inv_, un_, ch, pencil_, nu_);
      }
      return maximize_pencil(mu_, nu_, lo, hi);
    }
    if (closed_form_) {
      zk_ = c_.z.row(static_cast<Eigen::Index>(k)).transpose();
      zl_ = c_.z.row(static_cast<Eigen::Index>(l)).transpose();
      pk_.noalias() = minv_ * zk_;
      pl_.noalias() = minv_ * zl_;
      const double dk = zk_.dot(pk_), dl = zl_.dot(pl_), dkl = zk_.dot(pl_);
      // det(M_alpha) / det(M) = q1(alpha) = 1 + a1 alpha - b1 alpha^2.
      const double a1 = dk - dl, b1 = std::max(0.0, dk * dl - dkl * dkl);
      const auto q1 = [&](double a) { return 1 + a1 * a - b1 * a * a; };
      double cand[4] = {lo, hi, lo, lo};
      int nc = 2;
      // Real roots of c2 a^2 + c1 a + c0 (stable form) join the candidates.
      const auto roots = [&](double c2, double c1, double c0) {
        if (std::fabs(c2) > 1e-300) {
          const double disc = c1 * c1 - 4 * c2 * c0;
          if (disc < 0) return;
          const double qq = -0.5 * (c1 + (c1 >= 0 ? std::sqrt(disc) : -std::sqrt(disc)));
          if (qq != 0) cand[nc++] = c0 / qq;
          cand[nc++] = qq / c2;
        } else if (c1 != 0) {
          cand[nc++] = -c0 / c1;
        }
      };
      // A: the trace form below; D and Ds: the determinant ratios.
      const bool trace = crit_.kind == CriterionKind::A;
      double t0 = 0, e = 0, g = 0, a2 = 0, b2 = 0;
      if (trace) {
        // Woodbury: tr(W M_alpha^-1) = tr(W M^-1) + alpha (e + alpha g) / q1(alpha), with
        // Y = P^T W P over P = M^-1 [z_k z_l]; stationary where (a1 g + b1 e) a^2 + 2 g a + e = 0.
        double ykk = 0, ykl = 0, yll = 0;
        const std::size_t ns = crit_.s();
        if (crit_.weight.size() > 0) {
          pki_ = pk_(crit_.interest);
          pli_ = pl_(crit_.interest);
          wp_.noalias() = crit_.weight * pki_;
          ykk = pki_.dot(wp_);
          ykl = pli_.dot(wp_);
          wp_.noalias() = crit_.weight * pli_;
          yll = pli_.dot(wp_);
          for (std::size_t i = 0; i < ns; ++i)
            for (std::size_t j = 0; j < ns; ++j)
              t0 += crit_.weight(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) *
                    minv_(crit_.interest[j], crit_.interest[i]);
        } else {
          for (std::size_t i = 0; i < ns; ++i) {
            const Eigen::Index q = crit_.interest[i];
            const double w = crit_.scale(static_cast<Eigen::Index>(i)) * crit_.scale(static_cast<Eigen::Index>(i));
            ykk += w * pk_(q) * pk_(q);
            ykl += w * pk_(q) * pl_(q);
            yll += w * pl_(q) * pl_(q);
            t0 += w * minv_(q, q);
          }
        }
        e = yll - ykk;
        g = dl * ykk - 2 * dkl * ykl + dk * yll;
        roots(a1 * g + b1 * e, 2 * g, e);
      } else {
        // Ds: log q1 - log q2 with q2 the same ratio for the nuisance block (q2 = 1 for D);
        // stationary where (a1 b2 - a2 b1) a^2 + 2 (b2 - b1) a + a1 - a2 = 0.
        if (!nuisance_.empty()) {
          nk_ = zk_(nuisance_);
          nl_ = zl_(nuisance_);
          qk_.noalias() = mnn_inv_ * nk_;
          ql_.noalias() = mnn_inv_ * nl_;
          const double ek = nk_.dot(qk_), el = nl_.dot(ql_), ekl = nk_.dot(ql_);
          a2 = ek - el;
          b2 = std::max(0.0, ek * el - ekl * ekl);
        }
        roots(a1 * b2 - a2 * b1, 2 * (b2 - b1), a1 - a2);
      }
      const auto f = [&](double a) {
        const double qa = q1(a);
        if (!(qa > 1e-12)) return -kInf;
        if (trace) {
          const double t = t0 + a * (e + a * g) / qa;
          return t > 0 ? std::log(t0) - std::log(t) : -kInf;
        }
        const double qb = 1 + a2 * a - b2 * a * a;
        return qb > 0 ? std::log(qa) - std::log(qb) : -kInf;
      };
      double best = 0, fbest = 0;
      for (int i = 0; i < nc; ++i) {
        const double a = cand[i];
        if (!(a >= lo && a <= hi)) continue;
        const double fa = f(a);
        if (fa > fbest) best = a, fbest = fa;
      }
      return fbest > 1e-15 ? best : 0;
    }
    const Eigen::MatrixXd delta = c_.outer(k) - c_.outer(l);
    const double f0 = log_u(m_);
    const auto f = [&](double a) { return log_u(m_ + a * delta); };
    const double a = brent_maximize(f, lo, hi, 1e-10);
    // The end points are where a support point leaves; Brent approaches them only to tol.
    double best = a, fbest = f(a);
    for (double e : {lo, hi})
      if (const double fe = f(e); fe >= fbest) best = e, fbest = fe;
    return fbest > f0 + 1e-15 * std::fabs(f0) ? best : 0;
  }

  // Sherman-Morrison: inv <- (A + s v v^T)^-1 from inv = A^-1; false when nearly singular.
  static bool rank_one(Eigen::MatrixXd& inv, const Eigen::VectorXd& v, double s, Eigen::VectorXd& p) {
    p.noalias() = inv * v;
    const double den = 1 + s * v.dot(p);
    if (!(den > 1e-9)) return false;
    inv.noalias() -= (s / den) * p * p.transpose();
    return true;
  }

  // inv <- (A + s (U U^T - D D^T))^-1 from inv = A^-1, s >= 0, by one rank-one update per
  // column, those of U first: every intermediate matrix lies above the result and stays
  // positive definite. `v` and `p` are work vectors. False at the first nearly singular
  // update (inv is then to be recomputed).
  template <class Up, class Down>
  static bool exchange_inverse(Eigen::MatrixXd& inv, const Up& up, const Down& down, double s,
                               Eigen::VectorXd& v, Eigen::VectorXd& p) {
    for (Eigen::Index j = 0; j < up.cols(); ++j) {
      v = up.col(j);
      if (!rank_one(inv, v, s, p)) return false;
    }
    for (Eigen::Index j = 0; j < down.cols(); ++j) {
      v = down.col(j);
      if (!rank_one(inv, v, -s, p)) return false;
    }
    return true;
  }

  void apply(std::size_t k, std::size_t l, double a) {
    if (a == 0) return;
    const double wk = w_[k], wl = w_[l];
    w_[k] += a;
    w_[l] -= a;
    if (w_[k] < 1e-15) w_[k] = 0;
    if (w_[l] < 1e-15) w_[l] = 0;
    const bool small = w_[k] < 1e-6 || w_[l] < 1e-6;
    const Eigen::MatrixXd saved = small ? m_ : Eigen::MatrixXd();
    if (c_.channels == 1) {
      const auto zk = c_.z.row(static_cast<Eigen::Index>(k));
      const auto zl = c_.z.row(static_cast<Eigen::Index>(l));
      m_.noalias() += a * zk.transpose() * zk;
      m_.noalias() -= a * zl.transpose() * zl;
    } else {
      // Coefficient by coefficient: r x c by c x r is too small for the blocked product.
      m_.noalias() += (a * rows(k).transpose()).lazyProduct(rows(k));
      m_.noalias() -= (a * rows(l).transpose()).lazyProduct(rows(l));
    }
    // A point leaving the support may leave M singular where the optimum lies on the
    // boundary (nuisance undetermined): the solver stays inside, the step is not taken.
    if (small && !(utility(crit_, m_) > 0)) {
      w_[k] = wk, w_[l] = wl;
      m_ = saved;
      return;
    }
    ++exchanges_;
    if (!fast_) return;
    // The inverses follow by rank-one updates (one per channel, the positive ones first),
    // and are recomputed now and then and whenever an update is ill-conditioned.
    bool ok = ++since_refresh_ < 500;
    const double s = std::fabs(a);
    if (block_form_) {
      const Eigen::Index ch = static_cast<Eigen::Index>(c_.channels);
      const Eigen::Index up = a > 0 ? 0 : ch, down = a > 0 ? ch : 0;
      ok = ok && exchange_inverse(minv_, u_.middleCols(up, ch), u_.middleCols(down, ch), s, zk_, pk_);
      if (ok && !nuisance_.empty())
        ok = exchange_inverse(mnn_inv_, un_.middleCols(up, ch), un_.middleCols(down, ch), s, nk_, qk_);
    } else {
      ok = ok && exchange_inverse(minv_, a > 0 ? zk_ : zl_, a > 0 ? zl_ : zk_, s, vt_, pk_);
      if (ok && !nuisance_.empty())
        ok = exchange_inverse(mnn_inv_, a > 0 ? nk_ : nl_, a > 0 ? nl_ : nk_, s, vt_, qk_);
    }
    if (!ok) refresh_inverses();
  }

  void exchange(std::size_t k, std::size_t l) {
    if (k == l || (w_[k] <= 0 && w_[l] <= 0)) return;
    apply(k, l, step(k, l));
  }

  Eigen::VectorXd work_sensitivities(const Eigen::MatrixXd& g) const {
    Eigen::VectorXd d(static_cast<Eigen::Index>(work_.size()));
    for (std::size_t i = 0; i < work_.size(); ++i) {
      const auto h = rows(work_[i]);
      d(static_cast<Eigen::Index>(i)) =
          c_.channels == 1 ? (h * g).cwiseProduct(h).sum() : h.lazyProduct(g).cwiseProduct(h).sum();
    }
    return d;
  }

  // REX rounds on the working set; one sweep over all candidates between rounds.
  void rounds(double tol, int max_rounds) {
    double gap = 1;
    for (int round = 0; round < max_rounds; ++round) {
      ++rounds_;
      // The working set need not be solved much better than the whole problem is.
      inner(std::max(tol / 4, gap / 20));
      rebuild();
      const Eigen::MatrixXd g = bound_at(crit_, m_);
      const double u = utility(crit_, m_);
      const Eigen::VectorXd d = sensitivities(c_, g);
      gap = 1 - u / d.maxCoeff();
      if (gap <= tol) return;
      // The next working set: the support, and the local maxima of the sensitivity that
      // violate the equivalence theorem with their neighbours (the optimum of a fine grid
      // often splits its weight between neighbouring values).
      const double level = u * (1 + tol / 4);
      std::vector<std::size_t> peaks;
      for (std::size_t x = 0; x < n_; ++x) {
        const double dx = d(static_cast<Eigen::Index>(x));
        if (dx <= level) continue;
        bool peak = true;
        for (std::size_t y : c_.neighbours(x))
          if (d(static_cast<Eigen::Index>(y)) > dx || (d(static_cast<Eigen::Index>(y)) == dx && y < x)) {
            peak = false;
            break;
          }
        if (peak) peaks.push_back(x);
      }
      const std::size_t keep = std::max<std::size_t>(20, 4 * static_cast<std::size_t>(r_));
      if (peaks.size() > keep) {
        std::nth_element(peaks.begin(), peaks.begin() + static_cast<std::ptrdiff_t>(keep), peaks.end(),
                         [&](std::size_t a, std::size_t b) {
                           const double da = d(static_cast<Eigen::Index>(a)),
                                        db = d(static_cast<Eigen::Index>(b));
                           return da != db ? da > db : a < b;
                         });
        peaks.resize(keep);
      }
      work_ = support_;
      for (std::size_t x : peaks) {
        work_.push_back(x);
        for (std::size_t y : c_.neighbours(x)) work_.push_back(y);
      }
      rebuild();
    }
  }

  void inner(double tol) {
    // Exchanges of several channels cost a 2c x 2c eigenvalue problem each: fewer pairs
    // per pass, more passes.
    const std::size_t pair_cap = block_form_ ? 400 : 2000;
    for (int it = 0; it < (fast_ ? 100 : 400); ++it) {
      refresh_inverses();
      const Eigen::MatrixXd g = bound_at(crit_, m_);
      const double u = utility(crit_, m_);
      const Eigen::VectorXd d = work_sensitivities(g);
      std::vector<std::size_t> order(work_.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const double da = d(static_cast<Eigen::Index>(a)), db = d(static_cast<Eigen::Index>(b));
        return da != db ? da > db : a < b;
      });
      const double dmax = d(static_cast<Eigen::Index>(order.front()));
      if (dmax / u - 1 <= tol) return;
      // The leading exchange: from the worst support point to the best candidate.
      std::size_t worst = work_.size();
      for (std::size_t i = 0; i < work_.size(); ++i)
        if (w_[work_[i]] > 0 &&
            (worst == work_.size() || d(static_cast<Eigen::Index>(i)) < d(static_cast<Eigen::Index>(worst))))
          worst = i;
      exchange(work_[order.front()], work_[worst]);
      if (!fast_) {
        // Without a closed-form line search, multiplicative steps w_x (d_x / u)^(1/2) do
        // the bulk of the work (monotone for these criteria) between leading exchanges.
        const Eigen::MatrixXd g2 = bound_at(crit_, m_);
        const double u2 = utility(crit_, m_);
        const Eigen::VectorXd d2 = work_sensitivities(g2);
        double total = 0;
        for (std::size_t i = 0; i < work_.size(); ++i) {
          double& w = w_[work_[i]];
          if (i == order.front() && w == 0) w = 1e-3 / static_cast<double>(work_.size());
          w *= std::sqrt(std::max(0.0, d2(static_cast<Eigen::Index>(i))) / u2);
          total += w;
        }
        const std::vector<double> before = w_;
        for (std::size_t x : work_) {
          w_[x] /= total;
          if (w_[x] < 1e-14) w_[x] = 0;
        }
        rebuild();
        if (!(utility(crit_, m_) > 0)) {
          // Dropping the smallest weights left M singular: keep them.
          for (std::size_t x : work_) w_[x] = before[x] / total;
          rebuild();
        }
        continue;
      }
      // Then pairs in random order among the support and the leading candidates.
      std::vector<std::size_t> supp;
      for (std::size_t x : work_)
        if (w_[x] > 0) supp.push_back(x);
      std::vector<std::size_t> lead;
      const std::size_t nlead = std::min(work_.size(), std::max<std::size_t>(2 * supp.size(), 10));
      for (std::size_t i = 0; i < nlead; ++i) lead.push_back(work_[order[i]]);
      for (std::size_t x : supp) lead.push_back(x);
      std::sort(lead.begin(), lead.end());
      lead.erase(std::unique(lead.begin(), lead.end()), lead.end());
      rng_.shuffle(lead);
      rng_.shuffle(supp);
      if (lead.size() * supp.size() <= pair_cap) {
        for (std::size_t k : lead)
          for (std::size_t l : supp) exchange(k, l);
      } else {
        for (std::size_t p = 0; p < pair_cap; ++p)
          exchange(lead[rng_.below(lead.size())], supp[rng_.below(supp.size())]);
      }
    }
  }

  // The worst scaled variance of a design: max_i rho_i^2 V_ii (minimax) or
  // lambda_max(R V R) (E), with the direction where it is attained.
  double worst(const Eigen::MatrixXd& m, Eigen::VectorXd& dir) const {
    Eigen::MatrixXd v;
    if (!interest_covariance(target_, m, v)) return kInf;
    const Eigen::MatrixXd rvr = target_.scale.asDiagonal() * v * target_.scale.asDiagonal();
    if (target_.kind == CriterionKind::Minimax) {
      Eigen::Index i = 0;
      const double w = rvr.diagonal().maxCoeff(&i);
      dir = Eigen::VectorXd::Unit(rvr.rows(), i);
      return w;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(rvr);
    dir = es.eigenvectors().col(rvr.rows() - 1);
    return es.eigenvalues()(rvr.rows() - 1);
  }

  // E and minimax by their duals: the worst scaled variance of the optimum is
  //     max over E >= 0, tr E = 1 of  g(E) = min_xi tr(E R V(xi) R)
  // (E diagonal for minimax), an A design for the weight W = R E R. Cutting planes: each
  // A design xi_t certifies g(E_t) >= 1 / max_x d_t(x) and bounds g(E) <= tr(E S_t),
  // S_t = R V_t R; the linear program over the directions found gives the next E and the
  // mixture of the xi_t whose worst variance is the upper bound.
  ApproximateDesign dual() {
    const std::size_t s = target_.s();
    std::vector<Eigen::VectorXd> dirs;
    for (std::size_t i = 0; i < s; ++i) dirs.push_back(Eigen::VectorXd::Unit(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(i)));
    std::vector<Eigen::MatrixXd> ms, ss;
    std::vector<std::vector<std::pair<std::size_t, double>>> designs;
    double lower = 0, last_lower = 0;
    int stalled = 0;
    Eigen::MatrixXd best_g;
    Eigen::MatrixXd mix;
    std::vector<double> lambda;
    const Eigen::MatrixXd r2 = target_.scale.array().square().matrix().asDiagonal();
    for (int t = 0; t < 80; ++t) {
      // This A design: its certificate and its cut.
      rebuild();
      // W = R E R with tr E possibly not 1: g(E / tr E) = g(E) / tr E.
      double tr_e = 0;
      for (std::size_t i = 0; i < s; ++i) {
        const Eigen::Index ii = static_cast<Eigen::Index>(i);
        tr_e += (crit_.weight.size() > 0 ? crit_.weight(ii, ii) : target_.scale(ii) * target_.scale(ii)) /
                (target_.scale(ii) * target_.scale(ii));
      }
      const Eigen::MatrixXd g = tr_e * bound_at(crit_, m_);
      const double l = 1 / sensitivities(c_, g).maxCoeff();
      if (l > lower) lower = l, best_g = g;
      Eigen::MatrixXd v;
      interest_covariance(target_, m_, v);
      ms.push_back(m_);
      ss.push_back(target_.scale.asDiagonal() * v * target_.scale.asDiagonal());
      designs.emplace_back();
      for (std::size_t x : support_) designs.back().push_back({x, w_[x]});
      // The master problem over the directions: max_beta min_t sum_k beta_k e_k^T S_t e_k.
      Eigen::MatrixXd pay(static_cast<Eigen::Index>(ss.size()), static_cast<Eigen::Index>(dirs.size()));
      for (std::size_t i = 0; i < ss.size(); ++i)
        for (std::size_t k = 0; k < dirs.size(); ++k)
          pay(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = dirs[k].dot(ss[i] * dirs[k]);
      Eigen::VectorXd beta, lam;
      solve_game(pay, beta, lam);
      lambda.assign(lam.data(), lam.data() + lam.size());
      mix = Eigen::MatrixXd::Zero(r_, r_);
      for (std::size_t i = 0; i < ms.size(); ++i) mix += lambda[i] * ms[i];
      Eigen::VectorXd dir;
      const double upper = worst(mix, dir);
      if (lower / upper >= 1 - std::max(o_.tolerance, 1e-5)) break;
      if (target_.kind == CriterionKind::E) {
        double closest = 0;
        for (const auto& d : dirs) closest = std::max(closest, std::fabs(d.dot(dir)));
        if (closest < 1 - 1e-9) dirs.push_back(dir);
      }
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(s));
      for (std::size_t k = 0; k < dirs.size() && k < static_cast<std::size_t>(beta.size()); ++k)
        e += beta(static_cast<Eigen::Index>(k)) * dirs[k] * dirs[k].transpose();
      // A little of every direction keeps the A design nonsingular (the cut stays valid);
      // less as the gap closes, since it also limits the lower bound.
      Eigen::MatrixXd w = target_.scale.asDiagonal() * e * target_.scale.asDiagonal();
      const double floor = std::clamp((1 - lower / upper) / 4, 1e-6, 0.03);
      w = (1 - floor) * w / w.trace() + floor * r2 / r2.trace();
      if (lower > last_lower * (1 + 1e-7)) last_lower = lower, stalled = 0;
      if (++stalled > 8) break;
      crit_.weight = (w + w.transpose()) / 2;
      rounds(std::max(o_.tolerance, (1 - lower / upper) / 10), o_.max_rounds);
    }
    // The mixture is the design.
    std::fill(w_.begin(), w_.end(), 0.0);
    work_.clear();
    for (std::size_t i = 0; i < designs.size(); ++i)
      for (const auto& [x, wx] : designs[i]) {
        w_[x] += lambda[i] * wx;
        work_.push_back(x);
      }
    for (std::size_t x : work_)
      if (w_[x] < 1e-14) w_[x] = 0;
    rebuild();
    ApproximateDesign a;
    a.criterion = target_;
    a.support = support_;
    for (std::size_t x : support_) a.weights.push_back(w_[x]);
    a.information = plain();
    a.utility = utility(loose(target_), a.information);
    a.rounds = rounds_;
    a.exchanges = exchanges_;
    a.bound = best_g;
    const Eigen::VectorXd d = sensitivities(c_, best_g);
    Eigen::Index arg = 0;
    a.max_sensitivity = d.maxCoeff(&arg);
    a.argmax = static_cast<std::size_t>(arg);
    a.efficiency_bound_candidates = a.efficiency_bound = std::min(1.0, a.utility / a.max_sensitivity);
    return a;
  }

  ApproximateDesign finish() {
    rebuild();
    ApproximateDesign a;
    a.criterion = target_;
    a.support = support_;
    for (std::size_t x : support_) a.weights.push_back(w_[x]);
    a.information = plain();
    a.utility = utility(loose(target_), a.information);
    a.rounds = rounds_;
    a.exchanges = exchanges_;
    a.bound = bound_at(target_, m_);
    const Eigen::VectorXd d = sensitivities(c_, a.bound);
    Eigen::Index arg = 0;
    a.max_sensitivity = d.maxCoeff(&arg);
    a.argmax = static_cast<std::size_t>(arg);
    a.efficiency_bound_candidates = a.efficiency_bound = std::min(1.0, a.utility / a.max_sensitivity);
    return a;
  }
};

}  // namespace

ApproximateDesign approximate_design(const Candidates& c, const Criterion& crit,
                                     const ApproximateOptions& o) {
  return Solver(c, crit, o).run();
}

double exchange_step(const Criterion& crit, const Eigen::MatrixXd& m, const Eigen::MatrixXd& zk,
                     const Eigen::MatrixXd& zl, double lo, double hi) {
  if (crit.kind != CriterionKind::D && crit.kind != CriterionKind::Ds)
    throw std::invalid_argument("exchange_step: D or Ds only");
  const Eigen::Index r = m.rows(), ch = zk.rows();
  Eigen::MatrixXd u(r, 2 * ch);
  u.leftCols(ch) = zk.transpose();
  u.rightCols(ch) = zl.transpose();
  PencilWork work;
  Eigen::VectorXd mu, nu;
  pencil_tridiagonal(m.llt().solve(Eigen::MatrixXd::Identity(r, r)), u, ch, work, mu);
  const std::vector<Eigen::Index> nuisance =
      crit.kind == CriterionKind::Ds ? crit.nuisance() : std::vector<Eigen::Index>();
  if (!nuisance.empty()) {
    const Eigen::Index k = static_cast<Eigen::Index>(nuisance.size());
    const Eigen::MatrixXd mnn = m(nuisance, nuisance), un = u(nuisance, Eigen::all);
    pencil_tridiagonal(mnn.llt().solve(Eigen::MatrixXd::Identity(k, k)), un, ch, work, nu);
  }
  return maximize_pencil(mu, nu, lo, hi);
}

double efficiency_bound(const ApproximateDesign& a, const Eigen::MatrixXd& m) {
  // The bound u(N) <= tr(G N) holds for a singular N too (u(N) <= u(N + delta I) <=
  // tr(G N) + delta tr G for every delta > 0): a design that leaves nuisance parameters
  // undetermined is certified by its utility on the interest.
  const double bound = a.continuum.obtained ? a.continuum.max_sensitivity : a.max_sensitivity;
  return std::min(1.0, utility(loose(a.criterion), m) / bound);
}

double efficiency_bound_candidates(const ApproximateDesign& a, const Eigen::MatrixXd& m) {
  return std::min(1.0, utility(loose(a.criterion), m) / a.max_sensitivity);
}

}  // namespace harmonid::numeric
