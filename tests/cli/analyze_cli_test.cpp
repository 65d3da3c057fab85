// CLI tests of noisegen analyze (docs/quality.md): the report in its three
// forms, --hashes, --hash-stream, and bad usage (one line, exit 2, no file).
#include <nlohmann/json.hpp>

#include "analyze/hash_stream.h"
#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

const std::vector<std::string> kSmall = {"analyze",      "--size", "64x64",   "--slices", "1",
                                         "--max-period", "64",     "--scale", "0.125"};

std::vector<std::string> small(std::vector<std::string> more) {
  std::vector<std::string> args = kSmall;
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(CliTest, AnalyzeWritesTableJsonAndPng) {
  const ProcessResult r = run(small({"--json", "a.json", "--png", "a.png"}));
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "d3-corner-mod61-quintic-compute")) << describe(r);
  EXPECT_TRUE(contains(r.out, "period x                61")) << describe(r);
  const auto json = nlohmann::json::parse(read("a.json"));
  EXPECT_EQ(json["variant"], "d3-corner-mod61-quintic-compute");
  EXPECT_EQ(json["sample"]["width"], 64);
  EXPECT_EQ(json["sample"]["scale"], 0.125);
  EXPECT_EQ(json["repetition"]["period_x"]["period"], 61.0);
  EXPECT_EQ(json["values"]["count"], 64 * 64);
  EXPECT_EQ(json["values"]["histogram"]["counts"].size(), 60u);
  const std::string png = read("a.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_GT(bigEndian32(png, 16), 1000u);  // four panels side by side
}

TEST_F(CliTest, AnalyzeJsonToStdoutAndOptionsReachTheReport) {
  const ProcessResult r =
      run(small({"--preset", "improved", "--bins", "10", "--cutoff", "2", "--json", "-"}));
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const auto json = nlohmann::json::parse(r.out);  // JSON only, no table
  EXPECT_EQ(json["variant"], "d3-edge-perm-quintic-compute");
  EXPECT_EQ(json["spectrum"]["cutoff"], 2.0);
  EXPECT_EQ(json["values"]["histogram"]["counts"].size(), 10u);
  EXPECT_EQ(json["repetition"]["period_x"]["period"], nullptr);  // 256 > --max-period 64
}

TEST_F(CliTest, AnalyzeIsDeterministic) {
  const ProcessResult a = run(small({"--hash", "pcg", "--json", "-"}));
  const ProcessResult b = run(small({"--hash", "pcg", "--json", "-"}));
  ASSERT_EQ(a.exitStatus, 0) << describe(a);
  EXPECT_EQ(a.out, b.out);
}

TEST_F(CliTest, AnalyzeHashesMeasuresEveryHash) {
  const ProcessResult r = run({"analyze", "--hashes", "--dim", "1", "--json", "h.json"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  for (const char* hash : {"perm", "mod61", "mod289", "pcg"}) EXPECT_TRUE(contains(r.out, hash));
  const auto json = nlohmann::json::parse(read("h.json"));
  bool found = false;
  for (const auto& h : json) {
    if (h["hash"] != "mod61") continue;
    found = true;
    EXPECT_EQ(h["distinct"], 31);
  }
  EXPECT_TRUE(found);
}

TEST_F(CliTest, AnalyzeHashStreamWritesTheWords) {
  const ProcessResult r =
      run({"analyze", "--hash-stream", "mod289", "--dim", "2", "--words", "100", "-o", "s.bin"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::string bytes = read("s.bin");
  ASSERT_EQ(bytes.size(), 400u);
  analyze::HashStream stream(Hash::mod289, 2, 0);
  for (std::size_t i = 0; i < 100; ++i) {
    std::uint32_t word = 0;
    std::memcpy(&word, bytes.data() + 4 * i, 4);
    EXPECT_EQ(word, stream.next()) << i;
  }
  const ProcessResult out = run({"analyze", "--hash-stream", "pcg", "--words", "3", "-o", "-"});
  ASSERT_EQ(out.exitStatus, 0) << describe(out);
  EXPECT_EQ(out.out.size(), 12u);
}

// Validation comes before any work, so one bad option is enough.
std::vector<std::string> bad(std::vector<std::string> options) {
  options.insert(options.begin(), "analyze");
  return options;
}

TEST_F(CliTest, AnalyzeBadUsageIsOneLineAndNoFile) {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {bad({"--size", "8x8"}), {"--size 8x8", "16 to 4096"}},
      {bad({"--slices", "0"}), {"--slices 0", "1 to 64"}},
      {bad({"--slices", "64", "--size", "4096x4096"}), {"--slices 64", "67108864"}},
      {bad({"--scale", "2"}), {"--scale 2", "at most 1"}},
      {bad({"--cutoff", "100"}), {"--cutoff 100", "Nyquist"}},
      {bad({"--cutoff", "0"}), {"--cutoff 0", "greater than 0"}},
      {bad({"--bins", "2"}), {"--bins 2", "4 to 1000"}},
      {bad({"--max-period", "5"}), {"--max-period 5", "16 to 4096"}},
      {bad({"--origin", "1e7"}), {"--origin", "1e6"}},
      {bad({"--dim", "5"}), {"--dim 5", "1 to 4"}},
      {bad({"--png", "r.exr"}), {"--png 'r.exr'", ".png"}},
      {bad({"--json", "missing/a.json"}), {"--json 'missing/a.json'", "does not exist"}},
      {bad({"-o", "x.bin"}), {"-o", "--hash-stream"}},
      {{"analyze", "--hashes", "--hash-stream", "pcg"}, {"--hashes", "--hash-stream"}},
      {{"analyze", "--hash-stream", "mod7", "-o", "s.bin"}, {"--hash-stream 'mod7'", "mod61"}},
      {{"analyze", "--hash-stream", "pcg"}, {"--hash-stream", "-o"}},
      {{"analyze", "--hash-stream", "pcg", "-o", "s.bin"}, {"--words 0", "1 to"}},
      {{"analyze", "--hashes", "--dim", "0"}, {"--dim 0", "1 to 4"}},
  };
  for (const auto& [args, parts] : cases) {
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exitStatus, 2) << describe(r);
    expectOneErrorLine(r, parts);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_TRUE(workEntries().empty()) << describe(r);
  }
}

TEST_F(CliTest, AnalyzeWithoutVulkanIsARuntimeFailure) {
  const ProcessResult r = run(small({"--json", "a.json", "--png", "a.png"}), {}, kNoVulkan);
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  EXPECT_EQ(r.err.rfind(kErrorPrefix, 0), 0u) << describe(r);
  EXPECT_TRUE(workEntries().empty()) << describe(r);
}

}  // namespace
}  // namespace noisegen::test
