#include "run/tables.h"

#include <cstring>

#include "variant/perm_table.h"
#include "variant/sphere_table.h"

namespace noisegen {

GpuTables makeTables(const Variant& variant) {
  GpuTables tables{};
  const auto& perm = perlinPermutation();
  for (std::size_t i = 0; i < perm.size(); ++i) tables.perm[i] = perm[i];
  const auto& sphere = sphereGradients(variant.dim);
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    for (int c = 0; c < 4; ++c) tables.sphere[i][c] = sphere[i][c];
  }
  return tables;
}

Result<vk::Buffer> createTablesBuffer(const vk::Context& context, const Variant& variant) {
  auto buffer = vk::Buffer::create(context, sizeof(GpuTables), "noise tables uniform buffer",
                                   VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  if (!buffer) return buffer.error();
  const GpuTables tables = makeTables(variant);
  std::memcpy(buffer->data(), &tables, sizeof tables);
  NG_TRY(buffer->flush());
  return buffer;
}

}  // namespace noisegen
