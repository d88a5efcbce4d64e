#include "ompl_glider/tdsp/PfTdspSolver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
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

        void PfTdspSolver::relaxNode(std::size_t node)
        {
            acc_.clear();
            accArg_.clear();
            // Upper envelope of the running minimum, valid once it is finite on the whole domain of the edges seen.
            double accMax = PiecewiseConstant::infinity;
            // Promising edges first, so that the running minimum is low early and more edges can be skipped;
            // the argmin breaks ties by edge index, so the order does not change the result.
            edgeOrder_.assign(graph_.outEdges(node).begin(), graph_.outEdges(node).end());
            std::sort(edgeOrder_.begin(), edgeOrder_.end(),
                      [&](std::size_t a, std::size_t b)
                      {
                          const double la = edgeMin_[a] + travelMin_[graph_.edge(a).to];
                          const double lb = edgeMin_[b] + travelMin_[graph_.edge(b).to];
                          return la < lb || (la == lb && a < b);
                      });
            for (std::size_t e : edgeOrder_)
            {
                const auto &edge = graph_.edge(e);
                // An edge strictly above the running minimum everywhere cannot change the minimum or the argmin.
                if (edge.travelTime.empty() || (edgeMin_[e] + travelMin_[edge.to] > accMax && !acc_.empty() &&
                                                acc_.times().front() <= edge.travelTime.times().front()))
                    continue;
                PiecewiseConstant::relaxInto(edge.travelTime, travel_[edge.to], true, relaxed_);
                PiecewiseConstant::minimumInto(acc_, accArg_, relaxed_, static_cast<int>(e), tmp_, tmpArg_);
                std::swap(acc_, tmp_);
                std::swap(accArg_, tmpArg_);
                accMax = 0.0;
                for (double v : acc_.values())
                    accMax = std::max(accMax, v);
            }
        }

        std::vector<std::size_t> PfTdspSolver::sweepOrder() const
        {
            // Static lower bound on the distance to a goal (each edge at its fastest), by Dijkstra over reversed
            // edges; nodes that cannot reach a goal even so come last.
            const std::size_t n = graph_.numNodes();
            std::vector<double> bound(n, PiecewiseConstant::infinity);
            using Item = std::pair<double, std::size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
            for (std::size_t g : graph_.goals())
            {
                bound[g] = 0.0;
                open.emplace(0.0, g);
            }
            while (!open.empty())
            {
                const auto [d, v] = open.top();
                open.pop();
                if (d != bound[v])
                    continue;
                for (std::size_t u : predecessors_[v])
                    for (std::size_t e : graph_.outEdges(u))
                        if (graph_.edge(e).to == v && d + graph_.edge(e).travelTime.minValue() < bound[u])
                        {
                            bound[u] = d + graph_.edge(e).travelTime.minValue();
                            open.emplace(bound[u], u);
                        }
            }
            std::vector<std::size_t> order;
            for (std::size_t s = 0; s < n; ++s)
                if (!graph_.isGoal(s))
                    order.push_back(s);
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return bound[a] < bound[b]; });
            return order;
        }

        bool PfTdspSolver::solve(std::size_t maxIterations, Schedule schedule)
        {
            Options options;
            options.maxIterations = maxIterations;
            options.schedule = schedule;
            return solve(options);
        }

        bool PfTdspSolver::solve(const Options &options)
        {
            const std::size_t n = graph_.numNodes();
            travel_.assign(n, PiecewiseConstant());
            policy_.assign(n, TdspPolicy());
            next_.assign(n, PiecewiseConstant());
            status_ = Status::Unsolved;
            iterations_ = 0;
            totalBreakpoints_ = graph_.goals().size();
            predecessors_.assign(n, {});
            for (std::size_t e = 0; e < graph_.numEdges(); ++e)
            {
                auto &p = predecessors_[graph_.edge(e).to];
                if (std::find(p.begin(), p.end(), graph_.edge(e).from) == p.end())
                    p.push_back(graph_.edge(e).from);
            }
            // A node is dirty when a successor changed after its last relaxation; only dirty nodes are relaxed,
            // which changes the cost of an iteration but not its result.
            std::vector<char> dirty(n, 0);
            auto markPredecessors = [&](std::size_t s)
            {
                for (std::size_t p : predecessors_[s])
                    if (!graph_.isGoal(p))
                        dirty[p] = 1;
            };
            for (std::size_t g : graph_.goals())
            {
                travel_[g] = PiecewiseConstant::constant(0.0, std::numeric_limits<double>::lowest());
                markPredecessors(g);
            }
            const std::vector<std::size_t> order = sweepOrder();
            edgeMin_.resize(graph_.numEdges());
            for (std::size_t e = 0; e < graph_.numEdges(); ++e)
                edgeMin_[e] = graph_.edge(e).travelTime.minValue();
            travelMin_.assign(n, PiecewiseConstant::infinity);
            for (std::size_t g : graph_.goals())
                travelMin_[g] = 0.0;
            std::vector<std::size_t> changed;
            auto accept = [&](std::size_t s)
            {
                totalBreakpoints_ += next_[s].size();
                totalBreakpoints_ -= travel_[s].size();
                std::swap(travel_[s], next_[s]);
                travelMin_[s] = travel_[s].minValue();
                markPredecessors(s);
            };
            bool overBudget = false;
            bool stopped = false;
            while (!overBudget && !stopped && iterations_ < options.maxIterations &&
                   std::find(dirty.begin(), dirty.end(), 1) != dirty.end())
            {
                ++iterations_;
                changed.clear();
                for (std::size_t s : order)
                {
                    if (!dirty[s])
                        continue;
                    if (totalBreakpoints_ > options.maxBreakpoints)
                    {
                        overBudget = true;
                        break;
                    }
                    if (options.stop && options.stop())
                    {
                        stopped = true;
                        break;
                    }
                    dirty[s] = 0;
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
                    if (next_[s] == travel_[s])
                        continue;
                    if (options.schedule == Schedule::GaussSeidel)
                        accept(s);
                    else
                        changed.push_back(s);
                }
                // Jacobi: every node of this iteration read the previous iterates.
                for (std::size_t s : changed)
                    accept(s);
            }
            if (stopped)
                status_ = Status::Stopped;
            else if (overBudget)
                status_ = Status::BreakpointCap;
            else if (std::find(dirty.begin(), dirty.end(), 1) != dirty.end())
                status_ = Status::IterationCap;
            else
                status_ = Status::Converged;
            next_.clear();
            return converged();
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
            // What real arithmetic adds to t (Knuth's two-sum errors of the steps): the corner of preimage()
            // (docs/tdsp.md) classifies a time by real arithmetic where p - c is exact, so a walk whose steps round
            // up onto such a breakpoint, one ulp after another, may meet a piece the backward computation never
            // assumed (unreachable, on a sparse roadmap's edges that end there). It then takes the piece of its
            // real time, the largest double not above t + deficit.
            double deficit = 0.0;
            p.nodes.push_back(s);
            p.times.push_back(t);
            while (!graph_.isGoal(s))
            {
                double at = t;
                long e = policy_[s].edgeAt(t);
                if (e < 0 && deficit < 0.0)
                {
                    const double real = t + deficit, back = real - t;
                    const double error = (t - (real - back)) + (deficit - back);
                    at = error < 0.0 ? std::nextafter(real, -PiecewiseConstant::infinity) : real;
                    e = policy_[s].edgeAt(at);
                }
                if (e < 0 || p.edges.size() > cap)
                    throw std::logic_error("path: the policy of '" + graph_.name(s) + "' does not reach a goal");
                const auto &edge = graph_.edge(static_cast<std::size_t>(e));
                const double c = edge.travelTime(at);
                const double next = t + c, back = next - t;
                deficit += (t - (next - back)) + (c - back);
                t = next;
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
