// The texture-based splits on lavapipe, through real filtered textures: the
// baked texels against the CPU reference, and each split's error against the
// compute split as the density goes 4 -> 8 -> 16 texels per lattice unit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "gpu/split_points.h"
#include "gpu/vulkan_fixture.h"
#include "ref/factorized.h"
#include "ref/reference.h"
#include "run/bake.h"
#include "run/evaluator.h"
#include "run/lookup_textures.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

using testing::evaluate;
using testing::maxDifference;
using testing::parsed;
using testing::randomPoints;

// The GPU bake against the CPU reference of the same texel function.
TEST(SplitsGpu, BakedTexelsMatchTheReference) {
  for (const char* name :
       {"d3-corner-mod61-quintic-factorized", "d4-edge-mod289-cubic-factorized",
        "d3-sphere-mod61-quintic-factorized-s9", "d2-corner-mod61-quintic-texture",
        "d1-edge-perm-quintic-texture-s3", "d1-corner-mod289-cubic-texture"}) {
    const Variant variant = parsed(name);
    SplitOptions options;
    options.texelsPerUnit = 3;  // not a power of two: fractions are rounded to float
    auto baked = bakeLookups(vulkan(), variant, options);
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    ASSERT_EQ(baked->size(), 1u);
    const LookupData& data = (*baked)[0];
    const LookupDesc& desc = data.desc;
    const int k = desc.texelsPerUnit;
    double worst = 0;
    for (int j = 0; j < desc.height; ++j) {
      for (int i = 0; i < desc.width; ++i) {
        const glm::ivec2 cell{i / k, j / k};
        const glm::dvec2 f{double(float(i % k) / float(k)), double(float(j % k) / float(k))};
        glm::dvec3 expected{0.0};
        if (variant.split == Split::factorized) {
          expected = ref::factorTexel(variant, cell, f);
        } else {
          expected.x = ref::noise(desc.bakeVariant,
                                  ref::LatticePoint{{cell.x, cell.y, 0, 0}, {f.x, f.y, 0, 0}});
        }
        const std::size_t texel = std::size_t(j) * std::size_t(desc.pitch()) + std::size_t(i);
        for (int c = 0; c < int(desc.named.size()); ++c) {
          float value;
          std::memcpy(&value, &data.words[texel * std::size_t(desc.channels) + std::size_t(c)],
                      sizeof value);
          worst = std::max(worst, std::abs(double(value) - expected[c]));
        }
      }
    }
    EXPECT_LE(worst, 2e-6) << name;
    std::printf("%s: %dx%d bake, max |gpu - cpu| = %.3g\n", name, desc.width, desc.height, worst);
  }
}

struct Density {
  int texelsPerUnit;
  double maxError;
};

// Linear filtering of a smooth function sampled at spacing 1/k errs by about
// (1/k)^2 / 8 times its second derivative: the bound is C / k^2, with C from
// the measured curvature of each split's texture (the error table of
// docs/splits.md; measured C is 1.5-2.8).
TEST(SplitsGpu, ErrorAgainstComputeFallsWithTexelDensity) {
  const struct {
    const char* name;
    double c;
  } cases[] = {
      {"d1-corner-mod61-quintic-texture", 1.5},    {"d1-edge-mod289-quintic-texture", 1.5},
      {"d2-corner-mod61-quintic-texture", 4.0},    {"d2-edge-perm-quintic-texture", 4.0},
      {"d3-corner-mod61-quintic-factorized", 4.0}, {"d3-edge-mod289-quintic-factorized", 4.0},
      {"d4-corner-mod61-quintic-factorized", 4.0}, {"d4-corner-mod289-cubic-factorized-s5", 4.0},
  };
  for (const auto& test : cases) {
    const Variant variant = parsed(test.name);
    Variant compute = variant;
    compute.split = Split::compute;
    const auto points = randomPoints(variant.dim, 20000, 100000, 7);
    const auto exact = evaluate(compute, {}, points);
    std::vector<Density> measured;
    for (int k : {4, 8, 16}) {
      SplitOptions options;
      options.texelsPerUnit = k;
      const double error = maxDifference(evaluate(variant, options, points), exact);
      measured.push_back({k, error});
      EXPECT_LE(error, test.c / (k * k)) << test.name << " at " << k << " texels per unit";
    }
    EXPECT_LT(measured[1].maxError, measured[0].maxError) << test.name;
    EXPECT_LT(measured[2].maxError, measured[1].maxError) << test.name;
    std::printf("%-40s max |split - compute|: k=4 %.4f  k=8 %.4f  k=16 %.5f\n", test.name,
                measured[0].maxError, measured[1].maxError, measured[2].maxError);
  }
}

