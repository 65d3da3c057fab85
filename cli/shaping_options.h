// --fractal, --octaves, --lacunarity, --gain, --pattern, --pattern-frequency,
// --pattern-strength, --period, --derivatives: what the noise is used for
// (docs/shaping.md). Shared by render, eval and emit through VariantOptions.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "util/result.h"
#include "variant/variant.h"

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

// Fills variant.shaping from the options (variant.dim and variant.hash already set)
// and validates it; errors name the option and the allowed range.
Status applyShaping(const ShapingOptions& options, Variant& variant);

}  // namespace noisegen::cli
