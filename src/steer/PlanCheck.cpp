#include "ompl_glider/steer/PlanCheck.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            double pathLength(const Trajectory &trajectory)
            {
                double length = 0.0;
                for (std::size_t i = 1; i < trajectory.size(); ++i)
                    length += (trajectory[i].p - trajectory[i - 1].p).norm();
                return length;
            }

            std::string vec(const Eigen::Vector3d &p)
            {
                std::ostringstream out;
                out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
                return out.str();
            }
        }  // namespace

        std::string PlanCheckReport::summary() const
        {
            if (problems.empty())
                return "consistent";
            std::string joined;
            for (const std::string &p : problems)
                joined += (joined.empty() ? "" : "; ") + p;
            return joined;
        }

        PlanCheckReport checkPlan(const Plan &plan, const FlowField &flow, const GliderModel &model,
                                  const EnergyModel &energy, const PlanCheckTarget &target,
                                  const PlanCheckSettings &settings)
        {
            PlanCheckReport report;
            auto problem = [&report](const std::string &text) { report.problems.push_back(text); };
            const auto &wps = plan.waypoints;
            const auto &segs = plan.segments;
            if (wps.empty())
            {
                problem("no waypoints");
                return report;
            }
            if (wps.size() != segs.size() + 1)
            {
                problem("expected " + std::to_string(wps.size() - 1) + " segments, found " +
                        std::to_string(segs.size()));
                return report;
            }
            if ((wps.front().state.position - target.start).norm() > settings.gapTolerance)
                problem("first waypoint " + vec(wps.front().state.position) + " is not the start " + vec(target.start));
            if (std::abs(wps.front().t - plan.departureTime) > settings.timeTolerance)
                problem("first waypoint time differs from the departure time");

            Eigen::Vector3d toGoal = wps.back().state.position - target.goal;
            if (target.goalAnyDepth)
                toGoal.z() = 0.0;
            report.goalDistance = toGoal.norm();
            if (report.goalDistance > target.goalTolerance)
                problem("last waypoint is " + std::to_string(report.goalDistance) + " m from the goal (tolerance " +
                        std::to_string(target.goalTolerance) + " m)");

            EnergyBreakdown recomputed;
            for (std::size_t i = 0; i < segs.size(); ++i)
            {
                const PlanSegment &s = segs[i];
                const PlanWaypoint &a = wps[i];
                const PlanWaypoint &b = wps[i + 1];
                const std::string name = "segment " + std::to_string(i);
                if ((s.from - a.state.position).norm() > settings.gapTolerance)
                    problem(name + " starts at " + vec(s.from) + ", not at its waypoint " + vec(a.state.position));
                if ((s.to - b.state.position).norm() > settings.gapTolerance)
                    problem(name + " ends at " + vec(s.to) + ", not at its waypoint " + vec(b.state.position));
                if (std::abs(s.startTime - a.t) > settings.timeTolerance)
                    problem(name + " starts at t = " + std::to_string(s.startTime) + " s, its waypoint at " +
                            std::to_string(a.t) + " s");
                if (std::abs(s.startTime + s.duration - b.t) > settings.timeTolerance)
                    problem(name + " ends at t = " + std::to_string(s.startTime + s.duration) +
                            " s, the next waypoint at " + std::to_string(b.t) + " s");
                if (!(s.duration > 0.0) || !std::isfinite(s.duration))
                {
                    problem(name + " has duration " + std::to_string(s.duration) + " s");
                    continue;
                }
                if (!model.admitsSteadyGlide(s.trim.glideAngle, s.trim.ballast))
                    problem(name + " holds a trim without a steady glide");

                const Trajectory replay = integrateConstantVelocity(flow, model.waterVelocity(s.trim), s.from,
                                                                    s.startTime, s.duration, settings.integrator);
                const double error = (replay.back().p - s.to).norm();
                const double allowed = std::max(settings.landingAbs, settings.landingRel * pathLength(replay));
                report.worstLandingError = std::max(report.worstLandingError, error);
                report.worstLandingRatio = std::max(report.worstLandingRatio, error / allowed);
                if (error > allowed)
                    problem(name + " re-integrated lands " + std::to_string(error) + " m from its 'to' (allowed " +
                            std::to_string(allowed) + " m)");

                recomputed += energy.transition(a.state.attitude, s.trim, a.state.position.z());
                recomputed += energy.hotel(s.duration);
                recomputed += energy.transition(s.trim, b.state.attitude, b.state.position.z());
            }
            report.recomputedEnergy = recomputed;

            const double allowedEnergy = settings.energyAbs + settings.energyRel * std::abs(recomputed.total());
            const struct
            {
                const char *name;
                double planned, again;
            } terms[] = {{"buoyancy", plan.energy.buoyancy, recomputed.buoyancy},
                         {"moving_mass", plan.energy.movingMass, recomputed.movingMass},
                         {"heading", plan.energy.heading, recomputed.heading},
                         {"hotel", plan.energy.hotel, recomputed.hotel}};
            for (const auto &term : terms)
                if (!(std::abs(term.planned - term.again) <= allowedEnergy))
                    problem(std::string("energy term ") + term.name + " is " + std::to_string(term.planned) +
                            " J, recomputed " + std::to_string(term.again) + " J");
            return report;
        }
    }  // namespace glider
}  // namespace ompl
