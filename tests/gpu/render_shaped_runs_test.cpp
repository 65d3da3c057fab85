// Shaped gradient noise in runs (templates/main/render_shaped_runs.comp):
// every octave keeps its cell's row coefficients along a run of 16 pixels.
// Against the CPU reference at every pixel of planes whose runs cross cells
// at every offset (several octave cells per pixel, several pixels per cell),
// end mid-run (odd widths), start inside a larger image (regions), lie far
// from the origin, and run obliquely through the lattice; for every octave
// count, each fractal sum, with and without derivatives and periods, both
// patterns and a non-integer lacunarity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "gen/assembly.h"
#include "gen/generate.h"
#include "gen/metadata.h"
#include "gpu/nan_count.h"
#include "gpu/vulkan_fixture.h"
#include "ref/shaped.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

constexpr Hash kHashCycle[] = {Hash::mod61, Hash::pcg, Hash::mod289, Hash::perm};
constexpr Fractal kFractalCycle[] = {Fractal::fbm, Fractal::turbulence, Fractal::ridged};

Variant shaped(int dim, Hash hash, Fractal fractal, int octaves) {
  Variant variant;
  variant.dim = dim;
  variant.hash = hash;
  variant.shaping.fractal = fractal;
  variant.shaping.octaves = octaves;
  return variant;
}

void setPeriod(Variant& variant, int period) {
  for (int axis = 0; axis < variant.dim; ++axis)
    variant.shaping.period[static_cast<std::size_t>(axis)] = period;
}

// Every octave count 1..16, the dimension, hash, fractal, derivatives and
// period cycling through their values with it; then patterns, fractal none,
// lacunarity 3 and 1.9, corner gradients without derivatives in 1D and 3D,
// another gradient set and fade.
std::vector<Variant> runMatrix() {
  std::vector<Variant> variants;
  for (int octaves = 1; octaves <= static_cast<int>(kOctaveRange.max); ++octaves) {
    const auto i = static_cast<std::size_t>(octaves);
    // 1D and 2D past 8 octaves: lavapipe compiles those shaders faster.
    const int dim = octaves <= 8 ? octaves % 4 + 1 : octaves % 2 + 1;
    Variant variant = shaped(dim, kHashCycle[i % 4], kFractalCycle[i % 3], octaves);
    variant.shaping.derivatives = octaves % 2 == 0;
    if (octaves % 3 == 1) setPeriod(variant, octaves % 2 == 0 ? 5 : 8);
    variants.push_back(variant);
  }
  Variant wood = shaped(3, Hash::mod61, Fractal::fbm, 4);
  wood.shaping.pattern = Pattern::wood;
  wood.shaping.frequency = info(Pattern::wood).defaultFrequency;
  wood.shaping.strength = info(Pattern::wood).defaultStrength;
  variants.push_back(wood);
  Variant marble = shaped(2, Hash::mod289, Fractal::turbulence, 5);
  marble.shaping.pattern = Pattern::marble;
  marble.shaping.frequency = info(Pattern::marble).defaultFrequency;
  marble.shaping.strength = info(Pattern::marble).defaultStrength;
  variants.push_back(marble);
  // No fractal: derivatives (1D and 2D ones come with the sums above), and
  // the only 4D derivatives here, with a period.
  for (int dim = 3; dim <= 4; ++dim) {
    Variant plain = shaped(dim, Hash::mod61, Fractal::none, 4);
    plain.shaping.derivatives = true;
    if (dim == 4) setPeriod(plain, 6);
    variants.push_back(plain);
  }
  Variant three = shaped(3, Hash::pcg, Fractal::ridged, 4);
  three.shaping.lacunarity = 3.0;
  three.shaping.derivatives = true;
  variants.push_back(three);
  Variant fractional = shaped(2, Hash::mod61, Fractal::fbm, 5);
  fractional.shaping.lacunarity = 1.9;
  fractional.shaping.gain = 0.6;
  fractional.shaping.derivatives = true;
  variants.push_back(fractional);
  // Corner gradients without derivatives in 1D and 3D (the odd octave
  // counts above give 2D and 4D): faces summed from signed weights
  // (templates/shaping/runs.glsl), with a nested and a full-word hash.
  variants.push_back(shaped(1, Hash::mod61, Fractal::fbm, 6));
  variants.push_back(shaped(3, Hash::pcg, Fractal::turbulence, 6));
  Variant improved = shaped(3, Hash::perm, Fractal::fbm, 3);
  improved.gradient = Gradient::edge;
  improved.fade = Fade::cubic;
  improved.shaping.derivatives = true;
  variants.push_back(improved);
  return variants;
}

