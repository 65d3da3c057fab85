cmake_minimum_required(VERSION 3.25)
project(noisegen VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NOISEGEN_WERROR "Treat compiler warnings as errors" ON)
option(NOISEGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NOISEGEN_BUILD_TESTS "Build the test suite" ON)

# Threads must be found before glslang: its exported targets name Threads::Threads.
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PNG REQUIRED)

add_library(noisegen_warnings INTERFACE)
target_compile_options(noisegen_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion
                                                  # `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` value-initializes
                                                  # the rest on purpose: the Vulkan idiom.
                                                  -Wno-missing-field-initializers)
# GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3
# (GCC bug 105329); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(noisegen_warnings INTERFACE -Wno-restrict)
endif()
if(NOISEGEN_WERROR)
  target_compile_options(noisegen_warnings INTERFACE -Werror)
endif()
if(NOISEGEN_SANITIZE)
  # -fno-sanitize=vptr: Debian's glslang is built without RTTI, and UBSan's
  # vptr check needs the typeinfo of glslang's classes to link.
  # -O1 (after the build type's -O3 on the command line, so it wins): the
  # instrumented build at -O3 took 23 of CI's 47 minutes, and AddressSanitizer's
  # documentation asks for -O1 or higher for reasonable speed.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize=vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

add_subdirectory(templates)
add_subdirectory(src)
add_subdirectory(cli)

if(NOISEGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation and the CMake package (find_package(noisegen CONFIG)).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(NOISEGEN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/noisegen")
set(NOISEGEN_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/noisegen")
install(TARGETS noisegen EXPORT noisegenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT noisegenTargets NAMESPACE noisegen:: DESTINATION ${NOISEGEN_INSTALL_CMAKEDIR})
install(DIRECTORY templates/ DESTINATION ${NOISEGEN_INSTALL_DATADIR}/templates
        FILES_MATCHING PATTERN "*.glsl" PATTERN "*.comp")
configure_package_config_file(cmake/noisegenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/noisegenConfig.cmake
  INSTALL_DESTINATION ${NOISEGEN_INSTALL_CMAKEDIR}
  PATH_VARS NOISEGEN_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/noisegenConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/noisegenConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/noisegenConfigVersion.cmake
              cmake/noisegenAddShader.cmake
        DESTINATION ${NOISEGEN_INSTALL_CMAKEDIR})
