noisegen_add_test(variant_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/variant_test.cpp LABELS unit)
target_compile_definitions(variant_test PRIVATE NOISEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
