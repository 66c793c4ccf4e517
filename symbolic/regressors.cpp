#include "symbolic/regressors.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "symbolic/canonical.h"
#include "symbolic/printing.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {


class Splitter {
 public:
  Splitter(const Model& m, const Channel& ch) : model_(m), channel_(ch) {
    for (std::size_t i = 0; i < m.parameters.size(); ++i)
      index_.emplace(m.parameters[i].symbol, static_cast<int>(i));
  }

  // Adds one expanded term to the regressors or to the known term. A factor that holds a
  // parameter other than as itself (a^2, sin(a)) is named with that parameter; a product of
  // parameters with the lowest-indexed one. Either way the first in canonical order, not in
  // GiNaC's order of the factors.
  void term(const ex& t, std::vector<ex>& coef, ex& known) {
    int found = -1;
    ex rest = 1;
    GiNaC::exvector bare, other;
    const bool is_mul = GiNaC::is_a<GiNaC::mul>(t);
    const std::size_t n = is_mul ? t.nops() : 1;
    for (std::size_t i = 0; i < n; ++i) {
      const ex f = is_mul ? t.op(i) : t;
      const int p = parameter_index(f);
      if (p >= 0) {
        bare.push_back(f);
        found = p;
      } else if (has_parameter(f)) {
        other.push_back(f);
      } else {
        rest *= f;
      }
    }
    if (!other.empty()) {
      const ex f = *std::min_element(other.begin(), other.end(), [this](const ex& a, const ex& b) {
        const int pa = first_parameter(a), pb = first_parameter(b);
        return pa != pb ? pa < pb : canonical_compare(a, b) < 0;
      });
      nonlinear(first_parameter(f), f);
    }
    if (bare.size() > 1) {
      int lowest = parameter_index(bare.front());
      for (const ex& f : bare) lowest = std::min(lowest, parameter_index(f));
      nonlinear(lowest, GiNaC::mul(bare));
    }
    if (found < 0)
      known += t;
    else
      coef[found] += rest;
  }

  [[noreturn]] void nonlinear(int p, const ex& offending) const {
    throw InputError(place(), model_.parameters[p].name + " enters non-linearly: " +
                                  to_model_syntax(offending));
  }

  Place place() const {
    return Place{model_.file, "measurements." + channel_.name, channel_.line, channel_.column};
  }

 private:
  const Model& model_;
  const Channel& channel_;
  // Symbol -> parameter index: one lookup per factor, where testing every parameter made
  // a model's cost grow with channels x parameters.
  std::map<ex, int, GiNaC::ex_is_less> index_;

  int parameter_index(const ex& f) const {
    if (!GiNaC::is_a<GiNaC::symbol>(f)) return -1;
    const auto it = index_.find(f);
    return it == index_.end() ? -1 : it->second;
  }
  bool has_parameter(const ex& f) const { return first_parameter(f) >= 0; }
  // The lowest index of a parameter anywhere in f (function arguments included), or -1.
  int first_parameter(const ex& f) const {
    int best = parameter_index(f);
    for (std::size_t i = 0; i < f.nops(); ++i) {
      const int p = first_parameter(f.op(i));
      if (p >= 0 && (best < 0 || p < best)) best = p;
    }
    return best;
  }
};

std::string count_text(double n) {
  return n < 1e15 ? std::to_string(static_cast<long long>(n)) : std::string("more than 10^15");
}

// Upper bounds on what multiplying an expression out produces, computed without doing it:
// the number of terms (a sum of m terms to the n-th power has at most C(n+m-1, n)) and, per
// angle, the largest harmonic its normal form can reach (degrees add under products and
// multiply under powers). Memoized, since definitions share subexpressions: the tree of a
// channel can be exponentially larger than the graph GiNaC stores.
class SizeBound {
 public:
  struct Size {
    double terms = 1;
    std::vector<double> degree;  // per angle
  };

  explicit SizeBound(const std::vector<ex>& angles) : angles_(angles) {}

