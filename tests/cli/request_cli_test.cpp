// CLI tests of the request layer (request/fields.h): --spec never silently
// ignores another variant option, each command's help lists only the
// options it reads, options that would do nothing are refused with the
// reason, outputs are distinct files, and a manifest says everything a flag
// can.
#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

// --- --spec with another variant or shaping option ----------------------------

TEST_F(CliTest, SpecWithSeedIsRefusedNamingBothAndTheCombinedName) {
  const ProcessResult r =
      run({"eval", "--spec", "d3-corner-mod61-quintic-compute", "--seed", "7"}, "0.3 0.4 0.5\n");
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--seed", "--spec", "d3-corner-mod61-quintic-compute-s7"});
  EXPECT_EQ(r.out, "") << describe(r);
}

TEST_F(CliTest, SpecWithFractalIsRefusedNamingBoth) {
  const ProcessResult r = run({"render", "--spec", "d3-corner-mod61-quintic-compute", "--fractal",
                               "fbm", "--size", "16x16", "-o", "a.npy"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--fractal", "--spec", "d3-corner-mod61-quintic-compute-fbm-o4-l2-g0.5"});
  EXPECT_TRUE(workEntries().empty());
}

TEST_F(CliTest, SpecWithEveryVariantOptionIsRefused) {
  for (const std::vector<std::string>& option :
       std::vector<std::vector<std::string>>{{"--preset", "improved"},
                                             {"--dim", "2"},
                                             {"--gradient", "edge"},
                                             {"--hash", "pcg"},
                                             {"--fade", "cubic"},
                                             {"--split", "compute"},
                                             {"--seed", "0"},
                                             {"--octaves", "3"},
                                             {"--period", "8"},
                                             {"--derivatives"}}) {
    std::vector<std::string> args{"eval", "--backend", "cpu", "--spec",
                                  "d3-corner-mod61-quintic-compute"};
    args.insert(args.end(), option.begin(), option.end());
    const ProcessResult r = run(args, "0.3 0.4 0.5\n");
    EXPECT_EQ(r.exitStatus, 2) << describe(r);
    expectOneErrorLine(r, {option[0], "--spec"});
  }
}

TEST_F(CliTest, SpecAloneStillSelectsTheVariant) {
  const ProcessResult bySpec =
      run({"eval", "--backend", "cpu", "--spec", "d3-corner-mod61-quintic-compute-s7"},
          "0.3 0.4 0.5\n");
  const ProcessResult bySeed = run({"eval", "--backend", "cpu", "--seed", "7"}, "0.3 0.4 0.5\n");
  ASSERT_EQ(bySpec.exitStatus, 0) << describe(bySpec);
  EXPECT_EQ(bySpec.out, bySeed.out);
}

// --- help lists only what a command reads --------------------------------------

// A bake takes the fractal sum that split texture pre-bakes, nothing that
// is applied after the read or that the textures cannot hold.
TEST_F(CliTest, BakeHelpListsTheFractalButNoOtherShapingOrPlaneOptions) {
  const ProcessResult r = run({"bake", "--help"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  // (--fractal's help mentions --pattern: options are matched as they are
  // listed, at the start of a line.)
  for (const char* option :
       {"  --pattern", "  --period", "  --derivatives", "  --size", "  --origin", "  --timings"}) {
    EXPECT_FALSE(contains(r.out, option)) << option << "\n" << describe(r);
  }
  for (const char* option :
       {"--spec", "--split", "--texels-per-unit", "--texture-format", "--table-layout", "--output",
        "--device", "--fractal", "--octaves", "--lacunarity", "--gain"}) {
    EXPECT_TRUE(contains(r.out, option)) << option << "\n" << describe(r);
  }
}

TEST_F(CliTest, EachCommandsHelpListsItsOwnOptionsOnly) {
  struct Expect {
    std::string command;
    std::vector<std::string> has;
    std::vector<std::string> lacks;
  };
  const std::vector<Expect> expectations{
      {"render",
       {"--size", "--region", "--lookup", "--fractal"},
       {"--backend", "--prefix", "--panel"}},
      {"eval", {"--backend", "--input", "--fractal"}, {"--size", "--prefix", "--lookup"}},
      {"emit",
       {"--prefix", "--manifest", "--tables-binding", "--fractal"},
       {"--size", "--backend", "--device"}},
      {"compare", {"--panel", "--shaping"}, {"--spec", "--fractal", "--size"}},
      {"bench", {"--repeat", "--custom", "--cpu-peers"}, {"--fractal", "--prefix", "--panel"}},
  };
  for (const Expect& e : expectations) {
    const ProcessResult r = run({e.command, "--help"});
    ASSERT_EQ(r.exitStatus, 0) << describe(r);
    for (const std::string& option : e.has) {
      EXPECT_TRUE(contains(r.out, option + " ") || contains(r.out, option + "\n") ||
                  contains(r.out, option + "="))
          << e.command << " " << option << "\n"
          << describe(r);
    }
    for (const std::string& option : e.lacks) {
      EXPECT_FALSE(contains(r.out, option)) << e.command << " " << option << "\n" << describe(r);
    }
  }
}

TEST_F(CliTest, ListHelpNamesEveryTopic) {
  const ProcessResult r = run({"list", "--help"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  for (const char* topic : {"all", "presets", "axes", "hashes", "variants", "devices"}) {
    EXPECT_TRUE(contains(r.out, std::string(topic) + ":")) << topic << "\n" << describe(r);
  }
}

// --- options that would do nothing are refused with the reason -----------------

struct Refused {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> mentions;
};

void PrintTo(const Refused& refused, std::ostream* os) { *os << refused.name; }

class CliDoesNothing : public CliTest, public testing::WithParamInterface<Refused> {};

TEST_P(CliDoesNothing, IsRefusedWithTheReason) {
  const ProcessResult r = run(GetParam().args, "0.1 0.2 0.3\n");
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, GetParam().mentions);
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(
    Options, CliDoesNothing,
    testing::Values(
        Refused{"texels_on_compute",
                {"render", "--texels-per-unit", "8", "--size", "16x16", "-o", "a.npy"},
                {"--texels-per-unit", "split 'compute'", "no lookup textures"}},
        Refused{"texels_on_table",
                {"render", "--preset", "improved", "--split", "table", "--texels-per-unit", "8",
                 "--size", "16x16", "-o", "a.npy"},
                {"--texels-per-unit", "split 'table'"}},
        Refused{"layout_on_factorized",
                {"render", "--split", "factorized", "--table-layout", "plain", "--size", "16x16",
                 "-o", "a.npy"},
                {"--table-layout", "split 'factorized'"}},
        Refused{"lookup_on_compute",
                {"render", "--lookup", "x.exr", "--size", "16x16", "-o", "a.npy"},
                {"--lookup", "split 'compute'"}},
        Refused{"prefix_on_shader",
                {"emit", "--prefix", "my_", "-o", "a.glsl"},
                {"--prefix", "--as shader"}},
        Refused{"name_with_spirv",
                {"emit", "--name", "noise", "-o", "a.spv"},
                {"--name", "C header", "spirv"}},
        Refused{"tables_binding_without_tables",
                {"emit", "--tables-binding", "3", "-o", "a.glsl"},
                {"--tables-binding", "d3-corner-mod61-quintic-compute", "no tables"}},
        Refused{"tables_binding_on_factorized",
                {"emit", "--split", "factorized", "--tables-binding", "3", "-o", "a.glsl"},
                {"--tables-binding", "--lookup-binding"}},
        Refused{"lookup_binding_on_compute",
                {"emit", "--lookup-binding", "3", "-o", "a.glsl"},
                {"--lookup-binding", "no lookup textures"}},
        Refused{"compare_origin_four",
                {"compare", "--origin", "1,2,3,4", "-o", "c.png"},
                {"--origin", "at most 3"}},
        Refused{"render_origin_past_dim",
                {"render", "--dim", "2", "--origin", "1,2,3", "--size", "16x16", "-o", "a.npy"},
                {"--origin", "2D", "z component"}},
        Refused{"cpu_with_texels",
                {"eval", "--backend", "cpu", "--split", "factorized", "--texels-per-unit", "8"},
                {"--texels-per-unit", "--backend cpu"}},
        Refused{"cpu_with_device",
                {"eval", "--backend", "cpu", "--device", "0"},
                {"--device", "--backend cpu"}},
        Refused{"octaves_without_fractal",
                {"render", "--octaves", "4", "--size", "16x16", "-o", "a.npy"},
                {"--octaves", "--fractal"}},
        Refused{"bench_entry_without_custom", {"bench", "--entry", "f"}, {"--entry", "--custom"}}),
    [](const auto& param) { return param.param.name; });

// --- distinct outputs, ranges, incomplete names ----------------------------------

TEST_F(CliTest, TheSameOutputTwiceIsRefused) {
  for (const std::vector<std::string>& outputs :
       std::vector<std::vector<std::string>>{{"a.png", "a.png"}, {"a.png", "./a.png"}}) {
    const ProcessResult r = run({"render", "--size", "16x16", "-o", outputs[0], "-o", outputs[1]});
    EXPECT_EQ(r.exitStatus, 2) << describe(r);
    expectOneErrorLine(r, {"-o", outputs[1], "the same file"});
    EXPECT_TRUE(workEntries().empty()) << describe(r);
  }
}

TEST_F(CliTest, EmitOutputAndMetadataMustDiffer) {
  const ProcessResult r = run({"emit", "-o", "e.spv", "--json", "e.spv"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--json", "-o", "the same file"});
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

TEST_F(CliTest, NegativeSeedNamesTheRange) {
  const ProcessResult r = run({"eval", "--seed", "-1"}, "0 0 0\n");
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--seed -1", "0 to 4294967295"});
}

TEST_F(CliTest, LeadingZerosAreDecimal) {
  const ProcessResult r = run({"emit", "--fractal", "fbm", "--octaves", "010", "-o", "-"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "#define NG_OCTAVES 10\n")) << r.out.substr(0, 400);
}

TEST_F(CliTest, IncompleteNamesSayWhatIsMissing) {
  const ProcessResult shaped =
      run({"eval", "--spec", "d3-corner-mod61-quintic-compute-fbm-o6"}, "0 0 0\n");
  EXPECT_EQ(shaped.exitStatus, 2) << describe(shaped);
  expectOneErrorLine(shaped, {"fbm suffix ends early", "lacunarity", "gain"});
  const ProcessResult axes = run({"eval", "--spec", "d3-corner"}, "0 0 0\n");
  EXPECT_EQ(axes.exitStatus, 2) << describe(axes);
  expectOneErrorLine(axes, {"missing: hash, fade, split"});
}

TEST_F(CliTest, LongBadTokensAreQuotedShort) {
  const std::string token(100000, 'x');
  const ProcessResult r = run({"eval", "--hash", token}, "0 0 0\n");
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--hash", "100000 characters"});
  EXPECT_LT(r.err.size(), 300u);
}

// --- a manifest says everything a flag can ---------------------------------------

TEST_F(CliTest, ManifestKeysEqualTheFlags) {
  const ProcessResult flags = run(
      {"emit",       "--preset",     "improved",  "--split",          "table", "--table-layout",
       "plain",      "--tables-set", "2",         "--tables-binding", "5",     "--lookup-binding",
       "7",          "--as",         "library",   "--prefix",         "p_",    "-o",
       "flags.glsl", "--json",       "flags.json"});
  ASSERT_EQ(flags.exitStatus, 0) << describe(flags);
  write("m.json", R"({"outputs": [{"preset": "improved", "split": "table", "table_layout": "plain",
    "tables_set": 2, "tables_binding": "5", "lookup_binding": 7, "as": "library",
    "prefix": "p_", "output": "manifest.glsl", "json": "manifest.json"}]})");
  const ProcessResult manifest = run({"emit", "--manifest", "m.json"});
  ASSERT_EQ(manifest.exitStatus, 0) << describe(manifest);
  EXPECT_EQ(read("flags.glsl"), read("manifest.glsl"));
  EXPECT_EQ(read("flags.json"), read("manifest.json"));
  EXPECT_TRUE(contains(read("manifest.glsl"), "#define P_TABLE_GEMS 0"));
}

TEST_F(CliTest, ManifestShapingKeysEqualTheFlags) {
  const ProcessResult flags = run({"emit", "--fractal", "ridged", "--octaves", "5", "--gain",
                                   "0.75", "--period", "16", "--derivatives", "-o", "f.spv"});
  ASSERT_EQ(flags.exitStatus, 0) << describe(flags);
  write("m.json", R"({"outputs": [{"fractal": "ridged", "octaves": 5, "gain": 0.75,
    "period": 16, "derivatives": true, "output": "m.spv"}]})");
  const ProcessResult manifest = run({"emit", "--manifest", "m.json"});
  ASSERT_EQ(manifest.exitStatus, 0) << describe(manifest);
  EXPECT_EQ(read("f.spv"), read("m.spv"));
}

TEST_F(CliTest, ManifestErrorsNameTheEntryAndKey) {
  write("m.json", R"({"outputs": [{"output": "a.spv"},
    {"fractal": "fbm", "octaves": 40, "output": "b.spv"}]})");
  const ProcessResult r = run({"emit", "--manifest", "m.json"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"m.json: outputs[1].octaves 40: must be 1 to 16"});
  EXPECT_EQ(workEntries(), std::vector<std::string>{"m.json"});
}

TEST_F(CliTest, ManifestWithPerOutputFlagsIsRefused) {
  write("m.json", R"({"outputs": [{"output": "a.spv"}]})");
  const ProcessResult r = run({"emit", "--manifest", "m.json", "--seed", "3"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--seed", "--manifest", "\"seed\""});
}

TEST_F(CliTest, ManifestCannotNameItselfAsAnOutput) {
  write("m.json", R"({"outputs": [{"output": "m.json", "format": "glsl"}]})");
  const std::string before = read("m.json");
  const ProcessResult r = run({"emit", "--manifest", "m.json"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--manifest", "the same file"});
  EXPECT_EQ(read("m.json"), before);
}

}  // namespace
}  // namespace noisegen::test
