// Private to src/planners: the flow-graph problem of an ASV planning query on a RealVectorStateSpace, shared by the
// HierarchicalRRT and TimeExpandedDijkstra planners.
#ifndef OMPL_GLIDER_PLANNERS_ASV_PROBLEM_
#define OMPL_GLIDER_PLANNERS_ASV_PROBLEM_

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <optional>
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"

namespace ompl
{
    namespace glider
    {
        namespace detail
        {
            /** Bounds, start, goal and goal radius of an ASV query (x y [z] on a RealVectorStateSpace), or nothing
                when the space, the start or the goal does not fit. */
            inline std::optional<FlowGraphProblem> asvProblem(const ompl::base::SpaceInformationPtr &si,
                                                              const ompl::base::State *start,
                                                              const ompl::base::GoalPtr &goalPtr)
            {
                const auto *space = dynamic_cast<const ompl::base::RealVectorStateSpace *>(si->getStateSpace().get());
                auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(goalPtr.get());
                if (!space || !start || !goal || !goal->canSample())
                    return std::nullopt;
                const unsigned dims = std::min(3u, space->getDimension());
                auto position = [dims](const ompl::base::State *state)
                {
                    const auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    Eigen::Vector3d p = Eigen::Vector3d::Zero();
                    for (unsigned i = 0; i < dims; ++i)
                        p[i] = values[i];
                    return p;
                };
                FlowGraphProblem problem;
                for (unsigned i = 0; i < dims; ++i)
                {
                    problem.lower[i] = space->getBounds().low[i];
                    problem.upper[i] = space->getBounds().high[i];
                }
                problem.start = position(start);
                ompl::base::State *goalState = si->allocState();
                goal->sampleGoal(goalState);
                problem.goal = position(goalState);
                si->freeState(goalState);
                problem.goalTolerance = goal->getThreshold();
                return problem;
            }

            /** Give the plan's waypoints to the problem definition as a path: exact when \a reached, else
                approximate with the end's distance from the goal. */
            inline void addPlanPath(const ompl::base::SpaceInformationPtr &si,
                                    const ompl::base::ProblemDefinitionPtr &pdef, const Plan &plan,
                                    const Eigen::Vector3d &goal, bool reached, const std::string &name)
            {
                const unsigned dims =
                    std::min(3u, si->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getDimension());
                auto path = std::make_shared<ompl::geometric::PathGeometric>(si);
                for (const auto &waypoint : plan.waypoints)
                {
                    ompl::base::State *state = si->allocState();
                    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    for (unsigned i = 0; i < dims; ++i)
                        values[i] = waypoint.state.position[i];
                    path->append(state);
                    si->freeState(state);
                }
                Eigen::Vector3d miss = plan.waypoints.back().state.position - goal;
                miss.z() = 0.0;
                pdef->addSolutionPath(path, !reached, reached ? 0.0 : miss.norm(), name);
            }
        }  // namespace detail
    }      // namespace glider
}  // namespace ompl

#endif
