# noisegen analyze: spectra, anisotropy, statistics, repetition and the hash
# batteries (docs/quality.md). FFTW3 comes from Debian's libfftw3-dev, which
# ships a pkg-config file but no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(noisegen_core PRIVATE PkgConfig::FFTW3)
target_sources(noisegen_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/fft.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spectrum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lattice_lines.cpp
  ${CMAKE_CURRENT_LIST_DIR}/repetition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sample.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_image.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hash_quality.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hash_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hash_stream.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analyze_job.cpp)