struct PlaneCase {
  const char* name;
  int width;
  int height;
  double scale;
  int regionX;
  int regionY;
  double originX;
};

constexpr PlaneCase kPlanes[] = {
    {"2.7 pixels per cell, width 37", 37, 3, 0.37, 0, 0, -2.2},
    {"0.6 pixels per cell, region", 21, 2, 1.7, 5, 2, -2.2},
    {"64 pixels per cell, width 70, region", 70, 2, 1.0 / 64.0, 3, 1, -2.2},
    {"16 pixels per cell, far from the origin", 45, 2, 1.0 / 16.0, 0, 0, 123456.25},
};

Plane planeOf(const PlaneCase& planeCase) {
  Plane plane;
  plane.width = planeCase.width;
  plane.height = planeCase.height;
  plane.origin = {planeCase.originX, 5.1, 0.3, 0.7};
  plane.scale = planeCase.scale;
  plane.regionX = planeCase.regionX;
  plane.regionY = planeCase.regionY;
  return plane;
}

// How far the GPU may lie from the reference. The value is a weighted mean
// of octaves, each within plain noise's float error (about 1e-6, gpu_test);
// octave k's fraction L^k F is exact for a power-of-two L, else carries
// about L^k float roundings. The gradient weighs octave k by g^k L^k
// (and the fade derivative's magnitude, 30).
struct Bounds {
  double value;
  double gradient;
};

Bounds boundsFor(const Variant& variant) {
  const Shaping& s = variant.shaping;
  const int octaves = s.fractal == Fractal::none ? 1 : s.octaves;
  const double lacunarity = s.fractal == Fractal::none ? 1.0 : s.lacunarity;
  const bool powerOfTwo = std::exp2(std::round(std::log2(lacunarity))) == lacunarity;
  double weights = 0, slopes = 0, amplitude = 1, frequency = 1;
  for (int k = 0; k < octaves; ++k) {
    weights += amplitude;
    slopes += amplitude * frequency * (powerOfTwo ? 1.0 : frequency);
    amplitude *= s.gain;
    frequency *= lacunarity;
  }
  return {1e-4, 3e-4 * slopes / weights + 1e-4};
}

struct Errors {
  double value = 0;
  double gradient = 0;
  int outliers = 0;  // pattern rings and veins that flip between float and double
};

Errors compareRender(Renderer& renderer, const Variant& variant, const PlaneParams& params,
                     int height) {
  Errors errors;
  const int width = static_cast<int>(params.width);
  const int channels = outputChannels(variant.shaping, variant.dim);
  const bool pattern = variant.shaping.pattern != Pattern::none;
  int rowsSeen = 0;
  const Status status =
      renderer.render(params, height, [&](int y, int rows, std::span<const float> values) {
        EXPECT_EQ(values.size(), std::size_t(rows) * std::size_t(width) * std::size_t(channels));
        for (int j = 0; j < rows; ++j) {
          for (int i = 0; i < width; ++i) {
            const ref::Sample expected = ref::sample(variant, samplePoint(params, i, y + j));
            for (int c = 0; c < channels; ++c) {
              const std::size_t at =
                  (std::size_t(j) * std::size_t(width) + std::size_t(i)) * std::size_t(channels) +
                  std::size_t(c);
              const double error = std::abs(double(values[at]) - expected.channels[std::size_t(c)]);
              if (pattern && error > 1e-3) {
                ++errors.outliers;
              } else if (c == 0 || pattern) {
                errors.value = std::max(errors.value, error);
              } else {
                errors.gradient = std::max(errors.gradient, error);
              }
            }
          }
        }
        rowsSeen += rows;
        return okStatus();
      });
  EXPECT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(rowsSeen, height);
  return errors;
}

