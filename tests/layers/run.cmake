# Builds the checks of tests/layers.cmake in the build tree BINARY_DIR. The legal one must compile; each other one
# must fail, and for the right reason: the compiler did not find the header it is not allowed to include.
function(build_check check result_var output_var)
    execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target ompl_glider_check_${check}
        RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
    set(${result_var} ${result} PARENT_SCOPE)
    set(${output_var} "${output}" PARENT_SCOPE)
endfunction()

build_check(steer_includes_env result output)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "steer could not include its own and a lower layer's headers:\n${output}")
endif()
message(STATUS "steer includes env, netcdf, util: compiles")

# GCC says "HEADER: No such file or directory", clang "'HEADER' file not found".
foreach(case "env_includes_steer;ompl_glider/steer/Plan\\.hpp" "tdsp_includes_ompl;ompl/base/Planner\\.h")
    list(GET case 0 check)
    list(GET case 1 header)
    build_check(${check} result output)
    if(result EQUAL 0)
        message(FATAL_ERROR "${check} compiled: the layer targets do not enforce the include rule")
    endif()
    if(NOT output MATCHES "${header}'?(: No such file or directory| file not found)")
        message(FATAL_ERROR "${check} failed, but not because its header was hidden:\n${output}")
    endif()
    message(STATUS "${check}: refused (header not found)")
endforeach()
