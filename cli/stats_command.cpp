#include "cli/stats_command.h"

#include <cstdio>
#include <memory>

#include "cli/progress.h"
#include "stats/report.h"
#include "stats/run_stats.h"

namespace noisegen::cli {
namespace {

int runStats(const Fields& fields) {
  auto job = statsRequestFromFields(fields);
  if (!job) return reportError(job.error());
  std::unique_ptr<Progress> shown;
  job->stats.progress = [&shown](int done, int total, const std::string& what) {
    if (!shown) shown = std::make_unique<Progress>("stats", "pipelines", total, 1.0);
    shown->update(done, what);
  };
  auto report = stats::runStats(*job);
  if (shown) shown->clear();
  if (!report) return reportError(report.error());
  std::fputs(stats::formatTable(*report).c_str(), stdout);
  return 0;
}

}  // namespace

void registerStats(CLI::App& app, Action& action) {
  registerFieldCommand(
      app, action, Command::stats,
      "Compiler statistics of variants on AMD GPUs, without a GPU: RADV's null hardware compiles "
      "each shader for a GPU family and reports instructions, registers, occupancy, memory reads "
      "and cycle estimates (not timings)",
      runStats);
}

}  // namespace noisegen::cli
