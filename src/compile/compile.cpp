#include "compile/compile.h"

#include <mutex>
#include <string>
#include <string_view>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "compile/spirv_cache.h"

namespace noisegen {
namespace {

// glslang's built-in symbol tables are per process; parse() fails with an
// empty log without this. Never finalized: tables live until exit.
void initializeGlslangOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

struct EnvVersions {
  glslang::EShTargetClientVersion client;
  glslang::EShTargetLanguageVersion spirv;
  spv_target_env tools;
};

EnvVersions versionsOf(TargetEnv target) {
  switch (target) {
    case TargetEnv::vulkan1_0:
      return {glslang::EShTargetVulkan_1_0, glslang::EShTargetSpv_1_0, SPV_ENV_VULKAN_1_0};
    case TargetEnv::vulkan1_1:
      return {glslang::EShTargetVulkan_1_1, glslang::EShTargetSpv_1_3, SPV_ENV_VULKAN_1_1};
    case TargetEnv::vulkan1_2:
      return {glslang::EShTargetVulkan_1_2, glslang::EShTargetSpv_1_5, SPV_ENV_VULKAN_1_2};
    case TargetEnv::vulkan1_3:
      break;
  }
  return {glslang::EShTargetVulkan_1_3, glslang::EShTargetSpv_1_6, SPV_ENV_VULKAN_1_3};
}

std::string trimTrailingNewlines(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// glslang's log as two lines: a summary naming the first error and the
// count, then every message on the second line (so a caller that shows one
// line still says what went wrong, and a long log stays two lines).
std::string summarizeLog(std::string_view what, const std::string& log) {
  std::string first;
  std::string all;
  int errors = 0;
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    std::string line = log.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    all += (all.empty() ? "" : " | ") + line;
    constexpr std::string_view kError = "ERROR: ";
    // glslang closes with "ERROR: N compilation errors.  No code generated."
    if (line.rfind(kError, 0) == 0 && line.find("compilation errors") == std::string::npos) {
      if (++errors == 1) first = line.substr(kError.size());
    }
  }
  if (first.empty()) first = all.substr(0, all.find(" | "));
  const std::string count =
      errors > 1 ? " (and " + std::to_string(errors - 1) + " more)" : std::string();
  return std::string(what) + ": " + first + count + "\nglslang: " + all;
}

// Everything the words depend on (compile/spirv_cache.h).
std::string cacheKey(std::string_view glsl, std::string_view sourceName,
                     const CompileOptions& options) {
  std::string key = "noisegen " NOISEGEN_VERSION "; glslang ";
  key += std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH) + "; target " +
         std::to_string(static_cast<int>(options.target)) + "; optimize " +
         (options.optimize ? "1" : "0") + "; name ";
  key += sourceName;
  key += "\n";
  key += glsl;
  return key;
}

Result<SpirvModule> compileUncached(std::string_view glsl, std::string_view sourceName,
                                    const CompileOptions& options);

}  // namespace

Result<SpirvModule> compileCompute(std::string_view glsl, std::string_view sourceName,
                                   const CompileOptions& options) {
  const std::string key = cacheKey(glsl, sourceName, options);
  if (auto words = loadCachedSpirv(key)) return SpirvModule{std::move(*words)};
  auto module = compileUncached(glsl, sourceName, options);
  if (module) storeCachedSpirv(key, module->words);
  return module;
}

namespace {

Result<SpirvModule> compileUncached(std::string_view glsl, std::string_view sourceName,
                                    const CompileOptions& options) {
  initializeGlslangOnce();
  const EnvVersions env = versionsOf(options.target);
  const std::string source(glsl);
  const std::string name(sourceName);
  const char* strings[] = {source.c_str()};
  const int lengths[] = {static_cast<int>(source.size())};
  const char* names[] = {name.c_str()};

  glslang::TShader shader(EShLangCompute);
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, env.client);
  shader.setEnvTarget(glslang::EShTargetSpv, env.spirv);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    return runtimeError(summarizeLog("GLSL compile failed", shader.getInfoLog()));
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    return runtimeError(summarizeLog("GLSL link failed", program.getInfoLog()));
  }

  SpirvModule module;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions spvOptions;
  spvOptions.disableOptimizer = true;  // SPIRV-Tools below, when asked
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), module.words, &logger,
                        &spvOptions);
  if (!logger.getAllMessages().empty() && module.words.empty()) {
    return runtimeError("SPIR-V generation failed: " + logger.getAllMessages());
  }

  if (options.optimize) {
    spvtools::Optimizer optimizer(env.tools);
    std::string optimizerLog;
    optimizer.SetMessageConsumer(
        [&](spv_message_level_t, const char*, const spv_position_t&, const char* message) {
          optimizerLog += message;
          optimizerLog += '\n';
        });
    optimizer.RegisterPerformancePasses();
    std::vector<std::uint32_t> optimized;
    if (!optimizer.Run(module.words.data(), module.words.size(), &optimized)) {
      return runtimeError("SPIR-V optimization failed: " + trimTrailingNewlines(optimizerLog));
    }
    module.words = std::move(optimized);
  }
  return module;
}

}  // namespace

Status validateSpirv(const SpirvModule& module, TargetEnv target) {
  spvtools::SpirvTools tools(versionsOf(target).tools);
  std::string log;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&,
                               const char* message) { log += message; });
  if (!tools.Validate(module.words)) return runtimeError("SPIR-V validation failed: " + log);
  return okStatus();
}

}  // namespace noisegen
