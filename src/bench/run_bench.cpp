#include "bench/run_bench.h"

#include <charconv>
#include <cstdlib>
#include <functional>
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
  // Every row as its name and how to build it, in the report's order.
  struct Builder {
    std::string name;
    std::function<Result<TimedRow>()> build;
  };
  std::vector<Builder> builders;
  for (const Variant& variant : request.variants) {
    builders.push_back({canonicalName(variant), [&, variant] {
                          return prepareVariant(**context, variant, resolved.options);
                        }});
  }
  if (request.custom) {
    builders.push_back({"custom:" + request.custom->entry, [&] {
                          return prepareCustom(**context, *request.custom, resolved.options);
                        }});
  }
  if (request.cpuPeers) {
    for (const CpuPeer& peer : cpuPeers()) {
      for (int threads : threadCounts) {
        builders.push_back({"cpu:" + std::string(peer.name), [&, threads] {
                              return prepareCpuPeer(peer, threads, request.options);
                            }});
      }
    }
  }
  const int total = static_cast<int>(builders.size());
  // Interleaved, every row is built before the first is timed (the progress
  // counts builds); otherwise each is built and timed in turn.
  std::vector<TimedRow> built;
  for (const Builder& builder : builders) {
    const int done = static_cast<int>(report.rows.size() + built.size());
    if (progress) progress(done, total, builder.name);
    auto timed = builder.build();
    if (!timed) return timed.error();
    if (resolved.options.interleave) {
      built.push_back(std::move(*timed));
      continue;
    }
    auto row = timeAlone(std::move(*timed), resolved.options);
    if (!row) return row.error();
    report.rows.push_back(std::move(*row));
  }
  if (resolved.options.interleave) {
    if (progress) progress(total, total, "timing rounds of every row");
    auto rows = timeInterleaved(std::move(built), resolved.options);
    if (!rows) return rows.error();
    for (Row& row : *rows) report.rows.push_back(std::move(row));
  }
  NG_TRY(writeReports(request, report));
  return report;
}

}  // namespace noisegen::bench
