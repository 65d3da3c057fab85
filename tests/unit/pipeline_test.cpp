// Template assembly and in-process compilation, for every registry variant.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "compile/compile.h"
#include "gen/embedded_templates.h"
#include "gen/generate.h"
#include "gen/specialization.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

TEST(Generate, EveryVariantCompilesAndValidates) {
  int compiled = 0;
  for (const Variant& variant : allVariants()) {
    auto glsl = generateGlsl(variant, ShaderForm::shader);
    ASSERT_TRUE(glsl.ok()) << canonicalName(variant) << ": " << glsl.error().message;
    auto spirv = compileCompute(glsl->source, glsl->name);
    ASSERT_TRUE(spirv.ok()) << canonicalName(variant) << ": " << spirv.error().message;
    EXPECT_TRUE(validateSpirv(*spirv, TargetEnv::vulkan1_0).ok()) << canonicalName(variant);
    ++compiled;
  }
  EXPECT_EQ(compiled, int(allVariants().size()));
}

TEST(Generate, HeaderNamesTheVariantAndTheCommand) {
  Variant variant;
  variant.seed = 9;
  auto glsl = generateGlsl(variant, ShaderForm::shader);
  ASSERT_TRUE(glsl.ok());
  EXPECT_EQ(glsl->source.rfind("#version 450\n", 0), 0u);
  EXPECT_NE(glsl->source.find("d3-corner-mod61-quintic-compute-s9"), std::string::npos);
  EXPECT_NE(glsl->source.find("noisegen emit --spec d3-corner-mod61-quintic-compute-s9"),
            std::string::npos);
  EXPECT_NE(glsl->source.find("#define NG_SEED 9u"), std::string::npos);
  EXPECT_NE(glsl->source.find("#line 1 \"templates/hash/mod61.glsl\""), std::string::npos);
}

TEST(Generate, ReadsOnlyTheTemplatesOfTheVariant) {
  Variant variant;
  variant.hash = Hash::pcg;
  variant.gradient = Gradient::edge;
  variant.dim = 2;
  const auto names = templatesFor(variant, ShaderForm::shader);
  EXPECT_NE(std::find(names.begin(), names.end(), "templates/hash/pcg.glsl"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "templates/gradient/edge.glsl"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "templates/noise/noise2.glsl"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "templates/hash/mod61.glsl"), names.end());
}

// Simplex noise's runs walk through the faces where kernels end with their
// simplices (r^2 = 0.5 in 2D-4D, 1 in 1D) and cut exactly located segments
// where they reach past them (Gustavson's 0.6 in 3D/4D, webgl-noise's in
// 4D); the preamble says which, and only the run's own file is read.
TEST(Generate, SimplexRunsWalkWhereKernelsEndWithTheirSimplices) {
  const struct {
    const char* name;
    bool walks;
  } cases[] = {
      {"d1-simplex-corner-pcg-compute", true},    {"d2-simplex-edge-perm-compute", true},
      {"d3-simplex-edge-perm-compute", false},    {"d4-simplex-edge-perm-compute", false},
      {"d3-simplex-ashima-mod289-compute", true}, {"d4-simplex-ashima-mod289-compute", false},
      {"d3-simplex-corner-mod61-compute", true},  {"d4-simplex-corner-pcg-compute", true}};
  for (const auto& c : cases) {
    auto variant = parseVariant(c.name);
    ASSERT_TRUE(variant.ok()) << c.name;
    EXPECT_EQ(simplexKernelEndsWithItsSimplices(*variant), c.walks) << c.name;
    const auto names = templatesFor(*variant, ShaderForm::shader);
    const auto has = [&](std::string_view file) {
      return std::find(names.begin(), names.end(), file) != names.end();
    };
    EXPECT_TRUE(has("templates/simplex/run_rows.glsl")) << c.name;
    EXPECT_EQ(has("templates/simplex/run_walk.glsl"), c.walks) << c.name;
    EXPECT_EQ(has("templates/simplex/run_segments.glsl"), !c.walks) << c.name;
    auto glsl = generateGlsl(*variant, ShaderForm::shader);
    ASSERT_TRUE(glsl.ok()) << c.name;
    EXPECT_NE(
        glsl->source.find(std::string("#define NG_SIMPLEX_KERNEL_ENDS ") + (c.walks ? "1" : "0")),
        std::string::npos)
        << c.name;
  }
  // Shaped simplex noise is evaluated per pixel and reads neither.
  auto shaped = parseVariant("d3-simplex-corner-pcg-compute-fbm-o4-l2-g0.5");
  ASSERT_TRUE(shaped.ok());
  const auto names = templatesFor(*shaped, ShaderForm::shader);
  EXPECT_EQ(std::find(names.begin(), names.end(), "templates/simplex/run_rows.glsl"), names.end());
}

