# noisegen stats: compiler statistics of each variant's shaders on RADV's null
# hardware (docs/gpu-cost.md).
target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/shaders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/isa.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collect.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_stats.cpp)
