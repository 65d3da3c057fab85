// A sampled 2D field, what every measurement of noisegen analyze reads: a
// render of one slice (or synthetic data in the tests), with where its
// pixels lie in lattice space.
#pragma once

#include <span>

namespace noisegen::analyze {

struct Field {
  int width = 0;
  int height = 0;
  std::span<const float> values;  // row-major, width * height
  double scale = 1.0;             // lattice units per pixel (frequencies are per lattice unit)
  // Lattice position of pixel (0, 0), for finding the pixel rows and columns
  // that straddle a lattice line.
  double originX = 0.0;
  double originY = 0.0;
  // Rows are consecutive pieces of one 1D signal (1D variants): spectra are
  // taken per row, and only measurements along x apply.
  bool rowsOnly = false;
};

}  // namespace noisegen::analyze
