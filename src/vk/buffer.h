// A host-visible storage buffer, persistently mapped. Results are read back
// directly from it: on lavapipe all memory is host memory, and on a GPU a
// host-cached buffer is the simple way to stream bands back.
#pragma once

#include <cstddef>

#include "util/result.h"
#include "vk/context.h"
#include "vk/handle.h"

namespace noisegen::vk {

class Buffer {
 public:
  static Result<Buffer> create(const Context& context, VkDeviceSize size, std::string_view label,
                               VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  VkBuffer handle() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  // Call after the GPU's writes are complete (fence waited) and before reading.
  Status invalidate() const;
  // Call after the host's writes and before the GPU reads them.
  Status flush() const;
  const void* data() const { return mapped_; }
  void* data() { return mapped_; }

 private:
  Buffer() = default;
  VkMappedMemoryRange wholeRange() const;

  DeviceHandle<VkBuffer> buffer_;
  DeviceHandle<VkDeviceMemory> memory_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  bool coherent_ = false;
  void* mapped_ = nullptr;
};

}  // namespace noisegen::vk
