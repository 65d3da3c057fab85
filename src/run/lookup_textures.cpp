#include "run/lookup_textures.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <functional>

#include "compile/compile.h"
#include "gen/generate.h"
#include "gen/split_glsl.h"
#include "run/descriptors.h"
#include "run/tables.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using Clock = std::chrono::steady_clock;

// Push constants of templates/main/bake.comp.
struct BakeParams {
  std::uint32_t width;
  std::uint32_t pitch;
  std::uint32_t texelsPerUnit;
  std::uint32_t firstRow;
  std::uint32_t rows;
};

constexpr std::uint64_t kMaxBakeBandBytes = std::uint64_t{64} << 20;

// 1D shares the 2D texture when noise1(x) == noise2(x, 0) (design.md
// section 3: corner gradients, or value noise, with a nested hash). A
// fractal sum's octaves are shifted off the y = 0 line (fractal.glsl), so a
// pre-baked 1D sum is not row 0 of the 2D one.
bool sharesTwoDimensionalTexture(const Variant& variant) {
  const bool slices = variant.family == Family::value || variant.gradient == Gradient::corner;
  return slices && info(variant.hash).nested && variant.shaping.fractal == Fractal::none;
}

std::string texelMeaning(const Variant& baked) {
  if (baked.shaping.fractal == Fractal::none) return "the noise of " + canonicalName(baked);
  return "the normalized " + std::string(fractalName(baked.shaping.fractal)) + " sum of " +
         std::to_string(baked.shaping.octaves) + " octaves, " + canonicalName(baked) +
         " (pre-baked)";
}

LookupDesc textureLookup(const Variant& variant, const SplitOptions& options) {
  LookupDesc desc;
  desc.name = "noise";
  desc.period = info(variant.hash).period;
  desc.texelsPerUnit = options.texelsPerUnit;
  desc.format = options.format;
  desc.width = desc.period * options.texelsPerUnit;
  const bool twoD = variant.dim == 2 || sharesTwoDimensionalTexture(variant);
  desc.height = twoD ? desc.width : 1;
  desc.channels = 1;
  desc.bakeVariant = bakedContents(variant);
  desc.bakeVariant.dim = twoD ? 2 : 1;
  const std::string where = twoD ? "(i / k, j / k)" : "i / k";
  desc.named = {{"noise", texelMeaning(desc.bakeVariant) + " at lattice point " + where}};
  return desc;
}

LookupDesc factorLookup(const Variant& variant, const SplitOptions& options) {
  LookupDesc desc;
  desc.name = "factor";
  desc.period = info(variant.hash).period;
  desc.texelsPerUnit = options.texelsPerUnit;
  desc.format = options.format;
  desc.width = desc.height = desc.period * options.texelsPerUnit;
  desc.channels = variant.dim == 3 ? 2 : 4;
  desc.bakeVariant = bakedContents(variant);
  const std::string corners =
      " of the four corners' seed-0 2D hashes H(X + cx, Y + cy), blended in x and y with the "
      "fade weights, at lattice point (i / k, j / k)";
  desc.named = {
      {"zconst", "the x-y part g.x (x - cx) + g.y (y - cy) of the corner terms" + corners +
                     (variant.gradient == Gradient::corner ? " (the 2D noise itself)" : "")},
      {"zgrad", "the z gradient component g.z" + corners},
  };
  if (variant.family == Family::value) {
    desc.named = {{"zconst", "the seed-0 2D value noise at lattice point (i / k, j / k)"},
                  {"zgrad", "0 (value noise has no gradient terms)"}};
  }
  if (variant.dim == 4) {
    desc.named.push_back({"wgrad", variant.family == Family::value
                                       ? std::string("0 (value noise has no gradient terms)")
                                       : "the w gradient component g.w" + corners});
  }
  return desc;
}

// Bakes `desc` band by band (a storage buffer binding is limited to
// maxStorageBufferRange, 128 MiB on lavapipe), handing each band's buffer to
// `sink(firstRow, rows, buffer)` before the next is dispatched.
using BandSink = std::function<Status(int firstRow, int rows, const vk::Buffer& texels)>;

