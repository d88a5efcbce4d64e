#ifndef OMPL_GLIDER_TDSP_PF_TDSP_SOLVER_
#define OMPL_GLIDER_TDSP_PF_TDSP_SOLVER_

#include <cstddef>
#include <functional>
#include <vector>
#include "ompl_glider/tdsp/PiecewiseConstant.hpp"
#include "ompl_glider/tdsp/TimeDependentGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A node's travel policy (thesis eq. 5.1) as a left-closed piecewise-constant function of the
            departure time whose values are edge indices; -1 means no move (unreachable, or a goal). */
        struct TdspPolicy
        {
            /** \brief Breakpoints, strictly ascending. */
            std::vector<double> times;
            /** \brief Edge to take from times[i] on; -1 = none. */
            std::vector<long> edges;

            /** \brief The edge to take when departing at t, or -1. */
            long edgeAt(double t) const;
        };

        /** \brief A walk obtained by following the policy: nodes[i] is left at times[i] through edges[i], and the
            walk ends at a goal at times.back(). Empty when the goal cannot be reached. */
        struct TdspPath
        {
            /** \brief Visited nodes, the first is the start and the last a goal. */
            std::vector<std::size_t> nodes;
            /** \brief Time at each visited node (departure, then arrivals). */
            std::vector<double> times;
            /** \brief Edge indices taken, one fewer than nodes. */
            std::vector<std::size_t> edges;
        };

        /** \brief The best departure in a window: the exact minimum of T_s and the earliest time attaining it. */
        struct TdspDeparture
        {
            /** \brief Earliest departure attaining the minimum (the window's start if nothing is reachable). */
            double departure;
            /** \brief The minimum travel time; +infinity if the goal cannot be reached from any departure. */
            double travelTime;
        };

        /** \brief Algorithm 1 of the thesis: PF-based value iteration for the non-FIFO time-dependent shortest path
            problem without waiting. Starting from T = 0 at goals and +infinity elsewhere, it relaxes
            T_s(t) <- min over edges (s, s') of C_ss'(t) + T_s'(t + C_ss'(t)) until nothing changes. The iterates
            never increase and, because every edge takes at least min C > 0, reach the fixed point T* after
            finitely many iterations; convergence is detected by exact equality of the canonical functions. A node
            is relaxed only when a successor changed since its last relaxation, which changes the cost of an
            iteration but not its result.

            Two schedules reach the same T*. Schedule::Jacobi is algorithm 1 as written: iteration k + 1 reads only
            iteration k, so T^k is the least travel time over walks of at most k edges and the iteration count is
            the thesis's. Schedule::GaussSeidel (the default) sweeps the nodes nearest the goal first (by a static
            lower bound) and uses every new function at once, which needs fewer, cheaper iterations. */
        class PfTdspSolver
        {
        public:
            /** \brief Order of the relaxations within an iteration. */
            enum class Schedule
            {
                /** \brief Iteration k + 1 reads only iteration k (algorithm 1 as written). */
                Jacobi,
                /** \brief Nodes nearest the goal first, new functions used at once. */
                GaussSeidel
            };

            /** \brief How solve() ended. */
            enum class Status
            {
                /** \brief Not solved yet. */
                Unsolved,
                /** \brief The fixed point T* was reached. */
                Converged,
                /** \brief Stopped at the iteration cap. */
                IterationCap,
                /** \brief Stopped because the functions outgrew the breakpoint budget. */
                BreakpointCap,
                /** \brief Stopped because Options::stop asked for it. */
                Stopped
            };

            /** \brief Limits and schedule of solve(). */
            struct Options
            {
                /** \brief Iteration cap. */
                std::size_t maxIterations{100000};
                /** \brief Relaxation order. */
                Schedule schedule{Schedule::GaussSeidel};
                /** \brief Budget for the total number of pieces over all T_s (memory: about 32 bytes each). With
                    real-valued edge times the exact functions can grow combinatorially with the graph's diameter;
                    TimeDependentGraph::quantized() bounds them. */
                std::size_t maxBreakpoints{20000000};
                /** \brief Polled before every node relaxation (may be empty); when it returns true, solve() ends
                    with Status::Stopped and the functions are the upper bounds of an unfinished iteration. */
                std::function<bool()> stop;
            };

            /** \brief Solve on \a graph, which must outlive the solver. */
            explicit PfTdspSolver(const TimeDependentGraph &graph);

            /** \brief Iterate to the fixed point or a limit; returns converged(). Short of convergence the functions
                are upper bounds (with Jacobi and the iteration cap: over walks of at most maxIterations edges) and
                following the policy still reaches a goal within them. */
            bool solve(const Options &options);

            /** \brief solve() with default options but the given cap and schedule. */
            bool solve(std::size_t maxIterations = 100000, Schedule schedule = Schedule::GaussSeidel);

            /** \brief How the last solve() ended. */
            Status status() const { return status_; }

            /** \brief True if the last solve() reached the fixed point. */
            bool converged() const { return status_ == Status::Converged; }

            /** \brief Iterations (sweeps over the dirty nodes) performed; the last one found no change. */
            std::size_t iterations() const { return iterations_; }

            /** \brief Number of pieces of T_s. */
            std::size_t breakpoints(std::size_t node) const { return travel_[node].size(); }

            /** \brief Sum of breakpoints(s) over all nodes. */
            std::size_t totalBreakpoints() const { return totalBreakpoints_; }

            /** \brief T_s: travel time to the nearest goal for every departure time (0 at goals, from
                std::numeric_limits<double>::lowest() on). */
            const PiecewiseConstant &travelTime(std::size_t node) const { return travel_[node]; }

            /** \brief pi_s: the edge to take for every departure time. */
            const TdspPolicy &policy(std::size_t node) const { return policy_[node]; }

            /** \brief Follow the policy from \a node departing at \a t0 (loops allowed). */
            TdspPath path(std::size_t node, double t0) const;

            /** \brief Minimum of T_s over [earliest, latest] and the earliest departure attaining it. Throws
                std::invalid_argument if latest < earliest. */
            TdspDeparture bestDeparture(std::size_t node, double earliest, double latest) const;

            /** \brief The graph solved. */
            const TimeDependentGraph &graph() const { return graph_; }

        private:
            /** \brief Non-goal nodes by increasing static lower bound on the distance to a goal. */
            std::vector<std::size_t> sweepOrder() const;

            /** \brief Compute T_s^{k+1} and its labels from the current iterates into the scratch buffers. */
            void relaxNode(std::size_t node);

            const TimeDependentGraph &graph_;
            std::vector<PiecewiseConstant> travel_;
            std::vector<TdspPolicy> policy_;
            std::vector<std::vector<std::size_t>> predecessors_;
            std::vector<double> edgeMin_, travelMin_;  // smallest finite value of each edge and each T_s
            Status status_{Status::Unsolved};
            std::size_t iterations_{0};
            std::size_t totalBreakpoints_{0};

            // Scratch buffers reused across all nodes and iterations, so the inner loop does not allocate once
            // their capacities have grown.
            PiecewiseConstant relaxed_, acc_, tmp_;
            std::vector<int> accArg_, tmpArg_;
            std::vector<std::size_t> edgeOrder_;
            std::vector<PiecewiseConstant> next_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
