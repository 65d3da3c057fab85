#pragma once

#include <CLI/CLI.hpp>

#include "cli/common.h"

namespace noisegen::cli {

// `noisegen bench`: times variants on the chosen device.
void registerBench(CLI::App& app, Action& action);

}  // namespace noisegen::cli
