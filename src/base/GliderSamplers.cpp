#include "ompl_glider/base/GliderSamplers.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** SplitMix64: a fixed, portable generator, so sample sets are identical on every platform. */
            class Generator
            {
            public:
                explicit Generator(std::uint64_t seed) : state_(seed) {}
                std::uint64_t next()
                {
                    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
                    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
                    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
                    return z ^ (z >> 31);
                }
                /** Uniform in [lo, hi). */
                double uniform(double lo, double hi) { return lo + (hi - lo) * ((next() >> 11) * 0x1.0p-53); }
                bool coin() { return (next() >> 63) != 0; }
                /** Standard normal (Box-Muller; one deviate per call keeps the stream simple to reason about). */
                double normal()
                {
                    const double u = 1.0 - uniform(0.0, 1.0);
                    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * uniform(0.0, 1.0));
                }

            private:
                std::uint64_t state_;
            };

            void checkBounds(const SampleBounds &bounds)
            {
                for (int i = 0; i < 3; ++i)
                    if (!(bounds.lower[i] <= bounds.upper[i]) || !std::isfinite(bounds.lower[i]) ||
                        !std::isfinite(bounds.upper[i]))
                        throw InputError("sampler: bounds on axis " + std::to_string(i) +
                                         " must be finite with lower <= upper");
            }

            Eigen::Vector3d uniformPosition(Generator &g, const SampleBounds &b)
            {
                Eigen::Vector3d p;
                for (int i = 0; i < 3; ++i)
                    p[i] = b.lower[i] == b.upper[i] ? b.lower[i] : g.uniform(b.lower[i], b.upper[i]);
                return p;
            }

            /** A (|gamma|, phi) pair drawn uniformly from the allowed glide magnitudes and all headings. */
            std::pair<double, double> uniformAnglePair(Generator &g, const GliderModel &model)
            {
                const double magnitude = g.uniform(model.glideAngleMin(), model.glideAngleMax());
                return {magnitude, g.uniform(-M_PI, M_PI)};
            }

            VehicleState makeState(const GliderModel &model, const Eigen::Vector3d &p, double gamma, double phi)
            {
                VehicleState v;
                v.position = p;
                v.attitude.glideAngle = gamma;
                v.attitude.heading = phi;
                v.attitude.ballast = model.ballastFor(gamma);
                return v;
            }

            void appendClimbAndDive(std::vector<VehicleState> &out, const GliderModel &model, const Eigen::Vector3d &p,
                                    const std::pair<double, double> &pair)
            {
                out.push_back(makeState(model, p, pair.first, pair.second));
                out.push_back(makeState(model, p, -pair.first, pair.second));
            }

            /** Restore a steady-glide trim: |gamma| into the limits (keeping the sign), ballast by eq. 4.4. */
            double admissibleGlide(const GliderModel &model, double gamma)
            {
                const double sign = gamma < 0.0 ? -1.0 : 1.0;
                return sign * std::clamp(std::fabs(gamma), model.glideAngleMin(), model.glideAngleMax());
            }
        }  // namespace

        std::vector<VehicleState> sampleUniformStates(const GliderModel &model, const SampleBounds &bounds,
                                                      std::size_t count, std::uint64_t seed)
        {
            checkBounds(bounds);
            Generator g(seed);
            std::vector<VehicleState> out;
            out.reserve(count);
            for (std::size_t i = 0; i < count; ++i)
            {
                const Eigen::Vector3d p = uniformPosition(g, bounds);
                const auto pair = uniformAnglePair(g, model);
                out.push_back(makeState(model, p, g.coin() ? pair.first : -pair.first, pair.second));
            }
            return out;
        }

        std::vector<VehicleState> sampleStructuredStates(const GliderModel &model, const SampleBounds &bounds,
                                                         std::size_t numPositions, std::size_t numAnglePairs,
                                                         std::uint64_t seed)
        {
            checkBounds(bounds);
            Generator g(seed);
            std::vector<VehicleState> out;
            out.reserve(numPositions * numAnglePairs * 2);
            for (std::size_t i = 0; i < numPositions; ++i)
            {
                const Eigen::Vector3d p = uniformPosition(g, bounds);
                for (std::size_t j = 0; j < numAnglePairs; ++j)
                    appendClimbAndDive(out, model, p, uniformAnglePair(g, model));
            }
            return out;
        }

        std::vector<Eigen::Vector3d> sampleUniformPositions(const SampleBounds &bounds, std::size_t count,
                                                            std::uint64_t seed)
        {
            checkBounds(bounds);
            Generator g(seed);
            std::vector<Eigen::Vector3d> out;
            out.reserve(count);
            for (std::size_t i = 0; i < count; ++i)
                out.push_back(uniformPosition(g, bounds));
            return out;
        }

        std::vector<Eigen::Vector3d> sampleLayeredPositions(const SampleBounds &bounds,
                                                            const std::vector<double> &depths, std::size_t count,
                                                            std::uint64_t seed)
        {
            checkBounds(bounds);
            if (depths.empty())
                throw InputError("sampler: no depth levels");
            Generator g(seed);
            std::vector<Eigen::Vector3d> out;
            out.reserve(count);
            for (std::size_t i = 0; i < count; ++i)
            {
                Eigen::Vector3d p = uniformPosition(g, bounds);
                p.z() = std::clamp(depths[i % depths.size()], bounds.lower.z(), bounds.upper.z());
                out.push_back(p);
            }
            return out;
        }

        std::vector<Eigen::Vector3d> sampleCorridorPositions(const SampleBounds &bounds,
                                                             const std::vector<Eigen::Vector2d> &route, double width,
                                                             double margin, const std::vector<double> &depths,
                                                             std::size_t count, std::uint64_t seed)
        {
            checkBounds(bounds);
            if (depths.empty())
                throw InputError("sampler: no depth levels");
            if (route.empty())
                throw InputError("sampler: no route for the corridor");
            // Arc length at each vertex; a one-point route is a segment of length 0 pointing east.
            std::vector<double> at{0.0};
            for (std::size_t k = 1; k < route.size(); ++k)
                at.push_back(at.back() + (route[k] - route[k - 1]).norm());
            const double length = at.back();
            Generator g(seed);
            std::vector<Eigen::Vector3d> out;
            out.reserve(count);
            for (std::size_t i = 0; i < count; ++i)
            {
                const double s = g.uniform(-margin, length + margin);
                const double t = g.uniform(-0.5 * width, 0.5 * width);
                // The segment holding s (the first and last extend past the ends).
                std::size_t k = std::upper_bound(at.begin(), at.end(), s) - at.begin();
                k = std::clamp<std::size_t>(k, 1, std::max<std::size_t>(route.size() - 1, 1));
                const Eigen::Vector2d from = route[k - 1],
                                      along = route.size() > 1 ? route[k] - from : Eigen::Vector2d(1.0, 0.0);
                const double piece = along.norm();
                const Eigen::Vector2d unit = piece > 0.0 ? Eigen::Vector2d(along / piece) : Eigen::Vector2d(1.0, 0.0);
                const Eigen::Vector2d across(-unit.y(), unit.x());
                const Eigen::Vector2d xy = from + (s - at[k - 1]) * unit + t * across;
                Eigen::Vector3d p(xy.x(), xy.y(), depths[i % depths.size()]);
                for (int axis = 0; axis < 3; ++axis)
                    p[axis] = std::clamp(p[axis], bounds.lower[axis], bounds.upper[axis]);
                out.push_back(p);
            }
            return out;
        }

        std::vector<Eigen::Vector3d> sampleGaussianPositions(const SampleBounds &bounds,
                                                             const std::vector<Eigen::Vector3d> &centres,
                                                             const Eigen::Vector3d &sigma, std::size_t count,
                                                             std::uint64_t seed)
        {
            checkBounds(bounds);
            if (centres.empty())
                throw InputError("sampler: no centres for Gaussian positions");
            Generator g(seed);
            std::vector<Eigen::Vector3d> out;
            out.reserve(count);
            for (std::size_t i = 0; i < count; ++i)
            {
                Eigen::Vector3d p = centres[i % centres.size()];
                for (int axis = 0; axis < 3; ++axis)
                    if (bounds.lower[axis] < bounds.upper[axis])
                        p[axis] =
                            std::clamp(p[axis] + sigma[axis] * g.normal(), bounds.lower[axis], bounds.upper[axis]);
                    else
                        p[axis] = bounds.lower[axis];
                out.push_back(p);
            }
            return out;
        }

        std::vector<Eigen::Vector3d> gridPositions(const SampleBounds &bounds, const Eigen::Vector3d &spacing)
        {
            checkBounds(bounds);
            std::vector<double> axes[3];
            double total = 1.0;
            for (int i = 0; i < 3; ++i)
            {
                const double lo = bounds.lower[i];
                const double hi = bounds.upper[i];
                if (lo == hi)
                {
                    axes[i].push_back(lo);
                    continue;
                }
                if (!(spacing[i] > 0.0) || !std::isfinite(spacing[i]))
                    throw InputError("grid sampler: spacing on axis " + std::to_string(i) + " must be > 0");
                // The small allowance keeps the upper bound when the extent is a multiple of the spacing.
                const double cells = std::floor((hi - lo) / spacing[i] + 1e-9);
                total *= cells + 1.0;
                if (total > 1e8)
                    throw InputError("grid sampler: more than 10^8 grid positions; increase the spacing");
                for (double k = 0.0; k <= cells; k += 1.0)
                    axes[i].push_back(std::min(hi, lo + k * spacing[i]));
            }
            std::vector<Eigen::Vector3d> out;
            out.reserve(static_cast<std::size_t>(total));
            for (double z : axes[2])
                for (double y : axes[1])
                    for (double x : axes[0])
                        out.emplace_back(x, y, z);
            return out;
        }

        std::vector<VehicleState> sampleGridStates(const SampleBounds &bounds, const Eigen::Vector3d &spacing,
                                                   const std::vector<Attitude> &attitudes)
        {
            std::vector<VehicleState> out;
            const auto positions = gridPositions(bounds, spacing);
            out.reserve(positions.size() * attitudes.size());
            for (const auto &p : positions)
                for (const auto &a : attitudes)
                {
                    VehicleState v;
                    v.position = p;
                    v.attitude = a;
                    out.push_back(v);
                }
            return out;
        }

        std::vector<VehicleState> sampleGridStates(const GliderModel &model, const SampleBounds &bounds,
                                                   const Eigen::Vector3d &spacing, std::size_t numAnglePairs,
                                                   std::uint64_t seed)
        {
            Generator g(seed);
            std::vector<VehicleState> out;
            const auto positions = gridPositions(bounds, spacing);
            out.reserve(positions.size() * numAnglePairs * 2);
            for (const auto &p : positions)
                for (std::size_t j = 0; j < numAnglePairs; ++j)
                    appendClimbAndDive(out, model, p, uniformAnglePair(g, model));
            return out;
        }

        std::vector<Attitude> gridConnectingAttitudes(const GliderModel &model, const SampleBounds &bounds,
                                                      const Eigen::Vector3d &spacing, int maxSteps)
        {
            checkBounds(bounds);
            if (maxSteps < 1)
                throw InputError("grid sampler: neighbour steps must be >= 1");
            int reach[3];
            for (int i = 0; i < 3; ++i)
            {
                reach[i] = bounds.lower[i] == bounds.upper[i] ? 0 : maxSteps;
                if (reach[i] > 0 && (!(spacing[i] > 0.0) || !std::isfinite(spacing[i])))
                    throw InputError("grid sampler: spacing on axis " + std::to_string(i) + " must be > 0");
            }
            std::vector<Attitude> out;
            for (int k = -reach[2]; k <= reach[2]; ++k)
                for (int j = -reach[1]; j <= reach[1]; ++j)
                    for (int i = -reach[0]; i <= reach[0]; ++i)
                    {
                        const double dx = i * spacing[0];
                        const double dy = j * spacing[1];
                        const double dz = k * spacing[2];
                        const double horizontal = std::hypot(dx, dy);
                        if (horizontal == 0.0)
                            continue;
                        Attitude a;
                        a.glideAngle = std::atan2(-dz, horizontal);
                        a.heading = std::atan2(dy, dx);
                        a.ballast = model.ballastFor(a.glideAngle);
                        if (model.admitsSteadyGlide(a.glideAngle, a.ballast))
                            out.push_back(a);
                    }
            std::sort(out.begin(), out.end(),
                      [](const Attitude &a, const Attitude &b)
                      { return a.glideAngle != b.glideAngle ? a.glideAngle < b.glideAngle : a.heading < b.heading; });
            auto same = [](const Attitude &a, const Attitude &b)
            { return std::fabs(a.glideAngle - b.glideAngle) < 1e-12 && std::fabs(a.heading - b.heading) < 1e-12; };
            out.erase(std::unique(out.begin(), out.end(), same), out.end());
            return out;
        }

        GliderStateSampler::GliderStateSampler(const GliderTrimStateSpace *space)
            : ompl::base::StateSampler(space), glider_(space)
        {
        }

        void GliderStateSampler::finish(GliderTrimStateSpace::StateType *s, double gamma, double heading) const
        {
            const GliderModel &model = glider_->model();
            const double admissible = admissibleGlide(model, gamma);
            s->setGlideAngle(admissible);
            s->setHeading(heading);
            glider_->getSubspace(2)->enforceBounds(s->components[2]);
            s->setBallastIndex(model.ballastFor(admissible) > 0.0 ? 1 : 0);
        }

        void GliderStateSampler::sampleUniform(ompl::base::State *state)
        {
            auto *s = state->as<GliderTrimStateSpace::StateType>();
            const Eigen::Vector3d &lo = glider_->lowerBounds();
            const Eigen::Vector3d &hi = glider_->upperBounds();
            s->setPosition(rng_.uniformReal(lo[0], hi[0]), rng_.uniformReal(lo[1], hi[1]),
                           rng_.uniformReal(lo[2], hi[2]));
            const GliderModel &model = glider_->model();
            const double magnitude = rng_.uniformReal(model.glideAngleMin(), model.glideAngleMax());
            finish(s, rng_.uniformBool() ? magnitude : -magnitude, rng_.uniformReal(-M_PI, M_PI));
        }

        void GliderStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                   double distance)
        {
            auto *s = state->as<GliderTrimStateSpace::StateType>();
            const auto *n = near->as<GliderTrimStateSpace::StateType>();
            const Eigen::Vector3d &lo = glider_->lowerBounds();
            const Eigen::Vector3d &hi = glider_->upperBounds();
            const Eigen::Vector3d c = n->getPosition();
            Eigen::Vector3d p;
            for (int i = 0; i < 3; ++i)
                p[i] = rng_.uniformReal(std::max(lo[i], c[i] - distance), std::min(hi[i], c[i] + distance));
            s->setPosition(p);
            const double angular = distance / glider_->attitudeWeight();
            finish(s, n->getGlideAngle() + rng_.uniformReal(-angular, angular),
                   n->getHeading() + rng_.uniformReal(-angular, angular));
        }

        void GliderStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
        {
            auto *s = state->as<GliderTrimStateSpace::StateType>();
            const auto *m = mean->as<GliderTrimStateSpace::StateType>();
            const Eigen::Vector3d &lo = glider_->lowerBounds();
            const Eigen::Vector3d &hi = glider_->upperBounds();
            const Eigen::Vector3d c = m->getPosition();
            Eigen::Vector3d p;
            for (int i = 0; i < 3; ++i)
                p[i] = std::clamp(rng_.gaussian(c[i], stdDev), lo[i], hi[i]);
            s->setPosition(p);
            const double angular = stdDev / glider_->attitudeWeight();
            finish(s, rng_.gaussian(m->getGlideAngle(), angular), rng_.gaussian(m->getHeading(), angular));
        }

        GliderListStateSampler::GliderListStateSampler(const GliderTrimStateSpace *space,
                                                       std::vector<VehicleState> states)
            : ompl::base::StateSampler(space), glider_(space), states_(std::move(states)), fallback_(space)
        {
        }

        void GliderListStateSampler::sampleUniform(ompl::base::State *state)
        {
            if (next_ < states_.size())
                glider_->fromVehicleState(states_[next_++], state);
            else
                fallback_.sampleUniform(state);
        }

        void GliderListStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                       double distance)
        {
            fallback_.sampleUniformNear(state, near, distance);
        }

        void GliderListStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean,
                                                    double stdDev)
        {
            fallback_.sampleGaussian(state, mean, stdDev);
        }
    }  // namespace glider
}  // namespace ompl
