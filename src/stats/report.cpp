#include "stats/report.h"

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "bench/report.h"
#include "io/atomic_file.h"

namespace noisegen::stats {
namespace {

// The statistics RADV (Mesa 22.3) reports for a compute pipeline, in its
// order: the CSV's columns.
constexpr std::array<std::string_view, 19> kRadvStatistics = {"Driver pipeline hash",
                                                              "SGPRs",
                                                              "VGPRs",
                                                              "Spilled SGPRs",
                                                              "Spilled VGPRs",
                                                              "Code size",
                                                              "LDS size",
                                                              "Scratch size",
                                                              "Subgroups per SIMD",
                                                              "Hash",
                                                              "Instructions",
                                                              "Copies",
                                                              "Branches",
                                                              "Latency",
                                                              "Inverse Throughput",
                                                              "VMEM Clause",
                                                              "SMEM Clause",
                                                              "Pre-Sched SGPRs",
                                                              "Pre-Sched VGPRs"};

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string whole(double value) { return fixed(value, 0); }

std::string snakeCase(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (c == ' ' || c == '-') {
      out += '_';
    } else {
      out += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
  }
  return out;
}

nlohmann::ordered_json tallyJson(const IsaTally& tally) {
  return {{"instructions", tally.instructions},  {"vmem_loads", tally.vmemLoads},
          {"image_samples", tally.imageSamples}, {"buffer_loads", tally.bufferLoads},
          {"scratch_loads", tally.scratchLoads}, {"vmem_stores", tally.vmemStores},
          {"scalar_loads", tally.scalarLoads},   {"slow_alu", tally.slowAlu}};
}

std::string tallyCsv(const IsaTally& tally) {
  return bench::exact(tally.instructions) + "," + bench::exact(tally.vmemLoads) + "," +
         bench::exact(tally.imageSamples) + "," + bench::exact(tally.bufferLoads) + "," +
         bench::exact(tally.scratchLoads) + "," + bench::exact(tally.vmemStores) + "," +
         bench::exact(tally.scalarLoads) + "," + bench::exact(tally.slowAlu);
}

// The CSV columns of an IsaTally, each with `suffix`.
std::string tallyColumns(const std::string& prefix, const std::string& suffix) {
  std::string out;
  for (const char* name : {"instructions", "vmem_loads", "image_samples", "buffer_loads",
                           "scratch_loads", "vmem_stores", "scalar_loads", "slow_alu"})
    out += "," + prefix + name + suffix;
  return out;
}

}  // namespace

std::string formatTable(const StatsReport& report) {
  std::string out = "noisegen " + report.noisegenVersion + " stats: AMD compiler statistics (" +
                    report.driverName + ", " + report.driverInfo +
                    ", ACO) on RADV's null hardware" +
                    (report.optimize ? ", SPIR-V optimized (-O)" : ", SPIR-V unoptimized") + "\n";
  out +=
      "compiler statistics, not timings: nothing ran; figures per sample divide the shader's "
      "by the samples one invocation computes\n\n";
  std::vector<std::vector<std::string>> lines;
  lines.push_back({"variant", "family", "form", "samples", "instr", "executed/sample",
                   "slow/sample", "vmem reads/sample", "VGPRs", "waves/SIMD", "latency/sample",
                   "inv throughput/sample", "spills"});
  for (const StatsRow& row : report.rows) {
    const double spills = row.figure(kSpilledVgprs) + row.figure(kSpilledSgprs);
    const IsaTally executed = row.executedPerSample();
    lines.push_back({row.name, row.family, std::string(info(row.form).name),
                     std::to_string(row.samplesPerInvocation), whole(row.figure(kInstructions)),
                     fixed(executed.instructions, 1), fixed(executed.slowAlu, 1),
                     fixed(executed.vmemLoads, 2), whole(row.figure(kVgprs)),
                     whole(row.figure(kSubgroupsPerSimd)), fixed(row.perSample(kLatency), 1),
                     fixed(row.perSample(kInverseThroughput), 1), whole(spills)});
  }
  out += bench::alignColumns(lines);
  out +=
      "\nsamples: samples one invocation computes; instr: the driver's instruction count of the "
      "shader, each instruction once;\nexecuted: instructions one invocation issues, loops "
      "counted as often as they run on render's default plane (other loops: 8 passes, ACO's "
      "assumption);\nslow: of those, quarter-rate or slower ALU instructions (32-bit integer "
      "multiplies, transcendentals, doubles); vmem reads: texture samples and buffer loads;\n"
      "waves/SIMD: subgroups per SIMD (occupancy); latency, inv throughput: ACO's estimates in "
      "cycles (issue plus stall; busy cycles per 64 invocations), which assume 8 passes of "
      "every loop\n";
  return out;
}

std::string toJson(const StatsReport& report) {
  using Json = nlohmann::ordered_json;
  Json json;
  json["noisegen_version"] = report.noisegenVersion;
  json["driver"] = {{"name", report.driverName}, {"info", report.driverInfo}};
  json["optimize"] = report.optimize;
  json["note"] = "compiler statistics of pipelines on RADV's null hardware, not timings";
  Json rows = Json::array();
  for (const StatsRow& row : report.rows) {
    Json entry;
    entry["name"] = row.name;
    entry["family"] = row.family;
    entry["architecture"] = row.architecture;
    entry["form"] = info(row.form).name;
    entry["main"] = row.mainName;
    entry["samples_per_invocation"] = row.samplesPerInvocation;
    entry["subgroup_size"] = row.subgroupSize;
    Json statistics = Json::object();
    for (const vk::ExecutableStatistic& figure : row.figures)
      statistics[figure.name] = figure.value;
    entry["statistics"] = std::move(statistics);
    entry["loop_passes"] = row.loopPasses;
    entry["isa"] = tallyJson(row.isa.total());
    const IsaTally executed = row.executedPerSample();
    Json perSample = tallyJson(executed);
    perSample["latency"] = row.perSample(kLatency);
    perSample["inverse_throughput"] = row.perSample(kInverseThroughput);
    entry["per_sample"] = std::move(perSample);
    rows.push_back(std::move(entry));
  }
  json["rows"] = std::move(rows);
  return json.dump(2) + "\n";
}

std::string toCsv(const StatsReport& report) {
  std::string out =
      "noisegen_version,driver_name,driver_info,optimize,name,family,architecture,form,main,"
      "samples_per_invocation,subgroup_size";
  for (std::string_view name : kRadvStatistics) out += "," + snakeCase(name);
  out += ",loop_passes_1,loop_passes_2" + tallyColumns("isa_", "") +
         tallyColumns("", "_per_sample") + ",latency_per_sample,inverse_throughput_per_sample\n";
  const std::string machine =
      bench::csvField(report.noisegenVersion) + "," + bench::csvField(report.driverName) + "," +
      bench::csvField(report.driverInfo) + "," + (report.optimize ? "1" : "0");
  for (const StatsRow& row : report.rows) {
    out += machine + "," + bench::csvField(row.name) + "," + row.family + "," +
           bench::csvField(row.architecture) + "," + std::string(info(row.form).name) + "," +
           bench::csvField(row.mainName) + "," + std::to_string(row.samplesPerInvocation) + "," +
           std::to_string(row.subgroupSize);
    for (std::string_view name : kRadvStatistics) {
      bool found = false;
      for (const vk::ExecutableStatistic& figure : row.figures) found |= figure.name == name;
      out += "," + (found ? bench::exact(row.figure(name)) : std::string());
    }
    out += "," + bench::exact(row.loopPasses[0]) + "," + bench::exact(row.loopPasses[1]) + "," +
           tallyCsv(row.isa.total()) + "," + tallyCsv(row.executedPerSample()) + "," +
           bench::exact(row.perSample(kLatency)) + "," +
           bench::exact(row.perSample(kInverseThroughput)) + "\n";
  }
  return out;
}

std::string disassemblyFileName(const StatsRow& row) {
  std::string name = row.name;
  if (name.rfind("custom:", 0) == 0) name.replace(0, 7, "custom-");
  return name + "." + std::string(info(row.form).name) + "." + row.family + ".s";
}

Status writeDisassembly(const StatsReport& report, const std::filesystem::path& folder) {
  for (const StatsRow& row : report.rows) {
    const std::string text = "; noisegen " + report.noisegenVersion + " stats: " + row.name +
                             ", form " + std::string(info(row.form).name) + ", " + row.family +
                             " (" + row.architecture + "), " + report.driverInfo + "\n" +
                             row.disassembly;
    NG_TRY(io::writeFileAtomically(folder / disassemblyFileName(row), text));
  }
  return okStatus();
}

}  // namespace noisegen::stats
