# Fractal sums, tiling, derivatives and seeds on the CPU (tests/unit/using_test.cpp).
noisegen_add_test(using_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/using_test.cpp LABELS unit)