void expectWithin(const Errors& errors, const Bounds& bounds, const std::string& what) {
  EXPECT_LE(errors.value, bounds.value) << what;
  EXPECT_LE(errors.gradient, bounds.gradient) << what;
  EXPECT_LE(errors.outliers, 2) << what;
}

Renderer runsRenderer(const Variant& variant) {
  EXPECT_TRUE(validate(variant).ok()) << canonicalName(variant);
  // The fast path is the one under test: the runs main, 16 columns per invocation.
  EXPECT_TRUE(shapedRuns(variant)) << canonicalName(variant);
  const auto files = templatesFor(variant, ShaderForm::shader);
  EXPECT_EQ(files.back(), "templates/main/render_shaped_runs.comp") << canonicalName(variant);
  EXPECT_EQ(columnsPerInvocation(variant, RenderForm::runs), kColumnsPerInvocation);
  auto renderer = Renderer::create(vulkan(), variant, {}, {}, nullptr, RenderForm::runs);
  if (!renderer) {
    ADD_FAILURE() << canonicalName(variant) << ": " << renderer.error().message;
    std::abort();
  }
  return std::move(*renderer);
}

// Each variant against the reference on every plane above and along oblique
// rows (one compiled shader per variant: the compile is most of the time).
TEST(RenderShapedRuns, EveryPixelMatchesTheReference) {
  Errors worst;
  for (const Variant& variant : runMatrix()) {
    Renderer renderer = runsRenderer(variant);
    const Bounds bounds = boundsFor(variant);
    for (const PlaneCase& planeCase : kPlanes) {
      // Patterns and non-integer lacunarities take the position itself in
      // float (docs/shaping.md), coarse at 123456.
      if (planeCase.originX > 1000 &&
          (variant.shaping.pattern != Pattern::none || integerLacunarity(variant.shaping) == 0))
        continue;
      const Plane plane = planeOf(planeCase);
      const Errors errors =
          compareRender(renderer, variant, planeParams(plane, variant.dim), plane.height);
      expectWithin(errors, bounds, canonicalName(variant) + ", " + planeCase.name);
      worst.value = std::max(worst.value, errors.value);
      worst.gradient = std::max(worst.gradient, errors.gradient);
    }
    // Rows with y, z or w components: every octave's cell is set up per pixel.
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
    const Errors errors = compareRender(renderer, variant, params, plane.height);
    expectWithin(errors, bounds, canonicalName(variant) + ", oblique rows");
    worst.value = std::max(worst.value, errors.value);
    worst.gradient = std::max(worst.gradient, errors.gradient);
  }
  std::printf("shaped runs: max |gpu - cpu| value %.3g, gradient %.3g\n", worst.value,
              worst.gradient);
}

// The emitted shader's own pipeline, its specialization constants at their
// defaults (every octave looks for the next cell holding a pixel, rows along
// x), gives the reference's values too, and NaN for oblique rows.
TEST(RenderShapedRuns, DefaultPipelineMatchesTheReference) {
  Variant fbm = shaped(3, Hash::mod61, Fractal::fbm, 8);
  fbm.shaping.derivatives = true;
  Variant ridged = shaped(2, Hash::pcg, Fractal::ridged, 6);
  setPeriod(ridged, 5);
  for (const Variant& variant : {fbm, ridged}) {
    auto glsl = generateGlsl(variant, GlslOptions{});
    ASSERT_TRUE(glsl.ok()) << glsl.error().message;
    auto spirv = compileCompute(glsl->source, glsl->name);
    ASSERT_TRUE(spirv.ok()) << spirv.error().message;
    auto renderer = Renderer::createFromSpirv(vulkan(), *spirv, variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const PlaneCase& planeCase : kPlanes) {
      const Plane plane = planeOf(planeCase);
      const Errors errors =
          compareRender(*renderer, variant, planeParams(plane, variant.dim), plane.height);
      expectWithin(errors, boundsFor(variant), canonicalName(variant) + ", " + planeCase.name);
    }
    // Rows stepping towards -x, through this pipeline and the renderer's own.
    Plane mirrored;
    mirrored.width = 45;
    mirrored.height = 2;
    mirrored.origin = {3.3, 5.1, 0.3, 0.7};
    mirrored.scale = 1.0 / 9.0;
    PlaneParams towardsMinusX = planeParams(mirrored, variant.dim);
    towardsMinusX.stepX.x = -towardsMinusX.stepX.x;
    Renderer automatic = runsRenderer(variant);
    for (Renderer* each : {&*renderer, &automatic}) {
      expectWithin(compareRender(*each, variant, towardsMinusX, mirrored.height),
                   boundsFor(variant), canonicalName(variant) + ", rows towards -x");
    }
    Plane plane;
    plane.width = 20;
    plane.height = 2;
    PlaneParams params = planeParams(plane, variant.dim);
    params.stepX[1] = 0.01f;
    EXPECT_EQ(testing::nanCount(*renderer, params, plane.height),
              plane.width * plane.height * outputChannels(variant.shaping, variant.dim));
  }
}

