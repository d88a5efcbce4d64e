#include "ompl_glider/base/Objectives.hpp"

#include <ompl/base/SpaceInformation.h>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        ShotObjective::ShotObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache)
            : ompl::base::OptimizationObjective(si),
              glider_(dynamic_cast<const GliderTrimStateSpace *>(si->getStateSpace().get())),
              cache_(std::move(cache))
        {
            if (glider_ == nullptr)
                throw InputError("glider objective: the state space is not a GliderTrimStateSpace");
            if (!cache_)
                throw InputError("glider objective: no shot cache");
        }

        ompl::base::Cost ShotObjective::stateCost(const ompl::base::State * /*s*/) const
        {
            return identityCost();
        }

        ompl::base::Cost ShotObjective::motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            // Planners query zero-length motions (e.g. a tree root against itself); no shot joins a state to itself.
            if (glider_->equalStates(s1, s2))
                return identityCost();
            const auto shot = cache_->get(glider_->toVehicleState(s1), glider_->toVehicleState(s2));
            return shot->feasible() ? ompl::base::Cost(shotCost(*shot)) : infiniteCost();
        }

        double ShotObjective::minDuration(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            const auto *a = s1->as<GliderTrimStateSpace::StateType>();
            const auto *b = s2->as<GliderTrimStateSpace::StateType>();
            const TrimShooter &shooter = cache_->shooter();
            const double flowSpeed = shooter.flow() ? shooter.flow()->maxSpeed() : 0.0;
            const double speed = shooter.model().maxSpeed() + flowSpeed;
            return (a->getPosition() - b->getPosition()).norm() / speed;
        }

        GliderEnergyObjective::GliderEnergyObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache)
            : ShotObjective(si, std::move(cache))
        {
            description_ = "glider energy (J)";
        }

        ompl::base::Cost GliderEnergyObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                    const ompl::base::State *s2) const
        {
            return ompl::base::Cost(cache_->shooter().energyModel().coefficients().hotelW * minDuration(s1, s2));
        }

        TravelTimeObjective::TravelTimeObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache)
            : ShotObjective(si, std::move(cache))
        {
            description_ = "travel time (s)";
        }

        ompl::base::Cost TravelTimeObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                  const ompl::base::State *s2) const
        {
            return ompl::base::Cost(minDuration(s1, s2));
        }
    }  // namespace glider
}  // namespace ompl
