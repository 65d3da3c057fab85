// --fractal, --octaves, --lacunarity, --gain, --pattern, --pattern-frequency,
// --pattern-strength, --period, --derivatives: what the noise is used for
// (docs/using.md). Shared by render, eval and emit through VariantOptions.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "spec/spec.h"
#include "util/result.h"

namespace noisegen::cli {

struct ShapingOptions {
  std::string fractal;
  int octaves = 4;
  std::string lacunarity = "2";
  std::string gain = "0.5";
  std::string pattern = "none";
  std::string frequency;
  std::string strength;
  std::string period;
  bool derivatives = false;
  CLI::Option* fractalOption = nullptr;
  CLI::Option* octavesOption = nullptr;
  CLI::Option* lacunarityOption = nullptr;
  CLI::Option* gainOption = nullptr;
};

void addShapingOptions(CLI::App& command, ShapingOptions& options);

// Fills spec.shaping from the options (spec.dim and spec.hash already set)
// and validates it; errors name the option and the allowed range.
Status applyShaping(const ShapingOptions& options, Spec& spec);

}  // namespace noisegen::cli
