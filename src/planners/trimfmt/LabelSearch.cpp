#include "LabelSearch.hpp"

#include <algorithm>
#include <cmath>

namespace ompl
{
    namespace glider
    {
        namespace trimfmt
        {
            namespace
            {
                /** \brief Resize \a values to \a n, new slots \a fill, a million slots at a time with \a ptc polled
                    between; false if it fired (the vector then holds what was grown so far, all filled). */
                template <typename T>
                bool growTo(std::vector<T> &values, std::size_t n, const T &fill,
                            const ompl::base::PlannerTerminationCondition &ptc)
                {
                    constexpr std::size_t slice = std::size_t(1) << 20;
                    if (values.size() >= n)
                    {
                        values.resize(n, fill);
                        return true;
                    }
                    values.reserve(n);
                    while (values.size() < n)
                    {
                        if (ptc())
                            return false;
                        values.resize(std::min(n, values.size() + slice), fill);
                    }
                    return true;
                }
            }  // namespace

            std::optional<double> LabelSearch::search(const ompl::base::PlannerTerminationCondition &ptc)
            {
                constexpr int lazyPasses = 8;
                for (int pass = 0;; ++pass)
                {
                    const bool eager = pass >= lazyPasses;
                    const auto found = searchOnce(ptc, eager);
                    if (interrupted_)
                        return std::nullopt;
                    if (!found)
                        return std::nullopt;
                    if (eager)
                        return found;
                    std::vector<int> chain;
                    for (int e = terminalEdge_; e >= 0; e = parent_[e])
                        if (labelLegOf(e).collision == Unchecked)
                            chain.push_back(e);
                    if (!graph_.runCancellable(chain.size(), ptc, [&](std::size_t i) { check(chain[i]); }))
                        return interrupt();
                    for (int e : chain)
                    {
                        ++counters_.collisionChecks;
                        counters_.collisions += labelLegOf(e).collision == Blocked;
                    }
                    if (std::none_of(chain.begin(), chain.end(),
                                     [&](int e) { return labelLegOf(e).collision == Blocked; }))
                        return found;
                }
            }

            void LabelSearch::check(std::size_t e)
            {
                Leg &leg = graph_.legs_[labelLeg_[e]];
                leg.collision = problem_.trajectoryFree(graph_.positions_[graph_.legEnds_[labelLeg_[e]].first], leg)
                                    ? Free
                                    : Blocked;
            }

            double LabelSearch::costToGo(std::size_t e) const
            {
                return bound_.costToGo(graph_.positions_[graph_.to_[e]], labelLegOf(e).trim.glideAngle < 0.0);
            }

            std::optional<double> LabelSearch::arrival(int q, const Attitude &trim)
            {
                if (const GliderGoal *goal = problem_.gliderGoal_)
                {
                    if (!graph_.goalAt_[q])
                        return std::nullopt;
                    const auto &required = goal->attitude();
                    if (!required)
                        return 0.0;
                    if (!problem_.compatible(trim, *required))
                        return std::nullopt;
                    return problem_.energy_.transition(trim, *required, graph_.positions_[q].z()).total();
                }
                problem_.space_->fromVehicleState({graph_.positions_[q], trim}, problem_.scratch_);
                if (!problem_.goal_->isSatisfied(problem_.scratch_))
                    return std::nullopt;
                return 0.0;
            }

            double LabelSearch::departureAfter(int parent) const
            {
                if (!problem_.timeAware_ || parent < 0)
                    return problem_.departure_;
                const double departure = problem_.departure_, step = problem_.timeStep_;
                return departure + std::round((time_[parent] - departure) / step) * step;
            }

            std::optional<double> LabelSearch::interrupt()
            {
                interrupted_ = true;
                return std::nullopt;
            }

            bool LabelSearch::resetLabels(const ompl::base::PlannerTerminationCondition &ptc)
            {
                const std::size_t edges = graph_.to_.size();
                // Labels are reset where the last pass touched them, not wholesale: graphs have millions of edges,
                // and rewriting them all is time no termination condition could interrupt.
                for (std::size_t e : touched_)
                    if (e < cost_.size())
                    {
                        cost_[e] = kInf;
                        parent_[e] = -1;
                        expanded_[e] = 0;
                    }
                touched_.clear();
                // A first batch of millions of edges grows these by hundreds of megabytes, which takes a loaded
                // machine longer than a tight limit allows past its stop: grow in slices and poll between them.
                return growTo(cost_, edges, kInf, ptc) && growTo(parent_, edges, -1, ptc) &&
                       growTo(expanded_, edges, static_cast<decltype(expanded_)::value_type>(0), ptc) &&
                       growTo(labelLeg_, edges, kNoLeg, ptc) && growTo(time_, edges, problem_.departure_, ptc);
            }

            // Labels are pruned by cost plus the admissible bound and ordered by cost plus weight_ times it (weighted
            // A*: weight_ > 1 finds a chain within that factor of the batch's best after far fewer expansions and
            // shots, for the first solution).
            void LabelSearch::relax(std::size_t e, double c, int parent, std::uint32_t leg)
            {
                const Leg &arriving = graph_.legs_[leg];
                const double h = bound_.costToGo(graph_.positions_[graph_.to_[e]], arriving.trim.glideAngle < 0.0);
                if (!(c < cost_[e]) || !(c + h < bound()))
                    return;
                if (cost_[e] == kInf)
                    touched_.push_back(e);
                cost_[e] = c;
                parent_[e] = parent;
                labelLeg_[e] = leg;
                time_[e] = (parent >= 0 ? time_[parent] : problem_.departure_) + arriving.duration;
                heap_.push({c + weight_ * h, static_cast<std::uint32_t>(e), Entry::Label});
            }

