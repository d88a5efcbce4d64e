// Compiled as steer (tests/layers.cmake): its own headers and those of the layers below it are found.
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/netcdf/NetcdfFile.hpp"
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/util/Error.hpp"
