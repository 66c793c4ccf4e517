#include "reports/latex_source.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <vector>

namespace harmonid::reports {

namespace {

const std::set<std::string>& greek() {
  static const std::set<std::string> g = {
      "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
      "lambda", "mu", "nu", "xi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
      "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Sigma", "Upsilon", "Phi", "Psi",
      "Omega"};
  return g;
}

struct Node {
  enum Kind { Number, Name, Call, Binary, Negate, Group, List } kind;
  std::string text;  // number, name, function or operator; a List of rows: "rows"
  std::vector<std::unique_ptr<Node>> args;
};
using NodePtr = std::unique_ptr<Node>;

class SourceParser {
 public:
  explicit SourceParser(const std::string& s) : s_(s) {}
  NodePtr parse() {
    NodePtr n = expr();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("trailing text");
    return n;
  }

 private:
  const std::string& s_;
  std::size_t i_ = 0;
  int depth_ = 0;

  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static NodePtr binary(const std::string& op, NodePtr a, NodePtr b) {
    auto n = std::make_unique<Node>();
    n->kind = Node::Binary;
    n->text = op;
    n->args.push_back(std::move(a));
    n->args.push_back(std::move(b));
    return n;
  }
  NodePtr expr() {
    if (++depth_ > 200) throw std::runtime_error("too deep");
    NodePtr a = term();
    for (;;) {
      if (eat('+'))
        a = binary("+", std::move(a), term());
      else if (eat('-'))
        a = binary("-", std::move(a), term());
      else
        break;
    }
    --depth_;
    return a;
  }
  NodePtr term() {
    NodePtr a = unary();
    for (;;) {
      if (eat('*'))
        a = binary("*", std::move(a), unary());
      else if (eat('/'))
        a = binary("/", std::move(a), unary());
      else
        break;
    }
    return a;
  }
  NodePtr unary() {
    if (eat('-')) {
      auto n = std::make_unique<Node>();
      n->kind = Node::Negate;
      n->args.push_back(unary());
      return n;
    }
    if (eat('+')) return unary();
    NodePtr b = primary();
    if (eat('^')) return binary("^", std::move(b), unary());
    return b;
  }
  NodePtr primary() {
    skip();
    if (i_ >= s_.size()) throw std::runtime_error("end");
    auto n = std::make_unique<Node>();
    const char c = s_[i_];
    if (c == '[') {  // [x, y, z] a column; [[a, b], [c, d]] rows
      ++i_;
      n->kind = Node::List;
      skip();
      if (i_ < s_.size() && s_[i_] == '[') n->text = "rows";
      do n->args.push_back(n->text == "rows" ? primary() : expr());
      while (eat(','));
      if (!eat(']')) throw std::runtime_error("bracket");
      return n;
    }
    if (c == '(') {
      ++i_;
      n->kind = Node::Group;
      n->args.push_back(expr());
      if (!eat(')')) throw std::runtime_error("paren");
      return n;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t j = i_;
      while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '.' ||
                               ((s_[j] == '+' || s_[j] == '-') && (s_[j - 1] == 'e' || s_[j - 1] == 'E'))))
        ++j;
      n->kind = Node::Number;
      n->text = s_.substr(i_, j - i_);
      i_ = j;
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i_;
      while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '_')) ++j;
      n->text = s_.substr(i_, j - i_);
      i_ = j;
      if (eat('(')) {
        n->kind = Node::Call;
        do n->args.push_back(expr());
        while (eat(','));
        if (!eat(')')) throw std::runtime_error("call");
      } else {
        n->kind = Node::Name;
      }
      return n;
    }
    throw std::runtime_error("char");
  }
};

class SourcePrinter {
 public:
  explicit SourcePrinter(const SourceNames& names) : names_(names) {}

