#include "run/compare_job.h"

#include "io/image_writer.h"
#include "run/shaping_figure.h"
#include "variant/registry.h"
#include "vk/context.h"

namespace noisegen {
namespace {

Status writeImage(const std::string& path, int width, int height, std::vector<std::string> channels,
                  const std::vector<float>& pixels) {
  auto writer = io::openImageWriter(path, {width, height, std::move(channels)});
  if (!writer) return writer.error();
  NG_TRY((*writer)->writeRows(0, height, pixels.data()));
  return (*writer)->finish();
}

}  // namespace

Result<CompareReport> writeCompareFigure(const CompareRequest& request) {
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  CompareReport report;
  if (request.shapingFigure) {
    auto figure = renderShapingFigure(**context, request.figure);
    if (!figure) return figure.error();
    NG_TRY(
        writeImage(request.output, figure->width, figure->height, {"R", "G", "B"}, figure->pixels));
    report.width = figure->width;
    report.height = figure->height;
    for (const ShapingPanel& panel : shapingPanels()) {
      report.panels += (report.panels.empty() ? "" : ", ") + panel.label;
    }
    return report;
  }
  auto figure = renderComparison(**context, request.figure);
  if (!figure) return figure.error();
  NG_TRY(writeImage(request.output, figure->width, figure->height, {"Y"}, figure->pixels));
  report.width = figure->width;
  report.height = figure->height;
  report.panels = joinedNames(presets());
  return report;
}

}  // namespace noisegen
