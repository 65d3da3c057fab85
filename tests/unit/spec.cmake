noisegen_add_test(spec_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/spec_test.cpp LABELS unit)
