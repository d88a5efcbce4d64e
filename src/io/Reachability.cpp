#include "ompl_glider/io/Reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            std::string fixed(const char *format, double v)
            {
                char buffer[64];
                std::snprintf(buffer, sizeof buffer, format, v);
                return buffer;
            }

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

        double topHorizontalSpeed(const Scenario &scenario)
        {
            return scenario.vehicleType == "asv" ? scenario.asvSpeed : scenario.gliderModel().maxHorizontalSpeed();
        }

        std::string provenUnreachable(const Scenario &scenario)
        {
            if (!scenario.flow || !scenario.flow->isTimeVarying())
                return "";
            const double end = scenario.flow->extent().timeEnd;
            if (!std::isfinite(end))
                return "";
            const double distance =
                (scenario.goal.position - scenario.start.position).head<2>().norm() - scenario.goal.tolerance;
            const double speed = topHorizontalSpeed(scenario) + scenario.flow->maxSpeed();
            if (distance <= 0.0 || !(speed > 0.0) || !std::isfinite(speed))
                return "";
            const double shortest = distance / speed, window = end - scenario.departureTime;
            if (shortest <= window)
                return "";
            return "the goal is beyond the forecast window: the " + fixed("%.0f m", distance) +
                   " to it take at least " + fixed("%.0f s", shortest) + " even at the vehicle's top speed (" +
                   fixed("%.3g m/s", topHorizontalSpeed(scenario)) + ") plus the strongest current (" +
                   fixed("%.3g m/s", scenario.flow->maxSpeed()) + "), but the forecast ends " +
                   fixed("%.0f s", window) + " after the departure";
        }

        std::string unreachableReason(const Scenario &scenario)
        {
            if (std::string proof = provenUnreachable(scenario); !proof.empty())
                return proof;
            if (!scenario.flow || !scenario.environment)
                return "";
            const Eigen::Vector2d offset = (scenario.goal.position - scenario.start.position).head<2>();
            if (offset.norm() > scenario.goal.tolerance)
            {
                const double top = topHorizontalSpeed(scenario);
                const double help =
                    strongestHelp(*scenario.flow, *scenario.environment, offset.normalized(), scenario.departureTime);
                if (help < -top)
                    return "the current is stronger than the vehicle: it sets against the direction to the goal by at "
                           "least " +
                           fixed("%.3g m/s", -help) +
                           " everywhere sampled, and the vehicle's top speed through the "
                           "water is " +
                           fixed("%.3g m/s", top);
            }
            Eigen::Vector3d goal = scenario.goal.position;
            if (scenario.goal.anyDepth)
                goal.z() = scenario.start.position.z();
            if (!scenario.environment->isPathValid({scenario.start.position, goal}))
                return "an obstacle is in the way: the straight line from start to goal crosses an island, a zone, "
                       "land or the seabed, and no route around it was found";
            return "";
        }
    }  // namespace glider
}  // namespace ompl
