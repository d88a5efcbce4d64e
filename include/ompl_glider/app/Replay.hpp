#ifndef OMPL_GLIDER_APP_REPLAY_
#define OMPL_GLIDER_APP_REPLAY_

#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A plan's segments executed open loop in a flow from its first waypoint, as a vehicle would. */
        struct PlanReplay
        {
            /** \brief Where the vehicle ends (m). */
            Eigen::Vector3d end{Eigen::Vector3d::Zero()};
            /** \brief Largest distance (m) between a segment re-integrated from its recorded start and its 'to'. */
            double worstLandingError{0.0};
            /** \brief Distance (m) from the end to the goal (horizontal for an ASV or any depth). */
            double goalDistance{0.0};
            /** \brief True if the replay left the water (land, seabed, island, zone or the horizontal bounds; the
                depth band is a flight rule, so depth is clamped into it first). */
            bool grounded{false};
            /** \brief Time (s) at which it first did. */
            double groundedAt{0.0};
            /** \brief Where it first did (m). */
            Eigen::Vector3d groundedAt3d{Eigen::Vector3d::Zero()};
            /** \brief The open-loop track, a point at least every trackSpacing seconds and at every segment's end
                (for the plots). */
            Trajectory track;
            /** \brief Least time (s) between two points of track inside a segment. */
            static constexpr double trackSpacing = 60.0;
        };

        /** \brief Replay \a plan in \a flow with \a settings (independent of the planner's): every segment from its
            recorded start (landing errors) and the whole chain open loop (end, goal distance, first grounding
            against the mission's environment). Works for ASV and glider plans. */
        PlanReplay replayPlan(const Plan &plan, const FlowField &flow, const Mission &mission,
                              const IntegratorSettings &settings = IntegratorSettings{1e-9, 1e-9, 0.5, 10.0});

        /** \brief How far (m) beyond the goal's tolerance a replay of \a plan may end and still count as arriving:
            what independent integrations of the same chain differ by. */
        double arrivalAllowance(const Plan &plan);

        /** \brief For a mission whose planner chooses its size-dependent settings from the scenario (its entry in
            PlannerRegistry::global() has scaleDefaults), the settings it will choose for the parameters its params
            leave out (chooseTimeOptimalDefaults) and the scales they come from, as summary lines ("defaults   ...");
            empty for other planners or when every such parameter is given. */
        std::string describeTimeOptimalDefaults(const Mission &mission);
    }  // namespace glider
}  // namespace ompl

#endif