TEST(Generate, OutputIsByteIdenticalAcrossRuns) {
  for (const Variant& variant : allVariants()) {
    auto first = generateGlsl(variant, ShaderForm::shader);
    auto second = generateGlsl(variant, ShaderForm::shader);
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_EQ(first->source, second->source) << canonicalName(variant);
  }
}

// The optimized compile is slow: one variant per dimension, 1D to 4D.
TEST(Generate, OptimizedSpirvIsByteIdenticalAcrossRuns) {
  int dims = 0;
  for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
    Variant variant;
    variant.dim = dim;
    auto first = generateGlsl(variant, ShaderForm::shader);
    auto second = generateGlsl(variant, ShaderForm::shader);
    ASSERT_TRUE(first.ok() && second.ok());
    auto a = compileCompute(first->source, first->name, {TargetEnv::vulkan1_0, true});
    auto b = compileCompute(second->source, second->name, {TargetEnv::vulkan1_0, true});
    ASSERT_TRUE(a.ok() && b.ok()) << canonicalName(variant);
    EXPECT_EQ(a->words, b->words) << canonicalName(variant);
    ++dims;
  }
  EXPECT_EQ(dims, 4);
}

TEST(Generate, UnsupportedVariantIsRefused) {
  Variant variant;
  variant.split = Split::factorized;
  variant.hash = Hash::pcg;
  auto glsl = generateGlsl(variant, ShaderForm::shader);
  ASSERT_FALSE(glsl.ok());
  EXPECT_EQ(glsl.error().kind, ErrorKind::usage);
}

// A compile error must name the template file and line, not "shader:340".
TEST(Compile, ErrorsNameTheTemplateAndLine) {
  const auto root = std::filesystem::path(testing::TempDir()) / "ng-broken-templates";
  for (const EmbeddedFile& file : embeddedTemplates()) {
    const auto path = root / file.name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << file.contents;
  }
  {
    std::ofstream broken(root / "templates/hash/mod61.glsl", std::ios::app);
    broken << "\nthis is not glsl;\n";
  }
  const auto lines = [&] {
    std::ifstream in(root / "templates/hash/mod61.glsl");
    int count = 0;
    for (std::string line; std::getline(in, line);) ++count;
    return count;
  }();
  auto glsl = generateGlsl(Variant{}, ShaderForm::shader, TemplateSource::directory(root));
  ASSERT_TRUE(glsl.ok());
  auto spirv = compileCompute(glsl->source, glsl->name);
  ASSERT_FALSE(spirv.ok());
  EXPECT_NE(spirv.error().message.find("templates/hash/mod61.glsl:" + std::to_string(lines)),
            std::string::npos)
      << spirv.error().message;
}

TEST(Templates, EveryAssembledTemplateIsEmbedded) {
  EXPECT_GE(embeddedTemplates().size(), 13u);
  for (const Variant& variant : allVariants()) {
    for (const FormInfo& form : forms()) {
      for (const std::string& name : templatesFor(variant, form.value)) {
        EXPECT_TRUE(TemplateSource::embedded().read(name).ok()) << name;
      }
    }
  }
}

// Every template file a registry row names exists (templates/README.md says
// what each must define).
TEST(Templates, EveryRegistryTemplateIsEmbedded) {
  std::vector<std::string_view> named;
  for (const HashInfo& hash : hashes())
    named.insert(named.end(), {hash.templateFile, hash.skeletonFile});
  for (const GradientInfo& gradient : gradients()) named.push_back(gradient.templateFile);
  for (const SplitInfo& split : splits()) {
    named.insert(named.end(), {split.cornerTemplate, split.noiseTemplate, split.renderTemplate,
                               split.bakeTemplate});
  }
  for (const FormInfo& form : forms())
    named.insert(named.end(), {form.mainTemplate, form.shapedMainTemplate});
  for (std::string_view name : named) {
    if (name.empty()) continue;
    EXPECT_TRUE(TemplateSource::embedded().read(std::string(name)).ok()) << name;
  }
}

