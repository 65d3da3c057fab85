// GLSL -> SPIR-V, in-process with the glslang C++ API; optional optimization
// with SPIRV-Tools (the passes of `spirv-opt -O`).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen {

enum class TargetEnv { vulkan1_0, vulkan1_1, vulkan1_2, vulkan1_3 };

struct CompileOptions {
  TargetEnv target = TargetEnv::vulkan1_0;
  bool optimize = false;

  bool operator==(const CompileOptions&) const = default;
};

struct SpirvModule {
  std::vector<std::uint32_t> words;
};

// `sourceName` labels the source in messages ("noisegen-generated" when the
// source carries #line directives naming the templates). Compile errors are
// runtime errors carrying glslang's log, each line as file:line: message.
Result<SpirvModule> compileCompute(std::string_view glsl, std::string_view sourceName,
                                   const CompileOptions& options = {});

// Runs SPIRV-Tools' validator; the error text is its message.
Status validateSpirv(const SpirvModule& module, TargetEnv target);

}  // namespace noisegen
