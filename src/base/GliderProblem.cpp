#include "ompl_glider/base/GliderProblem.hpp"

#include <ompl/base/ScopedState.h>
#include <algorithm>
#include <utility>
#include "ompl_glider/base/AsvQuery.hpp"
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        const char *toString(SetupKind kind)
        {
            return kind == SetupKind::Geometric ? "geometric" : "control";
        }

        GliderProblem::GliderProblem(GliderQuery query) : query_(std::move(query))
        {
            if (!query_.environment || !query_.flow)
                throw InputError("a planning problem needs an environment and a flow");
            if (query_.vehicle != VehicleKind::Glider)
                return;
            ShooterSettings settings = query_.shooter;
            const Eigen::Vector3d lower = query_.environment->lower(), upper = query_.environment->upper();
            settings.maxDuration =
                std::max(settings.maxDuration, 0.2 * (upper - lower).norm() / query_.glider.maxHorizontalSpeed());
            context_ = makeGliderContext(query_.glider, EnergyModel(query_.glider, query_.energy), query_.flow,
                                         query_.environment, settings, query_.departureTime, lower, upper);
        }

        double GliderProblem::boundsDiagonal() const
        {
            return (query_.environment->upper() - query_.environment->lower()).norm();
        }

        ompl::base::SpaceInformationPtr GliderProblem::spaceInformation(SetupKind kind) const
        {
            if (query_.vehicle == VehicleKind::Asv)
            {
                if (kind != SetupKind::Geometric)
                    throw InputError(
                        "a surface vessel has no control-based setup; plan it with PFTDSP, "
                        "HierarchicalRRT or TimeExpandedDijkstra");
                const Environment &env = *query_.environment;
                return makeAsvQuery(env.lower().head<2>(), env.upper().head<2>(), query_.start.position.head<2>(),
                                    query_.goal.position.head<2>(), query_.goal.tolerance, query_.environment,
                                    query_.start.position.z())
                    .si;
            }
            if (kind == SetupKind::Geometric)
                return makeGeometricSpaceInformation(context_);
            ControlSettings settings;
            settings.propagationStep = boundsDiagonal() / (50.0 * context_.space->model().maxSpeed());
            return makeControlSpaceInformation(context_, settings);
        }

        ompl::base::ProblemDefinitionPtr GliderProblem::problemDefinition(const ompl::base::SpaceInformationPtr &si,
                                                                          bool anyStartAttitude) const
        {
            if (query_.vehicle == VehicleKind::Asv)
                return makeAsvProblem(si, query_.start.position.head<2>(), query_.goal.position.head<2>(),
                                      query_.goal.tolerance);
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            VehicleState start = query_.start;
            const GliderModel &model = query_.glider;
            if (anyStartAttitude && !model.admitsSteadyGlide(start.attitude.glideAngle, start.attitude.ballast))
            {
                start.attitude.glideAngle = -model.glideAngleMax();
                start.attitude.ballast = model.params().mbMax;
            }
            ompl::base::ScopedState<> state(si);
            context_.space->fromVehicleState(start, state.get());
            pdef->addStartState(state);
            pdef->setGoal(std::make_shared<GliderGoal>(si, query_.goal.position, query_.goal.tolerance,
                                                       query_.goal.anyDepth, query_.goal.attitude));
            pdef->setOptimizationObjective(makeObjective(si, context_, query_.objective));
            return pdef;
        }
    }  // namespace glider
}  // namespace ompl
