// GPU (lavapipe) against the CPU reference, for every registry variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "gpu/tolerance.h"
#include "gpu/vulkan_fixture.h"
#include "ref/reference.h"
#include "run/comparison.h"
#include "run/evaluator.h"
#include "run/panel_strip.h"
#include "run/renderer.h"
#include "run/shaping_figure.h"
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
    glm::dvec4 p{coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng)};
    ref::LatticePoint point = ref::splitPoint(p);
    // The GPU sees the fraction rounded to float; evaluate the CPU there too.
    // (Rounding can reach 1.0f; keep the point inside its cell.)
    for (int axis = 0; axis < 4; ++axis) {
      point.frac[axis] = std::min(double(float(point.frac[axis])), std::nextafter(1.0, 0.0));
      point.frac[axis] = double(std::min(float(point.frac[axis]), std::nextafter(1.0f, 0.0f)));
    }
    points.push_back(point);
  }
  return points;
}

TEST(Gpu, RenderOf256x256MatchesReference) {
  for (const char* presetName : {"modified", "improved"}) {
    const Variant variant =
        variantFromPreset(**findNamed(presets(), presetName, "preset", "preset"), 3);
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 256;
    plane.height = 256;
    plane.origin = {-3.25, 1.5, 0.5, 0.0};
    plane.scale = 1.0 / 32.0;
    const PlaneParams params = planeParams(plane, variant.dim);
    double maxError = 0;
    int rowsSeen = 0;
    const Status status =
        renderer->render(plane, [&](int y, int rows, std::span<const float> values) {
          for (int j = 0; j < rows; ++j) {
            for (int i = 0; i < plane.width; ++i) {
              const double expected = ref::noise(variant, samplePoint(params, i, y + j));
              maxError = std::max(
                  maxError, std::abs(double(values[std::size_t(j * plane.width + i)]) - expected));
            }
          }
          rowsSeen += rows;
          return okStatus();
        });
    ASSERT_TRUE(status.ok()) << status.error().message;
    EXPECT_EQ(rowsSeen, plane.height);
    EXPECT_LE(maxError, 1e-6) << presetName;
    RecordProperty(std::string("max_error_") + presetName, std::to_string(maxError));
    std::printf("%s 3D render 256x256: max |gpu - cpu| = %.3g\n", presetName, maxError);
  }
}

TEST(Gpu, EveryVariantMatchesReferenceAtRandomPoints) {
  const auto points = randomPoints(4096, 1e4, 11);
  double worst[5] = {0, 0, 0, 0, 0};
  for (Variant variant : allVariants()) {
    // Texture-based approximations have their own bounds (tests/gpu/splits_test.cpp).
    if (!info(variant.split).exact) continue;
    for (std::uint32_t seed : {0u, 5u}) {
      variant.seed = seed;
      auto evaluator = Evaluator::create(vulkan(), variant);
      ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
      auto values = evaluator->evaluate(points);
      ASSERT_TRUE(values.ok()) << values.error().message;
      double maxError = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        maxError =
            std::max(maxError, std::abs(double((*values)[i]) - ref::noise(variant, points[i])));
      }
      EXPECT_LE(maxError, toleranceFor(variant.dim)) << canonicalName(variant);
      worst[variant.dim] = std::max(worst[variant.dim], maxError);
    }
  }
  for (int dim = 1; dim <= 4; ++dim) {
    std::printf("dim %d: max |gpu - cpu| over all variants = %.3g (bound %.3g)\n", dim, worst[dim],
                toleranceFor(dim));
  }
}

TEST(Gpu, IntegerHashesAreBitExact) {
  std::vector<ref::LatticePoint> cells = randomPoints(4096, 1e6, 12);
  for (int x = -70; x <= 70; ++x)
    cells.push_back({glm::ivec4(x, -x, 2 * x, x * x), glm::dvec4(0.0)});
  cells.push_back({glm::ivec4(2147483647, -2147483647 - 1, 0, 1), glm::dvec4(0.0)});
  for (const HashInfo& hash : hashes()) {
    for (int dim = 1; dim <= 4; ++dim) {
      for (std::uint32_t seed : {0u, 1u, 300u, 4294967295u}) {
        Variant variant;
        variant.dim = dim;
        variant.hash = hash.value;
        variant.seed = seed;
        auto probe = Evaluator::create(vulkan(), variant, ShaderForm::hashProbe);
        ASSERT_TRUE(probe.ok()) << probe.error().message;
        auto words = probe->evaluateWords(cells);
        ASSERT_TRUE(words.ok()) << words.error().message;
        int mismatches = 0;
        for (std::size_t i = 0; i < cells.size(); ++i) {
          glm::ivec4 cell = cells[i].cell;
          for (int axis = dim; axis < 4; ++axis) cell[axis] = 0;
          const std::uint32_t expected = ref::hash(variant, cell);
          mismatches += (*words)[i] != expected;
          ASSERT_LT(expected, hash.range);
        }
        EXPECT_EQ(mismatches, 0) << canonicalName(variant);
      }
    }
  }
}

