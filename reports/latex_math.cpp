#include "reports/latex_math.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "symbolic/canonical.h"

namespace harmonid::reports {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

const std::set<std::string>& allowed_commands() {
  static const std::set<std::string> s = {
      "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta",
      "vartheta", "iota", "kappa", "lambda", "mu", "nu", "xi", "pi", "varpi", "rho", "varrho",
      "sigma", "varsigma", "tau", "upsilon", "phi", "varphi", "chi", "psi", "omega", "Gamma",
      "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega",
      "mathrm", "mathit", "mathbf", "mathsf", "mathcal", "boldsymbol", "bar", "hat", "tilde",
      "dot", "ddot", "vec", "check", "breve", "prime", "ell", "partial", "nabla", "infty"};
  return s;
}

enum Prec { kSum = 1, kProduct = 2, kPower = 3, kAtom = 4 };

class Printer {
 public:
  explicit Printer(const TexNames& names) : names_(names) {}

  std::string print(const ex& e, int& prec) const {
    if (is_a<GiNaC::numeric>(e)) return number(ex_to<GiNaC::numeric>(e), prec);
    if (is_a<GiNaC::symbol>(e)) {
      prec = kAtom;
      const std::string n = ex_to<GiNaC::symbol>(e).get_name();
      auto it = names_.find(n);
      return it != names_.end() ? it->second : name_math(n);
    }
    if (is_a<GiNaC::constant>(e)) {
      prec = kAtom;
      return e.is_equal(GiNaC::Pi) ? "\\pi" : "\\mathrm{const}";
    }
    if (is_a<GiNaC::add>(e)) {
      const std::vector<ex> terms = symbolic::sum_terms(e);
      std::string s;
      for (std::size_t i = 0; i < terms.size(); ++i) {
        int p;
        const std::string t = print(terms[i], p);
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
    if (is_a<GiNaC::mul>(e) || (is_a<GiNaC::power>(e) && (negative_power(e) || sum_power(e))))
      return product(e, prec);
    if (is_a<GiNaC::power>(e)) return power(e.op(0), e.op(1), prec);
    if (is_a<GiNaC::function>(e)) {
      const std::string f = function_name(e);
      prec = kProduct;
      if (!f.empty()) return f + argument(e.op(0));
      std::string s = "\\operatorname{" + escape_text(ex_to<GiNaC::function>(e).get_name()) + "}\\left(";
      for (std::size_t i = 0; i < e.nops(); ++i) {
        int p;
        s += (i ? ", " : "") + print(e.op(i), p);
      }
      return s + "\\right)";
    }
    prec = kAtom;
    std::ostringstream os;
    os << e;
    return "\\mathrm{" + escape_text(os.str()) + "}";
  }

 private:
  const TexNames& names_;

  static bool negative_power(const ex& e) {
    return is_a<GiNaC::numeric>(e.op(1)) && ex_to<GiNaC::numeric>(e.op(1)).is_negative();
  }

  // (a - b)^2: printed as a product, its sum made primitive.
  static bool sum_power(const ex& e) {
    return is_a<GiNaC::add>(e.op(0)) && is_a<GiNaC::numeric>(e.op(1)) &&
           ex_to<GiNaC::numeric>(e.op(1)).is_integer();
  }

  // b^x with a non-negative exponent, as it stands.
  std::string power(const ex& b, const ex& x, int& prec) const {
    if (is_a<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x) == GiNaC::numeric(1, 2)) {
      prec = kAtom;
      int p;
      return "\\sqrt{" + print(b, p) + "}";
    }
    int px;
    const std::string xs = print(x, px);
    if (is_a<GiNaC::function>(b)) {  // \sin^2 \alpha
      const std::string f = function_name(b);
      if (!f.empty()) {
        prec = kProduct;
        return f + "^{" + xs + "}" + argument(b.op(0));
      }
    }
    prec = kPower;
    return wrap(b, kAtom) + "^{" + xs + "}";
  }

  // A factor of a product (its base already normalized).
  std::string factor_text(const symbolic::PrintedFactor& f) const {
    if (f.exponent.is_equal(1)) return wrap(f.base, kProduct);
    int p;
    const std::string s = power(f.base, f.exponent, p);
    return p < kProduct ? "\\left(" + s + "\\right)" : s;
  }

  static std::string function_name(const ex& e) {
    const std::string n = ex_to<GiNaC::function>(e).get_name();
    if (n == "sin" || n == "cos" || n == "tan" || n == "exp") return "\\" + n;
    return "";
  }

  // The paper's style: \sin\alpha_1, \sin 2\alpha_2, \cos(\alpha_2 - A).
  std::string argument(const ex& a) const {
    int p;
    const std::string s = print(a, p);
    const bool simple = is_a<GiNaC::symbol>(a) ||
                        (is_a<GiNaC::mul>(a) && a.nops() == 2 && is_a<GiNaC::numeric>(a.op(1)) &&
                         ex_to<GiNaC::numeric>(a.op(1)).is_pos_integer() && is_a<GiNaC::symbol>(a.op(0)));
    if (simple) return (s[0] == '\\' ? "" : " ") + s;
    return "\\left(" + s + "\\right)";
  }

  std::string number(const GiNaC::numeric& n, int& prec) const {
    if (n.is_integer()) {
      prec = n.is_negative() ? kSum : kAtom;
      std::ostringstream os;
      os << n;
      return os.str();
    }
    if (n.is_rational()) {
      prec = n.is_negative() ? kSum : kAtom;
      std::ostringstream a, b;
      a << GiNaC::abs(n.numer());
      b << n.denom();
      return std::string(n.is_negative() ? "-" : "") + "\\frac{" + a.str() + "}{" + b.str() + "}";
    }
    prec = kAtom;
    std::ostringstream os;
    os.precision(10);
    os << n.to_double();
    return os.str();
  }

  std::string wrap(const ex& e, int need) const {
    int p;
    const std::string s = print(e, p);
    return p < need ? "\\left(" + s + "\\right)" : s;
  }

  std::string product(const ex& e, int& prec) const {
    const symbolic::ProductParts parts = symbolic::product_parts(e);
    GiNaC::numeric coef = parts.coefficient;
    const std::vector<symbolic::PrintedFactor>& num = parts.numerator;
    const std::vector<symbolic::PrintedFactor>& den = parts.denominator;
    const bool negative = coef.is_negative();
    if (negative) coef = -coef;
    std::string top;
    for (const symbolic::PrintedFactor& f : num) {
      const std::string s = factor_text(f);
      top += (top.empty() || s[0] == '\\' ? "" : " ") + s;
    }
    std::string bottom;
    for (const symbolic::PrintedFactor& f : den) bottom += (bottom.empty() ? "" : " ") + factor_text(f);
    const GiNaC::numeric cn = coef.is_rational() ? coef.numer() : coef;
    const GiNaC::numeric cd = coef.is_rational() ? coef.denom() : GiNaC::numeric(1);
    std::ostringstream a, b;
    a << cn;
    b << cd;
    std::string s;
    if (!den.empty()) {  // \frac{2 U_N}{3 \cos A}
      const std::string up = top.empty() ? a.str() : (cn != 1 ? a.str() + " " : "") + top;
      s = "\\frac{" + up + "}{" + (cd != 1 ? b.str() + " " : "") + bottom + "}";
    } else if (cd != 1) {  // \frac{1}{2} \cos\alpha_1 \sin 2\alpha_2
      s = "\\frac{" + a.str() + "}{" + b.str() + "}" + (top.empty() ? "" : " " + top);
    } else {
      s = top.empty() ? a.str() : (cn != 1 ? a.str() + " " + top : top);
    }
    prec = negative ? kSum : kProduct;
    return negative ? "-" + s : s;
  }
};

}  // namespace

std::string escape_text(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '$': out += "\\$"; break;
      case '&': out += "\\&"; break;
      case '#': out += "\\#"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '_': out += "\\_"; break;
      case '%': out += "\\%"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '<': out += "\\textless{}"; break;
      case '>': out += "\\textgreater{}"; break;
      case '|': out += "\\textbar{}"; break;
      default:
        if (c < 0x20 || c == 0x7f)
          out += ' ';
        else
          out += static_cast<char>(c);
    }
  }
  return out;
}

