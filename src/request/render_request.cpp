#include "request/render_request.h"

#include <filesystem>

#include <glm/common.hpp>

#include "io/image_writer.h"
#include "io/output_paths.h"
#include "request/lookup_request.h"
#include "request/numbers.h"
#include "request/variant_request.h"

namespace noisegen {
namespace {

const char* const kAxes = "xyzw";

Status checkOrigin(const Fields& fields, const glm::dvec4& origin, int dim) {
  if (!fields.given("origin")) return okStatus();
  for (int axis = dim; axis < 4; ++axis) {
    if (origin[axis] != 0.0) {
      const std::string components[] = {"x", "x,y", "x,y,z"};
      return usageError(field("origin") + " " + quoteToken(fields.text("origin")) +
                        ": the variant is " + std::to_string(dim) + "D, so its " + kAxes[axis] +
                        " component does nothing; give " + components[dim - 1]);
    }
  }
  return okStatus();
}

Status checkOutputs(const std::vector<std::string>& outputs) {
  if (outputs.empty())
    return usageError(field("output") + ": at least one output file is required");
  std::vector<io::NamedOutput> named;
  for (const std::string& output : outputs) {
    NG_TRY(io::checkImageExtension(output, "output"));
    NG_TRY(io::checkOutputPath(output, "output"));
    if (io::formatFromPath(output) == io::ImageFormat::exr) {
      NG_TRY(io::checkSeekableOutput(output, "output"));
    }
    named.push_back({output, "output"});
  }
  return io::checkDistinctOutputs(named);
}

}  // namespace

Result<Plane> planeFromFields(const Fields& fields, int dim) {
  PlaneRequest request;
  auto size = parseSize(fields.text("size"), "size", kMaxRenderSide);
  if (!size) return size.error();
  request.width = size->x;
  request.height = size->y;
  auto origin = parseVector(fields.text("origin"), "origin");
  if (!origin) return origin.error();
  NG_TRY(checkOrigin(fields, *origin, dim));
  request.origin = *origin;
  auto scale = parseNumber(fields.text("scale"), "scale");
  if (!scale) return scale.error();
  request.scale = *scale;
  if (fields.given("region")) {
    auto region = parseVector(fields.text("region"), "region");
    if (!region || *region != glm::floor(*region)) {
      return usageError(field("region") + " " + quoteToken(fields.text("region")) +
                        ": expected x0,y0,w,h, whole numbers, inside the " + field("size") +
                        " image");
    }
    request.region = glm::ivec4(glm::clamp(*region, glm::dvec4(-1.0), glm::dvec4(1e9)));
  }
  auto maxPixels = parseInteger(fields.text("max-pixels"), "max-pixels", 1, std::int64_t{1} << 40);
  if (!maxPixels) return maxPixels.error();
  request.maxPixels = *maxPixels;
  return makePlane(request);
}

Result<RenderForm> renderFormFromFields(const Fields& fields) {
  const std::string name = fields.text("render-form");
  const auto form = findRenderForm(name);
  if (!form) {
    return usageError(field("render-form") + " " + quoteToken(name) +
                      ": unknown render form (allowed: " + joinedRenderFormNames() + ")");
  }
  return *form;
}

Result<RenderRequest> renderRequestFromFields(const Fields& fields) {
  RenderRequest request;
  auto chosen = variantAndLookupsFromFields(fields);
  if (!chosen) return chosen.error();
  request.variant = chosen->variant;
  request.split = chosen->split;
  auto plane = planeFromFields(fields, request.variant.dim);
  if (!plane) return plane.error();
  request.plane = *plane;
  request.outputs = fields.all("output");
  NG_TRY(checkOutputs(request.outputs));
  request.lookup = fields.text("lookup");
  std::error_code error;
  if (!request.lookup.empty() && !std::filesystem::is_regular_file(request.lookup, error)) {
    return usageError(field("lookup") + " " + quoteToken(request.lookup) + ": no such file");
  }
  request.device = fields.text("device");
  request.compile.optimize = fields.given("optimize");
  auto form = renderFormFromFields(fields);
  if (!form) return form.error();
  request.renderForm = *form;
  return request;
}

}  // namespace noisegen
