// Loads the two shaders noisegen generated at build time and runs each on
// the first Vulkan device (lavapipe in the tests), with raw Vulkan calls and
// nothing from noisegen but the generated files. Prints "x y value" for a few
// pixels of each render, for the test to compare with `noisegen eval`.
#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "pcg2.h"

namespace {

void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) {
    std::fprintf(stderr, "consumer: %s failed (%d)\n", what, static_cast<int>(result));
    std::exit(1);
  }
}

// Push constants as the shader's JSON metadata lists them.
struct Params {
  int originCell[4];
  float originFrac[4];
  float stepX[4];
  float stepY[4];
  unsigned width, rows, firstRow, firstColumn;
};

struct Vulkan {
  VkInstance instance{};
  VkPhysicalDevice physical{};
  VkDevice device{};
  VkQueue queue{};
};

Vulkan open() {
  Vulkan vk;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_0;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  check(vkCreateInstance(&info, nullptr, &vk.instance), "vkCreateInstance");
  uint32_t count = 1;
  VkResult result = vkEnumeratePhysicalDevices(vk.instance, &count, &vk.physical);
  if (result != VK_INCOMPLETE) check(result, "vkEnumeratePhysicalDevices");
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = 0;  // lavapipe's one family does compute
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo device{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device.queueCreateInfoCount = 1;
  device.pQueueCreateInfos = &queue;
  check(vkCreateDevice(vk.physical, &device, nullptr, &vk.device), "vkCreateDevice");
  vkGetDeviceQueue(vk.device, 0, 0, &vk.queue);
  return vk;
}

std::vector<float> render(const Vulkan& vk, const uint32_t* code, size_t bytes,
                          const Params& params) {
  const VkDeviceSize size = VkDeviceSize(params.width) * params.rows * sizeof(float);
  VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bufferInfo.size = size;
  bufferInfo.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer;
  check(vkCreateBuffer(vk.device, &bufferInfo, nullptr, &buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(vk.device, buffer, &requirements);
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(vk.physical, &memory);
  uint32_t type = 0;
  const VkMemoryPropertyFlags wanted =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  while ((memory.memoryTypes[type].propertyFlags & wanted) != wanted ||
         !(requirements.memoryTypeBits & (1u << type))) {
    ++type;
  }
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = type;
  VkDeviceMemory deviceMemory;
  check(vkAllocateMemory(vk.device, &allocate, nullptr, &deviceMemory), "vkAllocateMemory");
  check(vkBindBufferMemory(vk.device, buffer, deviceMemory, 0), "vkBindBufferMemory");

  VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  moduleInfo.codeSize = bytes;
  moduleInfo.pCode = code;
  VkShaderModule module;
  check(vkCreateShaderModule(vk.device, &moduleInfo, nullptr, &module), "vkCreateShaderModule");
  VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                                       VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 1;
  setInfo.pBindings = &binding;
  VkDescriptorSetLayout setLayout;
  check(vkCreateDescriptorSetLayout(vk.device, &setInfo, nullptr, &setLayout), "set layout");
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Params)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  VkPipelineLayout layout;
  check(vkCreatePipelineLayout(vk.device, &layoutInfo, nullptr, &layout), "pipeline layout");
  VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipelineInfo.stage.module = module;
  pipelineInfo.stage.pName = "main";
  pipelineInfo.layout = layout;
  VkPipeline pipeline;
  check(vkCreateComputePipelines(vk.device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline),
        "pipeline");
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  VkDescriptorPool pool;
  check(vkCreateDescriptorPool(vk.device, &poolInfo, nullptr, &pool), "descriptor pool");
  VkDescriptorSetAllocateInfo setAllocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  setAllocate.descriptorPool = pool;
  setAllocate.descriptorSetCount = 1;
  setAllocate.pSetLayouts = &setLayout;
  VkDescriptorSet set;
  check(vkAllocateDescriptorSets(vk.device, &setAllocate, &set), "descriptor set");
  VkDescriptorBufferInfo bufferDescriptor{buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &bufferDescriptor;
  vkUpdateDescriptorSets(vk.device, 1, &write, 0, nullptr);

  VkCommandPoolCreateInfo commandPoolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  VkCommandPool commandPool;
  check(vkCreateCommandPool(vk.device, &commandPoolInfo, nullptr, &commandPool), "command pool");
  VkCommandBufferAllocateInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  commandInfo.commandPool = commandPool;
  commandInfo.commandBufferCount = 1;
  VkCommandBuffer commands;
  check(vkAllocateCommandBuffers(vk.device, &commandInfo, &commands), "command buffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  check(vkBeginCommandBuffer(commands, &begin), "begin");
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof params, &params);
  vkCmdDispatch(commands, (params.width + 15) / 16, (params.rows + 15) / 16, 1);
  check(vkEndCommandBuffer(commands), "end");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  check(vkQueueSubmit(vk.queue, 1, &submit, VK_NULL_HANDLE), "submit");
  check(vkQueueWaitIdle(vk.queue), "wait");

  void* mapped;
  check(vkMapMemory(vk.device, deviceMemory, 0, size, 0, &mapped), "map");
  std::vector<float> values(params.width * params.rows);
  std::memcpy(values.data(), mapped, size);
  vkUnmapMemory(vk.device, deviceMemory);
  vkDestroyCommandPool(vk.device, commandPool, nullptr);
  vkDestroyDescriptorPool(vk.device, pool, nullptr);
  vkDestroyPipeline(vk.device, pipeline, nullptr);
  vkDestroyPipelineLayout(vk.device, layout, nullptr);
  vkDestroyDescriptorSetLayout(vk.device, setLayout, nullptr);
  vkDestroyShaderModule(vk.device, module, nullptr);
  vkFreeMemory(vk.device, deviceMemory, nullptr);
  vkDestroyBuffer(vk.device, buffer, nullptr);
  return values;
}

void print(const char* label, const std::vector<float>& values, const Params& params, int dim) {
  for (unsigned j = 0; j < params.rows; j += 7) {
    for (unsigned i = 0; i < params.width; i += 5) {
      double p[4];
      for (int axis = 0; axis < 4; ++axis) {
        p[axis] = params.originCell[axis] + params.originFrac[axis] + params.stepX[axis] * i +
                  params.stepY[axis] * j;
      }
      std::printf("%s", label);
      for (int axis = 0; axis < dim; ++axis) std::printf(" %.9g", p[axis]);
      std::printf(" %.9g\n", values[j * params.width + i]);
    }
  }
}

}  // namespace

int main() {
  Vulkan vk = open();
  Params params{
      {-3, 2, 0, 0}, {0.25f, 0.5f, 0.5f, 0.0f}, {0.125f, 0, 0, 0}, {0, 0.125f, 0, 0}, 32, 16, 0, 0};

  std::ifstream file(MODIFIED3_SPV, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  print("modified3", render(vk, words.data(), bytes.size(), params), params, 3);

  params.originFrac[2] = 0;  // 2D: components past the dimension are zero
  print("pcg2", render(vk, pcg2, pcg2_size, params), params, 2);

  vkDestroyDevice(vk.device, nullptr);
  vkDestroyInstance(vk.instance, nullptr);
  return 0;
}
