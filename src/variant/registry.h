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

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "util/error_text.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

namespace ref {
struct LatticePoint;
struct ValueGradient;
}  // namespace ref

// CPU reference functions a row carries (src/ref/).
// The lattice hash H of a corner, in [0, range).
using HashFunction = std::uint32_t (*)(const Variant& variant, const glm::ivec4& corner);
// One level h(x) of a nested hash, for x in [0, 2 range).
using NestStepFunction = std::uint32_t (*)(std::uint32_t x);
// The gradient of hash value v; components >= dim are 0.
using GradientFunction = glm::dvec4 (*)(const Variant& variant, std::uint32_t v);
// A fade curve or its derivative on [0, 1].
using FadeFunction = double (*)(double t);
// Every output word of a multi-output hash at a corner (pcg4d: four).
using HashWordsFunction = glm::uvec4 (*)(const Variant& variant, const glm::ivec4& corner);
// A family's noise at a point, and its value with the analytic gradient
// (with the variant's --period where the family has one).
using NoiseFunction = double (*)(const Variant& variant, const ref::LatticePoint& point);
using ValueGradientFunction = ref::ValueGradient (*)(const Variant& variant,
                                                     const ref::LatticePoint& point);
// Split factorized's lookup texel (zconst, zgrad, wgrad) at 2D lattice
// position cell + f (docs/variants.md "Splits").
using FactorTexelFunction = glm::dvec3 (*)(const Variant& variant, const glm::ivec2& cell,
                                           const glm::dvec2& f);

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
  // The chain runs with x innermost (Perlin's order); families that want the
  // highest dimension innermost (simplex, as Gustavson and webgl-noise
  // chain) hash the reversed coordinates.
  bool xInnermost;
  // Words per cell (1; 4 for pcg4d) and, for more than one, all of them.
  int wordCount;
  HashWordsFunction words;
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
  // Shaped variants (docs/splits.md "Fractal sums"): the lattice the fractal
  // and pattern templates read ("" for a split that takes the family's), and
  // for a split that pre-bakes a fractal sum, the fractal it reads instead
  // of templates/shaping/fractal.glsl and the texels of its bake.
  std::string_view shapedTemplate;
  std::string_view prebakedFractalTemplate;
  std::string_view prebakedFractalBakeTemplate;
  // Which lookup-texture options apply: --texels-per-unit (textures sampled
  // per lattice unit), --table-layout, --texture-format / --lookup.
  bool readsTexelDensity;
  bool readsTableLayout;
  bool readsTextures;
  // Distinct texture reads per evaluation (docs/splits.md; the bake sidecar
  // states it).
  int (*textureReads)(int dim, TableLayout layout);
};

// A gradient set as a family uses it. For simplex noise each set carries
// its radial kernel (r^2 - |d|^2)^4 and the scale of the sum.
struct FamilyGradient {
  Gradient gradient;
  int minDim;
  int maxDim;
  // The one hash the set is built for (webgl-noise's folds the 289 values
  // of mod289); nullopt for any hash.
  std::optional<Hash> onlyHash;
  // Defines ng_grad_vector(uint v); "" and nullptr keep the gradient row's.
  std::string_view templateFile;
  GradientFunction reference;
  // Simplex kernels, index dim - 1 (0 where the set does not apply).
  std::array<double, 4> radiusSquared;
  std::array<double, 4> scale;
  std::string_view description;
};

// A split as a family uses it: "" keeps the split row's bake template.
struct FamilySplit {
  Split split;
  std::string_view bakeTemplate;
};

struct FamilyInfo {
  Family value;
  std::string_view name;
  std::string_view description;
  int minDim;
  int maxDim;
  // The gradient sets it takes; empty when it has none (value noise), and
  // then the canonical name has no gradient word (likewise the fade word
  // without fades).
  std::span<const FamilyGradient> gradients;
  bool fades;
  std::span<const FamilySplit> splits;
  // Why the other splits, and --period where the family has no period, are
  // refused ("" when every split / a period applies).
  std::string_view splitReason;
  std::string_view periodReason;
  // Template slots (templates/README.md): the lattice helpers, the noise of a
  // cell ("{dim}" stands for the dimension), the shader form's main ("" for
  // templates/main/render.comp) and the shaped lattice (ng_lattice_vg).
  std::string_view latticeTemplate;
  std::string_view noiseTemplate;
  std::string_view renderTemplate;
  std::string_view shapedTemplate;
  // The shared shaped chain assembled before shapedTemplate, which then only
  // defines the corner term ng_vg_corner (templates/shaping/lattice.glsl for
  // the families that blend corner terms with the fade); "" where
  // shapedTemplate is the whole shaped noise.
  std::string_view shapedChainTemplate = "";
  // Its templates read the hash's range from the preamble: NG_HASH_WORD (a
  // full-word hash) or NG_HASH_MODULUS (M); the gradient family's templates
  // predate it and read their hash's own constants.
  bool hashDigits;
  NoiseFunction reference;
  ValueGradientFunction valueGradient;
  FactorTexelFunction factorTexel;  // nullptr without split factorized
  // Value 0 at every integer lattice point (the lattice's gradient terms).
  bool zeroAtLattice;
  // noise_n(p) == noise_{n+1}(p, 0) can hold (then the hash and gradient set
  // decide, GradientInfo::slices and HashInfo::sliceMaxDim).
  bool slices;
  // The hash's period is the noise's along each axis, and --period tiles.
  bool periodic;
  // A proven bound on |noise| for the variant (0 when there is no closed
  // form): the dimension for corner gradients, 1 for value noise.
  double (*absBound)(const Variant& variant);
};

