// The model language: expressions over angles, constants, parameters, groups and
// definitions, evaluated to exact GiNaC values (scalars or matrices).
//
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | power
//   power   := primary ('^' unary)?
//   primary := number | name | name '(' expr (',' expr)* ')' | '(' expr ')' | list
//   list    := '[' expr (',' expr)* ']'            (a column vector)
//            | '[' list (',' list)* ']'            (a matrix written as rows)
//
// Numbers are exact: 7.29e-5 is the rational 729/10^7. `pi` is pi, `deg` is pi/180.
// Functions: sin cos tan sqrt exp (scalar arguments), hcat(...) and vcat(...) (blocks
// side by side / one above the other), and the vector algebra of vector_algebra.h: rot,
// cross, dot, skew, transpose, eye, col, row, entry. `*` is the matrix product in the
// order written; a 1x1 result is a scalar.
#pragma once

#include <map>
#include <string>

#include "symbolic/model.h"

namespace harmonid::symbolic {

/// Bounds that keep hostile input from exhausting time or memory.
struct Limits {
  int max_exponent = 256;           ///< |n| of an integer power
  int max_harmonic = 256;           ///< k of cos(k t) after expansion
  std::size_t max_length = 100000;  ///< characters in one expression
  int max_depth = 200;              ///< nesting of parentheses and calls
  std::size_t max_entries = 100000; ///< entries of one matrix
};

/// Names an expression may use, each bound to its value.
using Scope = std::map<std::string, Value>;

/// Whether `name` is reserved by the language (a function or a built-in constant).
bool is_reserved_name(const std::string& name);

/// Whether `name` is an identifier of the language: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(const std::string& name);

/// Parses and evaluates `text` in `scope`. Throws ExpressionError with the column.
Value evaluate_expression(const std::string& text, const Scope& scope,
                          const Limits& limits = {});

}  // namespace harmonid::symbolic
