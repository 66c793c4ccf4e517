#include "numeric/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "numeric/evaluator.h"
#include "numeric/rank.h"
#include "symbolic/random.h"
#include "symbolic/printing.h"

namespace harmonid::numeric {

using GiNaC::ex;
using symbolic::Analysis;
using symbolic::Problem;

bool NumericChecks::all_passed() const {
  for (const auto& c : checks)
    if (!c.passed) return false;
  return true;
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
      std::uniform_real_distribution<double> nudge(0.01, 0.02);
      for (auto& [name, v] : constants_) v = v == 0 ? nudge(gen_) : v * (1 + nudge(gen_));
      out_.constants = constants_;
    }
    std::uniform_real_distribution<double> deg(0.0, 360.0);
    for (std::size_t j : p_.free_fixed) out_.fixed_angles[a.model->angles[j].name] = deg(gen_);
    for (const auto& c : a.model->constants) values_[c.symbol] = GiNaC::numeric(constants_.at(c.name));
    for (std::size_t j : p_.free_fixed)
      values_[a.model->angles[j].symbol] =
          GiNaC::numeric(radians(out_.fixed_angles.at(a.model->angles[j].name)));
  }

  NumericChecks run() {
    if (!on_condition_.empty()) at_model_constants();
    const Evaluator ev(p_, constants_, out_.fixed_angles);
    const Eigen::MatrixXd m = ev.matrix(random_positions(positions_needed()));
    const RankResult rr = numeric_rank(m);
    generic_rank(rr);
    null_space(m);
    combinations(m, rr);
    conditions();
    invariance();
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
  std::mt19937 gen_;
  NumericChecks out_;
  GiNaC::exmap values_;

  void linearization() {
    if (!a_.model->linearize) return;
    std::map<std::string, double> fixed = a_.options.fix;
    for (const auto& [n, v] : out_.fixed_angles) fixed[n] = v;
    out_.linearization = check_linearization(*a_.model, constants_, fixed, out_.seed);
    const auto& l = *out_.linearization;
    add("linearization", l.derivatives_agree,
        fmt::format("regressors against central differences of the exact measurement at {} "
                    "positions: largest relative difference {:.2e}",
                    l.derivative_points, l.derivative_error));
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
    return std::max<std::size_t>(40, 4 * widest);
  }

  std::vector<Position> random_positions(std::size_t n) {
    std::uniform_real_distribution<double> ang(-M_PI, M_PI);
    std::vector<Position> out(n, Position(p_.program.size()));
    for (auto& pos : out)
      for (auto& t : pos) t = ang(gen_);
    return out;
  }

  void add(const std::string& name, bool ok, const std::string& detail) {
    out_.checks.push_back({name, ok, detail});
  }

  std::string parameter_name(std::size_t q) const { return a_.model->parameters[q].name; }

  void generic_rank(const RankResult& rr) {
    const std::size_t r = a_.identifiability.rank;
    add("generic rank", rr.rank == r,
        fmt::format("SVD rank {} of {} random positions (symbolic {}), sigma_min/sigma_max = {:.3g}",
                    rr.rank, positions_needed(), r,
                    rr.rank ? rr.singular_values(rr.rank - 1) / rr.singular_values(0) : 0.0));
    std::string differ;
    for (std::size_t q = 0; q < p_.parameter_count(); ++q)
      if (rr.identifiable[q] != a_.identifiability.identifiable[q])
        differ += (differ.empty() ? "" : ", ") + parameter_name(q);
    add("identifiable parameters", differ.empty(),
        differ.empty() ? "numeric and symbolic agree for every parameter"
                       : "they disagree for " + differ);
  }

  void null_space(const Eigen::MatrixXd& m) {
    double worst = 0;
    for (const auto& v : a_.identifiability.null_space) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(p_.parameter_count());
      for (const auto& [q, c] : v.terms) x(q) = evaluate(c, values_);
      const double denom = m.norm() * x.norm();
      if (denom > 0) worst = std::max(worst, (m * x).norm() / denom);
    }
    add("null space", worst < 1e-9,
        fmt::format("{} directions, max |M v|/(|M||v|) = {:.2g}", a_.identifiability.null_space.size(),
                    worst));
  }

  void combinations(const Eigen::MatrixXd& m, const RankResult& r2) {
    if (a_.identifiability.combinations.empty()) return;
    // The numeric null directions are D V in the parameters' own units (D the column
    // scaling); an identifiable combination c is orthogonal to all of them.
    double worst = 0;
    Eigen::VectorXd scale(m.cols());
    for (Eigen::Index j = 0; j < m.cols(); ++j) scale(j) = m.col(j).norm() > 0 ? 1 / m.col(j).norm() : 1;
    for (const auto& comb : a_.identifiability.combinations) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(p_.parameter_count());
      for (const auto& [q, coef] : comb.terms) c(q) = evaluate(coef, values_);
      for (Eigen::Index k = 0; k < r2.null_space.cols(); ++k) {
        Eigen::VectorXd v = scale.asDiagonal() * r2.null_space.col(k);
        worst = std::max(worst, std::fabs(c.dot(v)) / (c.norm() * v.norm()));
      }
    }
    add("identifiable combinations", worst < 1e-8,
        fmt::format("{} combinations, max |c.v|/(|c||v|) over numeric null directions = {:.2g}",
                    a_.identifiability.combinations.size(), worst));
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
    for (const auto& cond : a_.identifiability.degenerate_when) {
      const std::string name = "condition " + symbolic::to_model_syntax(cond.factor);
      const ex f = cond.field_factor;
      GiNaC::exmap consts = exact;
      std::map<std::size_t, ex> us = u_values;
      std::map<std::size_t, symbolic::AngleValue> special;  // fixed angles placed otherwise
      auto at_point = [&](const ex& e, const ex& except) {
        GiNaC::exmap v = consts;
        for (const auto& [j, u] : p_.half_tangent) v[u] = us.at(j);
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
      bool solved = false;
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
      if (!solved && cond.factor.is_equal(cond.field_factor)) {  // 1 + cos(A): A = 180
        for (std::size_t j : p_.free_fixed)
          if (cond.factor.has(a_.model->angles[j].symbol)) {
            special[j] = symbolic::angle_value_degrees(180, symbolic::max_harmonic(p_.reg, j));
            solved = true;
          }
      }
      if (!solved) {
        add(name, false, "could not place a numeric point on the condition");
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
      const RankResult rr = numeric_rank(ev.matrix(random_positions(positions_needed())));
      add(name, rr.rank == cond.rank_when_zero,
          fmt::format("rank {} where it vanishes (symbolic {}), generic {}", rr.rank,
                      cond.rank_when_zero, a_.identifiability.rank));
    }
  }


  void invariance() {
    for (const auto& inv : a_.invariance) {
      const std::string angle = a_.model->angles[inv.angle].name;
      for (const auto& v : inv.values) {
        std::map<std::string, double> fixed = out_.fixed_angles;
        fixed[angle] = v.degrees;
        const Evaluator ev(p_, constants_, fixed);
        const RankResult rr = numeric_rank(ev.matrix(random_positions(positions_needed())));
        std::string missing;
        for (std::size_t q = 0; q < p_.parameter_count(); ++q)
          if (a_.model->parameters[q].interest && !rr.identifiable[q])
            missing += (missing.empty() ? "" : ", ") + parameter_name(q);
        add(fmt::format("invariance {} = {:g}", angle, v.degrees), missing.empty(),
            missing.empty() ? fmt::format("every parameter of interest identifiable (rank {})", rr.rank)
                            : "not identifiable there: " + missing);
      }
    }
  }

  Eigen::MatrixXd grid_matrix(const Evaluator& ev, const std::vector<std::vector<double>>& values) {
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
    return ev.matrix(positions);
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
      const RankResult rr = numeric_rank(grid_matrix(ev, mg.witness));
      add("minimal grid " + sizes_text(mg.sizes), rr.rank == r,
          fmt::format("the {} witness grid has rank {} (symbolic {}), condition {:.3g}", sizes_text(mg.sizes),
                      rr.rank, r, rr.condition_number));
      for (const auto& sf : mg.smaller) {
        if (!sf.proved() || std::find(seen.begin(), seen.end(), sf.sizes) != seen.end()) continue;
        seen.push_back(sf.sizes);
        std::size_t most = 0;
        const int grids = 4;
        for (int t = 0; t < grids; ++t) {
          std::vector<std::vector<double>> values(p_.program.size());
          for (std::size_t jj = 0; jj < p_.program.size(); ++jj) {
            const auto& angle = a_.model->angles[p_.program[jj]];
            const double span = std::min(360.0, angle.max_deg - angle.min_deg);
            for (int i = 0; i < sf.sizes[jj]; ++i) values[jj].push_back(angle.min_deg + rnd.uniform(0.0, span));
          }
          most = std::max(most, numeric_rank(grid_matrix(ev, values)).rank);
        }
        add("short grid " + sizes_text(sf.sizes), most < r,
            fmt::format("random {} grids reach rank {} of {} at most ({} grids)", sizes_text(sf.sizes), most, r, grids));
      }
    }
  }

  void grid() {
    const auto& g = a_.grid;
    if (p_.program.empty()) return;
    const Evaluator ev(p_, constants_, out_.fixed_angles);
    minimal_grids(ev);
    if (!g.joint) return;
    const RankResult rr = numeric_rank(grid_matrix(ev, g.joint_witness));
    std::string sizes;
    for (const auto& v : g.joint_witness) sizes += (sizes.empty() ? "" : "x") + std::to_string(v.size());
    add("grid witness", rr.rank == a_.identifiability.rank,
        fmt::format("the {} witness grid has rank {} (symbolic {}), condition {:.3g}", sizes, rr.rank,
                    a_.identifiability.rank, rr.condition_number));
    for (std::size_t jj = 0; jj < p_.program.size(); ++jj) {
      if (!g.per_angle[jj].certified || g.joint_witness[jj].size() < 2) continue;
      auto fewer = g.joint_witness;
      fewer[jj].pop_back();
      const RankResult rf = numeric_rank(grid_matrix(ev, fewer));
      add("grid minimum " + a_.model->angles[p_.program[jj]].name,
          rf.rank < a_.identifiability.rank,
          fmt::format("with {} values instead of {}: rank {} < {}", fewer[jj].size(),
                      g.joint_witness[jj].size(), rf.rank, a_.identifiability.rank));
    }
  }

  void at_model_constants() {
    std::string factors;
    for (std::size_t k : on_condition_)
      factors += (factors.empty() ? "" : ", ") + symbolic::to_model_syntax(a_.identifiability.degenerate_when[k].factor);
    const Evaluator ev(p_, model_constants_, out_.fixed_angles);
    const RankResult rr = numeric_rank(ev.matrix(random_positions(positions_needed())));
    std::string moved;
    for (const auto& [name, v] : constants_)
      if (v != model_constants_.at(name)) moved += fmt::format("{}{} = {:.6g}", moved.empty() ? "" : ", ", name, v);
    add("constants on a condition", rr.rank < a_.identifiability.rank,
        fmt::format("the model's values make {} vanish: rank {} there (random positions), generic {}; "
                    "the other checks use {}",
                    factors, rr.rank, a_.identifiability.rank, moved));
  }

  void gramian(const Evaluator& ev) {
    // Equally spaced 2K+1 values per angle integrate products of degree 2K exactly.
    std::vector<std::vector<double>> values;
    std::size_t count = 1;
    for (std::size_t j : p_.program) {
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
    const Eigen::MatrixXd m =
        p_.program.empty() ? ev.regressors({}) : grid_matrix(ev, values);
    const double weight = p_.program.empty() ? 1.0 : 1.0 / static_cast<double>(count);
    const Eigen::MatrixXd g_num = m.transpose() * m * weight;
    Eigen::MatrixXd g_sym(np, np), g_mag(np, np);
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < np; ++j) {
        try {
          std::tie(g_sym(i, j), g_mag(i, j)) = value_and_magnitude(a_.gramian.matrix[i][j], values_, "");
        } catch (const InputError&) {
          g_sym(i, j) = g_mag(i, j) = NAN;
        }
      }
    const double diff = (g_num - g_sym).norm() / std::max(1e-300, g_sym.norm());
    const RankResult rr = numeric_rank(m);
    // Rounding in the evaluated coefficients bounds the agreement (1 - cos A near A = 0).
    // and so does rounding in the exact entries' own evaluation (1 - 2 cos A + cos^2 A).
    const double tol =
        1e-10 + 1024 * std::numeric_limits<double>::epsilon() *
                    (ev.cancellation() + g_mag.norm() / std::max(1e-300, g_sym.norm()));
    add("Gramian", diff < tol && rr.rank == a_.gramian.rank && a_.gramian.rank == a_.identifiability.rank,
        fmt::format("quadrature vs exact: relative difference {:.2g}; rank {} (exact {}, frequency separation {})",
                    diff, rr.rank, a_.gramian.rank, a_.identifiability.rank));
  }
};

}  // namespace

NumericChecks check_analysis(const Analysis& a, const std::map<std::string, double>& constants,
                             unsigned seed) {
  Checker c(a, constants, seed);
  return c.run();
}

}  // namespace harmonid::numeric
