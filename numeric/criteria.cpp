#include "numeric/criteria.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "symbolic/errors.h"

namespace harmonid::numeric {

namespace {

// X = M^-1 K (r x s) and V = K^T X; false when M is not numerically positive definite.
bool solve_interest(const Criterion& c, const Eigen::MatrixXd& m, Eigen::MatrixXd& x,
                    Eigen::MatrixXd& v, double* log_det = nullptr) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd& l = llt.matrixLLT();
  double ld = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const double d = l(i, i);
    // A pivot at rounding level of the diagonal is a singular matrix, not a tiny variance.
    if (!(d > 0) || d * d <= 1e-13 * m(i, i)) return false;
    ld += 2 * std::log(d);
  }
  if (log_det) *log_det = ld;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(m.rows(), static_cast<Eigen::Index>(c.s()));
  for (std::size_t i = 0; i < c.s(); ++i) k(c.interest[i], static_cast<Eigen::Index>(i)) = 1;
  x = llt.solve(k);
  v = x(c.interest, Eigen::all);
  v = (v + v.transpose()).eval() / 2;
  return true;
}

// V = K^T M^- K for a singular M whose null space misses every coordinate of interest (the
// interest is estimable although some nuisance combination is not: Pukelsheim's
// estimability condition range K in range M). M is scaled to unit diagonal first; a
// coordinate with no information at all is a null direction by itself. False when an
// interest coordinate has a component in the null space.
bool general_interest(const Criterion& c, const Eigen::MatrixXd& m, Eigen::MatrixXd& v) {
  const Eigen::Index r = m.rows();
  if (r == 0 || c.s() == 0) return false;
  const double top = m.diagonal().maxCoeff();
  if (!(top > 0) || !std::isfinite(top)) return false;
  Eigen::VectorXd d(r);
  for (Eigen::Index i = 0; i < r; ++i) d(i) = m(i, i) > 1e-300 ? 1 / std::sqrt(m(i, i)) : 0.0;
  const Eigen::MatrixXd ms = d.asDiagonal() * m * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(ms);
  if (es.info() != Eigen::Success) return false;
  const Eigen::VectorXd& ev = es.eigenvalues();
  const Eigen::MatrixXd& q = es.eigenvectors();
  // The rank rule of the exact path (solve_interest): a pivot below 1e-13 of its diagonal.
  const double tol = 1e-13 * static_cast<double>(r) * std::max(ev.maxCoeff(), 0.0);
  const Eigen::Index s = static_cast<Eigen::Index>(c.s());
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(r, s);  // M^+ K in the scaled coordinates
  for (Eigen::Index i = 0; i < s; ++i) {
    const Eigen::Index k = c.interest[static_cast<std::size_t>(i)];
    if (d(k) == 0) return false;
    double null_part = 0;
    for (Eigen::Index j = 0; j < r; ++j) {
      if (ev(j) > tol) x.col(i) += q.col(j) * (q(k, j) / ev(j));
      else null_part += q(k, j) * q(k, j);
    }
    if (null_part > 1e-10) return false;
  }
  const Eigen::VectorXd di = d(c.interest);
  v = di.asDiagonal() * x(c.interest, Eigen::all) * di.asDiagonal();
  v = (v + v.transpose()).eval() / 2;
  Eigen::LLT<Eigen::MatrixXd> check(v);
  return check.info() == Eigen::Success;
}

// log det of m from Eigen's Cholesky factorization `llt` of it (llt.compute(m) inside): false
// when a pivot is not positive or, `checked`, not above 1e-13 of its diagonal entry.
bool llt_log_det(const Eigen::MatrixXd& m, Eigen::LLT<Eigen::MatrixXd>& llt, bool checked, double& ld) {
  ld = 0;
  if (m.rows() == 0) return true;
  llt.compute(m);
  if (llt.info() != Eigen::Success) return false;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const double d = llt.matrixLLT()(i, i);
    if (!(d > 0) || (checked && d * d <= 1e-13 * m(i, i))) return false;
    ld += 2 * std::log(d);
  }
  return true;
}

