#include "cli/shaping_options.h"

#include <charconv>
#include <cmath>

#include "cli/common.h"
#include "variant/registry.h"

namespace noisegen::cli {
namespace {

bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

Result<double> number(const std::string& text, const std::string& option) {
  return parseFinite(text, option, false);
}

Status parsePeriod(const std::string& text, Variant& variant) {
  std::array<int, 4> period{0, 0, 0, 0};
  std::size_t start = 0;
  int count = 0;
  const std::string usage =
      "--period '" + text + "': expected P or one integer per axis (Px,Py,...)";
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    int value = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || count == 4) {
      return usageError(usage);
    }
    period[static_cast<std::size_t>(count++)] = value;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (count == 1) {
    for (int axis = 1; axis < variant.dim; ++axis)
      period[static_cast<std::size_t>(axis)] = period[0];
  } else if (count != variant.dim) {
    return usageError("--period '" + text + "': give one period or " + std::to_string(variant.dim) +
                      " (one per axis of dim " + std::to_string(variant.dim) + ")");
  }
  const int limit = maxPeriod(variant);
  for (int axis = 0; axis < variant.dim; ++axis) {
    const int p = period[static_cast<std::size_t>(axis)];
    if (p < 1 || p > limit) {
      return usageError("--period " + std::to_string(p) + ": must be 1 to " +
                        std::to_string(limit) + " for hash '" +
                        std::string(info(variant.hash).name) + "'");
    }
  }
  variant.shaping.period = period;
  return okStatus();
}

}  // namespace

void addShapingOptions(CLI::App& command, ShapingOptions& options) {
  options.fractalOption = command.add_option(
      "--fractal", options.fractal,
      "none, fbm, turbulence or ridged (default none; turbulence with --pattern marble)");
  options.octavesOption =
      command.add_option("--octaves", options.octaves, "Octaves of the fractal sum, 1 to 16")
          ->capture_default_str();
  options.lacunarityOption = command
                                 .add_option("--lacunarity", options.lacunarity,
                                             "Frequency ratio between octaves, 1 to 16")
                                 ->capture_default_str();
  options.gainOption =
      command.add_option("--gain", options.gain, "Amplitude ratio between octaves, (0, 1]")
          ->capture_default_str();
  command.add_option("--pattern", options.pattern, "none, wood or marble")->capture_default_str();
  command.add_option("--pattern-frequency", options.frequency,
                     "Rings (wood, default 4) or veins (marble, default 0.75) per lattice unit");
  command.add_option("--pattern-strength", options.strength,
                     "How far the noise moves rings (default 0.5) or veins (default 0.75)");
  command.add_option(
      "--period", options.period,
      "Tile: the lattice repeats every P cells (P, or Px,Py,...), 1 to the hash's period");
  command.add_flag("--derivatives", options.derivatives,
                   "Also output the analytic gradient (extra EXR/NPY channels, eval columns)");
}

Status applyShaping(const ShapingOptions& options, Variant& variant) {
  Shaping& s = variant.shaping;
  const auto pattern = findPattern(options.pattern);
  if (!pattern)
    return usageError("--pattern '" + options.pattern +
                      "': unknown pattern (allowed: none, wood, marble)");
  s.pattern = *pattern;
  std::string fractalText = options.fractal;
  if (fractalText.empty()) fractalText = s.pattern == Pattern::marble ? "turbulence" : "none";
  const auto fractal = findFractal(fractalText);
  if (!fractal) {
    return usageError("--fractal '" + fractalText +
                      "': unknown fractal (allowed: none, fbm, turbulence, ridged)");
  }
  s.fractal = *fractal;
  if (s.fractal == Fractal::none) {
    for (const CLI::Option* option :
         {options.octavesOption, options.lacunarityOption, options.gainOption}) {
      if (given(option)) {
        return usageError(option->get_name() + ": needs --fractal fbm, turbulence or ridged");
      }
    }
  } else {
    if (options.octaves < kMinOctaves || options.octaves > kMaxOctaves) {
      return usageError("--octaves " + std::to_string(options.octaves) + ": must be 1 to 16");
    }
    s.octaves = options.octaves;
    auto lacunarity = number(options.lacunarity, "--lacunarity");
    if (!lacunarity) return lacunarity.error();
    if (!(*lacunarity >= kMinLacunarity && *lacunarity <= kMaxLacunarity)) {
      return usageError("--lacunarity " + options.lacunarity + ": must be 1 to 16");
    }
    s.lacunarity = *lacunarity;
    auto gain = number(options.gain, "--gain");
    if (!gain) return gain.error();
    if (!(*gain > 0.0 && *gain <= kMaxGain)) {
      return usageError("--gain " + options.gain + ": must be greater than 0 and at most 1");
    }
    s.gain = *gain;
  }
  if (s.pattern != Pattern::none) {
    s.frequency = defaultPatternFrequency(s.pattern);
    s.strength = defaultPatternStrength(s.pattern);
    if (!options.frequency.empty()) {
      auto value = number(options.frequency, "--pattern-frequency");
      if (!value) return value.error();
      if (!(*value > 0.0 && *value <= kMaxPatternValue)) {
        return usageError("--pattern-frequency " + options.frequency +
                          ": must be greater than 0 and at most 1000");
      }
      s.frequency = *value;
    }
    if (!options.strength.empty()) {
      auto value = number(options.strength, "--pattern-strength");
      if (!value) return value.error();
      if (!(*value >= 0.0 && *value <= kMaxPatternValue)) {
        return usageError("--pattern-strength " + options.strength + ": must be 0 to 1000");
      }
      s.strength = *value;
    }
  } else if (!options.frequency.empty() || !options.strength.empty()) {
    return usageError(
        std::string(options.frequency.empty() ? "--pattern-strength" : "--pattern-frequency") +
        ": needs --pattern wood or marble");
  }
  if (!options.period.empty()) NG_TRY(parsePeriod(options.period, variant));
  s.derivatives = options.derivatives;
  return validateShaping(variant);
}

}  // namespace noisegen::cli