// Split table: 256-entry tables, nearest texels (read with texelFetch).
LookupDesc tableLookup(const Variant& variant, const SplitOptions& options, int table) {
  static const char* const kNames[] = {"perm2d", "permgrad", "grad", "perm"};
  LookupDesc desc;
  desc.name = kNames[table];
  desc.table = table;
  desc.period = 256;
  desc.texelsPerUnit = 1;
  desc.format = options.format;
  desc.width = 256;
  desc.height = table == 0 ? 256 : 1;
  desc.channels = table == 3 ? 1 : 4;
  desc.linear = false;
  desc.bakeVariant = variant;
  const std::string gradient =
      "gradient component of the final hash (the seed's outer lookup folded in) ";
  switch (table) {
    case 0:
      desc.named = {{"AA", "p[p[X] + Y] at texel (X, Y), indices & 255"},
                    {"AB", "p[p[X] + Y + 1]"},
                    {"BA", "p[p[X + 1] + Y]"},
                    {"BB", "p[p[X + 1] + Y + 1]"}};
      break;
    case 1:
    case 2: {
      const std::string of =
          table == 1 ? "of chain value p[i] at texel i" : "of chain value v at texel v";
      desc.named = {{"gx", "x " + gradient + of},
                    {"gy", "y " + gradient + of},
                    {"gz", "z " + gradient + of},
                    {"gw", "w " + gradient + of}};
      desc.named.resize(std::size_t(variant.dim));
      break;
    }
    default:
      desc.named = {{"p", "Perlin's permutation p[i] at texel i"}};
      break;
  }
  return desc;
}

// Which tables each dimension reads, in binding order (templates/split/table.glsl).
std::vector<int> tablesRead(const Variant& variant, TableLayout layout) {
  static const char* const kNames[] = {"perm2d", "permgrad", "grad", "perm"};
  std::vector<int> out;
  for (const std::string& name : lookupTextureNames(variant, layout)) {
    for (int table = 0; table < 4; ++table) {
      if (name == kNames[table]) out.push_back(table);
    }
  }
  return out;
}

Status bakeInBands(const vk::Context& context, const LookupDesc& desc, const BandSink& sink) {
  BakeShader shader;
  shader.table = desc.table;
  shader.bakeVariant = desc.bakeVariant;
  shader.channels = desc.channels;
  shader.half = desc.format == TextureFormat::float16;
  auto glsl = generateBakeGlsl(shader);
  if (!glsl) return glsl.error();
  auto spirv = compileCompute(glsl->source, glsl->name);
  if (!spirv) return spirv.error();
  const std::vector<VkDescriptorType> bindings = descriptorTypes(ShaderForm::bake);
  auto kernel = vk::ComputeKernel::create(context, *spirv, bindings, sizeof(BakeParams));
  if (!kernel) return kernel.error();

  const std::uint64_t rowBytes = std::uint64_t(desc.pitch()) * std::uint64_t(desc.bytesPerTexel());
  const std::uint64_t bandBytes =
      std::min<std::uint64_t>(context.limits().maxStorageBufferRange, kMaxBakeBandBytes);
  const int bandRows = static_cast<int>(
      std::clamp<std::uint64_t>(bandBytes / rowBytes, 1, std::uint64_t(desc.height)));
  auto texels =
      vk::Buffer::create(context, (rowBytes * std::uint64_t(bandRows) + 3) / 4 * 4,
                         "lookup texture '" + desc.name + "' texels",
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  if (!texels) return texels.error();
  auto tables = createTablesBuffer(context, desc.bakeVariant);
  if (!tables) return tables.error();
  kernel->bindBuffer(0, *texels);
  kernel->bindBuffer(1, *tables);
  auto dispatcher = vk::Dispatcher::create(context);
  if (!dispatcher) return dispatcher.error();
  const auto groups = [](int items, int local) {
    return static_cast<std::uint32_t>((items + local - 1) / local);
  };
  for (int firstRow = 0; firstRow < desc.height; firstRow += bandRows) {
    const int rows = std::min(bandRows, desc.height - firstRow);
    const BakeParams params{static_cast<std::uint32_t>(desc.width),
                            static_cast<std::uint32_t>(desc.pitch()),
                            static_cast<std::uint32_t>(desc.texelsPerUnit),
                            static_cast<std::uint32_t>(firstRow), static_cast<std::uint32_t>(rows)};
    std::byte push[sizeof params];
    std::memcpy(push, &params, sizeof params);
    auto timing = dispatcher->run(*kernel, groups(desc.pitch() / 2, kLocalSizeX),
                                  groups(rows, kLocalSizeY), push);
    if (!timing) return timing.error();
    NG_TRY(texels->invalidate());
    NG_TRY(sink(firstRow, rows, *texels));
  }
  return okStatus();
}

}  // namespace

