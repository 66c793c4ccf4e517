// Exact linear algebra over the field of rational functions in the constants (and the
// half-angle tangents of free fixed angles), by Gauss-Jordan elimination with every entry
// brought to normal form, so that a zero is recognized as zero.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace harmonid::symbolic {

using ExMatrix = std::vector<std::vector<GiNaC::ex>>;

struct Echelon {
  std::size_t rank = 0;
  std::vector<std::size_t> pivot_cols;  ///< column of each pivot row
  std::vector<std::size_t> pivot_rows;  ///< row of the input each pivot came from
  GiNaC::ex minor = 1;  ///< det of the rank x rank submatrix on those rows and columns
  ExMatrix reduced;     ///< rank rows of the reduced row echelon form
};

/// Row-reduces `a` (any number of rows, `ncols` columns), taking pivot columns in
/// `col_order` (all columns in natural order when empty).
Echelon echelon(const ExMatrix& a, std::size_t ncols, const std::vector<std::size_t>& col_order = {});

/// A basis of {x : a x = 0}: one vector per free column, with 1 there.
ExMatrix null_space(const Echelon& e, std::size_t ncols);

/// The rank alone.
std::size_t exact_rank(const ExMatrix& a, std::size_t ncols);

/// Size of an expression tree, to prefer simple pivots.
std::size_t expression_size(const GiNaC::ex& e);

}  // namespace harmonid::symbolic
