// noisegen stats on RADV's null hardware (no GPU needed: Mesa's RADV driver
// compiles for a named AMD family): statistics for every registry variant,
// the texture reads of the splits against what their bake sidecar states,
// loops found where render.comp has them, the family actually changing
// between contexts of one process, and RADV_FORCE_FAMILY put back afterwards.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "run/bake.h"
#include "stats/collect.h"
#include "variant/registry.h"
#include "vk/null_device.h"

namespace noisegen::stats {
namespace {

constexpr const char* kFamily = "navi21";

StatsReport collect(std::vector<Variant> variants, std::vector<Form> forms,
                    std::vector<std::string> families = {kFamily}) {
  StatsRequest request;
  request.variants = std::move(variants);
  request.forms = std::move(forms);
  request.families = std::move(families);
  auto report = collectStatistics(request);
  if (!report) {
    ADD_FAILURE() << report.error().message;
    return {};
  }
  return std::move(*report);
}

const StatsRow* findRow(const StatsReport& report, const std::string& name, Form form,
                        const std::string& family = kFamily) {
  for (const StatsRow& row : report.rows) {
    if (row.name == name && row.form == form && row.family == family) return &row;
  }
  ADD_FAILURE() << "no row " << name << " " << info(form).name << " " << family;
  return nullptr;
}

class EveryVariant : public ::testing::TestWithParam<int> {};

// Every registry variant of one dimension, alternately in the GPU render form
// and the library form: the driver's figures are there and plausible, and
// what the disassembly reads matches what the variant is meant to read.
TEST_P(EveryVariant, HasStatisticsOnOneFamily) {
  std::vector<Variant> variants[2];
  for (const Variant& variant : allVariants()) {
    if (variant.dim == GetParam())
      variants[variants[0].size() > variants[1].size()].push_back(variant);
  }
  StatsReport report = collect(variants[0], {Form::gpu});
  const StatsReport library = collect(variants[1], {Form::library});
  report.rows.insert(report.rows.end(), library.rows.begin(), library.rows.end());
  ASSERT_EQ(report.rows.size(), variants[0].size() + variants[1].size());
  EXPECT_EQ(report.driverName, "radv");
  for (const StatsRow& row : report.rows) {
    const std::string where = row.name + " " + std::string(info(row.form).name);
    EXPECT_GT(row.figure(kInstructions), 10) << where;
    EXPECT_GT(row.figure(kVgprs), 0) << where;
    EXPECT_GE(row.figure(kSubgroupsPerSimd), 1) << where;
    EXPECT_GT(row.figure(kInverseThroughput), 0) << where;
    EXPECT_GT(row.figure(kLatency), 0) << where;
    const IsaTally executed = row.executedPerSample();
    EXPECT_GT(executed.instructions, 0) << where;
    EXPECT_GE(row.isa.total().vmemStores, 1) << where;
    const Variant variant = *parseVariant(row.name);
    if (variant.split == Split::compute && !usesTables(variant)) {
      EXPECT_EQ(executed.vmemLoads, 0) << where << ": a computed hash reads no memory";
    }
    const bool filtered = variant.split == Split::texture || variant.split == Split::factorized;
    EXPECT_EQ(executed.imageSamples > 0, filtered) << where;
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, EveryVariant, ::testing::Values(1, 2, 3, 4));

// What `noisegen bake` writes beside a split's textures, and docs/splits.md's
// table: texture reads per evaluation.
int statedReads(const Variant& variant) {
  const auto sidecar = nlohmann::json::parse(bakeSidecar(variant, SplitOptions{}, {}));
  return sidecar["texture_reads_per_evaluation"].get<int>();
}

TEST(SplitReads, FilteredSplitsSampleWhatTheSidecarStatesPerSample) {
  std::vector<Variant> variants;
  for (const Variant& variant : allVariants()) {
    // The fade changes no read.
    if ((variant.split == Split::texture || variant.split == Split::factorized) &&
        variant.fade == Fade::quintic)
      variants.push_back(variant);
  }
  ASSERT_FALSE(variants.empty());
  const StatsReport report = collect(variants, {Form::render, Form::gpu, Form::library});
  for (const StatsRow& row : report.rows) {
    const Variant variant = *parseVariant(row.name);
    const IsaTally executed = row.executedPerSample();
    EXPECT_EQ(executed.imageSamples, statedReads(variant))
        << row.name << " " << info(row.form).name;
    EXPECT_EQ(executed.vmemLoads, executed.imageSamples) << row.name;
  }
  // The figures: 2 reads for 3D factorized noise, 4 for 4D.
  Variant factorized;
  factorized.split = Split::factorized;
  EXPECT_EQ(statedReads(factorized), 2);
  factorized.dim = 4;
  EXPECT_EQ(statedReads(factorized), 4);
}

TEST(SplitReads, TableSplitFetchesTheStatedDistinctTexelsPerEvaluation) {
  std::vector<Variant> variants;
  for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
    Variant variant =
        variantFromPreset(**findNamed(presets(), "improved", "preset", "preset"), dim);
    variant.split = Split::table;
    variants.push_back(variant);
  }
  const StatsReport report = collect(variants, {Form::library});
  for (const StatsRow& row : report.rows) {
    // The library form evaluates once per invocation; the compiler merges
    // the corners' repeated perm2d fetches (docs/splits.md counts them once).
    EXPECT_EQ(row.executedPerSample().vmemLoads, statedReads(*parseVariant(row.name))) << row.name;
    EXPECT_EQ(row.executedPerSample().imageSamples, 0) << "texelFetch, not filtered";
  }
}

// render.comp's runs: one loop over the cells a run touches, each pass
// evaluating the run's pixels as vec4s (no pixel loop inside it).
TEST(StatsLoops, RenderRunsHaveOneCellLoopAndNoPixelLoop) {
  const StatsReport report = collect({Variant{}}, {Form::render, Form::gpu, Form::library});
  const StatsRow* render = findRow(report, "d3-corner-mod61-quintic-compute", Form::render);
  const StatsRow* library = findRow(report, "d3-corner-mod61-quintic-compute", Form::library);
  ASSERT_TRUE(render && library);
  EXPECT_GT(render->isa.byLoopDepth[1].instructions, 0);
  EXPECT_EQ(render->isa.byLoopDepth[2].instructions, 0);
  EXPECT_EQ(library->isa.byLoopDepth[1].instructions, 0);
  // Sharing a cell's hashes over a run: far fewer instructions per sample
  // than evaluating the noise once per sample.
  EXPECT_LT(render->executedPerSample().instructions,
            library->executedPerSample().instructions / 2);
}

// Issue 16, item 3: the seed's variant is cheap where it was meant to run.
// The bounds are webgl-noise's classic 3D noise (cnoise of
// classicnoise3D.glsl, ashima/webgl-noise 6abed1e) in the same library
// harness on Mesa 22.3.6, measured with `noisegen stats --custom` and
// recorded in docs/gpu-cost.md (its code is not part of noisegen). d3
// modified must stay at or below it: instructions, ACO's inverse throughput,
// no vector memory reads, and no quarter-rate ALU (the integer divisions by
// 61 that mod61's chain once had).
TEST(ModifiedCost, D3LibraryStaysAtOrBelowWebglNoiseClassic3D) {
  struct Bound {
    const char* family;
    double instructions;
    double inverseThroughput;
  };
  const Bound bounds[] = {{"vega10", 400, 1552}, {"navi21", 372, 720}, {"gfx1100", 373, 722}};
  const StatsReport report = collect({Variant{}}, {Form::library}, {"vega10", "navi21", "gfx1100"});
  for (const Bound& bound : bounds) {
    const StatsRow* row =
        findRow(report, "d3-corner-mod61-quintic-compute", Form::library, bound.family);
    ASSERT_TRUE(row);
    EXPECT_LE(row->figure(kInstructions), bound.instructions) << bound.family;
    EXPECT_LE(row->figure(kInverseThroughput), bound.inverseThroughput) << bound.family;
    EXPECT_EQ(row->executedPerSample().vmemLoads, 0) << bound.family;
    EXPECT_EQ(row->executedPerSample().slowAlu, 0) << bound.family;
  }
}

TEST(NullDevice, EachContextCompilesForItsOwnFamily) {
  const StatsReport report = collect({Variant{}}, {Form::library}, {"vega10", "navi21", "gfx1100"});
  ASSERT_EQ(report.rows.size(), 3u);
  const StatsRow* gcn = findRow(report, "d3-corner-mod61-quintic-compute", Form::library, "vega10");
  const StatsRow* rdna =
      findRow(report, "d3-corner-mod61-quintic-compute", Form::library, "navi21");
  ASSERT_TRUE(gcn && rdna);
  EXPECT_EQ(gcn->architecture, "GCN 5");
  EXPECT_EQ(rdna->architecture, "RDNA 2");
  // RDNA reports its fixed 128 SGPRs; GCN the ones the shader uses.
  EXPECT_NE(gcn->figure(kSgprs), rdna->figure(kSgprs));
}

TEST(NullDevice, UnknownFamilyIsUsageErrorAndLeavesTheEnvironment) {
  ::unsetenv("RADV_FORCE_FAMILY");
  // RADV 22.3 aborts on a name it does not know: noisegen must refuse it first.
  auto context = vk::createNullDeviceContext("navi31");
  ASSERT_FALSE(context);
  EXPECT_EQ(context.error().kind, ErrorKind::usage);
  EXPECT_NE(context.error().message.find("--family 'navi31'"), std::string::npos);
  EXPECT_NE(context.error().message.find("gfx1100"), std::string::npos);
  EXPECT_EQ(std::getenv("RADV_FORCE_FAMILY"), nullptr);
}

TEST(NullDevice, RestoresTheCallersForceFamily) {
  ::setenv("RADV_FORCE_FAMILY", "tahiti", 1);
  {
    auto context = vk::createNullDeviceContext("NAVI21");
    ASSERT_TRUE(context) << context.error().message;
    EXPECT_EQ((*context)->info().name, "Null hardware (RADV NAVI21)");
    EXPECT_TRUE((*context)->info().isNullHardware);
    EXPECT_TRUE((*context)->pipelineStatisticsEnabled());
  }
  ASSERT_NE(std::getenv("RADV_FORCE_FAMILY"), nullptr);
  EXPECT_STREQ(std::getenv("RADV_FORCE_FAMILY"), "tahiti");
  ::unsetenv("RADV_FORCE_FAMILY");
  {
    auto context = vk::createNullDeviceContext("gfx1100");
    ASSERT_TRUE(context) << context.error().message;
  }
  EXPECT_EQ(std::getenv("RADV_FORCE_FAMILY"), nullptr);
}

TEST(NullDevice, FamiliesAreListedOnce) {
  std::set<std::string_view> names;
  for (const vk::GpuFamily& family : vk::nullDeviceFamilies()) {
    EXPECT_TRUE(names.insert(family.name).second) << family.name;
    EXPECT_EQ(vk::findNullDeviceFamily(family.name), &family);
  }
  for (std::string_view name : kDefaultFamilies) EXPECT_TRUE(vk::findNullDeviceFamily(name));
  EXPECT_EQ(vk::findNullDeviceFamily("navi31"), nullptr);
}

}  // namespace
}  // namespace noisegen::stats
