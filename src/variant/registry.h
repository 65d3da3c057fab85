// The one table of variant axes and presets. Each axis value is one row
// carrying everything noisegen knows about it: its name and help text, the
// template files that implement it on the GPU, the CPU reference function that
// implements it independently (src/ref/), and its capabilities (period, slice
// property, nesting, which splits it allows). Validation, `noisegen list`, the
// command line's help and allowed lists, error messages, template assembly and
// the docs' tables all read these rows, so adding a hash is one row here, its
// template (templates/README.md says what it must define) and its reference
// function.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "util/error_text.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// CPU reference functions a row carries (src/ref/).
// The lattice hash H of a corner, in [0, range).
using HashFunction = std::uint32_t (*)(const Variant& variant, const glm::ivec4& corner);
// One level h(x) of a nested hash, for x in [0, 2 range).
using NestStepFunction = std::uint32_t (*)(std::uint32_t x);
// The gradient of hash value v; components >= dim are 0.
using GradientFunction = glm::dvec4 (*)(const Variant& variant, std::uint32_t v);
// A fade curve or its derivative on [0, 1].
using FadeFunction = double (*)(double t);

struct GradientInfo {
  Gradient value;
  std::string_view name;
  std::string_view description;
  // Defines ng_grad_vector(uint v) (templates/README.md).
  std::string_view templateFile;
  GradientFunction reference;
  // Reads the sphere table of templates/tables.glsl.
  bool readsTables;
  // An axis reads the same hash digits in every dimension, so a slice of
  // n+1-dimensional noise at an integer coordinate is n-dimensional noise
  // (with a hash whose missing coordinates count as 0).
  bool slices;
};

struct HashInfo {
  Hash value;
  std::string_view name;
  std::string_view description;
  // Defines ng_hash() or, for a nested hash, NG_HASH_RANGE and ng_hash_step();
  // then the skeleton ("" for none) supplies the rest (templates/README.md).
  std::string_view templateFile;
  std::string_view skeletonFile;
  HashFunction reference;
  // Nested hashes: one level of the chain; nullptr otherwise.
  NestStepFunction nestStep;
  // M: hash values lie in [0, M). 2^32 for the full-word hashes.
  std::uint64_t range;
  // The noise repeats with this period along each axis; 0 when it does not
  // repeat within the 32-bit lattice.
  int period;
  // Nested chain h(X + h(Y + ...)) with the highest dimension innermost.
  bool nested;
  // With corner gradients, noise_n(p) == noise_{n+1}(p, 0) for n + 1 <= sliceMaxDim.
  // 0 means the property is not promised at all.
  int sliceMaxDim;
  // Table indices come from the low bits (Perlin's h & 15) instead of the
  // leading binary digits of v / M.
  bool lowBitIndex;
  // Reads Perlin's permutation (templates/tables.glsl; split table's textures).
  bool readsPermutation;
};

struct FadeInfo {
  Fade value;
  std::string_view name;
  std::string_view description;
  FadeFunction reference;
  FadeFunction derivative;
};

// Layout of split `table`'s textures (templates/split/table.glsl): GPU Gems 2
// ch. 26's optimized layout (2D permutation texture + combined
// permutation-gradient table) or the plain permutation + gradient tables.
enum class TableLayout { gems, plain };

// What a split needs from the rest of the variant.
enum class SplitNeed {
  nothing,
  permutation,  // a hash that reads Perlin's permutation (its tables become textures)
  period,       // a hash with a period (the texture wraps over it)
  nesting,      // a nested hash (Olano's factorization is a shift in y)
};

struct SplitInfo {
  Split value;
  std::string_view name;
  std::string_view description;
  // True when the split evaluates the same float arithmetic as `compute`
  // (tables read from textures give the same values); false when it
  // approximates the noise through filtered textures (docs/splits.md).
  bool exact;
  int minDim;
  int maxDim;
  SplitNeed need;
  // Template slots the split fills instead of the defaults ("" keeps them):
  // the corners' gradients (before lattice.glsl), the noise of a cell, the
  // render shader's main, and the texels of its lookup textures (bake).
  std::string_view cornerTemplate;
  std::string_view noiseTemplate;
  std::string_view renderTemplate;
  std::string_view bakeTemplate;
  // The bake template evaluates the cell noise (ng_noise_lattice) it stores.
  bool bakeReadsNoise;
  // Which lookup-texture options apply: --texels-per-unit (textures sampled
  // per lattice unit), --table-layout, --texture-format / --lookup.
  bool readsTexelDensity;
  bool readsTableLayout;
  bool readsTextures;
  // Distinct texture reads per evaluation (docs/splits.md; the bake sidecar
  // states it).
  int (*textureReads)(int dim, TableLayout layout);
};

struct Preset {
  std::string_view name;
  Gradient gradient;
  Hash hash;
  Fade fade;
  std::string_view description;
};

std::span<const GradientInfo> gradients();
std::span<const HashInfo> hashes();
std::span<const FadeInfo> fades();
std::span<const SplitInfo> splits();
std::span<const Preset> presets();

const GradientInfo& info(Gradient gradient);
const HashInfo& info(Hash hash);
const FadeInfo& info(Fade fade);
const SplitInfo& info(Split split);

// Every row type above (and the smaller tables elsewhere: fractals, patterns,
// formats) has `name` and `description`; one lookup serves them all.
template <typename Row>
std::string joinedNames(std::span<const Row> rows) {
  std::string out;
  for (const Row& row : rows) {
    if (!out.empty()) out += ", ";
    out += row.name;
  }
  return out;
}

// The row named `name`, or a usage error naming the field:
// "{hash} 'foo': unknown hash (allowed: perm, mod61, mod289, pcg)".
template <typename Row>
Result<const Row*> findNamed(std::span<const Row> rows, std::string_view name,
                             std::string_view fieldName, std::string_view what) {
  for (const Row& row : rows) {
    if (row.name == name) return &row;
  }
  return usageError(field(fieldName) + " " + quoteToken(name) + ": unknown " + std::string(what) +
                    " (allowed: " + joinedNames(rows) + ")");
}

// The hashes for which `need` holds, as "mod61 or mod289" (for the reason a
// split is refused, so the message follows the table).
std::string hashesThatMeet(SplitNeed need);
// Whether `hash` meets `need`.
bool meets(const HashInfo& hash, SplitNeed need);

// A variant from a preset with the given dimension (split compute, seed 0).
Variant variantFromPreset(const Preset& preset, int dim);

// Every supported variant at seed 0, in a fixed order (dim, gradient, hash, fade, split).
std::vector<Variant> allVariants();

}  // namespace noisegen
