// Sampled 2D images and samplers for the texture-based splits: an image is
// filled by copying from a buffer (the one a bake shader wrote) and then
// stays in SHADER_READ_ONLY_OPTIMAL for the noise shaders to sample.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "util/result.h"
#include "vk/buffer.h"
#include "vk/context.h"
#include "vk/handle.h"

namespace noisegen::vk {

// Whether `format` can be sampled in optimal tiling (with linear filtering
// when `linear`); the error names the format and what is missing.
Status checkSampledFormat(const Context& context, VkFormat format, bool linear,
                          std::string_view label);

class SampledImage {
 public:
  // `depth` > 1 makes a 3D image (a volume, e.g. a KTX2 file's level).
  static Result<SampledImage> create(const Context& context, std::uint32_t width,
                                     std::uint32_t height, VkFormat format, std::string_view label,
                                     std::uint32_t depth = 1);

  // Copies rows [firstRow, firstRow + rows) of the image from the start of
  // `source` (rows `rowLength` texels apart, tightly packed texels of this
  // format) and leaves the image ready for sampling; rows uploaded earlier
  // are kept. A 3D image takes every slice at once (firstRow 0, rows its
  // height; the slices one after the other in `source`). Waits for the
  // copy; earlier compute writes to `source` are made visible to it.
  Status upload(const Context& context, const Buffer& source, std::uint32_t rowLength,
                std::uint32_t firstRow, std::uint32_t rows);

  VkImageView view() const { return view_.get(); }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t depth() const { return depth_; }
  VkFormat format() const { return format_; }

 private:
  SampledImage() = default;

  DeviceHandle<VkImage> image_;
  DeviceHandle<VkDeviceMemory> memory_;
  DeviceHandle<VkImageView> view_;
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::uint32_t depth_ = 1;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkImageLayout layout_ = VK_IMAGE_LAYOUT_UNDEFINED;
  std::string label_;
};

class Sampler {
 public:
  // No mipmaps, normalized coordinates, `address` on both axes.
  static Result<Sampler> create(const Context& context, VkFilter filter,
                                VkSamplerAddressMode address);
  VkSampler handle() const { return sampler_.get(); }

 private:
  Sampler() = default;
  DeviceHandle<VkSampler> sampler_;
};

// "VK_FORMAT_R32G32_SFLOAT" for the formats the splits use.
std::string formatName(VkFormat format);

}  // namespace noisegen::vk
