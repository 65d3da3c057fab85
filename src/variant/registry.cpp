#include "variant/registry.h"

#include <algorithm>
#include <array>
#include <string>

#include "ref/cellular.h"
#include "ref/factorized.h"
#include "ref/lattice_functions.h"
#include "ref/reference.h"
#include "ref/shaped.h"
#include "ref/simplex.h"
#include "ref/value.h"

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
    GradientInfo{
        .value = Gradient::ashima,
        .name = "ashima",
        .description = "webgl-noise's simplex gradients: mod289 values folded onto a diamond "
                       "(2D), an octahedron (3D), a cross polytope (4D), normalized",
        .templateFile = "templates/simplex/ashima_gradient.glsl",
        .reference = ref::ashimaGradient,
        .readsTables = false,
        .slices = false,
    },
    // Cellular noise's point sets read several hash words per cell; their
    // reference is ref::cellularFeature (ref/cellular.h), not a function of
    // one hash value.
    GradientInfo{
        .value = Gradient::worley,
        .name = "worley",
        .description = "cellular noise's feature points (Worley 1996): one per cell, uniform in "
                       "its box shrunk by --jitter, from the hash",
        .templateFile = "templates/cellular/points.glsl",
        .reference = nullptr,
        .readsTables = false,
        .slices = false,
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
        .xInnermost = true,
        .wordCount = 1,
        .words = nullptr,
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
        .xInnermost = false,
        .wordCount = 1,
        .words = nullptr,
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
        .xInnermost = false,
        .wordCount = 1,
        .words = nullptr,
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
        .xInnermost = false,
        .wordCount = 1,
        .words = nullptr,
    },
    HashInfo{
        .value = Hash::xxhash32,
        .name = "xxhash32",
        .description = "XXH32 (Collet) of the four coordinates as 16 bytes, seeded (Jarzynski & "
                       "Olano 2020)",
        .templateFile = "templates/hash/xxhash32.glsl",
        .skeletonFile = "templates/hash/word.glsl",
        .reference = ref::xxhash32Hash,
        .nestStep = nullptr,
        .range = std::uint64_t{1} << 32,
        .period = 0,
        .nested = false,
        .sliceMaxDim = 4,
        .lowBitIndex = false,
        .readsPermutation = false,
        .xInnermost = false,
        .wordCount = 1,
        .words = nullptr,
    },
    HashInfo{
        .value = Hash::pcg4d,
        .name = "pcg4d",
        .description = "pcg4d on the four coordinates, four words per cell (Jarzynski & Olano "
                       "2020)",
        .templateFile = "templates/hash/pcg4d.glsl",
        .skeletonFile = "templates/hash/word.glsl",
        .reference = ref::pcg4dHash,
        .nestStep = nullptr,
        .range = std::uint64_t{1} << 32,
        .period = 0,
        .nested = false,
        .sliceMaxDim = 4,
        .lowBitIndex = false,
        .readsPermutation = false,
        .xInnermost = false,
        .wordCount = 4,
        .words = ref::pcg4dWords,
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
        .shapedTemplate = "",
        .prebakedFractalTemplate = "",
        .prebakedFractalBakeTemplate = "",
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
        .shapedTemplate = "",
        .prebakedFractalTemplate = "",
        .prebakedFractalBakeTemplate = "",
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
        .shapedTemplate = "templates/split/shaped.glsl",
        .prebakedFractalTemplate = "templates/split/texture_fractal.glsl",
        .prebakedFractalBakeTemplate = "templates/split/texture_fractal_bake.glsl",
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
        .shapedTemplate = "templates/split/shaped.glsl",
        .prebakedFractalTemplate = "",
        .prebakedFractalBakeTemplate = "",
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
    Preset{"simplex", Gradient::edge, Hash::perm, kUnusedFade,
           "Gustavson 2012: simplex noise, Perlin's permutation, cube-edge gradients",
           Family::simplex},
    Preset{"ashima", Gradient::ashima, Hash::mod289, kUnusedFade,
           "webgl-noise's snoise (McEwan, Ashima Arts, and Gustavson)", Family::simplex},
    Preset{"worley", Gradient::worley, Hash::pcg4d, kUnusedFade,
           "Worley 1996: cellular noise, F1, euclidean, feature points from pcg4d",
           Family::cellular},
    Preset{"ashima-cellular", Gradient::ashima, Hash::mod289, kUnusedFade,
           "webgl-noise's cellular (Gustavson 2011): mod289 points on a 7x7 (2D) or 7x7x6 (3D) "
           "grid, F1, its 3x3 (3x3x3) window (not exact for F2)",
           Family::cellular},
};

