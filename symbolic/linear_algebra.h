// Exact linear algebra over the field of rational functions in the constants (and the
// half-angle tangents of free fixed angles), by Gauss-Jordan elimination with every entry
// brought to normal form, so that a zero is recognized as zero.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <vector>

namespace harmonid::symbolic {

using ExMatrix = std::vector<std::vector<GiNaC::ex>>;

struct Echelon {
  std::size_t rank = 0;
  std::vector<std::size_t> pivot_cols;  ///< column of each pivot row
  std::vector<std::size_t> pivot_rows;  ///< row of the input each pivot came from
  GiNaC::ex minor = 1;  ///< det of the rank x rank submatrix on those rows and columns
  ExMatrix reduced;     ///< rank rows of the reduced row echelon form
};

/// Row-reduces `a` (any number of rows, `ncols` columns), taking pivot columns in
/// `col_order` (all columns in natural order when empty).
Echelon echelon(const ExMatrix& a, std::size_t ncols, const std::vector<std::size_t>& col_order = {});

/// A basis of {x : a x = 0}: one vector per free column, with 1 there.
ExMatrix null_space(const Echelon& e, std::size_t ncols);

/// The rank alone.
std::size_t exact_rank(const ExMatrix& a, std::size_t ncols);

/// The distinct prime factors of n, ascending (trial division: for the small integers under
/// square roots and the orders of roots of unity).
std::vector<std::uint64_t> prime_factors(std::uint64_t n);

/// `e` with every square root of a rational number written over the primes: sqrt(6) as
/// sqrt(2) sqrt(3), sqrt(12) as 2 sqrt(3), sqrt(1/2) as sqrt(2)/2, 6^(-1/2) as
/// sqrt(2) sqrt(3)/6, so that GiNaC's own simplification (sqrt(2)^2 = 2) and exact
/// elimination, which treats each root as an unknown, see every relation among them
/// (sqrt(2) sqrt(3) - sqrt(6) is 0, not a non-zero minor). Roots of integers beyond 2^40
/// are left as they are.
GiNaC::ex split_square_roots(const GiNaC::ex& e);

/// The square roots of primes in expressions (after split_square_roots) as fresh symbols,
/// and back: GiNaC's polynomial algorithms (factor, gcd, divide) work over the rationals and
/// refuse or mistreat a root, while over the symbols they are exact. A factorization over
/// the symbols is one over the roots once they are put back (each factor is non-zero there,
/// since the product is), though not always into irreducible factors over the roots.
class RootSymbols {
 public:
  /// `e` with each root of a prime replaced by its symbol (made on first sight).
  GiNaC::ex to_symbols(const GiNaC::ex& e);
  /// `e` with the symbols replaced by their roots again.
  GiNaC::ex to_roots(const GiNaC::ex& e) const;
  /// The roots met so far, sqrt(2) before sqrt(3).
  std::vector<GiNaC::ex> roots() const;

