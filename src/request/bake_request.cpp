#include "request/bake_request.h"

#include <algorithm>

#include "io/output_paths.h"
#include "request/lookup_request.h"
#include "run/bake.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

bool endsWithExr(std::string path) {
  if (path.size() < 4) return false;
  std::transform(path.begin(), path.end(), path.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return path.substr(path.size() - 4) == ".exr";
}

}  // namespace

Result<BakeRequest> bakeRequestFromFields(const Fields& fields) {
  BakeRequest request;
  auto chosen = variantAndLookupsFromFields(fields);
  if (!chosen) return chosen.error();
  request.variant = chosen->variant;
  request.split = chosen->split;
  if (!info(request.variant.split).readsTextures) {
    return usageError(field("split") + " " + std::string(info(request.variant.split).name) + ": " +
                      canonicalName(request.variant) +
                      " reads no lookup textures; bake needs split texture, factorized or table");
  }
  request.output = fields.text("output");
  if (request.output.empty())
    return usageError(field("output") + ": the .exr to write is required");
  if (!endsWithExr(request.output)) {
    return usageError(field("output") + " " + quoteToken(request.output) +
                      ": bake writes .exr (with a .json sidecar)");
  }
  NG_TRY(io::checkOutputPath(request.output, "output"));
  NG_TRY(io::checkSeekableOutput(request.output, "output"));
  NG_TRY(io::checkDistinctOutputs(
      {{request.output, "output"}, {sidecarPath(request.output).string(), "output"}}));
  request.device = fields.text("device");
  return request;
}

}  // namespace noisegen
