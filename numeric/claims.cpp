#include "numeric/claims.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "numeric/aliasing.h"
#include "numeric/design.h"
#include "numeric/evaluator.h"
#include "numeric/program.h"
#include "numeric/rank.h"
#include "numeric/verify.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

std::size_t ClaimChecks::count(ClaimVerdict v) const {
  return static_cast<std::size_t>(
      std::count_if(checks.begin(), checks.end(), [v](const ClaimCheck& c) { return c.verdict == v; }));
}

namespace {

using symbolic::Analysis;
using symbolic::Claim;
using symbolic::Model;

// Equally spaced grids tried per claimed program size at most (2^angles offsets per size).
constexpr std::size_t kMaxSpacedGrids = 64;

bool listed(const std::vector<std::size_t>& v, std::size_t x) { return std::find(v.begin(), v.end(), x) != v.end(); }

std::vector<double> noise_of(const Model& m) {
  std::vector<double> out;
  for (const auto& ch : m.channels) out.push_back(ch.noise && *ch.noise > 0 ? *ch.noise : 1.0);
  return out;
}

// An angle in degrees as an exact multiple of pi (to a millionth of a degree).
GiNaC::ex exact_radians(double deg) {
  const long long micro = std::llround(deg * 1e6);
  return GiNaC::numeric(static_cast<long>(micro), 180000000L) * GiNaC::Pi;
}

// The fewest values of program angle jj that the grid search proves necessary: one more than
// the count of a proved short size whose other angles are all at their caps (so that every
// grid with that many values of jj is short), at least 1.
int grid_lower_bound(const symbolic::GridConditions& g, std::size_t jj) {
  int bound = 1;
  auto consider = [&](const symbolic::GridShortfall& sf) {
    if (!sf.proved() || sf.sizes.size() != g.caps.size() || jj >= sf.sizes.size()) return;
    for (std::size_t i = 0; i < sf.sizes.size(); ++i)
      if (i != jj && sf.sizes[i] < g.caps[i]) return;
    bound = std::max(bound, sf.sizes[jj] + 1);
  };
  for (const auto& mg : g.minimal)
    for (const auto& sf : mg.smaller) consider(sf);
  consider(g.joint_shortfall);
  return bound;
}

// A claimed value is one of the invariance values that depend on the constants when within
// this many degrees of it: a source gives such a value rounded (122.314 deg).
constexpr double kClaimValueDegrees = 5e-3;

class ClaimChecker {
 public:
  ClaimChecker(const Analysis& a, const std::map<std::string, double>& constants, unsigned seed)
      : base_(a), m_(*a.model), constants_(constants), seed_(seed), noise_(noise_of(m_)) {}

  ClaimCheck check(std::size_t i) {
    const Claim& c = m_.claims.at(i);
    ClaimCheck out;
    out.index = i;
    switch (c.kind) {
      case Claim::Kind::modulation: modulation(c, out); break;
      case Claim::Kind::block: block(c, out); break;
      case Claim::Kind::invariance: invariance(c, out); break;
      case Claim::Kind::values: values(c, out); break;
      case Claim::Kind::program: program(c, out); break;
    }
    return out;
  }

 private:
  const Analysis& base_;
  const Model& m_;
  const std::map<std::string, double>& constants_;
  unsigned seed_;
  std::vector<double> noise_;
  std::map<std::map<std::string, double>, std::unique_ptr<Analysis>> cache_;

  // The analysis with exactly these fixed angles given (the others symbolic).
  const Analysis& at(const std::map<std::string, double>& fix) {
    if (fix == base_.options.fix) return base_;
    auto it = cache_.find(fix);
    if (it == cache_.end()) {
      symbolic::AnalysisOptions o;
      o.fix = fix;
      o.seed = seed_;
      it = cache_.emplace(fix, std::make_unique<Analysis>(symbolic::analyze(m_, o))).first;
    }
    return *it->second;
  }

  static void fixed_of(const Analysis& a, ClaimCheck& out) {
    for (const auto& [j, v] : a.problem.fixed) out.fixed_deg[a.model->angles[j].name] = v.degrees;
  }

  void modulation(const Claim& c, ClaimCheck& out) {
    const Analysis& a = at(c.at);
    fixed_of(a, out);
    for (std::size_t p : c.parameters) {
      std::vector<std::size_t> found = a.parameters[p].modulated_by;
      std::sort(found.begin(), found.end());
      if (found != c.angles) out.modulation.push_back({p, found, c.angles});
    }
    const bool same = out.modulation.empty();
    out.verdict = same ? ClaimVerdict::confirmed : ClaimVerdict::not_confirmed;
    out.reason = same ? ClaimReason::modulation_same : ClaimReason::modulation_differs;
  }

