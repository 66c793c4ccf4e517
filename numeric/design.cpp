// The exact designs (numeric/design.h): the exchange searches for free programs and for
// grids, efficient rounding of the approximate optimum, and the evaluation of a program.
#include "numeric/design.h"
#include "numeric/numbers.h"
#include "numeric/continuum.h"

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

// Starts of the free exchange drawn from the approximate optimum by its weights, besides the
// uniform random ones: each costs about a full exchange pass, and two found the best
// program where eight uniform ones had not (the seed's 6-position Ds program).
constexpr int kDrawnStarts = 2;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}


Criterion with_interest(const DesignSetup& s) {
  Criterion c = s.criterion;
  c.kind = CriterionKind::Ds;
  c.interest = s.interest_coordinates;

  return c;
}

// Variances of the interest coordinates; a coordinate that the design does not determine
// (a null direction of M touches it) has none.
std::vector<std::optional<double>> interest_std(const DesignSetup& s, const Eigen::MatrixXd& m) {
  std::vector<std::optional<double>> out(s.interest_coordinates.size());
  Eigen::MatrixXd v;
  if (interest_covariance(with_interest(s), m, v)) {
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = std::sqrt(std::max(0.0, v(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))));
    return out;
  }
  // Singular M: scale to unit diagonal, split off the null space, pseudo-inverse elsewhere.
  const Eigen::Index r = m.rows();
  Eigen::VectorXd d(r);
  for (Eigen::Index i = 0; i < r; ++i) d(i) = m(i, i) > 0 ? 1 / std::sqrt(m(i, i)) : 0.0;
  const Eigen::MatrixXd ms = d.asDiagonal() * m * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(ms);
  const Eigen::VectorXd ev = es.eigenvalues();
  const double tol = static_cast<double>(r) * 1e-10 * std::max(ev.maxCoeff(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Index q = s.interest_coordinates[i];
    if (d(q) == 0) continue;
    double null_part = 0, var = 0;
    for (Eigen::Index k = 0; k < r; ++k) {
      const double vk = es.eigenvectors()(q, k);
      if (ev(k) <= tol) null_part += vk * vk;
      else var += vk * vk / ev(k);
    }
    if (null_part < 1e-12) out[i] = std::sqrt(var) * d(q);
  }
  return out;
}

// Cholesky succeeds with pivots above the rounding of their diagonal (the rule of
// criteria.cpp).
bool positive_definite(const Eigen::MatrixXd& m) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) return false;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const double d = llt.matrixLLT()(i, i);
    if (!(d > 0) || d * d <= 1e-13 * m(i, i)) return false;
  }
  return true;
}

// Efficient rounding (Pukelsheim & Rieder 1992) of approximate weights to n measurements.
std::vector<std::size_t> efficient_rounding(std::vector<std::size_t> support, std::vector<double> w,
                                            std::size_t n) {
  if (support.size() > n) {
    std::vector<std::size_t> order(support.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] > w[b]; });
    order.resize(n);
    std::vector<std::size_t> s2;
    std::vector<double> w2;
    for (std::size_t i : order) s2.push_back(support[i]), w2.push_back(w[i]);
    support = s2, w = w2;
  }
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  for (double& x : w) x /= total;
  const std::size_t l = support.size();
  std::vector<long> count(l);
  long sum = 0;
  for (std::size_t i = 0; i < l; ++i) {
    count[i] = std::max(1L, static_cast<long>(std::ceil((static_cast<double>(n) - l / 2.0) * w[i])));
    sum += count[i];
  }
  while (sum < static_cast<long>(n)) {
    std::size_t j = 0;
    for (std::size_t i = 1; i < l; ++i)
      if (count[i] / w[i] < count[j] / w[j]) j = i;
    ++count[j], ++sum;
  }
  while (sum > static_cast<long>(n)) {
    std::size_t j = l;
    for (std::size_t i = 0; i < l; ++i)
      if (count[i] > 0 && (j == l || (count[i] - 1) / w[i] > (count[j] - 1) / w[j])) j = i;
    --count[j], --sum;
  }
  std::vector<std::size_t> pts;
  for (std::size_t i = 0; i < l; ++i)
    for (long k = 0; k < count[i]; ++k) pts.push_back(support[i]);
  return pts;
}

