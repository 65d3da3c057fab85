// Move-only owners of Vulkan handles: each handle has exactly one owner that
// destroys it. Members are declared in creation order so that destruction,
// which runs in reverse, frees children before parents.
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

namespace noisegen::vk {

// A handle created from a VkDevice and destroyed by vkDestroyX(device, handle, nullptr)
// (vkFreeMemory has the same shape).
template <typename T>
class DeviceHandle {
 public:
  using Destroy = void (*)(VkDevice, T, const VkAllocationCallbacks*);

  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle, Destroy destroy)
      : device_(device), handle_(handle), destroy_(destroy) {}
  DeviceHandle(DeviceHandle&& other) noexcept { *this = std::move(other); }
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = std::exchange(other.destroy_, nullptr);
    }
    return *this;
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  ~DeviceHandle() { reset(); }

  T get() const { return handle_; }
  const T* address() const { return &handle_; }

  void reset() {
    if (handle_ != VK_NULL_HANDLE && destroy_ != nullptr) destroy_(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

// VkInstance and VkDevice: each destroyed by its own call.
template <typename T, void (*Destroy)(T)>
class RootHandle {
 public:
  RootHandle() = default;
  explicit RootHandle(T handle) : handle_(handle) {}
  RootHandle(RootHandle&& other) noexcept : handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  RootHandle& operator=(RootHandle&& other) noexcept {
    std::swap(handle_, other.handle_);
    return *this;
  }
  RootHandle(const RootHandle&) = delete;
  RootHandle& operator=(const RootHandle&) = delete;
  ~RootHandle() {
    if (handle_ != VK_NULL_HANDLE) Destroy(handle_);
  }
  T get() const { return handle_; }

 private:
  T handle_ = VK_NULL_HANDLE;
};

inline void destroyInstance(VkInstance instance) { vkDestroyInstance(instance, nullptr); }

// The owner waits for the device's work first (Context's destructor does), so
// no queue still uses what goes away.
inline void destroyDevice(VkDevice device) { vkDestroyDevice(device, nullptr); }

using InstanceHandle = RootHandle<VkInstance, destroyInstance>;
using LogicalDeviceHandle = RootHandle<VkDevice, destroyDevice>;

}  // namespace noisegen::vk