 private:
  GiNaC::exmap symbol_of_;  ///< root -> symbol
  GiNaC::exmap root_of_;    ///< symbol -> root
};

/// Whether `e` holds a square root of a prime (as split_square_roots writes every root).
bool has_root(const GiNaC::ex& e);

/// The norm of `e` over the rationals' extension by the given roots: the product of its
/// conjugates under every choice of their signs (2^roots.size() factors), expanded; free of
/// those roots. Two polynomials with a common factor over the roots have norms with a
/// common factor over the rationals.
GiNaC::ex norm_over_roots(const GiNaC::ex& e, const std::vector<GiNaC::ex>& roots);

/// The product of the conjugates of `e` other than `e` itself (2^roots.size() - 1 factors),
/// expanded: `e` times it is the norm, so 1/e is it over the norm.
GiNaC::ex other_conjugates(const GiNaC::ex& e, const std::vector<GiNaC::ex>& roots);

/// An element re + im i of the field of kPrime^2 elements, (Z/kPrime)[i] with i^2 = -1: -1
/// is no square modulo kPrime (kPrime = 3 mod 4), so every residue has its square roots here.
struct GaussResidue {
  std::uint64_t re = 0, im = 0;
  bool is_zero() const { return re == 0 && im == 0; }
  bool operator==(const GaussResidue& o) const { return re == o.re && im == o.im; }
  bool operator!=(const GaussResidue& o) const { return !(*this == o); }
};

/// The image of expressions under x -> (pseudo-random residue) for every symbol x, modulo
/// the prime kPrime: a ring homomorphism from the rational functions whose coefficients lie
/// in Q(i, sqrt 2, sqrt 3, sqrt 5, ...) that are defined at the point (denominators non-zero
/// there) into (Z/kPrime)[i]. A rational number goes to its residue, I to i, the square root
/// of a prime q to a fixed square root of q there, and that of any other rational to the
/// product its factorization gives (sqrt(12) = 2 sqrt 3, sqrt(1/6) = sqrt 2 sqrt 3 / 6):
/// the square roots of distinct primes and of -1 obey no relation but their squares, so the
/// map respects every identity of the coefficients, and phase shifts such as pi/3 or pi/4
/// (sqrt(3)/2, sqrt(2)/2) keep the bound cheap. Each symbol's residue is drawn from the seed
/// and its name alone, so it does not depend on the order in which symbols are met (GiNaC's
/// order of a sum's terms).
class ModularPoint {
 public:
  static constexpr std::uint64_t kPrime = 4294967291ULL;  ///< largest prime below 2^32
  explicit ModularPoint(std::uint64_t seed = 0x9e3779b97f4a7c15ULL);
  /// false (out unspecified) outside that ring: a pole at the point, a function, a float, a
  /// root other than a square root of a rational number.
  bool eval(const GiNaC::ex& e, GaussResidue& out);

 private:
  std::map<GiNaC::ex, std::uint64_t, GiNaC::ex_is_less> values_;  ///< a cache, never printed
  std::uint64_t seed_;
};

/// Whether a / b is a rational number (b non-zero), exactly; a modular test at two points
/// rejects most non-proportional pairs before the exact normal().
bool proportional(const GiNaC::ex& a, const GiNaC::ex& b);

/// A certified lower bound on the rank of `a` over the field of its entries' variables:
/// the rank over the integers modulo a prime near 2^32 at a pseudo-random point (fixed
/// seed). Every minor that vanishes identically vanishes at the point and modulo the prime,
/// so the bound never exceeds the rank; it equals it unless the point lies on a proper
/// subvariety (probability about degree / 2^32). Entries must be rational functions with
/// coefficients in Q(i, square roots of rationals) (ModularPoint); anything else (or a pole
/// at the point) gives the trivial bound 0.
/// Confirming an expected full rank this way costs microseconds where the exact
/// elimination with normal() costs milliseconds.
std::size_t rank_lower_bound(const ExMatrix& a, std::size_t ncols);

/// The rank of `a`, exact: `expected` (an upper bound the caller knows, e.g. the rank of a
/// matrix whose rows span those of `a`) when the modular bound reaches it, else by exact
/// elimination.
std::size_t rank_at_most(const ExMatrix& a, std::size_t ncols, std::size_t expected);

/// The rank of `a` (polynomial entries) on the hypersurface f = 0, exactly, for f an
/// irreducible polynomial of degree d >= 1 in the variable x: the rank over the field of
/// rational functions on f = 0, in which x is algebraic of degree d over the other
/// variables. Fraction-free elimination with every row reduced modulo f (pseudo-remainders
/// in x, the whole row scaled by the same power of f's leading coefficient, a unit there);
/// a reduced entry, of degree < d in x, is zero on f = 0 exactly when it is the zero
/// polynomial.
std::size_t rank_on_hypersurface(const ExMatrix& a, std::size_t ncols, const GiNaC::ex& f,
                                 const GiNaC::ex& x);

/// Size of an expression tree, to prefer simple pivots.
std::size_t expression_size(const GiNaC::ex& e);

}  // namespace harmonid::symbolic
