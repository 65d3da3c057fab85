// `noisegen render --manifest FILE`: many renders in one run (docs/cli.md
// "Render manifests"), each entry's outputs equal to the same render run on
// its own, bad entries refused before any work, and every output or none.
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

using RenderManifest = CliTest;

const char* const kManifest = R"({"renders": [
  {"dim": 3, "size": "40x24", "origin": "0,0,0.25", "output": "z0.npy"},
  {"dim": 3, "size": "40x24", "origin": "0,0,0.75", "output": ["z1.npy", "z1.png"]},
  {"spec": "d2-edge-perm-quintic-compute-fbm-o3-l2-g0.5", "size": "17x9", "scale": 0.125,
   "output": "fbm.exr"},
  {"dim": 2, "split": "texture", "fractal": "fbm", "octaves": 3, "size": "16x16",
   "derivatives": false, "output": "baked.npy"}
]})";

TEST_F(RenderManifest, EachEntryEqualsItsOwnRender) {
  write("m.json", kManifest);
  const auto r = run({"render", "--manifest", "m.json"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  for (const char* output : {"z0.npy", "z1.npy", "z1.png", "fbm.exr", "baked.npy"}) {
    EXPECT_TRUE(contains(r.out, std::string("wrote ") + output)) << output << "\n" << r.out;
  }
  const struct {
    std::vector<std::string> args;
    const char* output;
  } alone[] = {
      {{"--dim", "3", "--size", "40x24", "--origin", "0,0,0.25"}, "z0.npy"},
      {{"--dim", "3", "--size", "40x24", "--origin", "0,0,0.75"}, "z1.png"},
      {{"--spec", "d2-edge-perm-quintic-compute-fbm-o3-l2-g0.5", "--size", "17x9", "--scale",
        "0.125"},
       "fbm.exr"},
      {{"--dim", "2", "--split", "texture", "--fractal", "fbm", "--octaves", "3", "--size",
        "16x16"},
       "baked.npy"},
  };
  for (const auto& render : alone) {
    std::vector<std::string> args{"render", "-o", std::string("alone-") + render.output};
    args.insert(args.end(), render.args.begin(), render.args.end());
    const auto single = run(args);
    ASSERT_EQ(single.exitStatus, 0) << describe(single);
    EXPECT_EQ(read(render.output), read(std::string("alone-") + render.output)) << render.output;
  }
  // The two planes of one variant share its pipeline: --timings prints the
  // pipeline each render used, so both show the same compile time.
  const auto timed = run({"render", "--manifest", "m.json", "--timings"});
  ASSERT_EQ(timed.exitStatus, 0) << describe(timed);
  std::vector<std::string> compiles;
  for (const std::string& line : splitLines(timed.out)) {
    if (contains(line, "timings: generate")) compiles.push_back(line);
  }
  ASSERT_EQ(compiles.size(), 4u) << timed.out;
  EXPECT_EQ(compiles[0], compiles[1]);
}

struct BadManifest {
  std::string name;
  std::string manifest;
  std::vector<std::string> extra;
  std::vector<std::string> mentions;
};

void PrintTo(const BadManifest& bad, std::ostream* os) { *os << bad.name; }

class RenderManifestBad : public CliTest, public testing::WithParamInterface<BadManifest> {};

// Nothing is written, not even the outputs of the entries before the bad
// one: every entry is read and checked before any work.
TEST_P(RenderManifestBad, ExitsTwoWithOneLineAndWritesNothing) {
  write("m.json", GetParam().manifest);
  write("first.npy", "old");
  std::vector<std::string> args{"render", "--manifest", "m.json"};
  args.insert(args.end(), GetParam().extra.begin(), GetParam().extra.end());
  const auto r = run(args);
  EXPECT_EQ(r.exitStatus, 2) << describe(r);
  expectOneErrorLine(r, GetParam().mentions);
  EXPECT_EQ(workEntries(), (std::vector<std::string>{"first.npy", "m.json"})) << describe(r);
  EXPECT_EQ(read("first.npy"), "old");
}

const std::string kFirst = R"({"size": "8x8", "output": "first.npy"})";

INSTANTIATE_TEST_SUITE_P(
    Entries, RenderManifestBad,
    testing::Values(
        BadManifest{"size",
                    R"({"renders": [)" + kFirst + R"(, {"size": "0x8", "output": "b.npy"}]})",
                    {},
                    {"m.json: renders[1].size"}},
        BadManifest{"unknown_key",
                    R"({"renders": [)" + kFirst + R"(, {"colour": 1, "output": "b.npy"}]})",
                    {},
                    {"renders[1]", "unknown key \"colour\""}},
        BadManifest{"run_wide_key",
                    R"({"renders": [)" + kFirst + R"(, {"device": "0", "output": "b.npy"}]})",
                    {},
                    {"unknown key \"device\""}},
        BadManifest{"no_output",
                    R"({"renders": [)" + kFirst + R"(, {"size": "8x8"}]})",
                    {},
                    {"renders[1]", "\"output\" is required"}},
        BadManifest{"same_output_twice",
                    R"({"renders": [)" + kFirst + "," + kFirst + "]}",
                    {},
                    {"first.npy"}},
        BadManifest{"empty", R"({"renders": []})", {}, {"m.json", "empty"}},
        BadManifest{"not_json", "{", {}, {"m.json", "not valid JSON"}},
        BadManifest{"no_array", R"({"outputs": []})", {}, {"\"renders\" array"}},
        BadManifest{"flag_on_command_line",
                    R"({"renders": [)" + kFirst + "]}",
                    {"--size", "9x9"},
                    {"--size", "--manifest", "key \"size\""}}),
    [](const testing::TestParamInfo<BadManifest>& param) { return param.param.name; });

// A render that fails after others have written (its output is a full
// device) leaves every earlier output as it was.
TEST_F(RenderManifest, AFailureLeavesEveryOutputAsItWas) {
  write("first.npy", "old");
  ASSERT_EQ(::mknod((work() / "full").c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
  write("m.json", R"({"renders": [)" + kFirst + R"(, {"size": "8x8", "output": "full.npy"}]})");
  ASSERT_EQ(::symlink("full", (work() / "full.npy").c_str()), 0);
  const auto r = run({"render", "--manifest", "m.json"});
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  EXPECT_EQ(read("first.npy"), "old");
  struct stat node {};
  ASSERT_EQ(::stat((work() / "full").c_str(), &node), 0);
  EXPECT_TRUE(S_ISCHR(node.st_mode));  // the device is still a device
}

}  // namespace
}  // namespace noisegen::test
