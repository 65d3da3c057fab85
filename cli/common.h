// Options and error handling shared by the subcommands.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "cli/shaping_options.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen::cli {

// Exit statuses: 0 success, 1 runtime failure, 2 bad usage.
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

// Prints "noisegen: error: <message>" (first line only for usage errors) and
// returns the exit status for the error's kind.
int reportError(const Error& error);

// A subcommand registers its options and sets the action main() runs.
using Action = std::function<int()>;

// --preset, --dim, --spec, --gradient, --hash, --fade, --split, --seed and
// the shaping options (cli/shaping_options.h).
struct VariantOptions {
  std::string preset = "modified";
  int dim = 3;
  std::string name;  // --spec: a canonical variant name
  std::string gradient;
  std::string hash;
  std::string fade;
  std::string split = "compute";
  std::uint32_t seed = 0;
  ShapingOptions shaping;  // --fractal, --pattern, --period, --derivatives, ...
  CLI::Option* dimOption = nullptr;
  CLI::Option* presetOption = nullptr;
};

void addVariantOptions(CLI::App& command, VariantOptions& options);

// --spec wins; otherwise the preset with any axis given explicitly replaced.
Result<Variant> resolveVariant(const VariantOptions& options);

// "512x512" -> {512, 512}, each 1 to `maxSide`.
Result<glm::ivec2> parseSize(const std::string& text, const std::string& option, int maxSide);

// "x,y[,z[,w]]" -> finite doubles, missing components 0.
Result<glm::dvec4> parseVector(const std::string& text, const std::string& option);

// An output path the user gave: its folder must exist and be writable and the
// path must not be a folder. Checked before any work, so a bad -o is bad
// usage (exit 2) naming the option; failures while writing stay runtime errors.
Status checkOutputPath(const std::string& path, const std::string& option);

// A finite double; `positive` also requires > 0.
Result<double> parseFinite(const std::string& text, const std::string& option, bool positive);

}  // namespace noisegen::cli
