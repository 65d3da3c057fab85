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

// VkInstance and VkDevice: destroyed by their own calls.
class InstanceHandle {
 public:
  InstanceHandle() = default;
  explicit InstanceHandle(VkInstance instance) : handle_(instance) {}
  InstanceHandle(InstanceHandle&& other) noexcept
      : handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  InstanceHandle& operator=(InstanceHandle&& other) noexcept {
    std::swap(handle_, other.handle_);
    return *this;
  }
  InstanceHandle(const InstanceHandle&) = delete;
  InstanceHandle& operator=(const InstanceHandle&) = delete;
  ~InstanceHandle() {
    if (handle_ != VK_NULL_HANDLE) vkDestroyInstance(handle_, nullptr);
  }
  VkInstance get() const { return handle_; }

 private:
  VkInstance handle_ = VK_NULL_HANDLE;
};

class LogicalDeviceHandle {
 public:
  LogicalDeviceHandle() = default;
  explicit LogicalDeviceHandle(VkDevice device) : handle_(device) {}
  LogicalDeviceHandle(LogicalDeviceHandle&& other) noexcept
      : handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  LogicalDeviceHandle& operator=(LogicalDeviceHandle&& other) noexcept {
    std::swap(handle_, other.handle_);
    return *this;
  }
  LogicalDeviceHandle(const LogicalDeviceHandle&) = delete;
  LogicalDeviceHandle& operator=(const LogicalDeviceHandle&) = delete;
  ~LogicalDeviceHandle() {
    if (handle_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(handle_);
      vkDestroyDevice(handle_, nullptr);
    }
  }
  VkDevice get() const { return handle_; }

 private:
  VkDevice handle_ = VK_NULL_HANDLE;
};

}  // namespace noisegen::vk
