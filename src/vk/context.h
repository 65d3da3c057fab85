// The Vulkan instance, the chosen physical device, its logical device and one
// compute queue. Lavapipe (Mesa's software driver) is the default device.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "util/result.h"
#include "vk/handle.h"

namespace noisegen::vk {

struct DeviceInfo {
  int index = 0;
  std::string name;
  std::string driverName;  // e.g. "llvmpipe"
  std::string driverInfo;  // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
  std::string type;        // "cpu", "discrete-gpu", ...
  std::uint32_t apiVersion = 0;
  bool isLavapipe = false;
  // RADV's null hardware (vk/null_device.h): it compiles pipelines but runs
  // nothing, and has no queue to wait on.
  bool isNullHardware = false;
};

struct ContextOptions {
  // Empty: lavapipe when present, else the first device. Digits: the index
  // from `noisegen list`. Otherwise a case-insensitive substring of the name.
  std::string device;
  // Enables VK_LAYER_KHRONOS_validation and counts its messages
  // (also enabled by the environment variable NOISEGEN_VALIDATION=1).
  bool validation = false;
  // Enables VK_KHR_pipeline_executable_properties (compiler statistics and
  // disassembly of pipelines, vk/pipeline_stats.h); a device without it is a
  // runtime error naming the device.
  bool pipelineStatistics = false;
  // How long a dispatch or upload may take before it counts as hung; the
  // environment variable NOISEGEN_FENCE_TIMEOUT_MS overrides it.
  std::uint64_t fenceTimeoutMs = 600000;
};

// Called with the message when a fence wait times out. A hung device still
// writes into memory that any normal return would free (destructors run as
// the error travels up), so the handler must not return: the command line's
// removes the temporaries and exits 1. Without one, waitForFence goes on
// waiting, as Vulkan itself would.
using DeviceHungHandler = void (*)(const std::string& message);
void setDeviceHungHandler(DeviceHungHandler handler);

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  ~Context();

  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkDevice device() const { return device_.get(); }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const DeviceInfo& info() const { return info_; }
  // Nanoseconds per timestamp tick; 0 when the queue has no timestamps.
  double timestampPeriodNs() const { return timestampPeriodNs_; }

  // Waits for `fence`; past the timeout, the device-hung handler is called
  // with a message naming `what` (see setDeviceHungHandler).
  Status waitForFence(VkFence fence, std::string_view what) const;
  const VkPhysicalDeviceLimits& limits() const { return limits_; }

  // A memory type with all `required` properties, preferring `preferred` too.
  Result<std::uint32_t> memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                   VkMemoryPropertyFlags preferred) const;

  // Validation messages reported so far (0 without validation).
  int validationMessages() const;
  bool validationEnabled() const { return validation_ != nullptr; }
  // Whether VK_KHR_pipeline_executable_properties is enabled (ContextOptions).
  bool pipelineStatisticsEnabled() const { return pipelineStatistics_; }
  // Whether shaders may use 64-bit integers (the device feature, enabled).
  bool shaderInt64() const { return shaderInt64_; }

 private:
  Context() = default;
  struct Validation;

  InstanceHandle instance_;
  std::unique_ptr<Validation> validation_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  LogicalDeviceHandle device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  DeviceInfo info_;
  double timestampPeriodNs_ = 0;
  std::uint64_t fenceTimeoutMs_ = 600000;
  VkPhysicalDeviceLimits limits_{};
  bool pipelineStatistics_ = false;
  bool shaderInt64_ = false;
};

// Every device the loader reports, for `noisegen list`.
Result<std::vector<DeviceInfo>> listDevices();

}  // namespace noisegen::vk
