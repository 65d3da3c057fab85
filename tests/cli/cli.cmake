# CLI tests (tests/cli/cli_test.cpp): run the built noisegen binary as a child
# process and check its exit status, stderr and the files it writes, one small
# case per option (glslc's test/option_*.py).
noisegen_add_test(cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cli_test.cpp LABELS cli)
target_compile_definitions(cli_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
add_dependencies(cli_test noisegen)

noisegen_add_test(emit_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/emit_test.cpp LABELS cli)
target_compile_definitions(emit_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>"
                                              NOISEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(emit_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(emit_test noisegen)

add_test(NAME reliability COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/reliability_test.sh $<TARGET_FILE:noisegen>)
set_tests_properties(reliability PROPERTIES LABELS cli TIMEOUT 300)

noisegen_add_test(bake_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/bake_test.cpp LABELS cli)
target_compile_definitions(bake_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
target_link_libraries(bake_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(bake_test noisegen)

# The shaping options: --fractal, --pattern, --period, --derivatives, compare --shaping.
noisegen_add_test(shaping_cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/shaping_cli_test.cpp LABELS cli)
target_compile_definitions(shaping_cli_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
add_dependencies(shaping_cli_test noisegen)

# The request layer seen from the command line: --spec with other options,
# per-command help, options that would do nothing, distinct outputs, manifests.
noisegen_add_test(request_cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/request_cli_test.cpp LABELS cli)
target_compile_definitions(request_cli_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
add_dependencies(request_cli_test noisegen)

# noisegen analyze: the report, --hashes, --hash-stream and bad usage.
noisegen_add_test(analyze_cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/analyze_cli_test.cpp LABELS cli)
target_compile_definitions(analyze_cli_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
target_link_libraries(analyze_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(analyze_cli_test noisegen)

# The short, fixed subset of the hash batteries through dieharder.
add_test(NAME hash_battery COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/hash_battery_test.sh $<TARGET_FILE:noisegen>)
set_tests_properties(hash_battery PROPERTIES LABELS cli TIMEOUT 120)

# Depfiles read by Make and Ninja themselves (escaped names, rebuilds).
add_test(NAME depfile COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/depfile_test.sh $<TARGET_FILE:noisegen>
                              ${PROJECT_SOURCE_DIR})
set_tests_properties(depfile PROPERTIES LABELS cli TIMEOUT 120)

# docs/cli.md's output promises tried as an attacker would (issue 19):
# device nodes made with mknod in a temporary folder, FIFOs, links, signals,
# aliases, transactions, bounded inputs.
add_test(NAME outputs COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/outputs_test.sh $<TARGET_FILE:noisegen>
                              ${PROJECT_SOURCE_DIR})
set_tests_properties(outputs PROPERTIES LABELS cli TIMEOUT 900)

# Outputs engines import (issue 17): volumes, atlases, KTX2, EXR compression and
# half floats, 16-bit PNG, ranges, sRGB, normal maps, tiling, fBm lattice lines,
# each read back by a reader that is not noisegen's own (numpy, OpenImageIO:
# Debian's python3-numpy and python3-openimageio, whose python3 is /usr/bin's).
find_program(NOISEGEN_PYTHON3 NAMES python3 HINTS /usr/bin)
add_test(NAME engine_outputs COMMAND ${NOISEGEN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/engine_outputs_test.py $<TARGET_FILE:noisegen>)
set_tests_properties(engine_outputs PROPERTIES LABELS cli TIMEOUT 600
                     ENVIRONMENT "NODE_PATH=${CMAKE_BINARY_DIR}/node_modules")

# The SPIR-V cache from the command line (compile/spirv_cache.h).
add_test(NAME spirv_cache_cli COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cache_test.sh $<TARGET_FILE:noisegen>)
set_tests_properties(spirv_cache_cli PROPERTIES LABELS cli TIMEOUT 120)

# noisegen stats (RADV's null hardware) and --render-form.
noisegen_add_test(stats_cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/stats_cli_test.cpp LABELS cli)
target_compile_definitions(stats_cli_test PRIVATE NOISEGEN_BINARY="$<TARGET_FILE:noisegen>")
target_link_libraries(stats_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(stats_cli_test noisegen)
