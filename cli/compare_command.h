#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen compare`: the paper's comparison figure, one panel per preset.
void registerCompare(CLI::App& app, Action& action);

}  // namespace noisegen::cli