double log_det_spd(const Eigen::MatrixXd& m, bool& ok) {
  Eigen::LLT<Eigen::MatrixXd> llt;
  double ld = 0;
  ok = llt_log_det(m, llt, false, ld);
  return ld;
}

// The eigenvalues mu (increasing) and vectors of R V R.
void scaled_eigen(const Criterion& c, const Eigen::MatrixXd& v, Eigen::VectorXd& mu,
                  Eigen::MatrixXd& q) {
  const Eigen::MatrixXd rvr = c.scale.asDiagonal() * v * c.scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(rvr);
  mu = es.eigenvalues().cwiseMax(0.0);
  q = es.eigenvectors();
}

// The matrices of log_utility_of's D and Ds path, kept per thread: the exchange searches call
// it for every candidate of every pass, on matrices of the same size, and allocating them each
// time had cost as much as the factorizations.
struct UtilityWork {
  Eigen::MatrixXd m, mnn;
  std::vector<double> factor;
  std::vector<Eigen::Index> nuisance;
};

UtilityWork& utility_work() {
  thread_local UtilityWork w;
  return w;
}

// without_rounding(c, m) into out.
void without_rounding_into(const Criterion& c, const Eigen::MatrixXd& m, Eigen::MatrixXd& out) {
  out = m;
  const Eigen::Index r = m.rows();
  if (c.reference.size() != r) return;
  // The count-like scale of M: information per unit reference, at its largest.
  double scale = 0;
  for (Eigen::Index i = 0; i < r; ++i)
    if (c.reference(i) > 0) scale = std::max(scale, m(i, i) / (c.reference(i) * c.reference(i)));
  for (Eigen::Index i = 0; i < r; ++i)
    if (!(m(i, i) > 1e-24 * scale * c.reference(i) * c.reference(i))) {
      out.row(i).setZero();
      out.col(i).setZero();
    }
}

// log det of the symmetric m (its lower triangle) by a Cholesky factorization in w, false when
// a pivot is not positive or, `checked`, not above 1e-13 of its diagonal entry (the
// singularity test of solve_interest). The exchange searches call it for every trial; on
// matrices of up to 16 rows Eigen's general factorization spends most of its time on its
// block expressions, so these are factorized by plain loops here, the pivots' product kept as a
// mantissa and a power of two, so that one logarithm serves.
bool cholesky_log_det(const Eigen::MatrixXd& m, std::vector<double>& w, bool checked, double& ld) {
  const Eigen::Index n = m.rows();
  if (n > 16) {
    // Larger matrices: Eigen's vectorized inner products are faster (the strapdown block's
    // 27 coordinates: half the time of the loops below).
    thread_local Eigen::LLT<Eigen::MatrixXd> llt;
    return llt_log_det(m, llt, checked, ld);
  }
  w.resize(static_cast<std::size_t>(n * n));
  double* l = w.data();  // row-major, lower triangle
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) l[i * n + j] = m(i, j);
  double mantissa = 1;
  long exponent = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* lj = l + j * n;
    double d = lj[j];
    for (Eigen::Index q = 0; q < j; ++q) d -= lj[q] * lj[q];
    if (!(d > 0) || (checked && d <= 1e-13 * m(j, j))) return false;
    const double s = std::sqrt(d);
    l[j * n + j] = s;
    int e = 0;
    mantissa = std::frexp(mantissa * d, &e);
    exponent += e;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double* li = l + i * n;
      double t = li[j];
      for (Eigen::Index q = 0; q < j; ++q) t -= li[q] * lj[q];
      li[j] = t / s;
    }
  }
  ld = std::log(mantissa) + static_cast<double>(exponent) * 0.69314718055994530942;
  return std::isfinite(ld);
}

// log det of M with the singularity test of solve_interest, without the solves.
bool log_det_checked(const Eigen::MatrixXd& m, double& ld) {
  return cholesky_log_det(m, utility_work().factor, true, ld);
}

