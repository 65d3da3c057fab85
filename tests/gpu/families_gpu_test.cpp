// The families on lavapipe: the `ashima` preset against webgl-noise's
// snoise (rewritten from its definitions in bench/custom/, run through the
// bench's custom-function harness on the same device), and simplex and value
// noise far from the origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "bench/gpu_bench.h"
#include "compile/compile.h"
#include "gpu/tolerance.h"
#include "gpu/vulkan_fixture.h"
#include "ref/reference.h"
#include "run/plane.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<float> renderAll(Renderer& renderer, const Plane& plane) {
  std::vector<float> out;
  const Status status = renderer.render(plane, [&](int, int, std::span<const float> values) {
    out.insert(out.end(), values.begin(), values.end());
    return okStatus();
  });
  EXPECT_TRUE(status.ok()) << status.error().message;
  return out;
}

// The largest |gpu - cpu| over the plane's pixels.
double worstError(Renderer& renderer, const Variant& variant, const Plane& plane) {
  const PlaneParams params = planeParams(plane, variant.dim);
  const std::vector<float> values = renderAll(renderer, plane);
  double worst = 0.0;
  for (int j = 0; j < plane.height; ++j) {
    for (int i = 0; i < plane.width; ++i) {
      const double expected = ref::noise(variant, samplePoint(params, i, j));
      worst =
          std::max(worst, std::abs(double(values[std::size_t(j * plane.width + i)]) - expected));
    }
  }
  return worst;
}

// A webgl-noise user who swaps its snoise for noisegen's `ashima` preset
// gets the same picture: within 2e-6 on the same device.
TEST(FamiliesGpu, AshimaPresetMatchesWebglNoiseOnTheSameDevice) {
  for (int dim : {2, 3, 4}) {
    bench::CustomFunction function;
    function.sourceName = std::string(NOISEGEN_SOURCE_DIR) + "/bench/custom/webgl_snoise" +
                          std::to_string(dim) + ".glsl";
    function.source = readFile(function.sourceName);
    ASSERT_FALSE(function.source.empty()) << function.sourceName;
    function.entry = "snoise" + std::to_string(dim);
    function.dim = dim;
    auto glsl = bench::generateCustomGlsl(function);
    ASSERT_TRUE(glsl.ok()) << glsl.error().message;
    auto spirv = compileCompute(*glsl, function.sourceName);
    ASSERT_TRUE(spirv.ok()) << spirv.error().message;
    const Variant ashima =
        variantFromPreset(**findNamed(presets(), "ashima", "preset", "preset"), dim);
    auto theirs = Renderer::createFromSpirv(vulkan(), *spirv, ashima);
    ASSERT_TRUE(theirs.ok()) << theirs.error().message;
    auto ours = Renderer::create(vulkan(), ashima);
    ASSERT_TRUE(ours.ok()) << ours.error().message;
    Plane plane;
    plane.width = 256;
    plane.height = 256;
    // Not on a dyadic grid: at points that are exactly vertices of the
    // skewed lattice (-0.5, 1.5, 0.5 is one) webgl-noise's float floor of
    // the skewed position can land in the neighbouring simplex, where it
    // returns up to 0.78 instead of 0; noisegen skews the integer cell
    // exactly (docs/variants.md "simplex"). And near the origin: webgl-noise
    // works on the float position, whose rounding (2^-24 of |p|) its
    // gradients (up to about 5 per unit) carry into the value; noisegen
    // keeps the cell in integers. Over |p| < 2 that is a few 1e-7; at
    // |p| = 9 already 7e-6 (measured).
    plane.origin = {-0.9123, -0.7345, 0.4321, 0.0};
    plane.scale = 1.0 / 139.7;
    const std::vector<float> a = renderAll(*theirs, plane);
    const std::vector<float> b = renderAll(*ours, plane);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::abs(double(a[i]) - double(b[i])));
      largest = std::max(largest, std::abs(double(a[i])));
    }
    EXPECT_LE(worst, 2e-6) << dim << "D";
    EXPECT_GT(largest, 0.5) << dim << "D";
    std::printf("ashima %dD vs webgl-noise snoise on lavapipe: max |difference| = %.3g\n", dim,
                worst);
  }
}

