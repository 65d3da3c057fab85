// What a variant's noise is used for (docs/shaping.md): a fractal sum of
// octaves, a wood or marble pattern, a tiling period and analytic
// derivatives. Part of Variant; the defaults mean "plain noise", so canonical
// names of plain variants carry no suffix for it.
#pragma once

#include <array>
#include <charconv>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen {

enum class Fractal { none, fbm, turbulence, ridged };
enum class Pattern { none, wood, marble };

// The allowed values of a number option, written once: validation, error
// messages and help text all read it ("must be 1 to 16").
struct NumberRange {
  double min;
  double max;
  bool minExcluded;  // (min, max] instead of [min, max]

  bool contains(double value) const {
    return (minExcluded ? value > min : value >= min) && value <= max;
  }
  // "1 to 16", or "greater than 0 and at most 1" when min is excluded.
  std::string text() const;
};

inline constexpr NumberRange kOctaveRange{1, 16, false};
inline constexpr NumberRange kLacunarityRange{1, 16, false};
inline constexpr NumberRange kGainRange{0, 1, true};
// Rings (wood) or veins (marble) per lattice unit, and how far noise moves them.
inline constexpr NumberRange kPatternFrequencyRange{0, 1000, true};
inline constexpr NumberRange kPatternStrengthRange{0, 1000, false};
// The largest --period of a hash without a period of its own (pcg).
inline constexpr int kMaxPcgPeriod = 65536;

struct FractalInfo {
  Fractal value;
  std::string_view name;
  std::string_view description;
};

struct PatternInfo {
  Pattern value;
  std::string_view name;
  std::string_view description;
  double defaultFrequency;
  double defaultStrength;
};

std::span<const FractalInfo> fractals();
std::span<const PatternInfo> patterns();
const FractalInfo& info(Fractal fractal);
const PatternInfo& info(Pattern pattern);

struct Shaping {
  Fractal fractal = Fractal::none;
  int octaves = 4;
  double lacunarity = 2.0;
  double gain = 0.5;
  Pattern pattern = Pattern::none;
  // Rings (wood) or stripes (marble) per lattice unit, and how far the noise
  // moves them. Defaults per pattern: PatternInfo.
  double frequency = 0.0;
  double strength = 0.0;
  // Wood: the axis its rings go around (0 x, 1 y, 2 z). z gives end grain in
  // the xy plane; x or y side grain (planks).
  int patternAxis = 2;
  // Lattice period per axis; 0 everywhere means no --period. Components at
  // index >= dim are 0.
  std::array<int, 4> period{0, 0, 0, 0};
  bool derivatives = false;

  bool operator==(const Shaping&) const = default;
};

std::string_view fractalName(Fractal fractal);
std::string_view patternName(Pattern pattern);

bool hasPeriod(const Shaping& shaping);
// Whether anything differs from plain noise (the shader then uses the
// templates/shaping/ path).
bool isShaped(const Shaping& shaping);
// Lacunarity as an integer when it is one (fractal cells stay exact), else 0.
int integerLacunarity(const Shaping& shaping);

// Values per sample: 3 (R, G, B) for a pattern, 1 + dim with derivatives
// (value, d/dx, ...), else 1.
int outputChannels(const Shaping& shaping, int dim);
// Their names: {"Y"}, {"R", "G", "B"} or {"Y", "dYdx", "dYdy", ...}.
std::vector<std::string> channelNames(const Shaping& shaping, int dim);

// The shortest decimal that reads back as exactly `value` (fixed notation, so
// no '-' or 'e' appears in a canonical name).
std::string formatNumber(double value);

struct Variant;

// Checks the shaping options against the rest of the variant; the error
// names the field and the allowed range, e.g. "{octaves} 0: must be 1 to 16".
Status validateShaping(const Variant& variant);

// The canonical-name suffix ("" for plain noise), e.g. "-fbm-o6-l2-g0.5-p16-deriv".
std::string shapingSuffix(const Shaping& shaping, int dim);

// Reads the suffix tokens of a canonical name (split on '-') back exactly;
// the error names the token.
Status parseShapingSuffix(std::span<const std::string_view> tokens, int dim, Shaping& out);

// The largest --period for a hash: its own period, or kMaxPcgPeriod for pcg.
int maxPeriod(const Variant& variant);

// One period's value against the variant's hash: "{period} 62: must be 1 to
// 61 for hash 'mod61'".
Status checkPeriodValue(const Variant& variant, long long period);

// A whole number spelled as canonical names spell it: digits only, no sign,
// no leading zeros, so a name parses back to exactly itself.
template <typename Int>
bool parseCanonicalWhole(std::string_view text, Int& out) {
  if (text.empty() || (text.size() > 1 && text[0] == '0')) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// A number as an error message shows it: the shortest spelling that reads
// back exactly ("0.5", "1e+99").
std::string messageNumber(double value);

}  // namespace noisegen