// Coordinate and point exchange for free programs. Works on M + eps I while the design is
// singular, so that a random start can leave its singularity.
class FreeSearch {
 public:
  FreeSearch(const DesignSetup& s, const ApproximateDesign& approx, Random& rng)
      : c_(s.candidates), crit_(s.criterion), rng_(rng), r_(c_.z.cols()) {
    fast_ = c_.channels == 1;
    // Several channels: D and Ds by the determinant lemma for the rank-2c exchange.
    block_ = c_.channels > 1 && (crit_.kind == CriterionKind::D || crit_.kind == CriterionKind::Ds);
    nuisance_ = crit_.nuisance();
    if (crit_.kind != CriterionKind::Ds) nuisance_.clear();
    if (!nuisance_.empty()) zn_ = c_.z(Eigen::all, nuisance_);
    const double tr = c_.z.squaredNorm() / static_cast<double>(c_.size());
    eps_unit_ = 1e-6 * tr / static_cast<double>(r_);
    ridge_unit_ = 1e-9 * tr / static_cast<double>(r_);
    const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
    zo_.resize(r_), po_.resize(r_), zi_.resize(r_), pi_.resize(r_);
    no_.resize(k), qo_.resize(k), ni_.resize(k), qi_.resize(k);
    ai_.resize(static_cast<Eigen::Index>(crit_.s())), ao_.resize(static_cast<Eigen::Index>(crit_.s()));
    // The pool of the point exchange: the approximate optimum's support and the candidates
    // of largest sensitivity under it.
    pool_ = approx.support;
    const Eigen::VectorXd d = sensitivities(c_, approx.bound);
    std::vector<std::size_t> order(c_.size());
    std::iota(order.begin(), order.end(), 0);
    const std::size_t lead = std::min<std::size_t>(order.size(), 200);
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(lead), order.end(),
                      [&](std::size_t a, std::size_t b) {
                        const double da = d(static_cast<Eigen::Index>(a)), db = d(static_cast<Eigen::Index>(b));
                        return da != db ? da > db : a < b;
                      });
    pool_.insert(pool_.end(), order.begin(), order.begin() + static_cast<std::ptrdiff_t>(lead));
    std::sort(pool_.begin(), pool_.end());
    pool_.erase(std::unique(pool_.begin(), pool_.end()), pool_.end());
  }

  // Runs the exchanges from `start`; returns the exact log utility of the result.
  double run(std::vector<std::size_t> start) {
    pts_ = std::move(start);
    m_ = information(c_, pts_, std::vector<double>(pts_.size(), 1.0));
    eps_ = log_utility(crit_, m_) > -kInf ? 0.0 : eps_unit_ * static_cast<double>(pts_.size());
    // E and minimax are not smooth where the worst variances tie, and single exchanges
    // stall there: the power sums (sum mu^q)^(1/q) lead the way, q = 8, 32, then exact.
    const bool smooth = fast_ && (crit_.kind == CriterionKind::E || crit_.kind == CriterionKind::Minimax);
    for (int q : smooth ? std::vector<int>{8, 32, 0} : std::vector<int>{0}) {
      q_ = q;
      refresh();
      for (int stage = 0; stage < 2; ++stage) {
        for (int pass = 0; pass < 100; ++pass) {
          const bool a = coordinate_pass();
          const bool b = point_pass();
          if (!a && !b) break;
        }
        if (eps_ == 0) break;
        // Leave the regularization once the design is nonsingular, then polish exactly.
        eps_ = 0;
        refresh();
        if (lu_ == -kInf) return -kInf;
      }
    }
    return log_utility(crit_, m_);
  }

  const std::vector<std::size_t>& points() const { return pts_; }

 private:
  const Candidates& c_;
  Criterion crit_;
  Random& rng_;
  Eigen::Index r_;
  bool fast_ = false;
  bool block_ = false;
  std::vector<Eigen::Index> nuisance_;
  Eigen::MatrixXd zn_;  // the nuisance columns of every candidate's rows (Ds)
  std::vector<std::size_t> pool_;
  std::vector<std::size_t> pts_;
  Eigen::MatrixXd m_, minv_, mnn_inv_;
  double eps_ = 0, eps_unit_ = 0, ridge_unit_ = 0, lu_ = -kInf, trw_ = 0;
  bool ridge_ = false;
  std::size_t out_ = 0;
  // The rank-two update of an exchange (matrix determinant lemma and Woodbury), for the
  // point o going out and the candidate i coming in, with z a noise-weighted regressor row:
  //   zo_, zi_  z_o, z_i;             po_, pi_  M^-1 z_o, M^-1 z_i;   do_  z_o^T M^-1 z_o
  //   no_, ni_  the nuisance entries of z_o, z_i;   qo_, qi_  M_nn^-1 times them;
  //   eo_       n_o^T M_nn^-1 n_o (Ds: the nuisance block's own determinant ratio)
  //   ao_, ai_  the interest entries of po_, pi_, scaled (A, E, minimax)
  //   rvr_      R V R, the scaled covariance of the interest; rvr_new_ after the trial
  //   etop_     the eigenvector of rvr_'s largest eigenvalue (E)
  // The determinant ratio of the exchange is (1 + z_i^T M^-1 z_i)(1 - do_) + (z_i^T M^-1 z_o)^2.
  Eigen::VectorXd zo_, po_, no_, qo_, zi_, pi_, ni_, qi_, ai_, ao_;
  Eigen::MatrixXd rvr_, rvr_new_;
  Eigen::VectorXd etop_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
  double worst_ = 0;
  int q_ = 0;
  Eigen::MatrixXd pw_[2];
  double do_ = 0, eo_ = 0;
  // Several channels (D, Ds): the exchange of o for i is the rank-2c update
  // M + Z_i^T Z_i - Z_o^T Z_o, whose determinant ratio (the lemma) is
  //     det [I + Y_i Y_i^T, Y_i Y_o^T; -Y_o Y_i^T, I - Y_o Y_o^T]
  //         = det A_i det(I - Y_o Y_o^T + (K_i Y_i Y_o^T)^T (K_i Y_i Y_o^T)),
  // Y_a = Z_a L^-T with M = L L^T (so that Y_a Y_b^T = Z_a M^-1 Z_b^T), A_i = I + Y_i Y_i^T
  // positive definite (Schur complement), A_i = L_i L_i^T, K_i = L_i^-1; the same on the
  // nuisance block (its columns of Z, M_nn = L_n L_n^T). Y_i, K_i and det A_i of candidate i
  // and M are computed when first needed (one triangular product, a c x c Cholesky) and
  // kept until M changes.
  //   blt_, blnt_  L^-T and L_n^-T (upper triangular);   byo_, byno_  Y_o and its twin;
  //   bdo_, bdno_  I - Y_o Y_o^T and its twin;   bw_  the work of a trial.
  struct BlockCache {
    std::vector<long> stamp;
    RowMatrix y;  // rows i*c .. i*c+c-1: Y_i
    RowMatrix k;  // rows i*c .. i*c+c-1: K_i (lower triangular)
    std::vector<double> det;
  };
  RowMatrix blt_, blnt_, byo_, byno_, bdo_, bdno_;
  // One channel, D and Ds: z_i^T M^-1 z_i and n_i^T M_nn^-1 n_i of candidate i depend on M
  // alone, not on the point going out, so they are computed when first needed and kept until M
  // changes (a pass tries the same candidates against every point of the design).
  struct QuadraticCache {
    std::vector<long> stamp;
    std::vector<double> di, ei;
  } qc_;
  bool bdo_symmetric_ = false, bdno_symmetric_ = false;  // exactly, as computed
  std::vector<double> bw_;
  BlockCache bc_, bcn_;
  long version_ = 0;

  auto rows(std::size_t x) const {
    return c_.z.middleRows(static_cast<Eigen::Index>(x * c_.channels), static_cast<Eigen::Index>(c_.channels));
  }
  auto nuisance_rows(std::size_t x) const {
    return zn_.middleRows(static_cast<Eigen::Index>(x * c_.channels), static_cast<Eigen::Index>(c_.channels));
  }

  // y = z lt for an upper triangular lt (r x r, row-major): row a of y accumulates
  // z(a, k) lt(k, k..r-1) (axpy steps, which the compiler vectorizes).
  template <class Z, class Y>
  static void times_upper(const Z& z, const RowMatrix& lt, Y& y) {
    const Eigen::Index ch = z.rows(), r = lt.cols();
    for (Eigen::Index a = 0; a < ch; ++a) {
      double* ya = &y(a, 0);
      for (Eigen::Index j = 0; j < r; ++j) ya[j] = 0;
      for (Eigen::Index k = 0; k < r; ++k) {
        const double zk = z(a, k);
        if (zk == 0) continue;
        const double* row = lt.data() + k * r;
        for (Eigen::Index j = k; j < r; ++j) ya[j] += zk * row[j];
      }
    }
  }

  // Y_i, K_i and det A_i of candidate i (z its rows) for the factor lt, from the cache;
  // false when A_i is not numerically positive definite (cannot happen for a positive
  // definite M).
  template <class Zi>
  bool cached(BlockCache& bc, const RowMatrix& lt, const Zi& zi, std::size_t i) {
    const Eigen::Index ch = zi.rows(), at = static_cast<Eigen::Index>(i) * ch, r = lt.cols();
    if (bc.stamp.empty()) {
      bc.stamp.assign(c_.size(), -1);
      bc.det.assign(c_.size(), 0);
      bc.y.resize(static_cast<Eigen::Index>(c_.size()) * ch, r);
      bc.k.resize(static_cast<Eigen::Index>(c_.size()) * ch, ch);
    }
    if (bc.stamp[i] == version_) return bc.det[i] > 0;
    auto y = bc.y.middleRows(at, ch);
    times_upper(zi, lt, y);
    // A_i = I + Y_i Y_i^T, its Cholesky factor (lower, in place) and K_i = L_i^-1.
    double stack[2 * 12 * 12];
    double* l = stack;
    if (ch > 12) {
      bw_.assign(static_cast<std::size_t>(2 * ch * ch), 0.0);
      l = bw_.data();
    } else {
      std::fill(stack, stack + 2 * ch * ch, 0.0);
    }
    double* kk = l + ch * ch;
    const double* yd = bc.y.data() + at * r;
    for (Eigen::Index a = 0; a < ch; ++a)
      for (Eigen::Index b = 0; b <= a; ++b) {
        using Row = Eigen::Map<const Eigen::VectorXd>;
        l[a * ch + b] = (a == b ? 1.0 : 0.0) + Row(yd + a * r, r).dot(Row(yd + b * r, r));
      }
    double det = 1;
    bc.stamp[i] = version_;
    bc.det[i] = 0;
    for (Eigen::Index j = 0; j < ch; ++j) {
      double d = l[j * ch + j];
      for (Eigen::Index q = 0; q < j; ++q) d -= l[j * ch + q] * l[j * ch + q];
      if (!(d > 0)) return false;
      const double ljj = std::sqrt(d);
      l[j * ch + j] = ljj;
      det *= d;
      for (Eigen::Index a = j + 1; a < ch; ++a) {
        double t = l[a * ch + j];
        for (Eigen::Index q = 0; q < j; ++q) t -= l[a * ch + q] * l[j * ch + q];
        l[a * ch + j] = t / ljj;
      }
    }
    // K = L^-1 by forward substitution, column by column.
    for (Eigen::Index col = 0; col < ch; ++col)
      for (Eigen::Index a = col; a < ch; ++a) {
        double t = a == col ? 1.0 : 0.0;
        for (Eigen::Index q = col; q < a; ++q) t -= l[a * ch + q] * kk[q * ch + col];
        kk[a * ch + col] = t / l[a * ch + a];
      }
    for (Eigen::Index a = 0; a < ch; ++a)
      for (Eigen::Index b = 0; b < ch; ++b) bc.k(at + a, b) = kk[a * ch + b];
    bc.det[i] = det;
    return true;
  }

  // The determinant of the n x n row-major a (overwritten), by Gaussian elimination with
  // partial pivoting.
  template <int N = 0>
  static double small_det(double* a, Eigen::Index n_given) {
    const Eigen::Index n = N > 0 ? N : n_given;
    double det = 1;
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::Index piv = k;
      for (Eigen::Index i = k + 1; i < n; ++i)
        if (std::fabs(a[i * n + k]) > std::fabs(a[piv * n + k])) piv = i;
      if (a[piv * n + k] == 0) return 0;
      if (piv != k) {
        for (Eigen::Index j = k; j < n; ++j) std::swap(a[k * n + j], a[piv * n + j]);
        det = -det;
      }
      const double d = a[k * n + k];
      det *= d;
      for (Eigen::Index i = k + 1; i < n; ++i) {
        const double f = a[i * n + k] / d;
        if (f == 0) continue;
        for (Eigen::Index j = k + 1; j < n; ++j) a[i * n + j] -= f * a[k * n + j];
      }
    }
    return det;
  }

  // The determinant ratio of exchanging the prepared point (yo = Y_o, dout = I - Y_o Y_o^T)
  // for candidate i: zi its rows.
  template <class Zi>
  double block_ratio(BlockCache& bc, const RowMatrix& lt, const Zi& zi, std::size_t i,
                     const RowMatrix& yo, const RowMatrix& dout) {
    if (!cached(bc, lt, zi, i)) return 0;
    const Eigen::Index ch = zi.rows(), r = lt.cols(), at = static_cast<Eigen::Index>(i) * ch;
    const double* yi = bc.y.data() + at * r;
    const double* ki = bc.k.data() + at * ch;
    const bool sym = &dout == &bdo_ ? bdo_symmetric_ : bdno_symmetric_;
    // The channel counts of the shipped models, with sizes known to the compiler (the same
    // arithmetic in the same order as the general loops).
    switch (ch) {
      case 2: return bc.det[i] * schur_det<2>(yi, ki, yo.data(), dout.data(), sym, r, nullptr);
      case 3: return bc.det[i] * schur_det<3>(yi, ki, yo.data(), dout.data(), sym, r, nullptr);
      case 4: return bc.det[i] * schur_det<4>(yi, ki, yo.data(), dout.data(), sym, r, nullptr);
      case 6: return bc.det[i] * schur_det<6>(yi, ki, yo.data(), dout.data(), sym, r, nullptr);
      case 9: return bc.det[i] * schur_det<9>(yi, ki, yo.data(), dout.data(), sym, r, nullptr);
      default:
        bw_.resize(static_cast<std::size_t>(3 * ch * ch));
        return bc.det[i] * schur_det<0>(yi, ki, yo.data(), dout.data(), sym, r, bw_.data(), ch);
    }
  }

  // det(D_o + (K_i Y_i Y_o^T)^T (K_i Y_i Y_o^T)) of block_ratio: yi = Y_i, yo = Y_o (ch x r,
  // row-major), ki = K_i and dout = D_o (ch x ch, row-major). C > 0: ch = C, on the stack;
  // C = 0: ch given, `work` holds 3 ch^2 numbers.
  template <int C>
  static double schur_det(const double* yi, const double* ki, const double* yo, const double* dout, bool symmetric,
                          Eigen::Index r, double* work, Eigen::Index ch_given = C) {
    const Eigen::Index ch = C > 0 ? C : ch_given;
    double local[C > 0 ? 3 * C * C : 1];
    double* g = C > 0 ? local : work;  // Y_i Y_o^T
    double* y = g + ch * ch;           // K_i Y_i Y_o^T
    double* sc = y + ch * ch;          // the Schur complement
    using Row = Eigen::Map<const Eigen::VectorXd>;
    for (Eigen::Index a = 0; a < ch; ++a)
      for (Eigen::Index b = 0; b < ch; ++b) g[a * ch + b] = Row(yi + a * r, r).dot(Row(yo + b * r, r));
    for (Eigen::Index a = 0; a < ch; ++a)
      for (Eigen::Index b = 0; b < ch; ++b) {
        double t = 0;
        for (Eigen::Index q = 0; q <= a; ++q) t += ki[a * ch + q] * g[q * ch + b];
        y[a * ch + b] = t;
      }
    // With D_o exactly symmetric, so is the Schur complement, entry by entry (the same
    // products in the same order): its upper triangle, mirrored.
    for (Eigen::Index a = 0; a < ch; ++a)
      for (Eigen::Index b = symmetric ? a : 0; b < ch; ++b) {
        double t = dout[a * ch + b];
        for (Eigen::Index q = 0; q < ch; ++q) t += y[q * ch + a] * y[q * ch + b];
        sc[a * ch + b] = t;
      }
    if (symmetric)
      for (Eigen::Index a = 1; a < ch; ++a)
        for (Eigen::Index b = 0; b < a; ++b) sc[a * ch + b] = sc[b * ch + a];
    return small_det<C>(sc, ch);
  }
  // The power sum (sum_k mu_k^q)^(1/q) of the eigenvalues of the scaled covariance a (E)
  // or of its diagonal (minimax), q a power of two, by repeated squaring; `unit` keeps the
  // powers near 1.
  double power_worst(const Eigen::MatrixXd& a, double unit) {
    if (crit_.kind == CriterionKind::Minimax) {
      double t = 0;
      for (Eigen::Index i = 0; i < a.rows(); ++i) t += std::pow(std::max(0.0, a(i, i)) / unit, q_);
      return unit * std::pow(t, 1.0 / q_);
    }
    pw_[0] = a / unit;
    int k = 1;
    for (; 2 * k < q_; k *= 2) pw_[1].noalias() = pw_[0] * pw_[0], std::swap(pw_[0], pw_[1]);
    // tr(A^q) = |A^(q/2)|_F^2 for symmetric A.
    return unit * std::pow(pw_[0].squaredNorm(), 1.0 / q_);
  }

  // M without rounding-level coordinates, plus eps I while a start leaves its singularity,
  // plus the nuisance ridge where the design determines the interest but not every
  // nuisance parameter (criteria other than D).
  Eigen::MatrixXd regularized() const {
    Eigen::MatrixXd m = without_rounding(crit_, m_);
    if (eps_ > 0) m.diagonal().array() += eps_;
    if (ridge_)
      for (Eigen::Index i : crit_.nuisance()) m(i, i) += ridge_unit_ * static_cast<double>(pts_.size());
    return m;
  }

  void refresh() {
    ridge_ = false;
    Eigen::MatrixXd mr = regularized();
    // The determinant lemma and Woodbury need M^-1: a design whose nuisance block is
    // singular (every stand-error regressor vanishing at its positions) is followed on
    // M + nu P_N, nu 1e-9 of a coordinate's information per measurement; its Ds
    // information M_II - M_IN (M_NN + nu)^-1 M_NI tends to the exact one, with a
    // generalized inverse, as nu -> 0 (the exact value is the one reported).
    if (crit_.kind != CriterionKind::D && !positive_definite(mr)) {
      ridge_ = true;
      mr = regularized();
    }
    lu_ = log_utility(crit_, mr);
    ++version_;  // M changed: the block cache is stale
    if (!(fast_ || block_) || lu_ == -kInf) return;
    if (block_) {
      // The factors L^-T of M and of M_nn (the trials' Y = Z L^-T).
      const Eigen::LLT<Eigen::MatrixXd> llt(mr);
      blt_ = llt.matrixU().solve(Eigen::MatrixXd::Identity(r_, r_));
      if (!nuisance_.empty()) {
        const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
        const Eigen::LLT<Eigen::MatrixXd> lltn(mr(nuisance_, nuisance_));
        blnt_ = lltn.matrixU().solve(Eigen::MatrixXd::Identity(k, k));
      }
      return;
    }
    minv_ = mr.llt().solve(Eigen::MatrixXd::Identity(r_, r_));
    if (!nuisance_.empty()) {
      const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
      const Eigen::MatrixXd mnn = mr(nuisance_, nuisance_);
      mnn_inv_ = mnn.llt().solve(Eigen::MatrixXd::Identity(k, k));
    }
    if (crit_.kind == CriterionKind::A) trw_ = std::exp(-lu_);
    // E and minimax: the scaled interest covariance R V R, and its worst value 1/u.
    if (crit_.kind == CriterionKind::E || crit_.kind == CriterionKind::Minimax) {
      const Eigen::Index ns = static_cast<Eigen::Index>(crit_.s());
      rvr_ = (crit_.scale * crit_.scale.transpose()).cwiseProduct(minv_(crit_.interest, crit_.interest));
      worst_ = q_ > 0 ? power_worst(rvr_, std::exp(-lu_)) : std::exp(-lu_);
      if (crit_.kind == CriterionKind::E) {
        eig_.compute(rvr_);
        etop_ = eig_.eigenvectors().col(ns - 1);
      }
    }
  }

  // The terms of the point `out` that every trial replacing it shares.
  void prepare(std::size_t out) {
    out_ = out;
    if (block_ && lu_ != -kInf) {
      const auto zo = rows(out);
      const Eigen::Index ch = zo.rows();
      byo_.resize(ch, r_);
      times_upper(zo, blt_, byo_);
      bdo_ = -(byo_ * byo_.transpose());
      bdo_.diagonal().array() += 1;
      bdo_symmetric_ = bdo_ == bdo_.transpose();
      if (!nuisance_.empty()) {
        const Eigen::Index k = static_cast<Eigen::Index>(nuisance_.size());
        byno_.resize(ch, k);
        times_upper(nuisance_rows(out), blnt_, byno_);
        bdno_ = -(byno_ * byno_.transpose());
        bdno_.diagonal().array() += 1;
        bdno_symmetric_ = bdno_ == bdno_.transpose();
      }
      return;
    }
    if (!fast_ || lu_ == -kInf) return;
    zo_ = c_.z.row(static_cast<Eigen::Index>(out)).transpose();
    po_.noalias() = minv_ * zo_;
    do_ = zo_.dot(po_);
    if (!nuisance_.empty()) {
      no_ = zn_.row(static_cast<Eigen::Index>(out)).transpose();
      qo_.noalias() = mnn_inv_ * no_;
      eo_ = no_.dot(qo_);
    }
  }

  // qc_'s entries of candidate `in` (its row in zi_) for the current M.
  void quadratic_forms(std::size_t in) {
    if (qc_.stamp.empty()) {
      qc_.stamp.assign(c_.size(), -1);
      qc_.di.assign(c_.size(), 0);
      qc_.ei.assign(nuisance_.empty() ? 0 : c_.size(), 0);
    }
    if (qc_.stamp[in] == version_) return;
    qc_.stamp[in] = version_;
    pi_.noalias() = minv_ * zi_;
    qc_.di[in] = zi_.dot(pi_);
    if (nuisance_.empty()) return;
    ni_ = zn_.row(static_cast<Eigen::Index>(in)).transpose();
    qi_.noalias() = mnn_inv_ * ni_;
    qc_.ei[in] = ni_.dot(qi_);
  }

  // A score of replacing the prepared point by the candidate `in`, increasing in the
  // utility after the exchange and 1 for no change (the determinant ratio for D).
  double trial(std::size_t in, double bar = 0) {
    if (block_ && lu_ != -kInf) {
      const auto zi = rows(in);
      const double ratio = block_ratio(bc_, blt_, zi, in, byo_, bdo_);
      if (!(ratio > 1e-12)) return 0;
      if (nuisance_.empty()) return ratio;
      const double rn = block_ratio(bcn_, blnt_, nuisance_rows(in), in, byno_, bdno_);
      return rn > 0 ? ratio / rn : 0.0;
    }
    if (!fast_ || lu_ == -kInf) {
      const Eigen::MatrixXd m = regularized() - c_.outer(out_) + c_.outer(in);
      const double lu = log_utility(crit_, m);
      return lu == -kInf ? 0.0 : lu_ == -kInf ? kInf : std::exp(lu - lu_);
    }
    zi_ = c_.z.row(static_cast<Eigen::Index>(in)).transpose();
    const bool determinant = crit_.kind == CriterionKind::D || crit_.kind == CriterionKind::Ds;
    if (determinant) quadratic_forms(in);
    else pi_.noalias() = minv_ * zi_;
    const double di = determinant ? qc_.di[in] : zi_.dot(pi_), dio = zi_.dot(po_);
    const double ratio = (1 + di) * (1 - do_) + dio * dio;
    if (!(ratio > 1e-12)) return 0;
    switch (crit_.kind) {
      case CriterionKind::D:
        return ratio;
      case CriterionKind::Ds: {
        if (nuisance_.empty()) return ratio;
        ni_ = zn_.row(static_cast<Eigen::Index>(in)).transpose();
        const double ei = qc_.ei[in], eio = ni_.dot(qo_);
        const double rn = (1 + ei) * (1 - eo_) + eio * eio;
        return rn > 0 ? ratio / rn : 0.0;
      }
      case CriterionKind::E:
      case CriterionKind::Minimax: {
        // Woodbury: V' = V - P_I (S + U^T M^-1 U)^-1 P_I^T, scaled by R on both sides.
        const double i00 = (do_ - 1) / -ratio, i01 = -dio / -ratio, i11 = (1 + di) / -ratio;
        const Eigen::Index ns = rvr_.rows();
        ai_ = crit_.scale.cwiseProduct(pi_(crit_.interest));
        ao_ = crit_.scale.cwiseProduct(po_(crit_.interest));
        double worst = 0;
        if (q_ > 0) {
          rvr_new_ = rvr_ - i00 * ai_ * ai_.transpose() - i01 * (ai_ * ao_.transpose() + ao_ * ai_.transpose()) -
                     i11 * ao_ * ao_.transpose();
          worst = power_worst(rvr_new_, worst_);
        } else if (crit_.kind == CriterionKind::Minimax) {
          for (Eigen::Index j = 0; j < ns; ++j)
            worst = std::max(worst, rvr_(j, j) - (i00 * ai_(j) * ai_(j) + 2 * i01 * ai_(j) * ao_(j) +
                                                  i11 * ao_(j) * ao_(j)));
        } else {
          // The current top eigenvector bounds the new largest eigenvalue from below, which
          // bounds the score from above: most candidates need no eigenvalues.
          const double a = etop_.dot(ai_), b = etop_.dot(ao_);
          const double lower = worst_ - (i00 * a * a + 2 * i01 * a * b + i11 * b * b);
          if (lower > 0 && worst_ / lower <= bar) return worst_ / lower;
          rvr_new_ = rvr_ - i00 * ai_ * ai_.transpose() - i01 * (ai_ * ao_.transpose() + ao_ * ai_.transpose()) -
                     i11 * ao_ * ao_.transpose();
          eig_.compute(rvr_new_, Eigen::EigenvaluesOnly);
          worst = eig_.eigenvalues()(ns - 1);
        }
        return worst > 0 ? worst_ / worst : 0.0;
      }
      default: {
        // Woodbury: tr(W M'^-1) = tr(W M^-1) - tr((S + U^T M^-1 U)^-1 P^T W P).
        double y00 = 0, y01 = 0, y11 = 0;
        for (std::size_t j = 0; j < crit_.s(); ++j) {
          const Eigen::Index q = crit_.interest[j];
          const double w = crit_.scale(static_cast<Eigen::Index>(j)) * crit_.scale(static_cast<Eigen::Index>(j));
          y00 += w * pi_(q) * pi_(q);
          y01 += w * pi_(q) * po_(q);
          y11 += w * po_(q) * po_(q);
        }
        const double t = ((do_ - 1) * y00 - 2 * dio * y01 + (1 + di) * y11) / -ratio;
        const double trw = trw_ - t;
        return trw > 0 ? trw_ / trw : 0.0;
      }
    }
  }

  void accept(std::size_t i, std::size_t in) {
    m_ += c_.outer(in) - c_.outer(pts_[i]);
    pts_[i] = in;
    refresh();
  }

  static bool better(double a, double b) { return a > b * (1 + 1e-12); }

  bool coordinate_pass() {
    bool improved = false;
    const std::size_t m = c_.values_deg.size();
    std::vector<std::pair<std::size_t, std::size_t>> order;
    for (std::size_t i = 0; i < pts_.size(); ++i)
      for (std::size_t j = 0; j < m; ++j) order.push_back({i, j});
    rng_.shuffle(order);
    for (const auto& [i, j] : order) {
      const std::size_t x = pts_[i], stride = c_.stride(j), nj = c_.values_deg[j].size();
      const std::size_t base = x - ((x / stride) % nj) * stride;
      double best = 1;
      std::size_t best_x = x;
      prepare(x);
      for (std::size_t b = 0; b < nj; ++b) {
        const std::size_t y = base + b * stride;
        if (y == x) continue;
        const double t = trial(y, best);
        if (better(t, best)) best = t, best_x = y;
      }
      if (best_x != x) {
        accept(i, best_x);
        improved = true;
      }
    }
    return improved;
  }

  bool point_pass() {
    bool improved = false;
    std::vector<std::size_t> order(pts_.size());
    std::iota(order.begin(), order.end(), 0);
    rng_.shuffle(order);
    for (std::size_t i : order) {
      const std::size_t x = pts_[i];
      double best = 1;
      std::size_t best_x = x;
      prepare(x);
      for (std::size_t y : pool_) {
        if (y == x) continue;
        const double t = trial(y, best);
        if (better(t, best)) best = t, best_x = y;
      }
      if (best_x != x) {
        accept(i, best_x);
        improved = true;
      }
    }
    return improved;
  }
};

