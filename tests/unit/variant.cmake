noisegen_add_test(variant_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/variant_test.cpp LABELS unit)
