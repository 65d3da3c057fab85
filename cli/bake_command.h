#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen bake`: the lookup textures of a texture-based split as a
// multi-part EXR with named channels, plus a JSON sidecar (docs/splits.md).
void registerBake(CLI::App& app, Action& action);

}  // namespace noisegen::cli
