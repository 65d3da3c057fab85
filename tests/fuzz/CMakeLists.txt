# libFuzzer targets for the input parsers. A project of its own, built by
# scripts/fuzz with clang (not part of the main build): it instruments the
# whole library for coverage and ASan/UBSan, then links each fuzzer against it.
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16
cmake_minimum_required(VERSION 3.25)
project(noisegen_fuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# libFuzzer needs clang; clang 16 is the first to accept the C++20 lambda
# captures of structured bindings that src/ uses (clang 14 rejects them).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
  message(FATAL_ERROR "the fuzzers need clang 16 or later; configure with -DCMAKE_CXX_COMPILER=clang++-16")
endif()

# The library's own build, without its tests; EXCLUDE_FROM_ALL, so only what
# the fuzzers link is built. Warnings stay warnings: the main build is checked
# with -Werror under GCC, this one only needs to build.
set(NOISEGEN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(NOISEGEN_WERROR OFF CACHE BOOL "" FORCE)
set(NOISEGEN_SANITIZE OFF CACHE BOOL "" FORCE)

# Every translation unit gets coverage feedback and the sanitizers; any UB
# report stops the run so libFuzzer records the input. Not vptr: Debian's
# glslang is built without RTTI, so the typeinfo the check needs for
# glslang::TShader does not exist and the link fails.
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
               -fno-omit-frame-pointer -g)
add_compile_options(${fuzz_flags} -fsanitize=fuzzer-no-link)
add_link_options(-fsanitize=address,undefined)

get_filename_component(noisegen_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_subdirectory("${noisegen_root}" noisegen EXCLUDE_FROM_ALL)

foreach(fuzzer variant_fuzzer points_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE noisegen::core)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