// Half floats round each texel to 11 significant bits: the error stops
// falling with density near 1e-3 (|noise| < 2).
TEST(SplitsGpu, HalfFloatTexturesStayNearTheFloatError) {
  const Variant variant = parsed("d3-corner-mod61-quintic-factorized");
  Variant compute = variant;
  compute.split = Split::compute;
  const auto points = randomPoints(3, 20000, 1000, 8);
  const auto exact = evaluate(compute, {}, points);
  for (int k : {4, 16}) {
    SplitOptions single;
    single.texelsPerUnit = k;
    SplitOptions half = single;
    half.format = TextureFormat::float16;
    const double singleError = maxDifference(evaluate(variant, single, points), exact);
    const double halfError = maxDifference(evaluate(variant, half, points), exact);
    EXPECT_LE(halfError, singleError + 4e-3) << k;
    std::printf("d3 factorized k=%d: float32 %.5f, float16 %.5f\n", k, singleError, halfError);
  }
}

// 'One 2D texture for both 1D and 2D': 1D reads row 0 of the 2D texture.
TEST(SplitsGpu, OneDimensionalTextureIsRowZeroOfTheTwoDimensional) {
  const Variant line = parsed("d1-corner-mod61-quintic-texture-s4");
  Variant plane = line;
  plane.dim = 2;
  auto points = randomPoints(1, 5000, 10000, 9);
  const auto a = evaluate(line, {}, points);
  const auto b = evaluate(plane, {}, points);  // y = 0: cell 0, fraction 0
  ASSERT_EQ(a.size(), points.size());
  EXPECT_EQ(a, b);
}

// A lattice point samples a texel centre, but the normalized coordinate
// (x k + 0.5) / N is rounded to float, so the filter may blend in up to about
// N 2^-24 of the neighbour (N up to 4624 here): near 0, not exactly 0.
TEST(SplitsGpu, NearZeroAtLatticePoints) {
  std::vector<ref::LatticePoint> lattice;
  for (int i = -30; i <= 30; ++i)
    lattice.push_back({glm::ivec4(i, 5 - i, i * 7, -i), glm::dvec4(0.0)});
  for (const Variant& variant : allVariants()) {
    if (info(variant.split).exact) continue;
    // Value noise's lattice points carry their hashed value instead.
    const std::vector<float> values = evaluate(variant, {}, lattice);
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      const double expected =
          info(variant.family).zeroAtLattice ? 0.0 : ref::noise(variant, lattice[i]);
      ASSERT_LE(std::abs(values[i] - expected), 1e-4) << canonicalName(variant);
    }
  }
}

// The render path binds the same textures: a factorized render against the
// compute render of the same plane.
TEST(SplitsGpu, FactorizedRenderIsWithinTheBoundOfTheComputeRender) {
  const Variant variant = parsed("d3-corner-mod61-quintic-factorized");
  Variant compute = variant;
  compute.split = Split::compute;
  Plane plane;
  plane.width = 200;
  plane.height = 100;
  plane.origin = {-1e6 + 0.3, 12.5, 7.25, 0.0};
  plane.scale = 1.0 / 37.0;
  std::vector<std::vector<float>> images;
  for (const Variant& each : {variant, compute}) {
    SplitOptions options;
    options.texelsPerUnit = 8;
    auto renderer = Renderer::create(vulkan(), each, {}, options);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    std::vector<float> values;
    ASSERT_TRUE(renderer
                    ->render(plane,
                             [&](int, int, std::span<const float> band) {
                               values.insert(values.end(), band.begin(), band.end());
                               return okStatus();
                             })
                    .ok());
    if (each.split != Split::compute) {
      EXPECT_GT(renderer->timings().bakeMs, 0.0);
    }
    images.push_back(std::move(values));
  }
  const double error = maxDifference(images[0], images[1]);
  EXPECT_LE(error, 4.0 / 64.0);
  EXPECT_GT(error, 0.0);  // it does read the texture
}

