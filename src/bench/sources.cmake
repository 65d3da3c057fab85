# noisegen bench: the variant matrix, GPU and CPU timing, table/JSON/CSV output.
target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cpu_time.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timed_row.cpp
  ${CMAKE_CURRENT_LIST_DIR}/matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gpu_bench.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cpu_peers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_bench.cpp)

# -isystem /usr/include would break #include_next in libstdc++: add a folder
# only when the compiler does not search it already.
function(noisegen_bench_include dir)
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    set_property(SOURCE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cpu_peers.cpp APPEND PROPERTY
                 INCLUDE_DIRECTORIES ${dir})
  endif()
endfunction()

# CPU peers from Debian's libstb-dev (header only) and libnoise-dev. Each is
# optional: a build without one lists the peers it has.
find_path(NOISEGEN_STB_INCLUDE_DIR stb/stb_perlin.h)
if(NOISEGEN_STB_INCLUDE_DIR)
  set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/cpu_peers.cpp APPEND PROPERTY
               COMPILE_DEFINITIONS NOISEGEN_HAVE_STB_PERLIN=1)
  noisegen_bench_include(${NOISEGEN_STB_INCLUDE_DIR})
else()
  message(STATUS "noisegen bench: stb/stb_perlin.h not found (libstb-dev); the stb_perlin peer is left out")
endif()

find_path(NOISEGEN_LIBNOISE_INCLUDE_DIR libnoise/noise.h)
find_library(NOISEGEN_LIBNOISE_LIBRARY noise)
if(NOISEGEN_LIBNOISE_INCLUDE_DIR AND NOISEGEN_LIBNOISE_LIBRARY)
  set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/cpu_peers.cpp APPEND PROPERTY
               COMPILE_DEFINITIONS NOISEGEN_HAVE_LIBNOISE=1)
  noisegen_bench_include(${NOISEGEN_LIBNOISE_INCLUDE_DIR})
  target_link_libraries(noisegen_core PRIVATE ${NOISEGEN_LIBNOISE_LIBRARY})
else()
  message(STATUS "noisegen bench: libnoise not found (libnoise-dev); the libnoise peer is left out")
endif()
