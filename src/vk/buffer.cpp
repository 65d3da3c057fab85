#include "vk/buffer.h"

#include <string>

#include "vk/check.h"

namespace noisegen::vk {

Result<Buffer> Buffer::create(const Context& context, VkDeviceSize size, std::string_view label,
                              VkBufferUsageFlags usage) {
  const VkDevice device = context.device();
  const std::string object = std::string(label) + ", " + std::to_string(size) + " bytes";
  Buffer out;
  out.device_ = device;
  out.size_ = size;

  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer), object);
  out.buffer_ = DeviceHandle<VkBuffer>(device, buffer, vkDestroyBuffer);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  auto type = context.memoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                 VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  if (!type) return type.error();
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &memory);
  out.coherent_ = memory.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = *type;
  VkDeviceMemory deviceMemory = VK_NULL_HANDLE;
  NG_VK_CHECK(vkAllocateMemory(device, &allocate, nullptr, &deviceMemory), object);
  out.memory_ = DeviceHandle<VkDeviceMemory>(device, deviceMemory, vkFreeMemory);
  NG_VK_CHECK(vkBindBufferMemory(device, buffer, deviceMemory, 0), object);
  // Unmapped implicitly by vkFreeMemory.
  NG_VK_CHECK(vkMapMemory(device, deviceMemory, 0, VK_WHOLE_SIZE, 0, &out.mapped_), object);
  return out;
}

Status Buffer::invalidate() const {
  if (coherent_) return okStatus();
  const VkMappedMemoryRange range = wholeRange();
  NG_VK_CHECK(vkInvalidateMappedMemoryRanges(device_, 1, &range), "mapped buffer");
  return okStatus();
}

Status Buffer::flush() const {
  if (coherent_) return okStatus();
  const VkMappedMemoryRange range = wholeRange();
  NG_VK_CHECK(vkFlushMappedMemoryRanges(device_, 1, &range), "mapped buffer");
  return okStatus();
}

VkMappedMemoryRange Buffer::wholeRange() const {
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_.get();
  range.offset = 0;
  range.size = VK_WHOLE_SIZE;
  return range;
}

}  // namespace noisegen::vk
