#include "request/render_request.h"

#include <cmath>
#include <filesystem>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "io/image_writer.h"
#include "io/output_paths.h"
#include "io/read_file.h"
#include "request/lookup_request.h"
#include "request/manifest.h"
#include "request/numbers.h"
#include "request/output_request.h"
#include "request/variant_request.h"
#include "run/limits.h"
#include "run/tiling.h"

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

// "WxH" or "WxHxD".
Result<glm::ivec3> parseVolumeSize(const std::string& text) {
  const std::size_t second = text.find('x', text.find('x') + 1);
  if (second == std::string::npos) {
    auto size = parseSize(text, "size", kMaxRenderSide);
    if (!size) return size.error();
    return glm::ivec3(size->x, size->y, 1);
  }
  auto size = parseSize(text.substr(0, second), "size", kMaxRenderSide);
  auto depth = parseInteger(text.substr(second + 1), "size", 1, kMaxRenderSide);
  if (!size || !depth) {
    return usageError(field("size") + " " + quoteToken(text) +
                      ": expected WxH or WxHxD, each side 1 to " + std::to_string(kMaxRenderSide));
  }
  return glm::ivec3(size->x, size->y, static_cast<int>(*depth));
}

}  // namespace

Result<Plane> planeFromFields(const Fields& fields, const Variant& variant) {
  const int dim = variant.dim;
  PlaneRequest request;
  auto size = parseVolumeSize(fields.text("size"));
  if (!size) return size.error();
  request.width = size->x;
  request.height = size->y;
  request.depth = size->z;
  if (request.depth > 1 && dim < 3) {
    return usageError(field("size") + " " + fields.text("size") +
                      ": a volume needs a 3D or 4D "
                      "variant (the slices step along z), and this one is " +
                      std::to_string(dim) + "D");
  }
  auto origin = parseVector(fields.text("origin"), "origin");
  if (!origin) return origin.error();
  NG_TRY(checkOrigin(fields, *origin, dim));
  request.origin = *origin;
  if (fields.given("tile")) {
    if (fields.given("scale")) {
      return usageError(field("scale") + ": " + field("tile") +
                        " chooses the scale (one period over the image)");
    }
    auto scale = tileScale(variant, request.width, request.height, request.depth);
    if (!scale) return scale.error();
    request.scale = *scale;
  } else {
    auto scale = parseNumber(fields.text("scale"), "scale");
    if (!scale) return scale.error();
    request.scale = *scale;
  }
  if (request.scale > 0.0 && std::isfinite(request.scale)) {
    NG_TRY(checkTiles(variant, request.width, request.height, request.depth, request.scale));
  }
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
  auto plane = planeFromFields(fields, request.variant);
  if (!plane) return plane.error();
  request.plane = *plane;
  request.outputs = fields.all("output");
  NG_TRY(checkOutputs(request.outputs));
  auto output = outputOptionsFromFields(fields, request.variant, request.plane, request.outputs);
  if (!output) return output.error();
  request.output = *output;
  if (request.output.normalStrength > 0) {
    // A normal map is made from the analytic gradient, which only the
    // compute split's shaped shader writes; the variant gains it (its name
    // then ends in -deriv, and says so in the file).
    if (request.variant.split != Split::compute) {
      return usageError(field("normal-map") + ": needs the analytic derivatives, which only " +
                        field("split") + " compute gives");
    }
    request.variant.shaping.derivatives = true;
  }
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

namespace {

// A manifest entry gives everything of one render; these apply to the run.
bool perRender(const FieldInfo& info) {
  return info.name != "manifest" && info.name != "device" && info.name != "timings" &&
         info.name != "no-cache";
}

}  // namespace

Result<std::vector<RenderRequest>> renderRequestsFromFields(const Fields& fields) {
  std::vector<RenderRequest> out;
  if (!fields.given("manifest")) {
    auto request = renderRequestFromFields(fields);
    if (!request) return request.error();
    out.push_back(std::move(*request));
    return out;
  }
  NG_TRY(checkManifestAlone(fields, perRender));
  const std::string manifest = fields.text("manifest");
  auto text = io::readBoundedFile(manifest, kMaxManifestBytes, "manifest");
  if (!text) return text.error();
  auto items = manifestEntries(*text, manifest, "renders", Command::render, perRender);
  if (!items) return items.error();
  if (items->empty()) return usageError(manifest + ": the \"renders\" array is empty");
  std::vector<io::NamedOutput> outputs{{manifest, "manifest"}};
  for (ManifestEntryFields& item : *items) {
    if (fields.given("device")) item.fields.add("device", fields.text("device"));
    auto request = renderRequestFromFields(item.fields);
    if (!request) return entryError(item, request.error());
    for (const std::string& output : request->outputs) outputs.push_back({output, "output"});
    out.push_back(std::move(*request));
  }
  NG_TRY(io::checkDistinctOutputs(outputs));
  return out;
}

}  // namespace noisegen
