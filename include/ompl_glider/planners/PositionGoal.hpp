#ifndef OMPL_GLIDER_PLANNERS_POSITION_GOAL_
#define OMPL_GLIDER_PLANNERS_POSITION_GOAL_

#include <Eigen/Core>
#include <atomic>
#include <optional>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <vector>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A glider goal: a ball of radius \a tolerance around a position (a vertical cylinder when any depth
            counts), optionally with a required attitude. distanceGoal() is the (horizontal, with any depth)
            distance to the position; isSatisfied() also requires the attitude when one is given. Goal samples are
            the goal position with the required attitude, or with each of the candidate attitudes in turn. */
        class PositionGoal : public ompl::base::GoalSampleableRegion
        {
        public:
            /** \brief Build on a SpaceInformation over a GliderTrimStateSpace. \a candidates are the attitudes
                sampled at the goal position when no attitude is required (ignored otherwise; at least one of the
                two must be given, else std::invalid_argument). */
            PositionGoal(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &position, double tolerance,
                         bool anyDepth, const std::optional<Attitude> &attitude,
                         const std::vector<Attitude> &candidates = {});

            /** \brief Distance (m) from the state's position to the goal position (horizontal with any depth). */
            double distanceGoal(const ompl::base::State *st) const override;
            /** \brief Within the tolerance and, if required, with the goal attitude. */
            bool isSatisfied(const ompl::base::State *st) const override;
            /** \brief The next goal state (cycling through goalStates()). */
            void sampleGoal(ompl::base::State *st) const override;
            /** \brief The number of distinct goal states. */
            unsigned int maxSampleCount() const override { return static_cast<unsigned int>(states_.size()); }

            /** \brief The goal states, in order. */
            const std::vector<VehicleState> &goalStates() const { return states_; }
            /** \brief The goal position (m). */
            const Eigen::Vector3d &position() const { return position_; }
            /** \brief True if any depth counts. */
            bool anyDepth() const { return anyDepth_; }
            /** \brief The required attitude, if any. */
            const std::optional<Attitude> &attitude() const { return attitude_; }

        private:
            const GliderTrimStateSpace *glider_;
            Eigen::Vector3d position_;
            bool anyDepth_;
            std::optional<Attitude> attitude_;
            std::vector<VehicleState> states_;
            mutable std::atomic<unsigned int> next_{0};
        };
    }  // namespace glider
}  // namespace ompl

#endif
