#include "symbolic/harmonics.h"

#include "symbolic/canonical.h"
#include "symbolic/linear_algebra.h"
#include "symbolic/printing.h"

namespace harmonid::symbolic {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

int harmonic_rank(int h) { return h == 0 ? 0 : (h < 0 ? -2 * h - 1 : 2 * h); }

bool HarmonicKeyLess::operator()(const HarmonicKey& a, const HarmonicKey& b) const {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int ra = harmonic_rank(a[i]), rb = harmonic_rank(b[i]);
    if (ra != rb) return ra < rb;
  }
  return a.size() < b.size();
}

namespace {


// phi_a * phi_b as a list of (h, factor); the identities of the header.
struct Part {
  int h;
  int sign;  // +1 or -1, times 1/2 when `half`
  bool half;
};

// Normalizes cos(m t) / sin(m t) with m possibly <= 0 into (h, sign); sin(0) -> nothing.
bool normalize(bool is_cos, int m, int& h, int& sign) {
  if (is_cos) {
    h = m < 0 ? -m : m;
    sign = 1;
    return true;
  }
  if (m == 0) return false;
  h = m < 0 ? m : -m;  // sin(|m| t) has index -|m|
  sign = m < 0 ? -1 : 1;
  return true;
}

void product_1d(int a, int b, std::vector<Part>& out) {
  out.clear();
  if (a == 0) {
    out.push_back({b, 1, false});
    return;
  }
  if (b == 0) {
    out.push_back({a, 1, false});
    return;
  }
  const bool ca = a > 0, cb = b > 0;
  const int x = ca ? a : -a, y = cb ? b : -b;
  int h, s;
  auto push = [&](bool is_cos, int m, int sign) {
    if (normalize(is_cos, m, h, s)) out.push_back({h, sign * s, true});
  };
  if (ca && cb) {  // cos x cos y
    push(true, x - y, 1);
    push(true, x + y, 1);
  } else if (!ca && !cb) {  // sin x sin y
    push(true, x - y, 1);
    push(true, x + y, -1);
  } else if (!ca && cb) {  // sin x cos y
    push(false, x + y, 1);
    push(false, x - y, 1);
  } else {  // cos x sin y = (sin(x+y) - sin(x-y))/2
    push(false, x + y, 1);
    push(false, x - y, -1);
  }
}

class Builder {
 public:
  Builder(const std::vector<ex>& angles, const std::vector<std::string>& names,
          const Limits& limits)
      : angles_(angles), names_(names), limits_(limits) {}

  TrigPoly build(const ex& e) {
    if (!depends(e)) return constant(e);
    if (is_a<GiNaC::add>(e)) {
      TrigPoly sum;
      try {
        for (std::size_t i = 0; i < e.nops(); ++i) add_scaled(sum, build(e.op(i)), 1);
      } catch (const NotTrigonometric&) {
        first_failure(e);
      }
      return sum;
    }
    if (is_a<GiNaC::mul>(e)) {
      TrigPoly prod = constant(1);
      ex scalar = 1;
      try {
        for (std::size_t i = 0; i < e.nops(); ++i) {
          if (!depends(e.op(i))) {
            scalar *= e.op(i);
            continue;
          }
          prod = bounded(multiply(prod, build(e.op(i))), e);
        }
      } catch (const NotTrigonometric&) {
        first_failure(e);
      }
      for (auto& [k, c] : prod.terms) c = scalar * c;
      return prod;
    }
    if (is_a<GiNaC::power>(e)) {
      const ex& base = e.op(0);
      const ex& expo = e.op(1);
      if (is_a<GiNaC::symbol>(base)) throw not_trig(e);
      if (!is_a<GiNaC::numeric>(expo) || !ex_to<GiNaC::numeric>(expo).is_nonneg_integer())
        throw not_trig(e);
      const long n = ex_to<GiNaC::numeric>(expo).to_long();
      if (n > limits_.max_exponent)
        throw NotTrigonometric("has the power " + to_model_syntax(e) + ", which exceeds the limit of " +
                                   std::to_string(limits_.max_exponent) + " (--max-exponent)",
                               e);
      return bounded(power(build(base), n), e);
    }
    if (is_a<GiNaC::function>(e)) {
      const std::string fname = ex_to<GiNaC::function>(e).get_name();
      if (fname == "sin" || fname == "cos") return trig(fname == "cos", e);
      throw not_trig(e);
    }
    throw not_trig(e);
  }

 private:
  const std::vector<ex>& angles_;
  const std::vector<std::string>& names_;
  const Limits& limits_;

