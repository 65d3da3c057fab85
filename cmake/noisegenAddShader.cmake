# noisegen_add_shader(<target> NAME <name> SPEC <canonical variant>
#                     [FORMAT spirv|c-header|glsl] [AS shader|library]
#                     [OUTPUT_DIR dir] [PREFIX ng_] [TARGET_ENV vulkan1.0] [OPTIMIZE])
#
# Generates <OUTPUT_DIR>/<name>.{spv,h,glsl} (default OUTPUT_DIR:
# ${CMAKE_CURRENT_BINARY_DIR}/noisegen) and <name>.json (binding metadata) at
# build time with `noisegen emit`, and adds them to <target>'s sources. The
# templates are read from the installed copies (--template-dir) and listed in
# a depfile, so editing a template regenerates exactly the shaders that read
# it; an output whose bytes did not change keeps its timestamp.
function(noisegen_add_shader target)
  cmake_parse_arguments(ARG "OPTIMIZE" "NAME;SPEC;FORMAT;AS;OUTPUT_DIR;PREFIX;TARGET_ENV" "" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SPEC)
    message(FATAL_ERROR "noisegen_add_shader(${target}): NAME and SPEC are required")
  endif()
  if(NOT ARG_FORMAT)
    set(ARG_FORMAT spirv)
  endif()
  if(NOT ARG_AS)
    set(ARG_AS shader)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/noisegen")
  endif()
  if(ARG_FORMAT STREQUAL "spirv")
    set(extension spv)
  elseif(ARG_FORMAT STREQUAL "c-header")
    set(extension h)
  elseif(ARG_FORMAT STREQUAL "glsl")
    set(extension glsl)
  else()
    message(FATAL_ERROR "noisegen_add_shader(${target}): FORMAT must be spirv, c-header or glsl")
  endif()
  set(output "${ARG_OUTPUT_DIR}/${ARG_NAME}.${extension}")
  set(metadata "${ARG_OUTPUT_DIR}/${ARG_NAME}.json")
  set(arguments emit --spec ${ARG_SPEC} --as ${ARG_AS} --format ${ARG_FORMAT} -o ${output}
                --json ${metadata} --template-dir ${NOISEGEN_TEMPLATE_ROOT} -MF ${output}.d)
  if(ARG_FORMAT STREQUAL "c-header")
    list(APPEND arguments --name ${ARG_NAME})
  endif()
  if(ARG_PREFIX)
    list(APPEND arguments --prefix ${ARG_PREFIX})
  endif()
  if(ARG_TARGET_ENV)
    list(APPEND arguments --target-env ${ARG_TARGET_ENV})
  endif()
  if(ARG_OPTIMIZE)
    list(APPEND arguments -O)
  endif()
  file(MAKE_DIRECTORY "${ARG_OUTPUT_DIR}")
  add_custom_command(
    OUTPUT "${output}" "${metadata}"
    COMMAND noisegen::noisegen ${arguments}
    DEPENDS noisegen::noisegen
    DEPFILE "${output}.d"
    COMMENT "noisegen: ${ARG_SPEC} -> ${ARG_NAME}.${extension}"
    VERBATIM)
  target_sources(${target} PRIVATE "${output}")
  if(ARG_FORMAT STREQUAL "c-header")
    target_include_directories(${target} PRIVATE "${ARG_OUTPUT_DIR}")
  endif()
endfunction()
