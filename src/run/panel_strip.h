// A figure of labeled panels side by side (compare's figures), streamed band
// by band like a render, so its memory stays bounded at any panel size.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "run/comparison.h"
#include "run/renderer.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen {

struct StripPanel {
  std::string label;
  Variant variant;
};

struct StripSize {
  int width = 0;
  int height = 0;
};

// A margin around each panel and a label strip above the row.
StripSize stripSize(int panelCount, int panelSide);

// Floats per band of the figure (64 MiB): at --panel 4096 a band is a few
// hundred rows, and the figure never exists whole in memory.
inline constexpr std::size_t kStripBandFloats = std::size_t(16) << 20;

// Rows of the figure in order from the top: `rows * width * channels`
// floats, display values in [-1, 1] (black background, white labels).
// channels 1: each panel's rendered value (one-output variants only);
// channels 3: each panel's preview (run/preview.h), gray in all three.
Status renderStrip(const vk::Context& context, const ComparisonOptions& options,
                   const std::vector<StripPanel>& panels, int channels, const BandSink& sink,
                   std::size_t bandFloats = kStripBandFloats);

}  // namespace noisegen
