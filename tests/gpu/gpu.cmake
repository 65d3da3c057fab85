noisegen_add_test(gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/gpu_test.cpp LABELS gpu)
noisegen_add_test(render_runs_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_runs_test.cpp LABELS gpu)
noisegen_add_test(render_shaped_runs_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_shaped_runs_test.cpp LABELS gpu)
noisegen_add_test(shaping_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/shaping_gpu_test.cpp LABELS gpu)
noisegen_add_test(analyze_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/analyze_gpu_test.cpp LABELS gpu)
noisegen_add_test(library_compose_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/library_compose_test.cpp LABELS gpu)
noisegen_add_test(volume_texture_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/volume_texture_test.cpp LABELS gpu)
noisegen_add_test(families_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/families_gpu_test.cpp LABELS gpu)
target_compile_definitions(families_gpu_test PRIVATE NOISEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Cellular noise on lavapipe: every feature and metric against the reference,
# the render's run reuse, derivatives, tiling, and the ashima-cellular preset
# against webgl-noise's cellular (bench/custom/webgl_cellular2/3.glsl).
noisegen_add_test(cellular_gpu_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cellular_gpu_test.cpp LABELS gpu)
target_compile_definitions(cellular_gpu_test PRIVATE NOISEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
