// CLI tests of the shaping options (docs/shaping.md): --fractal, --pattern,
// --period, --derivatives, compare --shaping, and their bad usage.
#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

std::vector<double> numbersOf(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  for (double value; in >> value;) out.push_back(value);
  return out;
}

TEST_F(CliTest, FractalRenderNamesTheVariant) {
  const ProcessResult r = run({"render", "--fractal", "fbm", "--octaves", "6", "--gain", "0.4",
                               "-o", "a.npy", "--size", "32x16"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d3-corner-mod61-quintic-compute-fbm-o6-l2-g0.4")) << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("a.npy"), npy));
  EXPECT_TRUE(contains(npy.header, "'shape': (16, 32)")) << npy.header;
  const auto plain = renderNpy({"--size", "32x16"}, "plain.npy");
  EXPECT_NE(npy.values, plain);
}

TEST_F(CliTest, SpecSuffixEqualsTheOptions) {
  const auto a = renderNpy(
      {"--fractal", "ridged", "--octaves", "3", "--period", "8", "--size", "16x16", "--tile"},
      "a.npy");
  const auto b = renderNpy({"--spec", "d3-corner-mod61-quintic-compute-ridged-o3-l2-g0.5-p8",
                            "--size", "16x16", "--tile"},
                           "b.npy");
  EXPECT_EQ(a, b);
  for (float v : a) EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << v;  // ridged is in [0, 1]
}

TEST_F(CliTest, DerivativesAddChannels) {
  const ProcessResult r = run({"render", "--derivatives", "--dim", "2", "--size", "24x8", "-o",
                               "d.npy", "-o", "d.exr", "-o", "d.png"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  Npy npy;
  ASSERT_TRUE(parseNpy(read("d.npy"), npy));
  EXPECT_TRUE(contains(npy.header, "'shape': (8, 24, 3)")) << npy.header;
  const std::string exr = read("d.exr");
  EXPECT_TRUE(contains(exr, "dYdx") && contains(exr, "dYdy")) << "EXR channel names";
  const std::string png = read("d.png");
  ASSERT_GE(png.size(), 26u);
  EXPECT_EQ(png[25], 0) << "the PNG is the gray bump preview";
  // The value channel is the plain render's.
  const auto plain = renderNpy({"--dim", "2", "--size", "24x8"}, "plain.npy");
  ASSERT_EQ(npy.values.size(), plain.size() * 3);
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(npy.values[i * 3], plain[i], 1e-6);
}

TEST_F(CliTest, PatternsAreRgb) {
  for (const char* pattern : {"wood", "marble"}) {
    const ProcessResult r =
        run({"render", "--pattern", pattern, "--size", "16x8", "-o", "p.npy", "-o", "p.png"});
    ASSERT_EQ(r.exitStatus, 0) << describe(r);
    Npy npy;
    ASSERT_TRUE(parseNpy(read("p.npy"), npy));
    EXPECT_TRUE(contains(npy.header, "'shape': (8, 16, 3)")) << npy.header;
    for (float v : npy.values) EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << v;
    const std::string png = read("p.png");
    ASSERT_GE(png.size(), 26u);
    EXPECT_EQ(png[25], 2) << "PNG colour type RGB";
  }
  // Marble defaults to turbulence, the paper's sin(x + turbulence).
  const ProcessResult r = run({"render", "--pattern", "marble", "--size", "4x4", "-o", "m.npy"});
  EXPECT_TRUE(contains(r.out, "-turbulence-o4-l2-g0.5-marble-f0.75-a0.75")) << describe(r);
}

TEST_F(CliTest, TiledRenderRepeatsAtTheEdges) {
  // 4 cells in 64 pixels: two periods across 128 pixels, and pixel 64 starts
  // the next tile. (A 65-pixel image would span a fraction of a period and
  // is refused: engine_outputs_test.py.)
  const auto v = renderNpy({"--period", "4", "--fractal", "fbm", "--octaves", "5", "--scale",
                            "0.0625", "--size", "128x128", "--origin", "0,0,0.5"});
  ASSERT_EQ(v.size(), 128u * 128u);
  for (std::size_t k = 0; k < 128; ++k) {
    for (std::size_t i = 0; i < 64; i += 7) {
      EXPECT_EQ(v[k * 128 + i], v[k * 128 + i + 64]) << "row " << k << " column " << i;
      EXPECT_EQ(v[i * 128 + k], v[(i + 64) * 128 + k]) << "column " << k << " row " << i;
    }
  }
  EXPECT_NE(v[1], v[63]);
}

TEST_F(CliTest, EvalDerivativesPrintValueAndGradient) {
  const std::string points = "0.3 1.7 2.2\n-4.1 0.25 9.5\n";
  const ProcessResult cpu = run({"eval", "--derivatives", "--backend", "cpu"}, points);
  const ProcessResult gpu = run({"eval", "--derivatives"}, points);
  ASSERT_EQ(cpu.exitStatus, 0) << describe(cpu);
  ASSERT_EQ(gpu.exitStatus, 0) << describe(gpu);
  const auto a = splitLines(cpu.out), b = splitLines(gpu.out);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto x = numbersOf(a[i]), y = numbersOf(b[i]);
    ASSERT_EQ(x.size(), 4u) << a[i];
    ASSERT_EQ(y.size(), 4u) << b[i];
    for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(x[c], y[c], 1e-5) << "line " << i + 1;
  }
  // The first column is plain noise.
  const ProcessResult plain = run({"eval", "--backend", "cpu"}, points);
  EXPECT_EQ(numbersOf(a[0])[0], numbersOf(splitLines(plain.out)[0])[0]);
}

TEST_F(CliTest, EvalPatternPrintsRgb) {
  const ProcessResult r = run({"eval", "--pattern", "wood", "--backend", "cpu"}, "1 2 3\n");
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_EQ(numbersOf(r.out).size(), 3u) << describe(r);
}

TEST_F(CliTest, EmitLibraryWithDerivatives) {
  const ProcessResult r = run({"emit", "--as", "library", "--derivatives", "-o", "-"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "#define NG_ENTRY_D ng_noise3d")) << describe(r);
  EXPECT_TRUE(contains(r.out, "vec4 NG_ENTRY_D(vec3 p)")) << describe(r);
  EXPECT_TRUE(contains(r.out, "d3-corner-mod61-quintic-compute-deriv")) << describe(r);
}

TEST_F(CliTest, CompareShapingWritesFourRgbPanels) {
  const auto r = run({"compare", "--shaping", "--panel", "32", "-o", "u.png"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "noise, turbulence, wood, marble")) << describe(r);
  const std::string png = read("u.png");
  ASSERT_GE(png.size(), 26u);
  EXPECT_EQ(bigEndian32(png, 16), 8u + 4u * (32u + 8u));
  EXPECT_EQ(png[25], 2) << "RGB";
}

struct ShapingBadCase {
  std::string name;
  std::vector<std::string> args;
  std::string mention;
};

std::vector<std::string> render(std::vector<std::string> extra) {
  std::vector<std::string> args{"render", "-o", "a.exr", "-o", "a.png", "--size", "16x16"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const std::vector<ShapingBadCase> kShapingBadCases = {
    {"octaves_0", render({"--fractal", "fbm", "--octaves", "0"}), "--octaves 0: must be 1 to 16"},
    {"octaves_17", render({"--fractal", "fbm", "--octaves", "17"}),
     "--octaves 17: must be 1 to 16"},
    {"octaves_x", render({"--fractal", "fbm", "--octaves", "x"}), "--octaves"},
    {"octaves_without_fractal", render({"--octaves", "3"}), "--octaves: needs --fractal"},
    {"lacunarity_half", render({"--fractal", "fbm", "--lacunarity", "0.5"}),
     "--lacunarity 0.5: must be 1 to 16"},
    {"lacunarity_huge", render({"--fractal", "fbm", "--lacunarity", "1e99"}),
     "--lacunarity 1e+99: must be 1 to 16"},
    {"lacunarity_nan", render({"--fractal", "fbm", "--lacunarity", "nan"}), "--lacunarity"},
    {"gain_0", render({"--fractal", "fbm", "--gain", "0"}),
     "--gain 0: must be greater than 0 and at most 1"},
    {"gain_2", render({"--fractal", "turbulence", "--gain", "2"}), "--gain 2"},
    {"gain_without_fractal", render({"--gain", "0.3"}), "--gain: needs --fractal"},
    {"fractal_bogus", render({"--fractal", "bogus"}), "--fractal 'bogus'"},
    {"pattern_bogus", render({"--pattern", "bogus"}), "--pattern 'bogus'"},
    {"pattern_frequency_0", render({"--pattern", "wood", "--pattern-frequency", "0"}),
     "--pattern-frequency 0"},
    {"pattern_strength_negative", render({"--pattern", "wood", "--pattern-strength", "-1"}),
     "--pattern-strength -1"},
    {"pattern_frequency_without_pattern", render({"--pattern-frequency", "2"}),
     "--pattern-frequency: needs --pattern"},
    {"derivatives_with_pattern", render({"--pattern", "marble", "--derivatives"}), "--derivatives"},
    {"period_0", render({"--period", "0"}), "--period 0: must be 1 to 61 for hash 'mod61'"},
    {"period_62", render({"--period", "62"}), "--period 62: must be 1 to 61"},
    {"period_290_mod289", render({"--hash", "mod289", "--period", "290"}),
     "--period 290: must be 1 to 289"},
    {"period_perm_257", render({"--preset", "improved", "--period", "257"}),
     "--period 257: must be 1 to 256"},
    {"period_two_of_three", render({"--period", "4,4"}), "--period '4,4'"},
    {"period_abc", render({"--period", "abc"}), "--period 'abc'"},
    {"period_fractional_lacunarity",
     render({"--period", "8", "--fractal", "fbm", "--lacunarity", "2.5"}),
     "--period: a fractal sum tiles only with an integer --lacunarity"},
    {"fractal_with_split_table",
     render({"--preset", "improved", "--split", "table", "--fractal", "fbm"}), "--split"},
    {"spec_bad_suffix", render({"--spec", "d3-corner-mod61-quintic-compute-fbm-o99-l2-g0.5"}),
     "--spec"},
    {"eval_octaves_0", {"eval", "--fractal", "ridged", "--octaves", "0"}, "--octaves 0"},
    {"emit_period_62", {"emit", "-o", "x.glsl", "--period", "62"}, "--period 62"},
    {"compare_shaping_txt", {"compare", "--shaping", "-o", "c.txt"}, "-o"},
};

void PrintTo(const ShapingBadCase& bad, std::ostream* os) {
  *os << "noisegen";
  for (const std::string& arg : bad.args) *os << " " << arg;
}

class CliShapingBadUsage : public CliTest, public testing::WithParamInterface<ShapingBadCase> {};

TEST_P(CliShapingBadUsage, ExitsTwoWithOneLineAndWritesNothing) {
  const ProcessResult r = run(GetParam().args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {GetParam().mention});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(Options, CliShapingBadUsage, testing::ValuesIn(kShapingBadCases),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace noisegen::test
