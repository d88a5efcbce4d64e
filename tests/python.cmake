# The Python tests (tests/python, pytest) under ctest, run by Debian's /usr/bin/python3: the source package (so the
# tests see the current .py files) with this build's compiled module, when built, through OMPL_GLIDER_BUILD_DIR.
find_program(OMPL_GLIDER_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(OMPL_GLIDER_TEST_PYTHON)
    execute_process(COMMAND ${OMPL_GLIDER_TEST_PYTHON} -c "import pytest"
        RESULT_VARIABLE OMPL_GLIDER_HAVE_PYTEST OUTPUT_QUIET ERROR_QUIET)
endif()
if(OMPL_GLIDER_TEST_PYTHON AND OMPL_GLIDER_HAVE_PYTEST EQUAL 0)
    # One ctest entry per test file, like the C++ tests.
    file(GLOB OMPL_GLIDER_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file ${OMPL_GLIDER_PYTHON_TESTS})
        get_filename_component(name ${test_file} NAME_WE)
        add_test(NAME python_${name}
            COMMAND ${OMPL_GLIDER_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${test_file}
            WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
        set_tests_properties(python_${name} PROPERTIES TIMEOUT 600
            ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR};OMPL_GLIDER_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;OMPL_GLIDER_CLI=$<TARGET_FILE:ompl_glider_cli>;OMPL_GLIDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endforeach()
else()
    # No pytest: say so in the test log and count as skipped rather than passed.
    add_test(NAME python_tests COMMAND ${CMAKE_COMMAND} -E echo "python_tests skipped: /usr/bin/python3 with pytest not found (scripts/install-deps.sh installs python3-pytest)")
    set_tests_properties(python_tests PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
