// What a renderer needs to bind an emitted shader, as JSON (`emit --json`):
// variant, entry point, local size, descriptor bindings, push constants,
// period, version. Key order is fixed, so the bytes are reproducible.
#pragma once

#include <string>

#include "compile/compile.h"
#include "gen/generate.h"
#include "variant/variant.h"

namespace noisegen {

std::string targetEnvName(TargetEnv target);

std::string bindingMetadata(const Variant& variant, const GlslOptions& options, TargetEnv target);

}  // namespace noisegen
