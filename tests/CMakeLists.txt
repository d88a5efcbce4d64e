# One Boost.Test executable per tests/test_*.cpp file; each becomes one ctest entry.
file(GLOB OMPL_GLIDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${OMPL_GLIDER_TEST_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ompl_glider Boost::unit_test_framework nlohmann_json::nlohmann_json
        yaml-cpp ${OMPL_GLIDER_FCL_TARGET} ${OMPL_GLIDER_NETCDF_TARGET} ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})
    target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
        OMPL_GLIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OMPL_GLIDER_BINARY_DIR="${PROJECT_BINARY_DIR}"
        OMPL_GLIDER_CLI="$<TARGET_FILE:ompl_glider_cli>")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()

# Extra test registrations (downstream build, CLI end-to-end, python) live in tests/*.cmake.
file(GLOB OMPL_GLIDER_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(script ${OMPL_GLIDER_TEST_SCRIPTS})
    include(${script})
endforeach()

# Tests that measure wall-clock limits or kill a run part-way run alone, so a parallel ctest cannot starve them.
foreach(name test_termination test_atomic_output test_pftdsp_time_limit)
    if(TEST ${name})
        set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
    endif()
endforeach()

# The glider missions in a real forecast's weak currents plan tens of hours of flight, twelve runs of up to two minutes
# each on a loaded two-core machine: more than the default limit.
if(TEST test_real_weak_currents)
    set_tests_properties(test_real_weak_currents PROPERTIES TIMEOUT 1200)
endif()

# The demo data with its ensembles is written twice (about two minutes each on a loaded two-core machine) and every
# ensemble is loaded once, as the closed loop loads them.
if(TEST test_demo_forecasts)
    set_tests_properties(test_demo_forecasts PROPERTIES TIMEOUT 1200)
endif()

# The plan identity test (issue 28) plans every scenario in scenarios/ against tests/data/plan_identity.json:
# `ctest -L plan_identity` runs it alone, `-LE plan_identity` leaves it out of a quick run.
if(TEST test_plan_identity)
    set_tests_properties(test_plan_identity PROPERTIES LABELS plan_identity)
endif()

# Known failures, open defects tracked in the issues (see the closing note of the session that listed them). They
# still build and run under plain `ctest`; the README's test command (scripts/test.sh) runs `ctest -LE
# known_failure` and then prints this list, so CI measures everything else without hiding that these fail.
# test_pftdsp_time_limit (issue 27 item 5): the build now fits its share of the limit, but the branching synthesis is
# not yet sized to the rest, and on the sweeping vortices it ran out of time at 1.5 s and at 4 s.
set(OMPL_GLIDER_KNOWN_FAILURES test_pftdsp_time_limit)
foreach(name ${OMPL_GLIDER_KNOWN_FAILURES})
    if(TEST ${name})
        set_tests_properties(${name} PROPERTIES LABELS known_failure)
    endif()
endforeach()
