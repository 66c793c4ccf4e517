// Numeric rank of a regressor matrix M (rows: measurements, columns: parameters),
// invariant to the units of the parameters, decided against the rounding of its entries.
// Every rank, null space and column scaling of the numeric layer follows this one rule.
//
// Each entry comes with a bound b_ij on its absolute rounding error (the evaluator's:
// numeric/evaluator.h; eps |m_ij| when none is given).
//
//  1. An entry with |m_ij| <= b_ij is zero. A column whose entries all are, or whose bounds
//     together reach its norm (|b_p| >= |m_p|), is zero: a hidden parameter, never rescaled
//     (scaling a column of rounding residues to unit norm would make noise read as a
//     well-determined regressor). Such a column of non-zero residues, and a column whose
//     bounds are within kRankGap of its norm, leaves one more rank possible (rank_max).
//  2. The other columns are scaled to unit Euclidean norm (M D, D = diag(1/|m_p|)), so that a
//     parameter measured in rad/s and one in deg/h weigh alike.
//  3. M D splits exactly into independent blocks: the connected components of its non-zero
//     pattern (columns linked by a row in which both are non-zero; in a model of many
//     channels with their own parameters, one block per channel group). The singular values
//     of M D are those of its blocks, each block's SVD is small, and each is accurate to its
//     own size. A block B_k (r_k x c_k) counts the singular values above
//         tol_k = max(max(r_k, c_k) eps sigma_max(B_k),  |E_k D|_F),
//     the LAPACK / MATLAB rule and the rounding bound: |E_k D|_F >= |E_k D|_2 bounds how far
//     the rounding errors E_k (|e_ij| <= b_ij) of its columns can move a singular value
//     (Weyl), so a singular value below it cannot be told from zero.
//  4. A column p in the row space is near-singular, identifiable in the arithmetic of the
//     evaluated numbers but not usefully, and must not read as plainly identifiable, when
//      - its rounding ratio
//            rho_p = |b_p| std_p = |b_p| / dist(m_p, span of the other columns)
//        (std_p = sqrt((M^T M)^+_pp); unit-free) exceeds 1e-6: fewer than six digits of
//        what identifies it (its distance from the others) lie above the rounding of its
//        entries: a residue of a regressor that vanishes exactly, or a column within
//        rounding of the span of the others; or
//      - a right singular vector with sigma_k < 1e-8 sigma_max touches it (|v_pk| > 1e-6,
//        the test of identifiability): its std is absurd against a column measured alone.
//
// The matrix as a whole is near-singular when its smallest kept singular value is below
// 1e-8 sigma_max or a column is near-singular.
#pragma once

#include <Eigen/Dense>

#include <vector>

// Eigen's divide-and-conquer SVD of dynamic double matrices is compiled once, in rank.cpp:
// every file that includes this header links to that copy instead of instantiating its own
// (a sixth of the build's time was three copies of it).
extern template class Eigen::BDCSVD<Eigen::MatrixXd>;

namespace harmonid::numeric {

/// rho_p above which a column is near-singular.
inline constexpr double kNearSingularRounding = 1e-6;
/// sigma_k / sigma_max below which a direction is near-singular.
inline constexpr double kNearSingularSigma = 1e-8;

/// A singular value within this factor of its block's tolerance (above or below) leaves the
/// rank open: the rounding bounds are bounds, not the errors themselves.
inline constexpr double kRankGap = 1e3;

struct RankResult {
  std::size_t rank = 0;
  /// The ranks the singular values leave possible: counted above kRankGap tol_k, and above
  /// tol_k / kRankGap. A rank outside [rank_min, rank_max] contradicts the matrix; one inside
  /// and not equal to `rank` is undecided by it. A zero column of non-zero residues counts
  /// in rank_max: its regressor may be non-zero below the rounding.
  std::size_t rank_min = 0, rank_max = 0;
  Eigen::VectorXd singular_values;  ///< of the column-scaled matrix, decreasing, min(rows, cols)
  double tolerance = 0;             ///< the largest block tolerance tol_k
  double rounding = 0;              ///< the largest |E_k D|_F (part of tol_k)
  std::size_t blocks = 0;           ///< independent blocks with a non-zero column
  double condition_number = 0;      ///< sigma_max / sigma_rank (infinite when rank 0)
  bool near_singular = false;
  Eigen::MatrixXd null_space;       ///< orthonormal basis (in scaled coordinates), columns
  std::vector<bool> identifiable;   ///< per column: non-zero, and no null direction touches it
  std::vector<bool> zero_column;    ///< per column: every entry within its rounding bound
  Eigen::VectorXd scale;            ///< D: 1/|m_p|, 1 for a zero column
  /// The SVD of M D on its rank: M D = U_r S_r V_r^T (sigma decreasing).
  Eigen::VectorXd kept;             ///< S_r
  Eigen::MatrixXd row_basis;        ///< V_r, columns x rank, orthonormal
  Eigen::MatrixXd left_basis;       ///< U_r, rows x rank (only when asked for)
  Eigen::VectorXd rounding_ratio;   ///< rho_p per column (0 outside the row space)
  std::vector<bool> near_singular_column;  ///< identifiable, but near-singular (rule 4)

  /// sqrt((M^T M)^+_pp) in the units of column p: the standard deviation of its estimate for
  /// unit noise (rows already weighted); meaningful when identifiable[p].
  double std_of(Eigen::Index p) const;
};

/// The rank of `m` by the rule above; `bound` holds the entries' rounding bounds (same shape;
/// empty: eps |m_ij|). `left` also computes U_r.
RankResult numeric_rank(const Eigen::MatrixXd& m, const Eigen::MatrixXd& bound = Eigen::MatrixXd(),
                        bool left = false);

/// An orthonormal basis of the null space {x : a x = 0} in a's own coordinates (not
/// column-scaled), the rank decided by numeric_rank: D times its scaled null space,
/// orthonormalized.
Eigen::MatrixXd null_basis(const Eigen::MatrixXd& a, const Eigen::MatrixXd& bound = Eigen::MatrixXd());

/// An orthonormal basis of the column space of `a` (columns taken as they are: the span does
/// not depend on their scaling), the rank decided by numeric_rank.
Eigen::MatrixXd column_basis(const Eigen::MatrixXd& a, const Eigen::MatrixXd& bound = Eigen::MatrixXd());

}  // namespace harmonid::numeric
