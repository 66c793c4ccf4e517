#include "symbolic/linearize.h"

#include <cmath>
#include <unordered_map>
#include <vector>

#include "symbolic/canonical.h"
#include "symbolic/printing.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {


const GiNaC::basic* key(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }

struct Jet {
  ex f0;
  std::map<std::size_t, ex> d;  ///< parameter index -> derivative at 0 (non-zero only)
};

class Linearizer {
 public:
  explicit Linearizer(const std::vector<ex>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i) index_[parameters[i]] = i;
  }

  const Jet& jet(const ex& e) {
    auto it = memo_.find(key(e));
    if (it != memo_.end()) return it->second.second;
    Jet j = compute(e);
    for (auto d = j.d.begin(); d != j.d.end();)
      d = d->second.is_zero() ? j.d.erase(d) : std::next(d);
    return memo_.emplace(key(e), std::make_pair(e, std::move(j))).first->second.second;
  }

 private:
  std::map<ex, std::size_t, GiNaC::ex_is_less> index_;
  // The ex is held so that the key stays valid.
  std::unordered_map<const GiNaC::basic*, std::pair<ex, Jet>> memo_;

  static void add_to(std::map<std::size_t, ex>& d, std::size_t p, const ex& v) {
    auto [it, fresh] = d.emplace(p, v);
    if (!fresh) it->second += v;
  }

  // Called while a NotLinearizable from an operand of `e` is handled: the error of the first
  // failing operand in canonical order instead, so that the message does not follow GiNaC's
  // order of the operands.
  [[noreturn]] void first_failure(const ex& e) {
    for (const ex& x : ordered_operands(e)) jet(x);
    throw;
  }

  Jet compute(const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = index_.find(e);
      if (it == index_.end()) return Jet{e, {}};
      return Jet{0, {{it->second, ex(1)}}};
    }
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e) || e.nops() == 0)
      return Jet{e, {}};
    if (GiNaC::is_a<GiNaC::add>(e)) {
      Jet out{0, {}};
      GiNaC::exvector f0;
      bool same = true;
      try {
        for (std::size_t i = 0; i < e.nops(); ++i) {
          const Jet& c = jet(e.op(i));
          same = same && c.d.empty() && c.f0.is_equal(e.op(i));
          f0.push_back(c.f0);
          for (const auto& [p, v] : c.d) add_to(out.d, p, v);
        }
      } catch (const NotLinearizable&) {
        first_failure(e);
      }
      out.f0 = same ? e : ex(GiNaC::add(f0)).expand();
      for (auto& [p, v] : out.d) v = v.expand();
      return out;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      const std::size_t n = e.nops();
      std::vector<const Jet*> c(n);
      bool same = true;
      try {
        for (std::size_t i = 0; i < n; ++i) {
          c[i] = &jet(e.op(i));
          same = same && c[i]->d.empty() && c[i]->f0.is_equal(e.op(i));
        }
      } catch (const NotLinearizable&) {
        first_failure(e);
      }
      if (same) return Jet{e, {}};
      // prefix[i] = f0_0 ... f0_{i-1}, suffix[i] = f0_i ... f0_{n-1}
      std::vector<ex> prefix(n + 1, ex(1)), suffix(n + 1, ex(1));
      for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] * c[i]->f0;
      for (std::size_t i = n; i-- > 0;) suffix[i] = c[i]->f0 * suffix[i + 1];
      Jet out{prefix[n].expand(), {}};
      for (std::size_t i = 0; i < n; ++i) {
        if (c[i]->d.empty()) continue;
        const ex others = prefix[i] * suffix[i + 1];
        if (others.is_zero()) continue;
        for (const auto& [p, v] : c[i]->d) add_to(out.d, p, others * v);
      }
      for (auto& [p, v] : out.d) v = v.expand();
      return out;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex& exponent = e.op(1);
      const Jet& x = jet(exponent);
      if (!x.d.empty())
        throw NotLinearizable("a parameter in an exponent: " + to_model_syntax(e), e);
      const Jet& b = jet(e.op(0));
      if (b.d.empty() && b.f0.is_equal(e.op(0))) return Jet{e, {}};
      if (b.f0.is_zero()) {
        if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
            GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer() &&
            GiNaC::ex_to<GiNaC::numeric>(exponent) >= 2)
          return Jet{0, {}};  // x^n, n >= 2: no first-order part
        throw NotLinearizable("not differentiable where the parameters are zero: " + to_model_syntax(e),
                              e);
      }
      Jet out{GiNaC::pow(b.f0, exponent).expand(), {}};
      const ex factor = (exponent * GiNaC::pow(b.f0, exponent - 1)).expand();
      for (const auto& [p, v] : b.d) out.d[p] = (factor * v).expand();
      return out;
    }
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
      const Jet& a = jet(e.op(0));
      if (a.d.empty() && a.f0.is_equal(e.op(0))) return Jet{e, {}};
      const unsigned serial = GiNaC::ex_to<GiNaC::function>(e).get_serial();
      const GiNaC::symbol t;
      ex derivative;
      try {
        derivative = GiNaC::function(serial, t).diff(t).subs(t == a.f0);
      } catch (const std::exception& err) {
        throw NotLinearizable("cannot differentiate " + to_model_syntax(e) + ": " + err.what(), e);
      }
      Jet out{GiNaC::function(serial, a.f0), {}};
      for (const auto& [p, v] : a.d) out.d[p] = (derivative * v).expand();
      return out;
    }
    // Anything else that holds a parameter cannot be expanded here.
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (!jet(e.op(i)).d.empty())
        throw NotLinearizable("cannot expand " + to_model_syntax(e) + " in the parameters", e);
    return Jet{e, {}};
  }
};