// Exchange of one value of one angle of a grid at a time.
class GridSearch {
 public:
  GridSearch(const DesignSetup& s, const std::vector<std::size_t>& counts, Random& rng)
      : c_(s.candidates), crit_(s.criterion), rng_(rng), r_(c_.z.cols()) {
    const double tr = c_.z.squaredNorm() / static_cast<double>(c_.size());
    std::size_t n = 1;
    for (std::size_t k : counts) n *= k;
    eps_ = 1e-6 * tr / static_cast<double>(r_) * static_cast<double>(n);
  }

  double run(std::vector<std::vector<std::size_t>> sets) {
    sets_ = std::move(sets);
    m_ = total();
    const bool singular = log_utility(crit_, m_) == -kInf;
    for (int stage = singular ? 0 : 1; stage < 2; ++stage) {
      reg_ = stage == 0 ? eps_ : 0.0;
      for (int pass = 0; pass < 100; ++pass)
        if (!pass_once()) break;
      if (stage == 0 && log_utility(crit_, m_) == -kInf) return -kInf;
    }
    return log_utility(crit_, m_);
  }

  const std::vector<std::vector<std::size_t>>& sets() const { return sets_; }

 private:
  const Candidates& c_;
  Criterion crit_;
  Random& rng_;
  Eigen::Index r_;
  double eps_ = 0, reg_ = 0;
  std::vector<std::vector<std::size_t>> sets_;
  Eigen::MatrixXd m_;
  mutable Eigen::MatrixXd work_;

