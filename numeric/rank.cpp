#include "numeric/rank.h"
#include "numeric/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

// The one instantiation that rank.h declares extern.
template class Eigen::BDCSVD<Eigen::MatrixXd>;

namespace harmonid::numeric {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {


// Union-find over the columns, with path halving.
Index root(std::vector<Index>& parent, Index j) {
  while (parent[static_cast<std::size_t>(j)] != j) {
    auto& pj = parent[static_cast<std::size_t>(j)];
    pj = parent[static_cast<std::size_t>(pj)];
    j = pj;
  }
  return j;
}

}  // namespace

double RankResult::std_of(Index p) const {
  double var = 0;
  for (Index k = 0; k < kept.size(); ++k) {
    const double t = row_basis(p, k) / kept(k);
    var += t * t;
  }
  return scale(p) * std::sqrt(var);
}

RankResult numeric_rank(const MatrixXd& m, const MatrixXd& bound, bool left) {
  const Index rows = m.rows(), cols = m.cols();
  if (bound.size() && (bound.rows() != rows || bound.cols() != cols))
    throw std::invalid_argument("numeric_rank: the bound has another shape than the matrix");
  RankResult r;
  // Entries within their rounding bound are zero; a column of such, or one that is not
  // finite, is a zero column.
  MatrixXd a = m;
  MatrixXd b = bound.size() ? bound.cwiseAbs() : MatrixXd(kEps * m.cwiseAbs());
  r.zero_column.assign(static_cast<std::size_t>(cols), false);
  r.scale = VectorXd::Ones(cols);
  VectorXd beta = VectorXd::Zero(cols);  // |b_p| / |m_p|: the column's relative bound
  std::size_t residue_columns = 0;
  for (Index j = 0; j < cols; ++j) {
    for (Index i = 0; i < rows; ++i)
      if (std::fabs(a(i, j)) <= b(i, j)) a(i, j) = 0;
    const double n = a.col(j).norm();
    if (n == 0 || !std::isfinite(n)) {
      // A column of non-zero residues may still be a regressor whose rounding hides it: it
      // leaves one more rank possible.
      if (n == 0 && m.col(j).allFinite() && (m.col(j).cwiseAbs().maxCoeff() > 0 || b.col(j).maxCoeff() > 0))
        ++residue_columns;
      r.zero_column[static_cast<std::size_t>(j)] = true;
      a.col(j).setZero();
      continue;
    }
    // A column within its own rounding as a whole (|b_p| >= |m_p|: a sum of large terms that
    // cancel, sin(t)^300 through its harmonics) cannot be told from zero either.
    if (b.col(j).norm() >= n) {
      ++residue_columns;
      r.zero_column[static_cast<std::size_t>(j)] = true;
      a.col(j).setZero();
      continue;
    }
    r.scale(j) = 1 / n;
    a.col(j) /= n;
    beta(j) = b.col(j).norm() / n;
  }

  // The independent blocks: columns linked through the rows in which both are non-zero.
  std::vector<Index> parent(static_cast<std::size_t>(cols));
  std::iota(parent.begin(), parent.end(), Index{0});
  std::vector<Index> row_first(static_cast<std::size_t>(rows), -1);
  for (Index i = 0; i < rows; ++i)
    for (Index j = 0; j < cols; ++j) {
      if (a(i, j) == 0) continue;
      auto& f = row_first[static_cast<std::size_t>(i)];
      if (f < 0) {
        f = j;
      } else {
        const Index x = root(parent, f), y = root(parent, j);
        if (x != y) parent[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
      }
    }
  std::vector<Index> block_of(static_cast<std::size_t>(cols), -1);
  std::vector<std::vector<Index>> block_cols, block_rows;
  for (Index j = 0; j < cols; ++j) {
    if (r.zero_column[static_cast<std::size_t>(j)]) continue;
    const Index x = root(parent, j);
    auto& bx = block_of[static_cast<std::size_t>(x)];
    if (bx < 0) {
      bx = static_cast<Index>(block_cols.size());
      block_cols.emplace_back();
      block_rows.emplace_back();
    }
    block_of[static_cast<std::size_t>(j)] = bx;
    block_cols[static_cast<std::size_t>(bx)].push_back(j);
  }
  for (Index i = 0; i < rows; ++i) {
    const Index f = row_first[static_cast<std::size_t>(i)];
    if (f >= 0) block_rows[static_cast<std::size_t>(block_of[static_cast<std::size_t>(f)])].push_back(i);
  }
  r.blocks = block_cols.size();

  // Each block's SVD; the kept triplets (sigma, u, v) and the null directions, embedded.
  std::vector<std::tuple<double, VectorXd, VectorXd>> kept;  // sigma, v (cols), u (rows)
  std::vector<double> all_sigma;
  std::vector<VectorXd> null_dirs;
  for (std::size_t k = 0; k < block_cols.size(); ++k) {
    const auto& bc = block_cols[k];
    const auto& br = block_rows[k];
    const Index rk = static_cast<Index>(br.size()), ck = static_cast<Index>(bc.size());
    const MatrixXd sub = a(br, bc);
    double rounding2 = 0;
    for (const Index jb : bc) rounding2 += beta(jb) * beta(jb);
    const unsigned opts = Eigen::ComputeFullV | (left ? Eigen::ComputeThinU : 0);
    Eigen::BDCSVD<MatrixXd> svd(sub, opts);
    const VectorXd& s = svd.singularValues();
    const double smax = s.size() ? s(0) : 0.0;
    const double rounding = std::sqrt(rounding2);
    const double tol = std::max(static_cast<double>(std::max(rk, ck)) * kEps * smax, rounding);
    r.tolerance = std::max(r.tolerance, tol);
    r.rounding = std::max(r.rounding, rounding);
    Index rank = 0;
    for (Index i = 0; i < s.size(); ++i) {
      all_sigma.push_back(s(i));
      if (s(i) > tol) ++rank;
      if (s(i) > kRankGap * tol) ++r.rank_min;
      if (s(i) > tol / kRankGap) ++r.rank_max;
    }
    const MatrixXd& v = svd.matrixV();
    for (Index i = 0; i < ck; ++i) {
      VectorXd full = VectorXd::Zero(cols);
      for (Index jj = 0; jj < ck; ++jj) full(bc[static_cast<std::size_t>(jj)]) = v(jj, i);
      if (i < rank) {
        VectorXd u;
        if (left) {
          u = VectorXd::Zero(rows);
          for (Index ii = 0; ii < rk; ++ii) u(br[static_cast<std::size_t>(ii)]) = svd.matrixU()(ii, i);
        }
        kept.emplace_back(s(i), std::move(full), std::move(u));
      } else {
        null_dirs.push_back(std::move(full));
      }
    }
  }
  for (Index j = 0; j < cols; ++j)
    if (r.zero_column[static_cast<std::size_t>(j)]) null_dirs.push_back(VectorXd::Unit(cols, j));

  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  all_sigma.resize(static_cast<std::size_t>(std::min(rows, cols)), 0.0);
  std::sort(all_sigma.begin(), all_sigma.end(), std::greater<double>());
  r.singular_values = Eigen::Map<const VectorXd>(all_sigma.data(), static_cast<Index>(all_sigma.size()));
  r.rank = kept.size();
  // Columns of residues, and columns whose rounding is within kRankGap of their norm, may
  // each be independent of the others below the rounding: the rank may be that much higher.
  std::size_t uncertain = residue_columns;
  for (Index j = 0; j < cols; ++j)
    if (!r.zero_column[static_cast<std::size_t>(j)] && beta(j) * kRankGap > 1) ++uncertain;
  if (uncertain)
    r.rank_max = std::max(r.rank_max, std::min(r.rank + uncertain, static_cast<std::size_t>(std::min(rows, cols))));
  const Index rank = static_cast<Index>(r.rank);
  r.kept.resize(rank);
  r.row_basis.resize(cols, rank);
  if (left) r.left_basis.resize(rows, rank);
  for (Index k = 0; k < rank; ++k) {
    r.kept(k) = std::get<0>(kept[static_cast<std::size_t>(k)]);
    r.row_basis.col(k) = std::get<1>(kept[static_cast<std::size_t>(k)]);
    if (left) r.left_basis.col(k) = std::get<2>(kept[static_cast<std::size_t>(k)]);
  }
  r.null_space.resize(cols, static_cast<Index>(null_dirs.size()));
  for (std::size_t k = 0; k < null_dirs.size(); ++k) r.null_space.col(static_cast<Index>(k)) = null_dirs[k];

  const double smax = r.singular_values.size() ? r.singular_values(0) : 0.0;
  r.condition_number = rank ? smax / r.kept(rank - 1) : std::numeric_limits<double>::infinity();
  r.near_singular = rank > 0 && r.kept(rank - 1) < kNearSingularSigma * smax;
  r.identifiable.assign(static_cast<std::size_t>(cols), true);
  r.near_singular_column.assign(static_cast<std::size_t>(cols), false);
  r.rounding_ratio = VectorXd::Zero(cols);
  for (Index j = 0; j < cols; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    if (r.zero_column[jj]) {
      r.identifiable[jj] = false;
      continue;
    }
    for (Index k = 0; k < r.null_space.cols(); ++k)
      if (std::fabs(r.null_space(j, k)) > 1e-6) r.identifiable[jj] = false;
    if (!r.identifiable[jj]) continue;
    // rho_p = |b_p| std_p = beta_p |S_r^-1 V_r^T e_p| (both in the scaled coordinates).
    r.rounding_ratio(j) = beta(j) * r.std_of(j) / r.scale(j);
    bool near = r.rounding_ratio(j) > kNearSingularRounding;
    for (Index k = 0; k < rank && !near; ++k)
      near = r.kept(k) < kNearSingularSigma * smax && std::fabs(r.row_basis(j, k)) > 1e-6;
    if (near) {
      r.near_singular_column[jj] = true;
      r.near_singular = true;
    }
  }
  return r;
}

MatrixXd null_basis(const MatrixXd& a, const MatrixXd& bound) {
  const Index n = a.cols();
  if (a.rows() == 0 || n == 0) return MatrixXd::Identity(n, n);
  const RankResult r = numeric_rank(a, bound);
  if (r.null_space.cols() == 0) return MatrixXd(n, 0);
  // x = D z: the scaled null space back in a's coordinates, orthonormalized.
  const MatrixXd x = r.scale.asDiagonal() * r.null_space;
  Eigen::HouseholderQR<MatrixXd> qr(x);
  return qr.householderQ() * MatrixXd::Identity(n, x.cols());
}

MatrixXd column_basis(const MatrixXd& a, const MatrixXd& bound) {
  if (a.cols() == 0 || a.rows() == 0) return MatrixXd(a.rows(), 0);
  return numeric_rank(a, bound, true).left_basis;
}

}  // namespace harmonid::numeric
