// `noisegen eval` as a request: the variant, the points' source and the
// backend, read once from the request's fields.
#pragma once

#include <string>

#include "request/fields.h"
#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

enum class EvalBackend { vulkan, cpu };

struct EvalRequest {
  Variant variant;
  SplitOptions split;
  std::string input = "-";  // a points file, or "-" for standard input
  EvalBackend backend = EvalBackend::vulkan;
  std::string device;
};

// The CPU backend evaluates every split exactly from the reference, so the
// lookup-texture fields and --device do nothing for it and are refused.
Result<EvalRequest> evalRequestFromFields(const Fields& fields);

}  // namespace noisegen
