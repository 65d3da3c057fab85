// The constant tables a variant's shader reads from its uniform buffer
// (templates/tables.glsl): Perlin's permutation and the sphere gradients.
#pragma once

#include <cstdint>

#include "util/result.h"
#include "variant/variant.h"
#include "vk/buffer.h"
#include "vk/context.h"

namespace noisegen {

// std140 layout of NgTables.
struct GpuTables {
  std::uint32_t perm[256];  // uvec4 perm[64]
  float sphere[256][4];     // vec4 sphere[256]
};
static_assert(sizeof(GpuTables) == 1024 + 4096);

GpuTables makeTables(const Variant& variant);

// A uniform buffer holding makeTables(variant).
Result<vk::Buffer> createTablesBuffer(const vk::Context& context, const Variant& variant);

}  // namespace noisegen
