#include "run/preview.h"

#include <algorithm>
#include <cmath>

namespace noisegen {

int previewChannels(const Variant& variant) {
  return variant.shaping.pattern != Pattern::none ? 3 : 1;
}

std::vector<float> previewPixels(const Variant& variant, std::span<const float> samples) {
  const Shaping& s = variant.shaping;
  const auto channels = static_cast<std::size_t>(outputChannels(s, variant.dim));
  const std::size_t pixels = samples.size() / channels;
  std::vector<float> out;
  out.reserve(pixels * static_cast<std::size_t>(previewChannels(variant)));
  // Light from the upper left, above the surface (image y runs down).
  const double lx = -0.5, ly = -0.5, lz = std::sqrt(0.5);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* sample = samples.data() + i * channels;
    if (s.pattern != Pattern::none) {
      for (int c = 0; c < 3; ++c) out.push_back(2.0f * sample[c] - 1.0f);
    } else if (s.derivatives) {
      const double dx = kBumpStrength * sample[1];
      const double dy = variant.dim >= 2 ? kBumpStrength * sample[2] : 0.0;
      const double length = std::sqrt(dx * dx + dy * dy + 1.0);
      const double lit = (-dx * lx - dy * ly + lz) / length;
      out.push_back(static_cast<float>(2.0 * std::max(lit, 0.0) - 1.0));
    } else if (s.fractal == Fractal::turbulence || s.fractal == Fractal::ridged) {
      out.push_back(2.0f * sample[0] - 1.0f);
    } else {
      out.push_back(sample[0]);
    }
  }
  return out;
}

}  // namespace noisegen
