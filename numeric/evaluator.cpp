#include "numeric/evaluator.h"
#include "numeric/numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "symbolic/canonical.h"
#include "symbolic/harmonics.h"
#include "symbolic/printing.h"

namespace harmonid::numeric {

using GiNaC::ex;

namespace {

// The rounding of an evaluated coefficient, in units of eps times its magnitude.
constexpr double kCoefficientRounding = 64;

// A coefficient at the constants' values. Symbolically 1/(K - 2) is fine; at K = 2 it is
// not a number, and that is the user's constants, not a fault of harmonid.
double to_double(const ex& e, const GiNaC::exmap& values, const std::string& file) {
  return value_at(e, values, file);
}

GiNaC::exmap constant_values(const symbolic::Problem& problem,
                             const std::map<std::string, double>& constants) {
  GiNaC::exmap values;
  for (const auto& c : problem.model->constants) {
    auto it = constants.find(c.name);
    if (it == constants.end())
      throw std::invalid_argument("no value for the constant " + c.name);
    values[c.symbol] = GiNaC::numeric(it->second);
  }
  return values;
}

std::map<std::size_t, symbolic::AngleValue> fixed_values(
    const symbolic::Problem& problem, const std::map<std::string, double>& free_fixed_deg) {
  // A fixed angle's value enters exactly (cos 90 deg is 0, not 6e-17), as in the symbolic
  // analysis, so that a regressor that vanishes there is exactly zero.
  std::map<std::size_t, symbolic::AngleValue> out;
  for (std::size_t j : problem.free_fixed) {
    const auto& a = problem.model->angles[j];
    auto it = free_fixed_deg.find(a.name);
    if (it == free_fixed_deg.end())
      throw std::invalid_argument("no value for the fixed angle " + a.name);
    out.emplace(j, symbolic::angle_value_degrees(it->second,
                                                 symbolic::max_harmonic(problem.reg, j)));
  }
  return out;
}

}  // namespace

Evaluator::Evaluator(const symbolic::Problem& problem, const std::map<std::string, double>& constants,
                     const std::map<std::string, double>& free_fixed_deg)
    : Evaluator(problem, constant_values(problem, constants), fixed_values(problem, free_fixed_deg)) {}

Evaluator::Evaluator(const symbolic::Problem& problem, const GiNaC::exmap& values,
                     const std::map<std::size_t, symbolic::AngleValue>& fixed)
    : channels_(problem.reg.channels.size()), parameters_(problem.parameter_count()) {
  symbolic::Problem p = problem;
  for (std::size_t j : problem.free_fixed) {
    auto it = fixed.find(j);
    if (it == fixed.end())
      throw std::invalid_argument("no value for the fixed angle " + p.model->angles[j].name);
    p = symbolic::with_fixed_value(p, j, it->second);
  }
  for (std::size_t j : p.program) {
    kmax_.push_back(symbolic::max_harmonic(p.reg, j));
    kmax_total_ += kmax_.back();
  }
  if (const auto d = p.model->discrete_angle()) {
    discrete_ = &p.model->angles[*d];
    discrete_index_ = static_cast<std::size_t>(
        std::find(p.program.begin(), p.program.end(), *d) - p.program.begin());
    for (const auto& ch : p.model->channels)
      copy_value_.push_back(ch.mounting ? std::optional<std::size_t>(ch.mounting->value) : std::nullopt);
  }
  for (std::size_t c = 0; c < channels_; ++c) {
    const auto& ch = p.reg.channels[c];
    for (std::size_t q = 0; q <= parameters_; ++q) {
      const symbolic::TrigPoly& form = q < parameters_ ? ch.form[q] : ch.known_form;
      for (const auto& [key, coef] : symbolic::fold(form, p.program, p.free_fixed, p.reg.angles)) {
        // A coefficient that cancels to rounding level (5*k - 1 at k = 0.2) is zero.
        const auto [v, mag] = value_and_magnitude(coef, values, p.model->file);
        if (!std::isfinite(v) || !std::isfinite(mag)) {
          throw InputError(Place{p.model->file, "constants", 0, 0},
                           "the coefficient " + symbolic::to_model_syntax(coef) +
                               " is too large for a double at the constants' values");
        }
        // The coefficient's own rounding follows its magnitude, not its value: a sum that
        // cancels to 1e-13 of its terms carries their rounding, not its own.
        if (std::fabs(v) > kCoefficientRounding * kEps * mag) {
          terms_.push_back({key, c, q, v, kCoefficientRounding * kEps * mag});
          cancellation_ = std::max(cancellation_, mag / std::fabs(v));
        }
      }
    }
  }
}

void Evaluator::tables(const Position& t, std::vector<std::vector<double>>& tab) const {
  // tab[j][2k] = cos(k t_j), tab[j][2k+1] = sin(k t_j), by the angle-addition recurrence.
  tab.resize(kmax_.size());
  for (std::size_t j = 0; j < kmax_.size(); ++j) {
    auto& row = tab[j];
    row.assign(2 * (kmax_[j] + 1), 0.0);
    const double c1 = std::cos(t[j]), s1 = std::sin(t[j]);
    row[0] = 1;
    row[1] = 0;
    for (int k = 1; k <= kmax_[j]; ++k) {
      row[2 * k] = row[2 * k - 2] * c1 - row[2 * k - 1] * s1;
      row[2 * k + 1] = row[2 * k - 1] * c1 + row[2 * k - 2] * s1;
    }
  }
}

void Evaluator::accumulate(const Position& t, Eigen::Ref<Eigen::MatrixXd> h,
                           Eigen::Ref<Eigen::VectorXd> u, Eigen::MatrixXd* bound,
                           Eigen::Index row) const {
  if (t.size() != kmax_.size()) throw std::invalid_argument("position has the wrong number of angles");
  std::vector<std::vector<double>> tab;
  tables(t, tab);
  // Each entry with a bound on its rounding: per term, the coefficient's own bound and the
  // rounding of the tables (the recurrence loses about eps per step) and of the sum, times
  // |c_K| (|prod phi| <= 1). An entry within its bound is zero (sin 180 deg is 1.2e-16 in
  // floating point, not a regressor).
  const double table = (16.0 + 8.0 * kmax_total_) * kEps;
  Eigen::MatrixXd mh = Eigen::MatrixXd::Zero(h.rows(), h.cols());
  for (const Term& term : terms_) {
    double v = term.coefficient;
    for (std::size_t j = 0; j < term.key.size(); ++j) {
      const int k = term.key[j];
      if (k > 0)
        v *= tab[j][2 * k];
      else if (k < 0)
        v *= tab[j][2 * (-k) + 1];
    }
    if (term.parameter < parameters_) {
      h(term.channel, term.parameter) += v;
      mh(term.channel, term.parameter) += table * std::fabs(term.coefficient) + term.bound;
    } else {
      u(term.channel) += v;
    }
  }
  for (Eigen::Index c = 0; c < h.rows(); ++c)
    for (Eigen::Index q = 0; q < h.cols(); ++q)
      if (std::fabs(h(c, q)) <= mh(c, q)) h(c, q) = 0;
  if (discrete_) {
    const auto at = discrete_->value_index(t[discrete_index_] * 180.0 / M_PI);
    for (std::size_t c = 0; c < copy_value_.size(); ++c) {
      if (!copy_value_[c] || (at && *at == *copy_value_[c])) continue;
      const auto r = static_cast<Eigen::Index>(c);
      h.row(r).setZero();
      mh.row(r).setZero();
      u(r) = 0;
    }
  }
  if (bound) bound->middleRows(row, h.rows()) = mh;
}

Eigen::MatrixXd Evaluator::regressors(const Position& t) const {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(channels_, parameters_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(channels_);
  accumulate(t, h, u);
  return h;
}

Eigen::VectorXd Evaluator::known(const Position& t) const {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(channels_, parameters_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(channels_);
  accumulate(t, h, u);
  return u;
}

Eigen::MatrixXd Evaluator::matrix(const std::vector<Position>& positions, Eigen::MatrixXd* bound) const {
  const auto rows = static_cast<Eigen::Index>(positions.size() * channels_);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(parameters_));
  if (bound) *bound = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(parameters_));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(channels_);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i * channels_);
    accumulate(positions[i], m.middleRows(row, static_cast<Eigen::Index>(channels_)), u, bound, row);
  }
  return m;
}

