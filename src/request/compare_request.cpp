#include "request/compare_request.h"

#include "io/image_writer.h"
#include "io/output_paths.h"
#include "request/numbers.h"
#include "run/limits.h"

namespace noisegen {

Result<CompareRequest> compareRequestFromFields(const Fields& fields) {
  CompareRequest request;
  request.output = fields.text("output");
  if (request.output.empty())
    return usageError(field("output") + ": the image to write is required");
  NG_TRY(io::checkImageExtension(request.output, "output"));
  NG_TRY(io::checkOutputPath(request.output, "output"));
  auto panel = parseInteger(fields.text("panel"), "panel", kMinPanel, kMaxPanel);
  if (!panel) return panel.error();
  request.figure.panel = static_cast<int>(*panel);
  auto origin = parseVector(fields.text("origin"), "origin", 3);
  if (!origin) return origin.error();
  request.figure.origin = *origin;
  auto scale = parseNumber(fields.text("scale"), "scale");
  if (!scale) return scale.error();
  if (!(*scale > 0.0)) {
    return usageError(field("scale") + " " + fields.text("scale") + ": must be greater than 0");
  }
  request.figure.scale = *scale;
  request.shapingFigure = fields.given("shaping");
  request.device = fields.text("device");
  return request;
}

}  // namespace noisegen
