#pragma once

#include <CLI/CLI.hpp>

#include "cli/common.h"

namespace noisegen::cli {

// `noisegen eval`: noise values at points read from a file or stdin.
void registerEval(CLI::App& app, Action& action);

}  // namespace noisegen::cli