bool log_utility_of(const Criterion& c, const Eigen::MatrixXd& m_given, double& lu) {
  UtilityWork& w = utility_work();
  without_rounding_into(c, m_given, w.m);
  const Eigen::MatrixXd& m = w.m;
  Eigen::MatrixXd x, v;
  double ld = 0;
  // D and Ds need determinants only: the fast path of the exchange algorithms.
  if (c.kind == CriterionKind::D || c.kind == CriterionKind::Ds) {
    if (!log_det_checked(m, ld)) {
      // A singular M whose interest is estimable: Ds is -log det V / s.
      if (c.kind == CriterionKind::D || c.strict || !general_interest(c, m, v)) return false;
      bool ok = false;
      lu = -log_det_spd(v, ok) / static_cast<double>(c.s());
      return ok && std::isfinite(lu);
    }
  } else if (!solve_interest(c, m, x, v, &ld)) {
    // A, E and minimax need V only: a singular M whose interest is estimable has one.
    if (c.strict || !general_interest(c, m, v)) return false;
  }
  switch (c.kind) {
    case CriterionKind::D:
      lu = ld / static_cast<double>(c.dimension);
      return true;
    case CriterionKind::Ds: {
      c.nuisance_into(w.nuisance);
      const Eigen::Index k = static_cast<Eigen::Index>(w.nuisance.size());
      w.mnn.resize(k, k);
      for (Eigen::Index j = 0; j < k; ++j)
        for (Eigen::Index i = 0; i < k; ++i) w.mnn(i, j) = m(w.nuisance[i], w.nuisance[j]);
      double ldn = 0;
      if (k > 0 && !cholesky_log_det(w.mnn, w.factor, false, ldn)) return false;
      lu = (ld - ldn) / static_cast<double>(c.s());
      return true;
    }
    case CriterionKind::A: {
      double t = 0;
      if (c.weight.size() > 0) t = (c.weight * v).trace();
      else
        for (Eigen::Index i = 0; i < v.rows(); ++i) t += c.scale(i) * c.scale(i) * v(i, i);
      if (!(t > 0)) return false;
      lu = -std::log(t);
      return true;
    }
    case CriterionKind::E: {
      Eigen::VectorXd mu;
      Eigen::MatrixXd q;
      scaled_eigen(c, v, mu, q);
      const double pm = mu.maxCoeff();
      if (!(pm > 0)) return false;
      lu = -std::log(pm);
      return true;
    }
    case CriterionKind::Minimax: {
      Eigen::VectorXd var(v.rows());
      for (Eigen::Index i = 0; i < v.rows(); ++i) var(i) = c.scale(i) * c.scale(i) * v(i, i);
      const double pm = var.maxCoeff();
      if (!(pm > 0)) return false;
      lu = -std::log(pm);
      return true;
    }
  }
  return false;
}

}  // namespace

std::string criterion_name(CriterionKind k) {
  switch (k) {
    case CriterionKind::D: return "D";
    case CriterionKind::Ds: return "Ds";
    case CriterionKind::A: return "A";
    case CriterionKind::E: return "E";
    case CriterionKind::Minimax: return "minimax";
  }
  return "?";
}

CriterionKind parse_criterion(const std::string& text) {
  std::string t;
  for (char ch : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (t == "d") return CriterionKind::D;
  if (t == "ds") return CriterionKind::Ds;
  if (t == "a") return CriterionKind::A;
  if (t == "e") return CriterionKind::E;
  if (t == "minimax") return CriterionKind::Minimax;
  throw InputError(Place{"", "--criterion " + text, 0, 0},
                   "unknown criterion (expected D, Ds, A, E or minimax)");
}

bool maximized(CriterionKind k) {
  return k == CriterionKind::D || k == CriterionKind::Ds || k == CriterionKind::E;
}

std::vector<Eigen::Index> Criterion::nuisance() const {
  std::vector<Eigen::Index> out;
  nuisance_into(out);
  return out;
}

void Criterion::nuisance_into(std::vector<Eigen::Index>& out) const {
  out.clear();
  std::size_t j = 0;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(dimension); ++i) {
    if (j < interest.size() && interest[j] == i) {
      ++j;
      continue;
    }
    out.push_back(i);
  }
}