// templates/split/render.comp (per pixel, 16 columns per invocation, rows
// padded to 16) evaluates each pixel as eval does: widths that are not a
// multiple of 16, regions and oblique rows give the evaluator's values at
// the same points.
TEST(SplitsGpu, PerPixelRenderEqualsTheEvaluatorAtThePixels) {
  for (const char* name :
       {"d1-edge-perm-quintic-texture", "d2-corner-mod61-quintic-texture-s3",
        "d3-corner-mod289-cubic-factorized", "d4-sphere-mod61-quintic-factorized-s2"}) {
    const Variant variant = parsed(name);
    auto renderer = Renderer::create(vulkan(), variant);
    auto evaluator = Evaluator::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok() && evaluator.ok()) << name;
    for (int shape = 0; shape < 3; ++shape) {
      Plane plane;
      plane.width = shape == 0 ? 37 : 40;
      plane.height = 5;
      plane.origin = {-2.2, 5.1, 0.3, 0.7};
      plane.scale = shape == 0 ? 1.0 / 2.7 : 0.13;
      if (shape == 1) {
        plane.regionX = 3;
        plane.regionY = 2;
      }
      PlaneParams params = planeParams(plane, variant.dim);
      if (shape == 2) {
        const glm::vec4 oblique(0.11f, 0.07f, -0.05f, 0.03f);
        const glm::vec4 across(-0.02f, 0.13f, 0.09f, 0.05f);
        for (int axis = 0; axis < variant.dim; ++axis) {
          params.stepX[axis] = oblique[axis];
          params.stepY[axis] = across[axis];
        }
      }
      std::vector<float> rendered;
      const Status status =
          renderer->render(params, plane.height, [&](int, int, std::span<const float> band) {
            rendered.insert(rendered.end(), band.begin(), band.end());
            return okStatus();
          });
      ASSERT_TRUE(status.ok()) << status.error().message;
      std::vector<ref::LatticePoint> points;
      for (int j = 0; j < plane.height; ++j) {
        for (int i = 0; i < plane.width; ++i) points.push_back(samplePoint(params, i, j));
      }
      auto values = evaluator->evaluate(points);
      ASSERT_TRUE(values.ok());
      ASSERT_EQ(values->size(), rendered.size());
      double worst = 0;
      for (std::size_t i = 0; i < rendered.size(); ++i) {
        worst = std::max(worst, std::abs(double(rendered[i]) - double((*values)[i])));
      }
      EXPECT_LE(worst, 1e-6) << name << " shape " << shape;
    }
  }
}

