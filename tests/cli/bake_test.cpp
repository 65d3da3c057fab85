// `noisegen bake` and the split options of `render`: the files written, and
// bad usage (exit 2, one line naming the option, nothing written).
#include <nlohmann/json.hpp>

#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

using BakeTest = CliTest;

std::vector<std::string> with(std::vector<std::string> base,
                              const std::vector<std::string>& extra) {
  base.insert(base.end(), extra.begin(), extra.end());
  return base;
}

TEST_F(BakeTest, WritesTheExrAndItsSidecar) {
  const auto r = run({"bake", "--spec", "d4-corner-mod61-quintic-factorized", "--texels-per-unit",
                      "2", "--texture-format", "float16", "-o", "lut.exr"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"lut.exr", "lut.json"}));
  const std::string exr = read("lut.exr");
  ASSERT_GE(exr.size(), 4u);
  EXPECT_EQ(exr.compare(0, 4, "\x76\x2f\x31\x01"), 0);  // the EXR magic number
  const auto json = nlohmann::json::parse(read("lut.json"));
  EXPECT_EQ(json["variant"], "d4-corner-mod61-quintic-factorized");
  EXPECT_EQ(json["period"], 61);
  EXPECT_EQ(json["texels_per_unit"], 2);
  EXPECT_EQ(json["format"], "float16");
  EXPECT_EQ(json["texture_reads_per_evaluation"], 4);
  const auto& texture = json["textures"][0];
  EXPECT_EQ(texture["width"], 122);
  EXPECT_EQ(texture["vk_format"], "VK_FORMAT_R16G16B16A16_SFLOAT");
  EXPECT_EQ(texture["sampler"]["address_mode_u"], "repeat");
  EXPECT_EQ(texture["channels"][2]["name"], "wgrad");
}

