#include "PairGraph.hpp"

#include <algorithm>
#include <cmath>

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            int PairGraph::addPosition(const Eigen::Vector3d &p)
            {
                problem_.space_->fromVehicleState({p, problem_.probeAttitude_}, problem_.scratch_);
                if (!problem_.si_->isValid(problem_.scratch_))
                    return -1;
                const Eigen::Vector3d snapped = problem_.space_->toVehicleState(problem_.scratch_).position;
                const auto key = std::array<double, 3>{snapped.x(), snapped.y(), snapped.z()};
                if (auto it = positionIndex_.find(key); it != positionIndex_.end())
                    return it->second;
                const int id = static_cast<int>(positions_.size());
                positionIndex_.emplace(key, id);
                positions_.push_back(snapped);
                const GliderGoal *goal = problem_.gliderGoal_;
                goalAt_.push_back(goal && goalDistance(id) <= goal->tolerance());
                return id;
            }

            bool PairGraph::buildEdges(const ompl::base::PlannerTerminationCondition &ptc)
            {
                const std::size_t n = positions_.size();
                const double cell = std::max(problem_.reachHorizontal_, 1e-9);
                auto cellOf = [&](const Eigen::Vector3d &p)
                {
                    return std::array<long long, 2>{static_cast<long long>(std::floor(p.x() / cell)),
                                                    static_cast<long long>(std::floor(p.y() / cell))};
                };
                std::map<std::array<long long, 2>, std::vector<int>> buckets;
                for (std::size_t p = 0; p < n; ++p)
                    buckets[cellOf(positions_[p])].push_back(static_cast<int>(p));
                std::vector<std::size_t> oldBegin;
                std::vector<int> oldTo;
                std::vector<std::uint32_t> oldLeg;
                oldBegin.swap(begin_);
                oldTo.swap(to_);
                oldLeg.swap(leg_);
                const std::size_t oldPositions = oldBegin.empty() ? 0 : oldBegin.size() - 1;
                begin_.assign(n + 1, 0);
                counters_.pruned = 0;
                // Reserve the neighbours' count, an upper bound on the pairs: growing by doubling would copy tens of
                // megabytes in one step the stop cannot interrupt; reserved, the pages fill as the loop (which
                // polls) writes them.
                std::size_t bound = 0;
                for (std::size_t p = 0; p < n; ++p)
                {
                    const auto c = cellOf(positions_[p]);
                    for (long long dx = -1; dx <= 1; ++dx)
                        for (long long dy = -1; dy <= 1; ++dy)
                            if (const auto it = buckets.find({c[0] + dx, c[1] + dy}); it != buckets.end())
                                bound += it->second.size();
                }
                to_.reserve(bound);
                leg_.reserve(bound);
                std::vector<int> targets;
                for (std::size_t p = 0; p < n; ++p)
                {
                    if (ptc())
                        return false;
                    begin_[p] = to_.size();
                    targets.clear();
                    const auto c = cellOf(positions_[p]);
                    std::size_t near = 0;
                    for (long long dx = -1; dx <= 1; ++dx)
                        for (long long dy = -1; dy <= 1; ++dy)
                        {
                            const auto it = buckets.find({c[0] + dx, c[1] + dy});
                            if (it == buckets.end())
                                continue;
                            for (int q : it->second)
                            {
                                if (q == static_cast<int>(p))
                                    continue;
                                ++near;
                                if (problem_.withinReach(positions_[p], positions_[q]))
                                    targets.push_back(q);
                            }
                        }
                    std::sort(targets.begin(), targets.end());
                    counters_.pruned += near - targets.size();
                    std::size_t old = p < oldPositions ? oldBegin[p] : 0;
                    const std::size_t oldEnd = p < oldPositions ? oldBegin[p + 1] : 0;
                    for (int q : targets)
                    {
                        while (old < oldEnd && oldTo[old] < q)
                            ++old;
                        to_.push_back(q);
                        leg_.push_back(old < oldEnd && oldTo[old] == q ? oldLeg[old] : kNoLeg);
                    }
                }
                begin_[n] = to_.size();
                return true;
            }

            void PairGraph::attachLeg(int p, std::size_t e, double departure)
            {
                leg_[e] = static_cast<std::uint32_t>(legs_.size());
                legs_.emplace_back();
                legs_.back().departure = departure;
                legEnds_.emplace_back(p, to_[e]);
            }

            std::uint32_t PairGraph::legAt(std::size_t e, double departure)
            {
                const std::uint32_t first = leg_[e];
                // A pair no trim connects when the search first asked is taken as unconnectable at every time: most
                // pairs within the reach are out of every trim's reach whenever they are asked (nine in ten shots
                // of the default mission), and shooting them again for every time step would triple a batch.
                if (legs_[first].departure == departure || legs_[first].status == Infeasible)
                    return first;
                const auto [it, added] =
                    timedLegs_.try_emplace({first, departure}, static_cast<std::uint32_t>(legs_.size()));
                if (added)
                {
                    legs_.emplace_back();
                    legs_.back().departure = departure;
                    legEnds_.push_back(legEnds_[first]);
                }
                return it->second;
            }

            bool PairGraph::shootLegs(const std::vector<std::uint32_t> &todo,
                                      const ompl::base::PlannerTerminationCondition &ptc)
            {
                const bool finished =
                    runCancellable(todo.size(), ptc,
                                   [&](std::size_t i)
                                   {
                                       const auto [from, to] = legEnds_[todo[i]];
                                       problem_.shoot(positions_[from], positions_[to], legs_[todo[i]]);
                                   });
                for (std::uint32_t l : todo)
                    if (legs_[l].status != NotShot)
                    {
                        ++counters_.shots;
                        counters_.shotsFeasible += legs_[l].status == Feasible;
                    }
                return finished;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
