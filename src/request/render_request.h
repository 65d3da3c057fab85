// `noisegen render` as a request: the variant, its lookup textures, the
// plane and the outputs, read once from the request's fields and checked
// before any work (docs/cli.md).
#pragma once

#include <string>
#include <vector>

#include "compile/compile.h"
#include "request/fields.h"
#include "run/lookup_textures.h"
#include "run/output_options.h"
#include "run/plane.h"
#include "run/render_form.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

struct RenderRequest {
  Variant variant;
  SplitOptions split;
  Plane plane;
  std::vector<std::string> outputs;  // .exr, .png, .npy or .ktx2; at least one
  OutputOptions output;              // encodings, normal map, atlas
  std::string device;                // "" for the default device
  std::string lookup;                // a `noisegen bake` file to read, or ""
  CompileOptions compile;
  RenderForm renderForm = RenderForm::automatic;  // run/render_form.h
};

// The plane fields (size, origin, scale, tile, region, max-pixels) of a
// render. Components of --origin past the variant's dimension would do
// nothing, so giving a nonzero one is refused; a size WxHxD is a volume
// (dims 3 and 4); with a period the image must tile (run/tiling.h).
Result<Plane> planeFromFields(const Fields& fields, const Variant& variant);

Result<RenderRequest> renderRequestFromFields(const Fields& fields);

// The renders of one run: the request of the fields, or with {manifest}
// FILE one per entry of its "renders" array (docs/cli.md "Render
// manifests"); {device} applies to them all, and no two outputs of the run
// may be one file.
Result<std::vector<RenderRequest>> renderRequestsFromFields(const Fields& fields);

// The render-form field of render and bench: auto, runs or gpu.
Result<RenderForm> renderFormFromFields(const Fields& fields);

}  // namespace noisegen
