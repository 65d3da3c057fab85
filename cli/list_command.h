#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen list`: presets, axes (hash invariants included), variants, devices.
void registerList(CLI::App& app, Action& action);

}  // namespace noisegen::cli
