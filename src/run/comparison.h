// The paper's comparison figure: one labeled panel per preset (original,
// improved, corner, modified), each the same 2D slice of 3D noise.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace noisegen {

struct StripPanel;

struct ComparisonOptions {
  int panel = 256;                        // each panel is panel x panel pixels
  glm::dvec4 origin{0.0, 0.0, 0.5, 0.0};  // the slice z = 0.5 by default
  double scale = 1.0 / 32.0;              // lattice units per pixel
};

// Every preset at dim 3, under its name, in registry order (rendered by
// run/panel_strip.h with one channel: the noise values themselves).
std::vector<StripPanel> comparisonPanels();

}  // namespace noisegen
