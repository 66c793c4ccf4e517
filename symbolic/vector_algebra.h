// Vector and matrix algebra of the model language, on exact values (3-vectors are columns):
//     rot(n, t) = cos t I + sin t [u]x + (1 - cos t) u u^T,  u = n / |n|   (Rodrigues)
//     cross(a, b) = a x b,  dot(a, b) = a^T b,  skew(v) = [v]x (so that [v]x w = v x w),
//     transpose(M),  eye(n),  col(M, j),  row(M, i),  entry(M, i, j)  (1-based).
// rot is right-handed: rot(n, t) turns a vector by t counter-clockwise seen from the tip of
// n. |n| is simplified with sin^2 + cos^2 = 1, so rot([sin(A), cos(A), 0], t) needs no root.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "symbolic/model.h"

namespace harmonid::symbolic {

/// A wrong shape or index: `argument` is the 0-based argument at fault (-1: the call).
class ShapeError : public std::runtime_error {
 public:
  ShapeError(int argument, const std::string& what)
      : std::runtime_error(what), argument_(argument) {}
  int argument() const { return argument_; }

 private:
  int argument_;
};

/// Whether `v` is a vector (one row or one column) of `n` entries (any n when n is 0).
bool is_vector(const Value& v, std::size_t n = 0);

/// The column vector of the entries.
Value column(const std::vector<GiNaC::ex>& entries);

Value rotation(const Value& axis, const Value& angle);
Value cross(const Value& a, const Value& b);
Value dot(const Value& a, const Value& b);
Value skew(const Value& v);
Value transpose(const Value& m);
/// `max_entries` bounds n^2.
Value eye(const Value& n, std::size_t max_entries);
Value column_of(const Value& m, const Value& j);
Value row_of(const Value& m, const Value& i);
/// entry(M, i, j); for a vector, entry(v, i) is also accepted (`j` empty).
Value entry_of(const Value& m, const Value& i, const Value* j);

/// |v|^2 with sin(x)^2 replaced by 1 - cos(x)^2, expanded.
GiNaC::ex squared_norm(const Value& v);

}  // namespace harmonid::symbolic
