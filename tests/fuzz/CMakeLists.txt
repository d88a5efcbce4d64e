# libFuzzer targets (issue 10): a project of its own, built only with -DOMPL_GLIDER_FUZZ=ON and clang (the ctest
# entry of tests/fuzz.cmake and scripts/fuzz.sh do this):
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz -DOMPL_GLIDER_FUZZ=ON
# Each target compiles only the library sources it exercises (no OMPL, no planners), with ASan and UBSan, so the
# whole fuzz build is a handful of files rather than a second copy of the project.
cmake_minimum_required(VERSION 3.16)
project(ompl_glider_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
option(OMPL_GLIDER_FUZZ "Build the libFuzzer targets" OFF)
get_filename_component(OMPL_GLIDER_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
include(${OMPL_GLIDER_ROOT}/cmake/Dependencies.cmake)

if(NOT OMPL_GLIDER_FUZZ)
    return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMPL_GLIDER_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++")
endif()

set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(src ${OMPL_GLIDER_ROOT}/src)

# Sources shared by the loaders: util, model, netcdf, flow, env and the YAML reader.
file(GLOB fuzz_loader_sources ${src}/util/*.cpp ${src}/model/*.cpp ${src}/netcdf/*.cpp ${src}/flow/*.cpp
    ${src}/env/*.cpp)
add_library(ompl_glider_fuzz_loaders STATIC ${fuzz_loader_sources} ${src}/io/YamlReader.cpp ${src}/io/Scenario.cpp
    ${src}/io/ScenarioFlow.cpp)
add_library(ompl_glider_fuzz_tdsp STATIC ${src}/util/AtomicFile.cpp ${src}/util/Error.cpp
    ${src}/tdsp/PiecewiseConstant.cpp ${src}/tdsp/TimeDependentGraph.cpp ${src}/tdsp/PfTdspSolver.cpp
    ${src}/io/TdspJson.cpp)
foreach(lib ompl_glider_fuzz_loaders ompl_glider_fuzz_tdsp)
    target_include_directories(${lib} PUBLIC ${OMPL_GLIDER_ROOT}/include)
    target_compile_options(${lib} PRIVATE ${fuzz_flags})
    target_compile_definitions(${lib} PRIVATE OMPL_GLIDER_SOURCE_DIR="${OMPL_GLIDER_ROOT}")
    target_link_libraries(${lib} PUBLIC Eigen3::Eigen Boost::boost Threads::Threads nlohmann_json::nlohmann_json)
endforeach()
target_link_libraries(ompl_glider_fuzz_loaders PUBLIC ${OMPL_GLIDER_FCL_TARGET} yaml-cpp
    ${OMPL_GLIDER_NETCDF_TARGET} ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})

function(ompl_glider_fuzz_target name lib)
    add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    target_compile_options(${name} PRIVATE ${fuzz_flags})
    target_compile_definitions(${name} PRIVATE OMPL_GLIDER_SOURCE_DIR="${OMPL_GLIDER_ROOT}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${lib})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin)
endfunction()
ompl_glider_fuzz_target(fuzz_scenario_yaml ompl_glider_fuzz_loaders)
ompl_glider_fuzz_target(fuzz_netcdf_flow ompl_glider_fuzz_loaders)
ompl_glider_fuzz_target(fuzz_tdsp_json ompl_glider_fuzz_tdsp)
ompl_glider_fuzz_target(fuzz_pf_algebra ompl_glider_fuzz_tdsp)
