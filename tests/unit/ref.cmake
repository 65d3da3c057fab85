# CPU reference tests (tests/unit/ref_test.cpp).
noisegen_add_test(ref_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/ref_test.cpp LABELS unit)
