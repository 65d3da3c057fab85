// What a driver's compiler made of a compute pipeline, read back through
// VK_KHR_pipeline_executable_properties: per executable (one for a compute
// pipeline), the statistics the driver names (RADV: SGPRs, VGPRs, spills, code
// size, LDS, scratch, subgroups per SIMD, ACO's instruction counts and cycle
// estimates) and, when asked, its internal representations (RADV: NIR, ACO IR
// and the disassembly). Only the pipeline is created: no buffer, no dispatch,
// so it works on a device that cannot run anything (RADV's null hardware,
// vk/null_device.h).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compile/compile.h"
#include "util/result.h"
#include "vk/context.h"

namespace noisegen::vk {

struct ExecutableStatistic {
  std::string name;  // as the driver names it, e.g. "VGPRs", "Inverse Throughput"
  std::string description;
  // Every format as a double: booleans 0 or 1, integers exactly below 2^53.
  double value = 0;
};

struct ExecutableRepresentation {
  std::string name;  // e.g. "Assembly"
  std::string description;
  bool isText = true;
  std::string data;  // text without its terminating NUL, or the bytes
};

struct PipelineExecutable {
  std::string name;
  std::string description;
  std::uint32_t subgroupSize = 0;
  std::vector<ExecutableStatistic> statistics;
  std::vector<ExecutableRepresentation> representations;

  // The statistic called `name`; empty when the driver does not report it.
  std::optional<double> statistic(std::string_view name) const;
  // The representation called `name`; nullptr when there is none.
  const ExecutableRepresentation* representation(std::string_view name) const;
};

struct PipelineLayoutDescription {
  // Descriptor type of binding i of set 0, as ComputeKernel::create takes them.
  std::vector<VkDescriptorType> bindings;
  std::uint32_t pushConstantBytes = 0;
};

// Compiles `module` into a compute pipeline on `context` (which must have
// ContextOptions::pipelineStatistics) with the capture flags, and returns its
// executables. `representations` also captures the internal representations.
Result<std::vector<PipelineExecutable>> capturePipelineStatistics(
    const Context& context, const SpirvModule& module, const PipelineLayoutDescription& layout,
    bool representations);

}  // namespace noisegen::vk