// The values the renderer gives a shader's specialization constants follow
// the plane: NG_OBLIQUE_ROWS from the row's y, z, w steps, NG_WIDE_RUNS
// where cells span 32 pixels or more along x, NG_FINE_FROM the first octave
// whose cells span fewer than 8 pixels along x (or under 4, without
// derivatives, where only that keeps the pixel loop written out),
// NG_SHARED_UNTIL the first whose cells span less than one, NG_PAIRED_UNTIL
// the first whose cells span less than two.
TEST(Specialization, ValuesFollowThePlane) {
  using Values = std::vector<std::uint32_t>;
  const auto along = [](float x) { return std::array<float, 4>{x, 0.0f, 0.0f, 0.0f}; };
  const Variant plain = *parseVariant("d3-corner-mod61-quintic-compute");
  ASSERT_EQ(specializationConstants(plain, ShaderForm::shader).size(), 2u);
  // NG_WIDE_RUNS where cells span 32 pixels or more along x, and only there
  // does an invocation render 32 pixels.
  EXPECT_EQ(specializationFor(plain, ShaderForm::shader, along(1.0f / 64)), (Values{0, 1}));
  EXPECT_EQ(specializationFor(plain, ShaderForm::shader, along(-1.0f / 32)), (Values{0, 1}));
  EXPECT_EQ(specializationFor(plain, ShaderForm::shader, along(1.0f / 31)), (Values{0, 0}));
  EXPECT_EQ(specializationFor(plain, ShaderForm::shader, std::array<float, 4>{0.1f, 0.01f, 0, 0}),
            (Values{1, 0}));
  EXPECT_EQ(specializationFor(plain, ShaderForm::shader, std::array<float, 4>{0.01f, 0.01f, 0, 0}),
            (Values{1, 0}));
  EXPECT_EQ(columnsPerInvocationFor(plain, ShaderForm::shader, Values{0, 1}, 16), 32);
  EXPECT_EQ(columnsPerInvocationFor(plain, ShaderForm::shader, Values{0, 0}, 16), 16);
  EXPECT_EQ(columnsPerInvocationFor(plain, ShaderForm::shader, Values{1, 0}, 16), 16);
  EXPECT_TRUE(specializationConstants(plain, ShaderForm::library).empty());

  const Variant fbm = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o8-l2-g0.5");
  const auto constants = specializationConstants(fbm, ShaderForm::shader);
  ASSERT_EQ(constants.size(), 4u);
  EXPECT_EQ(constants[1].name, "NG_FINE_FROM");
  EXPECT_EQ(constants[1].defaultValue, 0u);
  EXPECT_EQ(constants[2].name, "NG_SHARED_UNTIL");
  EXPECT_EQ(constants[2].defaultValue, 0u);
  EXPECT_EQ(constants[3].name, "NG_PAIRED_UNTIL");
  EXPECT_EQ(constants[3].defaultValue, 0u);
  // Octave k's cells span 64 / 2^k pixels: octave 4's four (fewer than 8:
  // the pixel loop from there, paired), 5's two, 6's one, 7's half.
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 7, 6}));
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, along(-1.0f / 16)), (Values{0, 2, 5, 4}));
  // 32 pixels per cell: octave 3's 4 would make five fine octaves, more than
  // the pixel loop writes out, so it starts at octave 4 (two pixels), paired.
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, along(1.0f / 32)), (Values{0, 4, 6, 5}));
  // Nine octaves at 1/64 likewise; with derivatives octave 4 joins them.
  const Variant nine = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o9-l2-g0.5");
  EXPECT_EQ(specializationFor(nine, ShaderForm::shader, along(1.0f / 64)), (Values{0, 5, 7, 6}));
  const Variant nineSlopes = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o9-l2-g0.5-deriv");
  EXPECT_EQ(specializationFor(nineSlopes, ShaderForm::shader, along(1.0f / 64)),
            (Values{0, 4, 7, 6}));
  // Twelve: too many to write out from either octave, so from octave 4.
  const Variant twelve = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o12-l2-g0.5");
  EXPECT_EQ(specializationFor(twelve, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 7, 6}));
  // Derivatives choose the same at 8 octaves.
  const Variant slopes = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o8-l2-g0.5-deriv");
  EXPECT_EQ(specializationFor(slopes, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 7, 6}));
  const Variant six = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o6-l2-g0.5");
  EXPECT_EQ(specializationFor(six, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 6, 6}));
  // Four octaves at 1/64: octave 3's cells span 8 pixels, so there is no
  // pixel loop.
  const Variant four = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o4-l2-g0.5");
  EXPECT_EQ(specializationFor(four, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 4, 4}));
  const Variant five = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o5-l2-g0.5-deriv");
  EXPECT_EQ(specializationFor(five, ShaderForm::shader, along(1.0f / 64)), (Values{0, 4, 5, 5}));
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, along(1.0f / 1024)), (Values{0, 8, 8, 8}));
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, along(1.7f)), (Values{0, 0, 0, 0}));
  // Oblique rows and other lacunarities take the other path: the default.
  EXPECT_EQ(specializationFor(fbm, ShaderForm::shader, std::array<float, 4>{0.1f, 0, 0.2f, 0}),
            (Values{1, 0, 0, 0}));
  const Variant three = *parseVariant("d3-corner-mod61-quintic-compute-fbm-o8-l3-g0.5");
  EXPECT_EQ(specializationFor(three, ShaderForm::shader, along(1.0f / 64)), (Values{0, 0, 0, 0}));
  const Variant single = *parseVariant("d3-corner-mod61-quintic-compute-deriv");
  EXPECT_EQ(specializationFor(single, ShaderForm::shader, along(0.5f)), (Values{0, 0, 1, 1}));
  EXPECT_EQ(specializationFor(single, ShaderForm::shader, along(0.75f)), (Values{0, 0, 1, 0}));
  EXPECT_EQ(specializationFor(single, ShaderForm::shader, along(2.0f)), (Values{0, 0, 0, 0}));
  const Variant value = *parseVariant("d3-value-mod61-quintic-compute-fbm-o4-l2-g0.5");
  EXPECT_TRUE(specializationConstants(value, ShaderForm::shader).empty());
}

