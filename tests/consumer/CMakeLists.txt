# A separate project that uses noisegen the way an engine would: through its
# installed CMake package, generating two shaders at build time.
cmake_minimum_required(VERSION 3.25)
project(noisegen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(noisegen CONFIG REQUIRED)
find_package(Vulkan REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Vulkan::Vulkan)
# 3D modified noise as a SPIR-V file, 2D corner/pcg noise as a C header.
noisegen_add_shader(consumer NAME modified3 SPEC d3-corner-mod61-quintic-compute FORMAT spirv)
noisegen_add_shader(consumer NAME pcg2 SPEC d2-corner-pcg-quintic-compute FORMAT c-header)
target_compile_definitions(consumer PRIVATE
  MODIFIED3_SPV="${CMAKE_CURRENT_BINARY_DIR}/noisegen/modified3.spv")
