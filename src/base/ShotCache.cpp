#include "ompl_glider/base/ShotCache.hpp"

#include <cstring>
#include <ompl/util/Console.h>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            void pack(const VehicleState &v, double *out)
            {
                const double values[6] = {v.position[0],         v.position[1],      v.position[2],
                                          v.attitude.glideAngle, v.attitude.heading, v.attitude.ballast};
                for (int i = 0; i < 6; ++i)
                    out[i] = values[i] == 0.0 ? 0.0 : values[i];  // -0.0 and 0.0 are the same state
            }

            std::size_t combine(std::size_t seed, double value)
            {
                std::uint64_t bits;
                std::memcpy(&bits, &value, sizeof bits);
                return seed ^ (std::hash<std::uint64_t>()(bits) + 0x9E3779B97F4A7C15ull + (seed << 6) + (seed >> 2));
            }
        }  // namespace

        ShotKey::ShotKey(const VehicleState &a, const VehicleState &b)
        {
            pack(a, from);
            pack(b, to);
        }

        bool ShotKey::operator==(const ShotKey &o) const
        {
            for (int i = 0; i < 6; ++i)
                if (from[i] != o.from[i] || to[i] != o.to[i])
                    return false;
            return true;
        }

        std::size_t ShotKeyHash::operator()(const ShotKey &k) const
        {
            std::size_t h = 0;
            for (int i = 0; i < 6; ++i)
                h = combine(h, k.from[i]);
            for (int i = 0; i < 6; ++i)
                h = combine(h, k.to[i]);
            return h;
        }

        ShotCache::ShotCache(std::shared_ptr<const TrimShooter> shooter, double departureTime)
            : shooter_(std::move(shooter)), departureTime_(departureTime)
        {
            if (!shooter_)
                throw InputError("ShotCache: no shooter");
            if (shooter_->flow() && shooter_->flow()->isTimeVarying())
                OMPL_WARN(
                    "ompl_glider: the flow '%s' is time-varying; the OMPL-side planners shoot every edge from "
                    "the departure time %g s (frozen-time edges). Use PFTDSP for time-dependent planning.",
                    shooter_->flow()->typeName().c_str(), departureTime_);
        }

        std::shared_ptr<const Shot> ShotCache::get(const VehicleState &from, const VehicleState &to) const
        {
            const ShotKey key(from, to);
            std::promise<std::shared_ptr<const Shot>> promise;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                auto it = shots_.find(key);
                if (it != shots_.end())
                {
                    Entry entry = it->second;
                    lock.unlock();
                    ++hits_;
                    // Waits only if another thread is still integrating this edge.
                    return entry.get();
                }
                shots_.emplace(key, promise.get_future().share());
            }
            ++misses_;
            try
            {
                Shot shot;
                try
                {
                    shot = shooter_->shoot(from, to, departureTime_);
                }
                catch (const OutOfDomainError &)
                {
                    shot = Shot();
                    shot.status = ShotStatus::BeyondForecast;
                }
                auto result = std::make_shared<const Shot>(std::move(shot));
                promise.set_value(result);
                return result;
            }
            catch (...)
            {
                // Waiters rethrow the same error; the entry is dropped so a later request may retry.
                promise.set_exception(std::current_exception());
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    shots_.erase(key);
                }
                throw;
            }
        }

        std::shared_ptr<const Shot> ShotCache::find(const VehicleState &from, const VehicleState &to) const
        {
            Entry entry;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = shots_.find(ShotKey(from, to));
                if (it == shots_.end())
                    return nullptr;
                entry = it->second;
            }
            return entry.get();
        }

        bool ShotCache::insert(const VehicleState &from, const VehicleState &to, Shot shot) const
        {
            std::promise<std::shared_ptr<const Shot>> promise;
            promise.set_value(std::make_shared<const Shot>(std::move(shot)));
            std::lock_guard<std::mutex> lock(mutex_);
            return shots_.emplace(ShotKey(from, to), promise.get_future().share()).second;
        }

        std::size_t ShotCache::size() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return shots_.size();
        }

        void ShotCache::clear()
        {
            std::lock_guard<std::mutex> lock(mutex_);
            shots_.clear();
            hits_ = 0;
            misses_ = 0;
            ++generation_;
        }
    }  // namespace glider
}  // namespace ompl