constexpr std::array kTableLayouts{
    TableLayoutInfo{TableLayout::gems, "gems",
                    "GPU Gems 2 ch. 26: 2D permutation texture + combined permutation-gradient "
                    "table"},
    TableLayoutInfo{TableLayout::plain, "plain", "permutation + gradient tables"},
};

constexpr std::array kTextureFormats{
    TextureFormatInfo{TextureFormat::float32, "float32", "R32F / RG32F / RGBA32F"},
    TextureFormatInfo{TextureFormat::float16, "float16", "R16F / RG16F / RGBA16F"},
};

std::span<const TableLayoutInfo> tableLayouts() { return kTableLayouts; }
std::span<const TextureFormatInfo> textureFormats() { return kTextureFormats; }

std::string_view tableLayoutName(TableLayout layout) {
  return kTableLayouts[static_cast<std::size_t>(layout)].name;
}

GlslOptions glslOptionsFor(ShaderForm form, const SplitOptions& options) {
  GlslOptions out;
  out.form = form;
  out.tableLayout = options.tableLayout;
  return out;
}

std::string_view textureFormatName(TextureFormat format) {
  return kTextureFormats[static_cast<std::size_t>(format)].name;
}

std::uint64_t LookupDesc::imageBytes() const {
  return std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(bytesPerTexel());
}

std::uint64_t LookupDesc::bufferBytes() const {
  const std::uint64_t bytes =
      std::uint64_t(pitch()) * std::uint64_t(height) * std::uint64_t(bytesPerTexel());
  return (bytes + 3) / 4 * 4;
}

VkFormat LookupDesc::vkFormat() const {
  const bool half = format == TextureFormat::float16;
  switch (channels) {
    case 1:
      return half ? VK_FORMAT_R16_SFLOAT : VK_FORMAT_R32_SFLOAT;
    case 2:
      return half ? VK_FORMAT_R16G16_SFLOAT : VK_FORMAT_R32G32_SFLOAT;
    default:
      break;
  }
  return half ? VK_FORMAT_R16G16B16A16_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT;
}

Variant bakedContents(const Variant& variant) {
  Variant out = variant;
  if (variant.split == Split::factorized) out.seed = 0;
  Shaping baked;
  if (!info(variant.split).prebakedFractalTemplate.empty()) {
    baked.fractal = variant.shaping.fractal;
    baked.octaves = variant.shaping.octaves;
    baked.lacunarity = variant.shaping.lacunarity;
    baked.gain = variant.shaping.gain;
  }
  out.shaping = baked;
  return out;
}

int textureReadsPerSample(const Variant& variant, TableLayout layout) {
  const int reads = info(variant.split).textureReads(variant.dim, layout);
  const bool perOctave = variant.shaping.fractal != Fractal::none &&
                         info(variant.split).prebakedFractalTemplate.empty();
  return perOctave ? reads * variant.shaping.octaves : reads;
}

Result<std::vector<LookupDesc>> lookupsFor(const Variant& variant, const SplitOptions& options) {
  NG_TRY(validate(variant));
  const int k = options.texelsPerUnit;
  if (k < kMinTexelsPerUnit || k > kMaxTexelsPerUnit) {
    return usageError(field("texels-per-unit") + " " + std::to_string(k) + ": must be " +
                      std::to_string(kMinTexelsPerUnit) + " to " +
                      std::to_string(kMaxTexelsPerUnit));
  }
  std::vector<LookupDesc> out;
  switch (variant.split) {
    case Split::texture:
      out.push_back(textureLookup(variant, options));
      break;
    case Split::factorized:
      out.push_back(factorLookup(variant, options));
      break;
    case Split::table:
      for (int table : tablesRead(variant, options.tableLayout))
        out.push_back(tableLookup(variant, options, table));
      break;
    case Split::compute:
      break;
  }
  for (const LookupDesc& desc : out) {
    if (desc.bufferBytes() > kMaxLookupBytes) {
      return usageError(field("texels-per-unit") + " " + std::to_string(k) + ": the '" + desc.name +
                        "' texture of " + canonicalName(variant) + " would be " +
                        std::to_string(desc.width) + "x" + std::to_string(desc.height) + " (" +
                        std::to_string(desc.bufferBytes() >> 20) + " MiB), over the " +
                        std::to_string(kMaxLookupBytes >> 20) + " MiB limit");
    }
  }
  return out;
}

