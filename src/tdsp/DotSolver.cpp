#include "ompl_glider/tdsp/DotSolver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Whole steps needed for travel time c (rounded up), or unreachable for +infinity. */
            std::int32_t toSteps(double c, double step, std::int32_t unreachable)
            {
                if (c == PiecewiseConstant::infinity)
                    return unreachable;
                const double m = std::ceil(c / step);
                if (!(m < static_cast<double>(unreachable)))
                    throw std::invalid_argument("DOT: travel time too large for the lattice");
                return std::max<std::int32_t>(1, static_cast<std::int32_t>(m));
            }
        }  // namespace

        DotSolver::DotSolver(const TimeDependentGraph &graph, double step) : graph_(graph), step_(step)
        {
            if (!(step > 0.0) || !std::isfinite(step))
                throw std::invalid_argument("DOT: the lattice step must be positive and finite");
            begin_ = static_cast<long>(std::floor(graph.firstBreakpoint() / step));
            end_ = static_cast<long>(std::ceil(graph.lastBreakpoint() / step));
            if (static_cast<double>(end_ - begin_) * static_cast<double>(graph.numNodes()) > 4e9 ||
                end_ - begin_ > INT32_MAX / 2)
                throw std::invalid_argument("DOT: the time-expanded graph is too large at this step");
        }

        double DotSolver::travelTime(std::size_t node, long k) const
        {
            std::int32_t v;
            if (graph_.isGoal(node))
                v = 0;
            else if (k >= end_)
                v = tail_[node];
            else if (k < begin_)
                v = unreachable_;
            else
                v = table_[static_cast<std::size_t>(k - begin_) * graph_.numNodes() + node];
            return v == unreachable_ ? PiecewiseConstant::infinity : v * step_;
        }

        PiecewiseConstant DotSolver::travelTimeFunction(std::size_t node) const
        {
            if (graph_.isGoal(node))
                return PiecewiseConstant::constant(0.0, std::numeric_limits<double>::lowest());
            std::vector<double> times, values;
            for (long k = begin_; k <= end_; ++k)
            {
                times.push_back(k * step_);
                values.push_back(travelTime(node, k));
            }
            return PiecewiseConstant(std::move(times), std::move(values));
        }

        void DotSolver::solve()
        {
            const std::size_t n = graph_.numNodes();
            const std::size_t m = graph_.numEdges();
            // Static tail: Dijkstra towards the goals over reversed edges with the last piece's cost. It is written
            // apart from PfTdspSolver's sweep-order Dijkstra on purpose: the oracle shares no code with the solver it
            // checks (test_tdsp_oracle).
            std::vector<std::vector<std::pair<std::size_t, std::int32_t>>> reversed(n);
            for (std::size_t e = 0; e < m; ++e)
            {
                const auto &edge = graph_.edge(e);
                if (edge.travelTime.empty())
                    continue;
                const std::int32_t c = toSteps(edge.travelTime.values().back(), step_, unreachable_);
                if (c != unreachable_)
                    reversed[edge.to].emplace_back(edge.from, c);
            }
            tail_.assign(n, unreachable_);
            using Item = std::pair<std::int64_t, std::size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
            for (std::size_t g : graph_.goals())
            {
                tail_[g] = 0;
                queue.emplace(0, g);
            }
            while (!queue.empty())
            {
                const auto [d, s] = queue.top();
                queue.pop();
                if (d != tail_[s])
                    continue;
                for (const auto &[p, c] : reversed[s])
                    if (!graph_.isGoal(p) && d + c < tail_[p])
                    {
                        tail_[p] = static_cast<std::int32_t>(d + c);
                        queue.emplace(tail_[p], p);
                    }
            }

            // Decreasing order of time. Each edge keeps the index of the piece holding the current departure,
            // which only moves backwards.
            const long K = end_ - begin_;
            table_.assign(static_cast<std::size_t>(K) * n, unreachable_);
            std::vector<long> piece(m);
            for (std::size_t e = 0; e < m; ++e)
                piece[e] = static_cast<long>(graph_.edge(e).travelTime.size()) - 1;
            std::vector<std::int32_t> cost(m);
            for (long k = K - 1; k >= 0; --k)
            {
                const double t = (begin_ + k) * step_;
                for (std::size_t e = 0; e < m; ++e)
                {
                    const auto &f = graph_.edge(e).travelTime;
                    while (piece[e] >= 0 && f.times()[static_cast<std::size_t>(piece[e])] > t)
                        --piece[e];
                    cost[e] = piece[e] < 0
                                  ? unreachable_
                                  : toSteps(f.values()[static_cast<std::size_t>(piece[e])], step_, unreachable_);
                }
                std::int32_t *row = &table_[static_cast<std::size_t>(k) * n];
                for (std::size_t s = 0; s < n; ++s)
                {
                    if (graph_.isGoal(s))
                    {
                        row[s] = 0;
                        continue;
                    }
                    std::int64_t best = unreachable_;
                    for (std::size_t e : graph_.outEdges(s))
                    {
                        const std::int32_t c = cost[e];
                        if (c == unreachable_)
                            continue;
                        const long a = k + c;
                        const std::size_t to = graph_.edge(e).to;
                        const std::int32_t rest = a >= K ? tail_[to] : table_[static_cast<std::size_t>(a) * n + to];
                        if (rest != unreachable_)
                            best = std::min<std::int64_t>(best, static_cast<std::int64_t>(c) + rest);
                    }
                    row[s] = best >= unreachable_ ? unreachable_ : static_cast<std::int32_t>(best);
                }
            }
        }
    }  // namespace glider
}  // namespace ompl
