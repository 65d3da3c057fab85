// render.comp computes runs of 16 pixels per invocation (32 where cells span
// 32 pixels or more) and hashes a lattice cell once per run; these planes make the runs cross cells
// at every offset (several cells per run, a cell per pixel, several pixels per cell), end mid-run
// (widths that are not multiples of 16), and start inside a larger image (regions), for every
// registry variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "gen/generate.h"
#include "gpu/nan_count.h"
#include "gpu/tolerance.h"
#include "gpu/vulkan_fixture.h"
#include "ref/reference.h"
#include "run/lookup_textures.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::toleranceFor;
using testing::vulkan;

struct PlaneCase {
  const char* name;
  int width;
  int height;
  double scale;
  int regionX;
  int regionY;
};

constexpr PlaneCase kPlanes[] = {
    {"2.7 pixels per cell, width 37", 37, 3, 0.37, 0, 0},
    {"0.6 pixels per cell, region", 21, 2, 1.7, 5, 2},
    {"64 pixels per cell, width 70, region", 70, 2, 1.0 / 64.0, 3, 1},
    // Runs of 32 pixels (NG_WIDE_RUNS): the last one ends in its second
    // half (345 = 10 * 32 + 25), or in its first (301 = 9 * 32 + 13).
    {"32 pixels per cell, width 345", 345, 2, 1.0 / 32.0, 0, 0},
    {"40 pixels per cell, width 301, region", 301, 2, 1.0 / 40.0, 7, 3},
};

// The largest |gpu - cpu| over every pixel of the plane.
double maxErrorOfRender(Renderer& renderer, const Variant& variant, const PlaneParams& params,
                        int height) {
  double maxError = 0;
  int rowsSeen = 0;
  const auto width = static_cast<int>(params.width);
  const Status status =
      renderer.render(params, height, [&](int y, int rows, std::span<const float> values) {
        EXPECT_EQ(values.size(), std::size_t(rows) * std::size_t(width));
        for (int j = 0; j < rows; ++j) {
          for (int i = 0; i < width; ++i) {
            const double expected = ref::noise(variant, samplePoint(params, i, y + j));
            const double actual = values[std::size_t(j) * std::size_t(width) + std::size_t(i)];
            maxError = std::max(maxError, std::abs(actual - expected));
          }
        }
        rowsSeen += rows;
        return okStatus();
      });
  EXPECT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(rowsSeen, height);
  return maxError;
}

TEST(RenderRuns, EveryPixelMatchesTheReferenceWhereRunsCrossCells) {
  double worst = 0;
  for (const Variant& variant : allVariants()) {
    // Filtered-texture splits render per pixel; tests/gpu/splits_test.cpp checks them.
    if (!info(variant.split).exact) continue;
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const PlaneCase& planeCase : kPlanes) {
      Plane plane;
      plane.width = planeCase.width;
      plane.height = planeCase.height;
      plane.origin = {-2.2, 5.1, 0.3, 0.7};
      plane.scale = planeCase.scale;
      plane.regionX = planeCase.regionX;
      plane.regionY = planeCase.regionY;
      const double error =
          maxErrorOfRender(*renderer, variant, planeParams(plane, variant.dim), plane.height);
      EXPECT_LE(error, toleranceFor(variant.dim))
          << canonicalName(variant) << ", " << planeCase.name;
      worst = std::max(worst, error);
    }
  }
  std::printf("runs crossing cells, every variant: max |gpu - cpu| = %.3g\n", worst);
}

// Rows that run obliquely through the lattice (render.comp's pipeline with
// NG_OBLIQUE_ROWS then computes each pixel's cell coefficients afresh) and a
// row along x that starts mid-cell.
TEST(RenderRuns, ObliqueRowsMatchTheReference) {
  double worst = 0;
  for (const Variant& variant : allVariants()) {
    if (!info(variant.split).exact) continue;  // as above
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 40;
    plane.height = 3;
    plane.origin = {1.3, -0.6, 2.2, -1.1};
    PlaneParams params = planeParams(plane, variant.dim);
    const glm::vec4 oblique(0.11f, 0.07f, -0.05f, 0.03f);
    const glm::vec4 across(-0.02f, 0.13f, 0.09f, 0.05f);
    for (int axis = 0; axis < variant.dim; ++axis) {
      params.stepX[axis] = oblique[axis];
      params.stepY[axis] = across[axis];
    }
    const double error = maxErrorOfRender(*renderer, variant, params, plane.height);
    EXPECT_LE(error, toleranceFor(variant.dim)) << canonicalName(variant);
    worst = std::max(worst, error);
  }
  std::printf("oblique rows, every variant: max |gpu - cpu| = %.3g\n", worst);
}

