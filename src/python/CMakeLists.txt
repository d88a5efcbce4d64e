# The pybind11 module ompl_glider._core for Debian's /usr/bin/python3, built into
# ${PROJECT_BINARY_DIR}/python/ompl_glider: there the source package (ompl_glider/__init__.py, run from the
# repository root) finds it in build/ or $OMPL_GLIDER_BUILD_DIR. The .py files are copied next to it: the directory
# is then the complete package that `cmake --install` puts on Debian's site path, usable as PYTHONPATH=build/python.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

include(GNUInstallDirs)
set(OMPL_GLIDER_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/ompl_glider)
pybind11_add_module(ompl_glider_python MODULE bindings.cpp)
set_target_properties(ompl_glider_python PROPERTIES
    OUTPUT_NAME _core
    LIBRARY_OUTPUT_DIRECTORY ${OMPL_GLIDER_PYTHON_PACKAGE}
    INSTALL_RPATH "$ORIGIN/../../..")
target_link_libraries(ompl_glider_python PRIVATE ompl_glider nlohmann_json::nlohmann_json)

# Refreshed on every build, not only when _core relinks, so that the build tree's package never lags the sources.
file(GLOB OMPL_GLIDER_PYTHON_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ompl_glider/*.py)
add_custom_target(ompl_glider_python_package ALL
    COMMAND ${CMAKE_COMMAND} -E make_directory ${OMPL_GLIDER_PYTHON_PACKAGE}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OMPL_GLIDER_PYTHON_SOURCES} ${OMPL_GLIDER_PYTHON_PACKAGE}
    COMMENT "Copying the ompl_glider Python sources next to _core")
add_dependencies(ompl_glider_python ompl_glider_python_package)

set(OMPL_GLIDER_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages/ompl_glider)
install(TARGETS ompl_glider_python LIBRARY DESTINATION ${OMPL_GLIDER_PYTHON_INSTALL_DIR})
install(FILES ${OMPL_GLIDER_PYTHON_SOURCES} DESTINATION ${OMPL_GLIDER_PYTHON_INSTALL_DIR})
