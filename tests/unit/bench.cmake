# noisegen bench: statistics, output formats, the matrix, and tiny real runs on
# lavapipe and the CPU peers. The test reads the JSON it checks with nlohmann.
noisegen_add_test(bench_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_test.cpp LABELS unit)
target_link_libraries(bench_test PRIVATE nlohmann_json::nlohmann_json)
