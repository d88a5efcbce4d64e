#ifndef OMPL_GLIDER_APP_REACHABILITY_
#define OMPL_GLIDER_APP_REACHABILITY_

#include <string>
#include "ompl_glider/app/Mission.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief The vehicle's top speed through the water in the horizontal (m/s): the glider's over its allowed
            glide angles, or the vessel's speed. */
        double topHorizontalSpeed(const Mission &mission);

        /** \brief A proof that the goal cannot be reached, or "": the goal is beyond the forecast window when even
            the vehicle's top speed plus the strongest current in the domain (FlowField::maxSpeedIn(), a true bound)
            needs longer for the straight-line distance than the forecast lasts after the departure. Cheap; planners
            can refuse such a scenario up front instead of planning in a flow held past its data. */
        std::string provenUnreachable(const Mission &mission);

        /** \brief Why a plan that failed probably failed, or "" when nothing stands out: a proof from
            provenUnreachable(); a current that opposes the direction to the goal more strongly than the vehicle's
            top speed at every point of a regular sample of the domain (at the departure time); or an obstacle
            (island, zone, land, seabed) on the straight line from start to goal. For failure messages only: the
            last two are strong hints, not proofs. */
        std::string unreachableReason(const Mission &mission);
    }  // namespace glider
}  // namespace ompl

#endif