TEST_F(BakeTest, TableSplitWritesOnePartPerTable) {
  const auto r = run({"bake", "--preset", "improved", "--split", "table", "-o", "perm.exr"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const auto json = nlohmann::json::parse(read("perm.json"));
  EXPECT_EQ(json["table_layout"], "gems");
  EXPECT_EQ(json["texture_reads_per_evaluation"], 9);
  ASSERT_EQ(json["textures"].size(), 2u);
  EXPECT_EQ(json["textures"][0]["name"], "perm2d");
  EXPECT_EQ(json["textures"][0]["height"], 256);
  EXPECT_EQ(json["textures"][1]["name"], "permgrad");
  EXPECT_EQ(json["textures"][1]["sampler"]["mag_filter"], "nearest");
  const auto fromFile = run({"render", "--preset", "improved", "--split", "table", "--lookup",
                             "perm.exr", "--size", "32x16", "-o", "a.npy"});
  ASSERT_EQ(fromFile.exitStatus, 0) << describe(fromFile);
  const auto compute = run({"render", "--preset", "improved", "--size", "32x16", "-o", "b.npy"});
  ASSERT_EQ(compute.exitStatus, 0) << describe(compute);
  EXPECT_EQ(read("a.npy"), read("b.npy"));  // table equals compute exactly

  // The plain layout's file carries its layout: render reads it from there.
  ASSERT_EQ(run({"bake", "--preset", "improved", "--split", "table", "--table-layout", "plain",
                 "-o", "plain.exr"})
                .exitStatus,
            0);
  EXPECT_EQ(nlohmann::json::parse(read("plain.json"))["textures"][0]["name"], "perm");
  const auto fromPlain = run({"render", "--preset", "improved", "--split", "table", "--lookup",
                              "plain.exr", "--size", "32x16", "-o", "c.npy"});
  ASSERT_EQ(fromPlain.exitStatus, 0) << describe(fromPlain);
  EXPECT_EQ(read("c.npy"), read("b.npy"));
}

TEST_F(BakeTest, RenderFromTheBakedFileEqualsRenderThatBakes) {
  ASSERT_EQ(run({"bake", "--split", "texture", "--dim", "2", "-o", "t.exr"}).exitStatus, 0);
  const auto fromFile = run({"render", "--split", "texture", "--dim", "2", "--lookup", "t.exr",
                             "--size", "64x32", "-o", "a.npy"});
  ASSERT_EQ(fromFile.exitStatus, 0) << describe(fromFile);
  const auto baked =
      run({"render", "--split", "texture", "--dim", "2", "--size", "64x32", "-o", "b.npy"});
  ASSERT_EQ(baked.exitStatus, 0) << describe(baked);
  EXPECT_EQ(read("a.npy"), read("b.npy"));
}

// Pre-baked octaves (docs/splits.md): the sidecar names the sum the one
// texture holds, a render with a pattern on top reads the same file, and a
// file baked with other octaves is refused.
TEST_F(BakeTest, PrebakedFractalSumReadsBackFromTheFile) {
  const std::vector<std::string> fbm{"--split",   "texture", "--dim",     "2",
                                     "--fractal", "fbm",     "--octaves", "3"};
  ASSERT_EQ(run(with(with({"bake"}, fbm), {"-o", "fbm.exr"})).exitStatus, 0);
  const auto json = nlohmann::json::parse(read("fbm.json"));
  EXPECT_EQ(json["variant"], "d2-corner-mod61-quintic-texture-fbm-o3-l2-g0.5");
  EXPECT_EQ(json["texture_reads_per_evaluation"], 1);
  EXPECT_EQ(json["prebaked_fractal"]["fractal"], "fbm");
  EXPECT_EQ(json["prebaked_fractal"]["octaves"], 3);
  EXPECT_EQ(json["textures"][0]["width"], 244);
  const std::vector<std::string> render = with({"render"}, fbm);
  const auto fromFile =
      run(with(render, {"--lookup", "fbm.exr", "--size", "48x40", "-o", "a.npy"}));
  ASSERT_EQ(fromFile.exitStatus, 0) << describe(fromFile);
  ASSERT_EQ(run(with(render, {"--size", "48x40", "-o", "b.npy"})).exitStatus, 0);
  EXPECT_EQ(read("a.npy"), read("b.npy"));
  const auto marble = with(render, {"--pattern", "marble", "--size", "48x40"});
  ASSERT_EQ(run(with(marble, {"--lookup", "fbm.exr", "-o", "m1.npy"})).exitStatus, 0);
  ASSERT_EQ(run(with(marble, {"-o", "m2.npy"})).exitStatus, 0);
  EXPECT_EQ(read("m1.npy"), read("m2.npy"));
  const auto other = run({"render", "--split", "texture", "--dim", "2", "--fractal", "fbm",
                          "--octaves", "4", "--lookup", "fbm.exr", "-o", "c.npy"});
  EXPECT_EQ(other.exitStatus, 2) << describe(other);
  EXPECT_TRUE(contains(other.err, "fbm-o3")) << other.err;

  // The factorized split reads its one (octave-free) texture per octave.
  ASSERT_EQ(
      run({"bake", "--split", "factorized", "--fractal", "turbulence", "-o", "f.exr"}).exitStatus,
      0);
  const auto factor = nlohmann::json::parse(read("f.json"));
  EXPECT_EQ(factor["texture_reads_per_evaluation"], 8);  // 2 reads x 4 octaves
  EXPECT_FALSE(factor.contains("prebaked_fractal"));
}

TEST_F(BakeTest, EvalAndEmitTakeTheSplitOptions) {
  const std::string points = "0.3 1.7 2.2\n-5.5 3.25 9.9\n";
  const auto exact = run({"eval", "--dim", "3"}, points);
  const auto factorized =
      run({"eval", "--dim", "3", "--split", "factorized", "--texels-per-unit", "16"}, points);
  ASSERT_EQ(exact.exitStatus, 0) << describe(exact);
  ASSERT_EQ(factorized.exitStatus, 0) << describe(factorized);
  const auto a = splitLines(exact.out);
  const auto b = splitLines(factorized.out);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(std::stod(a[i]), std::stod(b[i]), 4.0 / 256.0);
  EXPECT_NE(a, b);  // it does read the texture

  const auto plain = run(
      {"emit", "--preset", "improved", "--split", "table", "--table-layout", "plain", "-o", "-"});
  ASSERT_EQ(plain.exitStatus, 0) << describe(plain);
  EXPECT_TRUE(contains(plain.out, "#define NG_TABLE_GEMS 0"));
  EXPECT_TRUE(contains(plain.out, "--table-layout plain"));  // the command that reproduces it
  const auto gems = run({"emit", "--preset", "improved", "--split", "table", "-o", "-"});
  EXPECT_TRUE(contains(gems.out, "#define NG_TABLE_GEMS 1"));
}

struct BadBake {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> mentions;
  std::vector<std::string> setup;  // a bake run first, its files then belong to the folder
};

void PrintTo(const BadBake& bad, std::ostream* os) { *os << bad.name; }

class BakeBadUsage : public CliTest, public testing::WithParamInterface<BadBake> {};

TEST_P(BakeBadUsage, ExitsTwoWithOneLineAndWritesNothing) {
  std::vector<std::string> before;
  if (!GetParam().setup.empty()) {
    ASSERT_EQ(run(GetParam().setup).exitStatus, 0);
    before = workEntries();
  }
  const ProcessResult r = run(GetParam().args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, GetParam().mentions);
  EXPECT_EQ(workEntries(), before) << describe(r);
}

const std::vector<std::string> kFactorized{"bake", "--split", "factorized", "-o", "lut.exr"};

INSTANTIATE_TEST_SUITE_P(
    Options, BakeBadUsage,
    testing::Values(
        BadBake{"compute_split", {"bake", "-o", "lut.exr"}, {"--split", "compute"}, {}},
        BadBake{"density_0",
                with(kFactorized, {"--texels-per-unit", "0"}),
                {"--texels-per-unit", "1 to 32"},
                {}},
        BadBake{"density_33",
                with(kFactorized, {"--texels-per-unit", "33"}),
                {"--texels-per-unit", "1 to 32"},
                {}},
        BadBake{"density_text",
                with(kFactorized, {"--texels-per-unit", "many"}),
                {"--texels-per-unit"},
                {}},
        BadBake{"density_over_memory",
                {"bake", "--spec", "d4-corner-mod289-quintic-factorized", "--texels-per-unit", "32",
                 "-o", "l.exr"},
                {"--texels-per-unit", "MiB limit"},
                {}},
        BadBake{"format_nope",
                with(kFactorized, {"--texture-format", "rgb8"}),
                {"--texture-format", "float16"},
                {}},
        BadBake{"table_layout_nope",
                {"bake", "--preset", "improved", "--split", "table", "--table-layout", "fancy",
                 "-o", "l.exr"},
                {"--table-layout", "gems, plain"},
                {}},
        BadBake{
            "table_mod61", {"bake", "--split", "table", "-o", "l.exr"}, {"--split", "perm"}, {}},
        BadBake{"factorized_pcg", with(kFactorized, {"--hash", "pcg"}), {"--split", "nested"}, {}},
        BadBake{
            "factorized_perm", with(kFactorized, {"--hash", "perm"}), {"--split", "nested"}, {}},
        BadBake{"factorized_2d",
                with(kFactorized, {"--dim", "2"}),
                {"--split", "applies to dim 3 to 4"},
                {}},
        BadBake{"texture_pcg",
                {"bake", "--split", "texture", "--dim", "2", "--hash", "pcg", "-o", "l.exr"},
                {"--split", "period"},
                {}},
        BadBake{"prebake_lacunarity",
                {"bake", "--split", "texture", "--dim", "2", "--fractal", "fbm", "--lacunarity",
                 "2.5", "-o", "l.exr"},
                {"--lacunarity", "whole-number"},
                {}},
        BadBake{"prebake_derivatives",
                {"bake", "--spec", "d2-corner-mod61-quintic-texture-fbm-o4-l2-g0.5-deriv", "-o",
                 "l.exr"},
                {"derivatives", "compute"},
                {}},
        BadBake{
            "factorized_period",
            {"render", "--split", "factorized", "--fractal", "fbm", "--period", "8", "-o", "a.npy"},
            {"--period", "61"},
            {}},
        BadBake{
            "table_fractal",
            {"bake", "--preset", "improved", "--split", "table", "--fractal", "fbm", "-o", "l.exr"},
            {"--split", "compute"},
            {}},
        BadBake{
            "output_png", {"bake", "--split", "factorized", "-o", "lut.png"}, {"-o", ".exr"}, {}},
        BadBake{"output_missing_folder",
                {"bake", "--split", "factorized", "-o", "nope/lut.exr"},
                {"-o", "nope"},
                {}},
        BadBake{"output_missing", {"bake", "--split", "factorized"}, {"-o"}, {}},
        BadBake{"eval_density_0",
                {"eval", "--split", "factorized", "--texels-per-unit", "0"},
                {"--texels-per-unit"},
                {}},
        BadBake{"emit_table_layout_nope",
                {"emit", "--preset", "improved", "--split", "table", "--table-layout", "x", "-o",
                 "a.spv"},
                {"--table-layout"},
                {}},
        BadBake{"render_density_0",
                {"render", "--split", "factorized", "--texels-per-unit", "0", "-o", "a.npy"},
                {"--texels-per-unit"},
                {}},
        BadBake{
            "render_format_nope",
            {"render", "--split", "texture", "--dim", "1", "--texture-format", "x", "-o", "a.npy"},
            {"--texture-format"},
            {}},
        BadBake{"render_lookup_missing",
                {"render", "--split", "factorized", "--lookup", "none.exr", "-o", "a.npy"},
                {"--lookup", "none.exr"},
                {}},
        BadBake{"render_lookup_compute",
                {"render", "--lookup", "lut.exr", "-o", "a.npy"},
                {"--lookup"},
                kFactorized},
        BadBake{
            "render_lookup_other_variant",
            {"render", "--split", "factorized", "--dim", "4", "--lookup", "lut.exr", "-o", "a.npy"},
            {"--lookup", "d3-corner-mod61-quintic-factorized"},
            kFactorized}),
    [](const testing::TestParamInfo<BadBake>& param) { return param.param.name; });

}  // namespace
}  // namespace noisegen::test
