// Cellular noise on lavapipe (docs/variants.md "cellular"): every feature
// and metric against the CPU reference (evaluator and the render's run
// reuse), derivatives, tiling across the seam, and the `ashima-cellular`
// preset against webgl-noise's cellular (rewritten from its definitions in
// bench/custom/, run through the bench's custom-function harness on the
// same device). One dispatch per variant and test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "bench/gpu_bench.h"
#include "compile/compile.h"
#include "gpu/tolerance.h"
#include "gpu/vulkan_fixture.h"
#include "ref/cellular.h"
#include "ref/shaped.h"
#include "run/evaluator.h"
#include "run/plane.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::toleranceFor;
using testing::vulkan;

std::vector<ref::LatticePoint> randomPoints(int count, double range, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-range, range);
  std::vector<ref::LatticePoint> points;
  for (int i = 0; i < count; ++i) {
    ref::LatticePoint point =
        ref::splitPoint({coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng)});
    // The GPU sees the fraction rounded to float; evaluate the CPU there too.
    for (int axis = 0; axis < 4; ++axis) {
      point.frac[axis] = double(std::min(float(point.frac[axis]), std::nextafter(1.0f, 0.0f)));
    }
    points.push_back(point);
  }
  return points;
}

Variant named(const char* name) {
  auto variant = parseVariant(name);
  EXPECT_TRUE(variant.ok()) << name;
  return *variant;
}

// Where F1 and F2 (almost) tie, float and double may pick different
// nearest points: the cell value then differs by a jump, which is no error.
bool nearTie(const Variant& variant, const ref::LatticePoint& point) {
  Variant second = variant;
  second.cellular.feature = Feature::f2;
  const ref::CellularSearch s = ref::cellularSearch(second, point);
  return s.f2 - s.f1 < 1e-4;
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

// Every feature with every metric, and a jitter below 1 with each
// small-range hash, evaluated at 2048 random points.
TEST(CellularGpu, EveryFeatureAndMetricMatchesTheReference) {
  const auto points = randomPoints(2048, 1e4, 21);
  // Every pair in 3D; in 2D and 4D each feature and each metric once.
  std::vector<Variant> variants;
  for (int dim : {2, 3, 4}) {
    for (std::size_t f = 0; f < features().size(); ++f) {
      for (std::size_t m = 0; m < metrics().size(); ++m) {
        if (dim != 3 && (f + m + std::size_t(dim)) % metrics().size() != 0) continue;
        Variant v = named("d2-cellular-worley-pcg4d-f1-euclidean-compute");
        v.dim = dim;
        v.cellular.feature = features()[f].value;
        v.cellular.metric = metrics()[m].value;
        variants.push_back(v);
      }
    }
  }
  for (const char* name : {"d3-cellular-worley-mod61-f2-euclidean-compute-j0.5-s3",
                           "d2-cellular-worley-perm-f2f1-manhattan-compute-j0.75",
                           "d4-cellular-worley-mod289-cell-chebyshev-compute-j0",
                           "d3-cellular-ashima-mod289-f2-euclidean-compute-s11"}) {
    variants.push_back(named(name));
  }
  for (const Variant& variant : variants) {
    auto evaluator = Evaluator::create(vulkan(), variant);
    ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
    auto values = evaluator->evaluate(points);
    ASSERT_TRUE(values.ok()) << values.error().message;
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = ref::noise(variant, points[i]);
      const double error = std::abs(double((*values)[i]) - expected);
      if (variant.cellular.feature == Feature::cell && error > 1e-6 && nearTie(variant, points[i]))
        continue;
      worst = std::max(worst, error);
    }
    EXPECT_LE(worst, toleranceFor(variant.dim)) << canonicalName(variant);
    std::printf("%s: max |gpu - cpu| = %.3g\n", canonicalName(variant).c_str(), worst);
  }
}

