#include "Sampler.hpp"

#include <algorithm>
#include <cmath>
#include "ompl_glider/util/Memory.hpp"

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t batch)
            {
                std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + batch * 0xBF58476D1CE4E5B9ull + 1;
                z = (z ^ (z >> 30)) * 0x94D049BB133111EBull;
                return z ^ (z >> 31);
            }

            Sampler::Sampler(const SampleBounds &bounds, const TrimFMTChoices &choices, TrimSampler kind,
                             const Eigen::Vector3d &gridSpacing, unsigned long seed)
                : bounds_(bounds), choices_(choices), kind_(kind), gridSpacing_(gridSpacing), seed_(seed)
            {
                const double band = bounds_.upper.z() - bounds_.lower.z();
                levelGap_ = choices_.depthLevels.size() > 1 ? band / (choices_.depthLevels.size() - 1) : band / 4.0;
            }

            double Sampler::pairEstimate(double positions) const
            {
                const Eigen::Vector3d extent = bounds_.upper - bounds_.lower;
                double fraction = 1.0;
                for (int axis = 0; axis < 2; ++axis)
                    if (extent[axis] > 0.0)
                        fraction *= std::min(1.0, 2.0 * choices_.reachHorizontal / extent[axis]);
                return positions * positions * fraction;
            }

            std::vector<Eigen::Vector3d> Sampler::draw(std::size_t count, std::uint64_t seed) const
            {
                return kind_ == TrimSampler::Auto ? sampleLayeredPositions(bounds_, choices_.depthLevels, count, seed)
                                                  : sampleUniformPositions(bounds_, count, seed);
            }

            std::vector<Eigen::Vector3d> Sampler::firstBatch(const Eigen::Vector3d &start, const GliderGoal *goal,
                                                             const ArrivalMap *guide) const
            {
                const TrimFMTChoices &c = choices_;
                // An edge is about 24 bytes (target, leg, cost, parent, flag); estimate the pairs a batch would make
                // from the reach before sampling it.
                const std::string fewer =
                    "use fewer samples (num_positions, batch_positions, a coarser grid_spacing_m) "
                    "or a shorter max_edge_duration_s";
                std::vector<Eigen::Vector3d> first;
                if (kind_ == TrimSampler::Grid)
                    first = gridPositions(bounds_, gridSpacing_);
                checkMemoryEstimate(
                    "TrimFMT's first batch of " +
                        std::to_string(kind_ == TrimSampler::Grid ? first.size() : c.firstBatch) + " positions",
                    pairEstimate(kind_ == TrimSampler::Grid ? first.size() : c.firstBatch) * 24.0, fewer);
                if (kind_ == TrimSampler::Grid)
                    return first;
                // A quarter of the first batch lies along the straight route, so that the first search is likely to
                // connect; the rest covers the domain for the routes a current favours.
                const std::size_t corridor = c.corridorWidth > 0.0 ? c.firstBatch : goal ? c.firstBatch / 4 : 0;
                const std::size_t uniform = c.firstBatch - corridor;
                first = draw(uniform, mixSeed(seed_, 0));
                // The route is the guide's where there is one, else the straight line.
                std::vector<Eigen::Vector2d> route;
                if (guide)
                    for (const ArrivalMap::RoutePoint &r : guide->route())
                        route.push_back(r.xy);
                else if (goal)
                    route = {start.head<2>(), goal->position().head<2>()};
                if (c.corridorWidth > 0.0)
                    first = sampleCorridorPositions(bounds_, route, c.corridorWidth, 2.0 * c.spacing, c.depthLevels,
                                                    corridor, mixSeed(seed_, 0) ^ 1);
                else if (corridor > 0)
                {
                    const Eigen::Vector3d a = start, b = goal->position();
                    std::vector<Eigen::Vector3d> centres;
                    for (std::size_t k = 0; k + 1 < route.size(); ++k)
                    {
                        const double length = (route[k + 1] - route[k]).norm();
                        const int steps = std::max(1, static_cast<int>(std::ceil(length / c.spacing)));
                        for (int i = k == 0 ? 0 : 1; i <= steps; ++i)
                            for (double depth :
                                 c.depthLevels.empty() ? std::vector<double>{0.5 * (a.z() + b.z())} : c.depthLevels)
                            {
                                const Eigen::Vector2d xy =
                                    route[k] + (route[k + 1] - route[k]) * (static_cast<double>(i) / steps);
                                centres.emplace_back(xy.x(), xy.y(), depth);
                            }
                    }
                    const Eigen::Vector3d sigma(c.spacing, c.spacing, 0.5 * levelGap_);
                    const auto near = sampleGaussianPositions(bounds_, centres, sigma, corridor, mixSeed(seed_, 0) ^ 1);
                    first.insert(first.end(), near.begin(), near.end());
                }
                return first;
            }

            std::vector<Eigen::Vector3d> Sampler::replacements(std::size_t count, std::size_t batch, int round) const
            {
                return draw(count, mixSeed(seed_ ^ 0x2545F4914F6CDD1Dull, batch * 4 + round));
            }

            std::vector<Eigen::Vector3d> Sampler::uniformBatch(std::size_t count, std::size_t batch) const
            {
                return draw(count, mixSeed(seed_, batch));
            }

            std::vector<Eigen::Vector3d> Sampler::aroundChain(const TrimFMTSolution &chain, double spread,
                                                              std::size_t count, std::size_t batch) const
            {
                std::vector<Eigen::Vector3d> centres;
                for (std::size_t i = 0; i < chain.nodes.size(); ++i)
                {
                    centres.push_back(chain.nodes[i].position);
                    if (i + 1 < chain.nodes.size())
                        centres.push_back(0.5 * (chain.nodes[i].position + chain.nodes[i + 1].position));
                }
                // The spread adapts like an evolution strategy's step: it grows after a batch that improved and halves
                // after one that did not, so refinement follows the chain at every scale.
                const Eigen::Vector3d sigma(choices_.spacing * spread, choices_.spacing * spread, levelGap_ * spread);
                return sampleGaussianPositions(bounds_, centres, sigma, count, mixSeed(seed_, batch) ^ 0x5bd1e995ull);
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