// Every gradient set of the lattice family, as its gradient row has it.
constexpr std::array kLatticeGradients{
    FamilyGradient{Gradient::sphere, kMinDim, kMaxDim, std::nullopt, "", nullptr, {}, {}, ""},
    FamilyGradient{Gradient::edge, kMinDim, kMaxDim, std::nullopt, "", nullptr, {}, {}, ""},
    FamilyGradient{Gradient::corner, kMinDim, kMaxDim, std::nullopt, "", nullptr, {}, {}, ""},
};

// The corner set's simplex scales, 1D to 4D: 1D's makes its proven maximum
// (81/256 at x = 1/2 between gradients +1 and -1) exactly 1; 2D-4D's bring
// the maximum measured over 10^6 points to just under 1 (docs/variants.md).
constexpr std::array<double, 4> kSimplexCornerScale{256.0 / 81.0, 70.0, 62.0, 54.0};

// Simplex kernels (docs/variants.md "simplex"): r^2 and the scale of the sum
// per dimension. Gustavson's and webgl-noise's are theirs; the corner set's
// r^2 = 0.5 in 2D-4D is the distance^2 from a corner to the opposite face of
// its simplices, so each kernel ends where its simplices do and the noise is
// continuous (Gustavson's 0.6 leaves small jumps in 3D and 4D); 1D's r^2 = 1
// reaches the next lattice point.
constexpr std::array kSimplexGradients{
    FamilyGradient{Gradient::edge,
                   2,
                   kMaxDim,
                   std::nullopt,
                   "templates/simplex/edge_gradient.glsl",
                   ref::simplexEdgeGradient,
                   {0.0, 0.5, 0.6, 0.6},
                   {0.0, 70.0, 32.0, 27.0},
                   "Gustavson 2012: the 12 cube edges (2D: their x, y) by v mod 12, the 32 of 4D "
                   "by v mod 32"},
    FamilyGradient{Gradient::corner,
                   kMinDim,
                   kMaxDim,
                   std::nullopt,
                   "",
                   nullptr,
                   {1.0, 0.5, 0.5, 0.5},
                   {kSimplexCornerScale[0], kSimplexCornerScale[1], kSimplexCornerScale[2],
                    kSimplexCornerScale[3]},
                   "every component +-1, one hash digit per axis"},
    FamilyGradient{Gradient::ashima,
                   2,
                   kMaxDim,
                   Hash::mod289,
                   "",
                   nullptr,
                   {0.0, 0.5, 0.5, 0.6},
                   {0.0, 130.0, 105.0, 49.0},
                   "webgl-noise's: 41, 49 and 289 points, normalized"},
};

constexpr std::array kLatticeSplits{
    FamilySplit{Split::compute, ""},
    FamilySplit{Split::table, ""},
    FamilySplit{Split::texture, ""},
    FamilySplit{Split::factorized, ""},
};

// Value noise's factorized texture holds its 2D value noise (zgrad = 0).
constexpr std::array kValueSplits{
    FamilySplit{Split::compute, ""},
    FamilySplit{Split::texture, ""},
    FamilySplit{Split::factorized, "templates/value/factorized_bake.glsl"},
};

constexpr std::array kSimplexSplits{FamilySplit{Split::compute, ""}};

// Cellular noise's feature-point sets (the gradient slot: templates/cellular/points.glsl).
constexpr std::array kCellularGradients{
    FamilyGradient{Gradient::worley,
                   2,
                   kMaxDim,
                   std::nullopt,
                   "",
                   nullptr,
                   {},
                   {},
                   "Worley 1996: one point per cell, uniform in its jittered box"},
    FamilyGradient{Gradient::ashima,
                   2,
                   3,
                   Hash::mod289,
                   "templates/cellular/points.glsl",
                   nullptr,
                   {},
                   {},
                   "webgl-noise's cellular: the mod289 value's base-7 digits on a 7x7 (2D) or "
                   "7x7x6 (3D) grid, x innermost, searched in its 3x3 (3x3x3) window, which is "
                   "not exact (F2 off by up to 0.06 at 4 in 10^5 points, docs/variants.md)"},
};

constexpr std::array kCellularSplits{FamilySplit{Split::compute, ""}};

