// The request layer (src/request/): strict numbers, field references in
// errors, the variant fields, the plane limits and distinct outputs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/output_paths.h"
#include "request/emit_request.h"
#include "request/numbers.h"
#include "request/render_request.h"
#include "request/variant_request.h"
#include "util/error_text.h"

namespace noisegen {
namespace {

Fields renderFields(std::initializer_list<std::pair<const char*, const char*>> given) {
  Fields fields(Command::render);
  for (const auto& [name, text] : given) fields.add(name, text);
  return fields;
}

TEST(ErrorText, SpellsFieldReferencesAndKeepsOtherBraces) {
  const auto flags = [](std::string_view name) { return "--" + std::string(name); };
  EXPECT_EQ(spellFields("{octaves} 0: needs {fractal}", flags), "--octaves 0: needs --fractal");
  EXPECT_EQ(spellFields("json {\"a\": 1} {} {A} {x", flags), "json {\"a\": 1} {} {A} {x");
  EXPECT_EQ(plainText(usageError("{texels-per-unit} 0: must be 1 to 32")),
            "texels-per-unit 0: must be 1 to 32");
}

TEST(Numbers, WholeNumbersAreDecimal) {
  EXPECT_EQ(*parseInteger("017", "octaves", 1, 100), 17);
  EXPECT_EQ(*parseInteger("0377", "max-pixels", 1, 1000), 377);
  EXPECT_FALSE(parseInteger("0x10", "octaves", 1, 100).ok());
  EXPECT_FALSE(parseInteger("+3", "octaves", 1, 100).ok());
  EXPECT_FALSE(parseInteger("3.0", "octaves", 1, 100).ok());
  const auto big = parseInteger("99999999999999999999999", "seed", 0, 4294967295);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("must be 0 to 4294967295"), std::string::npos);
}

TEST(Numbers, NegativeZeroAndSubnormalsReadAsZero) {
  const double negativeZero = *parseNumber("-0", "gain");
  EXPECT_EQ(negativeZero, 0.0);
  EXPECT_FALSE(std::signbit(negativeZero));
  EXPECT_EQ(*parseNumber("4.9e-324", "gain"), 0.0);
  EXPECT_EQ(*parseNumber("1e-39", "gain"), 0.0);  // subnormal in float
  EXPECT_EQ(*parseNumber("1.5e-38", "gain"), 1.5e-38);
  EXPECT_FALSE(parseNumber("nan", "gain").ok());
  EXPECT_FALSE(parseNumber("inf", "gain").ok());
  EXPECT_FALSE(parseNumber("1e999", "gain").ok());
}

TEST(Numbers, BadTokensAreQuotedShort) {
  const std::string token(5000, '7');
  const auto error = parseNumber(token + "x", "scale").error().message;
  EXPECT_LT(error.size(), 120u) << error;
  EXPECT_NE(error.find("5001 characters"), std::string::npos) << error;
}

TEST(VariantFields, PresetAxesAndShaping) {
  auto variant = variantFromFields(renderFields(
      {{"preset", "improved"}, {"dim", "2"}, {"seed", "9"}, {"fractal", "fbm"}, {"octaves", "6"}}));
  ASSERT_TRUE(variant.ok()) << variant.error().message;
  EXPECT_EQ(canonicalName(*variant), "d2-edge-perm-quintic-compute-s9-fbm-o6-l2-g0.5");
}

TEST(VariantFields, MarbleBringsTurbulenceAndItsDefaults) {
  auto variant = variantFromFields(renderFields({{"pattern", "marble"}}));
  ASSERT_TRUE(variant.ok()) << variant.error().message;
  EXPECT_EQ(variant->shaping.fractal, Fractal::turbulence);
  EXPECT_EQ(variant->shaping.frequency, 0.75);
  EXPECT_EQ(variant->shaping.strength, 0.75);
}

TEST(VariantFields, SpecWithAnotherFieldNamesBothAndSuggestsTheName) {
  auto variant =
      variantFromFields(renderFields({{"spec", "d3-corner-mod61-quintic-compute"}, {"seed", "7"}}));
  ASSERT_FALSE(variant.ok());
  EXPECT_EQ(variant.error().kind, ErrorKind::usage);
  EXPECT_EQ(variant.error().message,
            "{seed} '7': cannot be combined with {spec} (the name fixes every axis and shaping "
            "option); for both, use {spec} d3-corner-mod61-quintic-compute-s7");
}

TEST(VariantFields, ErrorsNameTheField) {
  const auto message = [](std::initializer_list<std::pair<const char*, const char*>> given) {
    auto variant = variantFromFields(renderFields(given));
    return variant.ok() ? std::string("ok") : variant.error().message;
  };
  EXPECT_EQ(message({{"dim", "5"}}), "{dim} 5: must be 1 to 4");
  EXPECT_EQ(message({{"hash", "nope"}}),
            "{hash} 'nope': unknown hash (allowed: perm, mod61, mod289, pcg)");
  EXPECT_EQ(message({{"octaves", "3"}}), "{octaves}: needs {fractal} fbm, turbulence or ridged");
  EXPECT_EQ(message({{"period", "0"}}), "{period} 0: must be 1 to 61 for hash 'mod61'");
  EXPECT_EQ(message({{"split", "texture"}}), "{split} texture: applies to dim 1 to 2 (got 3)");
  EXPECT_EQ(message({{"gain", "-0"}, {"fractal", "fbm"}}),
            "{gain} 0: must be greater than 0 and at most 1");
}

TEST(Plane, LimitsAreCheckedInTheLibrary) {
  PlaneRequest request;
  request.width = 1000;
  request.height = 1000;
  request.maxPixels = 999999;
  auto refused = makePlane(request);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message.rfind("{size} 1000x1000: 1000000 pixels", 0), 0u);
  request.maxPixels = 1000000;
  EXPECT_TRUE(makePlane(request).ok());
  request.origin = {1e9, 0, 0, 0};
  EXPECT_EQ(makePlane(request).error().message.rfind("{origin}/{scale}", 0), 0u);
  request.origin = {0, 0, 0, 0};
  request.region = glm::ivec4(900, 0, 200, 10);
  EXPECT_EQ(makePlane(request).error().message.rfind("{region}", 0), 0u);
  request.region = glm::ivec4(800, 0, 200, 10);
  auto region = makePlane(request);
  ASSERT_TRUE(region.ok());
  EXPECT_EQ(region->width, 200);
  EXPECT_EQ(region->regionX, 800);
}

