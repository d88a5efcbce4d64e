#include "ompl_glider/planners/PositionGoal.hpp"

#include <cmath>
#include <stdexcept>
#include "ompl_glider/model/EnergyModel.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            bool sameAttitude(const Attitude &a, const Attitude &b)
            {
                return std::abs(a.glideAngle - b.glideAngle) <= 1e-9 &&
                       std::abs(wrapAngle(a.heading - b.heading)) <= 1e-9 && std::abs(a.ballast - b.ballast) <= 1e-9;
            }
        }  // namespace

        PositionGoal::PositionGoal(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &position,
                                   double tolerance, bool anyDepth, const std::optional<Attitude> &attitude,
                                   const std::vector<Attitude> &candidates)
            : ompl::base::GoalSampleableRegion(si),
              glider_(si->getStateSpace()->as<GliderTrimStateSpace>()),
              position_(position),
              anyDepth_(anyDepth),
              attitude_(attitude)
        {
            setThreshold(tolerance);
            if (attitude)
                states_.push_back({position, *attitude});
            else
                for (const Attitude &a : candidates)
                    states_.push_back({position, a});
            if (states_.empty())
                throw std::invalid_argument("PositionGoal: neither a goal attitude nor candidate attitudes");
        }

        double PositionGoal::distanceGoal(const ompl::base::State *st) const
        {
            Eigen::Vector3d d = glider_->toVehicleState(st).position - position_;
            if (anyDepth_)
                d.z() = 0.0;
            return d.norm();
        }

        bool PositionGoal::isSatisfied(const ompl::base::State *st) const
        {
            if (distanceGoal(st) > threshold_)
                return false;
            return !attitude_ || sameAttitude(glider_->toVehicleState(st).attitude, *attitude_);
        }

        void PositionGoal::sampleGoal(ompl::base::State *st) const
        {
            glider_->fromVehicleState(states_[next_++ % states_.size()], st);
        }
    }  // namespace glider
}  // namespace ompl
