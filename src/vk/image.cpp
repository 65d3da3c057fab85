#include "vk/image.h"

#include <string>

#include "vk/check.h"

namespace noisegen::vk {

std::string formatName(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R16_SFLOAT:
      return "VK_FORMAT_R16_SFLOAT";
    case VK_FORMAT_R16G16_SFLOAT:
      return "VK_FORMAT_R16G16_SFLOAT";
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      return "VK_FORMAT_R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32_SFLOAT:
      return "VK_FORMAT_R32_SFLOAT";
    case VK_FORMAT_R32G32_SFLOAT:
      return "VK_FORMAT_R32G32_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return "VK_FORMAT_R32G32B32A32_SFLOAT";
    default:
      break;
  }
  return "VkFormat " + std::to_string(static_cast<int>(format));
}

Status checkSampledFormat(const Context& context, VkFormat format, bool linear,
                          std::string_view label) {
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
  const VkFormatFeatureFlags features = properties.optimalTilingFeatures;
  VkFormatFeatureFlags needed =
      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if (linear) needed |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if ((features & needed) != needed) {
    return runtimeError("device '" + context.info().name + "' cannot sample " + formatName(format) +
                        (linear ? " with linear filtering" : "") + " (" + std::string(label) + ")");
  }
  return okStatus();
}

Result<SampledImage> SampledImage::create(const Context& context, std::uint32_t width,
                                          std::uint32_t height, VkFormat format,
                                          std::string_view label, std::uint32_t depth) {
  const VkDevice device = context.device();
  const std::string object =
      std::string(label) + ", " + std::to_string(width) + "x" + std::to_string(height) +
      (depth > 1 ? "x" + std::to_string(depth) : std::string()) + " " + formatName(format);
  SampledImage out;
  out.width_ = width;
  out.height_ = height;
  out.depth_ = depth;
  out.format_ = format;
  out.label_ = object;

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = depth > 1 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, depth};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateImage(device, &info, nullptr, &image), object);
  out.image_ = DeviceHandle<VkImage>(device, image, vkDestroyImage);

  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device, image, &requirements);
  auto type =
      context.memoryType(requirements.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) return type.error();
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  NG_VK_CHECK(vkAllocateMemory(device, &allocate, nullptr, &memory), object);
  out.memory_ = DeviceHandle<VkDeviceMemory>(device, memory, vkFreeMemory);
  NG_VK_CHECK(vkBindImageMemory(device, image, memory, 0), object);

  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = depth > 1 ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view), object);
  out.view_ = DeviceHandle<VkImageView>(device, view, vkDestroyImageView);
  return out;
}

Status SampledImage::upload(const Context& context, const Buffer& source, std::uint32_t rowLength,
                            std::uint32_t firstRow, std::uint32_t rows) {
  if (depth_ > 1 && (firstRow != 0 || rows != height_)) {
    return runtimeError(label_ + ": a 3D image is uploaded whole, not rows " +
                        std::to_string(firstRow) + " to " + std::to_string(firstRow + rows));
  }
  const VkDevice device = context.device();
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = context.queueFamily();
  VkCommandPool rawPool = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &rawPool), "upload command pool");
  const DeviceHandle<VkCommandPool> pool(device, rawPool, vkDestroyCommandPool);

  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = rawPool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;  // freed with the pool
  NG_VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &commands), "upload command buffer");

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence rawFence = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &rawFence), "upload fence");
  const DeviceHandle<VkFence> fence(device, rawFence, vkDestroyFence);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  NG_VK_CHECK(vkBeginCommandBuffer(commands, &begin), "upload command buffer");

  // The bake shader's writes (an earlier submission) become visible to the copy.
  VkMemoryBarrier written{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  written.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  written.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkImageMemoryBarrier toTransfer{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  // From UNDEFINED the first time; later from SHADER_READ_ONLY, keeping the rows there.
  toTransfer.srcAccessMask = layout_ == VK_IMAGE_LAYOUT_UNDEFINED ? 0 : VK_ACCESS_SHADER_READ_BIT;
  toTransfer.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  toTransfer.oldLayout = layout_;
  toTransfer.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  toTransfer.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toTransfer.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toTransfer.image = image_.get();
  toTransfer.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_HOST_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &written, 0, nullptr, 1, &toTransfer);

  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = rowLength;
  region.bufferImageHeight = rows;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {0, static_cast<std::int32_t>(firstRow), 0};
  region.imageExtent = {width_, rows, depth_};
  vkCmdCopyBufferToImage(commands, source.handle(), image_.get(),
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

  VkImageMemoryBarrier toShader = toTransfer;
  toShader.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  toShader.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  toShader.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  toShader.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 1,
                       &toShader);
  NG_VK_CHECK(vkEndCommandBuffer(commands), "upload command buffer");

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  NG_VK_CHECK(vkQueueSubmit(context.queue(), 1, &submit, rawFence), label_);
  NG_TRY(context.waitForFence(rawFence, label_));
  layout_ = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  return okStatus();
}

Result<Sampler> Sampler::create(const Context& context, VkFilter filter,
                                VkSamplerAddressMode address) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter;
  info.minFilter = filter;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = address;
  info.addressModeV = address;
  info.addressModeW = address;
  info.minLod = 0.0f;
  info.maxLod = 0.0f;
  info.unnormalizedCoordinates = VK_FALSE;
  VkSampler sampler = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler),
              "lookup texture sampler");
  Sampler out;
  out.sampler_ = DeviceHandle<VkSampler>(context.device(), sampler, vkDestroySampler);
  return out;
}

}  // namespace noisegen::vk
