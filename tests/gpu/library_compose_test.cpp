// Libraries that compose (issue 17, item 6): three libraries of different
// variants, each with its own prefix, included into one compute shader,
// compiled by glslang and run on lavapipe; their values equal the CPU
// reference (what `noisegen eval --backend cpu` prints). Two of them read a
// tables uniform buffer, one placed by `emit --binding` (GlslOptions) and one
// by a macro the includer defines before the library, the way a lygia user
// configures a file.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "gen/generate.h"
#include "ref/reference.h"
#include "ref/shaped.h"
#include "run/tables.h"
#include "variant/variant.h"
#include "vk/buffer.h"
#include "vk/compute.h"
#include "vulkan_fixture.h"

namespace noisegen {
namespace {

using testing::vulkan;

Variant parsed(const std::string& name) {
  auto variant = parseVariant(name);
  EXPECT_TRUE(variant.ok()) << name;
  return variant.ok() ? *variant : Variant{};
}

std::string library(const Variant& variant, const std::string& prefix, int tablesBinding) {
  GlslOptions options;
  options.form = ShaderForm::library;
  options.prefix = prefix;
  if (tablesBinding >= 0) options.bindings["tables"] = tablesBinding;
  auto glsl = generateGlsl(variant, options);
  EXPECT_TRUE(glsl.ok()) << (glsl.ok() ? "" : glsl.error().message);
  return glsl.ok() ? glsl->source : "";
}

TEST(LibraryCompose, ThreeLibrariesInOneShader) {
  const Variant a = parsed("d3-edge-perm-quintic-compute");                    // improved: tables
  const Variant b = parsed("d2-sphere-perm-cubic-compute-s5");                 // original: tables
  const Variant c = parsed("d3-corner-mod61-quintic-compute-fbm-o4-l2-g0.5");  // no resources
  const std::string libA = library(a, "na_", 1);
  const std::string libB = library(b, "nb_", -1);
  const std::string libC = library(c, "nc_", -1);
  // Each library names its own guard and bindings; nothing of ng_ is left.
  for (const std::string* lib : {&libA, &libB, &libC}) {
    EXPECT_EQ(lib->find("ng_"), std::string::npos);
    EXPECT_EQ(lib->find("NG_"), std::string::npos);
    EXPECT_EQ(lib->find("NOISEGEN_LIBRARY_INCLUDED"), std::string::npos);
  }
  EXPECT_NE(libA.find("set 0, binding 1: uniform buffer"), std::string::npos) << libA;
  EXPECT_NE(libB.find("#ifndef NB_TABLES_BINDING"), std::string::npos) << libB;
  EXPECT_NE(libC.find("// Bindings: none"), std::string::npos);

  const std::string shader =
      "#version 450\n" + libA +
      // The includer moves b's tables before including it.
      "#define NB_TABLES_BINDING 2\n" + libB + libC +
      // Including one again is harmless: its guard skips it.
      libC +
      "layout(local_size_x = 64) in;\n"
      "layout(std430, set = 0, binding = 0) buffer Points { vec4 points[]; };\n"
      "layout(std430, set = 0, binding = 3) buffer Values { float values[]; };\n"
      "layout(push_constant) uniform Push { uint count; } push;\n"
      "void main() {\n"
      "  uint i = gl_GlobalInvocationID.x;\n"
      "  if (i >= push.count) return;\n"
      "  vec4 p = points[i];\n"
      "  values[3u * i] = na_noise3(p.xyz);\n"
      "  values[3u * i + 1u] = nb_noise2(p.xy);\n"
      "  values[3u * i + 2u] = nc_noise3(p.xyz);\n"
      "}\n";
  auto spirv = compileCompute(shader, "three libraries");
  ASSERT_TRUE(spirv.ok()) << spirv.error().message << "\n" << shader;

  const std::array<VkDescriptorType, 4> types{
      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
      VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  auto kernel = vk::ComputeKernel::create(vulkan(), *spirv, types, 4);
  ASSERT_TRUE(kernel.ok()) << kernel.error().message;
  const std::uint32_t count = 4096;
  auto points = vk::Buffer::create(vulkan(), count * 16, "points");
  auto values = vk::Buffer::create(vulkan(), count * 12, "values");
  auto tablesA = createTablesBuffer(vulkan(), a);
  auto tablesB = createTablesBuffer(vulkan(), b);
  ASSERT_TRUE(points.ok() && values.ok() && tablesA.ok() && tablesB.ok());
  std::mt19937 random(17);
  std::uniform_real_distribution<float> coordinate(-40.0f, 40.0f);
  std::vector<float> p(count * 4);
  for (float& x : p) x = coordinate(random);
  std::memcpy(points->data(), p.data(), p.size() * sizeof(float));
  ASSERT_TRUE(points->flush().ok());
  kernel->bindBuffer(0, *points);
  kernel->bindBuffer(1, *tablesA);
  kernel->bindBuffer(2, *tablesB);
  kernel->bindBuffer(3, *values);
  auto dispatcher = vk::Dispatcher::create(vulkan());
  ASSERT_TRUE(dispatcher.ok());
  std::array<std::byte, 4> push;
  std::memcpy(push.data(), &count, 4);
  ASSERT_TRUE(dispatcher->run(*kernel, count / 64, 1, push).ok());
  ASSERT_TRUE(values->invalidate().ok());
  const auto* got = static_cast<const float*>(values->data());

  double worst[3] = {0, 0, 0};
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::dvec4 q(p[4 * i], p[4 * i + 1], p[4 * i + 2], 0.0);
    const double want[3] = {
        ref::sample(a, ref::splitPoint(q)).channels[0],
        ref::sample(b, ref::splitPoint(glm::dvec4(q.x, q.y, 0.0, 0.0))).channels[0],
        ref::sample(c, ref::splitPoint(q)).channels[0]};
    for (int k = 0; k < 3; ++k) {
      worst[k] = std::max(worst[k], std::abs(double(got[3 * i + std::uint32_t(k)]) - want[k]));
    }
  }
  std::printf("[ compose  ] three libraries vs the CPU reference: %.2e %.2e %.2e\n", worst[0],
              worst[1], worst[2]);
  // Float evaluation at |p| <= 40 against the double reference.
  for (double w : worst) EXPECT_LT(w, 2e-5);
}

}  // namespace
}  // namespace noisegen
