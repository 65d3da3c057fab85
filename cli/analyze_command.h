#pragma once

#include <CLI/CLI.hpp>

#include "cli/field_options.h"

namespace noisegen::cli {

// `noisegen analyze`: measures a variant's quality (spectrum, anisotropy,
// statistics, lattice artifacts, repetition), the hashes' own measures
// (--hashes), or writes a hash's output stream for dieharder (--hash-stream).
void registerAnalyze(CLI::App& app, Action& action);

}  // namespace noisegen::cli