// The render shader's reuse of a run's points and its far-search fallback:
// a plane across a few hundred cells equals the reference pixel for pixel.
TEST(CellularGpu, RendersMatchTheReference) {
  for (const char* name : {"d3-cellular-worley-pcg4d-f1-euclidean-compute",
                           "d2-cellular-worley-pcg4d-f2-euclidean-compute",
                           "d4-cellular-worley-pcg4d-f2f1-manhattan-compute",
                           "d3-cellular-worley-mod61-cell-chebyshev-compute-j0.5",
                           "d3-cellular-worley-pcg4d-f2-squared-compute-s4",
                           "d2-cellular-ashima-mod289-f1-euclidean-compute"}) {
    const Variant variant = named(name);
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 256;
    plane.height = 64;
    plane.origin = {-7.3, 3.1, 0.37, -0.6};
    plane.scale = 1.0 / 13.0;
    const PlaneParams params = planeParams(plane, variant.dim);
    const std::vector<float> values = renderAll(*renderer, plane);
    double worst = 0.0;
    for (int j = 0; j < plane.height; ++j) {
      for (int i = 0; i < plane.width; ++i) {
        const ref::LatticePoint point = samplePoint(params, i, j);
        const double error =
            std::abs(double(values[std::size_t(j * plane.width + i)]) - ref::noise(variant, point));
        if (variant.cellular.feature == Feature::cell && error > 1e-6 && nearTie(variant, point))
          continue;
        worst = std::max(worst, error);
      }
    }
    EXPECT_LE(worst, toleranceFor(variant.dim)) << name;
    std::printf("%s render: max |gpu - cpu| = %.3g\n", name, worst);
  }
}

// The analytic gradient the shader writes equals the reference's (which
// tests/unit/cellular_test.cpp checks against central differences), and so
// do fractal sums of cellular noise.
TEST(CellularGpu, DerivativesMatchTheReference) {
  const auto points = randomPoints(2048, 100.0, 22);
  for (const char* name : {"d3-cellular-worley-pcg4d-f1-euclidean-compute-deriv",
                           "d2-cellular-worley-pcg4d-f2-squared-compute-deriv",
                           "d4-cellular-worley-pcg4d-f2f1-euclidean-compute-deriv",
                           "d3-cellular-worley-mod289-f1-manhattan-compute-deriv",
                           "d2-cellular-worley-pcg4d-f2-chebyshev-compute-deriv",
                           "d3-cellular-worley-pcg4d-f1-euclidean-compute-fbm-o3-l2-g0.5-deriv",
                           "d2-cellular-worley-mod61-f2f1-euclidean-compute-ridged-o2-l3-g0.5"}) {
    const Variant variant = named(name);
    auto evaluator = Evaluator::create(vulkan(), variant);
    ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
    auto values = evaluator->evaluate(points);
    ASSERT_TRUE(values.ok()) << values.error().message;
    const int channels = evaluator->channels();
    ASSERT_EQ(channels, variant.shaping.derivatives ? 1 + variant.dim : 1);
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (nearTie(variant, points[i])) continue;
      const ref::Sample expected = ref::sample(variant, points[i]);
      for (int c = 0; c < channels; ++c) {
        const double got = (*values)[i * std::size_t(channels) + std::size_t(c)];
        const double error = std::abs(got - expected.channels[std::size_t(c)]);
        // The sign of a component of the displacement flips a manhattan or
        // chebyshev gradient where that component is 0.
        if (c > 0 && error > 1e-3 && variant.cellular.metric != Metric::euclidean &&
            variant.cellular.metric != Metric::squared)
          continue;
        worst = std::max(worst, error);
      }
    }
    EXPECT_LE(worst, 1e-4) << name;
    std::printf("%s: max |gpu - cpu| over value and gradient = %.3g\n", name, worst);
  }
}

