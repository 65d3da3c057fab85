// The lookup textures of the texture-based splits (docs/splits.md): what each
// split reads, baked on Vulkan by noisegen's own compute shaders
// (templates/main/bake.comp) and uploaded as sampled images. `noisegen bake`
// writes the same texels out (run/bake.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gen/generate.h"
#include "run/limits.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/compute.h"
#include "vk/context.h"
#include "vk/image.h"

namespace noisegen {

enum class TextureFormat { float32, float16 };

struct TextureFormatInfo {
  TextureFormat value;
  std::string_view name;
  std::string_view description;
};
std::span<const TextureFormatInfo> textureFormats();
std::string_view textureFormatName(TextureFormat format);  // "float32", "float16"

struct SplitOptions {
  int texelsPerUnit = kDefaultTexelsPerUnit;
  TextureFormat format = TextureFormat::float32;
  TableLayout tableLayout = TableLayout::gems;  // split table only
};

struct TableLayoutInfo {
  TableLayout value;
  std::string_view name;
  std::string_view description;
};
std::span<const TableLayoutInfo> tableLayouts();
std::string_view tableLayoutName(TableLayout layout);  // "gems", "plain"

// The GLSL options that read these lookups (the table layout).
GlslOptions glslOptionsFor(ShaderForm form, const SplitOptions& options);

struct LookupChannel {
  std::string name;     // EXR channel name, e.g. "zconst"
  std::string meaning;  // one sentence for the sidecar and docs
};

struct LookupDesc {
  std::string name;  // "noise", "factor", or a table: "perm2d", "permgrad", "grad", "perm"
  int width = 0;
  int height = 0;
  int channels = 1;                  // stored per texel: 1, 2 or 4
  std::vector<LookupChannel> named;  // the meaningful leading channels
  int texelsPerUnit = 0;
  int period = 0;
  bool linear = true;  // the sampler's filter (repeat addressing always)
  TextureFormat format = TextureFormat::float32;
  // The variant whose ng_bake_texel() fills it (templates/main/bake.comp).
  Variant bakeVariant;
  // Split table: NG_BAKE_TABLE of templates/split/table_bake.glsl; -1 otherwise.
  int table = -1;

  // Texels per row of the bake buffer: the width rounded up to even.
  int pitch() const { return width + (width & 1); }
  int bytesPerTexel() const { return channels * (format == TextureFormat::float16 ? 2 : 4); }
  std::uint64_t imageBytes() const;
  std::uint64_t bufferBytes() const;
  VkFormat vkFormat() const;
};

// What `variant`'s split reads; empty for compute. Usage errors name the
// texels-per-unit field (range, and the memory limit).
Result<std::vector<LookupDesc>> lookupsFor(const Variant& variant, const SplitOptions& options);

// What a variant's lookup textures hold, as a variant: the seed only moves
// the factorized split's offsets, a pattern is applied after the read, and
// only split texture bakes a fractal sum into its texture (docs/splits.md).
// Two variants with equal contents read the same baked file.
Variant bakedContents(const Variant& variant);

// Texture reads per sample: the split's per noise evaluation, once per
// octave for a factorized fractal sum (a pre-baked sum reads once).
int textureReadsPerSample(const Variant& variant, TableLayout layout);

// A lookup texture's texels exactly as the bake shader wrote them: rows of
// pitch() texels, each `channels` float32 words or float16 halves (two per
// word, little-endian), padding texels 0.
struct LookupData {
  LookupDesc desc;
  std::vector<std::uint32_t> words;
};

// Bakes every lookup texture of `variant` on Vulkan and reads the texels back.
Result<std::vector<LookupData>> bakeLookups(const vk::Context& context, const Variant& variant,
                                            const SplitOptions& options);

// The sampled images (and samplers) a texture-based split's shader reads,
// bound at consecutive combined-image-sampler bindings.
class LookupTextures {
 public:
  // Bakes on Vulkan and uploads straight from the bake buffers.
  static Result<std::unique_ptr<LookupTextures>> create(const vk::Context& context,
                                                        const Variant& variant,
                                                        const SplitOptions& options);
  // Uploads texels baked earlier (e.g. read back from `noisegen bake`'s EXR).
  static Result<std::unique_ptr<LookupTextures>> upload(const vk::Context& context,
                                                        std::span<const LookupData> data);

  std::size_t count() const { return images_.size(); }
  void bind(vk::ComputeKernel& kernel, std::uint32_t firstBinding) const;
  double bakeMs() const { return bakeMs_; }
  const std::vector<LookupDesc>& descs() const { return descs_; }

 private:
  LookupTextures() = default;
  Status createSamplers(const vk::Context& context);
  // Creates the image (not yet filled); valid until the next addImage().
  Result<vk::SampledImage*> addImage(const vk::Context& context, const LookupDesc& desc);

  std::vector<LookupDesc> descs_;
  std::vector<vk::SampledImage> images_;
  std::unique_ptr<vk::Sampler> linear_;
  std::unique_ptr<vk::Sampler> nearest_;
  double bakeMs_ = 0;
};

}  // namespace noisegen
