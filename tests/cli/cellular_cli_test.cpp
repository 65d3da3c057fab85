// CLI tests of cellular noise (docs/variants.md "cellular"): the family's
// default variant, the options in canonical names and metadata, eval with
// derivatives, and one-line refusals naming the option and its range.
#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

TEST_F(CliTest, CellularFamilyStartsFromItsPreset) {
  const ProcessResult r = run({"render", "--family", "cellular", "--feature", "f2f1", "--metric",
                               "manhattan", "--jitter", "0.5", "--size", "16x16", "-o", "c.npy"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d3-cellular-worley-pcg4d-f2f1-manhattan-compute-j0.5"))
      << describe(r);
  const auto same = renderNpy(
      {"--spec", "d3-cellular-worley-pcg4d-f2f1-manhattan-compute-j0.5", "--size", "16x16"},
      "s.npy");
  Npy npy;
  ASSERT_TRUE(parseNpy(read("c.npy"), npy));
  EXPECT_EQ(npy.values, same);
  for (float v : same) EXPECT_GE(v, 0.0f);  // F2 - F1 is never negative
}

TEST_F(CliTest, CellularEmitMetadataNamesTheFamily) {
  const ProcessResult r =
      run({"emit", "--preset", "ashima-cellular", "--dim", "2", "--json", "c.json", "-o", "c.spv"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::string json = read("c.json");
  EXPECT_TRUE(contains(json, "\"family\": \"cellular\"")) << json;
  EXPECT_TRUE(contains(json, "d2-cellular-ashima-mod289-f1-euclidean-compute")) << json;
  EXPECT_TRUE(contains(json, "\"period\": 289")) << json;
}

TEST_F(CliTest, CellularEvalWritesTheGradient) {
  const ProcessResult r =
      run({"eval", "--preset", "worley", "--dim", "2", "--derivatives"}, "0.3 0.7\n-4.25 10.5\n");
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  // Two lines of value, d/dx, d/dy; F1's euclidean gradient is a unit vector.
  std::istringstream lines(r.out);
  int count = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    double v = 0, gx = 0, gy = 0;
    if (!(in >> v >> gx >> gy)) continue;
    EXPECT_NEAR(gx * gx + gy * gy, 1.0, 1e-5) << line;
    ++count;
  }
  EXPECT_EQ(count, 2) << describe(r);
}

struct CellularBadCase {
  std::string name;
  std::vector<std::string> args;
  std::string mention;
};

std::vector<std::string> renderCellular(std::vector<std::string> extra) {
  std::vector<std::string> args{"render", "-o", "a.png", "--size", "16x16", "--family", "cellular"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const std::vector<CellularBadCase> kCellularBadCases = {
    {"jitter_above_1", renderCellular({"--jitter", "1.5"}), "--jitter '1.5': must be 0 to 1"},
    {"jitter_negative", renderCellular({"--jitter", "-0.1"}), "--jitter '-0.1': must be 0 to 1"},
    {"jitter_text", renderCellular({"--jitter", "lots"}), "--jitter"},
    {"feature_bogus", renderCellular({"--feature", "f3"}),
     "--feature 'f3': unknown feature (allowed: f1, f2, f2f1, cell)"},
    {"metric_bogus", renderCellular({"--metric", "taxicab"}),
     "--metric 'taxicab': unknown metric (allowed: euclidean, squared, manhattan, chebyshev)"},
    {"jitter_without_cellular",
     {"render", "-o", "a.png", "--jitter", "0.5"},
     "--jitter: applies to --family cellular only"},
    {"hash_pcg", renderCellular({"--hash", "pcg"}), "pcg4d"},
    {"fade", renderCellular({"--fade", "cubic"}), "--fade"},
    {"split_texture", renderCellular({"--dim", "2", "--split", "texture"}), "--split texture"},
    {"ashima_4d",
     {"render", "-o", "a.png", "--preset", "ashima-cellular", "--dim", "4"},
     "dim 2 to 3"},
    {"dim_1", renderCellular({"--dim", "1"}), "dim 2 to 4"},
    {"spec_jitter_1",
     {"eval", "--spec", "d3-cellular-worley-pcg4d-f1-euclidean-compute-j1"},
     "jitter suffix"},
};

void PrintTo(const CellularBadCase& bad, std::ostream* os) {
  *os << "noisegen";
  for (const std::string& arg : bad.args) *os << " " << arg;
}

class CliCellularBadUsage : public CliTest, public testing::WithParamInterface<CellularBadCase> {};

TEST_P(CliCellularBadUsage, ExitsTwoWithOneLineAndWritesNothing) {
  const ProcessResult r = run(GetParam().args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, {GetParam().mention});
  EXPECT_EQ(r.out, "") << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(Options, CliCellularBadUsage, testing::ValuesIn(kCellularBadCases),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace noisegen::test
