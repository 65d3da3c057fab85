// noisegen stats without a device: the disassembly counts (instructions by
// loop depth, memory reads by kind), the forms' shaders and layouts, and the
// table/JSON/CSV reports of a made-up result.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gen/split_glsl.h"
#include "stats/collect.h"
#include "stats/isa.h"
#include "stats/report.h"
#include "stats/shaders.h"
#include "variant/registry.h"

namespace noisegen::stats {
namespace {

// RADV's layout: labels on their own lines, instructions indented, encodings
// after ';'. Loop BB1 (a VMEM read each pass) holds loop BB2.
constexpr const char* kDisassembly =
    "BB0:\n"
    "\ts_load_dwordx4 s[0:3], s[0:1], 0x0        ; f4080000 fa000000\n"
    "\tv_mov_b32_e32 v0, 0                       ; 7e000280\n"
    "BB1:\n"
    "\timage_sample v[0:1], v2, s[4:11], s[12:15] dmask:0x3 ; f0800300\n"
    "\tbuffer_load_dword v3, v0, s[0:3], 0 offen ; e0301000\n"
    "BB2:\n"
    "\tv_add_f32_e32 v1, v1, v3                  ; 06020701\n"
    "\ts_cbranch_scc1 BB2                        ; bf85fffe\n"
    "\ts_cbranch_execnz BB1                      ; bf89fffa\n"
    "\tglobal_store_dword v[0:1], v1, off        ; dc700000\n"
    "\ts_cbranch_execz BB9                       ; bf880001\n"
    "BB9:\n"
    "\ts_endpgm                                  ; bf810000\n";

TEST(Isa, CountsInstructionsByLoopDepth) {
  const IsaCounts counts = countIsa(kDisassembly);
  EXPECT_EQ(counts.byLoopDepth[0].instructions, 5);  // s_load, v_mov, store, execz, endpgm
  EXPECT_EQ(counts.byLoopDepth[1].instructions, 3);  // the two reads and the outer branch
  EXPECT_EQ(counts.byLoopDepth[2].instructions, 2);  // the add and the inner branch
  EXPECT_EQ(counts.total().instructions, 10);
}

TEST(Isa, ClassifiesMemoryInstructions) {
  const IsaTally total = countIsa(kDisassembly).total();
  EXPECT_EQ(total.vmemLoads, 2);
  EXPECT_EQ(total.imageSamples, 1);
  EXPECT_EQ(total.bufferLoads, 1);
  EXPECT_EQ(total.vmemStores, 1);
  EXPECT_EQ(total.scalarLoads, 1);
  EXPECT_EQ(total.scratchLoads, 0);
}

TEST(Isa, ExecutedCountsWeighLoopsByTheirPasses) {
  const IsaTally executed = countIsa(kDisassembly).executed({3.0, 12.0});
  EXPECT_EQ(executed.instructions, 5 + 3 * 3 + 2 * 12);
  EXPECT_EQ(executed.vmemLoads, 2 * 3);
  EXPECT_EQ(executed.vmemStores, 1);
}

TEST(Isa, ForwardBranchesAndCommentsAreNoLoops) {
  const IsaCounts counts = countIsa("; a comment\nBB0:\n\ts_cbranch_execz BB3\n\tv_nop\nBB3:\n");
  EXPECT_EQ(counts.byLoopDepth[0].instructions, 2);
  EXPECT_EQ(counts.byLoopDepth[1].instructions, 0);
}

TEST(StatsForms, NamesRoundTrip) {
  for (const FormInfo& form : forms()) {
    EXPECT_EQ(findForm(form.name), form.value);
    EXPECT_EQ(info(form.value).name, form.name);
  }
  EXPECT_FALSE(findForm("pixel"));
  EXPECT_EQ(joinedFormNames(), "render, gpu, library");
}

TEST(StatsShaders, LayoutsDeclareEveryLookupTexture) {
  for (const Variant& variant : allVariants()) {
    for (const FormInfo& form : forms()) {
      auto shader = variantShader(variant, form.value);
      ASSERT_TRUE(shader) << canonicalName(variant) << ": " << shader.error().message;
      const auto& bindings = shader->layout.bindings;
      ASSERT_GE(bindings.size(), 2u);
      EXPECT_EQ(bindings[0], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
      EXPECT_EQ(bindings[1], VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
      EXPECT_EQ(bindings.size() - 2, lookupTextureNames(variant, TableLayout::gems).size())
          << canonicalName(variant);
      EXPECT_NE(shader->glsl.find("void main()"), std::string::npos);
    }
  }
}

TEST(StatsShaders, SamplesPerInvocationFollowTheForm) {
  const Variant modified;
  EXPECT_EQ(variantShader(modified, Form::render)->samplesPerInvocation, kColumnsPerInvocation);
  EXPECT_EQ(variantShader(modified, Form::gpu)->samplesPerInvocation, kGpuColumnsPerInvocation);
  EXPECT_EQ(variantShader(modified, Form::library)->samplesPerInvocation, 1);
  // On render's default plane a run lies in one cell: the cell loop runs
  // once, the pixel loop once per pixel.
  const auto render = variantShader(modified, Form::render)->loopPasses;
  EXPECT_EQ(render[0], 1.0);
  EXPECT_EQ(render[1], double(kColumnsPerInvocation));
  // Shaped gradient noise renders runs too (render_shaped_runs.comp); the GPU
  // form and other families' shaped shaders a pixel per invocation.
  Variant shaped;
  shaped.shaping.fractal = Fractal::fbm;
  EXPECT_EQ(variantShader(shaped, Form::render)->samplesPerInvocation, kColumnsPerInvocation);
  EXPECT_EQ(variantShader(shaped, Form::gpu)->samplesPerInvocation, 1);
  Variant value = shaped;
  value.family = Family::value;
  value.gradient = kUnusedGradient;
  EXPECT_EQ(variantShader(value, Form::render)->samplesPerInvocation, 1);
}

TEST(StatsShaders, CustomFunctionsAreCheckedAndWrapped) {
  bench::CustomFunction function{"float f(vec2 p) { return p.x; }\n", "f.glsl", "f", 2};
  for (const FormInfo& form : forms()) {
    auto shader = customShader(function, form.value);
    ASSERT_TRUE(shader) << shader.error().message;
    EXPECT_NE(shader->glsl.find("#line 1 \"f.glsl\""), std::string::npos);
    EXPECT_NE(shader->glsl.find("f(p.xy)"), std::string::npos) << shader->glsl;
  }
  function.entry = "main";
  const auto bad = customShader(function, Form::library);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::usage);
}

StatsReport sampleReport() {
  StatsReport report;
  report.noisegenVersion = "9.9.9";
  report.driverName = "radv";
  report.driverInfo = "Mesa 22.3.6";
  StatsRow row;
  row.name = "d3-corner-mod61-quintic-compute";
  row.family = "navi21";
  row.architecture = "RDNA 2";
  row.form = Form::render;
  row.mainName = "templates/main/render.comp";
  row.samplesPerInvocation = 16;
  row.loopPasses = {1.0, 16.0};
  row.subgroupSize = 64;
  row.figures = {{"VGPRs", "", 56}, {"Instructions", "", 445}, {"Inverse Throughput", "", 8000}};
  row.isa = countIsa(kDisassembly);
  report.rows.push_back(row);
  row.name = "custom:cnoise, \"quoted\"";
  row.form = Form::library;
  row.samplesPerInvocation = 1;
  report.rows.push_back(row);
  return report;
}

TEST(StatsReport, TableSaysTheseAreNotTimings) {
  const std::string table = formatTable(sampleReport());
  EXPECT_NE(table.find("not timings"), std::string::npos);
  EXPECT_NE(table.find("Mesa 22.3.6"), std::string::npos);
  EXPECT_NE(table.find("d3-corner-mod61-quintic-compute  navi21"), std::string::npos) << table;
  // 8000 busy cycles per wave for 16 samples.
  EXPECT_NE(table.find("500.0"), std::string::npos) << table;
}

TEST(StatsReport, JsonCarriesTheDriversFiguresAndPerSampleCounts) {
  const auto json = nlohmann::json::parse(toJson(sampleReport()));
  ASSERT_EQ(json["rows"].size(), 2u);
  const auto& row = json["rows"][0];
  EXPECT_EQ(row["statistics"]["VGPRs"], 56);
  EXPECT_EQ(row["form"], "render");
  EXPECT_EQ(row["isa"]["vmem_loads"], 2);
  // (5 + 3 * 1 + 2 * 16) / 16 executed instructions per sample.
  EXPECT_DOUBLE_EQ(row["per_sample"]["instructions"].get<double>(), 40.0 / 16.0);
  EXPECT_DOUBLE_EQ(row["per_sample"]["inverse_throughput"].get<double>(), 500.0);
  EXPECT_EQ(json["rows"][1]["name"], "custom:cnoise, \"quoted\"");
}

TEST(StatsReport, CsvLinesHaveTheHeadersColumns) {
  const std::string csv = toCsv(sampleReport());
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  const auto fields = [](const std::string& line) {
    std::size_t count = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++count;
    }
    return count;
  };
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) EXPECT_EQ(fields(line), fields(header));
  EXPECT_EQ(lines, 2);
  EXPECT_NE(header.find("inverse_throughput,"), std::string::npos);
  EXPECT_NE(csv.find("\"custom:cnoise, \"\"quoted\"\"\""), std::string::npos);
}

TEST(StatsReport, DisassemblyFileNamesAreFileSafe) {
  const StatsReport report = sampleReport();
  EXPECT_EQ(disassemblyFileName(report.rows[0]), "d3-corner-mod61-quintic-compute.render.navi21.s");
  StatsRow custom = report.rows[0];
  custom.name = "custom:cnoise";
  EXPECT_EQ(disassemblyFileName(custom), "custom-cnoise.render.navi21.s");
}

}  // namespace
}  // namespace noisegen::stats