// With --period 3 a render two periods wide repeats exactly: column i and
// column i + 3 units right are the same float, and so across the seam.
TEST(CellularGpu, PeriodTilesAcrossTheSeam) {
  for (const char* name : {"d2-cellular-worley-pcg4d-f1-euclidean-compute-p3",
                           "d3-cellular-worley-mod289-f2f1-euclidean-compute-p3",
                           "d4-cellular-worley-perm-cell-manhattan-compute-p3"}) {
    const Variant variant = named(name);
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 96;  // two periods at 16 pixels per unit
    plane.height = 96;
    plane.origin = {-3.0, 6.0, 0.25, 0.75};
    plane.scale = 1.0 / 16.0;
    const std::vector<float> values = renderAll(*renderer, plane);
    int differing = 0;
    for (int j = 0; j < 48; ++j) {
      for (int i = 0; i < 48; ++i) {
        const float v = values[std::size_t(j * 96 + i)];
        differing += v != values[std::size_t(j * 96 + i + 48)];
        differing += v != values[std::size_t((j + 48) * 96 + i)];
      }
    }
    EXPECT_EQ(differing, 0) << name;
    // The noise is not constant (the comparison could not fail otherwise).
    EXPECT_NE(values[0], values[17]) << name;
  }
}

// A webgl-noise user who swaps its cellular for noisegen's
// `ashima-cellular` preset gets the same F1 and F2: within 2e-6 on the
// same device.
TEST(CellularGpu, AshimaPresetMatchesWebglNoiseOnTheSameDevice) {
  for (int dim : {2, 3}) {
    for (Feature feature : {Feature::f1, Feature::f2}) {
      bench::CustomFunction function;
      function.sourceName = std::string(NOISEGEN_SOURCE_DIR) + "/bench/custom/webgl_cellular" +
                            std::to_string(dim) + ".glsl";
      std::ifstream in(function.sourceName);
      std::stringstream text;
      text << in.rdbuf();
      function.source = text.str();
      ASSERT_FALSE(function.source.empty()) << function.sourceName;
      function.entry = "cellular" + std::to_string(dim) + (feature == Feature::f1 ? "_f1" : "_f2");
      function.dim = dim;
      auto glsl = bench::generateCustomGlsl(function);
      ASSERT_TRUE(glsl.ok()) << glsl.error().message;
      auto spirv = compileCompute(*glsl, function.sourceName);
      ASSERT_TRUE(spirv.ok()) << spirv.error().message;
      Variant ours =
          variantFromPreset(**findNamed(presets(), "ashima-cellular", "preset", "preset"), dim);
      ours.cellular.feature = feature;
      auto theirs = Renderer::createFromSpirv(vulkan(), *spirv, ours);
      ASSERT_TRUE(theirs.ok()) << theirs.error().message;
      auto mine = Renderer::create(vulkan(), ours);
      ASSERT_TRUE(mine.ok()) << mine.error().message;
      Plane plane;
      plane.width = 256;
      plane.height = 256;
      // Near the origin: webgl-noise works on the float position, whose
      // rounding (2^-24 of |p|) enters its distances; noisegen keeps the
      // cell in integers.
      plane.origin = {-0.9123, -0.7345, 0.4321, 0.0};
      plane.scale = 1.0 / 139.7;
      const std::vector<float> a = renderAll(*theirs, plane);
      const std::vector<float> b = renderAll(*mine, plane);
      ASSERT_EQ(a.size(), b.size());
      double worst = 0.0, largest = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, std::abs(double(a[i]) - double(b[i])));
        largest = std::max(largest, double(a[i]));
      }
      EXPECT_LE(worst, 2e-6) << dim << "D " << info(feature).name;
      EXPECT_GT(largest, 0.5) << dim << "D " << info(feature).name;
      std::printf(
          "ashima-cellular %dD %s vs webgl-noise cellular on lavapipe: max |difference| "
          "= %.3g\n",
          dim, std::string(info(feature).name).c_str(), worst);
    }
  }
}

}  // namespace
}  // namespace noisegen
