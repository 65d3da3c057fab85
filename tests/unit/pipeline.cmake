noisegen_add_test(pipeline_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/pipeline_test.cpp LABELS unit)
noisegen_add_test(spirv_cache_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/spirv_cache_test.cpp LABELS unit)
