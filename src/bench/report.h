// What `noisegen bench` measured, and the three ways it is written out: an
// aligned table for people, JSON for scripts (bench/plot.py), CSV for
// spreadsheets. Every format carries the machine it was measured on.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace noisegen::bench {

struct Stats {
  double median = 0;
  double min = 0;
  double max = 0;
};

// Median (mean of the middle two for an even count), min and max; all 0 for
// an empty list.
Stats summarize(std::span<const double> values);

enum class Backend { gpu, cpu };

// One line of the table: a registry variant, a custom GLSL function or a CPU peer.
struct Row {
  std::string name;  // canonical name, "custom:NAME" or "cpu:stb_perlin (1 thread)"
  Backend backend = Backend::gpu;
  int dim = 3;
  int threads = 0;  // CPU rows: worker threads; GPU rows: 0
  // GPU rows: template assembly plus glslang, and shader module plus pipeline
  // creation (lavapipe compiles the pipeline's code at the first dispatch,
  // which the warm-up absorbs).
  double generateCompileMs = 0;
  double pipelineMs = 0;
  // "timestamps" (Vulkan timestamp queries around each dispatch) or "wall"
  // (steady clock: CPU rows, and devices without timestamps).
  std::string timer = "timestamps";
  std::vector<double> runMs;  // one entry per timed repeat, in run order
  Stats timeMs;               // summary of runMs
  Stats samplesPerSecond;     // summary of samples / runMs
  // Process CPU time (every thread, user + system) of each timed repeat. On
  // lavapipe this is the work of its worker threads, and it holds steady when
  // other processes load the machine, when wall and timestamp times do not.
  std::vector<double> cpuRunMs;
  Stats cpuMs;                     // summary of cpuRunMs
  Stats samplesPerCpuSecond;       // summary of samples / cpuRunMs
  std::optional<double> checksum;  // CPU rows: sum of every value written
};

// Fills timeMs and samplesPerSecond from runMs, cpuMs and samplesPerCpuSecond
// from cpuRunMs.
void summarizeRow(Row& row, double samples);

struct Report {
  std::string noisegenVersion;
  std::string deviceName;
  std::string driverName;
  std::string driverInfo;
  std::string deviceType;
  std::string apiVersion;           // "1.3.230"
  std::optional<int> lpNumThreads;  // LP_NUM_THREADS when set to a number
  int hardwareThreads = 0;
  // The host's 1-minute load average when the run began: other work on the
  // machine (a build) slows lavapipe and the CPU peers alike.
  std::optional<double> loadAverage;
  int width = 0;
  int height = 0;
  int warmup = 0;
  int repeat = 0;
  bool optimize = false;
  // The rows timed in rounds, a run of each in turn (bench --interleave),
  // rather than each row's runs back to back.
  bool interleave = false;
  // The registry variants' render shader: "runs" or "gpu" (run/render_form.h).
  std::string renderForm = "runs";
  std::vector<Row> rows;
};

// Left-aligns column 0 and right-aligns the rest, two spaces apart (also
// `noisegen stats`'s table).
std::string alignColumns(const std::vector<std::vector<std::string>>& lines);

// A CSV field, quoted per RFC 4180 when it needs to be.
std::string csvField(const std::string& text);

// The shortest text that reads back as the same double (JSON and CSV).
std::string exact(double value);

// The table printed on stdout: a few header lines naming the machine, then one
// aligned row per measurement, M samples/s as median, min and max.
std::string formatTable(const Report& report);

// JSON with keys noisegen_version, device{name, driver_name, driver_info,
// type, api_version}, host{hardware_threads, lp_num_threads,
// load_average}, size{width,
// height}, warmup, repeat, optimize, render_form, rows[{name, backend, dim, threads,
// timer, generate_compile_ms, pipeline_ms, time_ms{median, min, max, runs},
// samples_per_second{median, min, max}, checksum}].
std::string toJson(const Report& report);

// One header line, then one line per row; the machine's fields are repeated
// on every line so each line stands alone (render_form last, after the
// row's fields). Fields are quoted per RFC 4180.
std::string toCsv(const Report& report);

}  // namespace noisegen::bench