// Split table reads Perlin's permutation and the gradients from textures but
// evaluates the compute split's float arithmetic: equal values, both layouts,
// every perm variant, seeds included. float16 holds the tables exactly for
// corner and edge gradients (0 to 255 and +-1), not for sphere gradients.
TEST(SplitsGpu, TableEqualsComputeExactly) {
  int compared = 0;
  for (const Variant& base : allVariants()) {
    if (base.split != Split::table) continue;
    const auto points = randomPoints(base.dim, 4096, 10000, 12);
    for (std::uint32_t seed : {0u, 5u}) {
      Variant variant = base;
      variant.seed = seed;
      Variant compute = variant;
      compute.split = Split::compute;
      const auto expected = evaluate(compute, {}, points);
      for (TableLayout layout : {TableLayout::gems, TableLayout::plain}) {
        for (TextureFormat format : {TextureFormat::float32, TextureFormat::float16}) {
          if (format == TextureFormat::float16 && variant.gradient == Gradient::sphere) continue;
          SplitOptions options;
          options.tableLayout = layout;
          options.format = format;
          const auto values = evaluate(variant, options, points);
          ASSERT_EQ(values.size(), expected.size());
          int mismatches = 0;
          for (std::size_t i = 0; i < values.size(); ++i) mismatches += values[i] != expected[i];
          EXPECT_EQ(mismatches, 0) << canonicalName(variant) << " " << tableLayoutName(layout)
                                   << " " << textureFormatName(format);
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * 2 * 2 * (2 * 2 + 1) *
                          2);  // dims, fades, seeds, (corner+edge) x 2 formats + sphere, layouts
}

// bake output round-trips: the EXR read back holds the GPU buffer's words bit
// for bit (float32 and float16, odd widths with a padded pitch included), and
// rendering from it equals rendering from textures baked in place.
TEST(SplitsGpu, BakedExrReadsBackBitExactly) {
  const auto folder = std::filesystem::path(::testing::TempDir()) / "ng-bake-roundtrip";
  std::filesystem::create_directories(folder);
  for (const char* name :
       {"d3-corner-mod61-quintic-factorized", "d4-edge-mod289-cubic-factorized-s2",
        "d1-edge-mod61-quintic-texture", "d2-corner-perm-quintic-texture-s8",
        "d3-edge-perm-quintic-table-s4", "d2-sphere-perm-cubic-table"}) {
    for (TextureFormat format : {TextureFormat::float32, TextureFormat::float16}) {
      const Variant variant = parsed(name);
      SplitOptions options;
      options.texelsPerUnit = 3;
      options.format = format;
      auto baked = bakeLookups(vulkan(), variant, options);
      ASSERT_TRUE(baked.ok()) << baked.error().message;
      const auto path =
          folder / (std::string(name) + "-" + std::string(textureFormatName(format)) + ".exr");
      const Status written = writeBake(path, variant, options, *baked);
      ASSERT_TRUE(written.ok()) << written.error().message;
      EXPECT_TRUE(std::filesystem::exists(sidecarPath(path)));
      auto back = readBake(path, variant);
      ASSERT_TRUE(back.ok()) << back.error().message;
      EXPECT_EQ(back->variant, canonicalName(variant));
      EXPECT_EQ(back->options.texelsPerUnit, 3);
      EXPECT_EQ(back->options.format, format);
      ASSERT_EQ(back->lookups.size(), baked->size());
      for (std::size_t i = 0; i < baked->size(); ++i) {
        EXPECT_EQ(back->lookups[i].words, (*baked)[i].words)
            << name << " " << textureFormatName(format);
      }

      auto uploaded = LookupTextures::upload(vulkan(), back->lookups);
      ASSERT_TRUE(uploaded.ok()) << uploaded.error().message;
      auto fromFile = Renderer::create(vulkan(), variant, {}, options, std::move(*uploaded));
      auto inPlace = Renderer::create(vulkan(), variant, {}, options);
      ASSERT_TRUE(fromFile.ok() && inPlace.ok());
      Plane plane;
      plane.width = 64;
      plane.height = 48;
      plane.origin = {3.3, -7.1, 2.6, 1.2};
      plane.scale = 0.11;
      std::vector<float> a;
      std::vector<float> b;
      for (auto [renderer, out] : {std::pair{&*fromFile, &a}, std::pair{&*inPlace, &b}}) {
        ASSERT_TRUE(renderer
                        ->render(plane,
                                 [&, out = out](int, int, std::span<const float> band) {
                                   out->insert(out->end(), band.begin(), band.end());
                                   return okStatus();
                                 })
                        .ok());
      }
      EXPECT_EQ(a, b) << name;
    }
  }
  // A variant the file does not hold is refused, naming both.
  const auto path = folder / "d3-corner-mod61-quintic-factorized-float32.exr";
  auto other = readBake(path, parsed("d3-corner-mod289-quintic-factorized"));
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find("d3-corner-mod61-quintic-factorized"), std::string::npos);
  // Factorized textures do not depend on the seed.
  EXPECT_TRUE(readBake(path, parsed("d3-corner-mod61-quintic-factorized-s77")).ok());
}

}  // namespace
}  // namespace noisegen
