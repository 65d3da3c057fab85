// --texels-per-unit and --texture-format: how the texture-based splits bake
// their lookup textures (docs/splits.md). Shared by render and bake.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "run/lookup_textures.h"
#include "util/result.h"

namespace noisegen::cli {

struct SplitCliOptions {
  int texelsPerUnit = kDefaultTexelsPerUnit;
  std::string format = "float32";
  std::string tableLayout = "gems";
};

void addSplitOptions(CLI::App& command, SplitCliOptions& options);

// Usage errors name the option and the allowed range.
Result<SplitOptions> resolveSplitOptions(const SplitCliOptions& options);

}  // namespace noisegen::cli