  void block(const Claim& c, ClaimCheck& out) {
    const Analysis& a = at(c.at);
    fixed_of(a, out);
    bool crosses = false;
    std::vector<std::size_t> covered;
    for (const auto& b : a.blocks) {
      bool meets = false;
      for (std::size_t p : b.parameters) meets = meets || listed(c.parameters, p);
      if (!meets) continue;
      if (b.angle) out.separating_angle = *b.angle;
      BlockFinding f;
      f.parameters = b.parameters;
      f.harmonics = b.harmonics;
      for (std::size_t p : b.parameters) {
        if (!listed(c.parameters, p))
          f.outside.push_back(p);
        else
          covered.push_back(p);
      }
      crosses = crosses || !f.outside.empty();
      out.blocks.push_back(std::move(f));
    }
    for (std::size_t p : c.parameters)
      if (!listed(covered, p)) out.unregressed.push_back(p);
    if (crosses) {
      out.verdict = ClaimVerdict::not_confirmed;
      out.reason = ClaimReason::block_crosses;
    } else if (out.blocks.size() == 1 && out.unregressed.empty()) {
      out.verdict = ClaimVerdict::confirmed;
      out.reason = ClaimReason::block_same;
    } else {
      out.verdict = ClaimVerdict::refined;
      out.reason = ClaimReason::block_splits;
    }
  }

  void invariance(const Claim& c, ClaimCheck& out) {
    // The angle symbolic: its invariance values, and the forms in which to differentiate.
    // Every fixed angle symbolic: the verdict does not depend on the command's --fix.
    const std::map<std::string, double> free_fix;
    const Analysis& free = at(free_fix);
    for (const auto& inv : free.invariance)
      if (inv.angle == c.angle)
        for (const auto& v : inv.values) {
          out.invariance_values.push_back(v.degrees);
          if (std::fabs(reduce_degrees(v.degrees) - reduce_degrees(c.value_deg)) < 1e-6) out.value_found = true;
        }
    // Values that depend on the constants (a tilted stand's azimuth), at their values; a
    // source states them rounded.
    for (const auto& inv : free.invariance)
      if (inv.angle == c.angle)
        for (const auto& ic : inv.conditions)
          for (double d : ic.degrees) {
            out.invariance_values.push_back(d);
            const double gap = std::fabs(reduce_degrees(d) - reduce_degrees(c.value_deg));
            if (!out.value_found && std::min(gap, 360 - gap) <= kClaimValueDegrees) {
              out.value_found = true;
              out.value_at_constants = d;
            }
          }
    std::map<std::string, double> fixed = free_fix;
    fixed[m_.angles[c.angle].name] = out.value_at_constants ? *out.value_at_constants : c.value_deg;
    const Analysis& there = at(fixed);
    fixed_of(there, out);
    out.rank_at_value = there.identifiability.rank;
    if (out.value_at_constants) {
      at_constants(free, there, c, out);
    } else {
      for (std::size_t p : c.invariant_parameters)
        (there.parameters[p].harmonics.empty() ? out.vanishing : out.not_vanishing).push_back(p);
      if (!c.invariant_angles.empty()) {
        const GiNaC::ex A = m_.angles[c.angle].symbol;
        const GiNaC::ex value = exact_radians(c.value_deg);
        for (std::size_t ch = 0; ch < free.problem.reg.channels.size(); ++ch) {
          const GiNaC::ex d = interest_part(free, ch).diff(GiNaC::ex_to<GiNaC::symbol>(A)).subs(A == value).expand();
          if (!d.is_zero()) out.not_stationary_channels.push_back(ch);
        }
        out.stationary = out.not_stationary_channels.empty();
      }
    }
    const bool holds = out.value_found && out.not_vanishing.empty() && out.stationary;
    out.verdict = holds ? ClaimVerdict::confirmed : ClaimVerdict::not_confirmed;
    out.reason = holds ? ClaimReason::invariance_holds : ClaimReason::invariance_fails;
  }