  // Called while a NotTrigonometric from an operand of `e` is handled: the error of the first
  // failing operand in canonical order instead (the one handled when the operands only fail
  // together), so that the message does not follow GiNaC's order of the operands.
  [[noreturn]] void first_failure(const ex& e) {
    for (const ex& x : ordered_operands(e))
      if (depends(x)) build(x);
    throw;
  }

  bool depends(const ex& e) const {
    for (const ex& a : angles_)
      if (e.has(a)) return true;
    return false;
  }
  std::string first_angle(const ex& e) const {
    for (std::size_t i = 0; i < angles_.size(); ++i)
      if (e.has(angles_[i])) return names_[i];
    return "?";
  }
  NotTrigonometric not_trig(const ex& e) const {
    return NotTrigonometric("depends on " + first_angle(e) + " not through sin/cos: " + to_model_syntax(e),
                            e);
  }

  // The normal form of one regressor is kept to max_terms harmonics.
  TrigPoly bounded(TrigPoly p, const ex& e) const {
    if (p.terms.size() > limits_.max_terms)
      throw NotTrigonometric("has more than " + std::to_string(limits_.max_terms) +
                                 " harmonics (--max-terms), in " + to_model_syntax(e),
                             e);
    return p;
  }

  TrigPoly constant(const ex& c) const {
    TrigPoly p;
    if (!c.is_zero()) p.terms[HarmonicKey(angles_.size(), 0)] = c;
    return p;
  }

  TrigPoly power(TrigPoly base, long n) const {
    TrigPoly result = constant(1);
    while (n > 0) {
      if (n & 1) result = multiply(result, base);
      n >>= 1;
      if (n > 0) base = multiply(base, base);
    }
    return result;
  }

  // sin or cos of sum_j k_j t_j + c.
  TrigPoly trig(bool is_cos, const ex& e) {
    const ex arg = e.op(0).expand();
    HarmonicKey k(angles_.size(), 0);
    ex rest = arg;
    for (std::size_t j = 0; j < angles_.size(); ++j) {
      if (!arg.has(angles_[j])) continue;
      const ex d = arg.diff(ex_to<GiNaC::symbol>(angles_[j]));
      if (depends(d))
        throw NotTrigonometric(
            "has sin/cos of an argument not linear in " + names_[j] + ": " + to_model_syntax(e), e);
      if (!is_a<GiNaC::numeric>(d))
        throw NotTrigonometric("has a frequency of " + names_[j] + " that is not a fixed integer: " +
                                   to_model_syntax(e),
                               e);
      const auto& n = ex_to<GiNaC::numeric>(d);
      if (!n.is_integer())
        throw NotTrigonometric("has a non-integer harmonic of " + names_[j] + ": " + to_model_syntax(e), e);
      if (GiNaC::abs(n) > limits_.max_harmonic)
        throw NotTrigonometric("has harmonic " + to_model_syntax(n) + " of " + names_[j] + " in " +
                                   to_model_syntax(e) + ", which exceeds the limit of " +
                                   std::to_string(limits_.max_harmonic) + " (--max-harmonic)",
                               e);
      k[j] = n.to_int();
      rest = rest - n * angles_[j];
    }
    rest = rest.expand();
    // C = cos(K.t), S = sin(K.t), built angle by angle.
    TrigPoly C = constant(1), S;
    for (std::size_t j = 0; j < angles_.size(); ++j) {
      if (k[j] == 0) continue;
      const int m = k[j] < 0 ? -k[j] : k[j];
      HarmonicKey kc(angles_.size(), 0), ks(angles_.size(), 0);
      kc[j] = m;
      ks[j] = -m;
      TrigPoly cj, sj;
      cj.terms[kc] = 1;
      sj.terms[ks] = k[j] < 0 ? -1 : 1;
      TrigPoly newC = multiply(C, cj);
      add_scaled(newC, multiply(S, sj), -1);
      TrigPoly newS = multiply(S, cj);
      add_scaled(newS, multiply(C, sj), 1);
      C = std::move(newC);
      S = std::move(newS);
    }
    const ex cr = GiNaC::cos(rest), sr = GiNaC::sin(rest);
    TrigPoly out;
    if (is_cos) {  // cos(x + c) = cos x cos c - sin x sin c
      add_scaled(out, C, cr);
      add_scaled(out, S, -sr);
    } else {  // sin(x + c) = sin x cos c + cos x sin c
      add_scaled(out, S, cr);
      add_scaled(out, C, sr);
    }
    canonicalize(out);
    return out;
  }
};

}  // namespace

