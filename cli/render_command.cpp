#include "cli/render_command.h"

#include <cstdint>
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
  auto requests = renderRequestsFromFields(fields);
  if (!requests) return reportError(requests.error());
  std::int64_t rows = 0;
  for (const RenderRequest& request : *requests) {
    rows += std::int64_t(request.plane.height) * request.plane.depth;
  }
  Progress progress("render", "rows", rows, double(requests->front().plane.width));
  auto reports = renderAllToFiles(*requests, [&](std::int64_t done) { progress.update(done); });
  progress.clear();
  if (!reports) return reportError(reports.error());
  for (std::size_t i = 0; i < requests->size(); ++i) {
    const RenderReport& report = (*reports)[i];
    for (const std::string& output : (*requests)[i].outputs) {
      const std::string depth = report.depth > 1 ? "x" + std::to_string(report.depth) : "";
      std::printf("noisegen: wrote %s (%dx%d%s, %s, %s)\n", output.c_str(), report.width,
                  report.height, depth.c_str(), report.variantName.c_str(),
                  report.deviceName.c_str());
    }
  }
  if (fields.given("timings")) {
    for (std::size_t i = 0; i < requests->size(); ++i) {
      printTimings((*reports)[i], (*requests)[i].variant);
    }
  }
  return 0;
}

}  // namespace

void registerRender(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::render, "Render a variant over a plane to EXR/PNG/NPY",
                       runRender);
}

}  // namespace noisegen::cli
