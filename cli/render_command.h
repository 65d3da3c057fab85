#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen render`: evaluates a variant over a W x H plane on Vulkan and
// writes EXR / PNG / NPY by extension.
void registerRender(CLI::App& app, Action& action);

}  // namespace noisegen::cli
