// What a PNG shows of a render (docs/shaping.md "Outputs"): the writers map
// [-1, 1] to 0..255, so each kind of sample is brought into that range here.
//   plain noise, fBm           the value itself
//   turbulence, ridged         2v - 1 (their range is [0, 1])
//   pattern                    RGB, 2c - 1 per component
//   derivatives                the value lit as a bump map: the normal
//                              (-k dY/dx, -k dY/dy, 1), light from the upper left
// EXR and NPY carry the raw channels instead.
#pragma once

#include <span>
#include <vector>

#include "variant/variant.h"

namespace noisegen {

// Channels of the preview: 3 for a pattern, else 1.
int previewChannels(const Variant& variant);

// The preview of `pixels` samples of outputChannels(variant) values each.
std::vector<float> previewPixels(const Variant& variant, std::span<const float> samples);

// How steep the bump of a derivative preview looks (k above).
inline constexpr double kBumpStrength = 0.35;

}  // namespace noisegen
