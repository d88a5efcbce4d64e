# Shared by the build and by the installed ompl_gliderConfig.cmake, so that downstream programs resolve the same
# targets. Debian's OMPL 1.5.2 defines no imported target, only OMPL_INCLUDE_DIRS and OMPL_LIBRARIES.
find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system program_options)
find_package(Threads REQUIRED)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(netCDF REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(CLI11 QUIET)
if(NOT TARGET ompl_glider_geographiclib)
    add_library(ompl_glider_geographiclib INTERFACE IMPORTED)
    set_target_properties(ompl_glider_geographiclib PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${GeographicLib_LIBRARIES}")
endif()
set(OMPL_GLIDER_FCL_TARGET fcl)
set(OMPL_GLIDER_NETCDF_TARGET netCDF::netcdf)
set(OMPL_GLIDER_GEOGRAPHICLIB_TARGET ompl_glider_geographiclib)
# OMPL 1.5.2's Debian build reports OMPL_VERSION via its config but an empty string at run time (ompl::OMPL_VERSION).
set(OMPL_GLIDER_OMPL_VERSION "${OMPL_VERSION}")
