#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen eval`: noise values at points read from a file or stdin.
void registerEval(CLI::App& app, Action& action);

}  // namespace noisegen::cli
