// CLI tests of `noisegen stats` (docs/gpu-cost.md) and --render-form: the
// table, --json, --csv, --disasm, --custom, the families and forms chosen,
// RADV_FORCE_FAMILY set by noisegen itself, and bad usage (one line, exit 2,
// nothing written).
#include <nlohmann/json.hpp>

#include "cli/cli_fixture.h"

namespace noisegen::test {
namespace {

constexpr const char* kModified = "d3-corner-mod61-quintic-compute";

// The table's data lines: those that start with a variant or custom name.
std::vector<std::string> tableRows(const ProcessResult& r) {
  std::vector<std::string> rows;
  for (const std::string& line : splitLines(r.out)) {
    if (line.rfind("d", 0) == 0 || line.rfind("custom:", 0) == 0) rows.push_back(line);
  }
  return rows;
}

TEST_F(CliTest, StatsPrintsOneRowPerFamilyAndForm) {
  const ProcessResult r = run({"stats", "--spec", kModified, "--form", "library"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "not timings")) << describe(r);
  const std::vector<std::string> rows = tableRows(r);
  ASSERT_EQ(rows.size(), 3u) << describe(r);  // the default families
  for (const char* family : {"vega10", "navi21", "gfx1100"}) {
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(),
                            [&](const std::string& row) { return contains(row, family); }))
        << family << "\n"
        << describe(r);
  }
  EXPECT_EQ(r.err, "") << describe(r);
  EXPECT_TRUE(workEntries().empty());
}

TEST_F(CliTest, StatsWritesJsonCsvAndDisassembly) {
  const ProcessResult r = run({"stats", "--spec", kModified, "--family", "navi21", "--json",
                               "s.json", "--csv", "s.csv", "--disasm", "isa"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const auto json = nlohmann::json::parse(read("s.json"));
  ASSERT_EQ(json["rows"].size(), 3u);  // render, gpu, library
  for (const auto& row : json["rows"]) {
    EXPECT_EQ(row["family"], "navi21");
    EXPECT_GT(row["statistics"]["Instructions"].get<double>(), 0);
    EXPECT_GT(row["per_sample"]["instructions"].get<double>(), 0);
  }
  EXPECT_EQ(splitLines(read("s.csv")).size(), 4u);
  for (const char* form : {"render", "gpu", "library"}) {
    const std::string isa = read("isa/" + std::string(kModified) + "." + form + ".navi21.s");
    EXPECT_TRUE(contains(isa, "s_endpgm")) << form;
    EXPECT_TRUE(contains(isa, "buffer_store")) << form;
  }
}

TEST_F(CliTest, StatsFamilyAllCompilesForEveryListedFamily) {
  const ProcessResult listed = run({"list", "families"});
  ASSERT_EQ(listed.exitStatus, 0) << describe(listed);
  std::vector<std::string> families;
  for (const std::string& line : splitLines(listed.out)) {
    if (line.rfind("  ", 0) == 0) families.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  ASSERT_GT(families.size(), 30u) << describe(listed);
  const ProcessResult r = run(
      {"stats", "--spec", kModified, "--family", "all", "--form", "library", "--json", "a.json"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const auto rows = nlohmann::json::parse(read("a.json"))["rows"];
  ASSERT_EQ(rows.size(), families.size());
  for (std::size_t i = 0; i < families.size(); ++i) EXPECT_EQ(rows[i]["family"], families[i]) << i;
}

TEST_F(CliTest, StatsSetsTheFamilyItselfOverTheEnvironment) {
  const ProcessResult forced =
      run({"stats", "--spec", kModified, "--family", "navi21", "--form", "gpu", "--json", "a.json"},
          {}, {"RADV_FORCE_FAMILY=vega10"});
  ASSERT_EQ(forced.exitStatus, 0) << describe(forced);
  const ProcessResult plain = run(
      {"stats", "--spec", kModified, "--family", "navi21", "--form", "gpu", "--json", "b.json"});
  ASSERT_EQ(plain.exitStatus, 0) << describe(plain);
  const auto a = nlohmann::json::parse(read("a.json"))["rows"][0];
  const auto b = nlohmann::json::parse(read("b.json"))["rows"][0];
  EXPECT_EQ(a["family"], "navi21");
  EXPECT_EQ(a["statistics"], b["statistics"]);
}

TEST_F(CliTest, StatsMeasuresACustomFunction) {
  write("f.glsl", "#version 450\nfloat wave(vec2 p) { return sin(p.x) * cos(p.y); }\n");
  const ProcessResult r =
      run({"stats", "--custom", "f.glsl", "--entry", "wave", "--dim", "2", "--spec",
           "d2-corner-mod61-quintic-compute", "--family", "gfx1100", "--form", "library"});
  ASSERT_EQ(r.exitStatus, 0) << describe(r);
  const std::vector<std::string> rows = tableRows(r);
  ASSERT_EQ(rows.size(), 2u) << describe(r);
  EXPECT_EQ(rows[1].rfind("custom:wave", 0), 0u) << describe(r);
}

TEST_F(CliTest, StatsCustomCompileErrorNamesTheFile) {
  write("bad.glsl", "float wave(vec2 p) { return nope; }\n");
  const ProcessResult r =
      run({"stats", "--custom", "bad.glsl", "--entry", "wave", "--dim", "2", "--family", "navi21"});
  EXPECT_EQ(r.exitStatus, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, "bad.glsl")) << describe(r);
  EXPECT_TRUE(r.out.empty()) << describe(r);
}

TEST_F(CliTest, StatsBadUsageIsOneLineAndWritesNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"--family", "navi31"}, {"--family 'navi31'", "gfx1100"}},
      {{"--form", "pixel"}, {"--form 'pixel'", "render, gpu, library"}},
      {{"--entry", "f"}, {"--entry", "--custom"}},
      {{"--spec", "d5-corner-mod61-quintic-compute"}, {"d5"}},
      {{"--json", "missing/s.json"}, {"--json", "missing"}},
      {{"--disasm", "missing/isa"}, {"--disasm", "missing"}},
      {{"--json", "s.csv"}, {"--json", "--csv"}},
  };
  for (const auto& [extra, parts] : cases) {
    std::vector<std::string> args{"stats", "--csv", "s.csv"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exitStatus, 2) << describe(r);
    expectOneErrorLine(r, parts);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_TRUE(workEntries().empty()) << describe(r);
  }
}

TEST_F(CliTest, RenderFormOptionPicksTheShaderAndRefusesOthers) {
  const ProcessResult runs = run({"render", "-o", "a.npy", "--size", "40x8", "--timings"});
  ASSERT_EQ(runs.exitStatus, 0) << describe(runs);
  EXPECT_TRUE(contains(runs.out, "render form runs")) << describe(runs);  // lavapipe: a CPU
  const ProcessResult gpu =
      run({"render", "-o", "b.npy", "--size", "40x8", "--render-form", "gpu", "--timings"});
  ASSERT_EQ(gpu.exitStatus, 0) << describe(gpu);
  EXPECT_TRUE(contains(gpu.out, "render form gpu")) << describe(gpu);
  Npy a, b;
  ASSERT_TRUE(parseNpy(read("a.npy"), a));
  ASSERT_TRUE(parseNpy(read("b.npy"), b));
  EXPECT_EQ(a.values, b.values);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", "-o", "c.npy", "--render-form", "pixels"},
        std::vector<std::string>{"bench", "--size", "16x16", "--render-form", "pixels"}}) {
    const ProcessResult bad = run(args);
    EXPECT_EQ(bad.exitStatus, 2) << describe(bad);
    expectOneErrorLine(bad, {"--render-form 'pixels'", "auto, runs, gpu"});
    EXPECT_TRUE(bad.out.empty()) << describe(bad);
  }
}

