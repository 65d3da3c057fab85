# GLSL templates, embedded into the library at build time: every .glsl and
# .comp file under templates/, so a new template needs no edit here.
file(GLOB_RECURSE NOISEGEN_TEMPLATE_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
list(SORT NOISEGEN_TEMPLATE_FILES)
list(TRANSFORM NOISEGEN_TEMPLATE_FILES PREPEND "templates/" OUTPUT_VARIABLE template_names)
list(TRANSFORM NOISEGEN_TEMPLATE_FILES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE template_paths)
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DFILES=${template_names}"
          -DOUTPUT=${embedded} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${template_paths} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding GLSL templates"
  VERBATIM)
add_library(noisegen_templates STATIC "${embedded}")
target_include_directories(noisegen_templates PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(NOISEGEN_TEMPLATE_FILES ${NOISEGEN_TEMPLATE_FILES} PARENT_SCOPE)
