#ifndef OMPL_GLIDER_STEER_PLAN_STATS_
#define OMPL_GLIDER_STEER_PLAN_STATS_

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl
{
    namespace glider
    {
        /** \brief Every statistic a planner reports with its plan. planStatInfo() gives each its name in result.json
            (the enumerator's name in snake_case, with its unit), its unit and what it counts; docs/result-json.md
            lists them in this order (tests/test_result_json.cpp checks it). */
        enum class PlanStat
        {
            /** \brief Wall time of the whole solve (s). */
            SolveTime,
            /** \brief The time limit the planner was given (s). */
            TimeLimit,
            /** \brief Trajectories the planner integrated. */
            Shots,
            /** \brief Worker threads of the search. */
            Threads,
            /** \brief 1 if the termination condition stopped the search. */
            Interrupted,
            /** \brief TrimFMT: states sampled over all batches. */
            Samples,
            /** \brief TrimFMT: distinct positions in the roadmap. */
            Positions,
            /** \brief TrimFMT: sampling batches run. */
            Batches,
            /** \brief TrimFMT: nodes expanded by the marching search. */
            Iterations,
            /** \brief TrimFMT: node pairs within reach of each other. */
            CandidatePairs,
            /** \brief TrimFMT: pairs left out because no trim can cover them (reach). */
            Pruned,
            /** \brief TrimFMT: shots that landed within tolerance. */
            ShotsFeasible,
            /** \brief TrimFMT: shots served from the cache. */
            CacheHits,
            /** \brief TrimFMT: legs checked against the environment. */
            CollisionChecks,
            /** \brief TrimFMT: legs the environment blocked. */
            Collisions,
            /** \brief 1 if the planner shot in the time-varying flow, 0 if in a frozen snapshot. */
            TimeAware,
            /** \brief TrimFMT: legs that did not land again when re-timed in the time-varying flow. */
            RetimeFailures,
            /** \brief TrimFMT: a lower bound on any plan's energy (J). */
            EnergyLowerBound,
            /** \brief TrimFMT: a lower bound on any plan's duration from the currents near the route (s), whose
                hotel load the energy bound includes. */
            DurationLowerBound,
            /** \brief TrimFMT: when the first plan reaching the goal was found (s). */
            FirstSolutionTime,
            /** \brief TrimFMT: time step of the time-aware shot cache (s), 0 when not time-aware. */
            ChosenTimeStep,
            /** \brief TrimFMT: the economical glide angle the defaults came from (deg). */
            ChosenEconomicalGlide,
            /** \brief TrimFMT: spacing of the first batch's positions (m). */
            ChosenSpacing,
            /** \brief TrimFMT: depth levels sampled. */
            ChosenDepthLevels,
            /** \brief TrimFMT: longest shot (s). */
            ChosenMaxEdgeDuration,
            /** \brief TrimFMT: positions in the first batch. */
            ChosenFirstBatch,
            /** \brief TrimFMT: positions added by each later batch. */
            ChosenBatchPositions,
            /** \brief TrimFMT: horizontal reach of the longest shot (m). */
            ChosenReach,
            /** \brief TrimFMT: width of the corridor sampled along the route (m), 0 for the whole box. */
            ChosenCorridorWidth,
            /** \brief The time price of a deadline plan (W). */
            TimePrice,
            /** \brief The time at which the flow was frozen for planning (s). */
            FrozenFlowTime,
            /** \brief Distance from the open-loop replay's end to the goal (m). */
            ReplayGoalDistance,
            /** \brief 1 if the open-loop replay ran aground. */
            ReplayGrounded,
            /** \brief When the open-loop replay first ran aground (s). */
            ReplayGroundedAt,
            /** \brief TimeExpandedDijkstra: distance from the executed path's end to the goal (m). */
            ReplayMiss,
            /** \brief PF-TDSP: discrete travel time T_Lambda (s). */
            TLambda,
            /** \brief PF-TDSP: travel time of the synthesised path T_sigma (s). */
            TSigma,
            /** \brief PF-TDSP: how much shorter T_Lambda can be with exact edge times (s). */
            TLambdaRoundingBound,
            /** \brief PF-TDSP: iterations of the discrete solver. */
            TdspIterations,
            /** \brief PF-TDSP: breakpoints of the discrete solution's functions. */
            TdspBreakpoints,
            /** \brief PF-TDSP: wall time of the discrete solve (s). */
            TdspSolveTime,
            /** \brief PF-TDSP: best departure in the departure window (s). */
            BestDeparture,
            /** \brief PF-TDSP: wall time of the graph build (s). */
            BuildTime,
            /** \brief Flow graph: nodes. */
            GraphNodes,
            /** \brief Flow graph: edges. */
            GraphEdges,
            /** \brief Flow graph: departure-time partitions. */
            GraphPartitions,
            /** \brief Flow graph: partitions evaluated before the build settled. */
            GraphPartitionsEvaluated,
            /** \brief Flow graph: wall time one departure partition was expected to take, from a timed sample of
                its tasks (s). */
            GraphPartitionCost,
            /** \brief Flow graph: the share of the time limit its build was fitted to (s). */
            GraphBuildBudget,
            /** \brief Flow graph: pieces of the edge travel-time functions after merging. */
            GraphPieces,
            /** \brief Flow graph: tolerance within which neighbouring pieces merge (s). */
            GraphMergeTolerance,
            /** \brief Flow graph: the time lattice edge times are rounded up to (s). */
            GraphTimeResolution,
            /** \brief Flow graph: trajectories integrated to build it. */
            GraphIntegrations,
            /** \brief Flow graph: departure horizon (s). */
            GraphHorizon,
            /** \brief Flow graph: longest edge (s). */
            GraphMaxEdgeDuration,
            /** \brief Flow graph: landing tolerance of its shots (m). */
            GraphShotTolerance,
            /** \brief Grid graph: cells in x. */
            GraphCellsX,
            /** \brief Grid graph: cells in y. */
            GraphCellsY,
            /** \brief PRM graph: connection radius (m). */
            PrmRadius,
            /** \brief Synthesis: wall time (s). */
            SynthesisTime,
            /** \brief Synthesis: control propagations and shots integrated. */
            SynthesisIntegrations,
            /** \brief Synthesis: stages completed. */
            SynthesisStages,
            /** \brief Synthesis: branches kept per stage. */
            Branches,
            /** \brief HierarchicalRRT: RRT samples per stage. */
            RrtSamples,
            /** \brief HierarchicalRRT: longest RRT edge (s). */
            RrtEdgeDuration,
            /** \brief HierarchicalRRT: 1 if the RRT reached the goal. */
            RrtReached,
            /** \brief HierarchicalRRT: 1 if the policy's branching gave the plan instead of the RRT. */
            BranchingWon,
            /** \brief ASV: time saved by the straight shot to the goal (s). */
            ShortcutGain,
            /** \brief TimeExpandedDijkstra: labels settled. */
            TeSettled,
            /** \brief TimeExpandedDijkstra: lattice cells in x. */
            TeCellsX,
            /** \brief TimeExpandedDijkstra: lattice cells in y. */
            TeCellsY,
            /** \brief TimeExpandedDijkstra: time bucket (s). */
            TeTimeStep,
            /** \brief TimeExpandedDijkstra: move radius (cells). */
            TeMoveRadius,
            /** \brief TimeExpandedDijkstra: horizon (s). */
            TeHorizon,
            /** \brief TimeExpandedDijkstra: wall time of the search (s). */
            TeSearchTime,
            /** \brief TimeExpandedDijkstra: the search's estimate of the travel time (s). */
            TeTravelTime,
            /** \brief TimeExpandedDijkstra: travel time of the executed path (s). */
            TeExecutedTime,
            /** \brief TimeExpandedDijkstra: moves shot in execution. */
            TeShots,
            /** \brief TimeExpandedDijkstra: moves executed open loop. */
            TeOpenLoopMoves,
            /** \brief TimeExpandedDijkstra: moves shortcut in execution. */
            TeShortcuts
        };

        /** \brief The number of PlanStat values. */
        constexpr std::size_t planStatCount = static_cast<std::size_t>(PlanStat::TeShortcuts) + 1;

        /** \brief What a statistic is called in result.json, its unit and what it measures. */
        struct PlanStatInfo
        {
            /** \brief The statistic. */
            PlanStat stat;
            /** \brief Key in result.json's "stats" object. */
            const char *name;
            /** \brief SI unit ("s", "m", "J", "W"), "deg", "count" or "flag" (0 or 1). */
            const char *unit;
            /** \brief One line on what it measures. */
            const char *description;
        };

        /** \brief Every statistic, in the order of PlanStat. */
        const std::vector<PlanStatInfo> &planStats();

        /** \brief The row of \a stat. */
        const PlanStatInfo &planStatInfo(PlanStat stat);

        /** \brief The result.json name of \a stat. */
        std::string planStatName(PlanStat stat);

        /** \brief The statistic called \a name in result.json, if any. */
        std::optional<PlanStat> planStatNamed(const std::string &name);

        /** \brief The statistics of one plan: a value or nothing for each PlanStat, visited in PlanStat order. */
        class PlanStats
        {
        public:
            /** \brief One present statistic. */
            using Entry = std::pair<PlanStat, double>;

            /** \brief No statistics. */
            PlanStats() = default;
            /** \brief The statistics \a entries (a later entry of the same statistic wins). */
            PlanStats(std::initializer_list<Entry> entries);

            /** \brief Set \a stat to \a value. */
            void set(PlanStat stat, double value);
            /** \brief True if \a stat is set. */
            bool has(PlanStat stat) const;
            /** \brief The value of \a stat; throws std::out_of_range naming it when it is not set. */
            double get(PlanStat stat) const;
            /** \brief The value of \a stat, or \a fallback when it is not set. */
            double get(PlanStat stat, double fallback) const;
            /** \brief Unset \a stat. */
            void erase(PlanStat stat);
            /** \brief Unset every statistic. */
            void clear();
            /** \brief Set every statistic \a other has, overwriting. */
            void update(const PlanStats &other);
            /** \brief Set the statistics \a other has and this has not. */
            void addMissing(const PlanStats &other);
            /** \brief True if none is set. */
            bool empty() const;
            /** \brief The set statistics, in PlanStat order. */
            std::vector<Entry> entries() const;
            /** \brief True if both set the same statistics to the same values. */
            bool operator==(const PlanStats &other) const;
            /** \brief Negation of ==. */
            bool operator!=(const PlanStats &other) const { return !(*this == other); }

        private:
            std::array<std::optional<double>, planStatCount> values_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