  // The candidate offsets of every combination of the other angles' values.
  std::vector<std::size_t> offsets(std::size_t j) const {
    std::vector<std::size_t> out = {0};
    for (std::size_t k = 0; k < sets_.size(); ++k) {
      if (k == j) continue;
      std::vector<std::size_t> next;
      for (std::size_t o : out)
        for (std::size_t v : sets_[k]) next.push_back(o + v * c_.stride(k));
      out = std::move(next);
    }
    return out;
  }

  Eigen::MatrixXd slice(std::size_t j, std::size_t v, const std::vector<std::size_t>& offs) const {
    const Eigen::Index ch = static_cast<Eigen::Index>(c_.channels);
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(offs.size()) * ch, r_);
    for (std::size_t i = 0; i < offs.size(); ++i)
      rows.middleRows(static_cast<Eigen::Index>(i) * ch, ch) =
          c_.z.middleRows(static_cast<Eigen::Index>((offs[i] + v * c_.stride(j)) * c_.channels), ch);
    return rows.transpose() * rows;
  }

  Eigen::MatrixXd total() const {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(r_, r_);
    const auto offs = offsets(0);
    for (std::size_t v : sets_[0]) m += slice(0, v, offs);
    return m;
  }

  double lu(const Eigen::MatrixXd& m) const {
    if (reg_ == 0) return log_utility(crit_, m);
    work_ = m;
    work_.diagonal().array() += reg_;
    return log_utility(crit_, work_);
  }

  // base + the slice, with the regularization, in work_ (no allocation per candidate).
  double lu(const Eigen::MatrixXd& base, const Eigen::MatrixXd& slice) const {
    work_ = base;
    work_ += slice;
    if (reg_ > 0) work_.diagonal().array() += reg_;
    return log_utility(crit_, work_);
  }

  bool pass_once() {
    bool improved = false;
    std::vector<std::pair<std::size_t, std::size_t>> slots;
    for (std::size_t j = 0; j < sets_.size(); ++j)
      for (std::size_t k = 0; k < sets_[j].size(); ++k) slots.push_back({j, k});
    rng_.shuffle(slots);
    std::size_t cached = sets_.size();
    std::vector<Eigen::MatrixXd> slices;
    for (const auto& [j, k] : slots) {
      const std::size_t nj = c_.values_deg[j].size();
      if (sets_[j].size() >= nj) continue;
      if (cached != j) {
        // The slices of angle j depend on the other angles only.
        const auto offs = offsets(j);
        slices.assign(nj, Eigen::MatrixXd());
        for (std::size_t b = 0; b < nj; ++b) slices[b] = slice(j, b, offs);
        cached = j;
      }
      const std::size_t v = sets_[j][k];
      const double current = lu(m_);
      double best = current;
      std::size_t best_b = v;
      const Eigen::MatrixXd base = m_ - slices[v];
      for (std::size_t b = 0; b < nj; ++b) {
        if (std::find(sets_[j].begin(), sets_[j].end(), b) != sets_[j].end()) continue;
        const double t = lu(base, slices[b]);
        if (t > best + 1e-12 * std::max(1.0, std::fabs(best))) best = t, best_b = b;
      }
      if (best_b != v) {
        m_ = base + slices[best_b];
        sets_[j][k] = best_b;
        improved = true;
        // Other angles' slices change with this value.
        cached = j;
      }
    }
    return improved;
  }
};


