// `noisegen emit`: formats, depfiles, metadata, manifests and their errors.
#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

using EmitTest = CliTest;

std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value |= std::uint32_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  return value;
}

const std::string kRepository = NOISEGEN_SOURCE_DIR;

TEST_F(EmitTest, GlslToFileNamesTheVariant) {
  const auto r = run({"emit", "--preset", "improved", "-o", "n.comp"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::string glsl = read("n.comp");
  EXPECT_EQ(glsl.rfind("#version 450\n", 0), 0u);
  EXPECT_TRUE(contains(glsl, "d3-edge-perm-quintic-compute"));
  EXPECT_TRUE(contains(glsl, "noisegen emit --spec d3-edge-perm-quintic-compute --as shader"));
}

TEST_F(EmitTest, GlslToStdout) {
  const auto r = run({"emit", "--dim", "2", "-o", "-"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "#define NG_DIM 2"));
  EXPECT_EQ(workEntries().size(), 0u);
}

TEST_F(EmitTest, SpirvIsValidAndByteIdentical) {
  ASSERT_EQ(run({"emit", "-o", "a.spv"}).exitStatus, 0);
  ASSERT_EQ(run({"emit", "-o", "b.spv"}).exitStatus, 0);
  const std::string a = read("a.spv");
  ASSERT_GE(a.size(), 20u);
  EXPECT_EQ(littleEndian32(a, 0), 0x07230203u);
  EXPECT_EQ(a, read("b.spv"));
}

TEST_F(EmitTest, OptimizedSpirvDiffers) {
  ASSERT_EQ(run({"emit", "-o", "a.spv"}).exitStatus, 0);
  ASSERT_EQ(run({"emit", "-O", "-o", "o.spv"}).exitStatus, 0);
  EXPECT_EQ(littleEndian32(read("o.spv"), 0), 0x07230203u);
  EXPECT_NE(read("a.spv"), read("o.spv"));
}

TEST_F(EmitTest, TargetEnvironments) {
  for (const char* target : {"vulkan1.0", "vulkan1.1", "vulkan1.2", "vulkan1.3"}) {
    const auto r = run({"emit", "--target-env", target, "-o", std::string(target) + ".spv"});
    EXPECT_EQ(r.exitStatus, 0) << describe(r);
  }
  // SPIR-V 1.0 for Vulkan 1.0, 1.6 for Vulkan 1.3: the version word differs.
  EXPECT_EQ(littleEndian32(read("vulkan1.0.spv"), 4), 0x00010000u);
  EXPECT_EQ(littleEndian32(read("vulkan1.3.spv"), 4), 0x00010600u);
}

TEST_F(EmitTest, CHeaderHasNamedArrayAndSize) {
  ASSERT_EQ(run({"emit", "-o", "n.h"}).exitStatus, 0);
  const std::string header = read("n.h");
  EXPECT_TRUE(contains(header, "#include <stdint.h>"));
  EXPECT_TRUE(contains(header, "static const uint32_t ng_d3_corner_mod61_quintic_compute[] = {"));
  EXPECT_TRUE(contains(header, "static const uint32_t ng_d3_corner_mod61_quintic_compute_size = "));
  EXPECT_TRUE(contains(header, "0x07230203"));
  ASSERT_EQ(run({"emit", "--name", "my_noise", "-o", "m.h"}).exitStatus, 0);
  EXPECT_TRUE(contains(read("m.h"), "static const uint32_t my_noise_size"));
}

TEST_F(EmitTest, FormatOverridesTheExtension) {
  ASSERT_EQ(run({"emit", "--format", "spirv", "-o", "noise.bin"}).exitStatus, 0);
  EXPECT_EQ(littleEndian32(read("noise.bin"), 0), 0x07230203u);
}

TEST_F(EmitTest, LibraryHasPublicFunctionsWithPrefix) {
  ASSERT_EQ(run({"emit", "--as", "library", "--prefix", "my_", "-o", "lib.glsl"}).exitStatus, 0);
  const std::string glsl = read("lib.glsl");
  // Every global name carries the prefix, macros and guards too (issue 17).
  EXPECT_TRUE(contains(glsl, "#define MY_ENTRY my_noise3"));
  EXPECT_TRUE(contains(glsl, "#define MY_ENTRY_CELL my_noise3_cell"));
  EXPECT_TRUE(contains(glsl, "#ifndef MY_LIBRARY_D3_CORNER_MOD61_QUINTIC_COMPUTE"));
  EXPECT_FALSE(contains(glsl, "NG_"));
  EXPECT_FALSE(contains(glsl, "ng_"));
  EXPECT_FALSE(contains(glsl, "#version"));
  EXPECT_FALSE(contains(glsl, "void main"));
}

TEST_F(EmitTest, DepfileListsEveryTemplateRead) {
  const auto r = run({"emit", "-MD", "--template-dir", kRepository, "-o", "n.spv"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::string depfile = read("n.spv.d");
  EXPECT_EQ(depfile.rfind("n.spv:", 0), 0u) << depfile;
  for (const char* name :
       {"templates/fade.glsl", "templates/hash/mod61.glsl", "templates/gradient/corner.glsl",
        "templates/noise/noise3.glsl", "templates/main/render.comp"}) {
    EXPECT_TRUE(contains(depfile, kRepository + "/" + name)) << name << "\n" << depfile;
  }
  EXPECT_FALSE(contains(depfile, "perm.glsl"));
  // A depfile into a missing folder is refused before anything is written.
  const auto missing =
      run({"emit", "-MF", "deps/x.d", "--template-dir", kRepository, "-o", "m.spv"});
  ASSERT_EQ(missing.exitStatus, 2);
  expectOneErrorLine(missing, {"-MF", "deps"});
  EXPECT_FALSE(fs::exists(work() / "m.spv"));
  fs::create_directories(work() / "deps");
  ASSERT_EQ(
      run({"emit", "-MF", "deps/x.d", "--template-dir", kRepository, "-o", "m.spv"}).exitStatus, 0);
  EXPECT_EQ(read("deps/x.d").rfind("m.spv:", 0), 0u);
}

TEST_F(EmitTest, JsonMetadataDescribesBindings) {
  ASSERT_EQ(run({"emit", "--preset", "improved", "-o", "n.spv", "--json", "n.json"}).exitStatus, 0);
  const auto json = nlohmann::json::parse(read("n.json"));
  EXPECT_EQ(json["variant"], "d3-edge-perm-quintic-compute");
  EXPECT_EQ(json["entry_point"], "main");
  EXPECT_EQ(json["local_size"], nlohmann::json::array({16, 16, 1}));
  EXPECT_EQ(json["columns_per_invocation"], 16);  // so a workgroup covers 256 columns
  // render.comp's specialization constants: the oblique-rows path, and runs
  // of 32 pixels (which change the dispatch their content names).
  ASSERT_EQ(json["specialization_constants"].size(), 2u);
  EXPECT_EQ(json["specialization_constants"][0]["id"], 0);
  EXPECT_EQ(json["specialization_constants"][0]["name"], "NG_OBLIQUE_ROWS");
  EXPECT_EQ(json["specialization_constants"][0]["default"], false);
  EXPECT_EQ(json["specialization_constants"][1]["id"], 1);
  EXPECT_EQ(json["specialization_constants"][1]["name"], "NG_WIDE_RUNS");
  EXPECT_EQ(json["specialization_constants"][1]["default"], false);
  EXPECT_NE(
      json["specialization_constants"][1]["content"].get<std::string>().find("ceil(width / 512)"),
      std::string::npos);
  EXPECT_NE(json["dispatch"].get<std::string>().find("ceil(width / 256)"), std::string::npos);
  EXPECT_NE(json["row_stride"].get<std::string>().find("multiple of 16"), std::string::npos);
  EXPECT_EQ(json["period"], 256);
  EXPECT_EQ(json["noisegen_version"], "0.1.0");
  ASSERT_EQ(json["descriptor_bindings"].size(), 2u);
  EXPECT_EQ(json["descriptor_bindings"][1]["kind"], "uniform_buffer");
  EXPECT_EQ(json["push_constants"][6]["name"], "firstRow");
  EXPECT_EQ(json["push_constants"][6]["offset"], 72);
  ASSERT_EQ(run({"emit", "-o", "m.spv", "--json", "m.json"}).exitStatus, 0);
  const auto modified = nlohmann::json::parse(read("m.json"));
  EXPECT_EQ(modified["descriptor_bindings"].size(), 1u);  // mod61 reads no tables
  EXPECT_EQ(modified["abs_bound"], 3);
}

TEST_F(EmitTest, ManifestEmitsManyAndKeepsUnchangedFiles) {
  write("m.json", R"({"outputs": [
      {"spec": "d3-corner-mod61-quintic-compute", "output": "a.spv", "json": "a.json"},
      {"spec": "d2-edge-perm-cubic-compute", "output": "b.h", "name": "b_noise"},
      {"spec": "d4-corner-pcg-quintic-compute", "output": "c.glsl", "as": "library"}]})");
  ASSERT_EQ(run({"emit", "--manifest", "m.json", "-MF", "all.d"}).exitStatus, 0);
  EXPECT_EQ(littleEndian32(read("a.spv"), 0), 0x07230203u);
  EXPECT_TRUE(contains(read("b.h"), "b_noise_size"));
  EXPECT_TRUE(contains(read("c.glsl"), "#define NG_ENTRY ng_noise4"));
  EXPECT_TRUE(contains(read("all.d"), "a.spv b.h c.glsl:"));
  EXPECT_TRUE(contains(read("all.d"), "m.json"));
  const auto before = fs::last_write_time(work() / "a.spv");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(run({"emit", "--manifest", "m.json"}).exitStatus, 0);
  EXPECT_EQ(fs::last_write_time(work() / "a.spv"), before);
}

struct BadManifest {
  std::string name;
  std::string text;
  std::string mentions;
};

class EmitBadManifest : public CliTest, public testing::WithParamInterface<BadManifest> {};

TEST_P(EmitBadManifest, IsRefusedAndWritesNothing) {
  write("m.json", GetParam().text);
  const auto r = run({"emit", "--manifest", "m.json"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"m.json", GetParam().mentions});
  EXPECT_EQ(workEntries(), std::vector<std::string>{"m.json"});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EmitBadManifest,
    testing::Values(
        BadManifest{"not_json", "{\"outputs\": [", "not valid JSON"},
        // Found by tests/fuzz/spec_fuzzer: nlohmann throws out_of_range, not parse_error.
        BadManifest{"number_overflow", "{\"outputs\": [], \"x\": 1e999}", "number overflow"},
        BadManifest{"no_outputs", "{}", "outputs"},
        BadManifest{"entry_not_object", "{\"outputs\": [3]}", "outputs[0]"},
        BadManifest{"missing_output",
                    R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute"}]})", "required"},
        BadManifest{"bad_spec_second",
                    R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "a.spv"},
                                    {"spec": "d9-x", "output": "b.spv"}]})",
                    "outputs[1].spec"},
        BadManifest{
            "unknown_key",
            R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "a.spv", "colour": "red"}]})",
            "colour"},
        BadManifest{"wrong_type", R"({"outputs": [{"spec": 3, "output": "a.spv"}]})",
                    "outputs[0].spec"},
        BadManifest{
            "library_spirv",
            R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "a.spv", "as": "library"}]})",
            "library"},
        BadManifest{
            "bad_target",
            R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "a.spv", "target_env": "vulkan9"}]})",
            "target_env"},
        BadManifest{
            "unknown_format",
            R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "a.txt"}]})",
            "format"}),
    [](const testing::TestParamInfo<BadManifest>& param) { return param.param.name; });

