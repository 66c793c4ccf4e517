#include "symbolic/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <new>
#include <set>
#include <sstream>
#include <vector>

#include "symbolic/vector_algebra.h"

namespace harmonid::symbolic {

namespace {

const std::set<std::string>& reserved() {
  static const std::set<std::string> names = {
      "sin",  "cos",  "tan",   "sqrt", "exp",   "hcat", "vcat", "rot", "cross", "dot",
      "skew", "transpose", "eye", "col", "row", "entry", "pi", "deg"};
  return names;
}

enum class Tok { Number, Name, Op, LParen, RParen, LBracket, RBracket, Comma, End };

struct Token {
  Tok kind;
  std::string text;
  int column;  // 1-based
};

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const int col = static_cast<int>(i) + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t j = i;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j < s.size() && s[j] == '.') {
        ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
          while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
          j = k;
        }
      }
      std::string text = s.substr(i, j - i);
      if (text == ".") throw ExpressionError(col, "unexpected '.'");
      out.push_back({Tok::Number, text, col});
      i = j;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      out.push_back({Tok::Name, s.substr(i, j - i), col});
      i = j;
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
      out.push_back({Tok::Op, std::string(1, c), col});
      ++i;
    } else if (c == '(') {
      out.push_back({Tok::LParen, "(", col});
      ++i;
    } else if (c == ')') {
      out.push_back({Tok::RParen, ")", col});
      ++i;
    } else if (c == '[') {
      out.push_back({Tok::LBracket, "[", col});
      ++i;
    } else if (c == ']') {
      out.push_back({Tok::RBracket, "]", col});
      ++i;
    } else if (c == ',') {
      out.push_back({Tok::Comma, ",", col});
      ++i;
    } else {
      const auto u = static_cast<unsigned char>(c);
      const std::string shown = u >= 0x80               ? "non-ASCII character"
                                : u < 0x20 || u == 0x7f ? "control character"
                                                        : std::string("character '") + c + "'";
      throw ExpressionError(col, "unexpected " + shown);
    }
  }
  out.push_back({Tok::End, "", static_cast<int>(s.size()) + 1});
  return out;
}

// An exact rational from a decimal literal such as 7.29e-5.
GiNaC::ex parse_number(const Token& t) {
  const std::string& s = t.text;
  std::string digits;
  long exp10 = 0;
  std::size_t i = 0;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) digits += s[i];
  if (i < s.size() && s[i] == '.') {
    ++i;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) {
      digits += s[i];
      --exp10;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool neg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    long e = 0;
    for (; i < s.size(); ++i) {
      e = e * 10 + (s[i] - '0');
      if (e > 1000) throw ExpressionError(t.column, "number out of range: " + s);
    }
    exp10 += neg ? -e : e;
  }
  if (digits.size() > 400) throw ExpressionError(t.column, "number too long: " + s);
  std::size_t first = digits.find_first_not_of('0');
  GiNaC::numeric mant =
      first == std::string::npos ? GiNaC::numeric(0) : GiNaC::numeric(digits.substr(first).c_str());
  if (exp10 < -1000 || exp10 > 1000) throw ExpressionError(t.column, "number out of range: " + s);
  return mant * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(exp10));
}

// Bits of the numerator and denominator of a rational; 0 for anything else.
double rational_bits(const GiNaC::ex& e) {
  if (!GiNaC::is_a<GiNaC::numeric>(e)) return 0;
  const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
  if (!n.is_rational()) return 0;
  return static_cast<double>(n.numer().int_length()) + static_cast<double>(n.denom().int_length());
}

// Exact numbers grow without bound under repeated powers and products; this caps them.
constexpr double kMaxNumberBits = 1 << 16;

class Parser {
 public:
  Parser(const std::string& text, const Scope& scope, const Limits& limits)
      : toks_(tokenize(text)), scope_(scope), limits_(limits) {}

  Value parse() {
    Value v = expr();
    if (peek().kind != Tok::End) fail(peek(), "unexpected '" + peek().text + "'");
    return v;
  }

 private:
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  const Scope& scope_;
  const Limits& limits_;
  int depth_ = 0;