// Why n positions cannot make a design: each position measures every channel, so it
// gives as many rows as the model has channels; D needs every identifiable coordinate
// determined, the other criteria those of interest only.
std::string too_few(const DesignSetup& s, std::size_t n) {
  const std::size_t ch = s.model().channels_per_position();
  const bool d = s.criterion.kind == CriterionKind::D;
  const std::size_t need = d ? s.candidates.dimension() : s.interest_coordinates.size();
  const std::string what = d ? count_en(need, "identifiable coordinate", "identifiable coordinates")
                             : count_en(need, "identifiable coordinate of interest",
                                        "identifiable coordinates of interest");
  if (ch == 1) return fmt::format("{} cannot determine the {}", count_en(n, "position", "positions"), what);
  return fmt::format("{} of {} give {}, fewer than the {}", count_en(n, "position", "positions"),
                     count_en(ch, "channel", "channels"), count_en(n * ch, "measurement", "measurements"), what);
}

void check_counts(const DesignSetup& s, const std::vector<std::size_t>& counts) {
  const auto& c = s.candidates;
  if (counts.size() != c.values_deg.size())
    throw InputError(Place{"", "--grid", 0, 0}, "give a count for every program angle");
  std::size_t n = 1;
  for (std::size_t j = 0; j < counts.size(); ++j) {
    const Place at{"", fmt::format("--grid {}={}", c.angles[j], counts[j]), 0, 0};
    if (counts[j] == 0) throw InputError(at, "a count must be at least 1");
    if (counts[j] > c.values_deg[j].size() && s.model().angles[s.analysis->problem.program[j]].discrete())
      throw InputError(at, fmt::format("more values than the {} of {}",
                                       count_en(c.values_deg[j].size(), "value", "values"), c.angles[j]));
    if (counts[j] > c.values_deg[j].size())
      throw InputError(at, fmt::format("more values than the {} of {} on the {} deg step",
                                       count_en(c.values_deg[j].size(), "candidate value", "candidate values"),
                                       c.angles[j], s.step_deg));
    const auto& g = s.analysis->grid;
    // The proved minimum is that of every identifiable parameter: the D criterion's.
    if (s.criterion.kind == CriterionKind::D && s.analysis->options.grid && j < g.per_angle.size() &&
        static_cast<int>(counts[j]) < g.per_angle[j].lower_bound)
      throw InputError(at, fmt::format("a grid needs at least {} of {} to identify "
                                       "every identifiable parameter (proved by the analysis)",
                                       count_en(static_cast<unsigned>(g.per_angle[j].lower_bound),
                                                "distinct value", "distinct values"),
                                       c.angles[j]));
    n *= counts[j];
  }
  if (n < fewest_positions(s)) throw InputError(Place{"", "--grid", 0, 0}, too_few(s, n));
}

