// The pinned gradient table of the `sphere` gradient set (Perlin 1985 style).
//
// Perlin's noise.c drew its gradients with an unseeded libc random(), which
// differs between C libraries, so the original tables cannot be reproduced.
// noisegen generates its own by a documented procedure (docs/variants.md) and
// pins the result with a checksum test. The GLSL generator and the CPU
// reference both read this one table, as data.
#pragma once

#include <array>

#include <glm/vec4.hpp>

namespace noisegen {

inline constexpr int kSphereTableSize = 256;

// 256 gradients for dimension `dim` (1-4): unused components are 0. For
// dim 1 the x component lies in [-1, 1); for dim >= 2 each entry has unit length
// (rounded to float).
const std::array<glm::vec4, kSphereTableSize>& sphereGradients(int dim);

}  // namespace noisegen
