// Shaped variants (docs/shaping.md) on lavapipe against the CPU reference:
// fractal sums, patterns, tiling seams, analytic derivatives against central
// differences, and the library form's entry points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "gen/generate.h"
#include "gpu/vulkan_fixture.h"
#include "ref/shaped.h"
#include "run/evaluator.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

Variant shaped(int dim, Hash hash, Fractal fractal, int octaves = 5, double lacunarity = 2.0) {
  Variant variant;
  variant.dim = dim;
  variant.hash = hash;
  variant.shaping.fractal = fractal;
  if (fractal != Fractal::none) {
    variant.shaping.octaves = octaves;
    variant.shaping.lacunarity = lacunarity;
  }
  return variant;
}

Variant withPattern(Variant variant, Pattern pattern) {
  variant.shaping.pattern = pattern;
  variant.shaping.frequency = info(pattern).defaultFrequency;
  variant.shaping.strength = info(pattern).defaultStrength;
  return variant;
}

Variant withPeriod(Variant variant, int period) {
  for (int axis = 0; axis < variant.dim; ++axis)
    variant.shaping.period[static_cast<std::size_t>(axis)] = period;
  return variant;
}

Variant withDerivatives(Variant variant) {
  variant.shaping.derivatives = true;
  return variant;
}

// Points as the GPU sees them: the fraction rounded to float (and kept < 1).
std::vector<ref::LatticePoint> randomPoints(int count, int dim, double range, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<ref::LatticePoint> points;
  for (int i = 0; i < count; ++i) {
    glm::dvec4 p{0.0};
    for (int axis = 0; axis < dim; ++axis) {
      p[axis] = range * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
    }
    ref::LatticePoint point = ref::splitPoint(p);
    for (int axis = 0; axis < 4; ++axis) {
      point.frac[axis] = double(std::min(float(point.frac[axis]), std::nextafter(1.0f, 0.0f)));
    }
    points.push_back(point);
  }
  return points;
}

std::vector<Variant> shapedMatrix() {
  std::vector<Variant> variants;
  for (int dim = 1; dim <= 4; ++dim) {
    for (const HashInfo& hash : hashes()) {
      variants.push_back(shaped(dim, hash.value, Fractal::fbm));
      variants.push_back(withDerivatives(shaped(dim, hash.value, Fractal::none)));
    }
    variants.push_back(withDerivatives(shaped(dim, Hash::mod289, Fractal::turbulence)));
    variants.push_back(withDerivatives(shaped(dim, Hash::pcg, Fractal::ridged, 4, 3.0)));
    variants.push_back(shaped(dim, Hash::mod61, Fractal::fbm, 6, 1.9));
    variants.push_back(withPeriod(withDerivatives(shaped(dim, Hash::mod61, Fractal::fbm, 3)), 8));
    Variant edge = withDerivatives(shaped(dim, Hash::perm, Fractal::none));
    edge.gradient = Gradient::edge;
    edge.fade = Fade::cubic;
    variants.push_back(edge);
    Variant sphere = withDerivatives(shaped(dim, Hash::perm, Fractal::fbm, 3));
    sphere.gradient = Gradient::sphere;
    variants.push_back(sphere);
  }
  variants.push_back(withPattern(shaped(3, Hash::mod61, Fractal::fbm), Pattern::wood));
  variants.push_back(withPattern(shaped(3, Hash::mod61, Fractal::turbulence, 6), Pattern::marble));
  variants.push_back(withPattern(shaped(2, Hash::pcg, Fractal::none), Pattern::wood));
  return variants;
}

