// A noise variant: the value type every stage of the pipeline takes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "util/result.h"
#include "variant/shaping.h"

namespace noisegen {

// The noise family (docs/variants.md "Families"): lattice gradient noise
// (the seed's matrix), value noise, simplex noise, cellular (Worley) noise.
enum class Family { gradient, value, simplex, cellular };
// For cellular noise the gradient axis names the feature-point set instead:
// worley (a point per cell, uniform in its jittered box) or ashima
// (webgl-noise's 7x7 / 7x7x6 grid of mod289 values).
enum class Gradient { sphere, edge, corner, ashima, worley };
enum class Hash { perm, mod61, mod289, pcg, xxhash32, pcg4d };
enum class Fade { cubic, quintic };
enum class Split { compute, table, texture, factorized };

// Cellular noise (docs/variants.md "cellular"): what it returns, the
// distance it measures and how far the feature points move inside their cell.
enum class Feature { f1, f2, f2f1, cell };
enum class Metric { euclidean, squared, manhattan, chebyshev };

struct Cellular {
  Feature feature = Feature::f1;
  Metric metric = Metric::euclidean;
  // 0: every point at its cell's centre; 1: anywhere in the cell.
  double jitter = 1.0;

  bool operator==(const Cellular&) const = default;
};

struct Variant {
  int dim = 3;
  Gradient gradient = Gradient::corner;
  Hash hash = Hash::mod61;
  Fade fade = Fade::quintic;
  Split split = Split::compute;
  std::uint32_t seed = 0;
  // Fractal, pattern, period, derivatives (variant/shaping.h); plain noise by default.
  Shaping shaping{};
  // Last, so that aggregate initializations of the axes above keep their meaning.
  Family family = Family::gradient;
  // Read by the cellular family only; the defaults elsewhere.
  Cellular cellular{};

  bool operator==(const Variant&) const = default;
};

inline constexpr int kMinDim = 1;
inline constexpr int kMaxDim = 4;

// d3-corner-mod61-quintic-compute, with "-s<seed>" appended when seed != 0
// and the shaping suffix (variant/shaping.h) when the noise is shaped. The
// other families put their word after the dimension and leave out the axes
// they do not read: d3-value-mod61-quintic-compute (no gradients),
// d3-simplex-edge-perm-compute (no fade). Cellular noise puts its feature
// and metric where the fade would be and its jitter, when not 1, after the
// split: d3-cellular-worley-pcg4d-f1-euclidean-compute-j0.5.
std::string canonicalName(const Variant& variant);

// Why a family without fades takes none, in parentheses (errors say it).
std::string noFadeReason(Family family);

// Parses a canonical name back exactly; the error names what was wrong.
Result<Variant> parseVariant(std::string_view name);

// Checks that the combination is supported; the error says why not (callers
// prefix the option it came from).
Status validate(const Variant& variant);

}  // namespace noisegen
