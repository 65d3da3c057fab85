target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/variant.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry_cellular.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry_tables.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sphere_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perm_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shaping.cpp)