  // The known term and the interest's part of channel ch: what the setting of the angle must
  // leave stationary.
  GiNaC::ex interest_part(const Analysis& free, std::size_t ch) const {
    const auto& cr = free.problem.reg.channels[ch];
    GiNaC::ex part = cr.known;
    for (std::size_t p = 0; p < m_.parameters.size(); ++p)
      if (m_.parameters[p].interest) part += cr.regressor[p] * m_.parameters[p].symbol;
    return part;
  }

  // The invariance at a zero that depends on the constants, numerically: at random positions
  // with the constants at their values, a claimed regressor vanishes where it is below 1e-8
  // of the largest regressor there; the setting is stationary where the derivative in the
  // angle is below 1e-8 of its size elsewhere on the circle; the rank is the numeric rank of
  // random positions.
  void at_constants(const Analysis& free, const Analysis& there, const Claim& c, ClaimCheck& out) {
    harmonid::Random gen(seed_);
    std::vector<Position> positions(2 * m_.parameters.size() + 8);
    for (auto& t : positions)
      for (std::size_t k = 0; k < there.problem.program.size(); ++k) t.push_back(gen.uniform(0, 2 * M_PI));
    const Evaluator ev(there.problem, constants_);
    std::vector<double> largest(m_.parameters.size(), 0.0);
    double overall = 0;
    for (const Position& t : positions) {
      const Eigen::MatrixXd h = ev.regressors(t);
      for (Eigen::Index p = 0; p < h.cols(); ++p)
        largest[static_cast<std::size_t>(p)] = std::max(largest[static_cast<std::size_t>(p)], h.col(p).cwiseAbs().maxCoeff());
      overall = std::max(overall, h.cwiseAbs().maxCoeff());
    }
    for (std::size_t p : c.invariant_parameters)
      (largest[p] <= 1e-8 * overall ? out.vanishing : out.not_vanishing).push_back(p);
    out.rank_at_value = numeric_rank(ev.matrix(positions)).rank;
    if (c.invariant_angles.empty()) return;
    GiNaC::exmap values;
    for (const auto& k : m_.constants)
      if (const auto it = constants_.find(k.name); it != constants_.end()) values[k.symbol] = GiNaC::numeric(it->second);
    for (const auto& p : m_.parameters)
      if (p.interest) values[p.symbol] = GiNaC::numeric(gen.uniform(-1, 1));
    const GiNaC::ex A = m_.angles[c.angle].symbol;
    const double a0 = *out.value_at_constants * M_PI / 180;
    for (std::size_t ch = 0; ch < free.problem.reg.channels.size(); ++ch) {
      const GiNaC::ex d = interest_part(free, ch).diff(GiNaC::ex_to<GiNaC::symbol>(A)).subs(values);
      double at = 0, elsewhere = 0;
      for (const Position& t : positions) {
        GiNaC::exmap angles;
        for (std::size_t k = 0; k < free.problem.program.size(); ++k)
          angles[m_.angles[free.problem.program[k]].symbol] = GiNaC::numeric(t[k]);
        const auto value = [&](double a) {
          const GiNaC::ex v = GiNaC::evalf(d.subs(angles).subs(A == GiNaC::numeric(a)));
          return GiNaC::is_a<GiNaC::numeric>(v) ? std::fabs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) : std::numeric_limits<double>::infinity();
        };
        at = std::max(at, value(a0));
        for (double off : {0.7, 1.9, 3.1}) elsewhere = std::max(elsewhere, value(a0 + off));
      }
      if (!(at <= 1e-8 * elsewhere)) out.not_stationary_channels.push_back(ch);
    }
    out.stationary = out.not_stationary_channels.empty();
  }

  std::size_t program_index(const Analysis& a, std::size_t angle) const {
    for (std::size_t jj = 0; jj < a.problem.program.size(); ++jj)
      if (a.problem.program[jj] == angle) return jj;
    throw std::logic_error("check_claims: not a program angle");
  }

