// CLI tests: run the built noisegen binary and check its exit status, stdout,
// stderr and the files it leaves, one small case per option (glslc's
// test/option_*.py). Each test runs the child in a fresh, empty working
// folder, so "no output file" means the folder is still empty.
#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

// --- help, version, no subcommand --------------------------------------------

const std::vector<std::string> kCommands{"render", "list",  "eval", "compare",
                                         "emit",   "bench", "bake"};

TEST_F(CliTest, HelpMentionsEverySubcommand) {
  const ProcessResult r = run({"--help"});
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  for (const std::string& command : kCommands) {
    EXPECT_TRUE(contains(r.out, "\n  " + command + " ")) << command << "\n" << describe(r);
  }
  EXPECT_EQ(r.err, "") << describe(r);
}

TEST_F(CliTest, RenderHelpListsItsOptions) {
  const ProcessResult r = run({"render", "--help"});
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  for (const char* option : {"--size", "--origin", "--scale", "--output", "--preset", "--dim",
                             "--spec", "--seed", "--device", "--timings"}) {
    EXPECT_TRUE(contains(r.out, option)) << option << "\n" << describe(r);
  }
  EXPECT_TRUE(workEntries().empty());
}

TEST_F(CliTest, VersionPrintsNameAndVersion) {
  const ProcessResult r = run({"--version"});
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(r.out, "noisegen 0.1.0\n") << describe(r);
}

// No arguments prints the usage (on stderr: a command is required, so it
// is still bad usage, exit 2).
TEST_F(CliTest, NoArgumentsPrintsTheUsage) {
  const ProcessResult r = run({});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "Usage: noisegen")) << describe(r);
  for (const std::string& command : kCommands) {
    EXPECT_TRUE(contains(r.err, "\n  " + command + " ")) << command << "\n" << describe(r);
  }
  EXPECT_EQ(r.out, "") << describe(r);
}

