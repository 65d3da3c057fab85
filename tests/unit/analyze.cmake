# noisegen analyze on synthetic inputs (tests/unit/analyze_test.cpp) and the
# hash measures and streams (tests/unit/hash_quality_test.cpp); CPU only.
noisegen_add_test(analyze_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/analyze_test.cpp LABELS unit)
noisegen_add_test(hash_quality_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/hash_quality_test.cpp LABELS unit)
