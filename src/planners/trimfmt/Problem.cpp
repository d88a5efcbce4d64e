#include "Problem.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            Problem::Problem(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, FlowFieldPtr flow,
                             bool timeAware, ShotMethod method, double maxDuration, unsigned int seeds,
                             double departure)
                : si_(si),
                  space_(si->getStateSpace()->as<GliderTrimStateSpace>()),
                  model_(original.model()),
                  energy_(original.energyModel()),
                  flow_(std::move(flow)),
                  env_(original.environment()),
                  maxGlideChange_(original.settings().maxGlideChange),
                  maxHeadingChange_(original.settings().maxHeadingChange),
                  integrator_(original.settings().integrator),
                  shooter_(original.model(), original.energyModel(), flow_, nullptr,
                           relaxed(original.settings(), method, maxDuration, seeds)),
                  departure_(departure),
                  timeAware_(timeAware),
                  scratch_(si->allocState())
            {
            }

            Problem::~Problem()
            {
                si_->freeState(scratch_);
            }

            ShooterSettings Problem::relaxed(ShooterSettings settings, ShotMethod method, double maxDuration,
                                             unsigned int seeds)
            {
                settings.method = method;
                settings.seedGlideAngles = static_cast<int>(seeds);
                settings.maxDuration = maxDuration;
                settings.maxGlideChange = 4.0 * M_PI;
                settings.maxHeadingChange = 4.0 * M_PI;
                return settings;
            }

            Attitude Problem::towards(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const
            {
                const Eigen::Vector3d d = q - p;
                const double horizontal = d.head<2>().norm();
                double gamma = std::atan2(-d.z(), horizontal);
                const double sign = gamma >= 0.0 ? 1.0 : -1.0;
                gamma = sign * std::clamp(std::abs(gamma), model_.glideAngleMin(), model_.glideAngleMax());
                return {gamma, horizontal > 0.0 ? std::atan2(d.y(), d.x()) : 0.0, model_.ballastFor(gamma)};
            }

            void Problem::shoot(const Eigen::Vector3d &from, const Eigen::Vector3d &to, Leg &leg) const
            {
                const Shot shot = shooter_.shoot(VehicleState{from, towards(from, to)}, to, leg.departure);
                leg.trim = shot.trim;
                leg.duration = shot.duration;
                const auto mass =
                    shot.feasible() ? model_.movingMassPosition(shot.trim.glideAngle, shot.trim.ballast) : std::nullopt;
                leg.mass = mass.value_or(0.0);
                leg.status = mass ? Feasible : Infeasible;
            }

            bool Problem::pathFree(const Trajectory &path) const
            {
                std::vector<Eigen::Vector3d> polyline;
                polyline.reserve(path.size());
                const double slack = 1e-6;
                for (const TrajectoryPoint &point : path)
                {
                    for (int axis = 0; axis < 3; ++axis)
                        if (point.p[axis] < space_->lowerBounds()[axis] - slack ||
                            point.p[axis] > space_->upperBounds()[axis] + slack)
                            return false;
                    polyline.push_back(point.p);
                }
                return !env_ || env_->isPathValid(polyline);
            }

            bool Problem::trajectoryFree(const Eigen::Vector3d &from, const Leg &leg) const
            {
                try
                {
                    return pathFree(integrateConstantVelocity(*flow_, model_.waterVelocity(leg.trim), from,
                                                              leg.departure, leg.duration, integrator_));
                }
                catch (const std::exception &)
                {
                    // A trajectory the flow cannot follow (beyond its window or extent) is no usable edge.
                    return false;
                }
            }

            Junction Problem::junction(const Leg &in, const Leg &out, double depth) const
            {
                if (compatible(in.trim, out.trim))
                    return {true, energy_.transition(in.trim, in.mass, out.trim, out.mass, depth).total(), out.trim};
                const double turn = wrapAngle(out.trim.heading - in.trim.heading);
                if (std::abs(turn) > 2.0 * maxHeadingChange_ ||
                    std::abs(out.trim.glideAngle - in.trim.glideAngle) > 2.0 * maxGlideChange_)
                    return {};
                const double heading = wrapAngle(
                    out.trim.heading - std::copysign(std::max(0.0, std::abs(turn) - maxHeadingChange_), turn));
                const double a = in.trim.glideAngle, b = out.trim.glideAngle, g = maxGlideChange_;
                const double lo = model_.glideAngleMin(), hi = model_.glideAngleMax();
                Junction best;
                for (double gamma : {b, a, a + g, a - g, b + g, b - g, lo, -lo, hi, -hi})
                {
                    if (std::abs(gamma) < lo || std::abs(gamma) > hi || std::abs(gamma - a) > g ||
                        std::abs(b - gamma) > g)
                        continue;
                    const Attitude node{gamma, heading, model_.ballastFor(gamma)};
                    const auto mass = model_.movingMassPosition(node.glideAngle, node.ballast);
                    if (!mass)
                        continue;
                    const double cost = energy_.transition(in.trim, in.mass, node, *mass, depth).total() +
                                        energy_.transition(node, *mass, out.trim, out.mass, depth).total();
                    if (!best.feasible || cost < best.cost)
                        best = {true, cost, node};
                }
                return best;
            }

            double Problem::goalDistance(const Eigen::Vector3d &p)
            {
                if (gliderGoal_)
                {
                    Eigen::Vector3d offset = p - gliderGoal_->position();
                    if (gliderGoal_->anyDepth())
                        offset.z() = 0.0;
                    return offset.norm();
                }
                double d = kInf;
                space_->fromVehicleState({p, probeAttitude_}, scratch_);
                goal_->isSatisfied(scratch_, &d);
                return d;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
