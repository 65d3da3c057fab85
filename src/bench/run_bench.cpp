#include "bench/run_bench.h"

#include <charconv>
#include <cstdlib>
#include <optional>

#include "bench/cpu_peers.h"
#include "io/atomic_file.h"
#include "run/render_form.h"
#include "vk/context.h"

namespace noisegen::bench {
namespace {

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

Report reportHeader(const BenchRequest& request, const vk::DeviceInfo& device,
                    std::optional<double> load) {
  Report report;
  report.noisegenVersion = NOISEGEN_VERSION;
  report.deviceName = device.name;
  report.driverName = device.driverName;
  report.driverInfo = device.driverInfo;
  report.deviceType = device.type;
  report.apiVersion = apiVersionText(device.apiVersion);
  report.lpNumThreads = lpNumThreads();
  report.hardwareThreads = hardwareThreads();
  report.loadAverage = load;
  report.width = request.options.width;
  report.height = request.options.height;
  report.warmup = request.options.warmup;
  report.repeat = request.options.repeat;
  report.optimize = request.options.compile.optimize;
  report.interleave = request.options.interleave;
  return report;
}

Status writeReports(const BenchRequest& request, const Report& report) {
  io::OutputTransaction transaction;  // both files or neither
  if (!request.json.empty()) NG_TRY(io::writeFileAtomically(request.json, toJson(report)));
  if (!request.csv.empty()) NG_TRY(io::writeFileAtomically(request.csv, toCsv(report)));
  return transaction.publish();
}

}  // namespace

Result<Report> runBench(const BenchRequest& request, const RowProgress& progress) {
  // Before any work of ours: what else keeps the machine busy.
  double load[1] = {0};
  const std::optional<double> loadAverage =
      getloadavg(load, 1) == 1 ? std::optional<double>(load[0]) : std::nullopt;
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  Report report = reportHeader(request, (*context)->info(), loadAverage);
  // The render shader by the device's type unless named (run/render_form.h).
  BenchRequest resolved = request;
  resolved.options.renderForm = resolveRenderForm(request.options.renderForm, (*context)->info());
  report.renderForm = renderFormName(resolved.options.renderForm);
  const std::vector<int> threadCounts = report.hardwareThreads > 1
                                            ? std::vector<int>{1, report.hardwareThreads}
                                            : std::vector<int>{1};
  const int total =
      static_cast<int>(request.variants.size() + (request.custom ? 1 : 0) +
                       (request.cpuPeers ? cpuPeers().size() * threadCounts.size() : 0));
  const auto add = [&](const std::string& name, auto measure) -> Status {
    if (progress) progress(static_cast<int>(report.rows.size()), total, name);
    auto row = measure();
    if (!row) return row.error();
    report.rows.push_back(std::move(*row));
    return okStatus();
  };
  if (resolved.options.interleave) {
    // Every GPU row built first (the progress counts builds), then timed in rounds.
    std::vector<GpuRow> gpuRows;
    const auto prepare = [&](const std::string& name, auto build) -> Status {
      if (progress) progress(static_cast<int>(gpuRows.size()), total, name);
      auto gpu = build();
      if (!gpu) return gpu.error();
      gpuRows.push_back(std::move(*gpu));
      return okStatus();
    };
    for (const Variant& variant : request.variants) {
      NG_TRY(prepare(canonicalName(variant),
                     [&] { return prepareVariant(**context, variant, resolved.options); }));
    }
    if (request.custom) {
      NG_TRY(prepare("custom:" + request.custom->entry,
                     [&] { return prepareCustom(**context, *request.custom, resolved.options); }));
    }
    if (progress) progress(static_cast<int>(gpuRows.size()), total, "rounds of every GPU row");
    auto rows = benchInterleaved(std::move(gpuRows), resolved.options);
    if (!rows) return rows.error();
    for (Row& row : *rows) report.rows.push_back(std::move(row));
  } else {
    for (const Variant& variant : request.variants) {
      NG_TRY(add(canonicalName(variant),
                 [&] { return benchVariant(**context, variant, resolved.options); }));
    }
    if (request.custom) {
      NG_TRY(add("custom:" + request.custom->entry,
                 [&] { return benchCustom(**context, *request.custom, resolved.options); }));
    }
  }
  if (request.cpuPeers) {
    for (const CpuPeer& peer : cpuPeers()) {
      for (int threads : threadCounts) {
        NG_TRY(add("cpu:" + std::string(peer.name),
                   [&] { return benchCpuPeer(peer, threads, request.options); }));
      }
    }
  }
  NG_TRY(writeReports(request, report));
  return report;
}

}  // namespace noisegen::bench