// A plane of 40 x 2 pixels whose first pixel lies `fraction` into a cell
// along x, its pixels `scale` lattice units apart: the rounding cases below.
Plane roundingPlane(double fraction, double scale) {
  Plane plane;
  plane.width = 40;
  plane.height = 2;
  plane.origin = {-3.0 + fraction, 5.1, 0.3, 0.7};
  plane.scale = scale;
  return plane;
}

// Octaves whose cells span a pixel or more take the previous pixel's faces
// (NG_SHARED_UNTIL): many origins at 1/64 (octaves 5 and 6 share) and -1/16
// (octaves 3 and 4), both directions. At exactly one pixel per cell a
// pixel's cell can lie two cells on from the last pixel's by rounding alone:
// a plane built so that it does. An emitted shader with every octave sharing
// renders planes whose cells all span a pixel, and NaN for one whose finest
// cells do not.
TEST(RenderShapedRuns, SharedFacesMatchTheReference) {
  Variant fbm = shaped(3, Hash::mod61, Fractal::fbm, 8);
  fbm.shaping.derivatives = true;
  Renderer automatic = runsRenderer(fbm);
  for (double scale : {1.0 / 64.0, -1.0 / 16.0}) {
    for (int i = 0; i < 6; ++i) {
      Plane plane;
      plane.width = 200;
      plane.height = 3;
      plane.origin = {-2.2 + 0.0137 * i, 5.1 + 0.31 * i, 0.3, 0.7};
      plane.scale = std::abs(scale);
      PlaneParams params = planeParams(plane, fbm.dim);
      params.stepX.x = static_cast<float>(scale);
      expectWithin(compareRender(automatic, fbm, params, plane.height), boundsFor(fbm),
                   "scale " + std::to_string(scale) + ", origin " + std::to_string(i));
    }
  }

  // One pixel per cell from a fraction one float below 1: x = 1.99999994
  // rounds to 2.0, so pixel 1's cell is two on from pixel 0's.
  Variant single = shaped(3, Hash::mod61, Fractal::none, 4);
  single.shaping.derivatives = true;
  Renderer one = runsRenderer(single);
  const Plane rounding = roundingPlane(1.0 - std::ldexp(1.0, -24), 1.0);
  const PlaneParams roundingParams = planeParams(rounding, single.dim);
  ASSERT_EQ(roundingParams.originFrac.x + 1.0f, 2.0f);
  expectWithin(compareRender(one, single, roundingParams, rounding.height), boundsFor(single),
               "one pixel per cell, a cell skipped by rounding");

  auto glsl = generateGlsl(fbm, GlslOptions{});
  ASSERT_TRUE(glsl.ok()) << glsl.error().message;
  const std::string defaultValue = "const int NG_SHARED_UNTIL = 0;";
  const std::size_t at = glsl->source.find(defaultValue);
  ASSERT_NE(at, std::string::npos);
  std::string everyOctave = glsl->source;
  everyOctave.replace(at, defaultValue.size(), "const int NG_SHARED_UNTIL = 8;");
  auto spirv = compileCompute(everyOctave, glsl->name);
  ASSERT_TRUE(spirv.ok()) << spirv.error().message;
  auto sharing = Renderer::createFromSpirv(vulkan(), *spirv, fbm);
  ASSERT_TRUE(sharing.ok()) << sharing.error().message;
  Plane coarse;
  coarse.width = 37;
  coarse.height = 2;
  coarse.origin = {-2.2, 5.1, 0.3, 0.7};
  coarse.scale = 1.0 / 256.0;  // octave 7: 2 pixels per cell
  expectWithin(compareRender(*sharing, fbm, planeParams(coarse, fbm.dim), coarse.height),
               boundsFor(fbm), "every octave sharing, 1/256");
  Plane fine = coarse;
  fine.scale = 1.0 / 64.0;  // octave 7: half a pixel per cell
  EXPECT_EQ(testing::nanCount(*sharing, planeParams(fine, fbm.dim), fine.height),
            fine.width * fine.height * outputChannels(fbm.shaping, fbm.dim));
}

