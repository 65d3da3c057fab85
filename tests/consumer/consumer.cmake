# The installed package used by a separate project (tests/consumer/).
add_test(NAME consumer_project
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_consumer_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(consumer_project PROPERTIES LABELS consumer TIMEOUT 300)
