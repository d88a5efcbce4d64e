#ifndef OMPL_GLIDER_BASE_GLIDER_SAMPLERS_
#define OMPL_GLIDER_BASE_GLIDER_SAMPLERS_

#include <Eigen/Core>
#include <cstdint>
#include <ompl/base/StateSampler.h>
#include <vector>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/model/VehicleState.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Position bounds (m) for the sample generators; lower[i] == upper[i] fixes axis i. */
        struct SampleBounds
        {
            /** \brief Lower corner (x, y, z). */
            Eigen::Vector3d lower{Eigen::Vector3d::Zero()};
            /** \brief Upper corner (x, y, z). */
            Eigen::Vector3d upper{Eigen::Vector3d::Zero()};
        };

        /** \brief n states, uniform in position, |gamma| uniform in the model's limits with a random sign, heading
            uniform, ballast by eq. 4.4 (so every sample admits a steady glide). Deterministic in \a seed on every
            platform (own 64-bit generator, no std:: distributions). */
        std::vector<VehicleState> sampleUniformStates(const GliderModel &model, const SampleBounds &bounds,
                                                      std::size_t count, std::uint64_t seed);

        /** \brief The thesis's structured sampler (section 4.2): numPositions uniform positions, at each its own
            numAnglePairs uniform (|gamma|, phi) pairs, each once climbing (gamma > 0, empty) and once diving
            (gamma < 0, full): numPositions * numAnglePairs * 2 states, position-major. Deterministic in \a seed. */
        std::vector<VehicleState> sampleStructuredStates(const GliderModel &model, const SampleBounds &bounds,
                                                         std::size_t numPositions, std::size_t numAnglePairs,
                                                         std::uint64_t seed);

        /** \brief \a count positions uniform in the bounds. Deterministic in \a seed on every platform. */
        std::vector<Eigen::Vector3d> sampleUniformPositions(const SampleBounds &bounds, std::size_t count,
                                                            std::uint64_t seed);

        /** \brief \a count positions uniform in the horizontal bounds, each on one of \a depths in turn (the depth
            levels a glider turns at). Deterministic in \a seed. */
        std::vector<Eigen::Vector3d> sampleLayeredPositions(const SampleBounds &bounds,
                                                            const std::vector<double> &depths, std::size_t count,
                                                            std::uint64_t seed);

        /** \brief \a count positions uniform in the horizontal band of \a width (m) around the polyline \a route
            (x, y; at least one point), extended by \a margin (m) at both ends, each on one of \a depths in turn,
            clamped into the bounds. Deterministic in \a seed. */
        std::vector<Eigen::Vector3d> sampleCorridorPositions(const SampleBounds &bounds,
                                                             const std::vector<Eigen::Vector2d> &route, double width,
                                                             double margin, const std::vector<double> &depths,
                                                             std::size_t count, std::uint64_t seed);

        /** \brief \a count positions Gaussian around \a centres in turn (standard deviation \a sigma per axis),
            clamped into the bounds; a degenerate axis keeps its coordinate. Deterministic in \a seed. */
        std::vector<Eigen::Vector3d> sampleGaussianPositions(const SampleBounds &bounds,
                                                             const std::vector<Eigen::Vector3d> &centres,
                                                             const Eigen::Vector3d &sigma, std::size_t count,
                                                             std::uint64_t seed);

        /** \brief The grid positions (section 4.3.4) from lower to upper with spacing (dx, dy, dz) (m), x fastest;
            a degenerate axis contributes its single coordinate and its spacing is ignored. Throws InputError if a
            non-degenerate axis has a spacing that is not > 0 or the grid would exceed 10^8 points. */
        std::vector<Eigen::Vector3d> gridPositions(const SampleBounds &bounds, const Eigen::Vector3d &spacing);

        /** \brief The grid sampler: at every grid position, every attitude of \a attitudes (given in order). */
        std::vector<VehicleState> sampleGridStates(const SampleBounds &bounds, const Eigen::Vector3d &spacing,
                                                   const std::vector<Attitude> &attitudes);

        /** \brief The grid sampler with random angle states: at every grid position its own numAnglePairs uniform
            (|gamma|, phi) pairs, each climbing and diving (as in sampleStructuredStates). Deterministic in \a seed. */
        std::vector<VehicleState> sampleGridStates(const GliderModel &model, const SampleBounds &bounds,
                                                   const Eigen::Vector3d &spacing, std::size_t numAnglePairs,
                                                   std::uint64_t seed);

        /** \brief The attitudes that join a grid point to its neighbours up to \a maxSteps cells away on each axis
            in still water: glide angle atan2(-dz, horizontal), heading atan2(dy, dx) (0 when purely vertical, which
            no glide admits anyway), ballast by eq. 4.4. Only those admitting a steady glide within the limits are
            kept; duplicates (within 1e-12 rad) removed; sorted by (gamma, phi). */
        std::vector<Attitude> gridConnectingAttitudes(const GliderModel &model, const SampleBounds &bounds,
                                                      const Eigen::Vector3d &spacing, int maxSteps);

        /** \brief OMPL sampler for a GliderTrimStateSpace that draws only steady-glide trims: uniform position,
            |gamma| uniform in the limits with a random sign, uniform heading, ballast by eq. 4.4. Near and Gaussian
            sampling perturb position and angles and then restore a steady-glide trim. Uses OMPL's RNG (seeded by
            ompl::RNG::setSeed). */
        class GliderStateSampler : public ompl::base::StateSampler
        {
        public:
            /** \brief Build for a glider space. */
            explicit GliderStateSampler(const GliderTrimStateSpace *space);
            /** \brief A uniform steady-glide state. */
            void sampleUniform(ompl::base::State *state) override;
            /** \brief Within \a distance (in each position axis, and distance / attitudeWeight in each angle). */
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            /** \brief Gaussian around \a mean (stdDev per position axis, stdDev / attitudeWeight per angle). */
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

        private:
            void finish(GliderTrimStateSpace::StateType *s, double gamma, double heading) const;
            const GliderTrimStateSpace *glider_;
        };

        /** \brief OMPL sampler that hands out a fixed list of node states in order (e.g. the structured or grid
            samples, for OMPL's FMT* or PRM*), then continues with GliderStateSampler once the list is exhausted. */
        class GliderListStateSampler : public ompl::base::StateSampler
        {
        public:
            /** \brief Build for a glider space and a list. */
            GliderListStateSampler(const GliderTrimStateSpace *space, std::vector<VehicleState> states);
            /** \brief The next listed state, or a uniform one after the list. */
            void sampleUniform(ompl::base::State *state) override;
            /** \brief Delegates to GliderStateSampler. */
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            /** \brief Delegates to GliderStateSampler. */
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;
            /** \brief How many listed states have been handed out. */
            std::size_t consumed() const { return next_; }

        private:
            const GliderTrimStateSpace *glider_;
            std::vector<VehicleState> states_;
            std::size_t next_{0};
            GliderStateSampler fallback_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