// emit's GPU form, by flag and by manifest key, says its layout in --json;
// bench records the form it rendered with.
TEST_F(CliTest, EmitAndBenchCarryTheRenderForm) {
  ASSERT_EQ(run({"emit", "--spec", kModified, "-o", "runs.comp", "--json", "runs.json"}).exitStatus,
            0);
  const ProcessResult gpu = run({"emit", "--spec", kModified, "--render-form", "gpu", "-o",
                                 "gpu.comp", "--json", "gpu.json"});
  ASSERT_EQ(gpu.exitStatus, 0) << describe(gpu);
  EXPECT_TRUE(contains(read("gpu.comp"), "--render-form gpu"));
  EXPECT_TRUE(contains(read("gpu.comp"), "#define NG_GPU_COLUMNS 16"));
  EXPECT_FALSE(contains(read("runs.comp"), "NG_GPU_COLUMNS"));
  const auto runsJson = nlohmann::json::parse(read("runs.json"));
  const auto gpuJson = nlohmann::json::parse(read("gpu.json"));
  EXPECT_FALSE(runsJson.contains("render_form"));
  EXPECT_EQ(gpuJson["render_form"], "gpu");
  EXPECT_EQ(gpuJson["row_stride"], "width * 1 floats");
  EXPECT_EQ(runsJson["row_stride"], "width rounded up to a multiple of 16 floats");
  write("m.json", R"({"outputs": [{"spec": "d3-corner-mod61-quintic-compute", "output": "m.comp",
                      "render_form": "gpu"}]})");
  ASSERT_EQ(run({"emit", "--manifest", "m.json"}).exitStatus, 0);
  EXPECT_EQ(read("m.comp"), read("gpu.comp"));
  const ProcessResult bad = run({"emit", "--spec", kModified, "--render-form", "auto"});
  EXPECT_EQ(bad.exitStatus, 2) << describe(bad);
  expectOneErrorLine(bad, {"--render-form 'auto'", "runs, gpu"});

  const ProcessResult bench = run({"bench", "--spec", kModified, "--size", "32x32", "--repeat", "1",
                                   "--render-form", "gpu", "--json", "b.json"});
  ASSERT_EQ(bench.exitStatus, 0) << describe(bench);
  EXPECT_EQ(nlohmann::json::parse(read("b.json"))["render_form"], "gpu");
  const ProcessResult automatic =
      run({"bench", "--spec", kModified, "--size", "32x32", "--repeat", "1", "--json", "a.json"});
  ASSERT_EQ(automatic.exitStatus, 0) << describe(automatic);
  EXPECT_EQ(nlohmann::json::parse(read("a.json"))["render_form"], "runs");  // lavapipe: a CPU
}

}  // namespace
}  // namespace noisegen::test
