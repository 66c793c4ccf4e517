#include "symbolic/vector_algebra.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

std::string vector_text(const Value& v) { return "a " + v.shape() + " matrix"; }

void require_vector3(const Value& v, int argument, const std::string& function,
                     const std::string& role) {
  if (!is_vector(v, 3))
    throw ShapeError(argument, function + ": " + role + " must be a 3-vector, not " +
                                   vector_text(v));
}

void require_scalar(const Value& v, int argument, const std::string& function,
                    const std::string& role) {
  if (!v.is_scalar())
    throw ShapeError(argument, function + ": " + role + " must be a scalar, not " + vector_text(v));
}

// A 1-based index in [1, count].
std::size_t index(const Value& v, int argument, const std::string& function,
                  const std::string& role, std::size_t count, const std::string& of) {
  require_scalar(v, argument, function, role);
  const ex& e = v.entries[0];
  if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_pos_integer())
    throw ShapeError(argument, function + ": " + role + " must be a positive integer (1-based)");
  const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
  if (n > static_cast<long>(count))
    throw ShapeError(argument, function + ": " + role + " " + std::to_string(n.to_long()) +
                                   " is out of range: " + of + " has " + std::to_string(count));
  return static_cast<std::size_t>(n.to_long()) - 1;
}

Value square(std::size_t n) { return Value{n, n, std::vector<ex>(n * n, ex(0))}; }

}  // namespace

bool is_vector(const Value& v, std::size_t n) {
  if (v.rows != 1 && v.cols != 1) return false;
  return n == 0 || v.entries.size() == n;
}

Value column(const std::vector<ex>& entries) { return Value{entries.size(), 1, entries}; }

ex squared_norm(const Value& v) {
  ex s = 0;
  for (const ex& e : v.entries) s += e * e;
  const ex x = GiNaC::wild(0);
  s = s.expand().subs(GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2),
                      GiNaC::subs_options::algebraic);
  return s.expand();
}

Value rotation(const Value& axis, const Value& angle) {
  require_vector3(axis, 0, "rot", "the axis");
  require_scalar(angle, 1, "rot", "the angle");
  const ex n2 = squared_norm(axis);
  if (n2.is_zero()) throw ShapeError(0, "rot: the axis is the zero vector");
  const ex scale = n2.is_equal(1) ? ex(1) : GiNaC::pow(n2, GiNaC::numeric(-1, 2));
  std::vector<ex> u(3);
  for (std::size_t i = 0; i < 3; ++i) u[i] = axis.entries[i] * scale;
  const ex c = GiNaC::cos(angle.entries[0]);
  const ex s = GiNaC::sin(angle.entries[0]);
  const Value k = skew(column(u));
  Value r = square(3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      r.at(i, j) = (i == j ? c : ex(0)) + s * k.at(i, j) + (1 - c) * u[i] * u[j];
  return r;
}

Value cross(const Value& a, const Value& b) {
  require_vector3(a, 0, "cross", "the first argument");
  require_vector3(b, 1, "cross", "the second argument");
  const auto& x = a.entries;
  const auto& y = b.entries;
  return column({x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]});
}

Value dot(const Value& a, const Value& b) {
  if (!is_vector(a)) throw ShapeError(0, "dot: the first argument must be a vector, not " +
                                             vector_text(a));
  if (!is_vector(b)) throw ShapeError(1, "dot: the second argument must be a vector, not " +
                                             vector_text(b));
  if (a.entries.size() != b.entries.size())
    throw ShapeError(-1, "dot: the vectors have " + std::to_string(a.entries.size()) + " and " +
                             std::to_string(b.entries.size()) + " entries");
  GiNaC::exvector terms;
  for (std::size_t i = 0; i < a.entries.size(); ++i)
    if (!a.entries[i].is_zero() && !b.entries[i].is_zero())
      terms.push_back(a.entries[i] * b.entries[i]);
  return Value::scalar(GiNaC::add(terms));
}

Value skew(const Value& v) {
  require_vector3(v, 0, "skew", "the argument");
  const auto& x = v.entries;
  Value k = square(3);
  k.at(0, 1) = -x[2];
  k.at(0, 2) = x[1];
  k.at(1, 0) = x[2];
  k.at(1, 2) = -x[0];
  k.at(2, 0) = -x[1];
  k.at(2, 1) = x[0];
  return k;
}

Value transpose(const Value& m) {
  Value t{m.cols, m.rows, std::vector<ex>(m.entries.size())};
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < m.cols; ++j) t.at(j, i) = m.at(i, j);
  return t;
}

Value eye(const Value& n, std::size_t max_entries) {
  require_scalar(n, 0, "eye", "the size");
  const ex& e = n.entries[0];
  if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_pos_integer())
    throw ShapeError(0, "eye: the size must be a positive integer");
  const auto& k = GiNaC::ex_to<GiNaC::numeric>(e);
  if (k * k > static_cast<long>(max_entries)) throw ShapeError(0, "eye: matrix too large");
  const auto size = static_cast<std::size_t>(k.to_long());
  Value r = square(size);
  for (std::size_t i = 0; i < size; ++i) r.at(i, i) = 1;
  return r;
}

Value column_of(const Value& m, const Value& j) {
  const std::size_t c = index(j, 1, "col", "column", m.cols, "a " + m.shape() + " matrix");
  Value out{m.rows, 1, {}};
  for (std::size_t i = 0; i < m.rows; ++i) out.entries.push_back(m.at(i, c));
  return out;
}

Value row_of(const Value& m, const Value& i) {
  const std::size_t r = index(i, 1, "row", "row", m.rows, "a " + m.shape() + " matrix");
  Value out{1, m.cols, {}};
  for (std::size_t j = 0; j < m.cols; ++j) out.entries.push_back(m.at(r, j));
  return out;
}

Value entry_of(const Value& m, const Value& i, const Value* j) {
  const std::string of = "a " + m.shape() + " matrix";
  if (!j) {
    if (!is_vector(m))
      throw ShapeError(-1, "entry: a " + m.shape() + " matrix needs a row and a column: entry(M, i, j)");
    return Value::scalar(m.entries[index(i, 1, "entry", "index", m.entries.size(), of)]);
  }
  const std::size_t r = index(i, 1, "entry", "row", m.rows, of);
  const std::size_t c = index(*j, 2, "entry", "column", m.cols, of);
  return Value::scalar(m.at(r, c));
}

}  // namespace harmonid::symbolic
