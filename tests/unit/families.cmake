# The noise families: value and simplex references, the presets against
# transcriptions of the code they name (tests/unit/families_test.cpp), and
# the simplex grid fact the render relies on (simplex_star_test.cpp).
noisegen_add_test(families_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/families_test.cpp
                  ${CMAKE_CURRENT_LIST_DIR}/simplex_star_test.cpp LABELS unit)
# Cellular noise: the exact search against brute force, derivatives, tiling,
# names and refusals (tests/unit/cellular_test.cpp).
noisegen_add_test(cellular_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cellular_test.cpp LABELS unit)