// The candidate at a position (degrees) on the candidate values.
std::size_t candidate_at(const Candidates& c, const std::vector<double>& pos) {
  std::vector<std::size_t> vi;
  for (std::size_t j = 0; j < c.values_deg.size(); ++j) {
    const auto& vals = c.values_deg[j];
    std::size_t best = 0;
    for (std::size_t v = 1; v < vals.size(); ++v)
      if (std::fabs(vals[v] - pos[j]) < std::fabs(vals[best] - pos[j])) best = v;
    if (std::fabs(vals[best] - pos[j]) > 1e-9) throw std::logic_error("candidate_at: not a candidate position");
    vi.push_back(best);
  }
  return c.index(vi);
}


}  // namespace

std::vector<std::vector<double>> grid_positions(const std::vector<std::vector<double>>& values) {
  std::vector<std::vector<double>> out = {{}};
  for (const auto& vals : values) {
    std::vector<std::vector<double>> next;
    for (const auto& p : out)
      for (double v : vals) {
        auto q = p;
        q.push_back(v);
        next.push_back(q);
      }
    out = std::move(next);
  }
  return out;
}

std::vector<std::vector<double>> close_values(const std::vector<double>& v, bool circle, double within) {
  std::vector<std::vector<double>> runs;
  if (v.size() < 2) return runs;
  const std::size_t n = v.size();
  auto near = [&](std::size_t a, std::size_t b) {  // b follows a
    const double d = b == 0 ? v[0] + 360 - v[n - 1] : v[b] - v[a];
    return d <= within + 1e-9;
  };
  // On a circle, start after a gap so that a run across 360 stays whole.
  std::size_t start = 0;
  if (circle) {
    while (start < n && near((start + n - 1) % n, start)) ++start;
    if (start == n) return {v};  // every value near the next: one run
  }
  std::vector<double> run = {v[start]};
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = (start + k) % n, prev = (start + k - 1) % n;
    if (!circle && i < prev) break;
    if (near(prev, i)) {
      run.push_back(v[i]);
    } else {
      if (run.size() >= 2) runs.push_back(run);
      run = {v[i]};
    }
  }
  if (run.size() >= 2) runs.push_back(run);
  return runs;
}