TEST(Gpu, ImprovedMatchesPerlinsPublishedValues) {
  const Variant variant =
      variantFromPreset(**findNamed(presets(), "improved", "preset", "preset"), 3);
  auto evaluator = Evaluator::create(vulkan(), variant);
  ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
  const std::vector<ref::LatticePoint> points{ref::splitPoint({3.14, 42, 7, 0}),
                                              ref::splitPoint({-4.2, 10, 6, 0})};
  auto values = evaluator->evaluate(points);
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], 0.13691995878400012, 1e-6);
  EXPECT_NEAR((*values)[1], 0.14208000000000043, 1e-6);
}

TEST(Gpu, ZeroAtEveryLatticePoint) {
  std::vector<ref::LatticePoint> lattice;
  for (int i = -20; i <= 20; ++i)
    lattice.push_back({glm::ivec4(i, 3 - i, i * 7, -i), glm::dvec4(0.0)});
  for (Variant variant : allVariants()) {
    // Filtered textures land within about 1e-6 of 0 (tests/gpu/splits_test.cpp);
    // value and simplex noise are not 0 there (tests/unit/families_test.cpp).
    if (!info(variant.split).exact || !info(variant.family).zeroAtLattice) continue;
    auto evaluator = Evaluator::create(vulkan(), variant);
    ASSERT_TRUE(evaluator.ok());
    auto values = evaluator->evaluate(lattice);
    ASSERT_TRUE(values.ok());
    for (float value : *values) ASSERT_EQ(value, 0.0f) << canonicalName(variant);
  }
}

// noise_n(p) == noise_{n+1}(p, 0) on the GPU too, bit for bit.
TEST(Gpu, SlicePropertyHoldsExactly) {
  const auto points = randomPoints(10000, 1e4, 13);
  for (const HashInfo& hash : hashes()) {
    for (int n = 1; n + 1 <= hash.sliceMaxDim; ++n) {
      for (std::uint32_t seed : {0u, 7u}) {
        Variant lower;
        lower.dim = n;
        lower.hash = hash.value;
        lower.seed = seed;
        Variant higher = lower;
        higher.dim = n + 1;
        std::vector<ref::LatticePoint> sliced = points;
        for (auto& point : sliced) {
          for (int axis = n; axis < 4; ++axis) {
            point.cell[axis] = 0;
            point.frac[axis] = 0;
          }
        }
        auto a = Evaluator::create(vulkan(), lower);
        auto b = Evaluator::create(vulkan(), higher);
        ASSERT_TRUE(a.ok() && b.ok());
        auto va = a->evaluateWords(sliced);
        auto vb = b->evaluateWords(sliced);
        ASSERT_TRUE(va.ok() && vb.ok());
        EXPECT_EQ(*va, *vb) << canonicalName(lower) << " vs " << canonicalName(higher);
      }
    }
  }
}

