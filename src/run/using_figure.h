// The paper's "Using noise" figure: labeled panels of 3D noise, 3D
// turbulence, wood and marble, each the same 2D slice (docs/using.md).
#pragma once

#include <string>
#include <vector>

#include "run/comparison.h"
#include "spec/spec.h"
#include "util/result.h"
#include "vk/context.h"

namespace noisegen {

struct UsingPanel {
  std::string label;
  Spec spec;
};

// The four panels, in order: noise, turbulence, wood, marble (modified noise,
// 3D; the parameters are docs/using.md's).
std::vector<UsingPanel> usingPanels();

struct ColorFigure {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // R, G, B interleaved, row-major, display values in [-1, 1]
};

// Renders every panel on the device (options as for the comparison figure)
// and lays them out in a row under their labels; each panel is its PNG
// preview (run/preview.h), gray panels in all three channels.
Result<ColorFigure> renderUsingFigure(const vk::Context& context, const ComparisonOptions& options);

}  // namespace noisegen
