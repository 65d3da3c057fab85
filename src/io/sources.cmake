target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_paths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/temporaries.cpp
  ${CMAKE_CURRENT_LIST_DIR}/read_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/band_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exr_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/png_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/npy_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ktx2_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/atlas_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/points.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bitmap_font.cpp)
