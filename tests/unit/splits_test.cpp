// The splits on the CPU: Olano's factorization evaluated by arithmetic
// against direct evaluation (design.md section 7, invariant 4), and what each
// split reads (run/lookup_textures.h).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>

#include "compile/compile.h"
#include "gen/generate.h"
#include "gen/split_glsl.h"
#include "ref/factorized.h"
#include "ref/reference.h"
#include "run/lookup_textures.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

std::vector<Variant> factorizedVariants() {
  std::vector<Variant> out;
  for (const Variant& variant : allVariants()) {
    if (variant.split == Split::factorized) out.push_back(variant);
  }
  return out;
}

glm::ivec4 randomCell(std::mt19937_64& rng, int range) {
  std::uniform_int_distribution<int> coordinate(-range, range);
  return {coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng)};
}

TEST(Factorized, EveryNestedVariantOfDim3And4Factorizes) {
  // 2 nested hashes x 3 gradients x 2 fades x dims 3, 4.
  EXPECT_EQ(factorizedVariants().size(), 24u);
  for (const Variant& variant : factorizedVariants()) EXPECT_TRUE(info(variant.hash).nested);
}

// The identity the split rests on, on integers: H(X, Y, Z, W) == H2(X, Y + o(Z, W)).
TEST(Factorized, CornerHashIsTheSeedZero2DHashShiftedInY) {
  std::mt19937_64 rng(41);
  for (const Variant& base : factorizedVariants()) {
    for (std::uint32_t seed : {0u, 1u, 60u, 4294967295u}) {
      Variant variant = base;
      variant.seed = seed;
      Variant plane = variant;
      plane.dim = 2;
      plane.seed = 0;
      int mismatches = 0;
      for (int i = 0; i < 2000; ++i) {
        glm::ivec4 cell = randomCell(rng, i < 1000 ? 100 : 1000000);
        if (variant.dim == 3) cell.w = 0;
        const int offset = static_cast<int>(ref::factorOffset(variant, cell.z, cell.w));
        mismatches += ref::hash(variant, cell) != ref::hash(plane, {cell.x, cell.y + offset, 0, 0});
      }
      EXPECT_EQ(mismatches, 0) << canonicalName(variant);
    }
  }
}

// With components in {-1, 0, 1} and fractions on a coarse dyadic grid, every
// double operation of both evaluations is exact, so the two orders of the
// same algebra give the same number: exact equality, no tolerance.
TEST(Factorized, ByArithmeticEqualsDirectExactlyWhereDoubleIsExact) {
  std::mt19937_64 rng(42);
  int compared = 0;
  for (const Variant& base : factorizedVariants()) {
    if (base.gradient == Gradient::sphere) continue;  // float table entries: see the next test
    // Bits needed: 3D on the 1/8 grid 3 + 3 * 15 + 2; 4D on the 1/4 grid 2 + 4 * 10 + 3; < 53.
    const int steps = base.dim == 3 ? 8 : 4;
    std::uniform_int_distribution<int> step(0, steps - 1);
    for (std::uint32_t seed : {0u, 7u}) {
      Variant variant = base;
      variant.seed = seed;
      for (int i = 0; i < 3000; ++i) {
        ref::LatticePoint point;
        point.cell = randomCell(rng, 1000);
        if (variant.dim == 3) point.cell.w = 0;
        for (int axis = 0; axis < variant.dim; ++axis) point.frac[axis] = double(step(rng)) / steps;
        ASSERT_EQ(ref::factorizedNoise(variant, point), ref::noise(variant, point))
            << canonicalName(variant) << " at cell " << point.cell.x << "," << point.cell.y << ","
            << point.cell.z << "," << point.cell.w;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 16 * 2 * 3000);
}

// At arbitrary points the reordered sums round differently: the difference
// stays at the level of double rounding (measured about 1e-16).
TEST(Factorized, ByArithmeticEqualsDirectToDoubleRoundingAnywhere) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0;
  for (Variant variant : factorizedVariants()) {
    variant.seed = 3;
    for (int i = 0; i < 3000; ++i) {
      ref::LatticePoint point;
      point.cell = randomCell(rng, 100000);
      if (variant.dim == 3) point.cell.w = 0;
      for (int axis = 0; axis < variant.dim; ++axis) point.frac[axis] = unit(rng);
      const double difference =
          std::abs(ref::factorizedNoise(variant, point) - ref::noise(variant, point));
      ASSERT_LE(difference, 1e-14) << canonicalName(variant);
      worst = std::max(worst, difference);
    }
  }
  std::printf("factorized by arithmetic vs direct, random points: max |difference| = %.3g\n",
              worst);
  RecordProperty("max_difference", std::to_string(worst));
}

// With corner gradients zconst is the 2D noise itself (Olano's remark).
TEST(Factorized, ZconstIsTheTwoDimensionalNoiseWithCornerGradients) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Variant& variant : factorizedVariants()) {
    if (variant.gradient != Gradient::corner) continue;
    Variant plane = variant;
    plane.dim = 2;
    for (int i = 0; i < 2000; ++i) {
      const glm::ivec4 cell = randomCell(rng, 5000);
      const glm::dvec2 f{unit(rng), unit(rng)};
      const double direct =
          ref::noise(plane, ref::LatticePoint{{cell.x, cell.y, 0, 0}, {f.x, f.y, 0, 0}});
      ASSERT_NEAR(ref::factorTexel(variant, {cell.x, cell.y}, f).x, direct, 1e-15)
          << canonicalName(variant);
    }
  }
}

