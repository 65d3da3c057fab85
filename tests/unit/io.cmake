# I/O tests (tests/unit/io_test.cpp). They read files back with OpenEXR and
# libpng directly, so they link both.
noisegen_add_test(io_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/io_test.cpp LABELS unit)
target_link_libraries(io_test PRIVATE OpenEXR::OpenEXR PNG::PNG)
