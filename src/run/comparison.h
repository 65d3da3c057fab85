// The paper's comparison figure: one labeled panel per preset (original,
// improved, corner, modified), each the same 2D slice of 3D noise.
#pragma once

#include <string>
#include <vector>

#include "run/plane.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen {

struct Figure {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // one channel, row-major, values in [-1, 1]
};

// One panel: its label and the variant it renders.
struct ComparisonPanel {
  std::string label;
  Variant variant;
};

// The paper's presets (original, improved, corner, modified) at dim 3.
std::vector<ComparisonPanel> paperPanels();
// The families side by side at dim 3: gradient (modified), value (mod289,
// quintic), simplex (Gustavson's preset) and ashima (webgl-noise's).
std::vector<ComparisonPanel> familyPanels();

struct ComparisonOptions {
  int panel = 256;                        // each panel is panel x panel pixels
  glm::dvec4 origin{0.0, 0.0, 0.5, 0.0};  // the slice z = 0.5 by default
  double scale = 1.0 / 32.0;              // lattice units per pixel
  std::vector<ComparisonPanel> panels;    // empty: paperPanels()
};

// Renders every panel's variant on the device and lays the panels out in a
// row, each under its label.
Result<Figure> renderComparison(const vk::Context& context, const ComparisonOptions& options);

}  // namespace noisegen