// A renderer of the shader emitted for `variant` with the default of one
// specialization constant replaced (a renderer built from SPIR-V gives the
// constants no values of its own).
Result<Renderer> withConstant(const Variant& variant, const std::string& name, int value) {
  auto glsl = generateGlsl(variant, GlslOptions{});
  if (!glsl) return glsl.error();
  const std::string defaultValue = "const int " + name + " = 0;";
  std::string source = glsl->source;
  const std::size_t at = source.find(defaultValue);
  if (at == std::string::npos) return runtimeError("no '" + defaultValue + "' in the shader");
  source.replace(at, defaultValue.size(),
                 "const int " + name + " = " + std::to_string(value) + ";");
  auto spirv = compileCompute(source, glsl->name);
  if (!spirv) return spirv.error();
  return Renderer::createFromSpirv(vulkan(), *spirv, variant);
}

// Octaves whose cells span two pixels or more set up one face per pass of two
// pixels (NG_PAIRED_UNTIL; the planes of SharedFacesMatchTheReference pair
// octave 5 at 1/64 and octave 3 at -1/16). At exactly two pixels per cell a
// pass's second pixel can lie two cells on from the pass before's last by
// rounding alone: a plane built so that it does, with the octave pairing. An
// emitted shader with every octave pairing renders planes whose cells all
// span two pixels, either way along x, and NaN for one whose finest cells
// span one.
TEST(RenderShapedRuns, PairedFacesMatchTheReference) {
  // Pixel 1 at x = 1 - 2^-24 (cell 0), pixel 3 at 2 - 2^-24, which rounds to
  // 2.0 (cell 2).
  Variant single = shaped(3, Hash::mod61, Fractal::none, 4);
  single.shaping.derivatives = true;
  auto pairing = withConstant(single, "NG_PAIRED_UNTIL", 1);
  ASSERT_TRUE(pairing.ok()) << pairing.error().message;
  const Plane rounding = roundingPlane(0.5 - std::ldexp(1.0, -24), 0.5);
  const PlaneParams roundingParams = planeParams(rounding, single.dim);
  ASSERT_LT(roundingParams.originFrac.x + 0.5f, 1.0f);
  ASSERT_EQ(roundingParams.originFrac.x + 1.5f, 2.0f);
  expectWithin(compareRender(*pairing, single, roundingParams, rounding.height), boundsFor(single),
               "two pixels per cell, a cell skipped by rounding");

  Variant fbm = shaped(3, Hash::mod61, Fractal::fbm, 8);
  fbm.shaping.derivatives = true;
  auto everyOctave = withConstant(fbm, "NG_PAIRED_UNTIL", 8);
  ASSERT_TRUE(everyOctave.ok()) << everyOctave.error().message;
  for (double scale : {1.0 / 512.0, -1.0 / 256.0}) {  // octave 7: 4 and 2 pixels per cell
    Plane plane;
    plane.width = 37;
    plane.height = 2;
    plane.origin = {-2.2, 5.1, 0.3, 0.7};
    plane.scale = std::abs(scale);
    PlaneParams params = planeParams(plane, fbm.dim);
    params.stepX.x = static_cast<float>(scale);
    expectWithin(compareRender(*everyOctave, fbm, params, plane.height), boundsFor(fbm),
                 "every octave pairing, scale " + std::to_string(scale));
  }
  Plane fine;
  fine.width = 37;
  fine.height = 2;
  fine.origin = {-2.2, 5.1, 0.3, 0.7};
  fine.scale = 1.0 / 128.0;  // octave 7: one pixel per cell
  EXPECT_EQ(testing::nanCount(*everyOctave, planeParams(fine, fbm.dim), fine.height),
            fine.width * fine.height * outputChannels(fbm.shaping, fbm.dim));
}

