// What an exact step of the analysis could not decide, or decided with a caveat, as data:
// a kind and its figures (the factors in the constants and fixed angles, a rank, a
// parameter). The reports say it in each language from these; nothing here is prose.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <string>
#include <vector>

namespace harmonid::symbolic {

struct Note {
  enum class Kind {
    /// factors[0] = 0 and factors[1] = 0 together: whether they lower the rank further
    /// was not decided.
    JointUndecided,
    /// factors[0] = 0: whether it lowers the rank was not decided.
    ConditionUndecided,
    /// factors[0] = 0 has no real solutions of codimension one (the factor does not change
    /// sign), so it is no condition by itself.
    NoRealSolutions,
    /// The rank `rank` of the block of `parameter` is not certified at the angles' numeric
    /// values: factors[0] vanishes there to 40 digits.
    RankAtValues,
    /// `quantity` (a subexpression in which a constant hides, e.g. sqrt(K)) was treated as
    /// independent of the constants: the rank may be overestimated.
    OpaqueQuantity,
    /// Invariance: whether the parameters of interest are identifiable where factors[0] = 0
    /// was not decided.
    InterestUndecided,
  };
  Kind kind = Kind::ConditionUndecided;
  std::vector<GiNaC::ex> factors;  ///< in the constants and fixed angles (sin/cos form)
  std::string quantity;            ///< OpaqueQuantity: the quantity in the model's syntax
  std::size_t rank = 0;            ///< RankAtValues
  std::size_t parameter = 0;       ///< RankAtValues: the first parameter of the block

  bool operator==(const Note& o) const;
};

/// The kind's stable name for JSON: "joint_undecided", "condition_undecided",
/// "no_real_solutions", "rank_at_values", "opaque_quantity", "interest_undecided".
const char* note_kind_name(Note::Kind k);

}  // namespace harmonid::symbolic
