#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen bench`: times variants on the chosen device.
void registerBench(CLI::App& app, Action& action);

}  // namespace noisegen::cli
