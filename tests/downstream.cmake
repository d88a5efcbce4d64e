add_test(NAME downstream_find_package
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -P ${PROJECT_SOURCE_DIR}/tests/downstream/run.cmake)
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 600)