  void values(const Claim& c, ClaimCheck& out) {
    const Analysis& a = at(c.at);
    fixed_of(a, out);
    const std::size_t jj = program_index(a, c.angle);
    out.program_angle = jj;
    const symbolic::MinimumValues& mv = a.grid.per_angle.at(jj);
    out.minimum = mv.minimum;
    out.lower_bound = mv.lower_bound;
    out.certified = mv.certified;
    out.witness_deg = mv.witness_degrees;
    out.highest_harmonic = symbolic::max_harmonic(a.problem.reg, c.angle);
    // A proved shortfall of the grid search with one value fewer of this angle and every
    // other at its cap (more values of those separate nothing more) proves that many values
    // of this angle never suffice: the counting bound of the grid section, for instance.
    out.lower_bound = std::max(out.lower_bound, grid_lower_bound(a.grid, jj));
    out.certified = out.minimum == out.lower_bound;
    // Equal spacing is studied for a continuous angle that goes round, not for a mounting.
    out.full_circle = full_circle(m_.angles[c.angle]);
    if (out.full_circle) {
      const Evaluator ev(a.problem, constants_);
      int kmax = 0;
      for (const auto& rule : equal_spacing_rules(a, ev, noise_))
        if (rule.angle == jj) {
          out.spacing.push_back({static_cast<int>(rule.count), rule.offset_deg, rule.full_rank});
          for (int h : rule.aliasing.harmonics) kmax = std::max(kmax, std::abs(h));
        }
      if (!out.spacing.empty()) out.highest_harmonic = kmax;
      const int any = 2 * out.highest_harmonic + 1;
      // Beyond the rules' table (it ends at 2K+1): every count separates everything.
      int last = out.spacing.empty() ? std::max(1, mv.lower_bound) - 1 : out.spacing.back().count;
      for (int n = last + 1; n <= std::max(any, c.counts.back()); ++n)
        for (int half = 0; half < 2; ++half) out.spacing.push_back({n, half ? 180.0 / n : 0.0, true});
    }
    const int any = 2 * out.highest_harmonic + 1;  // any this many distinct values separate
    auto spaced_works = [&](int n) {
      if (n >= any) return true;
      for (const auto& s : out.spacing)
        if (s.count == n && s.full_rank) return true;
      return false;
    };

    const int least = c.counts.front();
    if (c.sense == Claim::Sense::minimal) {
      // Contradicted when the witness needs fewer, or the proved bound more; between the
      // bound and the witness the minimum is not known.
      if (least == out.minimum && out.certified) {
        out.verdict = ClaimVerdict::confirmed;
        out.reason = ClaimReason::values_minimum;
      } else if (least > out.minimum || least < out.lower_bound) {
        out.verdict = ClaimVerdict::not_confirmed;
        out.reason = ClaimReason::values_not_minimal;
      } else {
        out.verdict = ClaimVerdict::undecided;
        out.reason = ClaimReason::values_minimum_unproved;
      }
      return;
    }
    if (least < out.lower_bound) {
      out.verdict = ClaimVerdict::not_confirmed;
      out.reason = ClaimReason::values_too_few;
    } else if (least < mv.minimum) {
      out.verdict = ClaimVerdict::undecided;
      out.reason = ClaimReason::values_minimum_unproved;
    } else if (least > mv.minimum) {
      out.verdict = ClaimVerdict::refined;
      out.reason = ClaimReason::values_fewer_suffice;
    } else if (!std::all_of(c.counts.begin(), c.counts.end(), spaced_works)) {
      out.verdict = ClaimVerdict::refined;
      out.reason = ClaimReason::values_chosen;
    } else {
      out.verdict = ClaimVerdict::confirmed;
      out.reason = ClaimReason::values_minimum;
    }
  }

  // Every way of writing n as a product of `k` counts, in lexicographic order.
  static void factorizations(std::size_t n, std::size_t k, std::vector<int>& prefix, std::vector<std::vector<int>>& out) {
    if (k == 1) {
      prefix.push_back(static_cast<int>(n));
      out.push_back(prefix);
      prefix.pop_back();
      return;
    }
    for (std::size_t d = 1; d <= n; ++d)
      if (n % d == 0) {
        prefix.push_back(static_cast<int>(d));
        factorizations(n / d, k - 1, prefix, out);
        prefix.pop_back();
      }
  }

