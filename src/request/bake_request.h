// `noisegen bake` as a request: a texture-based split's variant, its lookup
// texture options and the EXR to write (its JSON sidecar goes beside it).
#pragma once

#include <string>

#include "request/fields.h"
#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

struct BakeRequest {
  Variant variant;
  SplitOptions split;
  std::string output;  // FILE.exr; the sidecar is FILE.json
  std::string device;
};

Result<BakeRequest> bakeRequestFromFields(const Fields& fields);

}  // namespace noisegen
