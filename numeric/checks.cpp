#include "numeric/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "symbolic/printing.h"
#include "symbolic/random.h"

namespace harmonid::numeric {

using GiNaC::ex;
using symbolic::Analysis;
using symbolic::Problem;

bool NumericChecks::all_passed() const {
  for (const auto& c : checks)
    if (!c.passed && !c.undecided) return false;
  return true;
}

std::size_t NumericChecks::undecided() const {
  std::size_t n = 0;
  for (const auto& c : checks) n += c.undecided ? 1 : 0;
  return n;
}

namespace {

// The rational number a double stands for, exactly (GiNaC::numeric(double) is a float).
GiNaC::numeric exact_rational(double d) {
  if (d == 0 || !std::isfinite(d)) return GiNaC::numeric(0);
  int e = 0;
  const double m = std::frexp(d, &e);  // d = m 2^e, 0.5 <= |m| < 1
  const auto mantissa = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mantissa) * GiNaC::numeric(2).power(GiNaC::numeric(e - 53));
}

// The first root of `value` on [lo, lo + width]: the first of `steps` equal steps across
// which it changes sign (both ends finite), bisected until the midpoint is one of the ends.
template <class F>
std::optional<double> first_sign_change_root(F value, double lo, double width, int steps) {
  double a0 = lo, fa0 = value(a0);
  for (int i = 1; i <= steps; ++i) {
    const double b0 = lo + width * i / steps, fb0 = value(b0);
    if (std::isfinite(fa0) && std::isfinite(fb0) && (fa0 < 0) != (fb0 < 0)) {
      double a = a0, b = b0, fa = fa0;
      for (int it = 0; it < 200; ++it) {
        const double mid = a + (b - a) / 2;
        if (mid == a || mid == b) break;
        const double fm = value(mid);
        if ((fm < 0) == (fa < 0)) {
          a = mid;
          fa = fm;
        } else {
          b = mid;
        }
      }
      return a + (b - a) / 2;
    }
    a0 = b0;
    fa0 = fb0;
  }
  return std::nullopt;
}

// M^T M, over the non-zero entries of each row when they are few (a model of many channels
// with their own parameters): the cost of the rows' non-zeros squared, not of cols^2 rows.
Eigen::MatrixXd gram(const Eigen::MatrixXd& m) {
  const Eigen::Index nnz = (m.array() != 0).count();
  if (static_cast<double>(nnz) > 0.2 * static_cast<double>(m.size())) return m.transpose() * m;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(m.cols(), m.cols());
  std::vector<Eigen::Index> cols;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    cols.clear();
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m(i, j) != 0) cols.push_back(j);
    for (Eigen::Index a : cols)
      for (Eigen::Index b : cols) g(a, b) += m(i, a) * m(i, b);
  }
  return g;
}

// A symbolic result at the check's point; NaN (a failed check, not a skipped one) where it
// has no value there.
double evaluate(const ex& e, const GiNaC::exmap& values) {
  try {
    return value_at(e, values, "");
  } catch (const InputError&) {
    return NAN;
  }
}

class Checker {
 public:
  Checker(const Analysis& a, const std::map<std::string, double>& constants, unsigned seed)
      : a_(a), p_(a.problem), constants_(constants), model_constants_(constants), gen_(seed) {
    out_.constants = constants;
    out_.seed = seed;
    // The conclusions are generic in the constants. Where the model's own values make a
    // condition vanish (K = 1 on the factor K - 1), the rank there is lower: the first check
    // says so with its figures, and the others run at the values moved off the condition.
    on_condition_ = vanishing_conditions(a, constants);
    if (!on_condition_.empty()) {
      constants_ = moved_off(constants_, gen_);
      out_.constants = constants_;
    }
    for (std::size_t j : p_.free_fixed)  // exact as a rational number of degrees
      out_.fixed_angles[a.model->angles[j].name] = std::round(gen_.uniform(0.0, 360.0) * 1e4) / 1e4;
    for (const auto& c : a.model->constants) values_[c.symbol] = GiNaC::numeric(constants_.at(c.name));
    for (std::size_t j : p_.free_fixed)
      values_[a.model->angles[j].symbol] =
          GiNaC::numeric(radians(out_.fixed_angles.at(a.model->angles[j].name)));
  }

  NumericChecks run() {
    if (!on_condition_.empty()) at_model_constants();
    else off_special_point();
    const Evaluator ev(p_, constants_, out_.fixed_angles);
    Eigen::MatrixXd bound;
    const Eigen::MatrixXd m = ev.matrix(random_positions(positions_needed()), &bound);
    const RankResult rr = numeric_rank(m, bound);
    generic_rank(rr);
    null_space(m);
    combinations(m, rr);
    conditions();
    invariance();
    invariance_conditions();
    grid();
    gramian(ev);
    linearization();
    return std::move(out_);
  }

 private:
  const Analysis& a_;
  const Problem& p_;
  std::map<std::string, double> constants_;
  std::vector<std::size_t> on_condition_;  ///< conditions the model's constants satisfy
  std::map<std::string, double> model_constants_;
  Random gen_;
  NumericChecks out_;
  GiNaC::exmap values_;

