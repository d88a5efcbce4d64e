cmake_minimum_required(VERSION 3.16)
project(ompl_glider VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(OMPL_GLIDER_BUILD_TESTS "Build the tests" ON)
option(OMPL_GLIDER_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OMPL_GLIDER_BUILD_PYTHON "Build the pybind11 module" ON)
option(OMPL_GLIDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(OMPL_GLIDER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

# ---------------------------------------------------------------- library
# One OBJECT library per layer, combined into the one shared library ompl_glider (docs/architecture.md, "The build").
# A layer's target publishes only its own headers and links only the layers below it, so a source that includes a
# header of a layer above its own fails to compile: the include rule is the build's, not only
# tests/python/test_layers.py's, which checks this table against its own.
set(OMPL_GLIDER_LAYERS)
set(OMPL_GLIDER_LAYER_VIEWS ${CMAKE_CURRENT_BINARY_DIR}/layers)

# OMPL's headers sit outside the default search path (/usr/include/ompl-1.5), so only the layers that name OMPL see
# them and a pure layer's `#include <ompl/...>` fails like an upward include.
add_library(ompl_glider_ompl INTERFACE)
target_include_directories(ompl_glider_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})

# ompl_glider_add_layer(NAME [OMPL] [BELOW LAYER...] [USES TARGET...]): the target ompl_glider_NAME of the sources
# under src/NAME (subdirectories too), which may include the headers of NAME, of the BELOW layers and, with OMPL, of
# OMPL; USES are the layer's private third-party dependencies.
function(ompl_glider_add_layer layer)
    cmake_parse_arguments(PARSE_ARGV 1 arg "OMPL" "" "BELOW;USES")
    set(target ompl_glider_${layer})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
    add_library(${target} OBJECT ${sources})
    # include/ holds every layer's headers, so the layer's include directory is a view of its own: a symbolic link
    # ompl_glider/NAME to include/ompl_glider/NAME (a link, not a copy, so an added header is seen at once).
    set(view ${OMPL_GLIDER_LAYER_VIEWS}/${layer})
    file(MAKE_DIRECTORY ${view}/ompl_glider)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/ompl_glider/${layer} ${view}/ompl_glider/${layer} SYMBOLIC)
    target_include_directories(${target} PUBLIC ${view})
    # PUBLIC: a layer's headers may include any layer below it, so whoever sees the layer sees those too (and no more).
    list(TRANSFORM arg_BELOW PREPEND ompl_glider_)
    target_link_libraries(${target} PUBLIC ${arg_BELOW} Eigen3::Eigen Boost::boost Threads::Threads
        nlohmann_json::nlohmann_json PRIVATE ${arg_USES})
    if(arg_OMPL)
        target_link_libraries(${target} PUBLIC ompl_glider_ompl)
    endif()
    target_compile_definitions(${target} PRIVATE OMPL_GLIDER_VERSION="${PROJECT_VERSION}"
        OMPL_GLIDER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    set(OMPL_GLIDER_LAYERS ${OMPL_GLIDER_LAYERS} ${layer} PARENT_SCOPE)
endfunction()

# The layers, lowest first, each with every layer below it that it may include (docs/architecture.md's table).
ompl_glider_add_layer(util)
ompl_glider_add_layer(model BELOW util)
ompl_glider_add_layer(netcdf BELOW util model USES ${OMPL_GLIDER_NETCDF_TARGET})
ompl_glider_add_layer(flow BELOW util model netcdf
    USES ${OMPL_GLIDER_NETCDF_TARGET} ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})
ompl_glider_add_layer(env BELOW util model netcdf flow USES ${OMPL_GLIDER_FCL_TARGET})
ompl_glider_add_layer(steer BELOW util model netcdf flow env)
ompl_glider_add_layer(tdsp BELOW util model netcdf flow env steer)
ompl_glider_add_layer(base OMPL BELOW util model netcdf flow env steer tdsp)
ompl_glider_add_layer(planners OMPL BELOW util model netcdf flow env steer tdsp base)
ompl_glider_add_layer(io BELOW util model netcdf flow env steer tdsp USES yaml-cpp)
ompl_glider_add_layer(app OMPL BELOW util model netcdf flow env steer tdsp base planners io
    USES ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})

# The installed library: the layers' objects, with the whole include/ tree for its users (the CLI, the Python
# module, the tests, downstream programs), who may include any layer.
add_library(ompl_glider SHARED)
foreach(layer ${OMPL_GLIDER_LAYERS})
    target_sources(ompl_glider PRIVATE $<TARGET_OBJECTS:ompl_glider_${layer}>)
endforeach()
add_library(ompl::glider ALIAS ompl_glider)
# LINKER_LANGUAGE: objects alone do not tell CMake how to link.
set_target_properties(ompl_glider PROPERTIES EXPORT_NAME glider VERSION ${PROJECT_VERSION} SOVERSION 0
    LINKER_LANGUAGE CXX)
target_include_directories(ompl_glider PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(ompl_glider SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_glider
    # result.json's API is JSON documents (io/ResultJson.hpp), so nlohmann_json is public like Eigen.
    PUBLIC ${OMPL_LIBRARIES} Eigen3::Eigen Boost::boost Threads::Threads nlohmann_json::nlohmann_json
    PRIVATE ${OMPL_GLIDER_FCL_TARGET} yaml-cpp ${OMPL_GLIDER_NETCDF_TARGET}
            ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})
target_compile_definitions(ompl_glider PUBLIC OMPL_GLIDER_VERSION="${PROJECT_VERSION}")

# ---------------------------------------------------------------- command
file(GLOB OMPL_GLIDER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(ompl_glider_cli ${OMPL_GLIDER_CLI_SOURCES})
set_target_properties(ompl_glider_cli PROPERTIES OUTPUT_NAME ompl_glider)
target_link_libraries(ompl_glider_cli PRIVATE ompl_glider nlohmann_json::nlohmann_json yaml-cpp)
target_include_directories(ompl_glider_cli SYSTEM PRIVATE ${CLI11_INCLUDE_DIRS})
target_compile_definitions(ompl_glider_cli PRIVATE OMPL_GLIDER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# ---------------------------------------------------------------- python
if(OMPL_GLIDER_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/python/CMakeLists.txt)
    add_subdirectory(src/python)
endif()

# ---------------------------------------------------------------- tests and benchmarks
if(OMPL_GLIDER_BUILD_TESTS)
    enable_testing()
    find_package(Boost REQUIRED COMPONENTS unit_test_framework)
    add_subdirectory(tests)
endif()
if(OMPL_GLIDER_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

# ---------------------------------------------------------------- install and export
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ompl_glider EXPORT ompl_gliderTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ompl_glider_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ompl_glider DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The default mission and its data, so an installed `ompl_glider plan` finds them under <prefix>/share/ompl_glider.
install(DIRECTORY scenarios data DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_glider)
install(EXPORT ompl_gliderTargets NAMESPACE ompl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_glider)
configure_package_config_file(cmake/ompl_gliderConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ompl_gliderConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_glider)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_gliderConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_gliderConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/ompl_gliderConfigVersion.cmake
    cmake/Dependencies.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_glider)