TEST(Lookups, WhatEachSplitReads) {
  SplitOptions options;
  Variant variant;  // modified 3D
  EXPECT_TRUE(lookupsFor(variant, options)->empty());
  variant.split = Split::factorized;
  auto factor = lookupsFor(variant, options);
  ASSERT_TRUE(factor.ok());
  ASSERT_EQ(factor->size(), 1u);
  EXPECT_EQ((*factor)[0].width, 61 * 4);
  EXPECT_EQ((*factor)[0].height, 61 * 4);
  EXPECT_EQ((*factor)[0].channels, 2);
  EXPECT_EQ((*factor)[0].vkFormat(), VK_FORMAT_R32G32_SFLOAT);
  variant.dim = 4;
  variant.hash = Hash::mod289;
  options.format = TextureFormat::float16;
  factor = lookupsFor(variant, options);
  ASSERT_TRUE(factor.ok());
  EXPECT_EQ((*factor)[0].named.size(), 3u);
  EXPECT_EQ((*factor)[0].vkFormat(), VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ((*factor)[0].imageBytes(), 1156u * 1156u * 8u);

  // 1D reads the 2D texture's row 0 when corner gradients make it a slice.
  Variant line;
  line.dim = 1;
  line.split = Split::texture;
  auto shared = lookupsFor(line, {});
  ASSERT_TRUE(shared.ok());
  EXPECT_EQ((*shared)[0].height, (*shared)[0].width);
  EXPECT_EQ((*shared)[0].bakeVariant.dim, 2);
  line.gradient = Gradient::edge;
  auto own = lookupsFor(line, {});
  ASSERT_TRUE(own.ok());
  EXPECT_EQ((*own)[0].height, 1);
  line.hash = Hash::perm;
  line.gradient = Gradient::corner;  // perm: no slice property promised
  EXPECT_EQ((*lookupsFor(line, {}))[0].height, 1);
  EXPECT_EQ((*lookupsFor(line, {}))[0].width, 256 * 4);
}

TEST(Lookups, DensityOutsideTheRangeOrTheMemoryLimitIsBadUsage) {
  Variant variant;
  variant.split = Split::factorized;
  for (int k : {0, -1, 33}) {
    SplitOptions options;
    options.texelsPerUnit = k;
    auto refused = lookupsFor(variant, options);
    ASSERT_FALSE(refused.ok()) << k;
    EXPECT_EQ(refused.error().kind, ErrorKind::usage);
    EXPECT_EQ(refused.error().message.rfind("{texels-per-unit}", 0), 0u) << refused.error().message;
  }
  variant.dim = 4;
  variant.hash = Hash::mod289;
  SplitOptions dense;
  dense.texelsPerUnit = 32;  // 9248^2 RGBA32F = 1.3 GiB
  auto big = lookupsFor(variant, dense);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("MiB limit"), std::string::npos) << big.error().message;
  dense.format = TextureFormat::float16;  // 0.64 GiB
  EXPECT_TRUE(lookupsFor(variant, dense).ok());
}

// The library form of every texture-based split, included into a user's
// compute shader, compiles and validates: its samplers sit at the bindings
// from 0, after the tables when it reads them, each placed by its own macro
// (NG_FACTOR_BINDING, ...: gen/library_form.h).
TEST(Splits, LibraryFormCompilesInsideAUserShader) {
  int compiled = 0;
  for (const Variant& variant : allVariants()) {
    if (variant.split == Split::compute) continue;
    for (TableLayout layout : {TableLayout::gems, TableLayout::plain}) {
      if (layout == TableLayout::plain && variant.split != Split::table) continue;
      GlslOptions options;
      options.form = ShaderForm::library;
      options.tableLayout = layout;
      auto library = generateGlsl(variant, options);
      ASSERT_TRUE(library.ok()) << canonicalName(variant) << ": " << library.error().message;
      for (const std::string& texture : lookupTextureNames(variant, layout)) {
        std::string macro = "binding = NG_" + texture + "_BINDING";
        for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        macro.replace(0, 10, "binding = ");
        EXPECT_NE(library->source.find(macro), std::string::npos) << macro;
      }
      const char* argument[] = {"", "0.25", "vec2(0.25, 1.5)", "vec3(0.25, 1.5, -2.0)",
                                "vec4(0.25, 1.5, -2.0, 3.0)"};
      const std::string user =
          "#version 450\n" + library->source +
          "layout(local_size_x = 1) in;\n"
          "layout(std430, set = 1, binding = 0) writeonly buffer Out { float value; } out_;\n"
          "void main() { out_.value = ng_noise" +
          std::to_string(variant.dim) + "(" + argument[variant.dim] + "); }\n";
      auto spirv = compileCompute(user, canonicalName(variant) + " in a user shader");
      ASSERT_TRUE(spirv.ok()) << canonicalName(variant) << ": " << spirv.error().message;
      EXPECT_TRUE(validateSpirv(*spirv, TargetEnv::vulkan1_0).ok()) << canonicalName(variant);
      ++compiled;
    }
  }
  EXPECT_GE(compiled, 40);
}

TEST(Splits, CombinationsThatCannotFactorizeSayWhy) {
  Variant variant;
  variant.split = Split::factorized;
  for (Hash hash : {Hash::perm, Hash::pcg}) {
    variant.hash = hash;
    const auto status = validate(variant);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("nested"), std::string::npos);
  }
  variant.hash = Hash::mod61;
  for (int dim : {1, 2}) {
    variant.dim = dim;
    EXPECT_NE(validate(variant).error().message.find("applies to dim 3 to 4"), std::string::npos);
  }
  variant.split = Split::texture;
  variant.dim = 2;
  variant.hash = Hash::pcg;
  EXPECT_NE(validate(variant).error().message.find("period"), std::string::npos);
}

}  // namespace
}  // namespace noisegen
