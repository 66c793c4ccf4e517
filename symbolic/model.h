// The measurement model of a test stand, as loaded from a model file.
//
// Each channel c is a scalar measurement that is affine in the parameters x:
//     I_c(t; k, x) = sum_p  h_{c,p}(t; k) x_p  +  u_c(t; k)
// where t are the angles (program angles vary between positions, fixed angles keep one
// value for a program) and k the known constants. The regressors h_{c,p} are
// trigonometric polynomials in the program angles (seed paper, eq. (1)).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "symbolic/claim.h"
#include "symbolic/errors.h"

namespace harmonid::symbolic {

/// Bounds that keep hostile input from exhausting time or memory. Each has a command-line
/// option that raises it (harmonid --max-exponent N, ...); docs/robustness.md, "Limits", lists them.
struct Limits {
  int max_exponent = 256;            ///< |n| of an integer power in an expression
  int max_harmonic = 256;            ///< k of cos(k t) in a regressor, also as reached by
                                     ///< products and powers (sin(100 t)^3 reaches 300)
  std::size_t max_length = 100000;   ///< characters in one expression
  int max_depth = 200;               ///< nesting of parentheses and calls
  std::size_t max_entries = 100000;  ///< entries of one matrix
  std::size_t max_terms = 100000;    ///< terms of a measurement multiplied out, and of the
                                     ///< harmonic normal form of one regressor
  std::size_t max_parameters = 500;  ///< parameters of a model
};

// Descriptions and titles are for the reports. A model file gives each as one string, used
// for every language, or as {en: ..., ru: ...}; the field without a suffix is English and
// the _ru field Russian (the English text where the file gives none).

struct Angle {
  std::string name;
  std::string latex;
  std::string description;
  std::string description_ru;
  bool fixed = false;       ///< keeps one value for a whole program
  double min_deg = 0.0;     ///< range of the stand, degrees
  double max_deg = 360.0;
  /// A discrete program angle (a mounting of the instrument block): the only values a
  /// program may give it, degrees, in the order written; empty for a continuous angle.
  std::vector<double> values_deg;
  std::vector<GiNaC::numeric> values_exact;  ///< the same values, exact (rational degrees)
  GiNaC::realsymbol symbol;

  bool discrete() const { return !values_deg.empty(); }
  /// The index of `degrees` in values_deg (modulo 360 deg, to 1e-9 deg), if it is one.
  std::optional<std::size_t> value_index(double degrees) const;
};

struct Constant {
  std::string name;
  std::string latex;
  std::string description;
  std::string description_ru;
  std::string unit;         ///< e.g. deg/h (the `unit` key); empty when not given
  std::string unit_ru;
  std::string value_text;   ///< as written; empty when no value is given
  GiNaC::ex value;          ///< expression in other constants, pi, deg; empty when none
  GiNaC::realsymbol symbol;
};

struct Parameter {
  std::string name;
  std::string group;
  std::string latex;
  bool interest = true;
  std::optional<double> typical;  ///< a typical magnitude (the `typical:` map)
  std::string unit;               ///< e.g. deg/h/g (the `units:` map); empty when not given
  std::string unit_ru;
  std::string description;        ///< what the parameter is (the `descriptions` map); empty when not given
  std::string description_ru;
  GiNaC::realsymbol symbol;
};

struct Group {
  std::string name;
  std::string description;     ///< what the group's parameters are (the `descriptions` map)
  std::string description_ru;
  std::vector<std::size_t> members;  ///< indices into Model::parameters
};

/// A scalar or a matrix (row-major); a 1x1 matrix is a scalar.
struct Value {
  std::size_t rows = 1;
  std::size_t cols = 1;
  std::vector<GiNaC::ex> entries;

