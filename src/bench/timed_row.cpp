#include "bench/timed_row.h"

#include <utility>

#include "bench/cpu_time.h"
#include "bench/gpu_bench.h"

namespace noisegen::bench {
namespace {

Status warmUp(TimedRow& timed, const BenchOptions& options) {
  for (int i = 0; i < options.warmup; ++i) {
    auto ms = timed.run(timed.row, false);
    if (!ms) return ms.error();
  }
  return okStatus();
}

// One timed run: its time and the process's CPU time over it (every thread:
// lavapipe's workers, a peer's threads).
Status timeOnce(TimedRow& timed, bool last) {
  const double cpuStart = processCpuMilliseconds();
  auto ms = timed.run(timed.row, last);
  if (!ms) return ms.error();
  timed.row.cpuRunMs.push_back(processCpuMilliseconds() - cpuStart);
  timed.row.runMs.push_back(*ms);
  return okStatus();
}

Row finished(TimedRow timed, const BenchOptions& options) {
  if (timed.finish) timed.finish(timed.row);
  summarizeRow(timed.row, double(options.width) * double(options.height));
  return std::move(timed.row);
}

}  // namespace

Result<Row> timeAlone(TimedRow timed, const BenchOptions& options) {
  NG_TRY(warmUp(timed, options));
  for (int i = 0; i < options.repeat; ++i) NG_TRY(timeOnce(timed, i + 1 == options.repeat));
  return finished(std::move(timed), options);
}

Result<std::vector<Row>> timeInterleaved(std::vector<TimedRow> rows, const BenchOptions& options) {
  for (TimedRow& timed : rows) NG_TRY(warmUp(timed, options));
  for (int i = 0; i < options.repeat; ++i) {
    for (TimedRow& timed : rows) NG_TRY(timeOnce(timed, i + 1 == options.repeat));
  }
  std::vector<Row> out;
  out.reserve(rows.size());
  for (TimedRow& timed : rows) out.push_back(finished(std::move(timed), options));
  return out;
}

}  // namespace noisegen::bench
