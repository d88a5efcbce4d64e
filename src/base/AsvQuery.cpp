#include "ompl_glider/base/AsvQuery.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <cmath>
#include <sstream>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string point(const Eigen::Vector2d &p)
            {
                std::ostringstream out;
                out << '(' << p.x() << ", " << p.y() << ')';
                return out.str();
            }
        }  // namespace

        AsvQuery makeAsvQuery(const Eigen::Vector2d &lower, const Eigen::Vector2d &upper, const Eigen::Vector2d &start,
                              const Eigen::Vector2d &goal, double goalTolerance, const EnvironmentPtr &environment,
                              double depth)
        {
            if (!lower.allFinite() || !upper.allFinite() || !start.allFinite() || !goal.allFinite() ||
                !std::isfinite(goalTolerance) || !std::isfinite(depth))
                throw InputError("ASV query: bounds, start, goal, goal radius and depth must be finite");
            if (!(lower.array() < upper.array()).all())
                throw InputError("ASV query: bounds " + point(lower) + " to " + point(upper) + " are empty");
            if (!(goalTolerance > 0.0))
                throw InputError("ASV query: the goal radius must be positive");
            auto inside = [&](const Eigen::Vector2d &p)
            { return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all(); };
            if (!inside(start) || !inside(goal))
                throw InputError("ASV query: the " +
                                 std::string(inside(start) ? "goal " + point(goal) : "start " + point(start)) +
                                 " lies outside the bounds " + point(lower) + " to " + point(upper));

            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            ompl::base::RealVectorBounds bounds(2);
            for (int i = 0; i < 2; ++i)
            {
                bounds.setLow(i, lower[i]);
                bounds.setHigh(i, upper[i]);
            }
            space->setBounds(bounds);
            AsvQuery query;
            query.si = std::make_shared<ompl::base::SpaceInformation>(space);
            if (environment)
                query.si->setStateValidityChecker(
                    [environment, depth](const ompl::base::State *state)
                    {
                        const auto *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                        return environment->isValid(Eigen::Vector3d(v[0], v[1], depth));
                    });
            else
                query.si->setStateValidityChecker([](const ompl::base::State *) { return true; });
            query.si->setup();
            query.pdef = makeAsvProblem(query.si, start, goal, goalTolerance);
            return query;
        }

        ompl::base::ProblemDefinitionPtr makeAsvProblem(const ompl::base::SpaceInformationPtr &si,
                                                        const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                                                        double goalTolerance)
        {
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> s(si), g(si);
            s[0] = start.x();
            s[1] = start.y();
            g[0] = goal.x();
            g[1] = goal.y();
            pdef->addStartState(s);
            auto goalState = std::make_shared<ompl::base::GoalState>(si);
            goalState->setState(g);
            goalState->setThreshold(goalTolerance);
            pdef->setGoal(goalState);
            return pdef;
        }
    }  // namespace glider
}  // namespace ompl
