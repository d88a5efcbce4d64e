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
# Sources are globbed per layer so that adding a file to a layer needs no edit here.
set(OMPL_GLIDER_LAYERS util model netcdf flow env steer tdsp base planners io app)
set(OMPL_GLIDER_SOURCES)
foreach(layer ${OMPL_GLIDER_LAYERS})
    file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
    list(APPEND OMPL_GLIDER_SOURCES ${layer_sources})
endforeach()

add_library(ompl_glider SHARED ${OMPL_GLIDER_SOURCES})
add_library(ompl::glider ALIAS ompl_glider)
set_target_properties(ompl_glider PROPERTIES EXPORT_NAME glider VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(ompl_glider PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(ompl_glider SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_glider
    # result.json's API is JSON documents (io/ResultJson.hpp), so nlohmann_json is public like Eigen.
    PUBLIC ${OMPL_LIBRARIES} Eigen3::Eigen Boost::boost Threads::Threads nlohmann_json::nlohmann_json
    PRIVATE ${OMPL_GLIDER_FCL_TARGET} yaml-cpp ${OMPL_GLIDER_NETCDF_TARGET}
            ${OMPL_GLIDER_GEOGRAPHICLIB_TARGET})
target_compile_definitions(ompl_glider PUBLIC OMPL_GLIDER_VERSION="${PROJECT_VERSION}"
    PRIVATE OMPL_GLIDER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(ompl_glider PRIVATE -Wall -Wextra)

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