  void linearization() {
    if (!a_.model->linearize) return;
    std::map<std::string, double> fixed = a_.options.fix;
    for (const auto& [n, v] : out_.fixed_angles) fixed[n] = v;
    out_.linearization = check_linearization(*a_.model, constants_, fixed, out_.seed);
    const auto& l = *out_.linearization;
    CheckFigures f;
    f.positions = l.derivative_points;
    f.difference = l.derivative_error;
    add(CheckKind::linearization, "linearization", l.derivatives_agree, std::move(f));
  }

  // n generic positions span the row functions of channel c once n >= their dimension, at
  // most the number of parameters whose regressor in c is non-zero; so n >= that number for
  // every channel gives the rank of the whole model (the sum of the channels' spaces). Four
  // times it keeps the matrix well conditioned; a bound by all the parameters would make
  // many independent channels cost (channels x parameters) rows.
  std::size_t positions_needed() const {
    std::size_t widest = 0;
    for (const auto& ch : p_.reg.channels) {
      std::size_t n = 0;
      for (const auto& f : ch.form)
        if (!f.terms.empty()) ++n;
      widest = std::max(widest, n);
    }
    // A position of a model with a discrete angle measures one copy of the channels:
    // as many positions per value as a continuous model needs.
    const auto d = p_.model->discrete_angle();
    const std::size_t copies = d ? p_.model->angles[*d].values_deg.size() : 1;
    return copies * std::max<std::size_t>(40, 4 * widest);
  }

  // The constants moved 1-2 % off `constants` (off a special point of them), in the map's order.
  static std::map<std::string, double> moved_off(std::map<std::string, double> constants, Random& gen) {
    for (auto& [name, v] : constants) {
      const double nudge = gen.uniform(0.01, 0.02);
      v = v == 0 ? nudge : v * (1 + nudge);
    }
    return constants;
  }

