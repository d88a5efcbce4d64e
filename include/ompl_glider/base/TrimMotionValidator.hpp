#ifndef OMPL_GLIDER_BASE_TRIM_MOTION_VALIDATOR_
#define OMPL_GLIDER_BASE_TRIM_MOTION_VALIDATOR_

#include <ompl/base/MotionValidator.h>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/ShotCache.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Validates the motion s1 -> s2 along the trajectory of the trim shot that joins them, not along a
            straight line: valid if the shot is feasible (it reached s2 within the shooter's tolerance, respected the
            angle and change limits and, when the shooter has an environment, stayed collision-free), every sample of
            its trajectory lies within the space's bounds, and s2 is a valid state. Shots come from the shared
            ShotCache. OMPL's valid_/invalid_ counters are kept. */
        class TrimMotionValidator : public ompl::base::MotionValidator
        {
        public:
            /** \brief Build for a SpaceInformation over a GliderTrimStateSpace and a shared cache. */
            TrimMotionValidator(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache);

            /** \brief Whether the shot s1 -> s2 is valid (s1 is assumed valid, as OMPL specifies). */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

            /** \brief As above; on failure lastValid is s1 at time 0 (a trim shot has no valid prefix that ends in a
                node state), unless lastValid.first is null. */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

            /** \brief The shared cache. */
            const ShotCachePtr &cache() const { return cache_; }

        private:
            bool valid(const ompl::base::State *s1, const ompl::base::State *s2) const;
            const GliderTrimStateSpace *glider_;
            ShotCachePtr cache_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
