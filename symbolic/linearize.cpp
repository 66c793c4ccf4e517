#include "symbolic/linearize.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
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

CompiledExpression::CompiledExpression(const ex& e, const std::vector<ex>& symbols) {
  std::map<ex, std::size_t, GiNaC::ex_is_less> slot;
  for (std::size_t i = 0; i < symbols.size(); ++i) slot.emplace(symbols[i], i);
  // Keyed by the object, which the entry keeps alive: an operand GiNaC builds on the fly
  // (a sum's coefficient times its term) would otherwise free its address for another.
  std::unordered_map<const GiNaC::basic*, std::pair<ex, std::size_t>> memo;
  // The node of e, after those of its operands (post-order, each shared subexpression once).
  const std::function<std::size_t(const ex&)> node = [&](const ex& x) -> std::size_t {
    if (GiNaC::is_a<GiNaC::numeric>(x))
      return push(Node{Op::number, GiNaC::ex_to<GiNaC::numeric>(x).to_double(), 0, 0, 0});
    if (const auto it = memo.find(key(x)); it != memo.end()) return it->second.second;
    Node n{Op::number, 0, 0, 0, 0};
    if (GiNaC::is_a<GiNaC::symbol>(x)) {
      const auto it = slot.find(x);
      if (it == slot.end()) throw std::domain_error("no value for " + to_model_syntax(x));
      n = Node{Op::symbol, 0, it->second, 0, 0};
    } else if (GiNaC::is_a<GiNaC::constant>(x)) {
      n.value = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(x)).to_double();
    } else if (GiNaC::is_a<GiNaC::add>(x) || GiNaC::is_a<GiNaC::mul>(x) || GiNaC::is_a<GiNaC::power>(x)) {
      std::vector<std::size_t> ops;
      for (std::size_t i = 0; i < x.nops(); ++i) ops.push_back(node(x.op(i)));
      n.op = GiNaC::is_a<GiNaC::add>(x) ? Op::add : GiNaC::is_a<GiNaC::mul>(x) ? Op::mul : Op::power;
      n.first = operands_.size();
      n.count = ops.size();
      operands_.insert(operands_.end(), ops.begin(), ops.end());
      widest_ = std::max(widest_, ops.size());
    } else if (GiNaC::is_a<GiNaC::function>(x) && x.nops() == 1) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(x).get_name();
      const std::pair<const char*, Op> known[] = {
          {"sin", Op::sin}, {"cos", Op::cos}, {"tan", Op::tan}, {"exp", Op::exp}, {"abs", Op::abs}};
      bool found = false;
      for (const auto& [fname, op] : known)
        if (name == fname) n.op = op, found = true;
      if (!found) throw std::domain_error("cannot evaluate " + to_model_syntax(x) + " numerically");
      n.first = node(x.op(0));
    } else {
      throw std::domain_error("cannot evaluate " + to_model_syntax(x) + " numerically");
    }
    const std::size_t at = push(n);
    memo.emplace(key(x), std::make_pair(x, at));
    return at;
  };
  // The expression's own node is the last: a number or a memoized node met again is pushed
  // once more on top (a copy of its value) so that the result is always nodes_.back().
  const std::size_t top = node(e);
  if (top + 1 != nodes_.size()) push(Node{Op::copy, 0, 0, top, 0});
}

std::size_t CompiledExpression::push(const Node& n) {
  nodes_.push_back(n);
  return nodes_.size() - 1;
}

double CompiledExpression::operator()(const std::vector<double>& values) const {
  std::vector<double> v(nodes_.size());
  std::vector<double> scratch(widest_);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const auto gather = [&] {
      for (std::size_t k = 0; k < n.count; ++k) scratch[k] = v[operands_[n.first + k]];
      return scratch.data();
    };
    switch (n.op) {
      case Op::number: v[i] = n.value; break;
      case Op::symbol: v[i] = values[n.slot]; break;
      case Op::copy: v[i] = v[n.first]; break;
      case Op::add: v[i] = sum_in_order(gather(), n.count); break;
      case Op::mul: v[i] = product_in_order(gather(), n.count); break;
      case Op::power: v[i] = std::pow(v[operands_[n.first]], v[operands_[n.first + 1]]); break;
      case Op::sin: v[i] = std::sin(v[n.first]); break;
      case Op::cos: v[i] = std::cos(v[n.first]); break;
      case Op::tan: v[i] = std::tan(v[n.first]); break;
      case Op::exp: v[i] = std::exp(v[n.first]); break;
      case Op::abs: v[i] = std::abs(v[n.first]); break;
    }
  }
  return v.back();
}

double evaluate_double(const ex& e, const SymbolValues& values) {
  std::vector<ex> symbols;
  std::vector<double> numbers;
  for (const auto& [symbol, value] : values) {
    symbols.push_back(symbol);
    numbers.push_back(value);
  }
  return CompiledExpression(e, symbols)(numbers);
}

}  // namespace harmonid::symbolic
