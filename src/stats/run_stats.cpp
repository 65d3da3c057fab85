#include "stats/run_stats.h"

#include <filesystem>

#include "io/atomic_file.h"
#include "stats/report.h"

namespace noisegen::stats {

Result<StatsReport> runStats(const StatsJob& job) {
  auto report = collectStatistics(job.stats);
  if (!report) return report.error();
  io::OutputTransaction transaction;  // every file or none
  if (!job.json.empty()) NG_TRY(io::writeFileAtomically(job.json, toJson(*report)));
  if (!job.csv.empty()) NG_TRY(io::writeFileAtomically(job.csv, toCsv(*report)));
  if (!job.disasm.empty()) {
    // Made only now, after every pipeline compiled; it stays if a write fails.
    std::error_code error;
    std::filesystem::create_directory(job.disasm, error);
    if (error) return runtimeError(field("disasm") + " '" + job.disasm + "': " + error.message());
    NG_TRY(writeDisassembly(*report, job.disasm));
  }
  NG_TRY(transaction.publish());
  return report;
}

}  // namespace noisegen::stats
