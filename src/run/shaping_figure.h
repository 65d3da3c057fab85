// The paper's "Using noise" figure: labeled panels of 3D noise, 3D
// turbulence, wood and marble, each the same 2D slice (docs/shaping.md).
#pragma once

#include <string>
#include <vector>

#include "run/comparison.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen {

struct ShapingPanel {
  std::string label;
  Variant variant;
};

// The four panels, in order: noise, turbulence, wood, marble (modified noise,
// 3D; the parameters are docs/shaping.md's).
std::vector<ShapingPanel> shapingPanels();

struct ColorFigure {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // R, G, B interleaved, row-major, display values in [-1, 1]
};

// Renders every panel on the device (options as for the comparison figure)
// and lays them out in a row under their labels; each panel is its PNG
// preview (run/preview.h), gray panels in all three channels.
Result<ColorFigure> renderShapingFigure(const vk::Context& context,
                                        const ComparisonOptions& options);

}  // namespace noisegen
