#include "run/compare_job.h"

#include "io/image_writer.h"
#include "run/comparison.h"
#include "run/panel_strip.h"
#include "run/shaping_figure.h"
#include "vk/context.h"

namespace noisegen {

Result<CompareReport> writeCompareFigure(const CompareRequest& request) {
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  const std::vector<StripPanel> panels =
      request.shapingFigure ? shapingPanels() : comparisonPanels();
  const int channels = request.shapingFigure ? 3 : 1;
  const StripSize size = stripSize(int(panels.size()), request.figure.panel);
  std::vector<std::string> names =
      channels == 3 ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Y"};
  auto writer = io::openImageWriter(request.output, {size.width, size.height, std::move(names)});
  if (!writer) return writer.error();
  // Band by band into the writer: the figure is never whole in memory.
  NG_TRY(renderStrip(**context, request.figure, panels, channels,
                     [&](int y, int rows, std::span<const float> pixels) {
                       return (*writer)->writeRows(y, rows, pixels.data());
                     }));
  NG_TRY((*writer)->finish());
  CompareReport report{size.width, size.height, {}};
  for (const StripPanel& panel : panels) {
    report.panels += (report.panels.empty() ? "" : ", ") + panel.label;
  }
  return report;
}

}  // namespace noisegen
