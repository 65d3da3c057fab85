target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/error_text.cpp)
