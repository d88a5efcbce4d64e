#ifndef OMPL_GLIDER_PLANNERS_TRIMFMT_SAMPLER_
#define OMPL_GLIDER_PLANNERS_TRIMFMT_SAMPLER_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/GliderSamplers.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"
#include "ompl_glider/steer/ArrivalMap.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            /** \brief A generator seed for batch \a batch of a solve seeded with \a seed (splitmix64's finaliser). */
            std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t batch);

            /** \brief The positions of TrimFMT's batches: the first batch (uniform, and along the route), the
                replacements of invalid ones, and each later batch (uniform, and around the best chain). */
            class Sampler
            {
            public:
                /** \brief Positions in \a bounds under \a choices with \a kind (a grid at \a gridSpacing), seeded
                    with \a seed. */
                Sampler(const SampleBounds &bounds, const TrimFMTChoices &choices, TrimSampler kind,
                        const Eigen::Vector3d &gridSpacing, unsigned long seed);

                /** \brief The candidate pairs that \a positions positions would make, from the reach. */
                double pairEstimate(double positions) const;
                /** \brief \a count positions of the sampler (layered for Auto, else uniform) seeded with \a seed. */
                std::vector<Eigen::Vector3d> draw(std::size_t count, std::uint64_t seed) const;
                /** \brief The first batch from \a start: the grid, or uniform positions and a share along the route to
                    \a goal (the \a guide's where there is one, else the straight line), or the corridor along it.
                    Throws InputError if the pairs it would make exceed the memory budget. */
                std::vector<Eigen::Vector3d> firstBatch(const Eigen::Vector3d &start, const GliderGoal *goal,
                                                        const ArrivalMap *guide) const;
                /** \brief \a count uniform positions to replace the invalid ones of round \a round of batch \a
                    batch. */
                std::vector<Eigen::Vector3d> replacements(std::size_t count, std::size_t batch, int round) const;
                /** \brief The \a count positions of batch \a batch that cover the whole domain. */
                std::vector<Eigen::Vector3d> uniformBatch(std::size_t count, std::size_t batch) const;
                /** \brief The \a count positions of batch \a batch around the nodes and midpoints of \a chain, \a
                    spread times the spacing (the level gap in depth) about them. */
                std::vector<Eigen::Vector3d> aroundChain(const TrimFMTSolution &chain, double spread, std::size_t count,
                                                         std::size_t batch) const;

            private:
                SampleBounds bounds_;
                const TrimFMTChoices &choices_;
                TrimSampler kind_;
                Eigen::Vector3d gridSpacing_;
                unsigned long seed_;
                /** \brief The gap between depth levels (m), or a quarter of the band. */
                double levelGap_;
            };
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl

#endif
