target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/template_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/generate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/library_form.cpp
  ${CMAKE_CURRENT_LIST_DIR}/forms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/assembly.cpp
  ${CMAKE_CURRENT_LIST_DIR}/specialization.cpp
  ${CMAKE_CURRENT_LIST_DIR}/metadata.cpp
  ${CMAKE_CURRENT_LIST_DIR}/split_glsl.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shaping_glsl.cpp)
