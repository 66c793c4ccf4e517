// Approximate (continuous) designs on a finite candidate set: weights w_x >= 0, sum 1, that
// maximize an information function u(M(w)), M(w) = sum_x w_x H_x^T H_x (criteria.h), and
// the equivalence-theorem certificate of how close they are to the optimum:
//     efficiency(w) >= u(M(w)) / max_x tr(G H_x^T H_x)        (G: bound_matrix at M(w)),
// for D: r / max_x d(x), d(x) = tr(M^-1 H_x^T H_x) (summed over channels).
//
// The solver is a randomized vertex exchange (REX, Harman, Filova & Richtarik 2020): on a
// working set (the support, and the local maxima of the sensitivity d_x = tr(G H_x^T H_x)
// that violate the equivalence theorem, with their neighbours) it moves weight between pairs
// (k, l) by the exact line search of
//     max_alpha u(M + alpha (H_k^T H_k - H_l^T H_l)),  -w_k <= alpha <= w_l
// (closed form for D, Ds and A with one channel: the determinant lemma and Woodbury make it
// a quadratic equation; for D and Ds with several channels per position the determinant
// lemma for the rank-2c update gives
//     det(M + alpha (Z_k^T Z_k - Z_l^T Z_l)) / det M = prod_i (1 + alpha mu_i),
// mu_i the eigenvalues of the 2c x 2c matrix J U^T M^-1 U, U = [Z_k^T Z_l^T], J = diag(I, -I),
// so that the objective is a sum of logarithms, concave, maximized by a safeguarded Newton
// iteration on its exact derivative; Brent's method with multiplicative steps otherwise),
// and after each round one sweep over all candidates measures the bound and renews the
// working set.
// E and minimax go through their duals: the worst scaled variance of the optimum is
//     max over E >= 0, tr E = 1 of  min_xi tr(E R V(xi) R)      (E diagonal for minimax),
// an A design for the weight R E R; cutting planes on E (a small linear program over the
// directions found) give the next weight, every A design a certified lower bound, and the
// mixture of the A designs that the linear program prices is the design.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

#include "numeric/candidates.h"
#include "numeric/criteria.h"

namespace harmonid::numeric {

struct ApproximateOptions {
  /// Stop when the certified efficiency on the candidates is >= 1 - tolerance.
  double tolerance = 1e-6;
  int max_rounds = 400;      ///< sweeps over all candidates
  std::uint64_t seed = 1;    ///< order of the exchanges
  /// Optimize u(M + R), R = nuisance_ridge times the uniform design's information on each
  /// nuisance coordinate (0: none). For candidate sets holding positions where every
  /// nuisance regressor vanishes: the optimum may leave the nuisance undetermined, on the
  /// boundary of the positive definite matrices, where the solver crawls. The certificate
  /// stays valid (the supergradient at any positive definite matrix bounds every design)
  /// and loses about R.
  double nuisance_ridge = 0;
  /// Several channels per position, D and Ds: the exchanges' exact line search by the
  /// determinant ratio of the rank-2c update, a polynomial of degree 2c (exchange_step). false: Brent's method over
  /// log-determinants with multiplicative steps between the exchanges, the path of the
  /// other criteria (slower; kept to compare against).
  bool block_line_search = true;
};

/// The bound on max_x tr(G H(x)^T H(x)) over every position of the stand.
struct ContinuumBound {
  bool obtained = false;          ///< false: the budget did not reach a bound (reason says why)
  double max_sensitivity = 0;     ///< the rigorous upper bound on the maximum over the continuum
  double largest_found = 0;       ///< the largest value evaluated (a lower bound on it)
  std::vector<double> argmax_deg; ///< where
  std::vector<int> degrees;       ///< n_j = 2 K_j per program angle
  long evaluations = 0;
  double seconds = 0;             ///< wall time of the bound (varies from run to run)
  bool tight = false;             ///< max_sensitivity <= largest_found (1 + tolerance)
  double tolerance = 0;
  std::string reason;             ///< why not obtained or not tight
};

struct ApproximateDesign {
  Criterion criterion;               ///< with the q of the certificate (E, minimax)
  std::vector<std::size_t> support;  ///< candidate indices, increasing
  std::vector<double> weights;       ///< on the support, sum 1
  Eigen::MatrixXd information;       ///< M(w), per measurement
  double utility = 0;                ///< exact u(M(w))
  Eigen::MatrixXd bound;             ///< G
  double max_sensitivity = 0;        ///< max_x tr(G H_x^T H_x)
  std::size_t argmax = 0;            ///< where
  /// The certified efficiency, at most 1: utility / continuum.max_sensitivity, against every
  /// design over the continuum of positions, where that bound was obtained; else (and from
  /// approximate_design itself, which knows only the candidates) efficiency_bound_candidates.
  double efficiency_bound = 0;
  double efficiency_bound_candidates = 0;  ///< utility / max_sensitivity, at most 1
  /// The bound on the sensitivity over the continuum (design.h's approximate_optimum).
  ContinuumBound continuum;
  int rounds = 0;
  long exchanges = 0;
};

/// The line search of one exchange of a D or Ds design with several channels per position,
/// as the solver does it: the alpha in [lo, hi] (lo <= 0 <= hi) that maximizes
/// log u(M + alpha (Z_k^T Z_k - Z_l^T Z_l)), from the determinant ratio of the rank-2c
/// update, a polynomial of degree 2c in alpha (the determinant lemma; for Ds also that of
/// the nuisance block); 0 where no step gains.
/// `m` positive definite, `zk` and `zl` channels x r. Throws std::invalid_argument for
/// other criteria.
double exchange_step(const Criterion& crit, const Eigen::MatrixXd& m, const Eigen::MatrixXd& zk,
                     const Eigen::MatrixXd& zl, double lo, double hi);

/// Throws InputError when no design on the candidates makes M positive definite.
ApproximateDesign approximate_design(const Candidates& c, const Criterion& crit,
                                     const ApproximateOptions& o = {});

/// The certified efficiency of a design with per-measurement information `m` against the
/// best approximate design over the continuum of positions: u(m) / a.continuum.max_sensitivity
/// where that bound was obtained, else efficiency_bound_candidates; at most 1.
double efficiency_bound(const ApproximateDesign& a, const Eigen::MatrixXd& m);
/// The same against the best approximate design on the candidates: u(m) / a.max_sensitivity.
double efficiency_bound_candidates(const ApproximateDesign& a, const Eigen::MatrixXd& m);

}  // namespace harmonid::numeric
