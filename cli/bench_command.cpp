#include "cli/bench_command.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

#include "bench/cpu_peers.h"
#include "bench/gpu_bench.h"
#include "bench/report.h"
#include "cli/matrix_options.h"
#include "cli/progress.h"
#include "cli/render_form_option.h"
#include "io/atomic_file.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

// Each side of the bench grid; the CPU peers hold the whole image in memory.
constexpr int kMaxSide = 16384;

struct BenchCommandOptions {
  MatrixCliOptions matrix;  // --spec, --matrix, --custom, --entry, --dim
  bool cpuPeers = false;
  std::string size = "2048x2048";
  int repeat = 5;
  int warmup = 1;
  std::string json;
  std::string csv;
  std::string device;
  std::string renderForm = "auto";
  bool optimize = false;
};

// The folder an output file goes to must exist before minutes of measuring.
Status checkOutputPath(const std::string& path, const std::string& option) {
  if (path.empty()) return okStatus();
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!parent.empty() && !std::filesystem::is_directory(parent, error)) {
    return usageError(option + " " + path + ": folder '" + parent.string() + "' does not exist");
  }
  return okStatus();
}

std::optional<int> lpNumThreads() {
  const char* text = std::getenv("LP_NUM_THREADS");
  if (text == nullptr) return std::nullopt;
  int value = 0;
  const std::string_view view(text);
  const auto [ptr, ec] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (ec != std::errc() || ptr != view.data() + view.size()) return std::nullopt;
  return value;
}

std::string apiVersionText(std::uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
         std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

int runBench(const BenchCommandOptions& options) {
  auto size = parseSize(options.size, "--size", kMaxSide);
  if (!size) return reportError(size.error());
  if (options.repeat < 1) {
    return reportError(
        usageError("--repeat " + std::to_string(options.repeat) + ": must be at least 1"));
  }
  if (options.warmup < 0) {
    return reportError(
        usageError("--warmup " + std::to_string(options.warmup) + ": must be 0 or more"));
  }
  for (const auto& [path, option] : {std::pair{options.json, "--json"}, {options.csv, "--csv"}}) {
    const Status usable = checkOutputPath(path, option);
    if (!usable) return reportError(usable.error());
  }
  auto variants = resolveMatrix(options.matrix);
  if (!variants) return reportError(variants.error());
  auto custom = resolveCustom(options.matrix);
  if (!custom) return reportError(custom.error());
  auto form = resolveRenderFormOption(options.renderForm);
  if (!form) return reportError(form.error());

  bench::BenchOptions benchOptions;
  benchOptions.width = size->x;
  benchOptions.height = size->y;
  benchOptions.repeat = options.repeat;
  benchOptions.warmup = options.warmup;
  benchOptions.compile = {TargetEnv::vulkan1_0, options.optimize};

  // Before any work of ours: what else keeps the machine busy.
  double load[1] = {0};
  const bool haveLoad = getloadavg(load, 1) == 1;

  auto context = vk::Context::create({options.device, false});
  if (!context) return reportError(context.error());
  const vk::DeviceInfo& device = (*context)->info();
  benchOptions.renderForm = resolveRenderForm(*form, device);

  bench::Report report;
  report.noisegenVersion = NOISEGEN_VERSION;
  report.deviceName = device.name;
  report.driverName = device.driverName;
  report.driverInfo = device.driverInfo;
  report.deviceType = device.type;
  report.apiVersion = apiVersionText(device.apiVersion);
  report.lpNumThreads = lpNumThreads();
  report.hardwareThreads = bench::hardwareThreads();
  if (haveLoad) report.loadAverage = load[0];
  report.width = benchOptions.width;
  report.height = benchOptions.height;
  report.warmup = benchOptions.warmup;
  report.repeat = benchOptions.repeat;
  report.optimize = options.optimize;
  report.renderForm = renderFormName(benchOptions.renderForm);

  const std::vector<int> threadCounts = report.hardwareThreads > 1
                                            ? std::vector<int>{1, report.hardwareThreads}
                                            : std::vector<int>{1};
  const std::size_t total = variants->size() + (*custom ? 1 : 0) +
                            (options.cpuPeers ? bench::cpuPeers().size() * threadCounts.size() : 0);
  Progress progress("bench", "rows", static_cast<std::int64_t>(total), 1.0);
  std::int64_t done = 0;
  const auto fail = [&progress](const Error& error) {
    progress.clear();
    return reportError(error);
  };
  for (const Variant& variant : *variants) {
    progress.update(done++, canonicalName(variant));
    auto row = bench::benchVariant(**context, variant, benchOptions);
    if (!row) return fail(row.error());
    report.rows.push_back(std::move(*row));
  }
  if (*custom) {
    progress.update(done++, "custom:" + (*custom)->entry);
    auto row = bench::benchCustom(**context, **custom, benchOptions);
    if (!row) return fail(row.error());
    report.rows.push_back(std::move(*row));
  }
  if (options.cpuPeers) {
    for (const bench::CpuPeer& peer : bench::cpuPeers()) {
      for (int threads : threadCounts) {
        progress.update(done++, "cpu:" + std::string(peer.name));
        auto row = bench::benchCpuPeer(peer, threads, benchOptions);
        if (!row) return fail(row.error());
        report.rows.push_back(std::move(*row));
      }
    }
  }
  progress.clear();

  if (!options.json.empty()) {
    const Status written = io::writeFileAtomically(options.json, bench::toJson(report));
    if (!written) return reportError(written.error());
  }
  if (!options.csv.empty()) {
    const Status written = io::writeFileAtomically(options.csv, bench::toCsv(report));
    if (!written) return reportError(written.error());
  }
  std::fputs(bench::formatTable(report).c_str(), stdout);
  return 0;
}

}  // namespace

void registerBench(CLI::App& app, Action& action) {
  auto bench = std::make_shared<BenchCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "bench",
      "Time variants on the chosen device: generate+compile time, GPU time per render "
      "(timestamp queries) and samples/s, median/min/max over the repeats");
  addMatrixOptions(*command, bench->matrix, "time");
  command->add_flag("--cpu-peers", bench->cpuPeers,
                    "Also time CPU noise on the same grid (noisegen's reference, glm::perlin, "
                    "glm::simplex, stb_perlin_noise3, libnoise Perlin), on 1 thread and on all "
                    "hardware threads");
  command->add_option("--size", bench->size, "Samples per render WxH, each side 1 to 16384")
      ->capture_default_str();
  command->add_option("--repeat", bench->repeat, "Timed runs per variant (at least 1)")
      ->capture_default_str();
  command->add_option("--warmup", bench->warmup, "Untimed runs before the timed ones")
      ->capture_default_str();
  command->add_option("--json", bench->json, "Write the results as JSON (bench/plot.py reads it)");
  command->add_option("--csv", bench->csv, "Write the results as CSV");
  command->add_option("--device", bench->device,
                      "Vulkan device: index or name substring (default: lavapipe when present)");
  addRenderFormOption(*command, bench->renderForm);
  command->add_flag("-O,--optimize", bench->optimize, "Run the SPIRV-Tools optimizer");
  command->callback([bench, &action] { action = [bench] { return runBench(*bench); }; });
}

}  // namespace noisegen::cli