  static Value scalar(const GiNaC::ex& e) { return Value{1, 1, {e}}; }
  bool is_scalar() const { return rows == 1 && cols == 1; }
  const GiNaC::ex& at(std::size_t i, std::size_t j) const { return entries[i * cols + j]; }
  GiNaC::ex& at(std::size_t i, std::size_t j) { return entries[i * cols + j]; }
  std::string shape() const { return std::to_string(rows) + "x" + std::to_string(cols); }
};

/// A quantity a report's position table shows at each position (`quantities:`), e.g. the
/// Earth rate and gravity along an instrument axis, or the axis itself: an expression in the
/// angles and constants, a scalar or a column; parameters in it are taken at zero (the
/// nominal geometry).
struct Quantity {
  std::string name;
  std::string text;  ///< as written
  std::string latex;
  std::string description;
  std::string description_ru;
  std::string unit;
  std::string unit_ru;
  Value value;
};

struct Definition {
  std::string name;
  std::string text;  ///< as written (a scalar) or empty for a matrix written as rows
  std::vector<std::string> entry_texts;  ///< a matrix's entries as written, row-major
  Value value;
};

struct Channel {
  std::string name;
  std::string text;          ///< the expression as written
  GiNaC::ex expression;      ///< built from the expression, definitions substituted
                             ///< (with `linearize`, its first-order expansion)
  GiNaC::ex exact;           ///< with `linearize`: the expression before the expansion;
                             ///< the dropped part is exact - expression
  std::optional<double> noise;  ///< standard deviation
  int line = 0;              ///< where the expression is written (1-based; 0 unknown)
  int column = 0;
  /// A model with a discrete angle holds one copy of each written channel per value of
  /// it, that value substituted exactly: `base` names the written channel, `mounting` the
  /// discrete angle and the index of the value (the copy measures only at positions that
  /// give the angle that value). Empty for a model without discrete angles.
  std::string base;
  struct Mounting {
    std::size_t angle = 0;  ///< index into Model::angles
    std::size_t value = 0;  ///< index into its values_deg
  };
  std::optional<Mounting> mounting;
};

/// One entry of the reference list (`references:`): the first is the source the report
/// cites as [1]. Each field is a text in English and Russian; `year` may be empty.
struct Reference {
  std::string authors;
  std::string authors_ru;
  std::string title;
  std::string title_ru;
  std::string where;     ///< the journal, publisher or series, with volume and pages
  std::string where_ru;
  std::string year;
};

struct Model {
  std::string name;
  std::string title;
  std::string title_ru;
  std::string source;
  std::string source_ru;
  std::vector<Reference> references;  ///< the reference list, the source first (`references:`)
  std::string file;  ///< where it was loaded from

  std::vector<Angle> angles;
  std::vector<Constant> constants;
  std::vector<Parameter> parameters;
  std::vector<Group> groups;
  std::vector<Definition> definitions;
  std::vector<Channel> channels;
  bool linearize = false;  ///< channels replaced by their first-order expansion at x = 0
  std::vector<Claim> claims;  ///< the source's checkable statements (`claims:`), in order
  std::vector<Quantity> quantities;  ///< shown per position in the reports (`quantities:`)
  Limits limits;  ///< the bounds it was loaded with, kept for the analyses

  std::optional<std::size_t> find_angle(const std::string& name) const;
  std::optional<std::size_t> find_constant(const std::string& name) const;
  std::optional<std::size_t> find_parameter(const std::string& name) const;

  /// Indices of the program (non-fixed) angles, in declaration order.
  std::vector<std::size_t> program_angles() const;

  /// The discrete angle (one with `values`), if the model has one.
  std::optional<std::size_t> discrete_angle() const;

  /// The channels measured at one position: every channel, divided by the number of
  /// values of the discrete angle (each position picks one copy of each written channel).
  std::size_t channels_per_position() const;

  /// Whether channel `c` measures at a position that gives the discrete angle
  /// `degrees` (always true for a channel that is no mounting copy).
  bool measures_at(std::size_t c, double degrees) const;

  /// The channels one position measures, by name, in the order written: the channels, or
  /// for a model with a discrete angle the written channels its copies come from (`base`:
  /// W_X, not W_X@M=90). A data CSV has one column for each.
  std::vector<std::string> written_channels() const;

  /// The channel that written channel `w` (an index into written_channels()) is at a
  /// position that gives the discrete angle `degrees`: the copy of its value; `w` itself
  /// for a model without a discrete angle. std::invalid_argument for a value that is not
  /// one of the angle's (the program reader rejects those with their line and column).
  std::size_t channel_copy(std::size_t w, double degrees) const;

  /// Numeric values of the constants (radians for angles inside expressions), with
  /// `overrides` (name -> value) replacing written values. Throws InputError when a
  /// constant has no value, its value is not finite, or the values refer to each other
  /// in a cycle.
  std::map<std::string, double> constant_values(
      const std::map<std::string, double>& overrides = {}) const;

  /// Throws InputError (place: the file, `--set NAME`) when a name of `overrides` is not a
  /// constant of the model.
  void check_overrides(const std::map<std::string, double>& overrides) const;
};

}  // namespace harmonid::symbolic
