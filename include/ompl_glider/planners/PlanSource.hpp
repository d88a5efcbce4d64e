#ifndef OMPL_GLIDER_PLANNERS_PLAN_SOURCE_
#define OMPL_GLIDER_PLANNERS_PLAN_SOURCE_

#include <string>
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief What every planner of ours gives after solve(), beside OMPL's solution path: the Plan with its
            trims, energy and statistics, and its refusal of the problem. A caller asks this one interface instead of
            extracting each planner's result its own way. */
        class PlanSource
        {
        public:
            virtual ~PlanSource() = default;
            /** \brief The Plan of the last solve(): solved false, no waypoints and a failure reason when it found
                none; stats PlanStat::Shots the trajectories it integrated. */
            virtual Plan lastPlan() const = 0;
            /** \brief Why the last solve() refused the problem (a bad input, e.g. a graph over the memory limit),
                or empty. */
            virtual std::string refusal() const
            {
                return {};
            }
        };
    }  // namespace glider
}  // namespace ompl

#endif
