// Optimality criteria of measurement designs, as information functions of the information
// matrix M = sum_x w_x H_x^T H_x (H_x the channels x r regressor block of position x, rows
// divided by the channels' noise), over r identifiable coordinates of which s (the set I,
// selected by K^T) are of interest and the rest are nuisance parameters.
//
//   V   = K^T M^-1 K                      covariance of the interest estimates (s x s)
//   M_s = V^-1 = M_II - M_IN M_NN^-1 M_NI the information on the interest, nuisance estimated
//   R   = diag(rho_i)                     scaling: rho_i is the RMS of the regressor of
//                                         coordinate i over the candidate positions, so
//                                         rho_i theta_i is dimensionless (A, E, minimax)
//
// Each criterion is an information function u(M): concave, positively homogeneous of degree
// one, larger is better, so that efficiencies u(M1)/u(M2) compare designs per measurement:
//   D        u = det(M)^(1/r)              value log det M             (maximize)
//   Ds       u = det(M_s)^(1/s)            value log det M_s           (maximize)
//   A        u = 1 / tr(R V R)             value tr(R V R)             (minimize)
//   E        u = lambda_min(R^-1 M_s R^-1) value the same              (maximize)
//   minimax  u = 1 / max_i rho_i^2 V_ii    value max_i rho_i sqrt(V_ii) (minimize)
//
// Certificates (the equivalence theorem): a matrix G with u(N) <= tr(G N) for every N >= 0
// bounds the best design xi*: u(M(xi*)) <= tr(G M(xi*)) <= max_x tr(G H_x^T H_x), so
//     efficiency(xi) = u(M(xi)) / u(M(xi*)) >= u(M(xi)) / max_x tr(G H_x^T H_x).
// The supergradient of u at M is such a G: u/r M^-1 (D; the bound is r / max_x d(x)),
// u/s M^-1 K V^-1 K^T M^-1 (Ds: s / max d_s), u^2 M^-1 K W K^T M^-1 (A with W = R^2:
// tr(R V R) / max d_A); for E, l l^T with l = M^-1 K V^-1 R^-1 e, e the unit eigenvector
// of R^-1 M_s R^-1 of the least eigenvalue; for minimax, M^-1 K R B R K^T M^-1 / tr(B R V R)^2
// with B = e_i e_i^T at the worst coordinate i. E and minimax designs are computed through
// their duals, A designs for weights W = R E R (approximate.h), whose G also certify.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace harmonid::numeric {

enum class CriterionKind { D, Ds, A, E, Minimax };

/// "D", "Ds", "A", "E", "minimax".
std::string criterion_name(CriterionKind k);
/// Throws InputError naming --criterion for anything else.
CriterionKind parse_criterion(const std::string& text);
/// Whether the reported value is to be maximized (D, Ds, E) or minimized (A, minimax).
bool maximized(CriterionKind k);

struct Criterion {
  CriterionKind kind = CriterionKind::D;
  std::size_t dimension = 0;          ///< r
  std::vector<Eigen::Index> interest; ///< I, increasing; all r coordinates for D
  Eigen::VectorXd scale;              ///< rho_i per interest coordinate (A, E, minimax)
  /// A only: a weight W (s x s, positive semidefinite) in u = 1 / tr(W V) in place of R^2.
  Eigen::MatrixXd weight;
  /// Optional, r entries: the RMS of each coordinate's regressor over the candidate
  /// positions. A coordinate whose information is below 1e-24 of its reference (a regressor
  /// at the rounding level of its evaluation, e.g. cos(90 deg) as 6e-17) counts as none.
  Eigen::VectorXd reference;
  /// Require M positive definite, as the approximate solver's supergradients do; otherwise a
  /// singular M whose interest is estimable has a utility too (interest_covariance).
  bool strict = false;

  std::size_t s() const { return interest.size(); }
  std::vector<Eigen::Index> nuisance() const;
  /// The same into `out`, reusing its storage.
  void nuisance_into(std::vector<Eigen::Index>& out) const;
};

/// M with the rows and columns of coordinates without information (Criterion::reference)
/// set to zero; M itself without a reference.
Eigen::MatrixXd without_rounding(const Criterion& c, const Eigen::MatrixXd& m);

/// The interest covariance V = K^T M^- K; false when the interest is not estimable (M
/// singular with a null direction touching a coordinate of interest). For a singular M
/// whose null space lies in the nuisance coordinates, M^- is any generalized inverse (the
/// criteria other than D then use V: designs need not determine the nuisance parameters).
bool interest_covariance(const Criterion& c, const Eigen::MatrixXd& m, Eigen::MatrixXd& v);

/// u(M); 0 when M is singular (D) or the interest is not estimable.
double utility(const Criterion& c, const Eigen::MatrixXd& m);
/// log u(M); -infinity when M is singular.
double log_utility(const Criterion& c, const Eigen::MatrixXd& m);

/// The reported value of M (see the table above); NaN when M is singular.
double criterion_value(const Criterion& c, const Eigen::MatrixXd& m);

/// The value from the utility of the same M (inverse of the table's maps); `r` for D.
double value_from_utility(const Criterion& c, double u);

/// The majorizing matrix G at M (the supergradient, tr(G M) = u(M)). Requires M positive
/// definite.
Eigen::MatrixXd bound_matrix(const Criterion& c, const Eigen::MatrixXd& m);

}  // namespace harmonid::numeric