            void LabelSearch::offer(std::size_t next, double g, int parent, const Leg *in)
            {
                const std::uint32_t l = graph_.legAt(next, departureAfter(parent));
                Leg &out = graph_.legs_[l];
                const std::vector<Eigen::Vector3d> &positions = graph_.positions_;
                if (out.status == NotShot)
                {
                    const Eigen::Vector3d &from = positions[graph_.legEnds_[graph_.leg_[next]].first];
                    const double optimistic =
                        g + bound_.hotelW_ * (positions[graph_.to_[next]] - from).norm() / bound_.speedMax_;
                    // With no vertical current able to cancel a trim's sink or climb, a deeper end is a dive.
                    const Eigen::Vector3d &end = positions[graph_.to_[next]];
                    const double h = bound_.costToGo(end, problem_.slopeMin_ > 0.0 && end.z() > from.z());
                    if (optimistic + h < bound())
                    {
                        heap_.push(
                            {optimistic + weight_ * h, static_cast<std::uint32_t>(pending_.size()), Entry::Pending});
                        pending_.push_back({static_cast<std::uint32_t>(next), parent, g, l});
                    }
                    return;
                }
                ++counters_.cacheHits;
                if (out.status != Feasible || out.collision == Blocked)
                    return;
                const EnergyModel &energy = problem_.energy_;
                if (!in)
                {
                    if (problem_.compatible(problem_.startAttitude_, out.trim))
                        relax(
                            next,
                            energy.transition(problem_.startAttitude_, out.trim, positions[graph_.start_].z()).total() +
                                energy.hotel(out.duration).total(),
                            -1, l);
                    return;
                }
                const Junction j = problem_.junction(*in, out, positions[graph_.to_[parent]].z());
                if (j.feasible)
                    relax(next, g + j.cost + energy.hotel(out.duration).total(), parent, l);
            }

            void LabelSearch::offerAll(int q, double g, int parent, const Leg *in)
            {
                for (std::size_t next = graph_.begin_[q]; next < graph_.begin_[q + 1]; ++next)
                {
                    if (graph_.leg_[next] == kNoLeg)
                        graph_.attachLeg(q, next, departureAfter(parent));
                    offer(next, g, parent, in);
                }
            }

            bool LabelSearch::shootPending(const ompl::base::PlannerTerminationCondition &ptc)
            {
                // Shoot the run of pending edges at the top of the queue together, in parallel.
                std::vector<Pending> batch;
                std::vector<std::uint32_t> legs;
                while (!heap_.empty() && heap_.top().kind == Entry::Pending && batch.size() < 64)
                {
                    const Pending &p = pending_[heap_.top().id];
                    heap_.pop();
                    if (p.parent >= 0 && p.parentCost > cost_[p.parent])
                        continue;
                    batch.push_back(p);
                    if (graph_.legs_[p.leg].status == NotShot)
                        legs.push_back(p.leg);
                }
                std::sort(legs.begin(), legs.end());
                legs.erase(std::unique(legs.begin(), legs.end()), legs.end());
                if (!graph_.shootLegs(legs, ptc))
                    return false;
                for (const Pending &p : batch)
                {
                    const Leg in = p.parent >= 0 ? labelLegOf(p.parent) : Leg{};
                    offer(p.edge, p.parentCost, p.parent, p.parent >= 0 ? &in : nullptr);
                }
                return true;
            }

            void LabelSearch::expand(const Entry &top, bool eager)
            {
                const std::size_t e = top.id;
                const double g = cost_[e];
                if (top.f > g + weight_ * costToGo(e))
                    return;
                if (eager && labelLegOf(e).collision == Unchecked)
                {
                    check(e);
                    ++counters_.collisionChecks;
                    counters_.collisions += labelLegOf(e).collision == Blocked;
                }
                // A copy: offering below appends to the legs.
                const Leg leg = labelLegOf(e);
                if (leg.collision == Blocked)
                    return;
                ++counters_.iterations;
                expanded_[e] = 1;
                const int q = graph_.to_[e];
                const double distance = graph_.goalDistance(q);
                if (distance < nearestDistance_)
                {
                    nearestDistance_ = distance;
                    nearestEdge_ = static_cast<int>(e);
                }
                if (const auto last = arrival(q, leg.trim); last && g + *last < bound())
                {
                    terminalCost_ = g + *last;
                    terminalEdge_ = static_cast<int>(e);
                    heap_.push({terminalCost_, 0, Entry::Terminal});
                }
                offerAll(q, g, static_cast<int>(e), &leg);
            }

            std::optional<double> LabelSearch::searchOnce(const ompl::base::PlannerTerminationCondition &ptc,
                                                          bool eager)
            {
                if (!resetLabels(ptc))
                    return interrupt();
                terminalCost_ = kInf;
                terminalEdge_ = -1;
                nearestEdge_ = -1;
                nearestDistance_ = kInf;
                // An unshot edge waits in the queue under an optimistic key (its parent's cost, the hotel load of
                // the straight line at top speed, and the bound beyond it) and is shot only when that key comes up,
                // so edges that cannot beat the best chain are never shot.
                pending_.clear();
                heap_ = decltype(heap_)();
                offerAll(graph_.start_, 0.0, -1, nullptr);
                while (!heap_.empty())
                {
                    if (ptc())
                        return interrupt();
                    const Entry top = heap_.top();
                    if (top.kind == Entry::Pending)
                    {
                        if (!shootPending(ptc))
                            return interrupt();
                        continue;
                    }
                    heap_.pop();
                    if (top.kind == Entry::Terminal)
                        return terminalCost_;
                    expand(top, eager);
                }
                return std::nullopt;
            }
        }  // namespace trimfmt
    }      // namespace glider
}  // namespace ompl
