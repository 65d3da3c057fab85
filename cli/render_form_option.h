// --render-form auto|runs|gpu: which render shader render and bench compile
// (run/render_form.h). Shared by render and bench.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "run/render_form.h"
#include "util/result.h"

namespace noisegen::cli {

void addRenderFormOption(CLI::App& command, std::string& value);

// A usage error names the option and the allowed values.
Result<RenderForm> resolveRenderFormOption(const std::string& value);

}  // namespace noisegen::cli
