// The row/column artifact of lattice noise: how much more the value changes
// from one pixel row to the next where the pair straddles a lattice line
// (y crosses an integer) than elsewhere, for rows and for columns; and the
// same for the second difference, which shows creases (a jump of the second
// derivative at cell faces, the cubic fade's defect) that bump maps light.
// Issue 17 describes the first measure (fBm "row-to-row difference at
// lattice rows against the median").
#pragma once

#include <optional>
#include <span>

#include "analyze/field.h"

namespace noisegen::analyze {

struct LatticeLines {
  // Mean over lattice row pairs of D_j = mean_i |v(i, j + 1) - v(i, j)|,
  // over the median of D_j over every row pair; likewise for columns. No
  // value when the fields have no lattice line, or no row pairs (1D).
  std::optional<double> rows;
  std::optional<double> columns;
  // Mean over the rows j whose stencil j - 1, j, j + 1 straddles a lattice
  // line of C_j = mean_i |v(i, j + 1) - 2 v(i, j) + v(i, j - 1)|, over the
  // mean of C_j over every row (not the median: a texture split's filtered
  // noise is linear between texel lines, so most C_j are 0); likewise for
  // columns.
  std::optional<double> creaseRows;
  std::optional<double> creaseColumns;
};

LatticeLines latticeLines(std::span<const Field> fields);

}  // namespace noisegen::analyze
