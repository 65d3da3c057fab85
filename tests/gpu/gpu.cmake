noisegen_add_test(gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/gpu_test.cpp LABELS gpu)
noisegen_add_test(render_runs_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_runs_test.cpp LABELS gpu)
noisegen_add_test(shaping_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/shaping_gpu_test.cpp LABELS gpu)
noisegen_add_test(analyze_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/analyze_gpu_test.cpp LABELS gpu)
