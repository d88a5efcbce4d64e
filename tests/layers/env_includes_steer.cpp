// Compiled as env (tests/layers.cmake): steer is above env, so its header is not found.
#include "ompl_glider/steer/Plan.hpp"