class Evaluator {
 public:
  explicit Evaluator(const SymbolValues& values) : values_(values) {}

  double value(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    auto it = memo_.find(key(e));
    if (it != memo_.end()) return it->second.second;
    const double v = compute(e);
    memo_.emplace(key(e), std::make_pair(e, v));
    return v;
  }

 private:
  const SymbolValues& values_;
  std::unordered_map<const GiNaC::basic*, std::pair<ex, double>> memo_;

  double compute(const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = values_.find(e);
      if (it == values_.end()) throw std::domain_error("no value for " + to_model_syntax(e));
      return it->second;
    }
    if (GiNaC::is_a<GiNaC::constant>(e))
      return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double();
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      std::vector<double> v(e.nops());
      for (std::size_t i = 0; i < e.nops(); ++i) v[i] = value(e.op(i));
      return GiNaC::is_a<GiNaC::add>(e) ? sum_in_order(std::move(v)) : product_in_order(std::move(v));
    }
    if (GiNaC::is_a<GiNaC::power>(e)) return std::pow(value(e.op(0)), value(e.op(1)));
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
      const double x = value(e.op(0));
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (name == "sin") return std::sin(x);
      if (name == "cos") return std::cos(x);
      if (name == "tan") return std::tan(x);
      if (name == "exp") return std::exp(x);
      if (name == "abs") return std::abs(x);
    }
    throw std::domain_error("cannot evaluate " + to_model_syntax(e) + " numerically");
  }
};

}  // namespace

ex Linearization::expression(const std::vector<ex>& parameters) const {
  GiNaC::exvector terms{known};
  for (std::size_t p = 0; p < coefficients.size() && p < parameters.size(); ++p)
    if (!coefficients[p].is_zero()) terms.push_back(coefficients[p] * parameters[p]);
  return GiNaC::add(terms);
}

Linearization linearize(const ex& e, const std::vector<ex>& parameters) {
  Linearizer lin(parameters);
  const Jet& j = lin.jet(e);
  Linearization out{j.f0.expand(), std::vector<ex>(parameters.size(), ex(0))};
  for (const auto& [p, v] : j.d) out.coefficients[p] = v;
  return out;
}

double evaluate_double(const ex& e, const SymbolValues& values) {
  Evaluator ev(values);
  return ev.value(e);
}

}  // namespace harmonid::symbolic