// Float against double: the value is a weighted mean of octaves, each within
// the plain noise's bound (gpu_test.cpp, toleranceFor: 6e-5 in 3D); the
// gradient of octave k is scaled by L^k and its own error by the same, so the
// gradient bound is the value's times (1 + sum L^k g^k) / sum g^k times 30
// (the fade derivative's magnitude).
TEST(GpuUsing, EvaluatorMatchesTheReference) {
  for (const Variant& variant : shapedMatrix()) {
    ASSERT_TRUE(validate(variant).ok()) << canonicalName(variant);
    auto evaluator = Evaluator::create(vulkan(), variant);
    ASSERT_TRUE(evaluator.ok()) << canonicalName(variant) << ": " << evaluator.error().message;
    const auto points = randomPoints(2000, variant.dim, 40, 21);
    auto values = evaluator->evaluate(points);
    ASSERT_TRUE(values.ok()) << values.error().message;
    const int channels = outputChannels(variant.shaping, variant.dim);
    ASSERT_EQ(evaluator->channels(), channels);
    ASSERT_EQ(values->size(), points.size() * std::size_t(channels));
    double valueError = 0, gradientError = 0;
    int outliers = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ref::Sample expected = ref::sample(variant, points[i]);
      ASSERT_EQ(expected.count, channels);
      for (int c = 0; c < channels; ++c) {
        const double error =
            std::abs(double((*values)[i * std::size_t(channels) + std::size_t(c)]) -
                     expected.channels[std::size_t(c)]);
        if (variant.shaping.pattern != Pattern::none && error > 1e-3) {
          ++outliers;  // a ring or vein edge between float and double
          continue;
        }
        (c == 0 || variant.shaping.pattern != Pattern::none ? valueError : gradientError) =
            std::max(
                c == 0 || variant.shaping.pattern != Pattern::none ? valueError : gradientError,
                error);
      }
    }
    double octaveScale = 1.0;
    if (variant.shaping.fractal != Fractal::none)
      octaveScale = std::pow(variant.shaping.lacunarity, variant.shaping.octaves - 1);
    EXPECT_LE(valueError, 1e-4) << canonicalName(variant);
    EXPECT_LE(gradientError, 2e-3 * octaveScale) << canonicalName(variant);
    EXPECT_LE(outliers, 4) << canonicalName(variant);
    std::printf("[ gpu      ] %-58s max |gpu - cpu|: value %.2e, gradient %.2e\n",
                canonicalName(variant).c_str(), valueError, gradientError);
  }
}

// Every compute variant, shaped (fBm with derivatives and a period), compiles
// as a shader and as a library, and validates.
TEST(GpuUsing, EveryVariantCompilesShaped) {
  int compiled = 0;
  for (Variant variant : allVariants()) {
    if (variant.split != Split::compute) continue;
    variant.shaping.fractal = Fractal::fbm;
    variant.shaping.octaves = 3;
    variant.shaping.derivatives = true;
    for (int axis = 0; axis < variant.dim; ++axis) variant.shaping.period[std::size_t(axis)] = 2;
    ASSERT_TRUE(validate(variant).ok()) << canonicalName(variant);
    auto shader = generateGlsl(variant, ShaderForm::shader);
    ASSERT_TRUE(shader.ok()) << shader.error().message;
    auto spirv = compileCompute(shader->source, shader->name);
    ASSERT_TRUE(spirv.ok()) << canonicalName(variant) << ": " << spirv.error().message;
    EXPECT_TRUE(validateSpirv(*spirv, TargetEnv::vulkan1_0).ok()) << canonicalName(variant);
    auto library = generateGlsl(variant, ShaderForm::library);
    ASSERT_TRUE(library.ok());
    auto user = compileCompute(
        "#version 450\n" + library->source +
            "layout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer O { float o[]; };\n"
            "void main() { o[0] = ng_noise" +
            std::to_string(variant.dim) + "(" +
            (variant.dim == 1 ? std::string("float") : "vec" + std::to_string(variant.dim)) +
            "(0.5)); }\n",
        "user shader");
    EXPECT_TRUE(user.ok()) << canonicalName(variant) << ": "
                           << (user.ok() ? "" : user.error().message);
    ++compiled;
  }
  EXPECT_EQ(compiled, 96);
}

// The library form's entry points compile and run in a user's shader.
TEST(GpuUsing, LibraryEntryPointsCompile) {
  for (int dim = 1; dim <= 4; ++dim) {
    Variant variant = withDerivatives(shaped(dim, Hash::mod289, Fractal::fbm, 4));
    auto library = generateGlsl(variant, ShaderForm::library);
    ASSERT_TRUE(library.ok()) << library.error().message;
    const std::string d = std::to_string(dim);
    const std::string vec = dim == 1 ? "float" : "vec" + d;
    if (dim <= 3) {
      EXPECT_NE(library->source.find("#define NG_ENTRY_D ng_noise" + d + "d"), std::string::npos);
    }
    std::string user = "#version 450\n" + library->source +
                       "layout(local_size_x = 1) in;\n"
                       "layout(std430, binding = 0) buffer Out { float o[]; };\n"
                       "void main() {\n  " +
                       vec + " g;\n  o[0] = ng_noise" + d + "(" + vec + "(0.5)) + ng_noise" + d +
                       "d(" + vec + "(0.25), g);\n";
    if (dim <= 3) user += "  o[1] = ng_noise" + d + "d(" + vec + "(0.5)).x;\n";
    user += "}\n";
    auto spirv = compileCompute(user, "user shader");
    EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : spirv.error().message);
  }
  Variant wood = withPattern(shaped(3, Hash::mod61, Fractal::fbm), Pattern::wood);
  auto library = generateGlsl(wood, ShaderForm::library);
  ASSERT_TRUE(library.ok());
  auto spirv = compileCompute(
      "#version 450\n" + library->source +
          "layout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer Out { vec4 o[]; };\n"
          "void main() { o[0] = vec4(ng_pattern3(vec3(0.5)), ng_noise3(vec3(0.5))); }\n",
      "user shader");
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : spirv.error().message);
}

