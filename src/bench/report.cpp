#include "bench/report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace noisegen::bench {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

const char* backendName(Backend backend) { return backend == Backend::gpu ? "gpu" : "cpu"; }

std::string lpThreadsText(const Report& report) {
  return report.lpNumThreads ? std::to_string(*report.lpNumThreads) : std::string("unset");
}

}  // namespace

// Left-aligns column 0 and right-aligns the rest, two spaces apart.
std::string alignColumns(const std::vector<std::vector<std::string>>& lines) {
  std::vector<std::size_t> widths;
  for (const auto& line : lines) {
    widths.resize(std::max(widths.size(), line.size()), 0);
    for (std::size_t i = 0; i < line.size(); ++i) widths[i] = std::max(widths[i], line[i].size());
  }
  std::string out;
  for (const auto& line : lines) {
    std::string text;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const std::string pad(widths[i] - line[i].size(), ' ');
      if (i == 0) {
        text += line[i] + pad;
      } else {
        text += "  " + pad + line[i];
      }
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + '\n';
  }
  return out;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// Shortest text that reads back as the same double (JSON and CSV).
std::string exact(double value) {
  char text[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

Stats summarize(std::span<const double> values) {
  if (values.empty()) return {};
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return {median, sorted.front(), sorted.back()};
}

namespace {

Stats ratesOf(std::span<const double> milliseconds, double samples) {
  std::vector<double> rates;
  rates.reserve(milliseconds.size());
  for (double ms : milliseconds) rates.push_back(ms > 0 ? samples / (ms * 1e-3) : 0.0);
  return summarize(rates);
}

}  // namespace

void summarizeRow(Row& row, double samples) {
  row.timeMs = summarize(row.runMs);
  row.samplesPerSecond = ratesOf(row.runMs, samples);
  row.cpuMs = summarize(row.cpuRunMs);
  row.samplesPerCpuSecond = ratesOf(row.cpuRunMs, samples);
}

std::string formatTable(const Report& report) {
  std::string out;
  out += "noisegen " + report.noisegenVersion + " bench: " + std::to_string(report.width) + "x" +
         std::to_string(report.height) + " samples, warm-up " + std::to_string(report.warmup) +
         ", repeat " + std::to_string(report.repeat) +
         (report.interleave ? " (rows interleaved, a run of each per round)" : "") +
         (report.optimize ? ", SPIR-V optimized (-O)" : ", SPIR-V unoptimized") + ", render form " +
         report.renderForm + "\n";
  out += "device: " + report.deviceName + " (" + report.deviceType + "), driver " +
         report.driverName + ": " + report.driverInfo + ", Vulkan " + report.apiVersion + "\n";
  out += "host: " + std::to_string(report.hardwareThreads) + " hardware threads, LP_NUM_THREADS " +
         lpThreadsText(report) +
         (report.loadAverage ? ", load average " + fixed(*report.loadAverage, 2) : std::string()) +
         "\n\n";

  std::vector<std::vector<std::string>> lines;
  lines.push_back({"variant", "backend", "build ms", "pipeline ms", "time ms", "M samples/s", "min",
                   "max", "cpu ms", "M/cpu-s"});
  for (const Row& row : report.rows) {
    const bool gpu = row.backend == Backend::gpu;
    lines.push_back(
        {row.name,
         backendName(row.backend) + std::string(row.timer == "wall" && gpu ? " (wall)" : ""),
         gpu ? fixed(row.generateCompileMs, 1) : "-", gpu ? fixed(row.pipelineMs, 1) : "-",
         fixed(row.timeMs.median, 2), fixed(row.samplesPerSecond.median * 1e-6, 1),
         fixed(row.samplesPerSecond.min * 1e-6, 1), fixed(row.samplesPerSecond.max * 1e-6, 1),
         fixed(row.cpuMs.median, 2), fixed(row.samplesPerCpuSecond.median * 1e-6, 1)});
  }
  out += alignColumns(lines);
  out +=
      "\nbuild ms: generate + compile to SPIR-V; time ms: median per render (GPU: "
      "timestamp queries, CPU: wall clock); M samples/s: median, min, max over the repeats;\n"
      "cpu ms: median CPU time of this process per render (every thread; lavapipe's work), "
      "M/cpu-s: samples per CPU-second\n";
  return out;
}

std::string toJson(const Report& report) {
  nlohmann::ordered_json json;
  json["noisegen_version"] = report.noisegenVersion;
  json["device"] = {{"name", report.deviceName},
                    {"driver_name", report.driverName},
                    {"driver_info", report.driverInfo},
                    {"type", report.deviceType},
                    {"api_version", report.apiVersion}};
  nlohmann::ordered_json host;
  host["hardware_threads"] = report.hardwareThreads;
  host["lp_num_threads"] = report.lpNumThreads ? nlohmann::ordered_json(*report.lpNumThreads)
                                               : nlohmann::ordered_json(nullptr);
  host["load_average"] = report.loadAverage ? nlohmann::ordered_json(*report.loadAverage)
                                            : nlohmann::ordered_json(nullptr);
  json["host"] = host;
  json["size"] = {{"width", report.width}, {"height", report.height}};
  json["warmup"] = report.warmup;
  json["repeat"] = report.repeat;
  json["interleave"] = report.interleave;
  json["optimize"] = report.optimize;
  json["render_form"] = report.renderForm;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const Row& row : report.rows) {
    nlohmann::ordered_json entry;
    entry["name"] = row.name;
    entry["backend"] = backendName(row.backend);
    entry["dim"] = row.dim;
    entry["threads"] = row.threads;
    entry["timer"] = row.timer;
    entry["generate_compile_ms"] = row.generateCompileMs;
    entry["pipeline_ms"] = row.pipelineMs;
    entry["time_ms"] = {{"median", row.timeMs.median},
                        {"min", row.timeMs.min},
                        {"max", row.timeMs.max},
                        {"runs", row.runMs}};
    entry["samples_per_second"] = {{"median", row.samplesPerSecond.median},
                                   {"min", row.samplesPerSecond.min},
                                   {"max", row.samplesPerSecond.max}};
    entry["cpu_ms"] = {{"median", row.cpuMs.median},
                       {"min", row.cpuMs.min},
                       {"max", row.cpuMs.max},
                       {"runs", row.cpuRunMs}};
    entry["samples_per_cpu_second"] = {{"median", row.samplesPerCpuSecond.median},
                                       {"min", row.samplesPerCpuSecond.min},
                                       {"max", row.samplesPerCpuSecond.max}};
    entry["checksum"] =
        row.checksum ? nlohmann::ordered_json(*row.checksum) : nlohmann::ordered_json(nullptr);
    rows.push_back(std::move(entry));
  }
  json["rows"] = std::move(rows);
  return json.dump(2) + "\n";
}

std::string toCsv(const Report& report) {
  std::string out =
      "noisegen_version,device,driver_name,driver_info,api_version,hardware_threads,"
      "lp_num_threads,load_average,width,height,warmup,repeat,optimize,name,backend,dim,threads,"
      "timer,"
      "generate_compile_ms,pipeline_ms,time_ms_median,time_ms_min,time_ms_max,"
      "samples_per_second_median,samples_per_second_min,samples_per_second_max,checksum,"
      "cpu_ms_median,samples_per_cpu_second_median,render_form,interleave\n";
  const std::string machine =
      csvField(report.noisegenVersion) + "," + csvField(report.deviceName) + "," +
      csvField(report.driverName) + "," + csvField(report.driverInfo) + "," +
      csvField(report.apiVersion) + "," + std::to_string(report.hardwareThreads) + "," +
      (report.lpNumThreads ? std::to_string(*report.lpNumThreads) : std::string()) + "," +
      (report.loadAverage ? exact(*report.loadAverage) : std::string()) + "," +
      std::to_string(report.width) + "," + std::to_string(report.height) + "," +
      std::to_string(report.warmup) + "," + std::to_string(report.repeat) + "," +
      (report.optimize ? "1" : "0");
  for (const Row& row : report.rows) {
    out += machine + "," + csvField(row.name) + "," + backendName(row.backend) + "," +
           std::to_string(row.dim) + "," + std::to_string(row.threads) + "," + row.timer + "," +
           exact(row.generateCompileMs) + "," + exact(row.pipelineMs) + "," +
           exact(row.timeMs.median) + "," + exact(row.timeMs.min) + "," + exact(row.timeMs.max) +
           "," + exact(row.samplesPerSecond.median) + "," + exact(row.samplesPerSecond.min) + "," +
           exact(row.samplesPerSecond.max) + "," + (row.checksum ? exact(*row.checksum) : "") +
           "," + exact(row.cpuMs.median) + "," + exact(row.samplesPerCpuSecond.median) + "," +
           report.renderForm + "," + (report.interleave ? "1" : "0") + "\n";
  }
  return out;
}

}  // namespace noisegen::bench