// Where the runs form does not apply, the pixel-per-invocation shader renders:
// lacunarity 16 past 2^24 at the last octave, other families, the GPU form.
TEST(RenderShapedRuns, OtherShapedVariantsKeepThePixelForm) {
  Variant steep = shaped(3, Hash::mod61, Fractal::fbm, 8);
  steep.shaping.lacunarity = 16.0;
  EXPECT_FALSE(shapedRuns(steep));
  Variant sevenOctaves = steep;
  sevenOctaves.shaping.octaves = 7;  // 16^6 = 2^24
  EXPECT_TRUE(shapedRuns(sevenOctaves));
  Variant value = shaped(3, Hash::mod289, Fractal::fbm, 4);
  value.family = Family::value;
  value.gradient = kUnusedGradient;
  EXPECT_FALSE(shapedRuns(value));
  EXPECT_EQ(columnsPerInvocation(value, RenderForm::runs), 1);
  const Variant fbm = shaped(3, Hash::mod61, Fractal::fbm, 4);
  EXPECT_EQ(columnsPerInvocation(fbm, RenderForm::gpu), 1);
  EXPECT_FALSE(padsRows(fbm, RenderForm::gpu));
  EXPECT_TRUE(padsRows(fbm, RenderForm::runs));
  EXPECT_EQ(templatesFor(steep, ShaderForm::shader).back(), "templates/main/render_shaped.comp");
  auto renderer = Renderer::create(vulkan(), steep, {}, {}, nullptr, RenderForm::runs);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  Plane plane;
  plane.width = 19;
  plane.height = 2;
  plane.origin = {0.4, 1.3, 0.5, 0.0};
  plane.scale = 1.0 / 8.0;
  const Errors errors = compareRender(*renderer, steep, planeParams(plane, 3), plane.height);
  EXPECT_LE(errors.value, 1e-4);
  // The GPU form's pixel-per-invocation shader gives the reference's values too.
  Variant deriv = fbm;
  deriv.shaping.derivatives = true;
  auto gpuForm = Renderer::create(vulkan(), deriv, {}, {}, nullptr, RenderForm::gpu);
  ASSERT_TRUE(gpuForm.ok()) << gpuForm.error().message;
  const Errors gpuErrors = compareRender(*gpuForm, deriv, planeParams(plane, 3), plane.height);
  expectWithin(gpuErrors, boundsFor(deriv), canonicalName(deriv) + ", GPU form");
}

// emit --json states the layout the runs form writes: runs of 16 pixels,
// rows padded to them, channels interleaved.
TEST(RenderShapedRuns, MetadataStatesTheRowLayout) {
  Variant fbm = shaped(3, Hash::mod61, Fractal::fbm, 4);
  fbm.shaping.derivatives = true;
  const std::string runs = bindingMetadata(fbm, GlslOptions{}, TargetEnv::vulkan1_0);
  EXPECT_NE(runs.find("multiple of 16, times 4 floats"), std::string::npos) << runs;
  EXPECT_NE(runs.find("16 neighbouring pixels"), std::string::npos) << runs;
  Variant value = fbm;
  value.family = Family::value;
  value.gradient = kUnusedGradient;
  const std::string pixels = bindingMetadata(value, GlslOptions{}, TargetEnv::vulkan1_0);
  EXPECT_NE(pixels.find("width * 4 floats"), std::string::npos) << pixels;
}

}  // namespace
}  // namespace noisegen