TEST_F(CliTest, OptionsWithoutACommandAreUsageError) {
  const ProcessResult r = run({"--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {});
  EXPECT_EQ(r.out, "") << describe(r);
}

TEST_F(CliTest, UnknownSubcommandIsNamed) {
  const ProcessResult r = run({"frob"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"frob"});
  EXPECT_TRUE(workEntries().empty());
}

// --- render ------------------------------------------------------------------

TEST_F(CliTest, RenderWritesExrPngAndNpy) {
  const ProcessResult r =
      run({"render", "-o", "a.exr", "-o", "a.png", "-o", "a.npy", "--size", "64x32"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
  EXPECT_TRUE(contains(r.out, "wrote a.exr")) << describe(r);
  EXPECT_TRUE(contains(r.out, "wrote a.png")) << describe(r);
  EXPECT_TRUE(contains(r.out, "wrote a.npy")) << describe(r);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"a.exr", "a.npy", "a.png"}));

  const std::string exr = read("a.exr");
  ASSERT_GE(exr.size(), 4u);
  EXPECT_EQ(exr.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
  // Uncompressed float32: the pixels alone are 64 * 32 * 4 bytes.
  EXPECT_GT(exr.size(), 64u * 32u * 4u);
  EXPECT_LT(exr.size(), 2u * 64u * 32u * 4u);

  const std::string png = read("a.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian32(png, 16), 64u);
  EXPECT_EQ(bigEndian32(png, 20), 32u);

  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_EQ(read("a.npy").size(), npy.headerSize + 64u * 32u * 4u);
  EXPECT_EQ(npy.headerSize % 64, 0u);  // the format pads the header to 64 bytes
  EXPECT_TRUE(contains(npy.header, "'descr': '<f4'")) << npy.header;
  EXPECT_TRUE(contains(npy.header, "'shape': (32, 64)")) << npy.header;
  // Default variant: corner gradients in 3D, so |noise| <= 3; not all zero.
  bool anyNonZero = false;
  for (float v : npy.values) {
    EXPECT_TRUE(std::isfinite(v) && std::abs(v) <= 3.0f) << v;
    anyNonZero = anyNonZero || v != 0.0f;
  }
  EXPECT_TRUE(anyNonZero);
}

TEST_F(CliTest, TimingsPrintsCompileGpuAndWall) {
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32", "--timings"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  bool found = false;
  for (const std::string& line : splitLines(r.out)) {
    if (contains(line, "compile") && contains(line, "gpu") && contains(line, "wall")) found = true;
  }
  EXPECT_TRUE(found) << describe(r);
}

TEST_F(CliTest, WithoutTimingsPrintsNoTimings) {
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(splitLines(r.out).size(), 1u) << describe(r);
  EXPECT_FALSE(contains(r.out, "wall")) << describe(r);
}

TEST_F(CliTest, RepeatedRenderIsByteIdentical) {
  for (const std::string n : {"1", "2"}) {
    const ProcessResult r =
        run({"render", "-o", n + ".exr", "-o", n + ".png", "-o", n + ".npy", "--size", "64x32"});
    ASSERT_EQ(r.exitStatus, 0) << describe(r);
  }
  for (const char* ext : {".exr", ".png", ".npy"}) {
    EXPECT_FALSE(read(std::string("1") + ext).empty()) << ext;
    EXPECT_EQ(read(std::string("1") + ext), read(std::string("2") + ext)) << ext;
  }
}

TEST_F(CliTest, UppercaseExtensionIsAccepted) {
  const ProcessResult r = run({"render", "-o", "A.NPY", "--size", "64x32"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  Npy npy;
  EXPECT_TRUE(parseNpy(read("A.NPY"), npy));
}

TEST_F(CliTest, OutputIntoExistingSubfolder) {
  fs::create_directory(work() / "sub");
  const ProcessResult r = run({"render", "-o", "sub/a.png", "--size", "64x32"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"sub", "sub/a.png"}));
}

TEST_F(CliTest, SuccessReplacesExistingFile) {
  write("a.npy", "old contents");
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  Npy npy;
  EXPECT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_EQ(npy.values.size(), 64u * 32u);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"a.npy"}));
}

TEST_F(CliTest, SizeOneByOne) {
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "1x1"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_EQ(read("a.npy").size(), npy.headerSize + 4u);
  EXPECT_TRUE(contains(npy.header, "'shape': (1, 1)")) << npy.header;
}

class CliPreset : public CliTest,
                  public testing::WithParamInterface<std::pair<std::string, std::string>> {};

TEST_P(CliPreset, RendersPreset) {
  const auto& [preset, canonical] = GetParam();
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32", "--preset", preset});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "wrote a.npy (64x32, " + canonical + ",")) << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_EQ(npy.values.size(), 64u * 32u);
}

INSTANTIATE_TEST_SUITE_P(
    Presets, CliPreset,
    testing::Values(std::pair<std::string, std::string>{"original", "d3-sphere-perm-cubic-compute"},
                    std::pair<std::string, std::string>{"improved", "d3-edge-perm-quintic-compute"},
                    std::pair<std::string, std::string>{"corner", "d3-corner-perm-quintic-compute"},
                    std::pair<std::string, std::string>{"modified",
                                                        "d3-corner-mod61-quintic-compute"}),
    [](const auto& param_info) { return param_info.param.first; });

TEST_F(CliTest, PresetsRenderDifferentImages) {
  const std::vector<float> original =
      renderNpy({"--size", "64x32", "--preset", "original"}, "o.npy");
  const std::vector<float> improved =
      renderNpy({"--size", "64x32", "--preset", "improved"}, "i.npy");
  EXPECT_EQ(original.size(), improved.size());
  EXPECT_NE(original, improved);
}

class CliDim : public CliTest, public testing::WithParamInterface<int> {};

TEST_P(CliDim, RendersDimension) {
  const int dim = GetParam();
  const ProcessResult r =
      run({"render", "-o", "a.npy", "--size", "64x32", "--dim", std::to_string(dim)});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d" + std::to_string(dim) + "-corner-mod61-quintic-compute"))
      << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  ASSERT_EQ(npy.values.size(), 64u * 32u);
  // Corner gradients in N dimensions: |noise| <= N.
  bool anyNonZero = false;
  for (float v : npy.values) {
    EXPECT_TRUE(std::isfinite(v) && std::abs(v) <= static_cast<float>(dim)) << v;
    anyNonZero = anyNonZero || v != 0.0f;
  }
  EXPECT_TRUE(anyNonZero);
}

INSTANTIATE_TEST_SUITE_P(Dims, CliDim, testing::Values(1, 2, 3, 4), [](const auto& param_info) {
  return "d" + std::to_string(param_info.param);
});

TEST_F(CliTest, SpecSelectsVariant) {
  const ProcessResult r =
      run({"render", "-o", "a.npy", "--size", "64x32", "--spec", "d2-edge-pcg-cubic-compute"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d2-edge-pcg-cubic-compute")) << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_EQ(npy.values.size(), 64u * 32u);
}

TEST_F(CliTest, AxisOptionsOverridePreset) {
  const ProcessResult r =
      run({"render", "-o", "a.npy", "--size", "64x32", "--preset", "improved", "--dim", "2",
           "--gradient", "corner", "--hash", "mod289", "--fade", "cubic"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d2-corner-mod289-cubic-compute")) << describe(r);
}

TEST_F(CliTest, SeedChangesImageAndName) {
  const ProcessResult r = run({"render", "-o", "s7.npy", "--size", "64x32", "--seed", "7"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d3-corner-mod61-quintic-compute-s7")) << describe(r);
  const std::vector<float> seed0 = renderNpy({"--size", "64x32", "--seed", "0"}, "s0.npy");
  Npy seed7;
  ASSERT_TRUE(parseNpy(read("s7.npy"), seed7));
  EXPECT_EQ(seed7.values.size(), seed0.size());
  EXPECT_NE(seed7.values, seed0);
}

TEST_F(CliTest, SpecSeedSuffixEqualsSeedOption) {
  const std::vector<float> bySeed = renderNpy({"--size", "64x32", "--seed", "7"}, "a.npy");
  const std::vector<float> byVariant =
      renderNpy({"--size", "64x32", "--spec", "d3-corner-mod61-quintic-compute-s7"}, "b.npy");
  EXPECT_FALSE(bySeed.empty());
  EXPECT_EQ(bySeed, byVariant);
}

TEST_F(CliTest, LargestSeedIsAccepted) {
  const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32", "--seed", "4294967295"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "-s4294967295")) << describe(r);
}

class CliLatticeRender : public CliTest, public testing::WithParamInterface<std::string> {};

// Scale 1 puts every pixel on a lattice point, where every variant is 0.
TEST_P(CliLatticeRender, IntegerPixelsAreZero) {
  const std::vector<float> values = renderNpy(
      {"--size", "16x8", "--dim", "2", "--scale", "1", "--origin", "3,-5", "--preset", GetParam()});
  ASSERT_EQ(values.size(), 16u * 8u);
  for (float v : values) EXPECT_EQ(v, 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Presets, CliLatticeRender, testing::ValuesIn(kPresetNames),
                         [](const auto& param_info) { return param_info.param; });

// Pixel (i, j) lies at origin + scale * (i, j): moving the origin one cell
// along x moves the image 1 / scale pixels to the left, exactly.
TEST_F(CliTest, OriginShiftsImage) {
  const std::vector<float> a =
      renderNpy({"--size", "64x32", "--dim", "2", "--scale", "0.25", "--origin", "0,0"}, "a.npy");
  const std::vector<float> b =
      renderNpy({"--size", "64x32", "--dim", "2", "--scale", "0.25", "--origin", "1,0"}, "b.npy");
  ASSERT_EQ(a.size(), 64u * 32u);
  ASSERT_EQ(b.size(), 64u * 32u);
  for (std::size_t y = 0; y < 32; ++y) {
    for (std::size_t x = 0; x + 4 < 64; ++x) {
      EXPECT_EQ(b[y * 64 + x], a[y * 64 + x + 4]) << "pixel " << x << "," << y;
    }
  }
  EXPECT_NE(a, b);
}

// Halving the scale doubles the image: pixel (2i, 2j) at scale s/2 is pixel
// (i, j) at scale s.
TEST_F(CliTest, ScaleZoomsImage) {
  const std::vector<float> coarse =
      renderNpy({"--size", "32x16", "--dim", "2", "--scale", "0.25", "--origin", "0,0"}, "c.npy");
  const std::vector<float> fine =
      renderNpy({"--size", "64x32", "--dim", "2", "--scale", "0.125", "--origin", "0,0"}, "f.npy");
  ASSERT_EQ(coarse.size(), 32u * 16u);
  ASSERT_EQ(fine.size(), 64u * 32u);
  for (std::size_t y = 0; y < 16; ++y) {
    for (std::size_t x = 0; x < 32; ++x) {
      EXPECT_EQ(coarse[y * 32 + x], fine[2 * y * 64 + 2 * x]) << "pixel " << x << "," << y;
    }
  }
}

TEST_F(CliTest, OptimizeKeepsValues) {
  const std::vector<float> plain = renderNpy({"--size", "64x32"}, "a.npy");
  const std::vector<float> optimized = renderNpy({"--size", "64x32", "-O"}, "b.npy");
  ASSERT_EQ(plain.size(), optimized.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(plain[i], optimized[i], 1e-6) << i;
}

TEST_F(CliTest, DeviceByIndexAndName) {
  for (const char* device : {"0", "llvmpipe", "LLVMPIPE"}) {
    const ProcessResult r = run({"render", "-o", "a.npy", "--size", "64x32", "--device", device});
    EXPECT_EQ(r.exitStatus, 0) << describe(r);
    EXPECT_TRUE(contains(r.out, "llvmpipe")) << describe(r);
  }
}

// --- bad usage: exit 2, one line naming the option, nothing written ------------

struct BadCase {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> mentions;
};

std::vector<std::string> renderWith(std::vector<std::string> extra) {
  std::vector<std::string> args{"render", "-o", "a.exr", "-o", "a.png", "-o", "a.npy"};
  if (std::find(extra.begin(), extra.end(), "--size") == extra.end()) {
    args.insert(args.end(), {"--size", "64x32"});
  }
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const std::vector<BadCase> kBadCases = {
    {"size_0x10", renderWith({"--size", "0x10"}), {"--size"}},
    {"size_10", renderWith({"--size", "10"}), {"--size"}},
    {"size_70000x10", renderWith({"--size", "70000x10"}), {"--size"}},
    {"size_negative", renderWith({"--size", "-5x5"}), {"--size"}},
    {"size_axb", renderWith({"--size", "axb"}), {"--size"}},
    {"size_volume_of_2d", renderWith({"--dim", "2", "--size", "64x32x2"}), {"--size", "3D or 4D"}},
    {"size_four_sides", renderWith({"--size", "64x32x2x2"}), {"--size"}},
    {"dim_0", renderWith({"--dim", "0"}), {"--dim"}},
    {"dim_5", renderWith({"--dim", "5"}), {"--dim"}},
    {"dim_x", renderWith({"--dim", "x"}), {"--dim"}},
    {"scale_0", renderWith({"--scale", "0"}), {"--scale"}},
    {"scale_negative", renderWith({"--scale", "-1"}), {"--scale"}},
    {"scale_nan", renderWith({"--scale", "nan"}), {"--scale"}},
    {"scale_inf", renderWith({"--scale", "inf"}), {"--scale"}},
    {"origin_nan", renderWith({"--origin", "1,nan"}), {"--origin"}},
    {"origin_five_components", renderWith({"--origin", "1,2,3,4,5"}), {"--origin"}},
    {"origin_abc", renderWith({"--origin", "abc"}), {"--origin"}},
    {"origin_empty_component", renderWith({"--origin", "1,,2"}), {"--origin"}},
    {"origin_too_far", renderWith({"--origin", "1e300,0"}), {"--origin"}},
    {"preset_nope", renderWith({"--preset", "nope"}), {"--preset", "nope"}},
    {"gradient_nope", renderWith({"--gradient", "nope"}), {"--gradient", "nope"}},
    {"hash_nope", renderWith({"--hash", "nope"}), {"--hash", "nope"}},
    {"fade_nope", renderWith({"--fade", "nope"}), {"--fade", "nope"}},
    {"split_nope", renderWith({"--split", "nope"}), {"--split", "nope"}},
    {"split_factorized_pcg", renderWith({"--split", "factorized", "--hash", "pcg"}), {"--split"}},
    {"split_texture_dim3", renderWith({"--split", "texture", "--dim", "3"}), {"--split"}},
    {"spec_garbage", renderWith({"--spec", "garbage"}), {"--spec", "garbage"}},
    {"spec_d9", renderWith({"--spec", "d9-corner-mod61-quintic-compute"}), {"--spec"}},
    {"spec_seed_s0", renderWith({"--spec", "d3-corner-mod61-quintic-compute-s0"}), {"--spec"}},
    {"seed_negative", renderWith({"--seed", "-1"}), {"--seed"}},
    {"seed_too_big", renderWith({"--seed", "99999999999"}), {"--seed"}},
    {"output_unknown_extension", {"render", "-o", "out.txt", "--size", "64x32"}, {"-o", "out.txt"}},
    {"output_no_extension", {"render", "-o", "out", "--size", "64x32"}, {"-o", "out"}},
    {"output_missing", {"render", "--size", "64x32"}, {"-o"}},
    {"device_99", renderWith({"--device", "99"}), {"--device"}},
    {"device_unknown_name", renderWith({"--device", "nosuchdevice"}), {"--device", "nosuchdevice"}},
    {"unknown_option", renderWith({"--frobnicate"}), {"--frobnicate"}},
    {"eval_backend_gpu", {"eval", "--backend", "gpu"}, {"--backend", "gpu"}},
    {"eval_dim_5", {"eval", "--dim", "5"}, {"--dim"}},
    {"eval_preset_nope", {"eval", "--preset", "nope"}, {"--preset"}},
    {"list_bogus", {"list", "bogus"}, {"bogus"}},
};

std::string joined(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& arg : args) out += (out.empty() ? "" : " ") + arg;
  return out;
}

// gtest prints a failing parameter with this, instead of its bytes.
void PrintTo(const BadCase& bad, std::ostream* os) { *os << "noisegen " << joined(bad.args); }

class CliBadUsage : public CliTest, public testing::WithParamInterface<BadCase> {};

TEST_P(CliBadUsage, ExitsTwoWithOneLineAndWritesNothing) {
  const ProcessResult r = run(GetParam().args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, GetParam().mentions);
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(Options, CliBadUsage, testing::ValuesIn(kBadCases),
                         [](const auto& param_info) { return param_info.param.name; });

TEST_F(CliTest, UsageErrorKeepsExistingFile) {
  write("keep.npy", "previous contents\n");
  const ProcessResult r = run({"render", "-o", "keep.npy", "--size", "0x10"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  EXPECT_EQ(read("keep.npy"), "previous contents\n");
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"keep.npy"}));
}

// --- a bad output path: exit 2, one line naming -o and the path, nothing written

TEST_F(CliTest, OutputIntoMissingFolderFails) {
  const ProcessResult r = run({"render", "-o", "missing_dir/x.exr", "--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"-o", "missing_dir/x.exr"});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

TEST_F(CliTest, OutputOntoDirectoryFails) {
  fs::create_directory(work() / "d.exr");
  const ProcessResult r = run({"render", "-o", "d.exr", "--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"-o", "d.exr"});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"d.exr"})) << describe(r);
  EXPECT_TRUE(fs::is_directory(work() / "d.exr"));
}

TEST_F(CliTest, FailedOutputKeepsEarlierExistingFile) {
  write("keep.png", "previous contents\n");
  const ProcessResult r =
      run({"render", "-o", "keep.png", "-o", "missing_dir/x.exr", "--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"-o", "missing_dir/x.exr"});
  EXPECT_EQ(read("keep.png"), "previous contents\n");
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"keep.png"})) << describe(r);
}

TEST_F(CliTest, FailedOutputKeepsLaterExistingFile) {
  write("keep.png", "previous contents\n");
  const ProcessResult r =
      run({"render", "-o", "missing_dir/x.exr", "-o", "keep.png", "--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"-o", "missing_dir/x.exr"});
  EXPECT_EQ(read("keep.png"), "previous contents\n");
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"keep.png"})) << describe(r);
}

TEST_F(CliTest, DirectoryOutputKeepsExistingFile) {
  write("keep.npy", "previous contents\n");
  fs::create_directory(work() / "d.png");
  const ProcessResult r = run({"render", "-o", "keep.npy", "-o", "d.png", "--size", "64x32"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"-o", "d.png"});
  EXPECT_EQ(read("keep.npy"), "previous contents\n");
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"d.png", "keep.npy"})) << describe(r);
}

// --- eval ----------------------------------------------------------------------

constexpr const char* kPerlinPoints = "0.3 1.7 -2.2\n3.14,42,7\n";

TEST_F(CliTest, EvalCpuMatchesPerlinReference) {
  const ProcessResult r = run({"eval", "--preset", "improved", "--backend", "cpu"}, kPerlinPoints);
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::vector<std::string> lines = splitLines(r.out);
  ASSERT_EQ(lines.size(), 2u) << describe(r);
  // Perlin's ImprovedNoise.java: noise(3.14, 42, 7) = 0.13691995878400012.
  EXPECT_EQ(lines[1], "0.136919959") << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
}

TEST_F(CliTest, EvalCpuMatchesSecondPerlinReference) {
  const ProcessResult r = run({"eval", "--preset", "improved", "--backend", "cpu"}, "-4.2 10 6\n");
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  // noise(-4.2, 10, 6) = 0.14208000000000043.
  EXPECT_EQ(r.out, "0.14208\n") << describe(r);
}

TEST_F(CliTest, EvalVulkanMatchesCpu) {
  const ProcessResult cpu =
      run({"eval", "--preset", "improved", "--backend", "cpu"}, kPerlinPoints);
  const ProcessResult gpu =
      run({"eval", "--preset", "improved", "--backend", "vulkan"}, kPerlinPoints);
  ASSERT_EQ(cpu.exitStatus, 0) << describe(cpu);
  ASSERT_EQ(gpu.exitStatus, 0) << describe(gpu);
  const std::vector<double> a = parseValues(cpu);
  const std::vector<double> b = parseValues(gpu);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6) << "line " << i + 1;
}

TEST_F(CliTest, EvalDefaultBackendIsVulkan) {
  const ProcessResult byDefault = run({"eval", "--preset", "improved"}, kPerlinPoints);
  const ProcessResult vulkan =
      run({"eval", "--preset", "improved", "--backend", "vulkan"}, kPerlinPoints);
  ASSERT_EQ(byDefault.exitStatus, 0) << describe(byDefault);
  EXPECT_EQ(byDefault.out, vulkan.out);
}

TEST_F(CliTest, EvalIgnoresCommentsAndBlankLines) {
  const ProcessResult plain =
      run({"eval", "--preset", "improved", "--backend", "cpu"}, kPerlinPoints);
  const ProcessResult commented =
      run({"eval", "--preset", "improved", "--backend", "cpu"},
          "# Perlin's points\n\n0.3\t1.7  -2.2   # first\n \t \n3.14, 42, 7\n#\n");
  ASSERT_EQ(plain.exitStatus, 0) << describe(plain);
  ASSERT_EQ(commented.exitStatus, 0) << describe(commented);
  EXPECT_EQ(commented.out, plain.out);
  EXPECT_EQ(splitLines(commented.out).size(), 2u);
}

TEST_F(CliTest, EvalEmptyInputPrintsNothing) {
  const ProcessResult r = run({"eval", "--backend", "cpu"}, "");
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(r.out, "") << describe(r);
}

struct BadPoints {
  std::string name;
  std::string backend;
  std::string input;
  std::vector<std::string> mentions;
};

void PrintTo(const BadPoints& bad, std::ostream* os) {
  *os << "eval --backend " << bad.backend << " with stdin '" << bad.input << "'";
}

class CliEvalBadPoints : public CliTest, public testing::WithParamInterface<BadPoints> {};

// The whole batch fails: nothing is printed for the good lines before it.
TEST_P(CliEvalBadPoints, ExitsTwoAndPrintsNothing) {
  const ProcessResult r = run({"eval", "--backend", GetParam().backend}, GetParam().input);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, GetParam().mentions);
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Points, CliEvalBadPoints,
    testing::Values(
        BadPoints{"malformed_cpu", "cpu", "0.3 1.7 -2.2\n3.14 42 7\nfoo 1 2\n", {"line 3", "foo"}},
        BadPoints{
            "malformed_vulkan", "vulkan", "0.3 1.7 -2.2\n3.14 42 7\nfoo 1 2\n", {"line 3", "foo"}},
        BadPoints{"too_few", "cpu", "1 2\n", {"line 1"}},
        BadPoints{"too_many", "cpu", "0 0 0\n1 2 3 4\n", {"line 2"}},
        BadPoints{"nan", "cpu", "0.5 nan 0.5\n", {"line 1", "nan"}},
        BadPoints{"inf", "vulkan", "0.5 0.5 inf\n", {"line 1", "inf"}},
        BadPoints{"out_of_range", "cpu", "1e999 0 0\n", {"line 1"}}),
    [](const auto& param_info) { return param_info.param.name; });

TEST_F(CliTest, EvalReadsInputFile) {
  write("points.txt", kPerlinPoints);
  const ProcessResult fromStdin =
      run({"eval", "--preset", "improved", "--backend", "cpu"}, kPerlinPoints);
  const ProcessResult fromFile =
      run({"eval", "--preset", "improved", "--backend", "cpu", "--input", "points.txt"});
  const ProcessResult shortOption =
      run({"eval", "--preset", "improved", "--backend", "cpu", "-i", "points.txt"});
  ASSERT_EQ(fromFile.exitStatus, 0) << describe(fromFile);
  EXPECT_EQ(fromFile.out, fromStdin.out);
  EXPECT_EQ(shortOption.out, fromStdin.out);
  EXPECT_EQ(splitLines(fromFile.out).size(), 2u);
}

TEST_F(CliTest, EvalBadLineInFileNamesFile) {
  write("points.txt", "0 0 0\nx\n");
  const ProcessResult r = run({"eval", "--backend", "cpu", "--input", "points.txt"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"points.txt", "line 2"});
  EXPECT_EQ(r.out, "") << describe(r);
}

TEST_F(CliTest, EvalMissingInputFile) {
  const ProcessResult r = run({"eval", "--backend", "cpu", "--input", "missing-file.txt"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--input", "missing-file.txt"});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty());
}

TEST_F(CliTest, EvalDimensionOneAndFour) {
  const ProcessResult one = run({"eval", "--backend", "cpu", "--dim", "1"}, "0.5\n-1.25\n");
  ASSERT_EQ(one.exitStatus, 0) << describe(one);
  EXPECT_EQ(parseValues(one).size(), 2u);
  const ProcessResult four = run({"eval", "--backend", "cpu", "--dim", "4"}, "0.1 0.2 0.3 0.4\n");
  ASSERT_EQ(four.exitStatus, 0) << describe(four);
  EXPECT_EQ(parseValues(four).size(), 1u);
}

// Corner gradients with a nested hash: noise_2(x, y) == noise_3(x, y, 0).
TEST_F(CliTest, EvalSliceProperty) {
  const ProcessResult d2 = run({"eval", "--backend", "cpu", "--dim", "2"}, "0.3 0.7\n-2.6 5.1\n");
  const ProcessResult d3 =
      run({"eval", "--backend", "cpu", "--dim", "3"}, "0.3 0.7 0\n-2.6 5.1 0\n");
  ASSERT_EQ(d2.exitStatus, 0) << describe(d2);
  ASSERT_EQ(d3.exitStatus, 0) << describe(d3);
  EXPECT_EQ(d2.out, d3.out);
}

TEST_F(CliTest, EvalSeedChangesValues) {
  const std::string points = "0.3 1.7 -2.2\n";
  const ProcessResult seed0 = run({"eval", "--backend", "cpu"}, points);
  const ProcessResult seed5 = run({"eval", "--backend", "cpu", "--seed", "5"}, points);
  ASSERT_EQ(seed5.exitStatus, 0) << describe(seed5);
  EXPECT_NE(seed0.out, seed5.out);
}

class CliEvalLattice : public CliTest,
                       public testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(CliEvalLattice, IntegerPointsAreExactlyZero) {
  const auto& [preset, backend] = GetParam();
  const ProcessResult r = run({"eval", "--preset", preset, "--backend", backend},
                              "0 0 0\n1 2 3\n-4 5 -6\n17 -33 250\n-1 -1 -1\n");
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::vector<double> values = parseValues(r);
  ASSERT_EQ(values.size(), 5u) << describe(r);
  for (double v : values) EXPECT_EQ(v, 0.0) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(PresetsAndBackends, CliEvalLattice,
                         testing::Combine(testing::ValuesIn(kPresetNames),
                                          testing::Values("cpu", "vulkan")),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  std::get<1>(param_info.param);
                         });

// --- list ------------------------------------------------------------------------

TEST_F(CliTest, ListShowsPresetsAndDevice) {
  const ProcessResult r = run({"list"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  for (const std::string& preset : kPresetNames) EXPECT_TRUE(contains(r.out, preset)) << preset;
  EXPECT_TRUE(contains(r.out, "llvmpipe")) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
}

TEST_F(CliTest, ListPresetsOnly) {
  const ProcessResult r = run({"list", "presets"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  for (const std::string& preset : kPresetNames) EXPECT_TRUE(contains(r.out, preset)) << preset;
  EXPECT_FALSE(contains(r.out, "devices:")) << describe(r);
  EXPECT_FALSE(contains(r.out, "hashes")) << describe(r);
}

TEST_F(CliTest, ListVariantsPrintsCount) {
  const ProcessResult r = run({"list", "variants"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::vector<std::string> lines = splitLines(r.out);
  ASSERT_FALSE(lines.empty()) << describe(r);
  const std::string prefix = "variants (";
  ASSERT_EQ(lines[0].rfind(prefix, 0), 0u) << describe(r);
  const long count = std::strtol(lines[0].c_str() + prefix.size(), nullptr, 10);
  EXPECT_GT(count, 0) << describe(r);
  EXPECT_EQ(static_cast<long>(lines.size()) - 1, count) << describe(r);
  EXPECT_TRUE(contains(r.out, "  d3-corner-mod61-quintic-compute\n")) << describe(r);
  EXPECT_TRUE(contains(r.out, "  d2-edge-pcg-cubic-compute\n")) << describe(r);
}

TEST_F(CliTest, ListHashesShowsPeriods) {
  const ProcessResult r = run({"list", "hashes"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  bool mod61 = false;
  bool mod289 = false;
  for (const std::string& line : splitLines(r.out)) {
    if (line.rfind("  mod61 ", 0) == 0) mod61 = contains(line, " 61 ");
    if (line.rfind("  mod289 ", 0) == 0) mod289 = contains(line, " 289 ");
  }
  EXPECT_TRUE(mod61) << describe(r);
  EXPECT_TRUE(mod289) << describe(r);
  EXPECT_TRUE(contains(r.out, "period")) << describe(r);
}

TEST_F(CliTest, ListDevicesMarksDefault) {
  const ProcessResult r = run({"list", "devices"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "llvmpipe")) << describe(r);
  EXPECT_TRUE(contains(r.out, "[default]")) << describe(r);
}

// --- no Vulkan driver: exit 1 with the install hint -----------------------------

TEST_F(CliTest, NoDriverRenderFails) {
  const ProcessResult r =
      run({"render", "-o", "a.exr", "-o", "a.png", "--size", "64x32"}, "", kNoVulkan);
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  expectOneErrorLine(r, {"no Vulkan device", "mesa-vulkan-drivers"});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

TEST_F(CliTest, NoDriverEvalVulkanFails) {
  const ProcessResult r = run({"eval", "--backend", "vulkan"}, kPerlinPoints, kNoVulkan);
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  expectOneErrorLine(r, {"no Vulkan device", "mesa-vulkan-drivers"});
  EXPECT_EQ(r.out, "") << describe(r);
}

TEST_F(CliTest, NoDriverEvalCpuWorks) {
  const ProcessResult r =
      run({"eval", "--preset", "improved", "--backend", "cpu"}, kPerlinPoints, kNoVulkan);
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(splitLines(r.out).size(), 2u) << describe(r);
}

TEST_F(CliTest, NoDriverListDevicesFails) {
  const ProcessResult r = run({"list", "devices"}, "", kNoVulkan);
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  expectOneErrorLine(r, {"no Vulkan device", "mesa-vulkan-drivers"});
}

TEST_F(CliTest, NoDriverListPresetsWorks) {
  const ProcessResult r = run({"list", "presets"}, "", kNoVulkan);
  EXPECT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "modified")) << describe(r);
}

// Bad usage is reported before any device is looked for.
TEST_F(CliTest, NoDriverUsageErrorStillExitsTwo) {
  const ProcessResult r = run({"render", "-o", "a.png", "--size", "0x10"}, "", kNoVulkan);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--size"});
  EXPECT_TRUE(workEntries().empty());
}

}  // namespace
}  // namespace noisegen::test

namespace noisegen::test {
namespace {

// Tiles rendered by separate runs assemble into exactly the full image.
TEST_F(CliTest, RegionTilesAssembleIntoTheFullImageBitForBit) {
  const std::vector<std::string> common{"--size", "200x120",  "--scale",
                                        "0.0173", "--origin", "-3.7,2.2,0.5"};
  const std::vector<float> full = renderNpy(common, "full.npy");
  ASSERT_EQ(full.size(), 200u * 120u);
  std::vector<float> assembled(full.size(), -9.0f);
  const int tiles[4][4] = {{0, 0, 120, 50}, {120, 0, 80, 50}, {0, 50, 120, 70}, {120, 50, 80, 70}};
  for (const auto& tile : tiles) {
    std::vector<std::string> args = common;
    args.insert(args.end(),
                {"--region", std::to_string(tile[0]) + "," + std::to_string(tile[1]) + "," +
                                 std::to_string(tile[2]) + "," + std::to_string(tile[3])});
    const std::vector<float> part = renderNpy(args, "tile.npy");
    ASSERT_EQ(part.size(), std::size_t(tile[2] * tile[3]));
    for (int j = 0; j < tile[3]; ++j) {
      for (int i = 0; i < tile[2]; ++i) {
        assembled[std::size_t((tile[1] + j) * 200 + tile[0] + i)] =
            part[std::size_t(j * tile[2] + i)];
      }
    }
  }
  EXPECT_EQ(std::memcmp(assembled.data(), full.data(), full.size() * sizeof(float)), 0);
}

class CliBadRegion : public CliTest, public testing::WithParamInterface<std::string> {};

TEST_P(CliBadRegion, IsRefused) {
  const auto r = run({"render", "--size", "64x32", "--region", GetParam(), "-o", "a.npy"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--region"});
  EXPECT_EQ(workEntries().size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Cases, CliBadRegion,
                         testing::Values("0,0,65,32", "0,0,64,33", "-1,0,10,10", "1.5,0,10,10",
                                         "0,0,0,10", "0,0,10", "a,b,c,d", "10,10,60,10"));

TEST_F(CliTest, MaxPixelsRefusesBeforeAllocating) {
  const auto r = run({"render", "--size", "1000x1000", "--max-pixels", "999999", "-o", "a.npy"});
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {"--max-pixels 999999", "1000000"});
  EXPECT_EQ(workEntries().size(), 0u);
  EXPECT_EQ(
      run({"render", "--size", "1000x1000", "--max-pixels", "1000000", "-o", "a.npy"}).exitStatus,
      0);
}

}  // namespace
}  // namespace noisegen::test

namespace noisegen::test {
namespace {

TEST_F(CliTest, CompareWritesTheFigure) {
  const auto r = run({"compare", "--panel", "32", "-o", "c.png"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "original, improved, corner, modified"));
  const std::string png = read("c.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
  EXPECT_EQ(bigEndian32(png, 16), 8u + 4u * (32u + 8u));  // width
}

// bench --interleave times the rows in rounds and says so in the table,
// the JSON and the CSV; every row keeps its repeats.
TEST_F(CliTest, BenchInterleaveSaysSoAndKeepsTheRepeats) {
  const auto r = run({"bench", "--interleave", "--spec", "d2-corner-mod61-quintic-compute",
                      "--spec", "d3-corner-mod61-quintic-compute", "--size", "32x32", "--repeat",
                      "3", "--json", "b.json", "--csv", "b.csv"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "repeat 3 (rows interleaved")) << r.out;
  EXPECT_TRUE(contains(r.out, "d2-corner-mod61-quintic-compute")) << r.out;
  const std::string json = read("b.json");
  EXPECT_TRUE(contains(json, "\"interleave\": true")) << json;
  std::size_t runLists = 0;  // time_ms.runs and cpu_ms.runs of each row
  for (std::size_t at = json.find("\"runs\": ["); at != std::string::npos;
       at = json.find("\"runs\": [", at + 1))
    ++runLists;
  EXPECT_EQ(runLists, 4u) << json;
  const std::string csv = read("b.csv");
  EXPECT_TRUE(contains(csv, "render_form,interleave\n")) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
}

// A whole command line (subcommand first) that must be refused: exit 2, one
// error line naming the option, nothing written.
class CliRefused
    : public CliTest,
      public testing::WithParamInterface<std::pair<std::vector<std::string>, std::string>> {};

TEST_P(CliRefused, WithOneLineAndNoFile) {
  const auto r = run(GetParam().first);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {GetParam().second});
  EXPECT_EQ(workEntries().size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Compare, CliRefused,
    testing::Values(
        std::make_pair(std::vector<std::string>{"compare"}, std::string("-o")),
        std::make_pair(std::vector<std::string>{"compare", "-o", "c.txt"}, std::string("-o")),
        std::make_pair(std::vector<std::string>{"compare", "--panel", "8", "-o", "c.png"},
                       std::string("--panel")),
        std::make_pair(std::vector<std::string>{"compare", "--panel", "5000", "-o", "c.png"},
                       std::string("--panel")),
        std::make_pair(std::vector<std::string>{"compare", "--panel", "x", "-o", "c.png"},
                       std::string("--panel")),
        std::make_pair(std::vector<std::string>{"compare", "--scale", "0", "-o", "c.png"},
                       std::string("--scale")),
        std::make_pair(std::vector<std::string>{"compare", "--scale", "nan", "-o", "c.png"},
                       std::string("--scale")),
        std::make_pair(std::vector<std::string>{"compare", "--origin", "1,inf", "-o", "c.png"},
                       std::string("--origin")),
        std::make_pair(std::vector<std::string>{"compare", "--device", "42", "-o", "c.png"},
                       std::string("--device"))));

}  // namespace
}  // namespace noisegen::test

namespace noisegen::test {
namespace {

INSTANTIATE_TEST_SUITE_P(
    Bench, CliRefused,
    testing::Values(
        std::make_pair(std::vector<std::string>{"bench", "--size", "0x5"}, std::string("--size")),
        std::make_pair(std::vector<std::string>{"bench", "--repeat", "0"}, std::string("--repeat")),
        std::make_pair(std::vector<std::string>{"bench", "--custom", "nope.glsl", "--entry", "f"},
                       std::string("--custom")),
        std::make_pair(std::vector<std::string>{"bench", "--json", "nope/x.json"},
                       std::string("--json")),
        std::make_pair(std::vector<std::string>{"bench", "--matrix", "nope.json"},
                       std::string("--matrix")),
        std::make_pair(std::vector<std::string>{"bench", "--spec", "bogus"},
                       std::string("--spec"))));

}  // namespace
}  // namespace noisegen::test
