#ifndef OMPL_GLIDER_STEER_SHOT_
#define OMPL_GLIDER_STEER_SHOT_

#include <string>
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/VehicleState.hpp"
#include "ompl_glider/steer/Integrate.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Why a shot failed, or Ok. */
        enum class ShotStatus
        {
            Ok,             ///< reached the target within tolerance
            Unreachable,    ///< no trim reaches the target (e.g. the current is stronger than the vehicle)
            AngleLimits,    ///< the needed trim violates the glide-angle or the change limits
            Collision,      ///< the trajectory hits the seabed, an island, a zone, land or leaves the bounds
            BeyondForecast  ///< the trajectory runs past the flow's time window
        };

        /** \brief A readable name for a status ("ok", "unreachable", ...). */
        const char *toString(ShotStatus status);

        /** \brief The result of steering from a state to a target position: the trim held for a duration. */
        struct Shot
        {
            /** \brief Ok, or why it failed. */
            ShotStatus status{ShotStatus::Unreachable};
            /** \brief The trim (glide angle, heading, ballast) held throughout. */
            Attitude trim;
            /** \brief Duration of the glide (s). */
            double duration{0.0};
            /** \brief The integrated trajectory, from departure to arrival. */
            Trajectory trajectory;
            /** \brief Distance (m) from the trajectory's end to the target (from the start when a failed shot has no
                trajectory). */
            double residual{0.0};
            /** \brief Energy of the chain from-node -> trim -> to-node under the pinned EnergyModel. */
            EnergyBreakdown energy;
            /** \brief True if status is Ok. */
            bool feasible() const { return status == ShotStatus::Ok; }
        };
    }  // namespace glider
}  // namespace ompl

#endif
