// Errors of the three tiers (docs/robustness.md, "Errors"):
//  - a contract breach inside harmonid is an assertion;
//  - an expected mathematical outcome (rank deficiency, a degenerate case) is a result;
//  - bad user input is an InputError: it names the file, the key path and, where known,
//    the line and column, and the command line turns it into exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace harmonid {

/// Where in a user's file something is: all parts optional.
struct Place {
  std::string file;      ///< path as the user gave it
  std::string key_path;  ///< e.g. "definitions.Hg[1][2]" (indices are 0-based)
  int line = 0;          ///< 1-based; 0 when unknown
  int column = 0;        ///< 1-based; 0 when unknown

  /// "file:line:column: key.path" with the unknown parts left out.
  std::string str() const;
};

/// Bad user input: one line, naming the place and what is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(Place place, const std::string& what);
  const Place& place() const { return place_; }
  const std::string& detail() const { return detail_; }

 private:
  Place place_;
  std::string detail_;
};

/// An error in an expression, before its place in the file is known: the 1-based
/// column inside the expression text. The model loader turns it into an InputError.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(int column, const std::string& what)
      : std::runtime_error(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

}  // namespace harmonid