double cornerBound(const Variant& variant) {
  return variant.gradient == Gradient::corner ? variant.dim : 0.0;
}
double unitBound(const Variant&) { return 1.0; }
double noBound(const Variant&) { return 0.0; }
double cellularBound(const Variant& variant) { return ref::cellularBound(variant); }

constexpr std::array kFamilies{
    FamilyInfo{
        .value = Family::gradient,
        .name = "gradient",
        .description = "lattice gradient noise (Perlin 1985, 2002; Olano 2005): the seed's matrix",
        .minDim = kMinDim,
        .maxDim = kMaxDim,
        .gradients = kLatticeGradients,
        .fades = true,
        .splits = kLatticeSplits,
        .splitReason = "",
        .periodReason = "",
        .latticeTemplate = "templates/lattice.glsl",
        .noiseTemplate = "templates/noise/noise{dim}.glsl",
        .renderTemplate = "",
        .shapedTemplate = "templates/shaping/gradient_corner.glsl",
        .shapedChainTemplate = "templates/shaping/lattice.glsl",
        .hashDigits = false,
        .reference = ref::gradientNoise,
        .valueGradient = ref::gradientLatticeNoise,
        .factorTexel = ref::gradientFactorTexel,
        .zeroAtLattice = true,
        .slices = true,
        .periodic = true,
        .absBound = cornerBound,
    },
    FamilyInfo{
        .value = Family::value,
        .name = "value",
        .description = "value noise: a hashed value in [-1, 1] at each lattice point, faded "
                       "(Perlin 1985's first noise; Hart 2001)",
        .minDim = kMinDim,
        .maxDim = kMaxDim,
        .gradients = {},
        .fades = true,
        .splits = kValueSplits,
        .splitReason = "split table reads gradient tables from textures, and value noise has no "
                       "gradients",
        .periodReason = "",
        .latticeTemplate = "templates/value/lattice.glsl",
        .noiseTemplate = "templates/value/noise.glsl",
        .renderTemplate = "",
        .shapedTemplate = "templates/value/shaped.glsl",
        .shapedChainTemplate = "templates/shaping/lattice.glsl",
        .hashDigits = true,
        .reference = ref::valueNoise,
        .valueGradient = ref::valueLatticeNoise,
        .factorTexel = ref::valueFactorTexel,
        .zeroAtLattice = false,
        .slices = true,
        .periodic = true,
        .absBound = unitBound,
    },
    FamilyInfo{
        .value = Family::simplex,
        .name = "simplex",
        .description = "simplex noise on Perlin's skewed simplex grid, radial kernels "
                       "(Perlin 2001; Gustavson 2005)",
        .minDim = kMinDim,
        .maxDim = kMaxDim,
        .gradients = kSimplexGradients,
        .fades = false,
        .splits = kSimplexSplits,
        .splitReason = "its corners lie on a skewed lattice, while the texture splits sample an "
                       "axis-aligned grid, factorization needs axis-aligned layers and split "
                       "table's textures hold the cube's corners",
        .periodReason = "the skewed lattice has no axis-aligned period in 2D and 4D (the skew "
                        "factors (sqrt(3)-1)/2 and (sqrt(5)-1)/4 are irrational) and in 3D only "
                        "multiples of 3 through a non-diagonal reduction; psrdnoise tiles with a "
                        "rotated grid of its own, which is another noise",
        .latticeTemplate = "templates/lattice.glsl",
        .noiseTemplate = "templates/simplex/noise.glsl",
        .renderTemplate = "templates/simplex/render.comp",
        .shapedTemplate = "templates/simplex/shaped.glsl",
        .hashDigits = true,
        .reference = ref::simplexNoise,
        .valueGradient = ref::simplexLatticeNoise,
        .factorTexel = nullptr,
        .zeroAtLattice = false,
        .slices = false,
        .periodic = false,
        .absBound = noBound,
    },
    FamilyInfo{
        .value = Family::cellular,
        .name = "cellular",
        .description = "cellular (Worley) noise: distances to feature points jittered in their "
                       "cells, F1, F2, F2 - F1 or the nearest cell's value (Worley 1996)",
        .minDim = 2,
        .maxDim = kMaxDim,
        .gradients = kCellularGradients,
        .fades = false,
        .splits = kCellularSplits,
        .splitReason = "distances to the nearest points are not a blend of lattice values, so no "
                       "texture holds them at a fixed texel density exactly, and no table "
                       "replaces the point hash",
        .periodReason = "",
        .latticeTemplate = "templates/cellular/lattice.glsl",
        .noiseTemplate = "templates/cellular/noise.glsl",
        .renderTemplate = "templates/cellular/render.comp",
        .shapedTemplate = "templates/cellular/shaped.glsl",
        .hashDigits = true,
        .reference = ref::cellularNoise,
        .valueGradient = ref::cellularLatticeNoise,
        .factorTexel = nullptr,
        .zeroAtLattice = false,
        .slices = false,
        .periodic = true,
        .absBound = cellularBound,
    },
};