struct Differences {
  double againstGpu = 0;   // analytic (GPU) vs central differences of GPU values
  double againstCpu = 0;   // analytic (GPU) vs central differences of the double reference
  double cpuAnalytic = 0;  // analytic (GPU) vs analytic (CPU)
};

// 10,000 random points, h = 2^-9 for the GPU's float differences (rounding
// 2 * 6e-8 * |n| / 2h ~ 1e-5 against truncation h^2 |f'''| / 6 ~ 1e-4), and
// h = 1e-5 for the reference's.
Differences measureDifferences(const Variant& variant) {
  const int count = 10000;
  const double h = 1.0 / 512.0;
  auto evaluator = Evaluator::create(vulkan(), variant);
  EXPECT_TRUE(evaluator.ok());
  if (!evaluator.ok()) return {};
  // The centre points sit on a 2^-12 grid, so p +- h is exact in float too.
  auto points = randomPoints(count, variant.dim, 30, 31);
  for (auto& point : points) {
    for (int axis = 0; axis < variant.dim; ++axis)
      point.frac[axis] = std::floor(point.frac[axis] * 4096) / 4096 + 1.0 / 8192;
  }
  std::vector<ref::LatticePoint> stencil;
  for (const auto& point : points) {
    for (int axis = 0; axis < variant.dim; ++axis) {
      for (double sign : {1.0, -1.0}) {
        glm::dvec4 p = glm::dvec4(point.cell) + point.frac;
        p[axis] += sign * h;
        stencil.push_back(ref::splitPoint(p));
      }
    }
  }
  auto centre = evaluator->evaluate(points);
  auto around = evaluator->evaluate(stencil);
  EXPECT_TRUE(centre.ok() && around.ok());
  if (!centre.ok() || !around.ok()) return {};
  const std::size_t channels = std::size_t(variant.dim) + 1;
  Differences out;
  Variant valueOnly = variant;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ref::ValueGradient cpu = ref::fractal(variant, points[i]);
    for (int axis = 0; axis < variant.dim; ++axis) {
      const double analytic = (*centre)[i * channels + std::size_t(axis) + 1];
      const std::size_t at = (i * std::size_t(variant.dim) + std::size_t(axis)) * 2;
      const double gpuDifference =
          (double((*around)[at * channels]) - double((*around)[(at + 1) * channels])) / (2 * h);
      glm::dvec4 p = glm::dvec4(points[i].cell) + points[i].frac;
      glm::dvec4 step{0.0};
      step[axis] = 1e-5;
      const double cpuDifference = (ref::fractal(valueOnly, ref::splitPoint(p + step)).value -
                                    ref::fractal(valueOnly, ref::splitPoint(p - step)).value) /
                                   2e-5;
      out.againstGpu = std::max(out.againstGpu, std::abs(analytic - gpuDifference));
      out.againstCpu = std::max(out.againstCpu, std::abs(analytic - cpuDifference));
      out.cpuAnalytic = std::max(out.cpuAnalytic, std::abs(analytic - cpu.gradient[axis]));
    }
  }
  return out;
}

TEST(GpuUsing, DerivativesMatchCentralDifferencesOnLavapipe) {
  for (const Fade fade : {Fade::cubic, Fade::quintic}) {
    for (const Gradient gradient : {Gradient::sphere, Gradient::edge, Gradient::corner}) {
      for (int dim = 1; dim <= 4; ++dim) {
        Variant variant = withDerivatives(shaped(dim, Hash::pcg, Fractal::none));
        variant.fade = fade;
        variant.gradient = gradient;
        const Differences d = measureDifferences(variant);
        // Cubic: the second derivative jumps at faces, so a stencil across
        // one errs by about 12 h / 2 = 0.012.
        EXPECT_LT(d.againstGpu, fade == Fade::cubic ? 0.03 : 2e-3) << canonicalName(variant);
        EXPECT_LT(d.againstCpu, 1e-4) << canonicalName(variant);
        EXPECT_LT(d.cpuAnalytic, 1e-4) << canonicalName(variant);
        std::printf(
            "[ gpu fd   ] %-40s analytic vs gpu central %.2e, vs cpu central %.2e, vs cpu analytic "
            "%.2e\n",
            canonicalName(variant).c_str(), d.againstGpu, d.againstCpu, d.cpuAnalytic);
      }
    }
  }
  Variant fbm = withDerivatives(shaped(3, Hash::mod289, Fractal::fbm, 4));
  const Differences d = measureDifferences(fbm);
  EXPECT_LT(d.againstGpu, 0.05);
  EXPECT_LT(d.againstCpu, 1e-3);
  std::printf(
      "[ gpu fd   ] %-40s analytic vs gpu central %.2e, vs cpu central %.2e, vs cpu analytic "
      "%.2e\n",
      canonicalName(fbm).c_str(), d.againstGpu, d.againstCpu, d.cpuAnalytic);
}

