// Fractal sums on the texture-based splits (docs/splits.md "Fractal sums"),
// on lavapipe through real filtered textures: split `texture` pre-bakes the
// whole sum into its one texture, `factorized` reads its one texture per
// octave. Each against the compute split's sum as the density goes
// 4 -> 8 -> 16 texels per lattice unit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "gpu/split_points.h"
#include "gpu/vulkan_fixture.h"
#include "ref/shaped.h"
#include "run/evaluator.h"
#include "run/lookup_textures.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

using testing::maxDifference;
using testing::parsed;

// Points with cells in +-100000, the range the plain splits' error is measured over.
std::vector<ref::LatticePoint> randomPoints(int dim, int count, std::uint64_t seed) {
  return testing::randomPoints(dim, count, 100000, seed);
}

std::vector<float> evaluate(const Variant& variant, int texelsPerUnit,
                            const std::vector<ref::LatticePoint>& points) {
  SplitOptions options;
  options.texelsPerUnit = texelsPerUnit;
  return testing::evaluate(variant, options, points);
}

// sum_k w_k s^k / sum_k w_k with w_k = gain^k: how much a per-octave error
// that grows as s^k (s = L^2 for a smooth sum, L where |n| has kinks)
// weighs in the normalized sum.
double octaveWeight(const Shaping& s, double growth) {
  double weighted = 0, norm = 0, w = 1, g = 1;
  for (int k = 0; k < s.octaves; ++k, w *= s.gain, g *= growth) {
    weighted += w * g;
    norm += w;
  }
  return weighted / norm;
}

// Linear filtering errs by (1/k)^2 / 8 times the second derivative on a
// smooth function, so fbm's error falls as 1/k^2 with each octave's share
// growing as L^2; turbulence and ridged take |n|, whose kinks at n = 0 the
// filter rounds off within one texel: an error of order |grad n| / k, first
// order, growing as L per octave.
TEST(PrebakedOctaves, ErrorAgainstComputeFallsWithTexelDensity) {
  const struct {
    const char* name;
    double c;  // per-octave constant of the bound (docs/splits.md)
  } cases[] = {
      {"d2-corner-mod61-quintic-texture-fbm-o4-l2-g0.5", 4.0},
      {"d1-edge-mod289-quintic-texture-s3-fbm-o3-l2-g0.5", 1.5},
      {"d1-corner-mod61-quintic-texture-fbm-o4-l2-g0.5", 1.5},
      {"d2-edge-perm-quintic-texture-turbulence-o3-l3-g0.4", 2.0},
      {"d2-corner-mod289-cubic-texture-ridged-o4-l2-g0.5", 2.0},
      {"d3-corner-mod61-quintic-factorized-fbm-o4-l2-g0.5", 4.0},
      {"d4-corner-mod61-quintic-factorized-s5-fbm-o2-l2.5-g0.5", 4.0},
  };
  for (const auto& test : cases) {
    const Variant variant = parsed(test.name);
    Variant compute = variant;
    compute.split = Split::compute;
    const auto points = randomPoints(variant.dim, 20000, 11);
    const auto exact = evaluate(compute, 0, points);
    const bool smooth = variant.shaping.fractal == Fractal::fbm;
    const double lacunarity = variant.shaping.lacunarity;
    const double weight =
        octaveWeight(variant.shaping, smooth ? lacunarity * lacunarity : lacunarity);
    double errors[3];
    int index = 0;
    for (int k : {4, 8, 16}) {
      const double error = maxDifference(evaluate(variant, k, points), exact);
      errors[index++] = error;
      const double bound = test.c * weight / (smooth ? double(k * k) : double(k));
      EXPECT_LE(error, bound) << test.name << " at " << k << " texels per unit";
    }
    EXPECT_LT(errors[1], errors[0]) << test.name;
    EXPECT_LT(errors[2], errors[1]) << test.name;
    std::printf("%-58s max |split - compute|: k=4 %.4f  k=8 %.4f  k=16 %.5f\n", test.name,
                errors[0], errors[1], errors[2]);
  }
}

// The pre-baked texels are the compute sum at the texel points: texel (i, j)
// of a 1D or 2D sum against the CPU reference's fractal at (i / k, j / k).
TEST(PrebakedOctaves, BakedTexelsAreTheReferenceSum) {
  for (const char* name : {"d2-corner-mod61-quintic-texture-s7-fbm-o4-l2-g0.5",
                           "d1-corner-mod61-quintic-texture-ridged-o3-l3-g0.5"}) {
    const Variant variant = parsed(name);
    SplitOptions options;
    options.texelsPerUnit = 2;
    auto baked = bakeLookups(vulkan(), variant, options);
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    ASSERT_EQ(baked->size(), 1u);
    const LookupDesc& desc = (*baked)[0].desc;
    // A pre-baked 1D sum has its own row: its octaves leave the y = 0 line.
    EXPECT_EQ(desc.height, variant.dim == 1 ? 1 : desc.width) << name;
    Variant exact = variant;
    exact.split = Split::compute;
    const int k = desc.texelsPerUnit;
    double worst = 0;
    for (int j = 0; j < desc.height; ++j) {
      for (int i = 0; i < desc.width; ++i) {
        ref::LatticePoint point{
            {i / k, j / k, 0, 0},
            {double(i % k) / k, variant.dim == 2 ? double(j % k) / k : 0.0, 0.0, 0.0}};
        const double expected = ref::fractal(exact, point).value;
        float value;
        std::memcpy(&value,
                    &(*baked)[0].words[std::size_t(j) * std::size_t(desc.pitch()) + std::size_t(i)],
                    sizeof value);
        worst = std::max(worst, std::abs(double(value) - expected));
      }
    }
    EXPECT_LE(worst, 2e-6) << name;
    std::printf("%-52s %dx%d texels, max |texel - reference| %.2e\n", name, desc.width, desc.height,
                worst);
  }
}

// A pattern is applied after the (pre-baked or per-octave) sum, so its
// colour follows the sum's error. Wood's rings are a fract() of the sum, so
// a small error next to a ring's edge flips that point's colour from dark to
// light: the mean difference is compared, not the largest (measured at
// k = 16: 1.2e-2 for the marble, whose phase 2 pi (f x + 2 v) multiplies the
// sum's error by 4 pi; 3.4e-4 for the wood).
TEST(PrebakedOctaves, PatternsReadTheBakedSum) {
  for (const char* name : {"d2-corner-mod61-quintic-texture-fbm-o3-l2-g0.5-marble-f0.25-a2",
                           "d3-corner-mod61-quintic-factorized-wood-f1-a0.35-axisy"}) {
    const Variant variant = parsed(name);
    Variant compute = variant;
    compute.split = Split::compute;
    const auto points = randomPoints(variant.dim, 4000, 12);
    const auto split = evaluate(variant, 16, points);
    const auto exact = evaluate(compute, 0, points);
    ASSERT_EQ(split.size(), exact.size());
    ASSERT_EQ(split.size(), points.size() * 3);  // R, G, B
    double sum = 0;
    for (std::size_t i = 0; i < split.size(); ++i) sum += std::abs(double(split[i]) - exact[i]);
    const double mean = sum / double(split.size());
    EXPECT_LE(mean, 0.03) << name;
    EXPECT_GT(mean, 0.0) << name << ": the texture split equals compute exactly?";
    std::printf("%-62s mean |split - compute| over R, G, B %.2e\n", name, mean);
  }
}

}  // namespace
}  // namespace noisegen
