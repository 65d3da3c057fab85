#include "variant/registry.h"

#include <algorithm>
#include <array>
#include <string>

namespace noisegen {
namespace {

constexpr std::array kGradients{
    GradientInfo{Gradient::sphere, "sphere",
                 "Perlin 1985: pseudo-random unit vectors from a pinned 256-entry table"},
    GradientInfo{Gradient::edge, "edge",
                 "Perlin 2002: cube-edge midpoints (12 in 3D, 32 in 4D), lower dims as slices"},
    GradientInfo{Gradient::corner, "corner",
                 "Olano 2005: every component +-1, one hash digit per axis"},
};

constexpr std::array kHashes{
    HashInfo{Hash::perm, "perm", "Perlin's 256-entry permutation, x innermost", 256, 256, false, 0},
    HashInfo{Hash::mod61, "mod61", "Olano's square-mod h(x) = x^2 mod 61, nested", 61, 61, true, 4},
    HashInfo{Hash::mod289, "mod289", "permutation polynomial (34x^2 + 10x) mod 289, nested", 289,
             289, true, 4},
    HashInfo{Hash::pcg, "pcg", "pcg3d for 1D-3D, pcg4d for 4D (Jarzynski & Olano 2020)",
             std::uint64_t{1} << 32, 0, false, 3},
};

constexpr std::array kFades{
    FadeInfo{Fade::cubic, "cubic", "3t^2 - 2t^3 (Perlin 1985)"},
    FadeInfo{Fade::quintic, "quintic", "6t^5 - 15t^4 + 10t^3 (Perlin 2002)"},
};

constexpr std::array kSplits{
    SplitInfo{Split::compute, "compute", "all arithmetic, no texture reads", true},
    SplitInfo{Split::table, "table", "perm and gradient tables read from textures", true},
    SplitInfo{Split::texture, "texture", "noise baked into a 2D texture, linear filtering", false},
    SplitInfo{Split::factorized, "factorized",
              "3D from two 2D texture reads, 4D from four (Olano 2005)", false},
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

template <typename Table>
auto findByName(const Table& table, std::string_view name)
    -> std::optional<decltype(table[0].value)> {
  for (const auto& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

template <typename Table>
std::string joinNames(const Table& table) {
  std::string out;
  for (const auto& entry : table) {
    if (!out.empty()) out += ", ";
    out += entry.name;
  }
  return out;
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

std::optional<Gradient> findGradient(std::string_view name) { return findByName(kGradients, name); }
std::optional<Hash> findHash(std::string_view name) { return findByName(kHashes, name); }
std::optional<Fade> findFade(std::string_view name) { return findByName(kFades, name); }
std::optional<Split> findSplit(std::string_view name) { return findByName(kSplits, name); }

const Preset* findPreset(std::string_view name) {
  for (const auto& preset : kPresets) {
    if (preset.name == name) return &preset;
  }
  return nullptr;
}

std::string joinedGradientNames() { return joinNames(kGradients); }
std::string joinedHashNames() { return joinNames(kHashes); }
std::string joinedFadeNames() { return joinNames(kFades); }
std::string joinedSplitNames() { return joinNames(kSplits); }
std::string joinedPresetNames() {
  std::string out;
  for (const auto& preset : kPresets) {
    if (!out.empty()) out += ", ";
    out += preset.name;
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