TrigPoly multiply(const TrigPoly& a, const TrigPoly& b) {
  TrigPoly out;
  if (a.terms.empty() || b.terms.empty()) return out;
  const std::size_t n = a.terms.begin()->first.size();
  std::vector<std::vector<Part>> parts(n);
  std::vector<Part> scratch;
  HarmonicKey key(n);
  for (const auto& [ka, ca] : a.terms) {
    for (const auto& [kb, cb] : b.terms) {
      bool empty = false;
      for (std::size_t j = 0; j < n; ++j) {
        product_1d(ka[j], kb[j], parts[j]);
        if (parts[j].empty()) empty = true;
      }
      if (empty) continue;
      const ex c = ca * cb;
      // Walk the Cartesian product of the per-angle parts.
      std::vector<std::size_t> idx(n, 0);
      for (;;) {
        int sign = 1, halves = 0;
        for (std::size_t j = 0; j < n; ++j) {
          const Part& p = parts[j][idx[j]];
          key[j] = p.h;
          sign *= p.sign;
          halves += p.half ? 1 : 0;
        }
        ex term = c * GiNaC::numeric(sign, 1 << halves);
        auto it = out.terms.find(key);
        if (it == out.terms.end())
          out.terms.emplace(key, term);
        else
          it->second += term;
        std::size_t j = 0;
        while (j < n && ++idx[j] == parts[j].size()) idx[j++] = 0;
        if (j == n) break;
      }
    }
  }
  canonicalize(out);
  return out;
}

void add_scaled(TrigPoly& a, const TrigPoly& b, const ex& s) {
  if (s.is_zero()) return;
  for (const auto& [k, c] : b.terms) {
    auto it = a.terms.find(k);
    if (it == a.terms.end())
      a.terms.emplace(k, s * c);
    else
      it->second += s * c;
  }
  canonicalize(a);
}

void canonicalize(TrigPoly& p) {
  for (auto it = p.terms.begin(); it != p.terms.end();) {
    // Square roots over the primes (sqrt(6) as sqrt(2) sqrt(3)): the exact rank and the
    // identities of the coefficients see the relations among them.
    it->second = split_square_roots(it->second).expand();
    if (it->second.is_zero())
      it = p.terms.erase(it);
    else
      ++it;
  }
}

TrigPoly to_trig_poly(const ex& e, const std::vector<ex>& angles,
                      const std::vector<std::string>& angle_names, const Limits& limits) {
  Builder b(angles, angle_names, limits);
  TrigPoly p = b.build(e.expand());
  canonicalize(p);
  return p;
}

ex basis_function(int h, const ex& t) {
  if (h == 0) return 1;
  return h > 0 ? GiNaC::cos(h * t) : GiNaC::sin(-h * t);
}

ex basis_product(const HarmonicKey& key, const std::vector<ex>& angles) {
  ex r = 1;
  for (std::size_t j = 0; j < key.size(); ++j) r *= basis_function(key[j], angles[j]);
  return r;
}

TrigPoly derivative(const TrigPoly& p, std::size_t j) {
  TrigPoly out;
  for (const auto& [k, c] : p.terms) {
    const int h = k[j];
    if (h == 0) continue;
    HarmonicKey key = k;
    key[j] = -h;  // cos kt -> sin kt and back
    out.terms.emplace(key, -h * c);  // -k c for cos kt, +k c for sin kt (h = -k)
  }
  return out;
}

ex to_expression(const TrigPoly& p, const std::vector<ex>& angles) {
  GiNaC::exvector terms;
  for (const auto& [k, c] : p.terms) terms.push_back(c * basis_product(k, angles));
  return GiNaC::add(terms);
}

GiNaC::numeric mean_square(const HarmonicKey& key) {
  GiNaC::numeric w = 1;
  for (int h : key)
    if (h != 0) w /= 2;
  return w;
}

std::map<HarmonicKey, ex, HarmonicKeyLess> fold(const TrigPoly& p,
                                                const std::vector<std::size_t>& outer,
                                                const std::vector<std::size_t>& inner,
                                                const std::vector<ex>& angles) {
  std::map<HarmonicKey, ex, HarmonicKeyLess> out;
  for (const auto& [k, c] : p.terms) {
    HarmonicKey ko;
    for (std::size_t j : outer) ko.push_back(k[j]);
    ex f = c;
    for (std::size_t j : inner) f *= basis_function(k[j], angles[j]);
    auto it = out.find(ko);
    if (it == out.end())
      out.emplace(ko, f);
    else
      it->second += f;
  }
  for (auto it = out.begin(); it != out.end();) {
    it->second = it->second.expand();
    if (it->second.is_zero())
      it = out.erase(it);
    else
      ++it;
  }
  return out;
}

}  // namespace harmonid::symbolic