std::vector<Evaluator::Coefficient> Evaluator::coefficients() const {
  std::vector<Coefficient> out;
  out.reserve(terms_.size());
  for (const Term& t : terms_) out.push_back({t.key, t.channel, t.parameter, t.coefficient, t.bound});
  return out;
}

namespace {

[[noreturn]] void undefined_value(const ex& e, const std::string& file, const std::string& why) {
  throw InputError(Place{file, "constants", 0, 0},
                   "the coefficient " + symbolic::to_model_syntax(e) + " is " + why +
                       " at the constants' values");
}

// GiNaC's own substitution and evalf, for what the walk below does not know. It throws on a
// pole (and then leaks the expression it was building), so it is the last resort.
double by_ginac(const ex& e, const GiNaC::exmap& values, const std::string& file, const ex& whole) {
  ex v;
  try {
    v = GiNaC::evalf(e.subs(values));
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& err) {
    const std::string what = err.what();
    undefined_value(whole, file,
                    what.find("division by zero") != std::string::npos ? "undefined (division by zero)"
                                                                       : "undefined (" + what + ")");
  }
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    undefined_value(whole, file, "not a real number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

double walk(const ex& e, const GiNaC::exmap& values, const std::string& file, const ex& whole) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) undefined_value(whole, file, "not a real number");
    return n.to_double();
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto it = values.find(e);
    if (it == values.end() || !GiNaC::is_exactly_a<GiNaC::numeric>(it->second))
      return by_ginac(e, values, file, whole);
    return walk(it->second, values, file, whole);
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    std::vector<double> v(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) v[i] = walk(e.op(i), values, file, whole);
    return GiNaC::is_exactly_a<GiNaC::add>(e) ? symbolic::sum_in_order(std::move(v))
                                              : symbolic::product_in_order(std::move(v));
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    const double b = walk(e.op(0), values, file, whole);
    const double x = walk(e.op(1), values, file, whole);
    if (b == 0 && x < 0) undefined_value(whole, file, "undefined (division by zero)");
    if (b == 0 && x == 0) undefined_value(whole, file, "undefined (0^0)");
    const double v = std::pow(b, x);
    if (std::isnan(v)) undefined_value(whole, file, "not a real number");
    return v;
  }
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const double x = walk(e.op(0), values, file, whole);
    double v = NAN;
    if (name == "sin") v = std::sin(x);
    else if (name == "cos") v = std::cos(x);
    else if (name == "exp") v = std::exp(x);
    else if (name == "atan") v = std::atan(x);
    else if (name == "abs") v = std::fabs(x);
    else if (name == "tan" && std::cos(x) != 0) v = std::tan(x);
    else if (name == "log" && x > 0) v = std::log(x);
    else if ((name == "asin" || name == "acos") && std::fabs(x) <= 1) v = name == "asin" ? std::asin(x) : std::acos(x);
    else return by_ginac(e, values, file, whole);
    return v;
  }
  return by_ginac(e, values, file, whole);
}

}  // namespace

