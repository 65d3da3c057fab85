// The paper's comparison figure: one labeled panel per preset (original,
// improved, corner, modified), each the same 2D slice of 3D noise.
#pragma once

#include <string>
#include <vector>

#include "run/plane.h"
#include "util/result.h"
#include "vk/context.h"

namespace noisegen {

struct Figure {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // one channel, row-major, values in [-1, 1]
};

struct ComparisonOptions {
  int panel = 256;                        // each panel is panel x panel pixels
  glm::dvec4 origin{0.0, 0.0, 0.5, 0.0};  // the slice z = 0.5 by default
  double scale = 1.0 / 32.0;              // lattice units per pixel
};

// Renders every preset at `dim` 3 on the device and lays the panels out in a
// row, each under its name.
Result<Figure> renderComparison(const vk::Context& context, const ComparisonOptions& options);

}  // namespace noisegen
