// A noise variant: the value type every stage of the pipeline takes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "util/result.h"
#include "variant/shaping.h"

namespace noisegen {

// The noise family (docs/variants.md "Families"): lattice gradient noise
// (the seed's matrix), value noise, simplex noise.
enum class Family { gradient, value, simplex };
enum class Gradient { sphere, edge, corner, ashima };
enum class Hash { perm, mod61, mod289, pcg, xxhash32, pcg4d };
enum class Fade { cubic, quintic };
enum class Split { compute, table, texture, factorized };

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

  bool operator==(const Variant&) const = default;
};

inline constexpr int kMinDim = 1;
inline constexpr int kMaxDim = 4;

// d3-corner-mod61-quintic-compute, with "-s<seed>" appended when seed != 0
// and the shaping suffix (variant/shaping.h) when the noise is shaped. The
// other families put their word after the dimension and leave out the axes
// they do not read: d3-value-mod61-quintic-compute (no gradients),
// d3-simplex-edge-perm-compute (no fade).
std::string canonicalName(const Variant& variant);

// Parses a canonical name back exactly; the error names what was wrong.
Result<Variant> parseVariant(std::string_view name);

// Checks that the combination is supported; the error says why not (callers
// prefix the option it came from).
Status validate(const Variant& variant);

}  // namespace noisegen
