# Fractal sums, tiling, derivatives and seeds on the CPU (tests/unit/shaping_test.cpp).
noisegen_add_test(shaping_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/shaping_test.cpp LABELS unit)
