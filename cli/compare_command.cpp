#include "cli/compare_command.h"

#include <cstdio>

#include "run/compare_job.h"

namespace noisegen::cli {
namespace {

int runCompare(const Fields& fields) {
  auto request = compareRequestFromFields(fields);
  if (!request) return reportError(request.error());
  auto report = writeCompareFigure(*request);
  if (!report) return reportError(report.error());
  std::printf("noisegen: wrote %s (%dx%d: %s; 3D at z = %g)\n", request->output.c_str(),
              report->width, report->height, report->panels.c_str(), request->figure.origin[2]);
  return 0;
}

}  // namespace

void registerCompare(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::compare,
                       "Render the paper's comparison figure: one labeled panel per preset",
                       runCompare);
}

}  // namespace noisegen::cli
