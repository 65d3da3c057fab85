#include "cli/common.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/shaping_options.h"
#include "variant/registry.h"

namespace noisegen::cli {
namespace {

template <typename Number>
bool parseWhole(std::string_view text, Number& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

int reportError(const Error& error) {
  std::string message = error.message;
  if (error.kind == ErrorKind::usage) message = message.substr(0, message.find('\n'));
  std::fprintf(stderr, "noisegen: error: %s\n", message.c_str());
  return error.kind == ErrorKind::usage ? kExitUsage : kExitRuntime;
}

void addVariantOptions(CLI::App& command, VariantOptions& options) {
  options.presetOption =
      command.add_option("--preset", options.preset, "Preset: " + joinedPresetNames())
          ->capture_default_str();
  options.dimOption =
      command.add_option("--dim", options.dim, "Dimension, 1 to 4")->capture_default_str();
  command.add_option("--spec", options.name,
                     "Canonical variant name, e.g. d3-corner-mod61-quintic-compute "
                     "(overrides the other variant options)");
  command.add_option("--gradient", options.gradient, "Gradient set: " + joinedGradientNames());
  command.add_option("--hash", options.hash, "Hash: " + joinedHashNames());
  command.add_option("--fade", options.fade, "Fade: " + joinedFadeNames());
  command.add_option("--split", options.split, "Texture/compute split: " + joinedSplitNames())
      ->capture_default_str();
  command.add_option("--seed", options.seed, "Seed, 0 to 4294967295 (0 is the reference)")
      ->capture_default_str();
  addShapingOptions(command, options.shaping);
}

Result<Variant> resolveVariant(const VariantOptions& options) {
  if (!options.name.empty()) return parseVariant(options.name);
  const Preset* preset = findPreset(options.preset);
  if (preset == nullptr) {
    return usageError("--preset '" + options.preset +
                      "': unknown preset (allowed: " + joinedPresetNames() + ")");
  }
  if (options.dim < kMinDim || options.dim > kMaxDim) {
    return usageError("--dim " + std::to_string(options.dim) + ": dimension must be 1 to 4");
  }
  Variant variant = variantFromPreset(*preset, options.dim);
  if (!options.gradient.empty()) {
    const auto gradient = findGradient(options.gradient);
    if (!gradient) {
      return usageError("--gradient '" + options.gradient +
                        "': unknown gradient (allowed: " + joinedGradientNames() + ")");
    }
    variant.gradient = *gradient;
  }
  if (!options.hash.empty()) {
    const auto hash = findHash(options.hash);
    if (!hash) {
      return usageError("--hash '" + options.hash +
                        "': unknown hash (allowed: " + joinedHashNames() + ")");
    }
    variant.hash = *hash;
  }
  if (!options.fade.empty()) {
    const auto fade = findFade(options.fade);
    if (!fade) {
      return usageError("--fade '" + options.fade +
                        "': unknown fade (allowed: " + joinedFadeNames() + ")");
    }
    variant.fade = *fade;
  }
  const auto split = findSplit(options.split);
  if (!split) {
    return usageError("--split '" + options.split +
                      "': unknown split (allowed: " + joinedSplitNames() + ")");
  }
  variant.split = *split;
  variant.seed = options.seed;
  NG_TRY(applyShaping(options.shaping, variant));
  const Status status = validate(variant);
  if (!status) {
    return usageError("--split " + options.split + ": " + status.error().message + " (variant " +
                      canonicalName(variant) + ")");
  }
  return variant;
}

Result<glm::ivec2> parseSize(const std::string& text, const std::string& option, int maxSide) {
  const std::size_t x = text.find('x');
  glm::ivec2 size{0, 0};
  const std::string range = "1 to " + std::to_string(maxSide);
  if (x == std::string::npos || !parseWhole(std::string_view(text).substr(0, x), size.x) ||
      !parseWhole(std::string_view(text).substr(x + 1), size.y)) {
    return usageError(option + " '" + text + "': expected WxH, e.g. 512x512, each side " + range);
  }
  if (size.x < 1 || size.y < 1 || size.x > maxSide || size.y > maxSide) {
    return usageError(option + " " + text + ": each side must be " + range);
  }
  return size;
}

Status checkOutputPath(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path == "-") return okStatus();
  const fs::path destination(path);
  const fs::path folder = destination.has_parent_path() ? destination.parent_path() : fs::path(".");
  std::error_code error;
  const std::string shown = option + " '" + path + "'";
  if (path.empty()) return usageError(option + ": the path is empty");
  if (fs::is_directory(destination, error)) return usageError(shown + ": is a directory");
  if (!fs::is_directory(folder, error)) {
    return usageError(shown + ": folder '" + folder.string() + "' does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0) {
    return usageError(shown + ": folder '" + folder.string() + "' is not writable");
  }
  return okStatus();
}

Result<double> parseFinite(const std::string& text, const std::string& option, bool positive) {
  double value = 0;
  if (!parseWhole(std::string_view(text), value)) {
    return usageError(option + " '" + text + "': not a number");
  }
  if (!std::isfinite(value)) return usageError(option + " " + text + ": must be finite");
  if (positive && !(value > 0)) return usageError(option + " " + text + ": must be greater than 0");
  return value;
}

Result<glm::dvec4> parseVector(const std::string& text, const std::string& option) {
  glm::dvec4 out{0.0};
  std::size_t start = 0;
  int count = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma - start);
    if (count == 4) return usageError(option + " '" + text + "': at most 4 components");
    auto value = parseFinite(part, option, false);
    if (!value) {
      return usageError(option + " '" + text + "': component " + std::to_string(count + 1) + " '" +
                        part + "' is not a finite number (expected x,y[,z[,w]])");
    }
    out[count++] = *value;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace noisegen::cli