ApproximateDesign approximate_optimum(const DesignSetup& s, std::uint64_t seed, bool block_line_search,
                                      double tolerance) {
  ApproximateOptions o;
  o.seed = seed;
  o.block_line_search = block_line_search;
  const bool block = block_line_search && s.candidates.channels > 1 &&
                     (s.criterion.kind == CriterionKind::D || s.criterion.kind == CriterionKind::Ds);
  o.tolerance = tolerance > 0 ? tolerance : block ? kApproximateTolerancePerChannels : kApproximateTolerance;
  if (!s.special_values.empty()) o.nuisance_ridge = 1e-4;
  ApproximateDesign a = approximate_design(s.candidates, s.criterion, o);
  const auto t0 = std::chrono::steady_clock::now();
  a.continuum = continuum_max_sensitivity(s, a.bound);
  a.continuum.seconds = seconds_since(t0);
  if (a.continuum.obtained)
    a.efficiency_bound = std::min(1.0, a.utility / std::max(a.continuum.max_sensitivity, a.max_sensitivity));
  return a;
}

double approximate_value(const DesignSetup& s, const ApproximateDesign& a, std::size_t n) {
  return criterion_value(s.criterion, static_cast<double>(n) * a.information);
}

ExactDesign evaluate_design(const DesignSetup& s, const std::vector<std::vector<double>>& positions_deg,
                            const ApproximateDesign& approx) {
  ExactDesign e;
  e.positions_deg = positions_deg;
  const Eigen::MatrixXd z = s.rows(positions_deg);
  e.information = z.transpose() * z;
  e.information = (e.information + e.information.transpose()).eval() / 2;
  const Criterion& exact = s.criterion;
  const double n = static_cast<double>(positions_deg.size());
  e.utility = positions_deg.empty() ? 0.0 : utility(exact, e.information / n);
  e.estimable = e.utility > 0;
  e.value = e.estimable ? criterion_value(exact, e.information) : kNaN;
  e.efficiency_bound = e.estimable ? efficiency_bound(approx, e.information / n) : 0.0;
  e.efficiency_bound_candidates = e.estimable ? efficiency_bound_candidates(approx, e.information / n) : 0.0;
  e.std = interest_std(s, e.information);
  return e;
}

Program design_program(const DesignSetup& s, const ExactDesign& e) {
  Program p;
  p.angles = s.candidates.angles;
  for (const auto& [j, v] : s.analysis->problem.fixed) p.fixed_deg[s.model().angles[j].name] = v.degrees;
  std::map<std::vector<double>, int> count;
  for (const auto& pos : e.positions_deg) ++count[pos];
  for (const auto& [pos, k] : count) {
    ProgramRow row;
    row.angles_deg = pos;
    row.repeat = k;
    p.rows.push_back(row);
  }
  return p;
}

ExactDesign free_design(const DesignSetup& s, std::size_t n, const ApproximateDesign& approx,
                        const ExchangeOptions& o, const std::vector<std::vector<std::vector<double>>>& also_from) {
  const auto& c = s.candidates;
  if (n < fewest_positions(s)) throw InputError(Place{"", fmt::format("--positions {}", n), 0, 0}, too_few(s, n));
  Random rng(o.seed);
  FreeSearch search(s, approx, rng);
  double best = -kInf;
  std::vector<std::size_t> best_pts;
  const int random_starts = std::max(0, o.starts);
  const int given = static_cast<int>(also_from.size());
  // The starts drawn from the approximate optimum (as many as the random starts, at most
  // kDrawnStarts), where it has weight.
  double weight = 0;
  for (double w : approx.weights) weight += w;
  const int drawn = std::min(random_starts, kDrawnStarts);
  for (int k = 0; k < 1 + given + random_starts + drawn; ++k) {
    std::vector<std::size_t> start;
    if (k == 0) {
      start = efficient_rounding(approx.support, approx.weights, n);
    } else if (k <= given) {
      const auto& program = also_from[static_cast<std::size_t>(k - 1)];
      if (program.size() != n) throw std::logic_error("free_design: a start of another size");
      for (const auto& pos : program) start.push_back(candidate_at(c, pos));
    } else if (k <= given + random_starts || !(weight > 0)) {
      for (std::size_t i = 0; i < n; ++i) start.push_back(rng.below(c.size()));
    } else {
      // n positions drawn from the approximate optimum by its weights: near-optimal starts
      // with random multiplicities, which the rounding's one start does not vary (on the
      // seed's 6-position Ds program, the split of the positions between the two values
      // where the stand errors drop out).
      // Distinct points while the support has enough (a start with repeated positions may
      // leave M singular, from where the exchange climbs long).
      std::vector<double> weights = approx.weights;
      const bool distinct = approx.support.size() >= n;
      for (std::size_t i = 0; i < n; ++i) {
        double total = 0;
        for (double w : weights) total += w;
        if (!(total > 0)) weights = approx.weights, total = weight;
        double u = rng.uniform() * total;
        std::size_t at = 0;
        while (at + 1 < weights.size() && u >= weights[at]) u -= weights[at++];
        start.push_back(approx.support[at]);
        if (distinct) weights[at] = 0;
      }
    }
    const double lu = search.run(start);
    if (lu > best) best = lu, best_pts = search.points();
  }
  if (best == -kInf)
    throw InputError(Place{"", fmt::format("--positions {}", n), 0, 0},
                     "no program of this size was found that determines every identifiable coordinate");
  std::sort(best_pts.begin(), best_pts.end());
  std::vector<std::vector<double>> pos;
  for (std::size_t x : best_pts) pos.push_back(c.position_deg(x));
  return evaluate_design(s, pos, approx);
}