// Simplex runs that walk through the faces take each pixel on its own once
// a pixel's step is longer than half a lattice unit (NG_LONG_STEPS): the
// step's length over the variant's axes. The exactly located segments (r^2
// = 0.6) have no constant.
TEST(Specialization, SimplexWalkGoesPixelByPixelForLongSteps) {
  using Values = std::vector<std::uint32_t>;
  for (const ShaderForm form : {ShaderForm::shader, ShaderForm::gpuShader}) {
    const Variant walk = *parseVariant("d3-simplex-ashima-mod289-compute");
    const auto constants = specializationConstants(walk, form);
    ASSERT_EQ(constants.size(), 1u);
    EXPECT_EQ(constants[0].name, "NG_LONG_STEPS");
    EXPECT_EQ(constants[0].defaultValue, 0u);
    EXPECT_EQ(specializationFor(walk, form, std::array<float, 4>{1.0f / 64, 0, 0, 0}), Values{0});
    EXPECT_EQ(specializationFor(walk, form, std::array<float, 4>{0.49f, 0, 0, 0}), Values{0});
    EXPECT_EQ(specializationFor(walk, form, std::array<float, 4>{-0.51f, 0, 0, 0}), Values{1});
    EXPECT_EQ(specializationFor(walk, form, std::array<float, 4>{0.3f, 0.3f, 0.3f, 0}), Values{1});
    // A 2D variant reads only x and y.
    const Variant flat = *parseVariant("d2-simplex-corner-pcg-compute");
    EXPECT_EQ(specializationFor(flat, form, std::array<float, 4>{0.3f, 0.3f, 0.9f, 0}), Values{0});
    EXPECT_TRUE(
        specializationConstants(*parseVariant("d3-simplex-edge-perm-compute"), form).empty());
  }
  EXPECT_TRUE(specializationConstants(*parseVariant("d3-simplex-ashima-mod289-compute"),
                                      ShaderForm::library)
                  .empty());
}

}  // namespace
}  // namespace noisegen
