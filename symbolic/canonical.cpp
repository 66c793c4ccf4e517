#include "symbolic/canonical.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <typeinfo>
#include <utility>

namespace harmonid::symbolic {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// A symbol's serial number: GiNaC numbers symbols in the order they are created and keeps
// the number protected; a pointer to the member, formed in a derived class, reads it.
struct SymbolSerial : GiNaC::symbol {
  static unsigned of(const GiNaC::symbol& s) { return s.*(&SymbolSerial::serial); }
};

enum Kind { kNumeric, kConstant, kSymbol, kFunction, kPower, kMul, kAdd, kOther };

Kind kind(const ex& e) {
  if (is_a<numeric>(e)) return kNumeric;
  if (is_a<GiNaC::constant>(e)) return kConstant;
  if (is_a<GiNaC::symbol>(e)) return kSymbol;
  if (is_a<GiNaC::function>(e)) return kFunction;
  if (is_a<GiNaC::power>(e)) return kPower;
  if (is_a<GiNaC::mul>(e)) return kMul;
  if (is_a<GiNaC::add>(e)) return kAdd;
  return kOther;
}

int sign_of(int c) { return (c > 0) - (c < 0); }

std::string printed(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

int compare_sequences(std::vector<ex> a, std::vector<ex> b, bool sort) {
  if (sort) {
    std::sort(a.begin(), a.end(), CanonicalLess());
    std::sort(b.begin(), b.end(), CanonicalLess());
  }
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (const int c = canonical_compare(a[i], b[i])) return c;
  return a.size() < b.size() ? -1 : a.size() > b.size() ? 1 : 0;
}

std::vector<ex> operands(const ex& e) {
  std::vector<ex> v;
  v.reserve(e.nops());
  for (std::size_t i = 0; i < e.nops(); ++i) v.push_back(e.op(i));
  return v;
}

// Where a factor goes in a printed product: numbers under roots, constants, symbols, sums,
// functions, the rest.
int factor_group(const ex& base) {
  switch (kind(base)) {
    case kNumeric: return 0;
    case kConstant: return 1;
    case kSymbol: return 2;
    case kAdd: return 3;
    case kFunction: return 4;
    default: return 5;
  }
}

struct Factor {
  ex base, exponent;
};

Factor split_power(const ex& f) {
  if (is_a<GiNaC::power>(f)) return {f.op(0), f.op(1)};
  return {f, 1};
}

int compare_factors(const Factor& a, const Factor& b) {
  const int ga = factor_group(a.base), gb = factor_group(b.base);
  if (ga != gb) return ga < gb ? -1 : 1;
  if (const int c = canonical_compare(a.base, b.base)) return c;
  return canonical_compare(a.exponent, b.exponent);
}

// A term of a sum as its numeric coefficient, its other factors (sorted) and its degree.
struct Term {
  ex term;
  numeric coefficient = 1;
  std::vector<Factor> factors;
  numeric degree = 0;
};

Term split_term(const ex& t) {
  Term out;
  out.term = t;
  const std::vector<ex> fs = is_a<GiNaC::mul>(t) ? operands(t) : std::vector<ex>{t};
  for (const ex& f : fs) {
    if (is_a<numeric>(f)) {
      out.coefficient *= ex_to<numeric>(f);
      continue;
    }
    Factor x = split_power(f);
    const int g = factor_group(x.base);
    if (g >= 2) {
      if (is_a<numeric>(x.exponent) && ex_to<numeric>(x.exponent).is_real())
        out.degree += ex_to<numeric>(x.exponent);
      else
        out.degree += 1;
    }
    out.factors.push_back(std::move(x));
  }
  std::sort(out.factors.begin(), out.factors.end(),
            [](const Factor& a, const Factor& b) { return compare_factors(a, b) < 0; });
  return out;
}

// The printed order of two terms: higher degree, then the earlier factors (a higher power of
// the same factor first, more factors first), then the smaller coefficient.
bool term_before(const Term& a, const Term& b) {
  if (a.degree != b.degree) return a.degree > b.degree;
  for (std::size_t i = 0; i < a.factors.size() && i < b.factors.size(); ++i) {
    const Factor& x = a.factors[i];
    const Factor& y = b.factors[i];
    const int gx = factor_group(x.base), gy = factor_group(y.base);
    if (gx != gy) return gx < gy;
    if (const int c = canonical_compare(x.base, y.base)) return c < 0;
    if (const int c = canonical_compare(x.exponent, y.exponent)) return c > 0;
  }
  if (a.factors.size() != b.factors.size()) return a.factors.size() > b.factors.size();
  if (const int c = a.coefficient.compare(b.coefficient)) return c < 0;
  return canonical_compare(a.term, b.term) < 0;
}

std::vector<Term> ordered_terms(const ex& e) {
  std::vector<Term> terms;
  if (is_a<GiNaC::add>(e))
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(split_term(e.op(i)));
  else
    terms.push_back(split_term(e));
  std::sort(terms.begin(), terms.end(), term_before);
  return terms;
}

bool negative(const numeric& c) { return c.is_real() && c.is_negative(); }

// A sum divided by its rational content, signed so that its first term in canonical order
// is positive: sum = content * primitive.
std::pair<numeric, ex> primitive(const ex& sum) {
  const std::vector<Term> terms = ordered_terms(sum);
  numeric g = 0, l = 1;
  bool rational = true;
  for (const Term& t : terms) {
    if (!t.coefficient.is_rational()) {
      rational = false;
      break;
    }
    g = GiNaC::gcd(g, t.coefficient.numer());
    l = GiNaC::lcm(l, t.coefficient.denom());
  }
  numeric content = rational && !g.is_zero() ? g / l : numeric(1);
  if (negative(terms.front().coefficient)) content = -content;
  if (content == 1) return {content, sum};
  return {content, sum * ex(content.inverse())};
}

}  // namespace

int canonical_compare(const ex& a, const ex& b) {
  if (a.is_equal(b)) return 0;
  const Kind ka = kind(a), kb = kind(b);
  if (ka != kb) return ka < kb ? -1 : 1;
  switch (ka) {
    case kNumeric:
      return sign_of(ex_to<numeric>(a).compare(ex_to<numeric>(b)));
    case kConstant:
      return sign_of(printed(a).compare(printed(b)));
    case kSymbol: {
      const unsigned sa = SymbolSerial::of(ex_to<GiNaC::symbol>(a));
      const unsigned sb = SymbolSerial::of(ex_to<GiNaC::symbol>(b));
      if (sa != sb) return sa < sb ? -1 : 1;
      return sign_of(ex_to<GiNaC::symbol>(a).get_name().compare(ex_to<GiNaC::symbol>(b).get_name()));
    }
    case kFunction: {
      const auto& fa = ex_to<GiNaC::function>(a);
      const auto& fb = ex_to<GiNaC::function>(b);
      if (const int c = sign_of(fa.get_name().compare(fb.get_name()))) return c;
      return compare_sequences(operands(a), operands(b), false);
    }
    case kPower:
      if (const int c = canonical_compare(a.op(0), b.op(0))) return c;
      return canonical_compare(a.op(1), b.op(1));
    case kMul:
    case kAdd:
      return compare_sequences(operands(a), operands(b), true);
    case kOther: {
      const GiNaC::basic& ba = ex_to<GiNaC::basic>(a);
      const GiNaC::basic& bb = ex_to<GiNaC::basic>(b);
      const char* ta = typeid(ba).name();
      const char* tb = typeid(bb).name();
      if (const int c = sign_of(std::strcmp(ta, tb))) return c;
      if (const int c = compare_sequences(operands(a), operands(b), false)) return c;
      return a.compare(b);  // same type and operands: only GiNaC can tell them apart
    }
  }
  return a.compare(b);
}

std::vector<ex> ordered_operands(const ex& e) {
  std::vector<ex> v = operands(e);
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) std::sort(v.begin(), v.end(), CanonicalLess());
  return v;
}

