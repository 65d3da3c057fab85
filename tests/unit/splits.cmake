# The splits on the CPU (tests/unit/splits_test.cpp): factorization by
# arithmetic against direct evaluation, and what each split reads.
noisegen_add_test(splits_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/splits_test.cpp LABELS unit)