// Cellular noise's outputs and distance metrics (docs/variants.md
// "cellular"); rows of their own like the axes above.
struct FeatureInfo {
  Feature value;
  std::string_view name;
  std::string_view description;
  // Reads the second-nearest point (the search runs until F2 is exact).
  bool readsSecond;
};

struct MetricInfo {
  Metric value;
  std::string_view name;
  std::string_view description;
};

// --jitter: how far a feature point may move from its cell's centre, as a
// fraction of the cell (each coordinate in 0.5 +- jitter / 2).
inline constexpr NumberRange kJitterRange{0, 1, false};

// Hashes that can place a cellular feature point: several words per cell
// (pcg4d) or a range below 2^32, whose chain gives more values.
bool cellularTakes(const HashInfo& hash);

std::span<const FeatureInfo> features();
std::span<const MetricInfo> metrics();
const FeatureInfo& info(Feature feature);
const MetricInfo& info(Metric metric);

struct Preset {
  std::string_view name;
  Gradient gradient;
  Hash hash;
  Fade fade;
  std::string_view description;
  Family family = Family::gradient;
};

std::span<const FamilyInfo> families();
std::span<const GradientInfo> gradients();
std::span<const HashInfo> hashes();
std::span<const FadeInfo> fades();
std::span<const SplitInfo> splits();
std::span<const Preset> presets();

const FamilyInfo& info(Family family);
const GradientInfo& info(Gradient gradient);
const HashInfo& info(Hash hash);
const FadeInfo& info(Fade fade);
const SplitInfo& info(Split split);

// The render shader a variant brings itself, used by every render form: a
// texture-based split's (split/render.comp) or a family's without row
// coefficients (simplex/render.comp); "" when it takes the form's own.
std::string_view ownRenderTemplate(const Variant& variant);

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

// The family's row for the variant's gradient set; nullptr when the family
// does not take it (or has no gradients).
const FamilyGradient* familyGradient(const Variant& variant);

// Whether a simplex variant's kernel is 0 outside its corner's simplices:
// r^2 at most the squared distance from a corner to the faces opposite it,
// 0.5 on the skewed lattice in 2D-4D and 1 on 1D's integers (docs/
// variants.md, "simplex"; tests/unit/simplex_star_test.cpp). Gustavson's
// 0.6 in 3D and 4D reaches past them. False for the other families.
bool simplexKernelEndsWithItsSimplices(const Variant& variant);

// The gradient template and reference the variant reads ("" / nullptr for a
// family without gradients).
std::string_view gradientTemplate(const Variant& variant);
GradientFunction gradientReference(const Variant& variant);

// The gradient and fade a family without that axis keeps in a Variant, so
// that one variant has one value (and one canonical name).
inline constexpr Gradient kUnusedGradient = Gradient::corner;
inline constexpr Fade kUnusedFade = Fade::quintic;

// Along each axis the noise repeats with this period: the hash's, for the
// families whose lattice is the integer grid; 0 when it does not repeat
// (pcg, or simplex's skewed lattice).
int latticePeriod(const Variant& variant);

// noise_n(p) == noise_{n+1}(p, 0) for this variant (at dim n) and the same
// variant at dim n + 1.
bool slicesIntoNextDim(const Variant& variant);

// The presets of the seed's comparison figure (the gradient family's).
std::vector<const Preset*> paperPresets();

// A variant from a preset with the given dimension (split compute, seed 0).
Variant variantFromPreset(const Preset& preset, int dim);

// Every supported variant at seed 0, in a fixed order (family, dim,
// gradient, hash, fade, split); the gradient family's first, in the order
// they had before there were families.
std::vector<Variant> allVariants();

}  // namespace noisegen
