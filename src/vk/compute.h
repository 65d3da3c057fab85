// A compute pipeline with its layouts and one descriptor set of storage
// buffers, and a dispatcher that runs it with Vulkan timestamp queries.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "compile/compile.h"
#include "util/result.h"
#include "vk/buffer.h"
#include "vk/context.h"
#include "vk/handle.h"

namespace noisegen::vk {

class ComputeKernel {
 public:
  // `bindings[i]` is the descriptor type of binding i of set 0
  // (VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, _UNIFORM_BUFFER or _COMBINED_IMAGE_SAMPLER).
  // `flags` go to the pipeline, e.g. VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR
  // (vk/pipeline_stats.h). `specialization[i]` is the 32-bit value of the
  // shader's specialization constant i (a bool is 0 or 1); ids the shader
  // does not declare are ignored, as Vulkan specifies.
  static Result<ComputeKernel> create(const Context& context, const SpirvModule& module,
                                      std::span<const VkDescriptorType> bindings,
                                      std::uint32_t pushConstantBytes,
                                      VkPipelineCreateFlags flags = 0,
                                      std::span<const std::uint32_t> specialization = {});

  // Points binding `binding` of set 0 at the whole buffer.
  void bindBuffer(std::uint32_t binding, const Buffer& buffer);

  // Points a VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER binding at an image
  // view in SHADER_READ_ONLY_OPTIMAL layout and a sampler.
  void bindImage(std::uint32_t binding, VkImageView view, VkSampler sampler);

  VkPipeline pipeline() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return pipelineLayout_.get(); }
  VkDescriptorSet descriptorSet() const { return descriptorSet_; }
  std::uint32_t pushConstantBytes() const { return pushConstantBytes_; }

 private:
  ComputeKernel() = default;

  VkDevice device_ = VK_NULL_HANDLE;
  DeviceHandle<VkShaderModule> shader_;
  DeviceHandle<VkDescriptorSetLayout> setLayout_;
  DeviceHandle<VkPipelineLayout> pipelineLayout_;
  DeviceHandle<VkPipeline> pipeline_;
  DeviceHandle<VkDescriptorPool> pool_;
  VkDescriptorSet descriptorSet_ = VK_NULL_HANDLE;  // freed with pool_
  std::uint32_t pushConstantBytes_ = 0;
  std::vector<VkDescriptorType> types_;
};

struct DispatchTiming {
  double gpuNs = 0;  // from timestamps; 0 when the queue has none
};

// One command buffer, one fence, one timestamp pair, reused per dispatch.
class Dispatcher {
 public:
  static Result<Dispatcher> create(const Context& context);

  // Records, submits and waits for one dispatch of groupsX x groupsY workgroups.
  Result<DispatchTiming> run(const ComputeKernel& kernel, std::uint32_t groupsX,
                             std::uint32_t groupsY, std::span<const std::byte> pushConstants);

 private:
  Dispatcher() = default;

  const Context* context_ = nullptr;
  DeviceHandle<VkCommandPool> pool_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;  // freed with pool_
  DeviceHandle<VkFence> fence_;
  DeviceHandle<VkQueryPool> queries_;
};

}  // namespace noisegen::vk