// The run form's pipeline holds one path (specialization constant 0,
// NG_OBLIQUE_ROWS): Renderer picks the oblique pipeline for oblique rows
// (above). Run without the constant, as a user's pipeline would be by
// default, the shader writes NaN for an oblique row rather than values from
// row coefficients that hold only along x, and along x it matches.
TEST(RenderRuns, AlongXPipelineWritesNanForObliqueRows) {
  const Variant variant = *parseVariant("d3-corner-mod61-quintic-compute");
  auto glsl = generateGlsl(variant, GlslOptions{});
  ASSERT_TRUE(glsl.ok()) << glsl.error().message;
  auto spirv = compileCompute(glsl->source, glsl->name);
  ASSERT_TRUE(spirv.ok()) << spirv.error().message;
  auto renderer = Renderer::createFromSpirv(vulkan(), *spirv, variant);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  Plane plane;
  plane.width = 40;
  plane.height = 2;
  plane.origin = {1.3, -0.6, 2.2, 0.0};
  PlaneParams params = planeParams(plane, variant.dim);
  EXPECT_LE(maxErrorOfRender(*renderer, variant, params, plane.height), toleranceFor(3));
  params.stepX[1] = 0.01f;
  EXPECT_EQ(testing::nanCount(*renderer, params, plane.height), plane.width * plane.height);
}

// NG_WIDE_STORES (templates/main/output.glsl: two floats as one 64-bit
// integer and two neighbouring quads as one u64vec4, as noisegen's renderer
// stores on lavapipe) writes the bytes the vec4 stores do, for every run main
// and channel count (1 to 5); emitted shaders keep the vec4 stores unless
// asked.
TEST(RenderRuns, WideStoresWriteTheSameBytes) {
  ASSERT_TRUE(vulkan().shaderInt64());
  const char* const specs[] = {
      "d3-corner-mod61-quintic-compute",
      "d2-value-mod289-quintic-compute",
      "d3-simplex-ashima-mod289-compute",
      "d3-cellular-worley-pcg4d-f1-euclidean-compute",
      "d3-edge-perm-quintic-table",
      "d3-corner-mod61-quintic-factorized",
      "d3-corner-mod61-quintic-compute-fbm-o3-l2-g0.5-deriv",
      "d2-edge-perm-quintic-compute-turbulence-o4-l2-g0.5-marble-f0.75-a0.75-p16",
      "d1-corner-pcg-quintic-compute-ridged-o2-l2-g0.5-deriv",
      // Five channels (4D with derivatives).
      "d4-corner-mod61-quintic-compute-deriv",
  };
  for (const char* spec : specs) {
    const Variant variant = *parseVariant(spec);
    std::vector<float> rendered[2];
    for (int wide = 0; wide < 2; ++wide) {
      GlslOptions options;
      options.wideStores = wide == 1;
      auto glsl = generateGlsl(variant, options);
      ASSERT_TRUE(glsl.ok()) << spec << ": " << glsl.error().message;
      EXPECT_EQ(glsl->source.find("#extension GL_ARB_gpu_shader_int64") != std::string::npos,
                wide == 1)
          << spec;
      auto spirv = compileCompute(glsl->source, glsl->name);
      ASSERT_TRUE(spirv.ok()) << spec << ": " << spirv.error().message;
      std::unique_ptr<LookupTextures> lookups;
      if (variant.split != Split::compute) {
        auto baked = LookupTextures::create(vulkan(), variant, SplitOptions{});
        ASSERT_TRUE(baked.ok()) << spec << ": " << baked.error().message;
        lookups = std::move(*baked);
      }
      auto renderer = Renderer::createFromSpirv(vulkan(), *spirv, variant, std::move(lookups));
      ASSERT_TRUE(renderer.ok()) << spec << ": " << renderer.error().message;
      Plane plane;
      plane.width = 37;
      plane.height = 3;
      plane.origin = {1.3, -0.6, 2.2, 0.4};
      plane.scale = 0.6;
      const Status status = renderer->render(planeParams(plane, variant.dim), plane.height,
                                             [&](int, int, std::span<const float> values) {
                                               rendered[wide].insert(rendered[wide].end(),
                                                                     values.begin(), values.end());
                                               return okStatus();
                                             });
      ASSERT_TRUE(status.ok()) << spec << ": " << status.error().message;
    }
    ASSERT_EQ(rendered[0].size(), rendered[1].size()) << spec;
    ASSERT_FALSE(rendered[0].empty()) << spec;
    EXPECT_EQ(
        std::memcmp(rendered[0].data(), rendered[1].data(), rendered[0].size() * sizeof(float)), 0)
        << spec;
  }
}

}  // namespace
}  // namespace noisegen
