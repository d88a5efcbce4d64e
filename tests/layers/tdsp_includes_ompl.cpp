// Compiled as tdsp (tests/layers.cmake): a pure layer, so OMPL's headers are not found.
#include <ompl/base/Planner.h>