  const Size& of(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    Size s;
    s.degree.assign(angles_.size(), 0);
    if (GiNaC::is_a<GiNaC::add>(e)) {
      s.terms = 0;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        const Size& o = of(e.op(i));
        s.terms += o.terms;
        for (std::size_t j = 0; j < angles_.size(); ++j)
          s.degree[j] = std::max(s.degree[j], o.degree[j]);
      }
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) {
        const Size& o = of(e.op(i));
        s.terms *= o.terms;
        for (std::size_t j = 0; j < angles_.size(); ++j) s.degree[j] += o.degree[j];
      }
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
      const Size b = of(e.op(0));
      const ex& expo = e.op(1);
      if (GiNaC::is_a<GiNaC::numeric>(expo) &&
          GiNaC::ex_to<GiNaC::numeric>(expo).is_pos_integer()) {
        const double n = GiNaC::ex_to<GiNaC::numeric>(expo).to_double();
        s.terms = b.terms <= 1 ? 1
                               : std::exp(std::lgamma(n + b.terms) - std::lgamma(n + 1) -
                                          std::lgamma(b.terms));
        for (std::size_t j = 0; j < angles_.size(); ++j) s.degree[j] = n * b.degree[j];
      } else {  // not multiplied out; the normal form rejects it if it depends on an angle
        inner_ = std::max(inner_, b.terms);
      }
    } else if (GiNaC::is_a<GiNaC::function>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) {
        inner_ = std::max(inner_, of(e.op(i)).terms);
        for (std::size_t j = 0; j < angles_.size(); ++j)
          s.degree[j] += frequency(e.op(i), angles_[j]);
      }
    }
    return memo_.emplace(e, std::move(s)).first->second;
  }

  /// The largest number of terms of an argument multiplied out inside a function or a
  /// negative power.
  double inner_terms() const { return inner_; }

 private:
  const std::vector<ex>& angles_;
  std::map<ex, Size, GiNaC::ex_is_less> memo_;
  double inner_ = 0;

  // |k| for an argument k*t + ... (summed over its terms); 0 when it is not of that form.
  static double frequency(const ex& arg, const ex& angle) {
    if (arg.is_equal(angle)) return 1;
    if (GiNaC::is_a<GiNaC::add>(arg)) {
      double f = 0;
      for (std::size_t i = 0; i < arg.nops(); ++i) f += frequency(arg.op(i), angle);
      return f;
    }
    if (GiNaC::is_a<GiNaC::mul>(arg) && arg.nops() == 2) {
      for (std::size_t i = 0; i < 2; ++i)
        if (arg.op(i).is_equal(angle) && GiNaC::is_a<GiNaC::numeric>(arg.op(1 - i)))
          return std::abs(GiNaC::ex_to<GiNaC::numeric>(arg.op(1 - i)).to_double());
    }
    return 0;
  }
};

}  // namespace

Regressors extract_regressors(const Model& model) { return extract_regressors(model, model.limits); }

Regressors extract_regressors(const Model& model, const Limits& limits) {
  Regressors out;
  for (const auto& a : model.angles) {
    out.angles.push_back(a.symbol);
    out.angle_names.push_back(a.name);
  }
  for (const auto& ch : model.channels) {
    Splitter split(model, ch);
    ChannelRegressors cr;
    cr.regressor.assign(model.parameters.size(), 0);
    cr.known = 0;
    {
      SizeBound bound(out.angles);
      const SizeBound::Size& size = bound.of(ch.expression);
      const double terms = std::max(size.terms, bound.inner_terms());
      if (!(terms <= static_cast<double>(limits.max_terms)))
        throw InputError(split.place(), "multiplied out, the measurement could have " +
                                            count_text(terms) + " terms, over the limit of " +
                                            std::to_string(limits.max_terms) + " (--max-terms)");
      for (std::size_t j = 0; j < out.angles.size(); ++j)
        if (!(size.degree[j] <= limits.max_harmonic))
          throw InputError(split.place(), "multiplied out, the measurement could reach harmonic " +
                                              count_text(size.degree[j]) + " of " +
                                              out.angle_names[j] + ", over the limit of " +
                                              std::to_string(limits.max_harmonic) +
                                              " (--max-harmonic)");
    }
    ex e;
    try {
      e = ch.expression.expand();
    } catch (const std::exception& err) {
      throw InputError(split.place(), std::string("cannot expand the measurement: ") + err.what());
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      try {
        for (std::size_t i = 0; i < e.nops(); ++i) split.term(e.op(i), cr.regressor, cr.known);
      } catch (const InputError&) {
        // The first offending term in canonical order, not in GiNaC's.
        std::vector<ex> scratch(model.parameters.size(), 0);
        ex known = 0;
        for (const ex& t : ordered_operands(e)) split.term(t, scratch, known);
        throw;
      }
    } else if (!e.is_zero()) {
      split.term(e, cr.regressor, cr.known);
    }
    for (std::size_t p = 0; p < model.parameters.size(); ++p) {
      if (cr.regressor[p].is_zero()) {  // most of them in a model of many channels
        cr.form.emplace_back();
        continue;
      }
      try {
        cr.form.push_back(to_trig_poly(cr.regressor[p], out.angles, out.angle_names, limits));
      } catch (const NotTrigonometric& err) {
        throw InputError(split.place(),
                         "the regressor of " + model.parameters[p].name + " " + err.what());
      }
    }
    try {
      cr.known_form = to_trig_poly(cr.known, out.angles, out.angle_names, limits);
    } catch (const NotTrigonometric& err) {
      throw InputError(split.place(), std::string("the known term ") + err.what());
    }
    out.channels.push_back(std::move(cr));
  }
  return out;
}

}  // namespace harmonid::symbolic
