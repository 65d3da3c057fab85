find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# One helper registers every unit test executable (shaderc_add_tests' habit).
# GPU tests get a private Mesa shader cache so runs do not write to ~/.cache.
function(noisegen_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE noisegen::core noisegen_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # -O1 (after the build type's -O3, so it wins): the tests' own code is
  # assertions around calls into noisegen::core, which keeps its -O3; at -O3
  # the expanded gtest bodies took about 40% of the normal build's compile time.
  target_compile_options(${name} PRIVATE -O1)
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${ARG_LABELS}"
               ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache;NOISEGEN_TEMPLATE_DIR=${PROJECT_SOURCE_DIR}/templates"
    DISCOVERY_TIMEOUT 60)
endfunction()

# Each module's tests are listed in their own file.
include(unit/variant.cmake)
include(unit/request.cmake)
include(unit/ref.cmake)
include(unit/families.cmake)
include(unit/io.cmake)
include(unit/pipeline.cmake)
include(unit/bench.cmake)
include(unit/shaping.cmake)
include(unit/analyze.cmake)
include(gpu/gpu.cmake)
include(unit/splits.cmake)
include(gpu/splits.cmake)
include(unit/stats.cmake)
include(cli/cli.cmake)
include(consumer/consumer.cmake)

# Golden emitted GLSL (tests/golden/cases.txt); ./scripts/update-goldens
# rewrites the files after a deliberate change.
add_test(NAME golden_glsl COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden/check.sh $<TARGET_FILE:noisegen>)
set_tests_properties(golden_glsl PROPERTIES LABELS cli)

# docs/gpu-cost.md's tables are `noisegen stats` output (RADV's null hardware):
# each block's command is run again and must print the block.
add_test(NAME gpu_cost_doc COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/gpu_cost_doc.sh $<TARGET_FILE:noisegen>)
set_tests_properties(gpu_cost_doc PROPERTIES LABELS stats TIMEOUT 600)

# The C++ sources follow .clang-format.
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tests/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES LABELS lint)
