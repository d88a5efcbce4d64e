#ifndef OMPL_GLIDER_BASE_OBJECTIVES_
#define OMPL_GLIDER_BASE_OBJECTIVES_

#include <ompl/base/OptimizationObjective.h>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/ShotCache.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Base of the shot-costed objectives: directional (isSymmetric() false), zero state cost, the motion
            cost read from the shot s1 -> s2 of the shared ShotCache (infinite when the shot is infeasible; identity
            for identical states). Its heuristics are costPerSecondBound() times the shortest possible duration: to
            another state (motionCostHeuristic), and to a GliderGoal's tolerance ball (the cost-to-go heuristic, set in
            the constructor; 0 for other goals). Both are admissible since every energy term is non-negative. */
        class ShotObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace and a shared cache. */
            ShotObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache);
            /** \brief Zero: all cost lies in the motions. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;
            /** \brief The shot's cost, infinite if infeasible. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief False: the shot against a current differs from the one with it. */
            bool isSymmetric() const override { return false; }
            /** \brief costPerSecondBound() times the shortest possible duration between the positions. */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;
            /** \brief The shared cache. */
            const ShotCachePtr &cache() const { return cache_; }

        protected:
            /** \brief A lower bound on the cost of one second of any shot. */
            virtual double costPerSecondBound() const = 0;
            /** \brief The cost of a feasible shot. */
            virtual double shotCost(const Shot &shot) const = 0;
            /** \brief A lower bound (s) on the duration of any shot covering \a distance (m): over the largest speed
                through the water plus the flow's maxSpeed(). */
            double minDuration(double distance) const;
            /** \brief The glider space. */
            const GliderTrimStateSpace *glider_;
            /** \brief The shared cache. */
            ShotCachePtr cache_;
        };

        /** \brief Energy (J) of the shot under the pinned EnergyModel: from-node -> trim -> to-node transitions plus
            hotel. The heuristic is the hotel load over the shortest possible duration (admissible). */
        class GliderEnergyObjective : public ShotObjective
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace and a shared cache. */
            GliderEnergyObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache);

        protected:
            /** \brief The hotel load (W). */
            double costPerSecondBound() const override;
            double shotCost(const Shot &shot) const override { return shot.energy.total(); }
        };

        /** \brief Duration (s) of the shot. The heuristic is the shortest possible duration (admissible). */
        class TravelTimeObjective : public ShotObjective
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace and a shared cache. */
            TravelTimeObjective(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache);

        protected:
            /** \brief One second per second. */
            double costPerSecondBound() const override { return 1.0; }
            double shotCost(const Shot &shot) const override { return shot.duration; }
        };
    }  // namespace glider
}  // namespace ompl

#endif