  const Token& peek() const { return toks_[pos_]; }
  const Token& next() { return toks_[pos_++]; }
  [[noreturn]] static void fail(const Token& t, const std::string& msg) {
    throw ExpressionError(t.column, msg);
  }

  struct DepthGuard {
    Parser& p;
    DepthGuard(Parser& parser, const Token& t) : p(parser) {
      if (++p.depth_ > p.limits_.max_depth)
        fail(t, "expression nested too deeply (more than " + std::to_string(p.limits_.max_depth) +
                    " levels)");
    }
    ~DepthGuard() { --p.depth_; }
  };

  Value expr() {
    Value v = term();
    while (peek().kind == Tok::Op && (peek().text == "+" || peek().text == "-")) {
      const Token op = next();
      Value r = term();
      v = add(v, r, op.text == "-", op);
    }
    return v;
  }

  Value term() {
    Value v = unary();
    while (peek().kind == Tok::Op && (peek().text == "*" || peek().text == "/")) {
      const Token op = next();
      Value r = unary();
      v = op.text == "*" ? multiply(v, r, op) : divide(v, r, op);
    }
    return v;
  }

  Value unary() {
    if (peek().kind == Tok::Op && (peek().text == "-" || peek().text == "+")) {
      const Token op = next();
      DepthGuard g(*this, op);
      Value v = unary();
      if (op.text == "-")
        for (auto& e : v.entries) e = -e;
      return v;
    }
    return power();
  }

  Value power() {
    Value base = primary();
    if (peek().kind == Tok::Op && peek().text == "^") {
      const Token op = next();
      Value e = unary();
      if (!base.is_scalar()) fail(op, "cannot raise a " + base.shape() + " matrix to a power");
      if (!e.is_scalar()) fail(op, "an exponent must be a scalar, not a " + e.shape() + " matrix");
      const GiNaC::ex& b = base.entries[0];
      const GiNaC::ex& ex = e.entries[0];
      if (GiNaC::is_a<GiNaC::numeric>(ex)) {
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(ex);
        if (!n.is_rational()) fail(op, "the exponent must be rational");
        check_exponent(op, n);
        // Caught here, not from GiNaC's exception: GiNaC leaks the power it was building.
        if (b.is_zero() && n.is_zero()) fail(op, "0^0 is undefined");
        if (b.is_zero() && n.is_negative()) fail(op, "division by zero");
        if (GiNaC::is_a<GiNaC::numeric>(b)) {
          const auto& nb = GiNaC::ex_to<GiNaC::numeric>(b);
          if (!n.is_integer() && nb.is_real() && nb.is_negative())
            fail(op, "a negative number to a non-integer power is not real");
          if (rational_bits(b) * GiNaC::abs(n).to_double() > kMaxNumberBits)
            fail(op, "the power is too large a number to compute exactly");
        }
      }
      return Value::scalar(guard(op, checked(op, [&] { return GiNaC::pow(b, ex); })));
    }
    return base;
  }

  void check_exponent(const Token& at, const GiNaC::numeric& n) const {
    if (GiNaC::abs(n.numer()) > limits_.max_exponent || n.denom() > limits_.max_exponent)
      fail(at,
           "exponent " + str(n) + " exceeds the limit of " + std::to_string(limits_.max_exponent));
  }

