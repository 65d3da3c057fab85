#include "variant/shaping.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "variant/registry.h"
#include "variant/variant.h"

namespace noisegen {
namespace {

constexpr std::array kFractals{
    FractalInfo{Fractal::none, "none", "plain noise"},
    FractalInfo{Fractal::fbm, "fbm", "fractal Brownian motion: the sum of octaves, in [-N, N]"},
    FractalInfo{Fractal::turbulence, "turbulence", "the sum of |octave|, in [0, N]"},
    FractalInfo{Fractal::ridged, "ridged", "Musgrave's ridged multifractal, in [0, 1]"},
};

// Defaults: wood has 1 ring per lattice unit of distance from its axis
// moved by 0.35; marble is sin(2 pi (f x + a t)), three veins per four
// lattice units moved by 0.75.
constexpr std::array kPatterns{
    PatternInfo{Pattern::none, "none", "no pattern", 0.0, 0.0},
    // About 11 rings across the default 8-unit frame (4 rings per unit drew
    // ~45, a fingerprint).
    PatternInfo{Pattern::wood, "wood", "noise-perturbed rings around an axis (z by default)", 1.0,
                0.35},
    PatternInfo{Pattern::marble, "marble", "sin(x + turbulence) veins", 0.75, 0.75},
};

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

std::string NumberRange::text() const {
  if (minExcluded) return "greater than " + formatNumber(min) + " and at most " + formatNumber(max);
  return formatNumber(min) + " to " + formatNumber(max);
}

std::span<const FractalInfo> fractals() { return kFractals; }
std::span<const PatternInfo> patterns() { return kPatterns; }
const FractalInfo& info(Fractal fractal) { return kFractals[static_cast<std::size_t>(fractal)]; }
const PatternInfo& info(Pattern pattern) { return kPatterns[static_cast<std::size_t>(pattern)]; }

std::string_view fractalName(Fractal fractal) { return info(fractal).name; }
std::string_view patternName(Pattern pattern) { return info(pattern).name; }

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

std::string messageNumber(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, ptr) : "nan";
}

Status checkPeriodValue(const Variant& variant, long long period) {
  const FamilyInfo& family = info(variant.family);
  if (!family.periodic) {
    return usageError(field("period") + ": " + std::string(family.name) +
                      " noise does not tile: " + std::string(family.periodReason));
  }
  const int limit = maxPeriod(variant);
  if (period >= 1 && period <= limit) return okStatus();
  return usageError(field("period") + " " + std::to_string(period) + ": must be 1 to " +
                    std::to_string(limit) + " for hash '" + std::string(info(variant.hash).name) +
                    "'");
}

int maxPeriod(const Variant& variant) {
  const int period = info(variant.hash).period;
  return period > 0 ? period : kMaxPcgPeriod;
}

namespace {

// What the texture-based splits can shape (docs/splits.md "Fractal sums"):
// a fractal sum and a pattern, which read only the noise's values; split
// `texture` pre-bakes the whole sum into its one texture, `factorized`
// samples its one texture per octave. Table's textures replace the corner
// gradients, which the shaped lattice does not read.
Status checkSplitShaping(const Variant& variant) {
  const Shaping& s = variant.shaping;
  const std::string split = "split '" + std::string(info(variant.split).name) + "'";
  if (variant.split == Split::table) {
    return usageError(field("split") +
                      " table: fractal, pattern, period and derivatives need "
                      "split 'compute' (or 'texture', 'factorized' for fractals and patterns)");
  }
  if (s.derivatives) {
    return usageError(field("derivatives") + ": " + split +
                      " stores only the noise's values in its textures; derivatives need "
                      "split 'compute'");
  }
  if (hasPeriod(s)) {
    return usageError(field("period") + ": " + split + " tiles at the hash's own period " +
                      std::to_string(info(variant.hash).period) +
                      " (its textures'); --period needs split 'compute'");
  }
  if (variant.split == Split::texture && s.fractal != Fractal::none && s.octaves > 1 &&
      integerLacunarity(s) == 0) {
    return usageError(field("lacunarity") + " " + messageNumber(s.lacunarity) + ": " + split +
                      " pre-bakes the fractal sum over the hash period P, which holds the sum "
                      "only for a whole-number lacunarity L (octave k's period P / L^k must "
                      "divide P)");
  }
  return okStatus();
}

}  // namespace

Status validateShaping(const Variant& variant) {
  const Shaping& s = variant.shaping;
  if (!isShaped(s)) return okStatus();
  if (variant.split != Split::compute) NG_TRY(checkSplitShaping(variant));
  const auto outside = [](std::string_view name, const std::string& value,
                          const NumberRange& range) {
    return usageError(field(name) + " " + value + ": must be " + range.text());
  };
  if (s.fractal != Fractal::none) {
    if (!kOctaveRange.contains(s.octaves)) {
      return outside("octaves", std::to_string(s.octaves), kOctaveRange);
    }
    if (!kLacunarityRange.contains(s.lacunarity)) {
      return outside("lacunarity", messageNumber(s.lacunarity), kLacunarityRange);
    }
    if (!kGainRange.contains(s.gain)) return outside("gain", messageNumber(s.gain), kGainRange);
  } else if (!(s.octaves == 4 && s.lacunarity == 2.0 && s.gain == 0.5)) {
    return usageError(field("octaves") + "/" + field("lacunarity") + "/" + field("gain") +
                      ": need " + field("fractal") + " fbm, turbulence or ridged");
  }
  if (s.pattern != Pattern::none) {
    if (!kPatternFrequencyRange.contains(s.frequency)) {
      return outside("pattern-frequency", messageNumber(s.frequency), kPatternFrequencyRange);
    }
    if (!kPatternStrengthRange.contains(s.strength)) {
      return outside("pattern-strength", messageNumber(s.strength), kPatternStrengthRange);
    }
    if (s.derivatives) {
      return usageError(field("derivatives") + ": not available with " + field("pattern") +
                        " (a pattern is a colour)");
    }
    if (s.patternAxis < 0 || s.patternAxis > 2) {
      return usageError(field("pattern-axis") + ": must be x, y or z");
    }
    if (s.pattern != Pattern::wood && s.patternAxis != 2) {
      return usageError(field("pattern-axis") + ": needs " + field("pattern") + " wood");
    }
    if (hasPeriod(s) && s.pattern == Pattern::wood) {
      return usageError(field("period") + ": wood's rings around the " +
                        std::string(1, "xyz"[s.patternAxis]) +
                        " axis grow with the distance from it and never repeat, so wood "
                        "cannot tile");
    }
    if (hasPeriod(s) && s.pattern == Pattern::marble) {
      const double veins = s.frequency * s.period[0];
      if (veins != std::floor(veins)) {
        return usageError(field("period") + " " + std::to_string(s.period[0]) +
                          ": marble's veins repeat every 1 / " + field("pattern-frequency") +
                          " along x, and " + messageNumber(s.frequency) + " x " +
                          std::to_string(s.period[0]) + " = " + messageNumber(veins) +
                          " is not a whole number, so it would not tile");
      }
    }
  } else if (s.patternAxis != 2) {
    return usageError(field("pattern-axis") + ": needs " + field("pattern") + " wood");
  } else if (s.frequency != 0.0 || s.strength != 0.0) {
    return usageError(field("pattern-frequency") + "/" + field("pattern-strength") + ": need " +
                      field("pattern") + " wood or marble");
  }
  if (hasPeriod(s)) {
    for (int axis = 0; axis < 4; ++axis) {
      const int p = s.period[axis];
      if (axis >= variant.dim) {
        if (p != 0) {
          return usageError(field("period") + ": give 1 or dim (" + std::to_string(variant.dim) +
                            ") values");
        }
        continue;
      }
      NG_TRY(checkPeriodValue(variant, p));
    }
    if (s.fractal != Fractal::none && s.octaves > 1 && integerLacunarity(s) == 0) {
      return usageError(field("period") + ": a fractal sum tiles only with an integer " +
                        field("lacunarity") + " (got " + messageNumber(s.lacunarity) + ")");
    }
  } else {
    for (int axis = 1; axis < 4; ++axis) {
      if (s.period[axis] != 0)
        return usageError(field("period") + ": the first axis has no period");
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
    if (s.patternAxis != 2) out += std::string("-axis") + "xyz"[s.patternAxis];
  }
  if (hasPeriod(s)) out += "-p" + periodText(s, dim);
  if (s.derivatives) out += "-deriv";
  return out;
}

Status parseShapingSuffix(std::span<const std::string_view> tokens, int dim, Shaping& out) {
  Shaping s;
  std::size_t i = 0;
  // A group (fbm-o4-l2-g0.5, wood-f4-a0.5) whose tokens run out says in
  // words which parameters are missing.
  const auto endsEarly = [&](std::string_view group, std::span<const char* const> missing) {
    std::string words;
    for (std::size_t k = 0; k < missing.size(); ++k) {
      words += (k == 0 ? "" : k + 1 == missing.size() ? " and " : ", ") + std::string(missing[k]);
    }
    return usageError("the " + std::string(group) + " suffix ends early: missing " + words);
  };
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
  // How many of the group's parameters follow the group's name, in order.
  const auto present = [&](std::string_view prefixes) {
    std::size_t k = 0;
    while (k < prefixes.size() && i + 1 + k < tokens.size()) {
      const std::string_view token = tokens[i + 1 + k];
      if (token.size() < 2 || token[0] != prefixes[k] || token[1] < '0' || token[1] > '9') break;
      ++k;
    }
    return k;
  };
  const auto named = [&](auto rows) -> decltype(&rows[0]) {
    for (const auto& row : rows) {
      if (i < tokens.size() && row.name == tokens[i] && row.name != "none") return &row;
    }
    return nullptr;
  };
  if (const FractalInfo* fractal = named(fractals())) {
    static constexpr const char* kParts[] = {"the octaves (o<octaves>)",
                                             "the lacunarity (l<number>)", "the gain (g<number>)"};
    const std::size_t found = present("olg");
    if (found < 3) return endsEarly(fractal->name, std::span(kParts).subspan(found));
    s.fractal = fractal->value;
    ++i;
    if (tokens[i].size() < 2 || tokens[i][0] != 'o' ||
        !parseCanonicalWhole(tokens[i].substr(1), s.octaves)) {
      return suffixError(tokens[i], "expected o<octaves>, e.g. o4");
    }
    ++i;
    NG_TRY(numberAfter('l', s.lacunarity));
    NG_TRY(numberAfter('g', s.gain));
  }
  if (const PatternInfo* pattern = named(patterns())) {
    static constexpr const char* kParts[] = {"the frequency (f<number>)",
                                             "the strength (a<number>)"};
    const std::size_t found = present("fa");
    if (found < 2) return endsEarly(pattern->name, std::span(kParts).subspan(found));
    s.pattern = pattern->value;
    ++i;
    NG_TRY(numberAfter('f', s.frequency));
    NG_TRY(numberAfter('a', s.strength));
    // The ring axis, when it is not z (the default, never spelled).
    if (i < tokens.size() && (tokens[i] == "axisx" || tokens[i] == "axisy")) {
      s.patternAxis = tokens[i] == "axisx" ? 0 : 1;
      ++i;
    }
  }
  if (i < tokens.size() && tokens[i].size() >= 2 && tokens[i][0] == 'p') {
    const std::string_view text = tokens[i].substr(1);
    std::size_t start = 0;
    int axis = 0;
    while (true) {
      const std::size_t x = text.find('x', start);
      const std::string_view part = text.substr(start, x == std::string_view::npos ? x : x - start);
      if (axis >= dim || !parseCanonicalWhole(part, s.period[static_cast<std::size_t>(axis)])) {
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
                       "wood|marble-f<frequency>-a<strength>[-axisx|-axisy], p<period>, deriv)");
  }
  out = s;
  return okStatus();
}

}  // namespace noisegen
