#include "variant/registry.h"

#include <algorithm>
#include <array>
#include <string>

#include "ref/lattice_functions.h"

namespace noisegen {
namespace {

int noReads(int, TableLayout) { return 0; }
// GPU Gems 2 ch. 26's fetches per evaluation, optimized and plain layout.
int tableReads(int dim, TableLayout layout) {
  constexpr int kGems[] = {2, 5, 9, 21};
  constexpr int kPlain[] = {4, 10, 22, 46};
  return (layout == TableLayout::gems ? kGems : kPlain)[dim - 1];
}
int oneRead(int, TableLayout) { return 1; }
// Olano: 3D from two 2D reads, 4D from four.
int factorReads(int dim, TableLayout) { return dim == 3 ? 2 : 4; }

constexpr std::array kGradients{
    GradientInfo{
        .value = Gradient::sphere,
        .name = "sphere",
        .description = "Perlin 1985: pseudo-random unit vectors from a pinned 256-entry table",
        .templateFile = "templates/gradient/sphere.glsl",
        .reference = ref::sphereGradient,
        .readsTables = true,
        .slices = false,
    },
    GradientInfo{
        .value = Gradient::edge,
        .name = "edge",
        .description =
            "Perlin 2002: cube-edge midpoints (12 in 3D, 32 in 4D), lower dims as slices",
        .templateFile = "templates/gradient/edge.glsl",
        .reference = ref::edgeGradient,
        .readsTables = false,
        .slices = false,
    },
    GradientInfo{
        .value = Gradient::corner,
        .name = "corner",
        .description = "Olano 2005: every component +-1, one hash digit per axis",
        .templateFile = "templates/gradient/corner.glsl",
        .reference = ref::cornerGradient,
        .readsTables = false,
        .slices = true,
    },
};

constexpr std::array kHashes{
    HashInfo{
        .value = Hash::perm,
        .name = "perm",
        .description = "Perlin's 256-entry permutation, x innermost",
        .templateFile = "templates/hash/perm.glsl",
        .skeletonFile = "",
        .reference = ref::permHash,
        .nestStep = nullptr,
        .range = 256,
        .period = 256,
        .nested = false,
        .sliceMaxDim = 0,
        .lowBitIndex = true,
        .readsPermutation = true,
    },
    HashInfo{
        .value = Hash::mod61,
        .name = "mod61",
        .description = "Olano's square-mod h(x) = x^2 mod 61, nested",
        .templateFile = "templates/hash/mod61.glsl",
        // mod61.glsl holds the whole chain, in float (no integer division).
        .skeletonFile = "",
        .reference = ref::nestedHash,
        .nestStep = ref::squareMod61Step,
        .range = 61,
        .period = 61,
        .nested = true,
        .sliceMaxDim = 4,
        .lowBitIndex = false,
        .readsPermutation = false,
    },
    HashInfo{
        .value = Hash::mod289,
        .name = "mod289",
        .description = "permutation polynomial (34x^2 + 10x) mod 289, nested",
        .templateFile = "templates/hash/mod289.glsl",
        .skeletonFile = "templates/hash/nested.glsl",
        .reference = ref::nestedHash,
        .nestStep = ref::polynomialMod289Step,
        .range = 289,
        .period = 289,
        .nested = true,
        .sliceMaxDim = 4,
        .lowBitIndex = false,
        .readsPermutation = false,
    },
    HashInfo{
        .value = Hash::pcg,
        .name = "pcg",
        .description = "pcg3d for 1D-3D, pcg4d for 4D (Jarzynski & Olano 2020)",
        .templateFile = "templates/hash/pcg.glsl",
        .skeletonFile = "templates/hash/word.glsl",
        .reference = ref::pcgHash,
        .nestStep = nullptr,
        .range = std::uint64_t{1} << 32,
        .period = 0,
        .nested = false,
        .sliceMaxDim = 3,
        .lowBitIndex = false,
        .readsPermutation = false,
    },
};

constexpr std::array kFades{
    FadeInfo{Fade::cubic, "cubic", "3t^2 - 2t^3 (Perlin 1985)", ref::cubicFade,
             ref::cubicFadeDerivative},
    FadeInfo{Fade::quintic, "quintic", "6t^5 - 15t^4 + 10t^3 (Perlin 2002)", ref::quinticFade,
             ref::quinticFadeDerivative},
};

constexpr std::array kSplits{
    SplitInfo{
        .value = Split::compute,
        .name = "compute",
        .description = "all arithmetic, no texture reads",
        .exact = true,
        .minDim = kMinDim,
        .maxDim = kMaxDim,
        .need = SplitNeed::nothing,
        .cornerTemplate = "",
        .noiseTemplate = "",
        .renderTemplate = "",
        .bakeTemplate = "",
        .bakeReadsNoise = false,
        .readsTexelDensity = false,
        .readsTableLayout = false,
        .readsTextures = false,
        .textureReads = noReads,
    },
    SplitInfo{
        .value = Split::table,
        .name = "table",
        .description = "perm and gradient tables read from textures",
        .exact = true,
        .minDim = kMinDim,
        .maxDim = kMaxDim,
        .need = SplitNeed::permutation,
        .cornerTemplate = "templates/split/table.glsl",
        .noiseTemplate = "",
        .renderTemplate = "",
        .bakeTemplate = "templates/split/table_bake.glsl",
        .bakeReadsNoise = false,
        .readsTexelDensity = false,
        .readsTableLayout = true,
        .readsTextures = true,
        .textureReads = tableReads,
    },
    SplitInfo{
        .value = Split::texture,
        .name = "texture",
        .description = "noise baked into a 2D texture, linear filtering",
        .exact = false,
        .minDim = 1,
        .maxDim = 2,
        .need = SplitNeed::period,
        .cornerTemplate = "",
        .noiseTemplate = "templates/split/texture.glsl",
        .renderTemplate = "templates/split/render.comp",
        .bakeTemplate = "templates/split/texture_bake.glsl",
        .bakeReadsNoise = true,
        .readsTexelDensity = true,
        .readsTableLayout = false,
        .readsTextures = true,
        .textureReads = oneRead,
    },
    SplitInfo{
        .value = Split::factorized,
        .name = "factorized",
        .description = "3D from two 2D texture reads, 4D from four (Olano 2005)",
        .exact = false,
        .minDim = 3,
        .maxDim = 4,
        .need = SplitNeed::nesting,
        .cornerTemplate = "",
        .noiseTemplate = "templates/split/factorized.glsl",
        .renderTemplate = "templates/split/render.comp",
        .bakeTemplate = "templates/split/factorized_bake.glsl",
        .bakeReadsNoise = false,
        .readsTexelDensity = true,
        .readsTableLayout = false,
        .readsTextures = true,
        .textureReads = factorReads,
    },
};

constexpr std::array kPresets{
    Preset{"original", Gradient::sphere, Hash::perm, Fade::cubic, "Perlin 1985"},
    Preset{"improved", Gradient::edge, Hash::perm, Fade::quintic, "Perlin 2002"},
    Preset{"corner", Gradient::corner, Hash::perm, Fade::quintic,
           "corner gradients with Perlin's permutation"},
    Preset{"modified", Gradient::corner, Hash::mod61, Fade::quintic, "Olano 2005 (the default)"},
};

template <typename Table, typename Value>
const auto& lookup(const Table& table, Value value) {
  return *std::find_if(table.begin(), table.end(),
                       [&](const auto& entry) { return entry.value == value; });
}

}  // namespace

std::span<const GradientInfo> gradients() { return kGradients; }
std::span<const HashInfo> hashes() { return kHashes; }
std::span<const FadeInfo> fades() { return kFades; }
std::span<const SplitInfo> splits() { return kSplits; }
std::span<const Preset> presets() { return kPresets; }

const GradientInfo& info(Gradient gradient) { return lookup(kGradients, gradient); }
const HashInfo& info(Hash hash) { return lookup(kHashes, hash); }
const FadeInfo& info(Fade fade) { return lookup(kFades, fade); }
const SplitInfo& info(Split split) { return lookup(kSplits, split); }

bool meets(const HashInfo& hash, SplitNeed need) {
  switch (need) {
    case SplitNeed::permutation:
      return hash.readsPermutation;
    case SplitNeed::period:
      return hash.period > 0;
    case SplitNeed::nesting:
      return hash.nested;
    case SplitNeed::nothing:
      break;
  }
  return true;
}

std::string hashesThatMeet(SplitNeed need) {
  std::vector<std::string_view> names;
  for (const HashInfo& hash : kHashes) {
    if (meets(hash, need)) names.push_back(hash.name);
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

Variant variantFromPreset(const Preset& preset, int dim) {
  Variant variant;
  variant.dim = dim;
  variant.gradient = preset.gradient;
  variant.hash = preset.hash;
  variant.fade = preset.fade;
  return variant;
}

std::vector<Variant> allVariants() {
  std::vector<Variant> out;
  for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
    for (const auto& gradient : kGradients) {
      for (const auto& hash : kHashes) {
        for (const auto& fade : kFades) {
          for (const auto& split : kSplits) {
            Variant variant{dim, gradient.value, hash.value, fade.value, split.value, 0};
            if (validate(variant)) out.push_back(variant);
          }
        }
      }
    }
  }
  return out;
}

}  // namespace noisegen