  // Rejects results that merge into powers above the limit (x^200*x^200, (x^200)^2) or
  // numbers too large, looking at the top levels of the expression only.
  GiNaC::ex guard(const Token& at, const GiNaC::ex& e, int levels = 3) const {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      if (rational_bits(e) > kMaxNumberBits) fail(at, "the result is too large a number");
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
      if (GiNaC::is_a<GiNaC::numeric>(e.op(1)))
        check_exponent(at, GiNaC::ex_to<GiNaC::numeric>(e.op(1)));
      if (levels > 1) guard(at, e.op(0), levels - 1);
    } else if (levels > 1 && (GiNaC::is_a<GiNaC::mul>(e) || GiNaC::is_a<GiNaC::add>(e))) {
      for (std::size_t i = 0; i < e.nops(); ++i) guard(at, e.op(i), levels - 1);
    }
    return e;
  }

  static std::string str(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
  }

  template <class F>
  GiNaC::ex checked(const Token& at, F&& f) {
    try {
      GiNaC::ex r = f();
      return r;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& err) {
      std::string what = err.what();
      if (what.find("division by zero") != std::string::npos) fail(at, "division by zero");
      if (what.find("pow(0,0)") != std::string::npos || what.find("0^0") != std::string::npos)
        fail(at, "0^0 is undefined");
      fail(at, "cannot evaluate: " + what);
    }
  }

  Value primary() {
    const Token t = next();
    switch (t.kind) {
      case Tok::Number:
        return Value::scalar(parse_number(t));
      case Tok::LParen: {
        DepthGuard g(*this, t);
        Value v = expr();
        if (peek().kind != Tok::RParen) fail(peek(), "expected ')'");
        next();
        return v;
      }
      case Tok::LBracket: {
        DepthGuard g(*this, t);
        return list(t);
      }
      case Tok::Name:
        if (peek().kind == Tok::LParen) return call(t);
        return lookup(t);
      case Tok::End:
        fail(t, "unexpected end of expression");
      default:
        fail(t, "unexpected '" + t.text + "'");
    }
  }

  Value lookup(const Token& t) {
    if (t.text == "pi") return Value::scalar(GiNaC::Pi);
    if (t.text == "deg") return Value::scalar(GiNaC::Pi / 180);
    if (reserved().count(t.text))
      fail(t, "'" + t.text + "' is a function: write " + t.text + "(...)");
    auto it = scope_.find(t.text);
    if (it == scope_.end()) fail(t, "unknown name '" + t.text + "'");
    return it->second;
  }

  static bool is_function(const std::string& f) {
    return reserved().count(f) > 0 && f != "pi" && f != "deg";
  }

  // [x, y, z] is a column vector; [[a, b], [c, d]] a matrix written as rows (so
  // [[x], [y], [z]] is a column too). `open` is the '[' already read.
  Value list(const Token& open) {
    if (peek().kind == Tok::RBracket) fail(peek(), "an empty list is not a matrix");
    std::vector<std::vector<GiNaC::ex>> rows;
    const bool nested = peek().kind == Tok::LBracket;
    for (;;) {
      if (nested) {
        const Token row_open = next();
        if (row_open.kind != Tok::LBracket)
          fail(row_open, "mixes rows and single entries: write every row as a list");
        DepthGuard g(*this, row_open);
        if (peek().kind == Tok::RBracket) fail(peek(), "an empty row");
        rows.push_back(items(row_open));
        if (rows.size() > 1 && rows.back().size() != rows.front().size())
          fail(row_open, "row " + std::to_string(rows.size()) + " has " +
                             std::to_string(rows.back().size()) + " entries, row 1 has " +
                             std::to_string(rows.front().size()));
        if (peek().kind == Tok::Comma) {
          next();
          continue;
        }
        if (peek().kind != Tok::RBracket) fail(peek(), "expected ',' or ']'");
        next();
        break;
      }
      rows.push_back(items(open));
      break;
    }
    const std::size_t count = nested ? rows.size() * rows.front().size() : rows.front().size();
    if (count > limits_.max_entries) fail(open, "matrix too large");
    if (!nested) return column(rows.front());
    Value out{rows.size(), rows.front().size(), {}};
    for (auto& r : rows)
      for (auto& e : r) out.entries.push_back(e);
    return out;
  }

  // Scalar entries up to and including the closing ']'.
  std::vector<GiNaC::ex> items(const Token& open) {
    std::vector<GiNaC::ex> out;
    for (;;) {
      const Token at = peek();
      if (at.kind == Tok::LBracket)
        fail(at, "mixes rows and single entries: write every row as a list");
      Value v = expr();
      if (!v.is_scalar())
        fail(at, "an entry of a list must be a scalar, not a " + v.shape() + " matrix");
      out.push_back(v.entries[0]);
      if (out.size() > limits_.max_entries) fail(open, "matrix too large");
      if (peek().kind == Tok::Comma) {
        next();
        continue;
      }
      if (peek().kind != Tok::RBracket) fail(peek(), "expected ',' or ']'");
      next();
      return out;
    }
  }

  // The vector and matrix functions of vector_algebra.h, with their arity.
  Value algebra(const std::string& f, const std::vector<Value>& args, const Token& name,
                const std::vector<Token>& arg_tokens) {
    auto arity = [&](std::size_t lo, std::size_t hi, const std::string& usage) {
      if (args.size() < lo || args.size() > hi) fail(name, f + "() takes " + usage);
    };
    try {
      if (f == "rot") {
        arity(2, 2, "an axis and an angle: rot(axis, angle)");
        return rotation(args[0], args[1]);
      }
      if (f == "cross" || f == "dot") {
        arity(2, 2, "two vectors");
        return f == "cross" ? cross(args[0], args[1]) : dot(args[0], args[1]);
      }
      if (f == "skew" || f == "transpose" || f == "eye") {
        arity(1, 1, "one argument");
        if (f == "skew") return skew(args[0]);
        if (f == "transpose") return transpose(args[0]);
        return eye(args[0], limits_.max_entries);
      }
      if (f == "col" || f == "row") {
        arity(2, 2, std::string("a matrix and a ") + (f == "col" ? "column" : "row") +
                        " number (1-based)");
        return f == "col" ? column_of(args[0], args[1]) : row_of(args[0], args[1]);
      }
      arity(2, 3, "a matrix, a row and a column (1-based), or a vector and an index");
      return entry_of(args[0], args[1], args.size() == 3 ? &args[2] : nullptr);
    } catch (const ShapeError& e) {
      const int k = e.argument();
      fail(k >= 0 && static_cast<std::size_t>(k) < arg_tokens.size() ? arg_tokens[k] : name,
           e.what());
    }
  }

  Value call(const Token& name) {
    const std::string& f = name.text;
    if (!is_function(f)) {
      if (scope_.count(f) || reserved().count(f)) fail(name, "'" + f + "' is not a function");
      fail(name, "unknown function '" + f + "'");
    }
    DepthGuard g(*this, name);
    next();  // '('
    std::vector<Value> args;
    std::vector<Token> arg_tokens;
    if (peek().kind == Tok::RParen) fail(peek(), f + "() needs an argument");
    for (;;) {
      arg_tokens.push_back(peek());
      args.push_back(expr());
      if (peek().kind == Tok::Comma) {
        next();
        continue;
      }
      if (peek().kind != Tok::RParen) fail(peek(), "expected ',' or ')'");
      next();
      break;
    }
    if (f == "hcat" || f == "vcat") return concatenate(f == "hcat", args, name, arg_tokens);
    if (f != "sin" && f != "cos" && f != "tan" && f != "sqrt" && f != "exp")
      return algebra(f, args, name, arg_tokens);
    if (args.size() != 1) fail(name, f + "() takes one argument");
    if (!args[0].is_scalar()) fail(arg_tokens[0], f + "() of a " + args[0].shape() + " matrix");
    const GiNaC::ex& a = args[0].entries[0];
    if (f == "sqrt" && GiNaC::is_a<GiNaC::numeric>(a) &&
        GiNaC::ex_to<GiNaC::numeric>(a).is_real() && GiNaC::ex_to<GiNaC::numeric>(a).is_negative())
      fail(arg_tokens[0], "sqrt() of a negative number is not real");
    return Value::scalar(checked(name, [&]() -> GiNaC::ex {
      if (f == "sin") return GiNaC::sin(a);
      if (f == "cos") return GiNaC::cos(a);
      if (f == "tan") return GiNaC::tan(a);
      if (f == "sqrt") return GiNaC::sqrt(a);
      return GiNaC::exp(a);
    }));
  }

  Value concatenate(bool horizontal, const std::vector<Value>& args, const Token& at,
                    const std::vector<Token>& arg_tokens) {
    std::size_t rows = 0, cols = 0;
    for (std::size_t k = 0; k < args.size(); ++k) {
      const Value& a = args[k];
      if (horizontal) {
        if (k == 0) rows = a.rows;
        if (a.rows != rows)
          fail(arg_tokens[k], "hcat: block " + std::to_string(k + 1) + " has " +
                                  std::to_string(a.rows) + " rows, the first has " +
                                  std::to_string(rows));
        cols += a.cols;
      } else {
        if (k == 0) cols = a.cols;
        if (a.cols != cols)
          fail(arg_tokens[k], "vcat: block " + std::to_string(k + 1) + " has " +
                                  std::to_string(a.cols) + " columns, the first has " +
                                  std::to_string(cols));
        rows += a.rows;
      }
    }
    if (rows * cols > limits_.max_entries) fail(at, "matrix too large");
    Value out{rows, cols, std::vector<GiNaC::ex>(rows * cols)};
    std::size_t offset = 0;
    for (const Value& a : args) {
      for (std::size_t i = 0; i < a.rows; ++i)
        for (std::size_t j = 0; j < a.cols; ++j) {
          if (horizontal)
            out.at(i, offset + j) = a.at(i, j);
          else
            out.at(offset + i, j) = a.at(i, j);
        }
      offset += horizontal ? a.cols : a.rows;
    }
    return out;
  }

  Value add(const Value& a, const Value& b, bool subtract, const Token& op) {
    if (a.rows != b.rows || a.cols != b.cols)
      fail(op, std::string("cannot ") + (subtract ? "subtract" : "add") + " a " + a.shape() +
                   " and a " + b.shape() + " value");
    Value out = a;
    for (std::size_t i = 0; i < out.entries.size(); ++i)
      out.entries[i] = subtract ? a.entries[i] - b.entries[i] : a.entries[i] + b.entries[i];
    return out;
  }

  Value multiply(const Value& a, const Value& b, const Token& op) {
    if (a.is_scalar() || b.is_scalar()) {
      const Value& m = a.is_scalar() ? b : a;
      const GiNaC::ex& s = a.is_scalar() ? a.entries[0] : b.entries[0];
      if (rational_bits(s) + max_rational_bits(m) > kMaxNumberBits)
        fail(op, "the result is too large a number");
      Value out = m;
      for (auto& e : out.entries) e = guard(op, a.is_scalar() ? s * e : e * s);
      return out;
    }
    if (a.cols != b.rows)
      fail(op, "cannot multiply a " + a.shape() + " by a " + b.shape() + " matrix");
    if (a.rows * b.cols > limits_.max_entries) fail(op, "matrix too large");
    Value out{a.rows, b.cols, std::vector<GiNaC::ex>(a.rows * b.cols)};
    for (std::size_t i = 0; i < a.rows; ++i)
      for (std::size_t j = 0; j < b.cols; ++j) {
        GiNaC::exvector terms;
        for (std::size_t k = 0; k < a.cols; ++k) {
          if (a.at(i, k).is_zero() || b.at(k, j).is_zero()) continue;
          terms.push_back(a.at(i, k) * b.at(k, j));
        }
        out.at(i, j) = guard(op, GiNaC::add(terms));
      }
    return out;
  }

  static double max_rational_bits(const Value& v) {
    double m = 0;
    for (const auto& e : v.entries) m = std::max(m, rational_bits(e));
    return m;
  }

  Value divide(const Value& a, const Value& b, const Token& op) {
    if (!b.is_scalar()) fail(op, "cannot divide by a " + b.shape() + " matrix");
    if (b.entries[0].is_zero()) fail(op, "division by zero");
    Value out = a;
    for (auto& e : out.entries) e = guard(op, checked(op, [&] { return e / b.entries[0]; }));
    return out;
  }
};

}  // namespace

bool is_reserved_name(const std::string& name) { return reserved().count(name) > 0; }

bool is_identifier(const std::string& name) {
  if (name.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

Value evaluate_expression(const std::string& text, const Scope& scope, const Limits& limits) {
  if (text.size() > limits.max_length)
    throw ExpressionError(
        1, "expression longer than " + std::to_string(limits.max_length) + " characters");
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) throw ExpressionError(1, "empty expression");
  Parser p(text, scope, limits);
  return p.parse();
}

}  // namespace harmonid::symbolic
