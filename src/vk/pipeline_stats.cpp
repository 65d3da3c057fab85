#include "vk/pipeline_stats.h"

#include <cstring>

#include "vk/check.h"
#include "vk/compute.h"

namespace noisegen::vk {
namespace {

// The extension's entry points; the loader does not export them, so they come
// from the device.
struct ExecutableFunctions {
  PFN_vkGetPipelineExecutablePropertiesKHR properties = nullptr;
  PFN_vkGetPipelineExecutableStatisticsKHR statistics = nullptr;
  PFN_vkGetPipelineExecutableInternalRepresentationsKHR representations = nullptr;
};

Result<ExecutableFunctions> loadFunctions(VkDevice device) {
  ExecutableFunctions out;
  out.properties = reinterpret_cast<PFN_vkGetPipelineExecutablePropertiesKHR>(
      vkGetDeviceProcAddr(device, "vkGetPipelineExecutablePropertiesKHR"));
  out.statistics = reinterpret_cast<PFN_vkGetPipelineExecutableStatisticsKHR>(
      vkGetDeviceProcAddr(device, "vkGetPipelineExecutableStatisticsKHR"));
  out.representations = reinterpret_cast<PFN_vkGetPipelineExecutableInternalRepresentationsKHR>(
      vkGetDeviceProcAddr(device, "vkGetPipelineExecutableInternalRepresentationsKHR"));
  if (out.properties == nullptr || out.statistics == nullptr || out.representations == nullptr) {
    return runtimeError(
        "the device returned no VK_KHR_pipeline_executable_properties entry points");
  }
  return out;
}

double statisticValue(const VkPipelineExecutableStatisticKHR& statistic) {
  switch (statistic.format) {
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR:
      return statistic.value.b32 ? 1.0 : 0.0;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
      return double(statistic.value.i64);
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR:
      return double(statistic.value.u64);
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_FLOAT64_KHR:
      return statistic.value.f64;
    default:
      return 0.0;
  }
}

Result<std::vector<ExecutableStatistic>> readStatistics(const ExecutableFunctions& functions,
                                                        VkDevice device,
                                                        const VkPipelineExecutableInfoKHR& info) {
  std::uint32_t count = 0;
  NG_VK_CHECK(functions.statistics(device, &info, &count, nullptr), "pipeline statistics");
  std::vector<VkPipelineExecutableStatisticKHR> raw(
      count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR});
  NG_VK_CHECK(functions.statistics(device, &info, &count, raw.data()), "pipeline statistics");
  std::vector<ExecutableStatistic> out;
  for (std::uint32_t i = 0; i < count; ++i)
    out.push_back({raw[i].name, raw[i].description, statisticValue(raw[i])});
  return out;
}

Result<std::vector<ExecutableRepresentation>> readRepresentations(
    const ExecutableFunctions& functions, VkDevice device,
    const VkPipelineExecutableInfoKHR& info) {
  std::uint32_t count = 0;
  NG_VK_CHECK(functions.representations(device, &info, &count, nullptr),
              "pipeline internal representations");
  // Second call: the sizes; third: the data.
  std::vector<VkPipelineExecutableInternalRepresentationKHR> raw(
      count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INTERNAL_REPRESENTATION_KHR});
  NG_VK_CHECK(functions.representations(device, &info, &count, raw.data()),
              "pipeline internal representations");
  std::vector<std::string> data(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    data[i].resize(raw[i].dataSize);
    raw[i].pData = data[i].data();
  }
  NG_VK_CHECK(functions.representations(device, &info, &count, raw.data()),
              "pipeline internal representations");
  std::vector<ExecutableRepresentation> out;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::string text = std::move(data[i]);
    text.resize(raw[i].dataSize);
    if (raw[i].isText) text.resize(std::strlen(text.c_str()));
    out.push_back({raw[i].name, raw[i].description, raw[i].isText == VK_TRUE, std::move(text)});
  }
  return out;
}

}  // namespace

std::optional<double> PipelineExecutable::statistic(std::string_view wanted) const {
  for (const ExecutableStatistic& entry : statistics) {
    if (entry.name == wanted) return entry.value;
  }
  return std::nullopt;
}

const ExecutableRepresentation* PipelineExecutable::representation(std::string_view wanted) const {
  for (const ExecutableRepresentation& entry : representations) {
    if (entry.name == wanted) return &entry;
  }
  return nullptr;
}

Result<std::vector<PipelineExecutable>> capturePipelineStatistics(
    const Context& context, const SpirvModule& module, const PipelineLayoutDescription& layout,
    bool representations) {
  if (!context.pipelineStatisticsEnabled()) {
    return runtimeError("pipeline statistics were not enabled on device '" + context.info().name +
                        "'");
  }
  const VkDevice device = context.device();
  auto functions = loadFunctions(device);
  if (!functions) return functions.error();
  VkPipelineCreateFlags flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
  if (representations) flags |= VK_PIPELINE_CREATE_CAPTURE_INTERNAL_REPRESENTATIONS_BIT_KHR;
  auto kernel =
      ComputeKernel::create(context, module, layout.bindings, layout.pushConstantBytes, flags);
  if (!kernel) return kernel.error();

  VkPipelineInfoKHR pipeline{VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR};
  pipeline.pipeline = kernel->pipeline();
  std::uint32_t count = 0;
  NG_VK_CHECK(functions->properties(device, &pipeline, &count, nullptr), "pipeline executables");
  std::vector<VkPipelineExecutablePropertiesKHR> properties(
      count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR});
  NG_VK_CHECK(functions->properties(device, &pipeline, &count, properties.data()),
              "pipeline executables");

  std::vector<PipelineExecutable> out;
  for (std::uint32_t i = 0; i < count; ++i) {
    PipelineExecutable executable;
    executable.name = properties[i].name;
    executable.description = properties[i].description;
    executable.subgroupSize = properties[i].subgroupSize;
    VkPipelineExecutableInfoKHR info{VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR};
    info.pipeline = kernel->pipeline();
    info.executableIndex = i;
    auto statistics = readStatistics(*functions, device, info);
    if (!statistics) return statistics.error();
    executable.statistics = std::move(*statistics);
    if (representations) {
      auto texts = readRepresentations(*functions, device, info);
      if (!texts) return texts.error();
      executable.representations = std::move(*texts);
    }
    out.push_back(std::move(executable));
  }
  if (out.empty()) return runtimeError("the pipeline reported no executables");
  return out;
}

}  // namespace noisegen::vk