TEST(Gpu, RepeatedRendersAreByteIdentical) {
  auto renderer = Renderer::create(vulkan(), Variant{});
  ASSERT_TRUE(renderer.ok());
  Plane plane;
  plane.width = 300;
  plane.height = 200;
  std::vector<float> first;
  std::vector<float> second;
  for (auto* out : {&first, &second}) {
    ASSERT_TRUE(renderer
                    ->render(plane,
                             [&](int, int, std::span<const float> values) {
                               out->insert(out->end(), values.begin(), values.end());
                               return okStatus();
                             })
                    .ok());
  }
  ASSERT_EQ(first.size(), 300u * 200u);
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace noisegen

namespace noisegen {
namespace {

struct Figure {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;
};

// The strip as its sink receives it, checking that the rows come in order
// and cover the figure.
Result<Figure> collectStrip(const ComparisonOptions& options, const std::vector<StripPanel>& panels,
                            int channels, std::size_t bandFloats = kStripBandFloats) {
  const StripSize size = stripSize(int(panels.size()), options.panel);
  Figure figure{size.width, size.height, {}};
  int nextRow = 0;
  NG_TRY(renderStrip(
      testing::vulkan(), options, panels, channels,
      [&](int y, int rows, std::span<const float> pixels) -> Status {
        if (y != nextRow) return runtimeError("row " + std::to_string(y) + " out of order");
        if (pixels.size() != std::size_t(rows) * std::size_t(size.width) * std::size_t(channels))
          return runtimeError("band of the wrong size");
        figure.pixels.insert(figure.pixels.end(), pixels.begin(), pixels.end());
        nextRow += rows;
        return okStatus();
      },
      bandFloats));
  if (nextRow != size.height) return runtimeError("rows missing");
  return figure;
}

// The comparison figure's panels are the presets' renders, in registry order.
// Each panel of a one-channel figure is its variant's render, under its label.
void expectPanels(const ComparisonOptions& options, const std::vector<StripPanel>& panels) {
  auto figure = collectStrip(options, panels, 1);
  ASSERT_TRUE(figure.ok()) << figure.error().message;
  ASSERT_EQ(figure->pixels.size(), std::size_t(figure->width) * std::size_t(figure->height));
  const int labelHeight = 7 * 2 + 16;
  EXPECT_EQ(figure->height, labelHeight + 32 + 8);
  EXPECT_EQ(figure->width, 8 + int(panels.size()) * (32 + 8));
  Plane plane;
  plane.width = plane.height = 32;
  plane.origin = options.origin;
  plane.scale = options.scale;
  const PlaneParams params = planeParams(plane, 3);
  for (std::size_t index = 0; index < panels.size(); ++index) {
    const Variant& variant = panels[index].variant;
    const int left = 8 + int(index) * 40;
    double maxError = 0;
    for (int j = 0; j < 32; ++j) {
      for (int i = 0; i < 32; ++i) {
        const float value =
            figure->pixels[std::size_t(labelHeight + j) * std::size_t(figure->width) +
                           std::size_t(left + i)];
        double expected = ref::noise(variant, samplePoint(params, i, j));
        // Cellular distances are shown as 2 F - 1 (run/panel_strip.cpp).
        if (variant.family == Family::cellular && variant.cellular.feature != Feature::cell)
          expected = 2.0 * expected - 1.0;
        maxError = std::max(maxError, std::abs(double(value) - expected));
      }
    }
    EXPECT_LE(maxError, 2e-6) << panels[index].label;
    // The label strip holds white text on black.
    bool ink = false;
    for (int y = 0; y < labelHeight; ++y) {
      for (int x = left; x < left + 32; ++x) {
        ink |= figure->pixels[std::size_t(y) * std::size_t(figure->width) + std::size_t(x)] == 1.0f;
      }
    }
    EXPECT_TRUE(ink) << panels[index].label;
  }
}

// The comparison figure's panels are the paper's presets, in registry order.
TEST(Gpu, ComparisonFigureHoldsOnePanelPerPreset) {
  ComparisonOptions options;
  options.panel = 32;
  const std::vector<StripPanel> panels = comparisonPanels();
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[0].label, "original");
  EXPECT_EQ(panels[3].label, "modified");
  expectPanels(options, panels);
}

// The families figure: gradient, value, simplex and ashima side by side.
TEST(Gpu, FamiliesFigureHoldsOnePanelPerFamily) {
  ComparisonOptions options;
  options.panel = 32;
  const std::vector<StripPanel> panels = familyPanels();
  ASSERT_EQ(panels.size(), 5u);
  EXPECT_EQ(panels[1].variant.family, Family::value);
  EXPECT_EQ(panels[2].variant.family, Family::simplex);
  EXPECT_EQ(panels[4].variant.family, Family::cellular);
  expectPanels(options, panels);
}

// Streamed in bands of a few rows (as compare --panel 4096 is, to bound its
// memory), both figures equal the figure rendered in one band, bit for bit.
TEST(Gpu, FiguresStreamedInBandsEqualOneBand) {
  ComparisonOptions options;
  options.panel = 37;  // odd: the last band is short
  for (int channels : {1, 3}) {
    const std::vector<StripPanel> panels = channels == 1 ? comparisonPanels() : shapingPanels();
    auto whole = collectStrip(options, panels, channels);
    const std::size_t rowFloats = std::size_t(stripSize(int(panels.size()), 37).width) * channels;
    auto banded = collectStrip(options, panels, channels, rowFloats * 5);
    ASSERT_TRUE(whole.ok()) << whole.error().message;
    ASSERT_TRUE(banded.ok()) << banded.error().message;
    ASSERT_EQ(whole->pixels.size(), banded->pixels.size());
    EXPECT_EQ(std::memcmp(whole->pixels.data(), banded->pixels.data(),
                          whole->pixels.size() * sizeof(float)),
              0)
        << channels << " channels";
  }
}

}  // namespace
}  // namespace noisegen
