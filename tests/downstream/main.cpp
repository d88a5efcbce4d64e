// Embeds ompl_glider in another OMPL program: uses an OMPL type and a glider-layer type together.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <iostream>
#include "ompl_glider/steer/Plan.hpp"

int main()
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    ompl::glider::Plan plan;
    plan.trajectory = {{0.0, {0.0, 0.0, 0.0}}, {1.0, {3.0, 4.0, 0.0}}};
    if (space->getDimension() != 3 || plan.length() != 5.0)
        return 1;
    std::cout << "downstream ok: " << plan.length() << "\n";
    return 0;
}
