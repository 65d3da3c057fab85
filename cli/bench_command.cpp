#include "cli/bench_command.h"

#include <cstdio>

#include "bench/run_bench.h"
#include "cli/progress.h"

namespace noisegen::cli {
namespace {

int runBench(const Fields& fields) {
  auto request = benchRequestFromFields(fields);
  if (!request) return reportError(request.error());
  std::unique_ptr<Progress> progress;
  auto report = bench::runBench(*request, [&](int done, int total, const std::string& row) {
    if (!progress) progress = std::make_unique<Progress>("bench", "rows", total, 1.0);
    progress->update(done, row);
  });
  if (progress) progress->clear();
  if (!report) return reportError(report.error());
  std::fputs(bench::formatTable(*report).c_str(), stdout);
  return 0;
}

}  // namespace

void registerBench(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::bench,
                       "Time variants on the chosen device: generate+compile time, GPU time per "
                       "render (timestamp queries) and samples/s, median/min/max over the repeats",
                       runBench);
}

}  // namespace noisegen::cli
