noisegen_add_test(gpu_splits_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/splits_test.cpp
                  ${CMAKE_CURRENT_LIST_DIR}/prebaked_test.cpp LABELS gpu)
