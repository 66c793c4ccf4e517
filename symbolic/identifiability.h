// Exact identifiability over the field of the constants (and free fixed angles):
//   rank C, a basis of ker C (the hidden directions), which x_p are identifiable
//   (e_p in the row space of C, i.e. v_p = 0 for every v in ker C), the identifiable
//   combinations of the unidentifiable parameters U (a basis of rowspace(C) restricted to
//   span{e_p : p in U}), and the conditions on the constants: the irreducible factors f
//   whose vanishing lowers the rank.
//
// Work is split into the connected components of C (parameters that share a row), so
// that rank, kernels and minors are computed block by block.
//
// Conditions: on a hypersurface f = 0 the rank drops only if every maximal minor
// vanishes there, in particular the minor on the pivots found by elimination; so the
// candidates are the irreducible factors of that minor, and each candidate is confirmed
// exactly by substituting a point of f = 0 (solving f for a variable it contains
// linearly) and recomputing the rank.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "symbolic/note.h"
#include "symbolic/problem.h"

namespace harmonid::symbolic {

/// A linear form sum_p c_p x_p (or a direction in parameter space).
struct Combination {
  std::vector<std::pair<std::size_t, GiNaC::ex>> terms;  ///< parameter index, coefficient
};

struct Condition {
  GiNaC::ex factor;        ///< in the constants and fixed angles
  GiNaC::ex field_factor;  ///< the same in the constants and half-angle tangents
  std::size_t rank_when_zero = 0;
  bool at_infinity = false;  ///< an angle at 180 deg (its half-angle tangent infinite):
                             ///< field_factor is then the tangent itself
  /// A condition at points of one angle (1 - cos(A - A0), or sin(A - A0) for A0 and
  /// A0 + 180 deg): that angle, and the points in degrees in [0, 360), ascending; else
  /// empty.
  GiNaC::ex angle;
  std::vector<double> at_degrees;
};

/// Two conditions that hold together and lower the rank below what either gives alone
/// (U_N = 0 and U_L = 0: no Earth rate at all).
struct JointCondition {
  std::vector<GiNaC::ex> factors;        ///< in the constants and fixed angles
  std::vector<GiNaC::ex> field_factors;
  std::size_t rank_when_zero = 0;
};

struct Identifiability {
  std::size_t rank = 0;
  std::vector<bool> identifiable;             ///< per parameter
  std::vector<Combination> null_space;
  std::vector<Combination> combinations;
  std::vector<Condition> degenerate_when;
  std::vector<JointCondition> joint_conditions;
  std::vector<Note> notes;             ///< what could not be decided exactly
  /// Every conclusion is exact: no quantity was treated as independent of the constants
  /// without being so (CoefficientField::opaque) and every candidate condition was decided.
  bool exact = true;
  std::vector<std::vector<std::size_t>> components;  ///< parameter sets of C's blocks
  std::vector<std::size_t> component_rank;           ///< rank of C on each of them
};

/// The parameter sets of the connected components of C (zero columns left out).
std::vector<std::vector<std::size_t>> components(const CoefficientMatrix& c, std::size_t np);

/// The rows of `c.field` restricted to the columns `cols` (rows that vanish dropped).
ExMatrix restrict_columns(const ExMatrix& m, const std::vector<std::size_t>& cols);

Identifiability identify(const Problem& p, const CoefficientMatrix& c, bool conditions = true);

/// The rank of `m` (the field rows of one component, `ncols` columns, generic rank `rank`)
/// where the irreducible polynomial f vanishes, exactly; empty when it cannot be decided.
std::optional<std::size_t> rank_where_zero(const ExMatrix& m, std::size_t ncols, std::size_t rank,
                                           const GiNaC::ex& f, const Problem& p);

/// The irreducible non-constant factors of a polynomial, without multiplicity and without
/// 1 + u^2 (never zero for a real angle).
std::vector<GiNaC::ex> irreducible_factors(const GiNaC::ex& poly, const Problem& p);

}  // namespace harmonid::symbolic
