#include "ompl_glider/steer/PlanBuilder.hpp"

#include <stdexcept>

namespace ompl
{
    namespace glider
    {
        PlanBuilder::PlanBuilder(const GliderModel &model, const EnergyModel &energy, FlowFieldPtr flow,
                                 const IntegratorSettings &settings)
            : model_(model), energy_(energy), flow_(std::move(flow)), settings_(settings)
        {
            if (!flow_)
                throw std::invalid_argument("PlanBuilder: no flow");
        }

        Plan PlanBuilder::build(const std::vector<VehicleState> &nodes, const std::vector<PlanLeg> &legs,
                                double departureTime) const
        {
            if (nodes.empty() || nodes.size() != legs.size() + 1)
                throw std::invalid_argument("PlanBuilder: a chain needs one more node than legs");
            Plan plan;
            plan.departureTime = departureTime;
            double t = departureTime;
            plan.waypoints.push_back({t, nodes.front()});
            plan.trajectory.push_back({t, nodes.front().position});
            for (std::size_t i = 0; i < legs.size(); ++i)
            {
                const VehicleState &from = nodes[i];
                const VehicleState &to = nodes[i + 1];
                PlanSegment segment;
                segment.startTime = t;
                segment.duration = legs[i].duration;
                segment.from = from.position;
                segment.to = to.position;
                segment.trim = legs[i].trim;
                plan.segments.push_back(segment);

                const Trajectory leg = integrateConstantVelocity(*flow_, model_.waterVelocity(legs[i].trim),
                                                                 from.position, t, legs[i].duration, settings_);
                // The first sample repeats the previous segment's end, so it is skipped to keep times ascending.
                plan.trajectory.insert(plan.trajectory.end(), leg.begin() + (leg.empty() ? 0 : 1), leg.end());

                plan.energy += energy_.edge(from.attitude, legs[i].trim, to.attitude, from.position.z(),
                                            to.position.z(), legs[i].duration);
                t += legs[i].duration;
                plan.waypoints.push_back({t, to});
            }
            return plan;
        }
    }  // namespace glider
}  // namespace ompl
