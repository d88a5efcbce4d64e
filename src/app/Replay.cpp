#include "ompl_glider/app/Replay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        PlanReplay replayPlan(const Plan &plan, const FlowField &flow, const Mission &mission,
                              const IntegratorSettings &settings)
        {
            PlanReplay replay;
            if (plan.waypoints.empty())
                return replay;
            const bool asv = plan.vehicle == VehicleKind::Asv;
            const AsvModel vessel(mission.asvSpeed);
            const GliderModel &glider = mission.glider;
            auto water = [&](const PlanSegment &segment)
            { return asv ? vessel.waterVelocity(segment.trim.heading) : glider.waterVelocity(segment.trim); };
            // The depth band is a flight rule, not the water's edge: an open-loop glide that inverts a few mm past
            // it (chained integration error) has not grounded, so only land, seabed, islands, zones and the
            // horizontal bounds count, at the depth clamped into the band.
            const Environment &env = *mission.environment;
            auto valid = [&](Eigen::Vector3d p)
            {
                p.z() = std::clamp(p.z(), env.lower().z(), env.upper().z());
                return env.isValid(p);
            };
            Eigen::Vector3d p = plan.waypoints.front().state.position;
            for (const auto &segment : plan.segments)
            {
                try
                {
                    const Trajectory own = integrateConstantVelocity(flow, water(segment), segment.from,
                                                                     segment.startTime, segment.duration, settings);
                    replay.worstLandingError = std::max(replay.worstLandingError, (own.back().p - segment.to).norm());
                    const Trajectory chained = integrateConstantVelocity(flow, water(segment), p, segment.startTime,
                                                                         segment.duration, settings);
                    for (const auto &sample : chained)
                    {
                        if (!replay.grounded && !valid(sample.p))
                        {
                            replay.grounded = true;
                            replay.groundedAt = sample.t;
                            replay.groundedAt3d = sample.p;
                        }
                        if (replay.track.empty() || sample.t >= replay.track.back().t + PlanReplay::trackSpacing ||
                            &sample == &chained.back())
                            replay.track.push_back(sample);
                    }
                    p = chained.back().p;
                }
                catch (const OutOfDomainError &)
                {
                    replay.worstLandingError = std::numeric_limits<double>::infinity();
                    break;
                }
            }
            replay.end = p;
            Eigen::Vector3d miss = p - mission.goal.position;
            if (asv || mission.goal.anyDepth)
                miss.z() = 0.0;
            replay.goalDistance = miss.norm();
            return replay;
        }

        std::string describeTimeOptimalDefaults(const Mission &mission)
        {
            const PlannerRegistry &registry = PlannerRegistry::global();
            if (!registry.contains(mission.planner))
                return "";
            const auto &scaleDefaults = registry.at(mission.planner).scaleDefaults;
            if (!scaleDefaults)
                return "";
            FlowGraphProblem problem;
            problem.flow = mission.flow;
            problem.lower = mission.environment->lower();
            problem.upper = mission.environment->upper();
            problem.vehicle = mission.flowGraphVehicle();
            problem.vehicle.depthMin = problem.lower.z();
            problem.vehicle.depthMax = problem.upper.z();
            problem.start = mission.start.position;
            problem.goal = mission.goal.position;
            problem.goalTolerance = mission.goal.tolerance;
            std::map<std::string, std::string> params;
            for (const PlannerSetting &setting : mission.params)
                params[setting.key] = setting.value;
            const double t0 = mission.departureWindow ? std::min(mission.departureWindow->first, mission.departureTime)
                                                      : mission.departureTime;
            std::optional<std::pair<int, int>> cells;
            if (const auto it = params.find("cells"); it != params.end() && it->second != "auto")
            {
                const auto comma = it->second.find(',');
                try
                {
                    if (comma != std::string::npos)
                        cells = std::make_pair(std::stoi(it->second.substr(0, comma)),
                                               std::stoi(it->second.substr(comma + 1)));
                }
                catch (const std::exception &)
                {
                    // The planner reports a malformed value itself.
                }
            }
            TimeOptimalDefaults defaults;
            try
            {
                defaults = chooseTimeOptimalDefaults(problem, t0, mission.departureWindow, cells);
            }
            catch (const std::exception &e)
            {
                return std::string("defaults   none chosen: ") + e.what() + "\n";
            }
            std::string chosen;
            for (const auto &[key, value] : scaleDefaults(defaults))
                if (!params.count(key))
                    chosen += (chosen.empty() ? "" : ", ") + key + "=" + value;
            if (chosen.empty())
                return "";
            return "defaults   " + chosen +
                   "\n           (chosen from the scenario: " + describeScales(defaults.scales) + ")\n";
        }

        double arrivalAllowance(const Plan &plan)
        {
            return std::max(1e-3, 1e-3 * plan.length());
        }
    }  // namespace glider
}  // namespace ompl
