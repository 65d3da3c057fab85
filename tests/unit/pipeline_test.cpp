// Template assembly and in-process compilation, for every registry variant.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compile/compile.h"
#include "gen/embedded_templates.h"
#include "gen/generate.h"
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

}  // namespace
}  // namespace noisegen