std::vector<ex> sum_terms(const ex& e) {
  std::vector<Term> terms = ordered_terms(e);
  if (negative(terms.front().coefficient)) {
    auto pos = std::find_if(terms.begin(), terms.end(), [](const Term& t) { return !negative(t.coefficient); });
    if (pos != terms.end()) std::rotate(terms.begin(), pos, pos + 1);
  }
  std::vector<ex> out;
  out.reserve(terms.size());
  for (const Term& t : terms) out.push_back(t.term);
  return out;
}

ProductParts product_parts(const ex& e) {
  ProductParts out;
  const std::vector<ex> fs = is_a<GiNaC::mul>(e) ? operands(e) : std::vector<ex>{e};
  auto put = [&out](std::vector<PrintedFactor>& where, const ex& base, const ex& exponent) {
    // A sum to an integer power: its content and sign go to the coefficient.
    if (is_a<GiNaC::add>(base) && is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_integer()) {
      const auto [content, prim] = primitive(base);
      const numeric scale = content.power(ex_to<numeric>(exponent));
      if (&where == &out.numerator)
        out.coefficient *= scale;
      else
        out.coefficient /= scale;
      where.push_back({prim, exponent});
      return;
    }
    where.push_back({base, exponent});
  };
  for (const ex& f : fs) {
    if (is_a<numeric>(f)) {
      out.coefficient *= ex_to<numeric>(f);
      continue;
    }
    const Factor x = split_power(f);
    if (is_a<numeric>(x.exponent) && ex_to<numeric>(x.exponent).is_real() &&
        ex_to<numeric>(x.exponent).is_negative())
      put(out.denominator, x.base, -x.exponent);
    else
      put(out.numerator, x.base, x.exponent);
  }
  const auto less = [](const PrintedFactor& a, const PrintedFactor& b) {
    return compare_factors({a.base, a.exponent}, {b.base, b.exponent}) < 0;
  };
  std::sort(out.numerator.begin(), out.numerator.end(), less);
  std::sort(out.denominator.begin(), out.denominator.end(), less);
  return out;
}

ex unit_normal(const ex& e) {
  if (is_a<numeric>(e)) return e.is_zero() ? e : ex(1);
  if (is_a<GiNaC::add>(e)) return primitive(e).second;
  const numeric c = product_parts(e).coefficient;
  return c.is_zero() ? e : e * ex(c.inverse());
}

double sum_in_order(std::vector<double> values) { return sum_in_order(values.data(), values.size()); }

double product_in_order(std::vector<double> values) { return product_in_order(values.data(), values.size()); }

double sum_in_order(double* values, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (std::isnan(values[i])) return values[i];
  std::sort(values, values + n, [](double a, double b) {
    const double x = std::fabs(a), y = std::fabs(b);
    return x != y ? x < y : a < b;
  });
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) s += values[i];
  return s;
}

double product_in_order(double* values, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (std::isnan(values[i])) return values[i];
  std::sort(values, values + n);
  double p = 1;
  for (std::size_t i = 0; i < n; ++i) p *= values[i];
  return p;
}

}  // namespace harmonid::symbolic