std::string name_math(const std::string& s) { return "\\mathrm{" + escape_text(s) + "}"; }

std::string safe_latex_math(const std::string& tex) {
  int depth = 0;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    const unsigned char c = tex[i];
    if (c == '\\') {
      std::size_t j = i + 1;
      while (j < tex.size() && std::isalpha(static_cast<unsigned char>(tex[j]))) ++j;
      if (j == i + 1) {  // \, \; \! spacing only
        if (j < tex.size() && (tex[j] == ',' || tex[j] == ';' || tex[j] == '!')) {
          i = j;
          continue;
        }
        return "";
      }
      if (!allowed_commands().count(tex.substr(i + 1, j - i - 1))) return "";
      i = j - 1;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}') {
      if (--depth < 0) return "";
    } else if (!(std::isalnum(c) || c == '_' || c == '^' || c == ' ' || c == '\'' || c == ',' ||
                 c == '.' || c == '(' || c == ')' || c == '[' || c == ']' || c == '+' || c == '-' ||
                 c == '*' || c == '/' || c == '=')) {
      return "";
    }
  }
  return depth == 0 && !tex.empty() ? tex : "";
}

std::string auto_math(const std::string& name) {
  static const std::set<std::string> greek = {
      "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
      "lambda", "mu", "nu", "xi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
      "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Sigma", "Upsilon", "Phi", "Psi",
      "Omega"};
  auto head = [&](const std::string& h) {
    if (greek.count(h)) return "\\" + h;
    if (h.size() == 1 && std::isalpha(static_cast<unsigned char>(h[0]))) return h;
    return name_math(h);
  };
  if (greek.count(name)) return "\\" + name;
  // alpha1 -> \alpha_{1}; U_N -> U_{N}; w0 -> w_{0}.
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k > 0 && k < name.size() && name.find('_') == std::string::npos &&
      (greek.count(name.substr(0, k)) || k == 1))
    return head(name.substr(0, k)) + "_{" + name.substr(k) + "}";
  const auto u = name.find('_');
  if (u != std::string::npos && u > 0 && u + 1 < name.size() && name.find('_', u + 1) == std::string::npos) {
    const std::string tail = name.substr(u + 1);
    const bool plain = std::all_of(tail.begin(), tail.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
    if (plain) return head(name.substr(0, u)) + "_{" + (tail.size() == 1 ? tail : name_math(tail)) + "}";
  }
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0]))) return name;
  return name_math(name);
}

TexNames tex_names(const symbolic::Model& m) {
  TexNames out;
  auto put = [&](const std::string& name, const std::string& tex) {
    const std::string safe = tex == name ? "" : safe_latex_math(tex);
    out[name] = safe.empty() ? auto_math(name) : safe;
  };
  for (const auto& a : m.angles) put(a.name, a.latex);
  for (const auto& c : m.constants) put(c.name, c.latex);
  for (const auto& p : m.parameters) put(p.name, p.latex);
  return out;
}

std::string latex_math(const ex& e, const TexNames& names) {
  int p;
  return Printer(names).print(e, p);
}

}  // namespace harmonid::reports
