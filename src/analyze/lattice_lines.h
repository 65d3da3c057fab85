// The row/column artifact of lattice noise: how much more the value changes
// from one pixel row to the next where the pair straddles a lattice line
// (y crosses an integer) than elsewhere. Issue 17 found fBm showing lines
// there (row-to-row difference at lattice rows 2.6x the median, 1.2x for
// plain noise); this is that measure, for rows and for columns.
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
};

LatticeLines latticeLines(std::span<const Field> fields);

}  // namespace noisegen::analyze
