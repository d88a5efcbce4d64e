#include "ompl_glider/app/Reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Format.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Largest component of the current along \a direction over a regular 9 x 9 x 5 sample of the bounds
                (clipped to the flow's extent) at time \a t; +infinity if the flow cannot be evaluated there. */
            double strongestHelp(const FlowField &flow, const Environment &env, const Eigen::Vector2d &direction,
                                 double t)
            {
                const FlowExtent extent = flow.extent();
                const Eigen::Vector3d lo = env.lower().cwiseMax(extent.lower), hi = env.upper().cwiseMin(extent.upper);
                if ((hi.array() < lo.array()).any())
                    return std::numeric_limits<double>::infinity();
                const int n[3] = {9, 9, 5};
                double best = -std::numeric_limits<double>::infinity();
                for (int i = 0; i < n[0]; ++i)
                    for (int j = 0; j < n[1]; ++j)
                        for (int k = 0; k < n[2]; ++k)
                        {
                            const Eigen::Vector3d f(i / double(n[0] - 1), j / double(n[1] - 1), k / double(n[2] - 1));
                            const Eigen::Vector3d p = lo + f.cwiseProduct(hi - lo);
                            try
                            {
                                best = std::max(best, flow.velocity(p, t).head<2>().dot(direction));
                            }
                            catch (const OutOfDomainError &)
                            {
                                return std::numeric_limits<double>::infinity();
                            }
                        }
                return best;
            }
        }  // namespace

        double topHorizontalSpeed(const Mission &mission)
        {
            return mission.vehicle == VehicleKind::Asv ? mission.asvSpeed : mission.glider.maxHorizontalSpeed();
        }

        std::string provenUnreachable(const Mission &mission)
        {
            if (!mission.flow || !mission.flow->isTimeVarying())
                return "";
            const double end = mission.flow->extent().timeEnd;
            if (!std::isfinite(end))
                return "";
            const double distance =
                (mission.goal.position - mission.start.position).head<2>().norm() - mission.goal.tolerance;
            const double current = mission.environment ? mission.flow->maxSpeedIn(mission.environment->lower(),
                                                                                  mission.environment->upper())
                                                       : mission.flow->maxSpeed();
            const double speed = topHorizontalSpeed(mission) + current;
            if (distance <= 0.0 || !(speed > 0.0) || !std::isfinite(speed))
                return "";
            const double shortest = distance / speed, window = end - mission.departureTime;
            if (shortest <= window)
                return "";
            return "the goal is beyond the forecast window: the " + formatNumber("%.0f m", distance) +
                   " to it take at least " + formatNumber("%.0f s", shortest) + " even at the vehicle's top speed (" +
                   formatNumber("%.3g m/s", topHorizontalSpeed(mission)) + ") plus the strongest current (" +
                   formatNumber("%.3g m/s", current) + " in the domain), but the forecast ends " +
                   formatNumber("%.0f s", window) + " after the departure";
        }

        std::string unreachableReason(const Mission &mission)
        {
            if (std::string proof = provenUnreachable(mission); !proof.empty())
                return proof;
            if (!mission.flow || !mission.environment)
                return "";
            const Eigen::Vector2d offset = (mission.goal.position - mission.start.position).head<2>();
            if (offset.norm() > mission.goal.tolerance)
            {
                const double top = topHorizontalSpeed(mission);
                const double help =
                    strongestHelp(*mission.flow, *mission.environment, offset.normalized(), mission.departureTime);
                if (help < -top)
                    return "the current is stronger than the vehicle: it sets against the direction to the goal by at "
                           "least " +
                           formatNumber("%.3g m/s", -help) +
                           " everywhere sampled, and the vehicle's top speed through the "
                           "water is " +
                           formatNumber("%.3g m/s", top);
            }
            Eigen::Vector3d goal = mission.goal.position;
            if (mission.goal.anyDepth)
                goal.z() = mission.start.position.z();
            if (!mission.environment->isPathValid({mission.start.position, goal}))
                return "an obstacle is in the way: the straight line from start to goal crosses an island, a zone, "
                       "land or the seabed, and no route around it was found";
            return "";
        }
    }  // namespace glider
}  // namespace ompl