// The skew of the integer cell is exact, so simplex noise renders far from
// the origin as well as near it.
TEST(FamiliesGpu, RendersFarFromTheOriginMatchTheReference) {
  for (const char* name : {"d3-simplex-edge-perm-compute", "d4-simplex-ashima-mod289-compute",
                           "d2-simplex-corner-pcg-compute", "d3-value-xxhash32-quintic-compute"}) {
    auto variant = parseVariant(name);
    ASSERT_TRUE(variant.ok());
    auto renderer = Renderer::create(vulkan(), *variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 64;
    plane.height = 16;
    // Off the dyadic grid: there ties between offsets pick the simplex, and
    // float and double can break a tie differently (harmless where the
    // kernels end at the simplices' faces, a jump of about 3e-3 with
    // Gustavson's r^2 = 0.6 in 3D).
    plane.origin = {123456789.3717, -987654321.2113, 500000000.4567, -300000000.8123};
    plane.scale = 1.0 / 15.3;
    EXPECT_LE(worstError(*renderer, *variant, plane), testing::toleranceFor(variant->dim)) << name;
  }
}

// templates/simplex/render.comp cuts each run of 16 pixels into segments,
// one per simplex it crosses, counted from the row's affine skewed
// coordinates, and keeps a slot per corner across segments (a corner's
// kernel covers the pixels from where it enters to where it leaves). Rows
// along each axis and along the diagonal (where the
// axes' offsets move together, so only the cell faces end a segment), at
// scales from a segment per run to several per pixel, widths that end
// mid-run, a region, and the kernels that end past their simplices' faces
// (Gustavson's r^2 = 0.6 in 3D and 4D, where a pixel given the wrong
// simplex would be off by up to about 3e-3). Within a segment a pixel's
// point is the segment's first point plus j steps, which differs from the
// pixel's own float position (what the reference evaluates) by a few ulp of
// |p|; the planes keep |p| below 32, where that stays within the tolerance
// (docs/performance.md, "The families").
TEST(FamiliesGpu, SimplexRunSegmentsMatchTheReference) {
  struct Row {
    const char* name;
    glm::vec4 stepX;
    glm::vec4 stepY;
  };
  const Row rows[] = {
      {"along x", {1.0f / 64.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 1.0f / 61.0f, 0.0f, 0.0f}},
      {"along y", {0.0f, 1.0f / 27.0f, 0.0f, 0.0f}, {0.013f, 0.0f, 0.031f, 0.0f}},
      {"along the last axis", {0.0f, 0.0f, 0.0f, 0.051f}, {0.021f, 0.017f, 0.0f, 0.0f}},
      {"along the diagonal", {0.03f, 0.03f, 0.03f, 0.03f}, {0.07f, -0.05f, 0.0f, 0.0f}},
      {"long steps", {0.45f, -0.2f, 0.15f, 0.1f}, {0.1f, 0.6f, -0.2f, 0.0f}},
  };
  double worst = 0.0;
  // Every dimension, kernels ending at the simplices' faces (r^2 = 0.5) and
  // past them (0.6), expensive and cheap hashes.
  for (const char* name : {"d1-simplex-corner-perm-compute", "d2-simplex-edge-perm-compute",
                           "d3-simplex-edge-perm-compute", "d4-simplex-edge-perm-compute",
                           "d3-simplex-ashima-mod289-compute", "d1-simplex-corner-pcg-compute",
                           "d2-simplex-corner-mod61-compute", "d3-simplex-corner-xxhash32-compute",
                           "d4-simplex-corner-pcg-compute"}) {
    auto variant = parseVariant(name);
    ASSERT_TRUE(variant.ok()) << name;
    auto renderer = Renderer::create(vulkan(), *variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const Row& row : rows) {
      Plane plane;
      plane.width = std::string_view(row.name) == "long steps" ? 37 : 203;
      plane.height = 4;
      plane.regionX = 5;
      plane.regionY = 1;
      plane.origin = {-3.4121, 1.7733, 0.5317, -2.0919};
      PlaneParams params = planeParams(plane, variant->dim);
      for (int axis = 0; axis < 4; ++axis) {
        const bool used = axis < variant->dim;
        params.stepX[axis] = used ? row.stepX[axis] : 0.0f;
        params.stepY[axis] = used ? row.stepY[axis] : 0.0f;
      }
      const int lastAxis = variant->dim - 1;
      if (std::string_view(row.name) == "along the last axis") params.stepX[lastAxis] = 0.051f;
      double error = 0.0;
      const Status status = renderer->render(
          params, plane.height, [&](int y, int count, std::span<const float> values) {
            for (int j = 0; j < count; ++j) {
              for (int i = 0; i < plane.width; ++i) {
                const double expected = ref::noise(*variant, samplePoint(params, i, y + j));
                const double actual = values[std::size_t(j * plane.width + i)];
                error = std::max(error, std::abs(actual - expected));
              }
            }
            return okStatus();
          });
      ASSERT_TRUE(status.ok()) << status.error().message;
      EXPECT_LE(error, testing::toleranceFor(variant->dim)) << name << ", " << row.name;
      worst = std::max(worst, error);
    }
  }
  std::printf("simplex run segments: max |gpu - cpu| = %.3g\n", worst);
}

// The default plane (origin (0, 0, 0.5, 0.5)) puts pixels exactly on
// simplex faces: on row j, pixel j has equal x and y offsets. Where kernels
// reach past their simplices (r^2 = 0.6) such a pixel must get the simplex
// the reference's tie rule gives it, or it is off by up to about 3e-3; the
// exactly located segments of templates/simplex/run_segments.glsl do that
// (a walk through the faces, as run_walk.glsl does where kernels end with
// their simplices, does not: 1.7e-3 at 1/64, 8.7e-4 at 0.003). At 0.5 and 1
// lattice units per pixel float and double break some ties differently, so
// those scales are left out, and at 0.37 the plane is cut to keep |p| below
// 32 (FamiliesGpu.SimplexRunSegmentsMatchTheReference says why).
TEST(FamiliesGpu, SimplexRunsGiveFacePixelsTheReferenceSimplex) {
  for (const char* name : {"d3-simplex-edge-perm-compute", "d4-simplex-edge-perm-compute",
                           "d4-simplex-ashima-mod289-compute", "d3-simplex-ashima-mod289-compute",
                           "d2-simplex-edge-perm-compute", "d3-simplex-corner-pcg-compute"}) {
    auto variant = parseVariant(name);
    ASSERT_TRUE(variant.ok()) << name;
    auto renderer = Renderer::create(vulkan(), *variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const double scale : {1.0 / 64.0, 0.003, 0.37}) {
      Plane plane;
      plane.width = scale < 0.1 ? 301 : 80;
      plane.height = 77;
      plane.origin = {0.0, 0.0, 0.5, 0.5};
      plane.scale = scale;
      const double worst = worstError(*renderer, *variant, plane);
      EXPECT_LE(worst, testing::toleranceFor(variant->dim)) << name << " at scale " << scale;
    }
  }
}

// Where the walk would cross simplices between pixels, the renderer takes
// each pixel on its own (NG_LONG_STEPS, over half a lattice unit per
// pixel): just under and just over that step, and far over it (1000 units,
// where the walk would cross tens of thousands of faces per run and a run
// spans thousands of cells, so each pixel's cell is skewed exactly), the
// walk's variants and the segments' (r^2 = 0.6) agree with the reference.
TEST(FamiliesGpu, SimplexRunsMatchTheReferenceAtLongSteps) {
  for (const char* name : {"d3-simplex-ashima-mod289-compute", "d2-simplex-edge-perm-compute",
                           "d4-simplex-corner-pcg-compute", "d1-simplex-corner-pcg-compute",
                           "d3-simplex-edge-perm-compute", "d4-simplex-ashima-mod289-compute"}) {
    auto variant = parseVariant(name);
    ASSERT_TRUE(variant.ok()) << name;
    auto renderer = Renderer::create(vulkan(), *variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const double scale : {0.49, 0.51, 1000.0}) {
      Plane plane;
      plane.width = 37;
      plane.height = 5;
      plane.origin = {0.3717, -1.2113, 0.4567, -0.8123};
      plane.scale = scale;
      const double worst = worstError(*renderer, *variant, plane);
      // At 1000 units a pixel's float position is good to about 3e-5 of a
      // unit, and the reference evaluates that same float position.
      EXPECT_LE(worst, testing::toleranceFor(variant->dim)) << name << " at scale " << scale;
    }
  }
}

}  // namespace
}  // namespace noisegen
