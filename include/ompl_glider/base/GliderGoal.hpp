#ifndef OMPL_GLIDER_BASE_GLIDER_GOAL_
#define OMPL_GLIDER_BASE_GLIDER_GOAL_

#include <Eigen/Core>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <optional>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A goal position with a tolerance (m), optionally at any depth, optionally with a required attitude.
            distanceGoal() is the distance to the goal position (horizontal only with anyDepth), or +infinity when
            an attitude is required and the state's differs from it by more than 1e-9; the threshold is the
            tolerance. Goal samples are uniform in the tolerance ball (a vertical cylinder over the depth bounds
            with anyDepth), clipped to the bounds, with the required attitude or a uniform steady-glide trim. */
        class GliderGoal : public ompl::base::GoalSampleableRegion
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace. Throws InputError if tolerance <= 0
                or the goal position lies outside the bounds (in x, y only, with anyDepth). */
            GliderGoal(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &position, double tolerance,
                       bool anyDepth = false, std::optional<Attitude> attitude = std::nullopt);

            /** \brief Distance (m) to the goal, see the class description. */
            double distanceGoal(const ompl::base::State *st) const override;
            /** \brief A goal state (valid or not: planners check). */
            void sampleGoal(ompl::base::State *st) const override;
            /** \brief How many distinct goal states planners that enumerate goals (FMT*, RRT-Connect, PRM's goal
                set) take; sampleGoal() itself can be called any number of times (RRT*'s goal bias). */
            unsigned int maxSampleCount() const override { return maxSampleCount_; }
            /** \brief Set maxSampleCount() (>= 1; default 10). */
            void setMaxSampleCount(unsigned int count);

            /** \brief The goal position (m). */
            const Eigen::Vector3d &position() const { return position_; }
            /** \brief The tolerance (m). */
            double tolerance() const { return threshold_; }
            /** \brief Whether any depth counts. */
            bool anyDepth() const { return anyDepth_; }
            /** \brief The required attitude, if any. */
            const std::optional<Attitude> &attitude() const { return attitude_; }

        private:
            const GliderTrimStateSpace *glider_;
            Eigen::Vector3d position_;
            bool anyDepth_;
            std::optional<Attitude> attitude_;
            unsigned int maxSampleCount_{10};
            ompl::base::StateSamplerPtr trimSampler_;
            mutable ompl::RNG rng_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
