// The families on lavapipe: the `ashima` preset against webgl-noise's
// snoise (rewritten from its definitions in bench/custom/, run through the
// bench's custom-function harness on the same device), and simplex and value
// noise far from the origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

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
    const PlaneParams params = planeParams(plane, variant->dim);
    const std::vector<float> values = renderAll(*renderer, plane);
    double worst = 0.0;
    for (int j = 0; j < plane.height; ++j) {
      for (int i = 0; i < plane.width; ++i) {
        const double expected = ref::noise(*variant, samplePoint(params, i, j));
        worst =
            std::max(worst, std::abs(double(values[std::size_t(j * plane.width + i)]) - expected));
      }
    }
    EXPECT_LE(worst, testing::toleranceFor(variant->dim)) << name;
  }
}

}  // namespace
}  // namespace noisegen
