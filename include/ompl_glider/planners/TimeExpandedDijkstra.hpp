#ifndef OMPL_GLIDER_PLANNERS_TIME_EXPANDED_DIJKSTRA_
#define OMPL_GLIDER_PLANNERS_TIME_EXPANDED_DIJKSTRA_

#include <ompl/base/Planner.h>
#include <string>
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Settings of the time-expanded grid. */
        struct TimeExpandedSettings
        {
            /** \brief Lattice columns (cell centres along x). */
            int cellsX{90};
            /** \brief Lattice rows (cell centres along y). */
            int cellsY{30};
            /** \brief Time step (s): arrivals are rounded up to it. */
            double timeStep{0.25};
            /** \brief Longest travel time searched (s). */
            double horizon{600.0};
            /** \brief Moves reach the cells (i + di, j + dj) with max(|di|, |dj|) <= this and coprime offsets: 1
                gives 8 headings, 2 gives 16, 3 gives 32. */
            int moveRadius{2};
        };

        /** \brief The answer of a time-expanded search with its counters. */
        struct TimeExpandedResult
        {
            /** \brief True if the goal was reached within the horizon. */
            bool reached{false};
            /** \brief The search's travel time (s): arrival labels rounded up to the time step. */
            double travelTime{0.0};
            /** \brief The headings held for each move's travel time, executed open loop from the start (waits
                included), as a plan; the stat replay_miss_m is its end's distance from the goal. */
            Plan plan;
            /** \brief (cell, time step) nodes settled. */
            std::size_t settled{0};
            /** \brief Wall time (s). */
            double seconds{0.0};
            /** \brief Why it failed, when it did. */
            std::string failure;
        };

        /** \brief Time-optimal planning for an ASV on a time-expanded grid: nodes are (lattice cell, time step),
            a move holds the heading that carries the vessel straight to a neighbouring cell in the current
            averaged along the move at its departure, its arrival rounded up to the next step; a wait (station
            keeping, where the vessel can stem the current) advances one step. Dijkstra (a bucket queue, costs are
            whole steps) from the start to the first arrival within the goal tolerance, the last move going
            straight to the goal. Moves are checked against the problem's environment. A static flow needs one label
            per cell. The baseline the benchmark sets against PFTDSP. */
        TimeExpandedResult planTimeExpanded(const FlowGraphProblem &problem, double departure,
                                            const TimeExpandedSettings &settings,
                                            const StopRequest &stop = StopRequest());

        /** \brief planTimeExpanded as an OMPL planner on a RealVectorStateSpace of dimension 2 or 3 (ASV). */
        class TimeExpandedDijkstra : public ompl::base::Planner
        {
        public:
            /** \brief Build for an ASV space, a flow, an environment (may be null) and the vessel's speed (m/s). */
            TimeExpandedDijkstra(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow,
                                 EnvironmentPtr environment, double speed);

            /** \brief Search; honours \a ptc. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget the plan. */
            void clear() override;
            /** \brief The last result. */
            const TimeExpandedResult &result() const { return result_; }
            /** \brief The settings (the declared parameters write into them). */
            TimeExpandedSettings &settings() { return settings_; }
            /** \brief Departure time t0 (s). */
            void setDeparture(double t) { departure_ = t; }

        private:
            FlowFieldPtr flow_;
            EnvironmentPtr environment_;
            double speed_;
            TimeExpandedSettings settings_;
            double departure_{0.0};
            TimeExpandedResult result_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