TEST(Outputs, OneFileUnderTwoNamesIsRefused) {
  const auto dir =
      std::filesystem::path(testing::TempDir()) / ("ng-outputs-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "a.npy") << "x";
  std::filesystem::create_hard_link(dir / "a.npy", dir / "linked.npy");
  const std::string a = (dir / "a.npy").string();
  EXPECT_FALSE(
      io::checkDistinctOutputs({{a, "output"}, {(dir / "sub/../a.npy").string(), "json"}}).ok());
  EXPECT_FALSE(
      io::checkDistinctOutputs({{a, "output"}, {(dir / "linked.npy").string(), "output"}}).ok());
  EXPECT_TRUE(io::checkDistinctOutputs({{a, "output"}, {(dir / "b.npy").string(), "output"}}).ok());
  EXPECT_TRUE(io::checkDistinctOutputs({{"-", "output"}, {"-", "json"}}).ok());
  std::filesystem::remove_all(dir);
}

TEST(Manifest, KeysAreTheEmitFields) {
  auto entries = parseManifest(
      R"({"outputs": [{"spec": "d2-edge-perm-quintic-table", "table_layout": "plain",
      "output": "x.glsl", "as": "library", "prefix": "p_", "tables_set": 1}]})",
      "m.json");
  ASSERT_TRUE(entries.ok()) << entries.error().message;
  ASSERT_EQ(entries->size(), 1u);
  const EmitRequest& request = (*entries)[0].request;
  EXPECT_EQ(request.glsl.tableLayout, TableLayout::plain);
  EXPECT_EQ(request.glsl.form, ShaderForm::library);
  EXPECT_EQ(request.glsl.prefix, "p_");
  EXPECT_EQ(request.glsl.tablesSet, 1);
  auto unknown = parseManifest(R"({"outputs": [{"output": "x.glsl", "colour": 1}]})", "m.json");
  EXPECT_EQ(unknown.error().message, "m.json: outputs[0]: unknown key \"colour\"");
  auto dashed =
      parseManifest(R"({"outputs": [{"output": "x.glsl", "target-env": "x"}]})", "m.json");
  EXPECT_EQ(dashed.error().message, "m.json: outputs[0]: unknown key \"target-env\"");
}

}  // namespace
}  // namespace noisegen
