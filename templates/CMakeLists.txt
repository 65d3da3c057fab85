# GLSL templates, embedded into the library at build time.
set(NOISEGEN_TEMPLATE_FILES
  fade.glsl
  tables.glsl
  hash/perm.glsl
  hash/mod61.glsl
  hash/mod289.glsl
  hash/pcg.glsl
  gradient/corner.glsl
  gradient/edge.glsl
  gradient/sphere.glsl
  lattice.glsl
  noise/noise1.glsl
  noise/noise2.glsl
  noise/noise3.glsl
  noise/noise4.glsl
  main/render.comp
  main/render_gpu.comp
  main/eval.comp
  main/hash_probe.comp
  main/library.glsl
  shaping/lattice.glsl
  shaping/fractal.glsl
  shaping/pattern.glsl
  main/render_shaped.comp
  main/eval_shaped.comp
  main/library_shaped.glsl)
# Texture-based splits (docs/splits.md) and their bake shader.
list(APPEND NOISEGEN_TEMPLATE_FILES
  split/texture.glsl
  split/texture_bake.glsl
  split/factorized.glsl
  split/factorized_bake.glsl
  split/table.glsl
  split/table_bake.glsl
  split/render.comp
  main/bake.comp)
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
