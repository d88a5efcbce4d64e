#ifndef OMPL_GLIDER_STEER_PLAN_
#define OMPL_GLIDER_STEER_PLAN_

#include <optional>
#include <string>
#include <vector>
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/model/ProblemKind.hpp"
#include "ompl_glider/model/VehicleState.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/steer/PlanStats.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A node state of a plan with its time. */
        struct PlanWaypoint
        {
            /** \brief Time (s). */
            double t{0.0};
            /** \brief The node state. */
            VehicleState state;
        };

        /** \brief What the vehicle executes between waypoint i and i+1: a constant trim (glider) or heading (ASV)
            for a duration, starting at a time and a position. Integrating it in the flow carries it from 'from' to
            'to'. */
        struct PlanSegment
        {
            /** \brief Start time (s). */
            double startTime{0.0};
            /** \brief Duration (s). */
            double duration{0.0};
            /** \brief Start position (m). */
            Eigen::Vector3d from{Eigen::Vector3d::Zero()};
            /** \brief End position (m). */
            Eigen::Vector3d to{Eigen::Vector3d::Zero()};
            /** \brief The trim held (for an ASV only heading is meaningful). */
            Attitude trim;
        };

        /** \brief The discrete schedule behind a time-optimal plan (PF-TDSP). */
        struct DiscreteSchedule
        {
            /** \brief Node names, in order. */
            std::vector<std::string> nodes;
            /** \brief Arrival time at each node (s). */
            std::vector<double> scheduleS;
            /** \brief Discrete travel time T_Lambda (s). */
            double travelTimeS{0.0};
        };

        /** \brief The one currency between planners and writers (result.json, exports, plots). */
        struct Plan
        {
            /** \brief True if the plan reaches the goal. */
            bool solved{false};
            /** \brief True if the plan is the best so far but misses the goal. */
            bool approximate{false};
            /** \brief Planner name. */
            std::string planner;
            /** \brief What the plan minimises. */
            ObjectiveKind objective{ObjectiveKind::Energy};
            /** \brief The vehicle that flies it. */
            VehicleKind vehicle{VehicleKind::Glider};
            /** \brief Departure time (s). */
            double departureTime{0.0};
            /** \brief Node states from start to goal. */
            std::vector<PlanWaypoint> waypoints;
            /** \brief segments[i] joins waypoints[i] and waypoints[i+1]. */
            std::vector<PlanSegment> segments;
            /** \brief The integrated path. */
            Trajectory trajectory;
            /** \brief Energy over the whole chain under the pinned EnergyModel. */
            EnergyBreakdown energy;
            /** \brief Planner statistics (solve time, samples, shots, ...). */
            PlanStats stats;
            /** \brief Why the plan failed, when it did. */
            std::string failureReason;
            /** \brief True if failureReason is a proof from the model that the goal cannot be reached, not a search
                that gave up: the verdict needs no second diagnosis. */
            bool provenUnreachable{false};
            /** \brief Discrete schedule, for PF-TDSP based planners. */
            std::optional<DiscreteSchedule> discrete;

            /** \brief Total duration (s). */
            double duration() const;
            /** \brief Number of ballast inversions (changes of ballast between consecutive trims/waypoints). */
            int inversions() const;
            /** \brief Length of the trajectory (m). */
            double length() const;
        };
    }  // namespace glider
}  // namespace ompl

#endif
