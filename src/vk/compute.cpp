#include "vk/compute.h"

#include <array>
#include <string>

#include "vk/check.h"

namespace noisegen::vk {

Result<ComputeKernel> ComputeKernel::create(const Context& context, const SpirvModule& module,
                                            std::span<const VkDescriptorType> types,
                                            std::uint32_t pushConstantBytes,
                                            VkPipelineCreateFlags flags,
                                            std::span<const std::uint32_t> specialization) {
  const auto count = static_cast<std::uint32_t>(types.size());
  const VkDevice device = context.device();
  ComputeKernel out;
  out.device_ = device;
  out.pushConstantBytes_ = pushConstantBytes;
  out.types_.assign(types.begin(), types.end());

  VkShaderModuleCreateInfo shaderInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  shaderInfo.codeSize = module.words.size() * sizeof(std::uint32_t);
  shaderInfo.pCode = module.words.data();
  VkShaderModule shader = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateShaderModule(device, &shaderInfo, nullptr, &shader), "noise shader");
  out.shader_ = DeviceHandle<VkShaderModule>(device, shader, vkDestroyShaderModule);

  std::vector<VkDescriptorSetLayoutBinding> bindings(count);
  std::vector<VkDescriptorPoolSize> poolSizes;
  for (std::uint32_t i = 0; i < count; ++i) {
    bindings[i] = {i, types[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    poolSizes.push_back({types[i], 1});
  }
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = count;
  setInfo.pBindings = bindings.data();
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout),
              "descriptor set layout");
  out.setLayout_ =
      DeviceHandle<VkDescriptorSetLayout>(device, setLayout, vkDestroyDescriptorSetLayout);

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = pushConstantBytes > 0 ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout),
              "pipeline layout");
  out.pipelineLayout_ =
      DeviceHandle<VkPipelineLayout>(device, pipelineLayout, vkDestroyPipelineLayout);

  VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipelineInfo.flags = flags;
  pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipelineInfo.stage.module = shader;
  pipelineInfo.stage.pName = "main";
  std::vector<VkSpecializationMapEntry> entries;
  for (std::uint32_t id = 0; id < specialization.size(); ++id) {
    entries.push_back({id, id * std::uint32_t{sizeof(std::uint32_t)}, sizeof(std::uint32_t)});
  }
  VkSpecializationInfo constants{};
  constants.mapEntryCount = static_cast<std::uint32_t>(entries.size());
  constants.pMapEntries = entries.data();
  constants.dataSize = specialization.size_bytes();
  constants.pData = specialization.data();
  if (!entries.empty()) pipelineInfo.stage.pSpecializationInfo = &constants;
  pipelineInfo.layout = pipelineLayout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  NG_VK_CHECK(
      vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline),
      "noise compute pipeline");
  out.pipeline_ = DeviceHandle<VkPipeline>(device, pipeline, vkDestroyPipeline);

  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = static_cast<std::uint32_t>(poolSizes.size());
  poolInfo.pPoolSizes = poolSizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool), "descriptor pool");
  out.pool_ = DeviceHandle<VkDescriptorPool>(device, pool, vkDestroyDescriptorPool);

  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = pool;
  allocate.descriptorSetCount = 1;
  allocate.pSetLayouts = &setLayout;
  NG_VK_CHECK(vkAllocateDescriptorSets(device, &allocate, &out.descriptorSet_), "descriptor set");
  return out;
}

void ComputeKernel::bindBuffer(std::uint32_t binding, const Buffer& buffer) {
  VkDescriptorBufferInfo bufferInfo{buffer.handle(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptorSet_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = types_[binding];
  write.pBufferInfo = &bufferInfo;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void ComputeKernel::bindImage(std::uint32_t binding, VkImageView view, VkSampler sampler) {
  VkDescriptorImageInfo imageInfo{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptorSet_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = types_[binding];
  write.pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

Result<Dispatcher> Dispatcher::create(const Context& context) {
  const VkDevice device = context.device();
  Dispatcher out;
  out.context_ = &context;

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = context.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "command pool");
  out.pool_ = DeviceHandle<VkCommandPool>(device, pool, vkDestroyCommandPool);

  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  NG_VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &out.commands_), "command buffer");

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &fence), "dispatch fence");
  out.fence_ = DeviceHandle<VkFence>(device, fence, vkDestroyFence);

  if (context.timestampPeriodNs() > 0) {
    VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queryInfo.queryCount = 2;
    VkQueryPool queries = VK_NULL_HANDLE;
    NG_VK_CHECK(vkCreateQueryPool(device, &queryInfo, nullptr, &queries), "timestamp queries");
    out.queries_ = DeviceHandle<VkQueryPool>(device, queries, vkDestroyQueryPool);
  }
  return out;
}

Result<DispatchTiming> Dispatcher::run(const ComputeKernel& kernel, std::uint32_t groupsX,
                                       std::uint32_t groupsY,
                                       std::span<const std::byte> pushConstants) {
  const VkDevice device = context_->device();
  const VkQueryPool queries = queries_.get();
  NG_VK_CHECK(vkResetCommandBuffer(commands_, 0), "command buffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  NG_VK_CHECK(vkBeginCommandBuffer(commands_, &begin), "command buffer");
  if (queries != VK_NULL_HANDLE) {
    vkCmdResetQueryPool(commands_, queries, 0, 2);
    vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
  }
  vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline());
  const VkDescriptorSet set = kernel.descriptorSet();
  vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout(), 0, 1, &set, 0,
                          nullptr);
  if (!pushConstants.empty()) {
    vkCmdPushConstants(commands_, kernel.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<std::uint32_t>(pushConstants.size()), pushConstants.data());
  }
  vkCmdDispatch(commands_, groupsX, groupsY, 1);
  if (queries != VK_NULL_HANDLE) {
    vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
  }
  // Make the shader's writes visible to the host's reads after the fence.
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
  NG_VK_CHECK(vkEndCommandBuffer(commands_), "command buffer");

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands_;
  const VkFence fence = fence_.get();
  NG_VK_CHECK(vkResetFences(device, 1, &fence), "dispatch fence");
  NG_VK_CHECK(vkQueueSubmit(context_->queue(), 1, &submit, fence), "noise dispatch");
  NG_TRY(context_->waitForFence(fence, "noise dispatch"));

  DispatchTiming timing;
  if (queries != VK_NULL_HANDLE) {
    std::array<std::uint64_t, 2> ticks{};
    NG_VK_CHECK(vkGetQueryPoolResults(device, queries, 0, 2, sizeof ticks, ticks.data(),
                                      sizeof(std::uint64_t),
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
                "timestamp queries");
    timing.gpuNs = double(ticks[1] - ticks[0]) * context_->timestampPeriodNs();
  }
  return timing;
}

}  // namespace noisegen::vk
