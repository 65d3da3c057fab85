#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen emit`: GLSL, SPIR-V or a C header for a variant, with depfiles
// and binding metadata, one variant or a manifest of many.
void registerEmit(CLI::App& app, Action& action);

}  // namespace noisegen::cli
