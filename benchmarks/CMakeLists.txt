# One executable per benchmarks/bench_*.cpp. Each prints its figures and a ratio against a baseline run in the
# same process; results go into docs/benchmarks.md.
file(GLOB OMPL_GLIDER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${OMPL_GLIDER_BENCH_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ompl_glider nlohmann_json::nlohmann_json yaml-cpp)
    target_compile_definitions(${name} PRIVATE OMPL_GLIDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
endforeach()
