// The one table of variant axes and presets. Validation, `noisegen list`,
// help text, docs and tests iterate these tables, so adding a hash is one entry
// here plus its template and its reference.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "variant/variant.h"

namespace noisegen {

struct GradientInfo {
  Gradient value;
  std::string_view name;
  std::string_view description;
};

struct HashInfo {
  Hash value;
  std::string_view name;
  std::string_view description;
  // M: hash values lie in [0, M). 2^32 for pcg.
  std::uint64_t range;
  // The noise repeats with this period along each axis; 0 when it does not
  // repeat within the 32-bit lattice.
  int period;
  // Nested chain h(X + h(Y + ...)) with the highest dimension innermost.
  bool nested;
  // With corner gradients, noise_n(p) == noise_{n+1}(p, 0) for n + 1 <= sliceMaxDim.
  // 0 means the property is not promised at all.
  int sliceMaxDim;
};

struct FadeInfo {
  Fade value;
  std::string_view name;
  std::string_view description;
};

struct SplitInfo {
  Split value;
  std::string_view name;
  std::string_view description;
  // True when the split evaluates the same float arithmetic as `compute`
  // (tables read from textures give the same values); false when it
  // approximates the noise through filtered textures (docs/splits.md).
  bool exact;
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

std::optional<Gradient> findGradient(std::string_view name);
std::optional<Hash> findHash(std::string_view name);
std::optional<Fade> findFade(std::string_view name);
std::optional<Split> findSplit(std::string_view name);
const Preset* findPreset(std::string_view name);

// "sphere, edge, corner": for error messages and help text.
std::string joinedGradientNames();
std::string joinedHashNames();
std::string joinedFadeNames();
std::string joinedSplitNames();
std::string joinedPresetNames();

// A variant from a preset with the given dimension (split compute, seed 0).
Variant variantFromPreset(const Preset& preset, int dim);

// Every supported variant at seed 0, in a fixed order (dim, gradient, hash, fade, split).
std::vector<Variant> allVariants();

}  // namespace noisegen