  // Random positions; a discrete angle takes its values in turn, so that every copy of the
  // channels is measured (the stacked regressor over all values is the model's).
  std::vector<Position> random_positions(std::size_t n) { return random_positions(n, gen_); }
  std::vector<Position> random_positions(std::size_t n, Random& gen) const {
    std::vector<Position> out(n, Position(p_.program.size()));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < p_.program.size(); ++j) {
        out[i][j] = gen.uniform(-M_PI, M_PI);
        const auto& a = p_.model->angles[p_.program[j]];
        if (a.discrete()) out[i][j] = radians(a.values_deg[i % a.values_deg.size()]);
      }
    return out;
  }

  void add(CheckKind kind, const std::string& name, bool ok, CheckFigures figures, bool undecided = false) {
    Check c;
    c.kind = kind;
    c.name = name;
    c.passed = ok;
    c.undecided = undecided;
    c.figures = std::move(figures);
    out_.checks.push_back(std::move(c));
  }

  // A rank comparison against the symbolic result: passed, or undecided when the singular
  // values leave the expected outcome possible, else failed.
  void add_rank(CheckKind kind, const std::string& name, bool ok, bool possible, const RankResult& rr,
                CheckFigures figures) {
    if (!ok && possible) figures.span = RankSpan{rr.tolerance, kRankGap, rr.rank_min, rr.rank_max};
    add(kind, name, ok, std::move(figures), !ok && possible);
  }
  void add_rank_equal(CheckKind kind, const std::string& name, const RankResult& rr, std::size_t expected,
                      CheckFigures figures) {
    add_rank(kind, name, rr.rank == expected, rr.rank_min <= expected && expected <= rr.rank_max, rr,
             std::move(figures));
  }

  // The figures of a rank against the symbolic one.
  static CheckFigures rank_figures(std::size_t rank, std::size_t symbolic) {
    CheckFigures f;
    f.rank = rank;
    f.symbolic = symbolic;
    return f;
  }

  RankResult grid_rank(const Evaluator& ev, const std::vector<std::vector<double>>& values) {
    Eigen::MatrixXd bound;
    const Eigen::MatrixXd m = grid_matrix(ev, values, &bound);
    return numeric_rank(m, bound);
  }

  RankResult rank_at(const Evaluator& ev, const std::vector<Position>& positions) const {
    Eigen::MatrixXd bound;
    const Eigen::MatrixXd m = ev.matrix(positions, &bound);
    return numeric_rank(m, bound);
  }

  std::string parameter_name(std::size_t q) const { return a_.model->parameters[q].name; }

  void generic_rank(const RankResult& rr) {
    const std::size_t r = a_.identifiability.rank;
    CheckFigures f = rank_figures(rr.rank, r);
    f.positions = positions_needed();
    f.sigma_ratio = rr.rank ? rr.kept(static_cast<Eigen::Index>(rr.rank) - 1) / rr.singular_values(0) : 0.0;
    add_rank_equal(CheckKind::generic_rank, "generic rank", rr, r, std::move(f));
    // A near-singular column (numeric/rank.h) neither confirms nor contradicts: within
    // rounding, it could be either.
    CheckFigures ids;
    for (std::size_t q = 0; q < p_.parameter_count(); ++q) {
      if (rr.near_singular_column[q]) {
        if (!a_.identifiability.identifiable[q]) ids.near_singular.push_back(parameter_name(q));
      } else if (rr.identifiable[q] != a_.identifiability.identifiable[q]) {
        ids.parameters.push_back(parameter_name(q));
      }
    }
    // Disagreeing parameters are the figure of a failed check; the near-singular ones then
    // add nothing.
    if (!ids.parameters.empty()) ids.near_singular.clear();
    const bool ok = ids.parameters.empty() && ids.near_singular.empty();
    const bool open = ids.parameters.empty() && !ids.near_singular.empty();
    add(CheckKind::identifiable_parameters, "identifiable parameters", ok, std::move(ids), open);
  }

  void null_space(const Eigen::MatrixXd& m) {
    double worst = 0;
    const double mnorm = m.norm();
    for (const auto& v : a_.identifiability.null_space) {
      // M v over the direction's few parameters, not all columns.
      Eigen::VectorXd mx = Eigen::VectorXd::Zero(m.rows());
      double x2 = 0;
      for (const auto& [q, c] : v.terms) {
        const double x = evaluate(c, values_);
        mx += x * m.col(static_cast<Eigen::Index>(q));
        x2 += x * x;
      }
      const double denom = mnorm * std::sqrt(x2);
      if (denom > 0) worst = std::max(worst, mx.norm() / denom);
    }
    CheckFigures f;
    f.count = a_.identifiability.null_space.size();
    f.residual = worst;
    add(CheckKind::null_space, "null space", worst < 1e-9, std::move(f));
  }

  void combinations(const Eigen::MatrixXd& m, const RankResult& r2) {
    if (a_.identifiability.combinations.empty()) return;
    // The numeric null directions are D V in the parameters' own units (D the column
    // scaling); an identifiable combination c is orthogonal to all of them.
    double worst = 0;
    const Eigen::VectorXd& scale = r2.scale;
    for (const auto& comb : a_.identifiability.combinations) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(p_.parameter_count());
      for (const auto& [q, coef] : comb.terms) c(q) = evaluate(coef, values_);
      for (Eigen::Index k = 0; k < r2.null_space.cols(); ++k) {
        Eigen::VectorXd v = scale.asDiagonal() * r2.null_space.col(k);
        worst = std::max(worst, std::fabs(c.dot(v)) / (c.norm() * v.norm()));
      }
    }
    CheckFigures f;
    f.count = a_.identifiability.combinations.size();
    f.residual = worst;
    add(CheckKind::combinations, "identifiable combinations", worst < 1e-8, std::move(f));
  }

  void conditions() {
    // The point on each condition is placed exactly: the constants as the exact rationals of
    // their doubles, each fixed angle at a rational point of the unit circle (rational
    // half-tangent u), and the solved value exact, so that the coefficients that vanish on
    // the condition are exactly 0 in the evaluator, not rounding residues it would count.
    GiNaC::exmap exact;
    for (const auto& c : a_.model->constants) exact[c.symbol] = exact_rational(constants_.at(c.name));
    std::map<std::size_t, ex> u_values;
    for (const auto& [j, u] : p_.half_tangent)
      u_values[j] = exact_rational(
          std::tan(radians(out_.fixed_angles.at(a_.model->angles[j].name)) / 2));
    // The tangents of the angles inside the coefficients: a constant's from its value, a
    // number's from the number (they are not free).
    const auto& atoms = p_.atoms.atoms();
    auto atom_tangents = [&](const GiNaC::exmap& consts) {
      GiNaC::exmap v;
      for (const auto& at : atoms) {
        if (at.constant) {
          const ex c = consts.at(a_.model->constants[*at.constant].symbol);
          v[at.tangent] = exact_rational(std::tan(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c)).to_double() /
                                                  (2.0 * at.divisor)));
        } else {
          v[at.tangent] = exact_rational(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(GiNaC::tan(at.angle / 2))).to_double());
        }
      }
      return v;
    };
    for (const auto& cond : a_.identifiability.degenerate_when) {
      const std::string factor_text = symbolic::to_model_syntax(cond.factor);
      const std::string name = "condition " + factor_text;
      CheckFigures figures;
      figures.subject = factor_text;
      const ex f = cond.field_factor;
      GiNaC::exmap consts = exact;
      std::map<std::size_t, ex> us = u_values;
      std::map<std::size_t, symbolic::AngleValue> special;  // fixed angles placed otherwise
      std::map<std::size_t, ex> atom_placed;  // constant-atom index -> its tangent's value
      auto at_point = [&](const ex& e, const ex& except) {
        GiNaC::exmap v = consts;
        for (const auto& [j, u] : p_.half_tangent) v[u] = us.at(j);
        for (const auto& [t, x] : atom_tangents(consts)) v[t] = x;
        for (const auto& [i, x] : atom_placed) v[atoms[i].tangent] = x;
        v.erase(except);
        return GiNaC::normal(e.subs(v));
      };
      auto rational = [](const ex& e) {
        return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
      };
      // A constant may take an exact real algebraic value (sqrt(2)/(1 - u) from
      // sin(A - pi/4)): the evaluator substitutes it exactly, as it does a rational one.
      auto real_number = [&rational](const ex& e) {
        if (rational(e)) return true;
        const ex v = GiNaC::evalf(e);
        return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real();
      };
      // An angle at 180 deg: its field factor is the tangent itself, which must not be
      // solved as u = 0.
      bool solved = false, inexact = false;
      if (cond.at_infinity) goto infinity;
      for (const auto& c : a_.model->constants) {
        if (!f.has(c.symbol) || f.degree(c.symbol) != 1) continue;
        const ex x0 = at_point(-f.coeff(c.symbol, 0) / f.coeff(c.symbol, 1), c.symbol);
        if (!real_number(x0)) continue;
        consts[c.symbol] = x0;
        solved = true;
        break;
      }
      if (!solved) {
        for (const auto& [j, u] : p_.half_tangent) {
          if (!f.has(u) || f.degree(u) != 1) continue;
          const ex u0 = at_point(-f.coeff(u, 0) / f.coeff(u, 1), u);
          if (!rational(u0)) continue;
          us[j] = u0;
          solved = true;
          break;
        }
      }
      if (!solved) {  // a constant under sin/cos: solve for its tangent, then the constant
        for (std::size_t i = 0; i < atoms.size() && !solved; ++i) {
          const ex& w = atoms[i].tangent;
          if (!atoms[i].constant || cond.at_infinity || !f.has(w) || f.degree(w) != 1) continue;
          const ex w0 = at_point(-f.coeff(w, 0) / f.coeff(w, 1), w);
          if (!rational(w0)) continue;
          const double c0 = 2.0 * atoms[i].divisor * std::atan(GiNaC::ex_to<GiNaC::numeric>(w0).to_double());
          consts[a_.model->constants[*atoms[i].constant].symbol] = exact_rational(c0);
          solved = true;
        }
      }
    infinity:
      if (!solved && cond.at_infinity) {  // an angle at 180 deg
        for (std::size_t j : p_.free_fixed)
          if (cond.field_factor.is_equal(p_.half_tangent.at(j))) {
            special[j] = symbolic::angle_value_degrees(180, symbolic::max_harmonic(p_.reg, j));
            solved = true;
          }
        for (const auto& at : atoms)
          if (at.constant && cond.field_factor.is_equal(at.tangent)) {
            consts[a_.model->constants[*at.constant].symbol] = GiNaC::Pi * at.divisor;
            solved = true;
          }
      }
      // The bisections hold the other variables at their values, where the condition may
      // have no real point (-K^2 cos A - K - 1 has none in K for cos A > 1/4): then the free
      // fixed angles move to other values, up to 8 times, before the point counts as unplaced.
      for (int attempt = 0; attempt < 9 && !solved; ++attempt) {
        if (attempt > 0)
          for (auto& [j, u] : us) u = exact_rational(std::tan((-M_PI + 2 * M_PI * (attempt - 0.5) / 8) / 2));
        if (!solved) {
          // No variable enters linearly: a real root in one constant, the others at their
          // values, by a sign change and bisection (the coefficients that vanish there do so
          // to rounding, which the evaluator's rounding bound recognizes).
          for (const auto& c : a_.model->constants) {
            if (solved || !f.has(c.symbol)) continue;
            bool under_trig = false;
            for (const auto& at : atoms) under_trig = under_trig || (at.constant && a_.model->constants[*at.constant].symbol.is_equal(c.symbol));
            if (under_trig) continue;
            const ex g = at_point(f, c.symbol);
            auto value = [&](double x) {
              const ex v = GiNaC::evalf(g.subs(c.symbol == GiNaC::numeric(x)));
              return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
            };
            const double x0 = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(consts.at(c.symbol))).to_double();
            const double R = 10 * (1 + std::fabs(x0));
            if (const auto root = first_sign_change_root(value, -R, 2 * R, 4000)) {
              consts[c.symbol] = exact_rational(*root);
              solved = inexact = true;
            }
          }
        }
        // A half-angle tangent that enters f non-linearly (u^2 + 2u - 1: A = 45 deg, 225 deg):
        // a real root in the angle by bisection, the angle's cos and sin held unevaluated so
        // that the evaluator knows their rounding.
        auto angle_root = [&](const ex& g, const ex& var) -> std::optional<double> {
          auto value = [&](double th) {
            const ex v = GiNaC::evalf(g.subs(var == GiNaC::numeric(std::tan(th / 2))));
            return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
          };
          return first_sign_change_root(value, -M_PI + 1e-9, 2 * M_PI - 2e-9, 3600);
        };
        for (const auto& [j, u] : p_.half_tangent) {
          if (solved || !f.has(u)) continue;
          const auto th = angle_root(at_point(f, u), u);
          if (!th) continue;
          symbolic::AngleValue v;
          v.degrees = std::fmod(*th * 180 / M_PI + 360, 360);
          const int kmax = symbolic::max_harmonic(p_.reg, j);
          for (int k = 0; k <= kmax; ++k) {
            v.cos_k.push_back(GiNaC::cos(k * GiNaC::numeric(*th)).hold());
            v.sin_k.push_back(GiNaC::sin(k * GiNaC::numeric(*th)).hold());
          }
          special[j] = v;
          solved = inexact = true;
        }
        for (const auto& at : atoms) {
          if (solved || !at.constant || !f.has(at.tangent)) continue;
          const auto th = angle_root(at_point(f, at.tangent), at.tangent);
          if (!th) continue;
          consts[a_.model->constants[*at.constant].symbol] = exact_rational(*th * at.divisor);
          solved = inexact = true;
        }
      }
      if (!solved) {
        add(CheckKind::condition_unplaced, name, false, figures);
        continue;
      }
      std::map<std::size_t, symbolic::AngleValue> fixed = special;
      for (std::size_t j : p_.free_fixed) {
        if (fixed.count(j)) continue;
        const int kmax = symbolic::max_harmonic(p_.reg, j);
        fixed.emplace(j, us.count(j) ? symbolic::angle_value_half_tangent(
                                           GiNaC::ex_to<GiNaC::numeric>(us.at(j)), kmax)
                                     : symbolic::angle_value_degrees(
                                           out_.fixed_angles.at(a_.model->angles[j].name), kmax));
      }
      const Evaluator ev(p_, consts, fixed);
      const std::vector<Position> positions = random_positions(positions_needed());
      Eigen::MatrixXd bound;
      const Eigen::MatrixXd mat = ev.matrix(positions, &bound);
      if (inexact) {
        // A point found by bisection lies on the condition to rounding only: each column's
        // entries carry that error, up to 1e-10 of its norm at the generic values (the same
        // positions), on top of the evaluator's own bound.
        const Evaluator generic(p_, constants_, out_.fixed_angles);
        const Eigen::MatrixXd m0 = generic.matrix(positions);
        for (Eigen::Index j = 0; j < mat.cols(); ++j) bound.col(j).array() += 1e-10 * m0.col(j).norm();
      }
      const RankResult rr = numeric_rank(mat, bound);
      // The symbolic rank on the condition is generic in the constants that the condition
      // leaves free; the model's values may be a special point of them that lowers it further
      // (K = 1 in p1 (1 + K cos A) where cos A + 1 vanishes). Where the condition does not
      // involve the constants, values moved 1-2 % off the model's decide: the symbolic rank
      // there is a confirmation, and the lower rank at the model's values is said.
      bool in_constants = false;
      for (const auto& c : a_.model->constants) in_constants = in_constants || f.has(c.symbol);
      for (const auto& at : atoms) in_constants = in_constants || (at.constant && f.has(at.tangent));
      if (!inexact && !in_constants && rr.rank_max < cond.rank_when_zero) {
        Random probe(out_.seed * 0x9e3779b97f4a7c15ULL + 0x2545f4914f6cdd1dULL);
        const std::map<std::string, double> off = moved_off(constants_, probe);
        GiNaC::exmap moved;
        for (const auto& c : a_.model->constants) moved[c.symbol] = exact_rational(off.at(c.name));
        const Evaluator ev2(p_, moved, fixed);
        Eigen::MatrixXd bound2;
        const Eigen::MatrixXd mat2 = ev2.matrix(positions, &bound2);
        const RankResult rr2 = numeric_rank(mat2, bound2);
        if (rr2.rank == cond.rank_when_zero) {
          CheckFigures moved_figures = figures;
          moved_figures.rank = rr2.rank;
          moved_figures.symbolic = cond.rank_when_zero;
          moved_figures.generic = a_.identifiability.rank;
          moved_figures.constants = off;
          moved_figures.rank_at_model = rr.rank;
          add(CheckKind::condition_moved, name, true, std::move(moved_figures));
          continue;
        }
      }
      // At a point placed by bisection the figure is reported, not asserted: such a point is
      // on the condition only to rounding, and the exact decision is the symbolic one.
      figures.rank = rr.rank;
      figures.symbolic = cond.rank_when_zero;
      figures.generic = a_.identifiability.rank;
      if (inexact)
        add(CheckKind::condition_bisection, name, true, std::move(figures));
      else
        add_rank_equal(CheckKind::condition, name, rr, cond.rank_when_zero, std::move(figures));
    }
  }


  // The parameters of interest at an invariance point: those not identifiable there (the
  // check fails), else those near-singular (undecided), else the rank (passed).
  CheckFigures interest_figures(const RankResult& rr) const {
    CheckFigures f;
    for (std::size_t q = 0; q < p_.parameter_count(); ++q) {
      if (!a_.model->parameters[q].interest) continue;
      if (rr.near_singular_column[q]) f.near_singular.push_back(parameter_name(q));
      else if (!rr.identifiable[q]) f.parameters.push_back(parameter_name(q));
    }
    if (!f.parameters.empty()) f.near_singular.clear();
    if (f.parameters.empty() && f.near_singular.empty()) f.rank = rr.rank;
    return f;
  }
  void add_interest(CheckKind kind, const std::string& name, CheckFigures f) {
    const bool ok = f.parameters.empty() && f.near_singular.empty();
    const bool open = f.parameters.empty() && !f.near_singular.empty();
    add(kind, name, ok, std::move(f), open);
  }

  void invariance() {
    for (const auto& inv : a_.invariance) {
      const std::string angle = a_.model->angles[inv.angle].name;
      for (const auto& v : inv.values) {
        std::map<std::string, double> fixed = out_.fixed_angles;
        fixed[angle] = v.degrees;
        const Evaluator ev(p_, constants_, fixed);
        const RankResult rr = rank_at(ev, random_positions(positions_needed()));
        CheckFigures f = interest_figures(rr);
        f.subject = angle;
        f.degrees = v.degrees;
        add_interest(CheckKind::invariance, fmt::format("invariance {} = {:g}", angle, v.degrees), std::move(f));
      }
    }
  }

  // An invariance that depends on the constants: a point of f(A; k) = 0 placed exactly (the
  // angle at a rational half-tangent near its random value, one constant that enters f
  // linearly solved for), where every parameter of interest must be identifiable.
  void invariance_conditions() {
    for (const auto& inv : a_.invariance) {
      const std::size_t j = inv.angle;
      const std::string angle = a_.model->angles[j].name;
      for (const auto& ic : inv.conditions) {
        const std::string factor_text = symbolic::to_model_syntax(ic.factor);
        const std::string name = "invariance " + factor_text;
        const ex& f = ic.field_factor;
        GiNaC::exmap consts;
        for (const auto& c : a_.model->constants) consts[c.symbol] = exact_rational(constants_.at(c.name));
        const ex u = p_.half_tangent.at(j);
        const GiNaC::numeric u0 = exact_rational(std::tan(radians(out_.fixed_angles.at(angle)) / 2));
        GiNaC::exmap at = consts;
        at[u] = u0;
        for (const auto& [k, uk] : p_.half_tangent)
          if (k != j) at[uk] = exact_rational(std::tan(radians(out_.fixed_angles.at(a_.model->angles[k].name)) / 2));
        for (const auto& atom : p_.atoms.atoms())
          at[atom.tangent] = exact_rational(std::tan(
              atom.constant ? constants_.at(a_.model->constants[*atom.constant].name) / (2.0 * atom.divisor)
                            : GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(atom.angle / 2)).to_double()));
        bool placed = false;
        for (const auto& c : a_.model->constants) {
          if (!f.has(c.symbol) || f.degree(c.symbol) != 1) continue;
          bool under_trig = false;
          for (const auto& atom : p_.atoms.atoms()) under_trig = under_trig || (atom.constant && a_.model->constants[*atom.constant].name == c.name);
          if (under_trig) continue;
          GiNaC::exmap v = at;
          v.erase(c.symbol);
          const ex x0 = GiNaC::normal((-f.coeff(c.symbol, 0) / f.coeff(c.symbol, 1)).subs(v));
          if (!GiNaC::is_a<GiNaC::numeric>(x0) || !GiNaC::ex_to<GiNaC::numeric>(x0).is_rational()) continue;
          consts[c.symbol] = x0;
          placed = true;
          break;
        }
        if (!placed) {
          CheckFigures figures;
          figures.subject = factor_text;
          add(CheckKind::invariance_unplaced, name, true, std::move(figures));
          continue;
        }
        std::map<std::size_t, symbolic::AngleValue> fixed;
        for (std::size_t k : p_.free_fixed) {
          const int kmax = symbolic::max_harmonic(p_.reg, k);
          fixed.emplace(k, k == j ? symbolic::angle_value_half_tangent(u0, kmax)
                                  : symbolic::angle_value_degrees(out_.fixed_angles.at(a_.model->angles[k].name), kmax));
        }
        const Evaluator ev(p_, consts, fixed);
        const RankResult rr = rank_at(ev, random_positions(positions_needed()));
        CheckFigures figures = interest_figures(rr);
        figures.subject = factor_text;
        add_interest(CheckKind::invariance_condition, name, std::move(figures));
      }
    }
  }

  Eigen::MatrixXd grid_matrix(const Evaluator& ev, const std::vector<std::vector<double>>& values,
                              Eigen::MatrixXd* bound = nullptr) {
    std::vector<Position> positions;
    std::vector<std::size_t> idx(values.size(), 0);
    for (;;) {
      Position pos(values.size());
      for (std::size_t j = 0; j < values.size(); ++j) pos[j] = radians(values[j][idx[j]]);
      positions.push_back(pos);
      std::size_t j = 0;
      while (j < values.size() && ++idx[j] == values[j].size()) idx[j++] = 0;
      if (j == values.size()) break;
    }
    return ev.matrix(positions, bound);
  }

  // A witness grid's rank, into f's rank figures. The symbolic witness is generic in the
  // constants; the model's values may be a special point of that grid alone (t = 0, 180 deg
  // with 2 + K cos t at K = 2), whatever the rank over the continuum: then, where values moved
  // 1-2 % off the model's give the symbolic rank, that rank is the confirmation and the one at
  // the model's values is said.
  RankResult witness_rank(const Evaluator& ev, const std::vector<std::vector<double>>& values, std::size_t r,
                          CheckFigures& f) {
    const RankResult rr = grid_rank(ev, values);
    f = rank_figures(rr.rank, r);
    if (rr.rank >= r || a_.model->constants.empty()) return rr;
    Random probe(out_.seed * 0x2545f4914f6cdd1dULL + 0x9e3779b97f4a7c15ULL);
    const std::map<std::string, double> off = moved_off(constants_, probe);
    const Evaluator moved(p_, off, out_.fixed_angles);
    const RankResult rm = grid_rank(moved, values);
    if (rm.rank != r) return rr;
    f = rank_figures(rm.rank, r);
    f.constants = off;
    f.rank_at_model = rr.rank;
    return rm;
  }

  // Every minimal grid's witness has full rank; every size proved short has less at random
  // grids of it (any grid, if the proof holds).
  void minimal_grids(const Evaluator& ev) {
    const auto& g = a_.grid;
    const std::size_t r = a_.identifiability.rank;
    Random rnd(0x9e1d0000ULL + out_.seed);
    auto sizes_text = [](const std::vector<int>& n) {
      std::string s;
      for (int x : n) s += (s.empty() ? "" : "x") + std::to_string(x);
      return s;
    };
    std::vector<std::vector<int>> seen;
    for (const auto& mg : g.minimal) {
      CheckFigures f;
      const RankResult rr = witness_rank(ev, mg.witness, r, f);
      f.sizes = mg.sizes;
      f.condition_number = rr.condition_number;
      add_rank_equal(CheckKind::minimal_grid, "minimal grid " + sizes_text(mg.sizes), rr, r, std::move(f));
      for (const auto& sf : mg.smaller) {
        if (!sf.proved() || std::find(seen.begin(), seen.end(), sf.sizes) != seen.end()) continue;
        seen.push_back(sf.sizes);
        std::size_t most = 0, most_min = 0;
        const int grids = 4;
        for (int t = 0; t < grids; ++t) {
          std::vector<std::vector<double>> values(p_.program.size());
          for (std::size_t jj = 0; jj < p_.program.size(); ++jj) {
            const auto& angle = a_.model->angles[p_.program[jj]];
            const double span = std::min(360.0, angle.max_deg - angle.min_deg);
            if (angle.discrete()) {  // a random choice of that many of its values
              std::vector<double> pool = angle.values_deg;
              for (int i = 0; i < sf.sizes[jj] && !pool.empty(); ++i) {
                const auto k = static_cast<std::size_t>(rnd.uniform(0.0, static_cast<double>(pool.size())));
                const std::size_t at = std::min(k, pool.size() - 1);
                values[jj].push_back(pool[at]);
                pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(at));
              }
              continue;
            }
            for (int i = 0; i < sf.sizes[jj]; ++i) values[jj].push_back(angle.min_deg + rnd.uniform(0.0, span));
          }
          const RankResult rs = grid_rank(ev, values);
          most = std::max(most, rs.rank);
          most_min = std::max(most_min, rs.rank_min);
        }
        // A reading of full rank that rounding could explain (the smallest rank compatible
        // with the singular values is short) leaves the check undecided.
        CheckFigures sf_figures = rank_figures(most, r);
        sf_figures.sizes = sf.sizes;
        sf_figures.count = grids;
        add(CheckKind::short_grid, "short grid " + sizes_text(sf.sizes), most < r, std::move(sf_figures),
            most >= r && most_min < r);
      }
    }
  }

  void grid() {
    const auto& g = a_.grid;
    if (p_.program.empty()) return;
    const Evaluator ev(p_, constants_, out_.fixed_angles);
    minimal_grids(ev);
    if (!g.joint) return;
    CheckFigures f;
    const RankResult rr = witness_rank(ev, g.joint_witness, a_.identifiability.rank, f);
    for (const auto& v : g.joint_witness) f.sizes.push_back(static_cast<int>(v.size()));
    f.condition_number = rr.condition_number;
    add_rank_equal(CheckKind::grid_witness, "grid witness", rr, a_.identifiability.rank, std::move(f));
    for (std::size_t jj = 0; jj < p_.program.size(); ++jj) {
      if (!g.per_angle[jj].certified || g.joint_witness[jj].size() < 2) continue;
      auto fewer = g.joint_witness;
      fewer[jj].pop_back();
      const RankResult rf = grid_rank(ev, fewer);
      CheckFigures fm = rank_figures(rf.rank, a_.identifiability.rank);
      fm.subject = a_.model->angles[p_.program[jj]].name;
      fm.count = fewer[jj].size();
      fm.instead_of = g.joint_witness[jj].size();
      const std::string name = "grid minimum " + fm.subject;
      add_rank(CheckKind::grid_minimum, name, rf.rank < a_.identifiability.rank,
               rf.rank_min < a_.identifiability.rank, rf, std::move(fm));
    }
  }

  // The identifiable parameters can also change at special values of the constants where
  // the rank does not: a hidden direction turns away from a parameter (K = 1 in
  // p0 (1 + cos t) + p1 (1 + K cos t) + 2 p2 makes p2 identifiable, the rank staying 2).
  // The symbolic conclusions are generic. Where the model's values are such a point and
  // values moved 1-2 % off them agree with the symbolic result, this check says so with its
  // figures and the others run at the moved values; a disagreement there too is left to the
  // generic checks to report. Its draws are its own, so that the other checks' are the same
  // whether it runs or not.
  void off_special_point() {
    Random probe(out_.seed * 0x9e3779b97f4a7c15ULL + 0x5851f42d4c957f2dULL);
    const auto identifiable_at = [&](const std::map<std::string, double>& constants, RankResult& rr) {
      const Evaluator ev(p_, constants, out_.fixed_angles);
      rr = rank_at(ev, random_positions(positions_needed(), probe));
      std::vector<std::string> more, fewer;
      bool decided = rr.rank == a_.identifiability.rank;
      for (std::size_t q = 0; q < p_.parameter_count(); ++q) {
        if (rr.near_singular_column[q]) decided = false;
        else if (rr.identifiable[q] && !a_.identifiability.identifiable[q]) more.push_back(parameter_name(q));
        else if (!rr.identifiable[q] && a_.identifiability.identifiable[q]) fewer.push_back(parameter_name(q));
      }
      return std::make_tuple(decided, more, fewer);
    };
    RankResult at_model, moved_rr;
    const auto [decided, more, fewer] = identifiable_at(constants_, at_model);
    if (!decided || (more.empty() && fewer.empty())) return;
    const std::map<std::string, double> moved = moved_off(constants_, probe);
    const auto [decided2, more2, fewer2] = identifiable_at(moved, moved_rr);
    if (!decided2 || !more2.empty() || !fewer2.empty()) return;
    CheckFigures f;
    f.rank = at_model.rank;
    f.more = more;
    f.fewer = fewer;
    f.constants = moved;
    add(CheckKind::special_point, "constants at a special point", true, std::move(f));
    constants_ = moved;
    out_.constants = constants_;
    for (const auto& c : a_.model->constants) values_[c.symbol] = GiNaC::numeric(constants_.at(c.name));
  }

  void at_model_constants() {
    CheckFigures f;
    for (std::size_t k : on_condition_)
      f.factors.push_back(symbolic::to_model_syntax(a_.identifiability.degenerate_when[k].factor));
    const Evaluator ev(p_, model_constants_, out_.fixed_angles);
    const RankResult rr = rank_at(ev, random_positions(positions_needed()));
    f.rank = rr.rank;
    f.generic = a_.identifiability.rank;
    f.constants = constants_;  // moved_off changes every one
    add_rank(CheckKind::on_condition, "constants on a condition", rr.rank < a_.identifiability.rank,
             rr.rank_min < a_.identifiability.rank, rr, std::move(f));
  }

  void gramian(const Evaluator& ev) {
    // Equally spaced 2K+1 values per angle integrate products of degree 2K exactly.
    std::vector<std::vector<double>> values;
    std::size_t count = 1;
    // A discrete angle: each of its values once; the exact Gramian sums over the copies,
    // so the quadrature weight counts the continuous angles' values only.
    for (std::size_t j : p_.program) {
      if (a_.model->angles[j].discrete()) {
        values.push_back(a_.model->angles[j].values_deg);
        continue;
      }
      const int n = 2 * symbolic::max_harmonic(p_.reg, j) + 1;
      std::vector<double> v;
      for (int i = 0; i < n; ++i) v.push_back(360.0 * i / n);
      count *= v.size();
      values.push_back(v);
    }
    if (count > 200000) return;
    const std::size_t np = p_.parameter_count();
    // G = M^T M / count for the quadrature matrix M. Its rank is taken from M, whose singular
    // values are the square roots of G's eigenvalues: the rank test on G itself would need a
    // tolerance on squared quantities, and with hundreds of parameters rounding in G alone
    // passes n eps |G| (a 1000-parameter model read two spurious ranks that way).
    Eigen::MatrixXd bound;
    const Eigen::MatrixXd m = p_.program.empty() ? ev.matrix({Position{}}, &bound)
                                                 : grid_matrix(ev, values, &bound);
    const double weight = p_.program.empty() ? 1.0 : 1.0 / static_cast<double>(count);
    const Eigen::MatrixXd g_num = gram(m) * weight;
    Eigen::MatrixXd g_sym(np, np), g_mag(np, np);
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < np; ++j) {
        if (a_.gramian.matrix[i][j].is_zero()) {  // most of a model of many channels
          g_sym(i, j) = g_mag(i, j) = 0;
          continue;
        }
        try {
          std::tie(g_sym(i, j), g_mag(i, j)) = value_and_magnitude(a_.gramian.matrix[i][j], values_, "");
        } catch (const InputError&) {
          g_sym(i, j) = g_mag(i, j) = NAN;
        }
      }
    const double diff = (g_num - g_sym).norm() / std::max(1e-300, g_sym.norm());
    // The rank of G is that of M (rows sqrt(w_i) h(x_i), one weight), by numeric_rank: its
    // independent blocks (the channels' own parameters) each on their own.
    const RankResult rr = numeric_rank(m, bound);
    // Rounding in the evaluated coefficients bounds the agreement (1 - cos A near A = 0).
    // and so does rounding in the exact entries' own evaluation (1 - 2 cos A + cos^2 A).
    const double tol =
        1e-10 + 1024 * std::numeric_limits<double>::epsilon() *
                    (ev.cancellation() + g_mag.norm() / std::max(1e-300, g_sym.norm()));
    const bool exact_agree = a_.gramian.rank == a_.identifiability.rank;
    CheckFigures f;
    f.difference = diff;
    f.rank = rr.rank;
    f.exact = a_.gramian.rank;
    f.symbolic = a_.identifiability.rank;
    add_rank(CheckKind::gramian, "Gramian", diff < tol && exact_agree && rr.rank == a_.gramian.rank,
             diff < tol && exact_agree && rr.rank_min <= a_.gramian.rank && a_.gramian.rank <= rr.rank_max, rr,
             std::move(f));
  }
};

}  // namespace

NumericChecks check_analysis(const Analysis& a, const std::map<std::string, double>& constants,
                             unsigned seed) {
  Checker c(a, constants, seed);
  return c.run();
}

}  // namespace harmonid::numeric
