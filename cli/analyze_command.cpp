#include "cli/analyze_command.h"

#include <csignal>
#include <cstdio>

#include "analyze/analyze_job.h"

namespace noisegen::cli {
namespace {

int runAnalyze(const Fields& fields) {
  auto request = analyzeRequestFromFields(fields);
  if (!request) return reportError(request.error());
  // A reader that has read enough of a hash stream is not a failure.
  if (request->mode == AnalyzeMode::hashStream) std::signal(SIGPIPE, SIG_IGN);
  auto text = analyze::runAnalyzeJob(*request, stdout);
  if (!text) return reportError(text.error());
  std::fputs(text->c_str(), stdout);
  return 0;
}

}  // namespace

void registerAnalyze(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::analyze,
                       "Measure a variant's quality: spectrum, anisotropy, statistics, repetition",
                       runAnalyze);
}

}  // namespace noisegen::cli
