# Requests: what each command is asked to do, read once from its fields
# (command-line flags or manifest keys) and checked before any work.
target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/numbers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/manifest.cpp
  ${CMAKE_CURRENT_LIST_DIR}/variant_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lookup_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/eval_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bake_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compare_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analyze_request.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stats_request.cpp)
