#include "symbolic/printing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "symbolic/canonical.h"

namespace harmonid::symbolic {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

enum Prec { kSum = 1, kProduct = 2, kPower = 3, kAtom = 4 };

std::string number(const GiNaC::numeric& n) {
  if (n.is_rational()) {
    std::ostringstream os;
    os << n;
    return os.str();
  }
  if (n.is_real()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", n.to_double());
    return buf;
  }
  std::ostringstream os;
  os << n;
  return "(" + os.str() + ")";
}

std::string print(const ex& e, int& prec);

std::string wrap(const ex& e, int need) {
  int p;
  std::string s = print(e, p);
  return p < need ? "(" + s + ")" : s;
}

// b^x with a non-negative exponent, as it stands.
std::string power(const ex& b, const ex& x, int& prec) {
  if (is_a<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x) == GiNaC::numeric(1, 2)) {
    prec = kAtom;
    int p;
    return "sqrt(" + print(b, p) + ")";
  }
  prec = kPower;
  return wrap(b, kAtom) + "^" + wrap(x, kAtom);
}

// A factor of a product (its base already normalized).
std::string factor_text(const PrintedFactor& f) {
  if (f.exponent.is_equal(1)) return wrap(f.base, kPower);
  int p;
  const std::string s = power(f.base, f.exponent, p);
  return p < kPower ? "(" + s + ")" : s;
}

// A product as  [-][k*]a*b/(c*d)  with the rational coefficient split in two, the factors
// in canonical order.
std::string product(const ex& e, int& prec) {
  const ProductParts parts = product_parts(e);
  GiNaC::numeric coef = parts.coefficient;
  const std::vector<PrintedFactor>& num = parts.numerator;
  const std::vector<PrintedFactor>& den = parts.denominator;
  std::string s;
  const bool negative = coef.is_negative();
  if (negative) coef = -coef;
  const GiNaC::numeric cn = coef.is_rational() ? coef.numer() : coef;
  const GiNaC::numeric cd = coef.is_rational() ? coef.denom() : GiNaC::numeric(1);
  if (cn != 1 || num.empty()) s = number(cn);
  for (const PrintedFactor& f : num) s += (s.empty() ? "" : "*") + factor_text(f);
  std::string d;
  if (cd != 1) d = number(cd);
  for (const PrintedFactor& f : den) d += (d.empty() ? "" : "*") + factor_text(f);
  if (!d.empty()) {
    const bool many = (cd != 1 ? 1 : 0) + den.size() > 1;
    s += "/" + (many ? "(" + d + ")" : d);
  }
  prec = negative ? kSum : kProduct;
  return negative ? "-" + s : s;
}

std::string print(const ex& e, int& prec) {
  if (is_a<GiNaC::numeric>(e)) {
    const auto& n = ex_to<GiNaC::numeric>(e);
    prec = n.is_negative() || !n.is_integer() ? kSum : kAtom;
    if (!n.is_integer() && !n.is_negative()) prec = kProduct;
    return number(n);
  }
  if (is_a<GiNaC::symbol>(e)) {
    prec = kAtom;
    return ex_to<GiNaC::symbol>(e).get_name();
  }
  if (is_a<GiNaC::constant>(e)) {
    prec = kAtom;
    if (e.is_equal(GiNaC::Pi)) return "pi";
    std::ostringstream os;
    os << e;
    return os.str();
  }
  if (is_a<GiNaC::add>(e)) {
    const std::vector<ex> terms = sum_terms(e);
    std::string s;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      int p;
      std::string t = print(terms[i], p);
      if (i == 0)
        s = t;
      else if (!t.empty() && t[0] == '-')
        s += " - " + t.substr(1);
      else
        s += " + " + t;
    }
    prec = kSum;
    return s;
  }
  if (is_a<GiNaC::mul>(e)) return product(e, prec);
  if (is_a<GiNaC::power>(e)) {
    // 1/x and (a - b)^2 as products: a denominator, a sum made primitive.
    const ex& x = e.op(1);
    if (is_a<GiNaC::numeric>(x) && (ex_to<GiNaC::numeric>(x).is_negative() ||
                                    (ex_to<GiNaC::numeric>(x).is_integer() && is_a<GiNaC::add>(e.op(0)))))
      return product(e, prec);
    return power(e.op(0), e.op(1), prec);
  }
  if (is_a<GiNaC::function>(e)) {
    std::string s = ex_to<GiNaC::function>(e).get_name() + "(";
    for (std::size_t i = 0; i < e.nops(); ++i) {
      int p;
      s += (i ? ", " : "") + print(e.op(i), p);
    }
    prec = kAtom;
    return s + ")";
  }
  std::ostringstream os;
  os << e;
  prec = kSum;
  return os.str();
}

}  // namespace

std::string to_model_syntax(const ex& e) {
  int p;
  return print(e, p);
}

std::string harmonic_name(int h, const std::string& angle) {
  if (h == 0) return "1";
  const int k = std::abs(h);
  const std::string arg = k == 1 ? angle : std::to_string(k) + "*" + angle;
  return (h > 0 ? "cos(" : "sin(") + arg + ")";
}

std::string harmonic_term(const HarmonicKey& key, const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t j = 0; j < key.size(); ++j)
    if (key[j] != 0) s += (s.empty() ? "" : "*") + harmonic_name(key[j], names[j]);
  return s.empty() ? "1" : s;
}

}  // namespace harmonid::symbolic