double value_at(const ex& e, const GiNaC::exmap& values, const std::string& file) {
  const double d = walk(e, values, file, e);
  if (!std::isfinite(d)) undefined_value(e, file, "too large for a double");
  return d;
}

// The value of e and its magnitude: the same expression with every sum replaced by the
// sum of the absolute values of its terms, which bounds the rounding error of the value.
std::pair<double, double> value_and_magnitude(const ex& e, const GiNaC::exmap& values,
                                              const std::string& file) {
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<double> v(e.nops()), m(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i)
      std::tie(v[i], m[i]) = value_and_magnitude(e.op(i), values, file);
    if (GiNaC::is_a<GiNaC::add>(e))
      return {symbolic::sum_in_order(std::move(v)), symbolic::sum_in_order(std::move(m))};
    return {symbolic::product_in_order(std::move(v)), symbolic::product_in_order(std::move(m))};
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer()) {
    const auto [vb, mb] = value_and_magnitude(e.op(0), values, file);
    const double n = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double();
    return {std::pow(vb, n), std::pow(mb, n)};
  }
  // sin and cos of an argument x carry the rounding of x: about eps (1 + |x|) absolutely
  // (cos(pi/2) is 6e-17 in doubles, not a coefficient).
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") {
      const auto [va, ma] = value_and_magnitude(e.op(0), values, file);
      const double v = to_double(e, values, file);
      return {v, std::max(std::fabs(v), 1 + std::fabs(ma))};
    }
  }
  const double v = to_double(e, values, file);
  return {v, std::fabs(v)};
}


bool vanishes(const ex& factor, const GiNaC::exmap& values) {
  const ex e = GiNaC::expand(factor);
  auto value = [&](const ex& x) {
    try {
      return value_at(x, values, "");
    } catch (const InputError&) {
      return static_cast<double>(NAN);
    }
  };
  std::vector<double> terms;
  if (GiNaC::is_a<GiNaC::add>(e))
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(std::fabs(value(e.op(i))));
  else
    terms.push_back(std::fabs(value(e)));
  const double magnitude = symbolic::sum_in_order(std::move(terms));
  return std::isfinite(magnitude) && std::fabs(value(e)) <= 1e-9 * magnitude;
}

std::vector<std::size_t> vanishing_conditions(const symbolic::Analysis& a,
                                              const std::map<std::string, double>& constants) {
  GiNaC::exmap values;
  for (const auto& c : a.model->constants) values[c.symbol] = GiNaC::numeric(constants.at(c.name));
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < a.identifiability.degenerate_when.size(); ++k)
    if (vanishes(a.identifiability.degenerate_when[k].factor, values)) out.push_back(k);
  return out;
}

}  // namespace harmonid::numeric
