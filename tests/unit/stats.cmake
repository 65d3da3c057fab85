# noisegen stats and what it measured: the disassembly counts and reports
# (no device), the integer identities behind the cheaper mod61 templates, the
# render forms' equality on lavapipe, and statistics on RADV's null hardware
# (Mesa's RADV, no GPU).
noisegen_add_test(stats_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/stats_test.cpp LABELS unit)
target_link_libraries(stats_test PRIVATE nlohmann_json::nlohmann_json)
noisegen_add_test(hash_arithmetic_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/hash_arithmetic_test.cpp
                  LABELS unit)
noisegen_add_test(render_form_test SOURCES ${PROJECT_SOURCE_DIR}/tests/gpu/render_form_test.cpp
                  LABELS gpu)
noisegen_add_test(null_device_test SOURCES ${PROJECT_SOURCE_DIR}/tests/gpu/null_device_test.cpp
                  LABELS stats)
target_link_libraries(null_device_test PRIVATE nlohmann_json::nlohmann_json)