// A tile rendered one pixel wider and taller than its period: the extra
// column and row equal the first ones bit for bit, so the tile repeats with
// no seam.
void expectSeamless(const Variant& variant, double z) {
  const int period = variant.shaping.period[0];
  const int side = 64;
  auto renderer = Renderer::create(vulkan(), variant);
  ASSERT_TRUE(renderer.ok()) << canonicalName(variant) << ": " << renderer.error().message;
  Plane plane;
  plane.width = side + 1;
  plane.height = side + 1;
  plane.scale = double(period) / side;  // a power of two: pixel positions are exact
  plane.origin = {0.0, 0.0, z, z};
  const int channels = renderer->channels();
  std::vector<float> image;
  ASSERT_TRUE(renderer
                  ->render(plane,
                           [&](int, int, std::span<const float> values) {
                             image.insert(image.end(), values.begin(), values.end());
                             return okStatus();
                           })
                  .ok());
  ASSERT_EQ(image.size(), std::size_t(plane.width * plane.height * channels));
  const auto at = [&](int i, int j, int c) {
    return image[(std::size_t(j) * std::size_t(plane.width) + std::size_t(i)) *
                     std::size_t(channels) +
                 std::size_t(c)];
  };
  int mismatches = 0, interior = 0;
  for (int k = 0; k <= side; ++k) {
    for (int c = 0; c < channels; ++c) {
      if (at(0, k, c) != at(side, k, c)) ++mismatches;
      if (at(k, 0, c) != at(k, side, c)) ++mismatches;
      if (at(1, k, c) != at(side - 1, k, c)) ++interior;
    }
  }
  EXPECT_EQ(mismatches, 0) << canonicalName(variant);
  EXPECT_GT(interior, 0) << canonicalName(variant);  // not a constant image
}

TEST(GpuUsing, TiledRendersHaveNoSeam) {
  for (int dim = 2; dim <= 4; ++dim) {
    for (const Hash hash : {Hash::perm, Hash::mod61, Hash::mod289, Hash::pcg}) {
      expectSeamless(withPeriod(shaped(dim, hash, Fractal::none), 8), 0.375);
    }
    expectSeamless(withDerivatives(withPeriod(shaped(dim, Hash::mod289, Fractal::fbm, 5, 2.0), 4)),
                   0.5);
    expectSeamless(withPeriod(shaped(dim, Hash::mod61, Fractal::turbulence, 4, 3.0), 8), 0.25);
    expectSeamless(withPeriod(shaped(dim, Hash::pcg, Fractal::ridged, 6, 2.0), 16), 0.75);
  }
}

// A render's channels are the reference's samples at the render's points.
TEST(GpuUsing, RenderChannelsMatchTheReference) {
  for (const Variant& variant :
       {withDerivatives(shaped(2, Hash::mod289, Fractal::fbm, 4)),
        withPattern(shaped(3, Hash::mod61, Fractal::turbulence, 6), Pattern::marble)}) {
    auto renderer = Renderer::create(vulkan(), variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Plane plane;
    plane.width = 96;
    plane.height = 80;
    plane.origin = {-2.25, 1.5, 0.5, 0.0};
    plane.scale = 1.0 / 16.0;
    const PlaneParams params = planeParams(plane, variant.dim);
    const int channels = renderer->channels();
    double worst = 0;
    int outliers = 0;
    ASSERT_TRUE(
        renderer
            ->render(
                plane,
                [&](int y, int rows, std::span<const float> values) {
                  for (int j = 0; j < rows; ++j) {
                    for (int i = 0; i < plane.width; ++i) {
                      const ref::Sample expected =
                          ref::sample(variant, samplePoint(params, i, y + j));
                      for (int c = 0; c < channels; ++c) {
                        const double error = std::abs(
                            double(
                                values[(std::size_t(j * plane.width + i)) * std::size_t(channels) +
                                       std::size_t(c)]) -
                            expected.channels[std::size_t(c)]);
                        if (error > 1e-3) ++outliers;
                        worst = std::max(worst, error > 1e-3 ? worst : error);
                      }
                    }
                  }
                  return okStatus();
                })
            .ok());
    EXPECT_LE(outliers, 2) << canonicalName(variant);
    EXPECT_LT(worst, 1e-3) << canonicalName(variant);
  }
}

}  // namespace
}  // namespace noisegen