template <typename Table, typename Value>
const auto& lookup(const Table& table, Value value) {
  return *std::find_if(table.begin(), table.end(),
                       [&](const auto& entry) { return entry.value == value; });
}

}  // namespace

std::span<const FamilyInfo> families() { return kFamilies; }
std::span<const GradientInfo> gradients() { return kGradients; }
std::span<const HashInfo> hashes() { return kHashes; }
std::span<const FadeInfo> fades() { return kFades; }
std::span<const SplitInfo> splits() { return kSplits; }
std::span<const Preset> presets() { return kPresets; }

const FamilyInfo& info(Family family) { return lookup(kFamilies, family); }
const GradientInfo& info(Gradient gradient) { return lookup(kGradients, gradient); }
const HashInfo& info(Hash hash) { return lookup(kHashes, hash); }
const FadeInfo& info(Fade fade) { return lookup(kFades, fade); }
const SplitInfo& info(Split split) { return lookup(kSplits, split); }

std::string_view ownRenderTemplate(const Variant& variant) {
  if (!info(variant.split).renderTemplate.empty()) return info(variant.split).renderTemplate;
  return info(variant.family).renderTemplate;
}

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

const FamilyGradient* familyGradient(const Variant& variant) {
  for (const FamilyGradient& row : info(variant.family).gradients) {
    if (row.gradient == variant.gradient) return &row;
  }
  return nullptr;
}

bool simplexKernelEndsWithItsSimplices(const Variant& variant) {
  const FamilyGradient* row = familyGradient(variant);
  if (variant.family != Family::simplex || row == nullptr) return false;
  const double faceDistanceSquared = variant.dim == 1 ? 1.0 : 0.5;
  return row->radiusSquared[static_cast<std::size_t>(variant.dim - 1)] <= faceDistanceSquared;
}

std::string_view gradientTemplate(const Variant& variant) {
  const FamilyGradient* row = familyGradient(variant);
  if (row == nullptr) return "";
  return row->templateFile.empty() ? info(variant.gradient).templateFile : row->templateFile;
}

GradientFunction gradientReference(const Variant& variant) {
  const FamilyGradient* row = familyGradient(variant);
  if (row == nullptr) return nullptr;
  return row->reference != nullptr ? row->reference : info(variant.gradient).reference;
}

int latticePeriod(const Variant& variant) {
  return info(variant.family).periodic ? info(variant.hash).period : 0;
}

bool slicesIntoNextDim(const Variant& variant) {
  const FamilyInfo& family = info(variant.family);
  if (!family.slices || variant.dim + 1 > info(variant.hash).sliceMaxDim) return false;
  return family.gradients.empty() || info(variant.gradient).slices;
}

std::vector<const Preset*> paperPresets() {
  std::vector<const Preset*> out;
  for (const Preset& preset : kPresets) {
    if (preset.family == Family::gradient) out.push_back(&preset);
  }
  return out;
}

Variant variantFromPreset(const Preset& preset, int dim) {
  Variant variant;
  variant.family = preset.family;
  variant.dim = dim;
  variant.gradient = preset.gradient;
  variant.hash = preset.hash;
  variant.fade = preset.fade;
  return variant;
}

std::vector<Variant> allVariants() {
  std::vector<Variant> out;
  for (const FamilyInfo& family : kFamilies) {
    for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
      for (const auto& gradient : kGradients) {
        if (family.gradients.empty() && gradient.value != kUnusedGradient) continue;
        for (const auto& hash : kHashes) {
          for (const auto& fade : kFades) {
            if (!family.fades && fade.value != kUnusedFade) continue;
            for (const auto& split : kSplits) {
              Variant variant{dim, gradient.value, hash.value, fade.value, split.value, 0};
              variant.family = family.value;
              if (validate(variant)) out.push_back(variant);
            }
          }
        }
      }
    }
  }
  return out;
}

}  // namespace noisegen
