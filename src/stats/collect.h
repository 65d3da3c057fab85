// `noisegen stats` as a library: for each GPU family, each variant (and
// custom function) and each form, compile the pipeline on RADV's null
// hardware of that family and collect what AMD's compiler (ACO) reports about
// it, plus what the disassembly shows (stats/isa.h). These are compiler
// statistics, not timings: nothing runs (docs/gpu-cost.md).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/gpu_bench.h"
#include "compile/compile.h"
#include "stats/isa.h"
#include "stats/shaders.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/pipeline_stats.h"

namespace noisegen::stats {

// The default families: a GCN, an RDNA 2 and an RDNA 3 GPU.
inline constexpr std::array<std::string_view, 3> kDefaultFamilies = {"vega10", "navi21", "gfx1100"};

struct StatsRequest {
  std::vector<Variant> variants;
  std::optional<bench::CustomFunction> custom;
  std::vector<Form> forms;            // empty: every form
  std::vector<std::string> families;  // empty: kDefaultFamilies
  CompileOptions compile;
  TableLayout tableLayout = TableLayout::gems;
  bool keepDisassembly = false;  // StatsRow::disassembly
  // Called before each pipeline: rows done, rows in all, what comes next.
  std::function<void(int done, int total, const std::string& what)> progress;
};

struct StatsRow {
  std::string name;  // canonical variant name or "custom:ENTRY"
  std::string family;
  std::string architecture;  // "GCN 5", "RDNA 2", ...
  Form form = Form::render;
  std::string mainName;  // the main template or harness
  int samplesPerInvocation = 1;
  std::array<double, 2> loopPasses{};            // StatsShader::loopPasses
  std::uint32_t subgroupSize = 0;                // wave32 or wave64
  std::vector<vk::ExecutableStatistic> figures;  // as the driver names them
  IsaCounts isa;
  std::string disassembly;  // when the request keeps it

  // The driver's figure called `name`, 0 when it reports none.
  double figure(std::string_view name) const;
  // figure(name) / samplesPerInvocation.
  double perSample(std::string_view name) const;
  // What one invocation executes, per sample: the disassembly's counts with
  // the code at each loop depth counted loopPasses times. (The driver's
  // "Instructions" counts each instruction once, however often its loop runs.)
  IsaTally executedPerSample() const;
};

struct StatsReport {
  std::string noisegenVersion;
  std::string driverName;  // "radv"
  std::string driverInfo;  // "Mesa 22.3.6"
  bool optimize = false;
  std::vector<StatsRow> rows;  // families outer, then variants (custom last), then forms
};

// The driver's statistic names that every report shows.
inline constexpr std::string_view kInstructions = "Instructions";
inline constexpr std::string_view kVgprs = "VGPRs";
inline constexpr std::string_view kSgprs = "SGPRs";
inline constexpr std::string_view kSubgroupsPerSimd = "Subgroups per SIMD";
inline constexpr std::string_view kLatency = "Latency";
inline constexpr std::string_view kInverseThroughput = "Inverse Throughput";
inline constexpr std::string_view kSpilledVgprs = "Spilled VGPRs";
inline constexpr std::string_view kSpilledSgprs = "Spilled SGPRs";
inline constexpr std::string_view kScratchSize = "Scratch size";

Result<StatsReport> collectStatistics(const StatsRequest& request);

}  // namespace noisegen::stats
