// The paper's "Using noise" figure: labeled panels of 3D noise, 3D
// turbulence, wood and marble, each the same 2D slice (docs/shaping.md).
#pragma once

#include <string>
#include <vector>

#include "run/panel_strip.h"

namespace noisegen {

// The four panels, in order: noise, turbulence, wood, marble (modified noise,
// 3D; the parameters are docs/shaping.md's), rendered by run/panel_strip.h
// with three channels: each panel's PNG preview (run/preview.h).
std::vector<StripPanel> shapingPanels();

}  // namespace noisegen