  std::string print(const Node& n) const {
    switch (n.kind) {
      case Node::Number: return n.text;
      case Node::Name: return source_name(n.text, names_);
      case Node::Group: return "\\left(" + print(*n.args[0]) + "\\right)";
      case Node::Negate: return "-" + print(*n.args[0]);
      case Node::List: {
        std::string s = "\\begin{bmatrix}";
        if (n.text != "rows") {  // a column, written as a transposed row
          for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? " & " : "") + print(*n.args[i]);
          return s + "\\end{bmatrix}^{\\mathsf T}";
        }
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          const Node& row = *n.args[i];
          if (row.kind != Node::List) throw std::runtime_error("row");
          for (std::size_t k = 0; k < row.args.size(); ++k) s += (k ? " & " : "") + print(*row.args[k]);
          s += i + 1 < n.args.size() ? " \\\\ " : "";
        }
        return s + "\\end{bmatrix}";
      }
      case Node::Binary: {
        const std::string a = print(*n.args[0]), b = print(*n.args[1]);
        if (n.text == "+") return a + " + " + b;
        if (n.text == "-") return a + " - " + b;
        if (n.text == "*") return a + "\\," + b;
        if (n.text == "/") return "\\frac{" + strip(*n.args[0]) + "}{" + strip(*n.args[1]) + "}";
        return a + "^{" + strip(*n.args[1]) + "}";
      }
      case Node::Call: {
        const std::string& f = n.text;
        if (f == "hcat") {
          std::string s = "\\left[";
          for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? " \\;\\middle|\\; " : "") + print(*n.args[i]);
          return s + "\\right]";
        }
        if (f == "vcat") {
          std::string s = "\\begin{bmatrix}";
          for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? " \\\\ " : "") + print(*n.args[i]);
          return s + "\\end{bmatrix}";
        }
        // The vector algebra: M^T, I_n, [v]x; the others by name.
        if (f == "transpose" && n.args.size() == 1) {
          const Node& m = *n.args[0];
          const bool simple = m.kind == Node::Name || m.kind == Node::Group || m.kind == Node::List;
          return (simple ? print(m) : "\\left(" + print(m) + "\\right)") + "^{\\mathsf T}";
        }
        if (f == "eye" && n.args.size() == 1) return "\\mathbf{I}_{" + print(*n.args[0]) + "}";
        // rot(n, t) = R_n(t); dot(a, b) = a^T b; cross(a, b) = a x b; col(M, k) = M_{.k};
        // row(M, i) = M_{i.}; entry(v, i) = (v)_i, entry(M, i, j) = (M)_{ij}.
        if (f == "rot" && n.args.size() == 2) {
          const Node& axis = *n.args[0];
          std::string sub;
          if (axis.kind == Node::List && axis.text != "rows") {  // a literal axis, inline
            sub = "(";
            for (std::size_t i = 0; i < axis.args.size(); ++i) sub += (i ? ",\\, " : "") + print(*axis.args[i]);
            sub += ")";
          } else {
            sub = print(axis);
          }
          return "\\mathbf{R}_{" + sub + "}\\left(" + print(*n.args[1]) + "\\right)";
        }
        if (f == "dot" && n.args.size() == 2)
          return scripted(*n.args[0], "", "\\mathsf T") + "\\," + operand(*n.args[1]);
        if (f == "cross" && n.args.size() == 2) return operand(*n.args[0]) + " \\times " + operand(*n.args[1]);
        if (f == "col" && n.args.size() == 2) return scripted(*n.args[0], "\\cdot " + print(*n.args[1]), "");
        if (f == "row" && n.args.size() == 2) return scripted(*n.args[0], print(*n.args[1]) + "\\cdot", "");
        if (f == "entry" && (n.args.size() == 2 || n.args.size() == 3)) {
          std::string sub = print(*n.args[1]);
          if (n.args.size() == 3) sub += "," + print(*n.args[2]);
          return "\\left(" + print(*n.args[0]) + "\\right)_{" + sub + "}";
        }
        if (f == "skew" && n.args.size() == 1) return "\\left[" + print(*n.args[0]) + "\\right]_{\\times}";
        std::string head = (f == "sin" || f == "cos" || f == "tan" || f == "exp")
                               ? "\\" + f
                               : (f == "sqrt" ? "\\sqrt" : "\\operatorname{" + escape_text(f) + "}");
        if (f == "sqrt") return head + "{" + print(*n.args[0]) + "}";
        // The paper's style: \sin\alpha_1, \sin 2\alpha_2.
        if (n.args.size() == 1 && f != "exp") {
          const Node& a = *n.args[0];
          if (a.kind == Node::Name) return head + " " + print(a);
          if (a.kind == Node::Binary && a.text == "*" && a.args[0]->kind == Node::Number &&
              a.args[1]->kind == Node::Name)
            return head + " " + a.args[0]->text + print(*a.args[1]);
        }
        std::string s = head + "\\left(";
        for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? ", " : "") + print(*n.args[i]);
        return s + "\\right)";
      }
    }
    return "";
  }

 private:
  const SourceNames& names_;
  // An operand of a product-like operator (x, ^T): a name, a call or a group as it is,
  // anything else in parentheses.
  std::string operand(const Node& n) const {
    const bool simple = n.kind == Node::Name || n.kind == Node::Group || n.kind == Node::List ||
                        n.kind == Node::Number || n.kind == Node::Call;
    return simple ? print(n) : "\\left(" + print(n) + "\\right)";
  }
  // `n` with a subscript and/or a superscript: a bare name that has no script of its own
  // takes them directly (P_{.2}), anything else in parentheses ((P_0)_{.2}, (P Q)^T).
  std::string scripted(const Node& n, const std::string& sub, const std::string& sup) const {
    std::string base = print(n);
    // A script of its own is in the way of a new subscript (a double subscript), and a
    // superscript of its own of either.
    const bool has_sub = base.find('_') != std::string::npos, has_sup = base.find('^') != std::string::npos;
    bool bare = false;
    if (n.kind == Node::Name) bare = !has_sup && (sub.empty() || !has_sub);
    if (n.kind == Node::Group) bare = true;
    if (n.kind == Node::Call && n.text == "col") bare = sub.empty();  // P_{.2}^T
    if (!bare) base = "\\left(" + base + "\\right)";
    return base + (sub.empty() ? "" : "_{" + sub + "}") + (sup.empty() ? "" : "^{" + sup + "}");
  }
  // A fraction's parts need no parentheses of their own.
  std::string strip(const Node& n) const {
    return n.kind == Node::Group ? print(*n.args[0]) : print(n);
  }
};

