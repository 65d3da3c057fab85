#include "variant/shaping.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "variant/registry.h"
#include "variant/variant.h"

namespace noisegen {
namespace {

constexpr std::array<std::string_view, 4> kFractalNames{"none", "fbm", "turbulence", "ridged"};
constexpr std::array<std::string_view, 3> kPatternNames{"none", "wood", "marble"};

// Digits only, no sign, no leading zeros.
bool parseCanonicalInt(std::string_view text, int& out) {
  if (text.empty() || (text.size() > 1 && text[0] == '0')) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// A number in exactly the spelling formatNumber() writes.
bool parseCanonicalNumber(std::string_view text, double& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out) &&
         formatNumber(out) == text;
}

std::string periodText(const Shaping& shaping, int dim) {
  bool uniform = true;
  for (int axis = 1; axis < dim; ++axis)
    uniform = uniform && shaping.period[axis] == shaping.period[0];
  std::string text = std::to_string(shaping.period[0]);
  if (!uniform) {
    for (int axis = 1; axis < dim; ++axis) text += "x" + std::to_string(shaping.period[axis]);
  }
  return text;
}

Error suffixError(std::string_view token, const std::string& why) {
  return usageError("suffix '" + std::string(token) + "': " + why);
}

}  // namespace

std::string_view fractalName(Fractal fractal) {
  return kFractalNames[static_cast<std::size_t>(fractal)];
}
std::string_view patternName(Pattern pattern) {
  return kPatternNames[static_cast<std::size_t>(pattern)];
}

std::optional<Fractal> findFractal(std::string_view name) {
  for (std::size_t i = 0; i < kFractalNames.size(); ++i) {
    if (kFractalNames[i] == name) return static_cast<Fractal>(i);
  }
  return std::nullopt;
}

std::optional<Pattern> findPattern(std::string_view name) {
  for (std::size_t i = 0; i < kPatternNames.size(); ++i) {
    if (kPatternNames[i] == name) return static_cast<Pattern>(i);
  }
  return std::nullopt;
}

double defaultPatternFrequency(Pattern pattern) {
  switch (pattern) {
    case Pattern::wood:
      return 4.0;  // rings per lattice unit of distance from the z axis
    case Pattern::marble:
      return 0.75;  // sin(2 pi (f x + a t)): three veins per four lattice units
    case Pattern::none:
      break;
  }
  return 0.0;
}

double defaultPatternStrength(Pattern pattern) {
  switch (pattern) {
    case Pattern::wood:
      return 0.5;
    case Pattern::marble:
      return 0.75;
    case Pattern::none:
      break;
  }
  return 0.0;
}

bool hasPeriod(const Shaping& shaping) { return shaping.period[0] != 0; }

bool isShaped(const Shaping& shaping) { return !(shaping == Shaping{}); }

int integerLacunarity(const Shaping& shaping) {
  const double l = shaping.lacunarity;
  return l == std::floor(l) ? static_cast<int>(l) : 0;
}

int outputChannels(const Shaping& shaping, int dim) {
  if (shaping.pattern != Pattern::none) return 3;
  return shaping.derivatives ? 1 + dim : 1;
}

std::vector<std::string> channelNames(const Shaping& shaping, int dim) {
  if (shaping.pattern != Pattern::none) return {"R", "G", "B"};
  std::vector<std::string> names{"Y"};
  if (shaping.derivatives) {
    const char* axes[] = {"x", "y", "z", "w"};
    for (int axis = 0; axis < dim; ++axis) names.push_back(std::string("dYd") + axes[axis]);
  }
  return names;
}

std::string formatNumber(double value) {
  char buffer[512];
  const auto [ptr, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  if (ec != std::errc()) return "nan";
  return std::string(buffer, ptr);
}

int maxPeriod(const Variant& variant) {
  const int period = info(variant.hash).period;
  return period > 0 ? period : kMaxPcgPeriod;
}

Status validateShaping(const Variant& variant) {
  const Shaping& s = variant.shaping;
  if (!isShaped(s)) return okStatus();
  if (variant.split != Split::compute) {
    return usageError("--split " + std::string(info(variant.split).name) +
                      ": fractal, pattern, period and derivatives need split 'compute'");
  }
  if (s.fractal != Fractal::none) {
    if (s.octaves < kMinOctaves || s.octaves > kMaxOctaves) {
      return usageError("--octaves " + std::to_string(s.octaves) + ": must be 1 to 16");
    }
    if (!(s.lacunarity >= kMinLacunarity && s.lacunarity <= kMaxLacunarity)) {
      return usageError("--lacunarity " + formatNumber(s.lacunarity) + ": must be 1 to 16");
    }
    if (!(s.gain > 0.0 && s.gain <= kMaxGain)) {
      return usageError("--gain " + formatNumber(s.gain) +
                        ": must be greater than 0 and at most 1");
    }
  } else if (!(s.octaves == 4 && s.lacunarity == 2.0 && s.gain == 0.5)) {
    return usageError("--octaves/--lacunarity/--gain: need --fractal fbm, turbulence or ridged");
  }
  if (s.pattern != Pattern::none) {
    if (!(s.frequency > 0.0 && s.frequency <= kMaxPatternValue)) {
      return usageError("--pattern-frequency " + formatNumber(s.frequency) +
                        ": must be greater than 0 and at most 1000");
    }
    if (!(s.strength >= 0.0 && s.strength <= kMaxPatternValue)) {
      return usageError("--pattern-strength " + formatNumber(s.strength) + ": must be 0 to 1000");
    }
    if (s.derivatives) {
      return usageError("--derivatives: not available with --pattern (a pattern is a colour)");
    }
  } else if (s.frequency != 0.0 || s.strength != 0.0) {
    return usageError("--pattern-frequency/--pattern-strength: need --pattern wood or marble");
  }
  if (hasPeriod(s)) {
    const int limit = maxPeriod(variant);
    for (int axis = 0; axis < 4; ++axis) {
      const int p = s.period[axis];
      if (axis >= variant.dim) {
        if (p != 0)
          return usageError("--period: give 1 or dim (" + std::to_string(variant.dim) + ") values");
        continue;
      }
      if (p < 1 || p > limit) {
        return usageError("--period " + std::to_string(p) + ": must be 1 to " +
                          std::to_string(limit) + " for hash '" +
                          std::string(info(variant.hash).name) + "'");
      }
    }
    if (s.fractal != Fractal::none && s.octaves > 1 && integerLacunarity(s) == 0) {
      return usageError("--period: a fractal sum tiles only with an integer --lacunarity (got " +
                        formatNumber(s.lacunarity) + ")");
    }
  } else {
    for (int axis = 1; axis < 4; ++axis) {
      if (s.period[axis] != 0) return usageError("--period: the first axis has no period");
    }
  }
  return okStatus();
}

std::string shapingSuffix(const Shaping& s, int dim) {
  std::string out;
  if (s.fractal != Fractal::none) {
    out += "-" + std::string(fractalName(s.fractal)) + "-o" + std::to_string(s.octaves) + "-l" +
           formatNumber(s.lacunarity) + "-g" + formatNumber(s.gain);
  }
  if (s.pattern != Pattern::none) {
    out += "-" + std::string(patternName(s.pattern)) + "-f" + formatNumber(s.frequency) + "-a" +
           formatNumber(s.strength);
  }
  if (hasPeriod(s)) out += "-p" + periodText(s, dim);
  if (s.derivatives) out += "-deriv";
  return out;
}

Status parseShapingSuffix(std::span<const std::string_view> tokens, int dim, Shaping& out) {
  Shaping s;
  std::size_t i = 0;
  const auto numberAfter = [&](char prefix, double& value) -> Status {
    if (i >= tokens.size() || tokens[i].size() < 2 || tokens[i][0] != prefix ||
        !parseCanonicalNumber(tokens[i].substr(1), value)) {
      const std::string_view token = i < tokens.size() ? tokens[i] : std::string_view("(end)");
      return suffixError(token,
                         std::string("expected ") + prefix + "<number>, e.g. " + prefix + "2");
    }
    ++i;
    return okStatus();
  };
  if (i < tokens.size()) {
    if (const auto fractal = findFractal(tokens[i]); fractal && *fractal != Fractal::none) {
      s.fractal = *fractal;
      ++i;
      if (i >= tokens.size() || tokens[i].size() < 2 || tokens[i][0] != 'o' ||
          !parseCanonicalInt(tokens[i].substr(1), s.octaves)) {
        return suffixError(i < tokens.size() ? tokens[i] : "(end)", "expected o<octaves>, e.g. o4");
      }
      ++i;
      NG_TRY(numberAfter('l', s.lacunarity));
      NG_TRY(numberAfter('g', s.gain));
    }
  }
  if (i < tokens.size()) {
    if (const auto pattern = findPattern(tokens[i]); pattern && *pattern != Pattern::none) {
      s.pattern = *pattern;
      ++i;
      NG_TRY(numberAfter('f', s.frequency));
      NG_TRY(numberAfter('a', s.strength));
    }
  }
  if (i < tokens.size() && tokens[i].size() >= 2 && tokens[i][0] == 'p') {
    const std::string_view text = tokens[i].substr(1);
    std::size_t start = 0;
    int axis = 0;
    while (true) {
      const std::size_t x = text.find('x', start);
      const std::string_view part = text.substr(start, x == std::string_view::npos ? x : x - start);
      if (axis >= dim || !parseCanonicalInt(part, s.period[static_cast<std::size_t>(axis)])) {
        return suffixError(tokens[i],
                           "expected p<period> or one period per axis, e.g. p16 or p16x8");
      }
      ++axis;
      if (x == std::string_view::npos) break;
      start = x + 1;
    }
    if (axis == 1) {
      for (int k = 1; k < dim; ++k) s.period[static_cast<std::size_t>(k)] = s.period[0];
    } else if (axis != dim) {
      return suffixError(tokens[i],
                         "give one period, or one per axis (" + std::to_string(dim) + ")");
    }
    ++i;
    // The canonical spelling is p<P> when every axis agrees.
    if (periodText(s, dim) != text) return suffixError(tokens[i - 1], "not the canonical spelling");
  }
  if (i < tokens.size() && tokens[i] == "deriv") {
    s.derivatives = true;
    ++i;
  }
  if (i < tokens.size()) {
    return suffixError(tokens[i],
                       "unknown or out of order (expected, in order: s<seed>, "
                       "fbm|turbulence|ridged-o<octaves>-l<lacunarity>-g<gain>, "
                       "wood|marble-f<frequency>-a<strength>, p<period>, deriv)");
  }
  out = s;
  return okStatus();
}

}  // namespace noisegen