Eigen::MatrixXd without_rounding(const Criterion& c, const Eigen::MatrixXd& m) {
  Eigen::MatrixXd out;
  without_rounding_into(c, m, out);
  return out;
}

bool interest_covariance(const Criterion& c, const Eigen::MatrixXd& m_given, Eigen::MatrixXd& v) {
  const Eigen::MatrixXd m = without_rounding(c, m_given);
  Eigen::MatrixXd x;
  return solve_interest(c, m, x, v) || (!c.strict && general_interest(c, m, v));
}

double utility(const Criterion& c, const Eigen::MatrixXd& m) {
  double lu = 0;
  return log_utility_of(c, m, lu) ? std::exp(lu) : 0.0;
}

double log_utility(const Criterion& c, const Eigen::MatrixXd& m) {
  double lu = 0;
  return log_utility_of(c, m, lu) ? lu : -std::numeric_limits<double>::infinity();
}

double criterion_value(const Criterion& c, const Eigen::MatrixXd& m) {
  double lu = 0;
  if (!log_utility_of(c, m, lu)) return std::numeric_limits<double>::quiet_NaN();
  switch (c.kind) {
    case CriterionKind::D: return lu * static_cast<double>(c.dimension);
    case CriterionKind::Ds: return lu * static_cast<double>(c.s());
    case CriterionKind::A: return std::exp(-lu);
    case CriterionKind::E: return std::exp(lu);
    case CriterionKind::Minimax: return std::exp(-lu / 2);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double value_from_utility(const Criterion& c, double u) {
  switch (c.kind) {
    case CriterionKind::D: return std::log(u) * static_cast<double>(c.dimension);
    case CriterionKind::Ds: return std::log(u) * static_cast<double>(c.s());
    case CriterionKind::A: return 1 / u;
    case CriterionKind::E: return u;
    case CriterionKind::Minimax: return 1 / std::sqrt(u);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Eigen::MatrixXd bound_matrix(const Criterion& c, const Eigen::MatrixXd& m) {
  Eigen::MatrixXd x, v;
  if (!solve_interest(c, m, x, v)) throw std::invalid_argument("bound_matrix: M is singular");
  const double s = static_cast<double>(c.s());
  switch (c.kind) {
    case CriterionKind::D: {
      const double u = utility(c, m);
      return u / static_cast<double>(c.dimension) *
             m.llt().solve(Eigen::MatrixXd::Identity(m.rows(), m.cols()));
    }
    case CriterionKind::Ds: {
      const double u = utility(c, m);
      return u / s * x * v.ldlt().solve(x.transpose());
    }
    case CriterionKind::A: {
      const double u = utility(c, m);
      if (c.weight.size() > 0) return u * u * x * c.weight * x.transpose();
      const Eigen::MatrixXd xr = x * c.scale.asDiagonal();
      return u * u * xr * xr.transpose();
    }
    case CriterionKind::E: {
      // l = M^-1 K V^-1 R^-1 e = lambda X R e for the eigenvector e of the largest mu of
      // R V R (lambda = 1 / mu), so l l^T = X R e e^T R X^T / mu^2.
      Eigen::VectorXd mu;
      Eigen::MatrixXd q;
      scaled_eigen(c, v, mu, q);
      const Eigen::Index k = mu.size() - 1;
      const Eigen::VectorXd y = x * c.scale.asDiagonal() * q.col(k);
      return y * y.transpose() / (mu(k) * mu(k));
    }
    case CriterionKind::Minimax: {
      Eigen::VectorXd var(v.rows());
      for (Eigen::Index i = 0; i < v.rows(); ++i) var(i) = c.scale(i) * c.scale(i) * v(i, i);
      Eigen::Index imax = 0;
      const double t = var.maxCoeff(&imax);
      const Eigen::VectorXd y = x.col(imax) * c.scale(imax);
      return y * y.transpose() / (t * t);
    }
  }
  return Eigen::MatrixXd();
}

}  // namespace harmonid::numeric
