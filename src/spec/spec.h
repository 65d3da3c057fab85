// A noise variant: the value type every stage of the pipeline takes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "spec/shaping.h"
#include "util/result.h"

namespace noisegen {

enum class Gradient { sphere, edge, corner };
enum class Hash { perm, mod61, mod289, pcg };
enum class Fade { cubic, quintic };
enum class Split { compute, table, texture, factorized };

struct Spec {
  int dim = 3;
  Gradient gradient = Gradient::corner;
  Hash hash = Hash::mod61;
  Fade fade = Fade::quintic;
  Split split = Split::compute;
  std::uint32_t seed = 0;
  // Fractal, pattern, period, derivatives (spec/shaping.h); plain noise by default.
  Shaping shaping{};

  bool operator==(const Spec&) const = default;
};

inline constexpr int kMinDim = 1;
inline constexpr int kMaxDim = 4;

// d3-corner-mod61-quintic-compute, with "-s<seed>" appended when seed != 0
// and the shaping suffix (spec/shaping.h) when the noise is shaped.
std::string canonicalName(const Spec& spec);

// Parses a canonical name back exactly; the error names what was wrong.
Result<Spec> parseSpec(std::string_view name);

// Checks that the combination is supported; the error says why not (callers
// prefix the option it came from).
Status validate(const Spec& spec);

}  // namespace noisegen