std::string greek_name(const std::string& name) {
  if (greek().count(name)) return "\\" + name;
  // alpha1 -> \alpha_1
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k < name.size() && greek().count(name.substr(0, k)))
    return "\\" + name.substr(0, k) + "_{" + name.substr(k) + "}";
  return "";
}

}  // namespace

std::string source_name(const std::string& name, const SourceNames& names) {
  auto it = names.symbols.find(name);
  if (it != names.symbols.end()) return it->second;
  if (name == "pi") return "\\pi";
  if (name == "deg") return "^\\circ";
  const std::string g = greek_name(name);
  if (names.vectors.count(name))
    return "\\boldsymbol{" + (g.empty() ? escape_text(name) : g) + "}";
  if (names.matrices.count(name)) {
    // Omega_L -> \boldsymbol{\Omega}_{L}, g_B -> \mathbf{g}_{B}, P0 -> \mathbf{P}_{0}: the
    // head bold (a greek head as the letter), the part after the underscore or the
    // trailing digits as a subscript.
    auto bold = [](const std::string& h) {
      return greek().count(h) ? "\\boldsymbol{\\" + h + "}" : "\\mathbf{" + escape_text(h) + "}";
    };
    auto subscript = [](const std::string& t) {
      const bool digits = std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
      return "_{" + (t.size() == 1 || digits ? escape_text(t) : "\\mathrm{" + escape_text(t) + "}") + "}";
    };
    auto alnum = [](const std::string& t) {
      return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
    };
    if (const auto u = name.find('_'); u != std::string::npos) {
      if (u > 0 && alnum(name.substr(0, u)) && alnum(name.substr(u + 1))) return bold(name.substr(0, u)) + subscript(name.substr(u + 1));
      return "\\mathbf{" + escape_text(name) + "}";
    }
    if (greek().count(name)) return bold(name);
    std::size_t d = name.size();
    while (d > 1 && std::isdigit(static_cast<unsigned char>(name[d - 1]))) --d;
    if (d < name.size()) return bold(name.substr(0, d)) + subscript(name.substr(d));
    // Hw -> \mathbf{H}_{w}: a capital head and a lower-case tail read as a subscript.
    std::size_t k = 1;
    while (k < name.size() && std::isupper(static_cast<unsigned char>(name[k]))) ++k;
    if (k < name.size() && std::all_of(name.begin() + k, name.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); }))
      return "\\mathbf{" + escape_text(name.substr(0, k)) + "}_{" + escape_text(name.substr(k)) + "}";
    return "\\mathbf{" + escape_text(name) + "}";
  }
  // gX -> g_{X}: a scalar named by a lower-case letter and capitals, a component.
  if (names.scalars.count(name) && name.size() >= 2 && name.size() <= 3 && std::islower(static_cast<unsigned char>(name[0])) &&
      std::all_of(name.begin() + 1, name.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)); }))
    return std::string(1, name[0]) + "_{" + name.substr(1) + "}";
  // UB -> U_{B}: a capital and the rest.
  if (name.size() == 2 && std::isupper(static_cast<unsigned char>(name[0])) &&
      std::isupper(static_cast<unsigned char>(name[1])))
    return std::string(1, name[0]) + "_{" + name[1] + "}";
  return auto_math(name);
}

std::string latex_source(const std::string& text, const SourceNames& names) {
  try {
    SourceParser p(text);
    const NodePtr n = p.parse();
    return SourcePrinter(names).print(*n);
  } catch (const std::exception&) {
    return "\\text{" + escape_text(text) + "}";
  }
}

}  // namespace harmonid::reports