Result<std::vector<LookupData>> bakeLookups(const vk::Context& context, const Variant& variant,
                                            const SplitOptions& options) {
  auto descs = lookupsFor(variant, options);
  if (!descs) return descs.error();
  std::vector<LookupData> out;
  for (const LookupDesc& desc : *descs) {
    LookupData data;
    data.desc = desc;
    data.words.resize(desc.bufferBytes() / 4);
    const std::size_t rowBytes = std::size_t(desc.pitch()) * std::size_t(desc.bytesPerTexel());
    NG_TRY(
        bakeInBands(context, desc, [&](int firstRow, int rows, const vk::Buffer& texels) -> Status {
          std::memcpy(
              reinterpret_cast<std::byte*>(data.words.data()) + std::size_t(firstRow) * rowBytes,
              texels.data(), std::size_t(rows) * rowBytes);
          return okStatus();
        }));
    out.push_back(std::move(data));
  }
  return out;
}

Result<vk::SampledImage*> LookupTextures::addImage(const vk::Context& context,
                                                   const LookupDesc& desc) {
  const std::string label = "lookup texture '" + desc.name + "'";
  NG_TRY(vk::checkSampledFormat(context, desc.vkFormat(), desc.linear, label));
  const auto maxSide = context.limits().maxImageDimension2D;
  if (std::uint32_t(desc.width) > maxSide || std::uint32_t(desc.height) > maxSide) {
    return usageError(field("texels-per-unit") + " " + std::to_string(desc.texelsPerUnit) + ": " +
                      label + " would be " + std::to_string(desc.width) + "x" +
                      std::to_string(desc.height) + ", over the device's largest 2D image side " +
                      std::to_string(maxSide));
  }
  auto image = vk::SampledImage::create(context, std::uint32_t(desc.width),
                                        std::uint32_t(desc.height), desc.vkFormat(), label);
  if (!image) return image.error();
  images_.push_back(std::move(*image));
  descs_.push_back(desc);
  return &images_.back();
}

Status LookupTextures::createSamplers(const vk::Context& context) {
  auto linear = vk::Sampler::create(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  if (!linear) return linear.error();
  auto nearest = vk::Sampler::create(context, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  if (!nearest) return nearest.error();
  linear_ = std::make_unique<vk::Sampler>(std::move(*linear));
  nearest_ = std::make_unique<vk::Sampler>(std::move(*nearest));
  return okStatus();
}

Result<std::unique_ptr<LookupTextures>> LookupTextures::create(const vk::Context& context,
                                                               const Variant& variant,
                                                               const SplitOptions& options) {
  const auto start = Clock::now();
  auto descs = lookupsFor(variant, options);
  if (!descs) return descs.error();
  std::unique_ptr<LookupTextures> out(new LookupTextures());
  for (const LookupDesc& desc : *descs) {
    auto image = out->addImage(context, desc);
    if (!image) return image.error();
    NG_TRY(bakeInBands(context, desc, [&](int firstRow, int rows, const vk::Buffer& texels) {
      return (*image)->upload(context, texels, std::uint32_t(desc.pitch()), std::uint32_t(firstRow),
                              std::uint32_t(rows));
    }));
  }
  NG_TRY(out->createSamplers(context));
  out->bakeMs_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

Result<std::unique_ptr<LookupTextures>> LookupTextures::upload(const vk::Context& context,
                                                               std::span<const LookupData> data) {
  std::unique_ptr<LookupTextures> out(new LookupTextures());
  for (const LookupData& lookup : data) {
    const std::uint64_t bytes = lookup.desc.bufferBytes();
    if (lookup.words.size() * 4 != bytes) {
      return runtimeError("lookup texture '" + lookup.desc.name +
                          "': " + std::to_string(lookup.words.size() * 4) +
                          " bytes of texels, expected " + std::to_string(bytes));
    }
    auto staging =
        vk::Buffer::create(context, bytes, "lookup texture '" + lookup.desc.name + "' staging",
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    if (!staging) return staging.error();
    std::memcpy(staging->data(), lookup.words.data(), bytes);
    NG_TRY(staging->flush());
    auto image = out->addImage(context, lookup.desc);
    if (!image) return image.error();
    NG_TRY((*image)->upload(context, *staging, std::uint32_t(lookup.desc.pitch()), 0,
                            std::uint32_t(lookup.desc.height)));
  }
  NG_TRY(out->createSamplers(context));
  return out;
}

void LookupTextures::bind(vk::ComputeKernel& kernel, std::uint32_t firstBinding) const {
  for (std::size_t i = 0; i < images_.size(); ++i) {
    const VkSampler sampler = descs_[i].linear ? linear_->handle() : nearest_->handle();
    kernel.bindImage(firstBinding + std::uint32_t(i), images_[i].view(), sampler);
  }
}

}  // namespace noisegen
