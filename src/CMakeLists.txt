add_library(noisegen_core STATIC)
add_library(noisegen::core ALIAS noisegen_core)

# Each module lists its own sources, so modules can grow independently.
include(util/sources.cmake)
include(variant/sources.cmake)
include(gen/sources.cmake)
include(ref/sources.cmake)
include(compile/sources.cmake)
include(vk/sources.cmake)
include(run/sources.cmake)
include(request/sources.cmake)
include(io/sources.cmake)
include(bench/sources.cmake)
include(analyze/sources.cmake)
include(stats/sources.cmake)

target_include_directories(noisegen_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_definitions(noisegen_core PUBLIC
  NOISEGEN_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_XYZW_ONLY)
target_link_libraries(noisegen_core
  PUBLIC glm::glm Vulkan::Vulkan
  PRIVATE noisegen_warnings noisegen_templates
          glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt
          OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json)
