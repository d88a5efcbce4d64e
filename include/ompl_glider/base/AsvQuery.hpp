#ifndef OMPL_GLIDER_BASE_ASV_QUERY_
#define OMPL_GLIDER_BASE_ASV_QUERY_

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>
#include "ompl_glider/env/Environment.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A 2-D surface-vessel planning query: the space information and the problem definition. */
        struct AsvQuery
        {
            /** \brief A set-up SpaceInformation on a bounded RealVectorStateSpace(2) (x east, y north). */
            ompl::base::SpaceInformationPtr si;
            /** \brief One start state and a GoalState whose threshold is the goal radius. */
            ompl::base::ProblemDefinitionPtr pdef;
        };

        /** \brief Build the query every ASV planner (PFTDSP, HierarchicalRRT, TimeExpandedDijkstra) takes: a
            RealVectorStateSpace(2) bounded by [lower, upper]; states valid where \a environment is valid at the
            fixed \a depth (m), or everywhere when it is null (the flow-graph planners check it themselves); a start
            and a goal disc of radius \a goalTolerance around \a goal. Throws InputError when the bounds are empty,
            a value is not finite, the goal radius is not positive, or the start or the goal lies outside the
            bounds. */
        AsvQuery makeAsvQuery(const Eigen::Vector2d &lower, const Eigen::Vector2d &upper, const Eigen::Vector2d &start,
                              const Eigen::Vector2d &goal, double goalTolerance,
                              const EnvironmentPtr &environment = nullptr, double depth = 0.0);

        /** \brief The query of makeAsvQuery on \a si (a RealVectorStateSpace(2)): the start state and a GoalState
            at \a goal whose threshold is \a goalTolerance. */
        ompl::base::ProblemDefinitionPtr makeAsvProblem(const ompl::base::SpaceInformationPtr &si,
                                                        const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                                                        double goalTolerance);

        /** \brief The query of makeAsvQuery on \a si (a RealVectorStateSpace(2)): the start state and a GoalState
            at \a goal whose threshold is \a goalTolerance. */
        ompl::base::ProblemDefinitionPtr makeAsvProblem(const ompl::base::SpaceInformationPtr &si,
                                                        const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                                                        double goalTolerance);
    }  // namespace glider
}  // namespace ompl

#endif
