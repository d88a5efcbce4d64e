#ifndef OMPL_GLIDER_BASE_SHOT_CACHE_
#define OMPL_GLIDER_BASE_SHOT_CACHE_

#include <atomic>
#include <cstddef>
#include <future>
#include <memory>
#include <mutex>
#include <unordered_map>
#include "ompl_glider/model/VehicleState.hpp"
#include "ompl_glider/steer/Shot.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief An ordered pair of node states, compared and hashed by value (bitwise on the six numbers, with
            -0.0 == 0.0). */
        struct ShotKey
        {
            /** \brief [x, y, z, gamma, phi, m_b] of the departure node. */
            double from[6];
            /** \brief [x, y, z, gamma, phi, m_b] of the arrival node. */
            double to[6];
            /** \brief Build from two node states. */
            ShotKey(const VehicleState &a, const VehicleState &b);
            /** \brief Exact equality of all twelve numbers. */
            bool operator==(const ShotKey &o) const;
        };

        /** \brief Hash of a ShotKey. */
        struct ShotKeyHash
        {
            /** \brief Combine the twelve numbers. */
            std::size_t operator()(const ShotKey &k) const;
        };

        /** \brief Thread-safe cache of shots between ordered pairs of node states, all departing at one time. Shared
            by the objectives and the motion validator so that a cost query and a validity query of the same edge
            integrate it once. Concurrent requests for the same missing edge wait for the one computation.

            Departure time: OMPL's planners do not carry time along their trees, so every shot departs at
            departureTime() (the scenario's departure). That is exact for static flows. For a time-varying flow it
            freezes each edge's start at the departure time (the flow seen by an edge is the one of [t0, t0 + T]);
            the constructor warns once (OMPL_WARN) and planners for time-varying flows (PFTDSP) should be used. */
        class ShotCache
        {
        public:
            /** \brief Build over a shooter; shots depart at \a departureTime (s). */
            ShotCache(std::shared_ptr<const TrimShooter> shooter, double departureTime);

            /** \brief The shot from \a from to \a to (node to node), computed on the first request. An
                OutOfDomainError from the flow becomes a BeyondForecast shot. Never null. */
            std::shared_ptr<const Shot> get(const VehicleState &from, const VehicleState &to) const;

            /** \brief The cached shot, or null if it was never computed (no computation, no statistics). */
            std::shared_ptr<const Shot> find(const VehicleState &from, const VehicleState &to) const;

            /** \brief Record a shot known by construction (e.g. a control propagation); replaces nothing already
                there. Returns true if inserted. */
            bool insert(const VehicleState &from, const VehicleState &to, Shot shot) const;

            /** \brief The shooter. */
            const TrimShooter &shooter() const { return *shooter_; }
            /** \brief Shared pointer to the shooter. */
            const std::shared_ptr<const TrimShooter> &shooterPtr() const { return shooter_; }
            /** \brief Departure time of every shot (s). */
            double departureTime() const { return departureTime_; }

            /** \brief get() calls answered from the cache (including ones that waited for a concurrent
                computation). */
            std::size_t hits() const { return hits_.load(); }
            /** \brief get() calls that ran the shooter (the number of integrated edges). */
            std::size_t misses() const { return misses_.load(); }
            /** \brief Stored shots. */
            std::size_t size() const;
            /** \brief Drop every shot and zero the statistics. Benchmarks should call it before each run, or later runs
                would be timed on shots integrated by earlier ones. */
            void clear();
            /** \brief Incremented by every clear(), so that holders of derived records (GliderStatePropagator) drop
                them too. */
            std::size_t generation() const { return generation_.load(); }

        private:
            using Entry = std::shared_future<std::shared_ptr<const Shot>>;
            std::shared_ptr<const TrimShooter> shooter_;
            double departureTime_;
            mutable std::mutex mutex_;
            mutable std::unordered_map<ShotKey, Entry, ShotKeyHash> shots_;
            mutable std::atomic<std::size_t> hits_{0};
            mutable std::atomic<std::size_t> misses_{0};
            std::atomic<std::size_t> generation_{0};
        };

        /** \brief Shared pointer to a shot cache. */
        using ShotCachePtr = std::shared_ptr<ShotCache>;
    }  // namespace glider
}  // namespace ompl

#endif