struct BadEmit {
  std::string name;
  std::vector<std::string> args;
  std::string mentions;
};

class EmitBadUsage : public CliTest, public testing::WithParamInterface<BadEmit> {};

TEST_P(EmitBadUsage, IsRefusedAndWritesNothing) {
  std::vector<std::string> args{"emit"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const auto r = run(args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {GetParam().mentions});
  EXPECT_EQ(workEntries().size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EmitBadUsage,
    testing::Values(
        BadEmit{"no_output", {}, "-o"}, BadEmit{"unknown_extension", {"-o", "x.txt"}, "-o"},
        BadEmit{"output_missing_folder", {"-o", "nope/x.spv"}, "-o"},
        BadEmit{"json_missing_folder", {"-o", "x.spv", "--json", "nope/x.json"}, "--json"},
        BadEmit{"bad_format", {"--format", "dxil", "-o", "x.spv"}, "--format"},
        BadEmit{"bad_as", {"--as", "kernel", "-o", "x.spv"}, "--as"},
        BadEmit{"library_spirv", {"--as", "library", "-o", "x.spv"}, "--as library"},
        BadEmit{"bad_target", {"--target-env", "vulkan2.0", "-o", "x.spv"}, "--target-env"},
        BadEmit{"bad_name", {"--name", "9lives", "-o", "x.h"}, "--name"},
        BadEmit{"bad_prefix", {"--as", "library", "--prefix", "a-b", "-o", "x.glsl"}, "--prefix"},
        BadEmit{
            "missing_template_dir", {"--template-dir", "nowhere", "-o", "x.spv"}, "--template-dir"},
        BadEmit{"missing_manifest", {"--manifest", "nope.json"}, "--manifest"},
        BadEmit{"manifest_and_output", {"--manifest", "m.json", "-o", "x.spv"}, "--manifest"},
        BadEmit{"bad_spec", {"--spec", "d3-corner", "-o", "x.spv"}, "--spec"},
        BadEmit{"unsupported_split", {"--split", "texture", "-o", "x.spv"}, "--split"}),
    [](const testing::TestParamInfo<BadEmit>& param) { return param.param.name; });

}  // namespace
}  // namespace noisegen::test
