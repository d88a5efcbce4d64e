#ifndef OMPL_GLIDER_MODEL_VEHICLE_STATE_
#define OMPL_GLIDER_MODEL_VEHICLE_STATE_

#include <Eigen/Core>
#include <optional>

namespace ompl
{
    namespace glider
    {
        /** \brief The controlled part of a glider state, also used as a trim: glide angle gamma (rad, > 0 climbs),
            heading phi (rad, from +x towards +y) and ballast m_b (kg: 0 empty/climbing, m_bmax full/diving). An ASV
            uses only the heading. */
        struct Attitude
        {
            /** \brief Glide angle gamma in radians; > 0 climbs. */
            double glideAngle{0.0};
            /** \brief Heading in radians from +x (east) towards +y (north). */
            double heading{0.0};
            /** \brief Ballast mass in kg. */
            double ballast{0.0};
        };

        /** \brief A node state [x, y, z, gamma, phi, m_b]: position in local metres (z depth, positive down) and
            attitude. */
        struct VehicleState
        {
            /** \brief Position (x east, y north, z depth) in metres. */
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};
            /** \brief Glide angle, heading and ballast. */
            Attitude attitude;
        };

        /** \brief A goal region: within \a tolerance of a position, horizontally or in 3-D, with an attitude or
            any. */
        struct GoalRegion
        {
            /** \brief Goal position (m). */
            Eigen::Vector3d position{Eigen::Vector3d::Zero()};
            /** \brief Goal radius (m). */
            double tolerance{1.0};
            /** \brief If true, any depth counts (only x, y are compared). */
            bool anyDepth{false};
            /** \brief The attitude required at the goal, if any. */
            std::optional<Attitude> attitude;
        };
    }  // namespace glider
}  // namespace ompl

#endif
