#include "cli/render_command.h"

#include <cstdio>
#include <string>

#include "cli/progress.h"
#include "run/render_job.h"

namespace noisegen::cli {
namespace {

void printTimings(const RenderReport& report, const Variant& variant) {
  const RenderTimings& t = report.timings;
  std::printf(
      "timings: generate %.3f ms, compile %.3f ms, pipeline %.3f ms, gpu %.3f ms, "
      "wall %.3f ms\n",
      t.generateMs, t.compileMs, t.pipelineMs, t.gpuMs, report.wallMs);
  if (variant.split != Split::compute) {
    std::printf("timings: lookup textures baked in %.3f ms\n", t.bakeMs);
  }
  std::printf("timings: render form %s\n", std::string(renderFormName(report.renderForm)).c_str());
}

int runRender(const Fields& fields) {
  auto request = renderRequestFromFields(fields);
  if (!request) return reportError(request.error());
  Progress progress("render", "rows", request->plane.height * request->plane.depth,
                    double(request->plane.width));
  auto report = renderToFiles(*request, [&](int rows) { progress.update(rows); });
  progress.clear();
  if (!report) return reportError(report.error());
  for (const std::string& output : request->outputs) {
    const std::string depth = report->depth > 1 ? "x" + std::to_string(report->depth) : "";
    std::printf("noisegen: wrote %s (%dx%d%s, %s, %s)\n", output.c_str(), report->width,
                report->height, depth.c_str(), report->variantName.c_str(),
                report->deviceName.c_str());
  }
  if (fields.given("timings")) printTimings(*report, request->variant);
  return 0;
}

}  // namespace

void registerRender(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::render, "Render a variant over a plane to EXR/PNG/NPY",
                       runRender);
}

}  // namespace noisegen::cli
