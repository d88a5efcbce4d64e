#ifndef OMPL_GLIDER_PLANNERS_TIME_EXPANDED_DIJKSTRA_
#define OMPL_GLIDER_PLANNERS_TIME_EXPANDED_DIJKSTRA_

#include <ompl/base/Planner.h>
#include <string>
#include "ompl_glider/planners/PlanSource.hpp"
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
            /** \brief Width (s) of the time buckets: in a time-varying flow a cell keeps one label, its earliest
                arrival, per bucket. */
            double timeStep{0.25};
            /** \brief Longest travel time searched (s). */
            double horizon{600.0};
            /** \brief Moves reach the cells (i + di, j + dj) with max(|di|, |dj|) <= this and coprime offsets: 1
                gives 8 headings, 2 gives 16, 3 gives 32. */
            int moveRadius{2};
            /** \brief After executing the lattice path, try one shot straight onto the goal from each waypoint and
                keep the earliest arrival (TimeExpandedDijkstra turns it on; off, the executed path is the lattice's,
                move for move). */
            bool shortcut{false};
        };

        /** \brief The answer of a time-expanded search, its executed plan and their counters. */
        struct TimeExpandedResult
        {
            /** \brief True if the search reached the goal within the horizon (the plan may still fail to). */
            bool reached{false};
            /** \brief The search's travel time (s): the sum of its moves' estimates (straight in the averaged
                current). */
            double travelTime{0.0};
            /** \brief The executed plan's travel time (s), re-integrated: plan.duration(). */
            double executedTime{0.0};
            /** \brief The lattice path executed closed loop: each move re-shot from the position the vessel actually
                reached, at the time it reached it, onto the next cell centre, and a final shot onto the goal. Solved
                when its end lies within the goal tolerance; the stat replay_miss_m is that end's distance from the
                goal. */
            Plan plan;
            /** \brief (cell, time bucket) labels settled. */
            std::size_t settled{0};
            /** \brief Moves executed by a shot. */
            std::size_t shots{0};
            /** \brief Moves whose shot failed, executed open loop instead, re-aimed by the search's model from where
                the vessel was (the next shot corrects the deviation). */
            std::size_t openLoopMoves{0};
            /** \brief 1 if a shot straight onto the goal from one of the executed waypoints arrived sooner and
                replaced the rest of the path (a current uniform in space is crossed fastest on one heading). */
            std::size_t shortcuts{0};
            /** \brief Wall time of the search alone (s). */
            double searchSeconds{0.0};
            /** \brief Wall time of search and execution (s). */
            double seconds{0.0};
            /** \brief Why it failed, when it did. */
            std::string failure;
        };

        /** \brief Time-optimal planning for an ASV on a time-expanded grid. Nodes are (lattice cell, time bucket); a
            move holds the heading that carries the vessel straight to a neighbouring cell in the current averaged
            along the move at its departure. Labels keep exact times; an arrival in a bucket that already holds an
            earlier one is dropped. The vessel keeps its speed through the water, as PFTDSP's does, so there is no
            waiting: a loiter is a move out and back, which the per-bucket labels of a time-varying flow represent.
            Dijkstra runs from the start to the first arrival within the goal tolerance, the last move going straight
            to the goal. Moves are checked against the problem's environment. A static flow needs one label per cell.
            The lattice path is then executed in the flow (see TimeExpandedResult::plan), so that the plan arrives and
            its executed time can be set against other planners'. The baseline the benchmark sets against PFTDSP. */
        TimeExpandedResult planTimeExpanded(const FlowGraphProblem &problem, double departure,
                                            const TimeExpandedSettings &settings,
                                            const StopRequest &stop = StopRequest());

        /** \brief planTimeExpanded as an OMPL planner on a RealVectorStateSpace of dimension 2 or 3 (ASV). Its
            settings start at 0 and are chosen at solve() from the scenario's scales (chooseTimeOptimalDefaults)
            unless set; te_* stats record what was used. A failure is the plan's failure reason, never thrown. */
        class TimeExpandedDijkstra : public ompl::base::Planner, public PlanSource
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
            /** \brief The last result's plan under the planner's name. */
            Plan lastPlan() const override;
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
