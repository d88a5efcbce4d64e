#ifndef OMPL_GLIDER_TDSP_DOT_SOLVER_
#define OMPL_GLIDER_TDSP_DOT_SOLVER_

#include <cstddef>
#include <cstdint>
#include <vector>
#include "ompl_glider/tdsp/PiecewiseConstant.hpp"
#include "ompl_glider/tdsp/TimeDependentGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Chabini's decreasing order of time (DOT) algorithm for all-to-goal, all-departure-time shortest
            paths on the time-expanded graph of a discrete-time non-FIFO network, without waiting: the baseline for
            PfTdspSolver.

            Time is the lattice k * step. Edge travel times are sampled at lattice departures and rounded up to a
            whole number of steps (exact when breakpoints and values lie on the lattice, the "resolution that gives
            the same answers"). From the last lattice point at or after the graph's last breakpoint every edge is
            constant, so that tail is a static graph solved by Dijkstra; the table is then filled for k decreasing,
            each entry reading only later entries. Cost O(K |E|) time and O(K |S|) memory for K lattice steps. */
        class DotSolver
        {
        public:
            /** \brief Prepare for \a graph (which must outlive the solver) at resolution \a step > 0. Throws
                std::invalid_argument for a bad step or a lattice of more than 2^31 steps. */
            DotSolver(const TimeDependentGraph &graph, double step);

            /** \brief Fill the table. */
            void solve();

            /** \brief The lattice step. */
            double step() const { return step_; }

            /** \brief Number of lattice steps held in the table. */
            std::size_t steps() const { return static_cast<std::size_t>(end_ - begin_); }

            /** \brief Travel time (in seconds) departing \a node at lattice index k; +infinity if unreachable. */
            double travelTime(std::size_t node, long k) const;

            /** \brief The table of \a node as a left-closed piecewise-constant function: constant on every
                [k step, (k + 1) step), the static tail value from the end of the table on. */
            PiecewiseConstant travelTimeFunction(std::size_t node) const;

        private:
            static constexpr std::int32_t unreachable_ = INT32_MAX;

            const TimeDependentGraph &graph_;
            double step_;
            long begin_{0}, end_{0};
            std::vector<std::int32_t> table_;  // (k - begin_) * |S| + s, in steps
            std::vector<std::int32_t> tail_;   // static distances (steps) from end_ on
        };
    }  // namespace glider
}  // namespace ompl

#endif
