target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cellular.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lattice_functions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/factorized.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shaped.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simplex.cpp
  ${CMAKE_CURRENT_LIST_DIR}/value.cpp)
