// What a variant's noise is used for (docs/shaping.md): a fractal sum of
// octaves, a wood or marble pattern, a tiling period and analytic
// derivatives. Part of Variant; the defaults mean "plain noise", so canonical
// names of plain variants carry no suffix for it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen {

enum class Fractal { none, fbm, turbulence, ridged };
enum class Pattern { none, wood, marble };

inline constexpr int kMinOctaves = 1;
inline constexpr int kMaxOctaves = 16;
inline constexpr double kMinLacunarity = 1.0;
inline constexpr double kMaxLacunarity = 16.0;
inline constexpr double kMaxGain = 1.0;           // gain in (0, 1]
inline constexpr double kMaxPatternValue = 1000;  // frequency in (0, 1000], strength in [0, 1000]
inline constexpr int kMaxPcgPeriod = 65536;

struct Shaping {
  Fractal fractal = Fractal::none;
  int octaves = 4;
  double lacunarity = 2.0;
  double gain = 0.5;
  Pattern pattern = Pattern::none;
  // Rings (wood) or stripes (marble) per lattice unit, and how far the noise
  // moves them. Defaults per pattern: defaultPatternFrequency/Strength.
  double frequency = 0.0;
  double strength = 0.0;
  // Lattice period per axis; 0 everywhere means no --period. Components at
  // index >= dim are 0.
  std::array<int, 4> period{0, 0, 0, 0};
  bool derivatives = false;

  bool operator==(const Shaping&) const = default;
};

std::string_view fractalName(Fractal fractal);
std::string_view patternName(Pattern pattern);
std::optional<Fractal> findFractal(std::string_view name);
std::optional<Pattern> findPattern(std::string_view name);

double defaultPatternFrequency(Pattern pattern);
double defaultPatternStrength(Pattern pattern);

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
// names the option and the allowed range, e.g. "--octaves 0: must be 1 to 16".
Status validateShaping(const Variant& variant);

// The canonical-name suffix ("" for plain noise), e.g. "-fbm-o6-l2-g0.5-p16-deriv".
std::string shapingSuffix(const Shaping& shaping, int dim);

// Reads the suffix tokens of a canonical name (split on '-') back exactly;
// the error names the token.
Status parseShapingSuffix(std::span<const std::string_view> tokens, int dim, Shaping& out);

// The largest --period for a hash: its own period, or kMaxPcgPeriod for pcg.
int maxPeriod(const Variant& variant);

}  // namespace noisegen
