#ifndef OMPL_GLIDER_BASE_GLIDER_CONTROL_SPACE_
#define OMPL_GLIDER_BASE_GLIDER_CONTROL_SPACE_

#include <mutex>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <unordered_map>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/ShotCache.hpp"
#include "ompl_glider/env/Environment.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Controls are trims: [gamma (rad, > 0 climbs), phi (rad), m_b (kg)] within [-gamma_max, gamma_max] x
            [-pi, pi] x [0, m_bmax]. Its default sampler is GliderControlSampler. */
        class GliderControlSpace : public ompl::control::RealVectorControlSpace
        {
        public:
            /** \brief Build over a glider state space. */
            explicit GliderControlSpace(const GliderTrimStateSpacePtr &space);
            /** \brief A GliderControlSampler with the change limits of setChangeLimits(). */
            ompl::control::ControlSamplerPtr allocDefaultControlSampler() const override;
            /** \brief Change limits (rad) the default sampler honours given a state (default: unconstrained). */
            void setChangeLimits(double maxGlideChange, double maxHeadingChange);
            /** \brief The glider state space. */
            const GliderTrimStateSpace &glider() const { return *glider_; }
            /** \brief Read a control as a trim. */
            static Attitude toTrim(const ompl::control::Control *control);
            /** \brief Write a trim into a control. */
            static void fromTrim(const Attitude &trim, ompl::control::Control *control);

        private:
            const GliderTrimStateSpace *glider_;
            double maxGlideChange_;
            double maxHeadingChange_;
        };

        /** \brief Samples steady-glide trims (|gamma| in the limits, ballast by eq. 4.4). Given the current state, the
            trim also respects the shooter's change limits (|delta gamma| <= maxGlideChange, |delta phi| <=
            maxHeadingChange), so that every propagated edge is one the trim model allows. Uses OMPL's RNG. */
        class GliderControlSampler : public ompl::control::ControlSampler
        {
        public:
            /** \brief Build for a control space; change limits in rad (infinite: unconstrained). */
            GliderControlSampler(const GliderControlSpace *space, double maxGlideChange, double maxHeadingChange);
            /** \brief A uniform steady-glide trim. */
            void sample(ompl::control::Control *control) override;
            /** \brief A steady-glide trim within the change limits of the state's attitude. */
            void sample(ompl::control::Control *control, const ompl::base::State *state) override;
            /** \brief A fresh sample (trims are held constant over a control duration anyway). */
            void sampleNext(ompl::control::Control *control, const ompl::control::Control *previous) override;
            /** \brief A fresh sample within the change limits of the state's attitude. */
            void sampleNext(ompl::control::Control *control, const ompl::control::Control *previous,
                            const ompl::base::State *state) override;

        private:
            const GliderControlSpace *glider_;
            double maxGlideChange_;
            double maxHeadingChange_;
        };

        /** \brief Propagates a trim through the flow with the glider ODE (steer/Integrate.hpp): the result's position
            is the integrated end point, its attitude the trim. Each propagation is recorded in the shared ShotCache as
            an exact shot (residual 0, energy by the EnergyModel), and consecutive steps of one control are chained,
            so that the objective's motionCost(start, end) over a multi-step control is a cache hit, not a new shot.
            A step that leaves the water (environment path check), has no steady glide, leaves the flow's time
            window, or starts a control whose trim breaks the shooter's change limits (|delta gamma| <=
            maxGlideChange, |delta phi| <= maxHeadingChange from the node attitude; planners such as SST sample
            controls without looking at the state) yields a state with glide angle 0, which fails validity, so
           propagateWhileValid stops there. */
        class GliderStatePropagator : public ompl::control::StatePropagator
        {
        public:
            /** \brief Build for a control SpaceInformation over the glider spaces, the shared cache and an optional
                environment (for the swept-path check of each step). */
            GliderStatePropagator(const ompl::control::SpaceInformationPtr &si, ShotCachePtr cache, EnvironmentPtr env);
            /** \brief Hold the trim for \a duration seconds from \a state. */
            void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                           ompl::base::State *result) const override;

        private:
            const GliderTrimStateSpace *glider_;
            ShotCachePtr cache_;
            EnvironmentPtr env_;
            mutable std::mutex mutex_;
            /** \brief For each propagated end state, the state its control chain started from. */
            mutable std::unordered_map<ShotKey, VehicleState, ShotKeyHash> chainStart_;
            /** \brief The cache generation the chain records belong to; a cleared cache drops them. */
            mutable std::size_t generation_{0};
        };
    }  // namespace glider
}  // namespace ompl

#endif
