# The include rule at build time (issue 28): a small source compiled with the include path of one layer's target.
# The legal one includes its layer and a layer below; the others include a layer above, or OMPL from a pure layer,
# and must fail to compile. They are not part of `all`: the test builds them (tests/layers/run.cmake).
foreach(check steer_includes_env env_includes_steer tdsp_includes_ompl)
    string(REGEX MATCH "^[a-z]+" layer ${check})
    add_library(ompl_glider_check_${check} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layers/${check}.cpp)
    target_link_libraries(ompl_glider_check_${check} PRIVATE ompl_glider_${layer})
endforeach()
add_test(NAME layer_include_rule
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/run.cmake)
# It runs the build tool in the build tree, which a second one there at the same time could trip over.
set_tests_properties(layer_include_rule PROPERTIES TIMEOUT 600 RESOURCE_LOCK build_tree)