ExactDesign grid_design(const DesignSetup& s, const std::vector<std::size_t>& counts,
                        const ApproximateDesign& approx, const ExchangeOptions& o) {
  check_counts(s, counts);
  const auto& c = s.candidates;
  Random rng(o.seed);
  GridSearch search(s, counts, rng);
  double best = -kInf;
  std::vector<std::vector<std::size_t>> best_sets;
  // The special values (where every nuisance regressor vanishes) are a start of their own:
  // a grid needs all its values of an angle there before the nuisance leaves it, which
  // single exchanges do not find.
  std::vector<std::vector<std::size_t>> special(counts.size());
  for (const auto& [name, deg] : s.special_values)
    for (std::size_t j = 0; j < counts.size(); ++j)
      if (c.angles[j] == name)
        for (std::size_t v = 0; v < c.values_deg[j].size(); ++v)
          if (std::fabs(c.values_deg[j][v] - deg) < 1e-9) special[j].push_back(v);
  const bool any_special = std::any_of(special.begin(), special.end(), [](const auto& v) { return !v.empty(); });
  const int deterministic = any_special ? 2 : 1;
  const int starts = std::max(0, o.starts) + deterministic;
  for (int k = 0; k < starts; ++k) {
    std::vector<std::vector<std::size_t>> sets(counts.size());
    for (std::size_t j = 0; j < counts.size(); ++j) {
      const std::size_t nj = c.values_deg[j].size();
      if (k == 1 && any_special) {
        for (std::size_t v : special[j])
          if (sets[j].size() < counts[j]) sets[j].push_back(v);
        for (std::size_t i = 0; sets[j].size() < counts[j] && i < nj; ++i) {
          const std::size_t v = (i * nj / counts[j]) % nj;
          if (std::find(sets[j].begin(), sets[j].end(), v) == sets[j].end()) sets[j].push_back(v);
        }
        for (std::size_t v = 0; sets[j].size() < counts[j] && v < nj; ++v)
          if (std::find(sets[j].begin(), sets[j].end(), v) == sets[j].end()) sets[j].push_back(v);
      } else if (k == 0) {
        // Nearly equally spaced on the candidate values.
        for (std::size_t i = 0; i < counts[j]; ++i) sets[j].push_back(i * nj / counts[j]);
      } else {
        std::vector<std::size_t> all(nj);
        std::iota(all.begin(), all.end(), 0);
        for (std::size_t i = 0; i < counts[j]; ++i) std::swap(all[i], all[i + rng.below(nj - i)]);
        sets[j].assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(counts[j]));
      }
    }
    const double lu = search.run(sets);
    if (lu > best) best = lu, best_sets = search.sets();
  }
  if (best == -kInf)
    throw InputError(Place{"", "--grid", 0, 0},
                     "no grid with these counts was found that determines every identifiable "
                     "coordinate");
  std::vector<std::vector<double>> values(counts.size());
  for (std::size_t j = 0; j < counts.size(); ++j) {
    std::sort(best_sets[j].begin(), best_sets[j].end());
    for (std::size_t v : best_sets[j]) values[j].push_back(c.values_deg[j][v]);
  }
  ExactDesign e = evaluate_design(s, grid_positions(values), approx);
  e.grid_deg = values;
  return e;
}

ExactDesign equally_spaced_grid(const DesignSetup& s, const std::vector<std::size_t>& counts,
                                const ApproximateDesign& approx, bool half_step) {
  const auto& p = s.analysis->problem;
  std::vector<std::vector<double>> values;
  for (std::size_t j = 0; j < counts.size(); ++j)
    values.push_back(equally_spaced_values(s.model().angles[p.program[j]], counts[j], half_step));
  ExactDesign e = evaluate_design(s, grid_positions(values), approx);
  e.grid_deg = values;
  return e;
}

void check_starts(int starts, const std::string& where) {
  if (starts < 0 || starts > 100000) throw InputError(Place{"", where, 0, 0}, "expected 0 to 100000 random starts");
}

void check_resolution(double degrees, const std::string& where) {
  if (!std::isfinite(degrees) || degrees < 0 || degrees >= 360)
    throw InputError(Place{"", where, 0, 0}, "the resolution must be 0 (positions on the candidates) or a number "
                                             "of degrees above 0 and below 360");
}

DesignResult run_design(const DesignSetup& s, const DesignRequest& r) {
  DesignResult out;
  out.request = r;
  if (!r.grid.empty()) check_counts(s, r.grid);
  else if (r.positions < fewest_positions(s))
    throw InputError(Place{"", fmt::format("--positions {}", r.positions), 0, 0}, too_few(s, r.positions));
  auto t0 = std::chrono::steady_clock::now();
  out.approximate = approximate_optimum(s, r.exchange.seed);
  out.seconds_approximate = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  if (!r.grid.empty()) out.design = grid_design(s, r.grid, out.approximate, r.exchange);
  else out.design = free_design(s, r.positions, out.approximate, r.exchange);
  if (r.resolution_deg > 0) {
    ExactDesign refined = refine_design(s, out.design, out.approximate, r.resolution_deg, &out.refinement);
    if (out.refinement.refined) {
      out.candidate_design = std::move(out.design);
      out.design = std::move(refined);
    }
  }
  if (!r.grid.empty()) {
    out.equally_spaced = equally_spaced_grid(s, r.grid, out.approximate);
    if (out.equally_spaced->estimable)
      out.equally_spaced_vs_best = out.equally_spaced->utility / out.design.utility;
  }
  out.seconds_exact = seconds_since(t0);
  out.measurements = out.design.positions_deg.size();
  out.approximate_value = approximate_value(s, out.approximate, out.measurements);
  return out;
}


}  // namespace harmonid::numeric
