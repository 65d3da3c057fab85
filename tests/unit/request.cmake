# The request layer: fields, strict numbers, plane limits, manifests.
noisegen_add_test(request_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/request_test.cpp LABELS unit)
