#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen stats`: compiler statistics of variants on AMD GPU families,
// compiled by RADV's null hardware (docs/gpu-cost.md).
void registerStats(CLI::App& app, Action& action);

}  // namespace noisegen::cli