  void program(const Claim& c, ClaimCheck& out) {
    const Analysis& a = at(c.at);
    fixed_of(a, out);
    const symbolic::GridConditions& g = a.grid;
    out.continuum_rank = a.identifiability.rank;
    if (!g.minimal.empty()) {
      out.minimal_grid = g.minimal.front().sizes;
      out.minimal_positions = g.minimal.front().positions;
      out.minimal_proved = g.minimal.front().proved_minimal;
    }
    const std::size_t k = a.problem.program.size();
    std::vector<std::vector<int>> sizes;
    if (k > 0) {
      std::vector<int> prefix;
      factorizations(c.positions, k, prefix, sizes);
    }
    // A size identifies when, with each count capped at 2K_j+1 (more values separate
    // nothing more), it is at least a minimal grid's in every angle.
    auto identifies = [&](const std::vector<int>& s) {
      for (const auto& mg : g.minimal) {
        bool above = true;
        for (std::size_t jj = 0; jj < k; ++jj) {
          const int cap = jj < g.caps.size() ? g.caps[jj] : s[jj];
          above = above && std::min(s[jj], cap) >= mg.sizes[jj];
        }
        if (above) return true;
      }
      return false;
    };
    std::size_t tried = 0;
    bool any_spaced = false;
    // A discrete angle takes no more values than it has: such a size has fewer positions.
    auto possible = [&](const std::vector<int>& s) {
      for (std::size_t jj = 0; jj < k; ++jj) {
        const symbolic::Angle& angle = m_.angles[a.problem.program[jj]];
        if (angle.discrete() && static_cast<std::size_t>(s[jj]) > angle.values_deg.size()) return false;
      }
      return true;
    };
    for (const auto& s : sizes) {
      if (!possible(s)) continue;
      if (!identifies(s)) {
        ++out.short_sizes;
        continue;
      }
      GridFinding f;
      f.sizes = s;
      for (unsigned mask = 0; mask < (1u << k) && tried < kMaxSpacedGrids; ++mask) {
        GridFinding::Spaced sp;
        std::vector<std::vector<double>> values(k);
        bool valid = true;
        for (std::size_t jj = 0; jj < k; ++jj) {
          const symbolic::Angle& angle = m_.angles[a.problem.program[jj]];
          const bool half = (mask >> jj) & 1u;
          // From half a step only where a continuous angle goes round, and only where it
          // differs; a discrete angle takes n of its own values, spread over their list.
          if (half && (!full_circle(angle) || s[jj] == 1)) valid = false;
          sp.offsets_deg.push_back(half ? 180.0 / s[jj] : 0.0);
          values[jj] = equally_spaced_values(angle, static_cast<std::size_t>(s[jj]), half);
        }
        if (!valid) continue;
        ++tried;
        Program prog;
        for (std::size_t j : a.problem.program) prog.angles.push_back(m_.angles[j].name);
        std::vector<std::size_t> idx(k, 0);
        for (;;) {
          ProgramRow row;
          for (std::size_t jj = 0; jj < k; ++jj) row.angles_deg.push_back(values[jj][idx[jj]]);
          prog.rows.push_back(row);
          std::size_t jj = k;
          while (jj > 0 && ++idx[jj - 1] == values[jj - 1].size()) idx[--jj] = 0;
          if (jj == 0) break;
        }
        const Verification v = verify_program(a, prog, constants_);
        sp.rank = v.rank;
        sp.identifies = v.rank == v.continuum_rank;
        if (sp.identifies) sp.condition = v.svd.condition_number;
        any_spaced = any_spaced || sp.identifies;
        f.spaced.push_back(std::move(sp));
      }
      out.grids.push_back(std::move(f));
    }
    if (out.grids.empty()) {
      out.verdict = ClaimVerdict::not_confirmed;
      out.reason = ClaimReason::program_no_grid;
    } else if (any_spaced) {
      out.verdict = ClaimVerdict::confirmed;
      out.reason = ClaimReason::program_equal_grid;
    } else {
      out.verdict = ClaimVerdict::refined;
      out.reason = ClaimReason::program_chosen_values;
    }
  }
};

}  // namespace

ClaimChecks check_claims(const symbolic::Analysis& a, const std::map<std::string, double>& constants,
                         unsigned seed) {
  ClaimChecks out;
  ClaimChecker checker(a, constants, seed);
  for (std::size_t i = 0; i < a.model->claims.size(); ++i) out.checks.push_back(checker.check(i));
  return out;
}

AnalysisConfirmation confirm_analysis(const symbolic::Analysis& a, const std::map<std::string, double>& set,
                                      unsigned seed, bool checks) {
  AnalysisConfirmation out;
  if (checks) {
    try {
      out.checks = check_analysis(a, a.model->constant_values(set), seed);
    } catch (const InputError& e) {
      out.checks_skipped = std::string("not checked numerically: ") + e.what();
    }
  }
  if (!a.model->claims.empty()) {
    try {
      out.claims = check_claims(a, a.model->constant_values(set), seed);
    } catch (const InputError& e) {
      out.claims_skipped = std::string("claims not checked: ") + e.what();
    }
  }
  return out;
}

}  // namespace harmonid::numeric
