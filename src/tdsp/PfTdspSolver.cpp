#include "ompl_glider/tdsp/PfTdspSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace ompl
{
    namespace glider
    {
        long TdspPolicy::edgeAt(double t) const
        {
            const auto i = std::upper_bound(times.begin(), times.end(), t) - times.begin();
            return i == 0 ? -1 : edges[static_cast<std::size_t>(i - 1)];
        }

        PfTdspSolver::PfTdspSolver(const TimeDependentGraph &graph) : graph_(graph) {}

        std::size_t PfTdspSolver::totalBreakpoints() const
        {
            std::size_t n = 0;
            for (const auto &f : travel_)
                n += f.size();
            return n;
        }

        void PfTdspSolver::relaxNode(std::size_t node)
        {
            acc_.clear();
            accArg_.clear();
            for (std::size_t e : graph_.outEdges(node))
            {
                const auto &edge = graph_.edge(e);
                PiecewiseConstant::relaxInto(edge.travelTime, travel_[edge.to], true, relaxed_);
                PiecewiseConstant::minimumInto(acc_, accArg_, relaxed_, static_cast<int>(e), tmp_, tmpArg_);
                std::swap(acc_, tmp_);
                std::swap(accArg_, tmpArg_);
            }
        }

        bool PfTdspSolver::solve(std::size_t maxIterations)
        {
            const std::size_t n = graph_.numNodes();
            travel_.assign(n, PiecewiseConstant());
            policy_.assign(n, TdspPolicy());
            next_.assign(n, PiecewiseConstant());
            converged_ = false;
            iterations_ = 0;
            // Goals changed "at iteration 0": their predecessors are the first to relax.
            std::vector<char> changedBefore(n, 0), changedNow(n, 0);
            for (std::size_t g : graph_.goals())
            {
                travel_[g] = PiecewiseConstant::constant(0.0, std::numeric_limits<double>::lowest());
                changedBefore[g] = 1;
            }
            std::vector<std::size_t> swapped;
            while (iterations_ < maxIterations)
            {
                ++iterations_;
                swapped.clear();
                for (std::size_t s = 0; s < n; ++s)
                {
                    if (graph_.isGoal(s))
                        continue;
                    const auto &out = graph_.outEdges(s);
                    if (std::none_of(out.begin(), out.end(),
                                     [&](std::size_t e) { return changedBefore[graph_.edge(e).to] != 0; }))
                        continue;
                    relaxNode(s);
                    // The policy is refreshed even when T_s stays, so ties resolve against the latest iterates.
                    auto &pol = policy_[s];
                    pol.times.clear();
                    pol.edges.clear();
                    for (std::size_t i = 0; i < acc_.size(); ++i)
                        if (pol.edges.empty() || pol.edges.back() != accArg_[i])
                        {
                            pol.times.push_back(acc_.times()[i]);
                            pol.edges.push_back(accArg_[i]);
                        }
                    next_[s] = acc_;
                    next_[s].mergeEqualNeighbours();
                    if (next_[s] != travel_[s])
                    {
                        changedNow[s] = 1;
                        swapped.push_back(s);
                    }
                }
                // Jacobi update: every node of this iteration read the previous iterates.
                for (std::size_t s : swapped)
                    std::swap(travel_[s], next_[s]);
                std::swap(changedBefore, changedNow);
                std::fill(changedNow.begin(), changedNow.end(), 0);
                if (swapped.empty())
                {
                    converged_ = true;
                    break;
                }
            }
            next_.clear();
            return converged_;
        }

        TdspPath PfTdspSolver::path(std::size_t node, double t0) const
        {
            if (node >= travel_.size())
                throw std::invalid_argument("path: unknown node index " + std::to_string(node));
            TdspPath p;
            const double total = travel_[node](t0);
            if (total == PiecewiseConstant::infinity)
                return p;
            // Each step lowers the remaining T by at least min C > 0, so this bound is never reached unless the
            // invariant is broken.
            const double cmin = graph_.minTravelTime();
            const std::size_t cap = static_cast<std::size_t>(std::ceil(total / cmin)) * 2 + graph_.numNodes() + 8;
            std::size_t s = node;
            double t = t0;
            p.nodes.push_back(s);
            p.times.push_back(t);
            while (!graph_.isGoal(s))
            {
                const long e = policy_[s].edgeAt(t);
                if (e < 0 || p.edges.size() > cap)
                    throw std::logic_error("path: the policy of '" + graph_.name(s) + "' does not reach a goal");
                const auto &edge = graph_.edge(static_cast<std::size_t>(e));
                t = t + edge.travelTime(t);
                s = edge.to;
                p.edges.push_back(static_cast<std::size_t>(e));
                p.nodes.push_back(s);
                p.times.push_back(t);
            }
            return p;
        }

        TdspDeparture PfTdspSolver::bestDeparture(std::size_t node, double earliest, double latest) const
        {
            if (node >= travel_.size())
                throw std::invalid_argument("bestDeparture: unknown node index " + std::to_string(node));
            if (!(earliest <= latest))
                throw std::invalid_argument("bestDeparture: latest is before earliest");
            const auto &f = travel_[node];
            TdspDeparture best{earliest, f(earliest)};
            // Within a piece the value is constant, so the only candidates are the window start and the piece
            // starts inside the window; strict < keeps the earliest.
            const auto &times = f.times();
            for (auto i = static_cast<std::size_t>(f.pieceIndex(earliest) + 1); i < times.size() && times[i] <= latest;
                 ++i)
                if (f.values()[i] < best.travelTime)
                    best = {times[i], f.values()[i]};
            return best;
        }
    }  // namespace glider
}  // namespace ompl
