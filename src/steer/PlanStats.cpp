#include "ompl_glider/steer/PlanStats.hpp"

#include <iterator>
#include <stdexcept>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using S = PlanStat;

            constexpr PlanStatInfo table[]{
                {S::SolveTime, "solve_time_s", "s", "wall time of the whole solve"},
                {S::TimeLimit, "time_limit_s", "s", "the time limit the planner was given"},
                {S::Shots, "shots", "count", "trajectories the planner integrated"},
                {S::Threads, "threads", "count", "worker threads of the search"},
                {S::Interrupted, "interrupted", "flag", "1 if the termination condition stopped the search"},
                {S::Samples, "samples", "count", "TrimFMT: states sampled over all batches"},
                {S::Positions, "positions", "count", "TrimFMT: distinct positions in the roadmap"},
                {S::Batches, "batches", "count", "TrimFMT: sampling batches run"},
                {S::Iterations, "iterations", "count", "TrimFMT: nodes expanded by the marching search"},
                {S::CandidatePairs, "candidate_pairs", "count", "TrimFMT: node pairs within reach of each other"},
                {S::Pruned, "pruned", "count", "TrimFMT: pairs left out because no trim covers them (reach)"},
                {S::ShotsFeasible, "shots_feasible", "count", "TrimFMT: shots that landed within tolerance"},
                {S::CacheHits, "cache_hits", "count", "TrimFMT: shots served from the cache"},
                {S::CollisionChecks, "collision_checks", "count", "TrimFMT: legs checked against the environment"},
                {S::Collisions, "collisions", "count", "TrimFMT: legs the environment blocked"},
                {S::TimeAware, "time_aware", "flag",
                 "1 if the planner shot in the time-varying flow, 0 if in a frozen snapshot of it"},
                {S::RetimeFailures, "retime_failures", "count",
                 "TrimFMT: legs that did not land again when re-timed in the time-varying flow"},
                {S::EnergyLowerBound, "energy_lower_bound_J", "J", "TrimFMT: a lower bound on any plan's energy"},
                {S::DurationLowerBound, "duration_lower_bound_s", "s",
                 "TrimFMT: a lower bound on any plan's duration from the currents near the route"},
                {S::FirstSolutionTime, "first_solution_time_s", "s",
                 "TrimFMT: when the first plan reaching the goal was found"},
                {S::ChosenTimeStep, "chosen_time_step_s", "s",
                 "TrimFMT: time step of the time-aware shot cache (0 when not time-aware)"},
                {S::ChosenEconomicalGlide, "chosen_economical_glide_deg", "deg",
                 "TrimFMT: the economical glide angle the defaults came from"},
                {S::ChosenSpacing, "chosen_spacing_m", "m", "TrimFMT: spacing of the first batch's positions"},
                {S::ChosenDepthLevels, "chosen_depth_levels", "count", "TrimFMT: depth levels sampled"},
                {S::ChosenMaxEdgeDuration, "chosen_max_edge_duration_s", "s", "TrimFMT: longest shot"},
                {S::ChosenFirstBatch, "chosen_first_batch", "count", "TrimFMT: positions in the first batch"},
                {S::ChosenBatchPositions, "chosen_batch_positions", "count",
                 "TrimFMT: positions added by each later batch"},
                {S::ChosenReach, "chosen_reach_m", "m", "TrimFMT: horizontal reach of the longest shot"},
                {S::ChosenCorridorWidth, "chosen_corridor_width_m", "m",
                 "TrimFMT: width of the corridor sampled along the route (0 for the whole box)"},
                {S::TimePrice, "time_price_w", "W", "the time price of a deadline plan"},
                {S::FrozenFlowTime, "frozen_flow_time_s", "s", "the time at which the flow was frozen for planning"},
                {S::ReplayGoalDistance, "replay_goal_distance_m", "m",
                 "distance from the open-loop replay's end to the goal"},
                {S::ReplayGrounded, "replay_grounded", "flag", "1 if the open-loop replay ran aground"},
                {S::ReplayGroundedAt, "replay_grounded_at_s", "s", "when the open-loop replay first ran aground"},
                {S::ReplayMiss, "replay_miss_m", "m",
                 "TimeExpandedDijkstra: distance from the executed path's end to the goal"},
                {S::TLambda, "t_lambda_s", "s", "PF-TDSP: discrete travel time T_Lambda"},
                {S::TSigma, "t_sigma_s", "s", "PF-TDSP: travel time of the synthesised path T_sigma"},
                {S::TLambdaRoundingBound, "t_lambda_rounding_bound_s", "s",
                 "PF-TDSP: how much shorter T_Lambda can be with exact edge times"},
                {S::TdspIterations, "tdsp_iterations", "count", "PF-TDSP: iterations of the discrete solver"},
                {S::TdspBreakpoints, "tdsp_breakpoints", "count",
                 "PF-TDSP: breakpoints of the discrete solution's functions"},
                {S::TdspSolveTime, "tdsp_solve_time_s", "s", "PF-TDSP: wall time of the discrete solve"},
                {S::BestDeparture, "best_departure_s", "s", "PF-TDSP: best departure in the departure window"},
                {S::BuildTime, "build_time_s", "s", "PF-TDSP: wall time of the graph build"},
                {S::GraphNodes, "graph_nodes", "count", "flow graph: nodes"},
                {S::GraphEdges, "graph_edges", "count", "flow graph: edges"},
                {S::GraphPartitions, "graph_partitions", "count", "flow graph: departure-time partitions"},
                {S::GraphPartitionsEvaluated, "graph_partitions_evaluated", "count",
                 "flow graph: partitions evaluated before the build settled"},
                {S::GraphPartitionCost, "graph_partition_time_s", "s",
                 "flow graph: wall time one departure partition was expected to take, from a timed sample of its "
                 "tasks"},
                {S::GraphBuildBudget, "graph_build_budget_time_s", "s",
                 "flow graph: the share of the time limit its build was fitted to"},
                {S::GraphPieces, "graph_pieces", "count",
                 "flow graph: pieces of the edge travel-time functions after merging"},
                {S::GraphMergeTolerance, "graph_merge_tolerance_s", "s",
                 "flow graph: tolerance within which neighbouring pieces merge"},
                {S::GraphTimeResolution, "graph_time_resolution_s", "s",
                 "flow graph: the time lattice edge times are rounded up to"},
                {S::GraphIntegrations, "graph_integrations", "count",
                 "flow graph: trajectories integrated to build it"},
                {S::GraphHorizon, "graph_horizon_s", "s", "flow graph: departure horizon"},
                {S::GraphMaxEdgeDuration, "graph_max_edge_duration_s", "s", "flow graph: longest edge"},
                {S::GraphShotTolerance, "graph_shot_tolerance_m", "m", "flow graph: landing tolerance of its shots"},
                {S::GraphCellsX, "graph_cells_x", "count", "grid graph: cells in x"},
                {S::GraphCellsY, "graph_cells_y", "count", "grid graph: cells in y"},
                {S::PrmRadius, "prm_radius_m", "m", "PRM graph: connection radius"},
                {S::SynthesisTime, "synthesis_time_s", "s", "synthesis: wall time"},
                {S::SynthesisIntegrations, "synthesis_integrations", "count",
                 "synthesis: control propagations and shots integrated"},
                {S::SynthesisStages, "synthesis_stages", "count", "synthesis: stages completed"},
                {S::Branches, "branches", "count", "synthesis: branches kept per stage"},
                {S::RrtSamples, "rrt_samples", "count", "HierarchicalRRT: RRT samples per stage"},
                {S::RrtEdgeDuration, "rrt_edge_duration_s", "s", "HierarchicalRRT: longest RRT edge"},
                {S::RrtReached, "rrt_reached", "flag", "HierarchicalRRT: 1 if the RRT reached the goal"},
                {S::BranchingWon, "branching_won", "flag",
                 "HierarchicalRRT: 1 if the policy's branching gave the plan instead of the RRT"},
                {S::ShortcutGain, "shortcut_gain_s", "s", "ASV: time saved by the straight shot to the goal"},
                {S::TeSettled, "te_settled", "count", "TimeExpandedDijkstra: labels settled"},
                {S::TeCellsX, "te_cells_x", "count", "TimeExpandedDijkstra: lattice cells in x"},
                {S::TeCellsY, "te_cells_y", "count", "TimeExpandedDijkstra: lattice cells in y"},
                {S::TeTimeStep, "te_time_step_s", "s", "TimeExpandedDijkstra: time bucket"},
                {S::TeMoveRadius, "te_move_radius", "count", "TimeExpandedDijkstra: move radius in cells"},
                {S::TeHorizon, "te_horizon_s", "s", "TimeExpandedDijkstra: horizon"},
                {S::TeSearchTime, "te_search_time_s", "s", "TimeExpandedDijkstra: wall time of the search"},
                {S::TeTravelTime, "te_travel_time_s", "s",
                 "TimeExpandedDijkstra: the search's estimate of the travel time"},
                {S::TeExecutedTime, "te_executed_time_s", "s",
                 "TimeExpandedDijkstra: travel time of the executed path"},
                {S::TeShots, "te_shots", "count", "TimeExpandedDijkstra: moves shot in execution"},
                {S::TeOpenLoopMoves, "te_open_loop_moves", "count", "TimeExpandedDijkstra: moves executed open loop"},
                {S::TeShortcuts, "te_shortcuts", "count", "TimeExpandedDijkstra: moves shortcut in execution"}};

            constexpr std::size_t indexOf(PlanStat stat)
            {
                return static_cast<std::size_t>(stat);
            }

            constexpr bool tableInOrder()
            {
                if (std::size(table) != planStatCount)
                    return false;
                for (std::size_t i = 0; i < std::size(table); ++i)
                    if (indexOf(table[i].stat) != i)
                        return false;
                return true;
            }
            // planStatInfo indexes the table by PlanStat.
            static_assert(tableInOrder(), "the statistics table must list every PlanStat once, in order");
        }  // namespace

        const std::vector<PlanStatInfo> &planStats()
        {
            static const std::vector<PlanStatInfo> rows(std::begin(table), std::end(table));
            return rows;
        }

        const PlanStatInfo &planStatInfo(PlanStat stat)
        {
            return planStats()[indexOf(stat)];
        }

        std::string planStatName(PlanStat stat)
        {
            return planStatInfo(stat).name;
        }

        std::optional<PlanStat> planStatNamed(const std::string &name)
        {
            for (const PlanStatInfo &info : planStats())
                if (name == info.name)
                    return info.stat;
            return std::nullopt;
        }

        PlanStats::PlanStats(std::initializer_list<Entry> entries)
        {
            for (const auto &[stat, value] : entries)
                set(stat, value);
        }

        void PlanStats::set(PlanStat stat, double value)
        {
            values_[indexOf(stat)] = value;
        }

        bool PlanStats::has(PlanStat stat) const
        {
            return values_[indexOf(stat)].has_value();
        }

        double PlanStats::get(PlanStat stat) const
        {
            const auto &value = values_[indexOf(stat)];
            if (!value)
                throw std::out_of_range("plan statistic '" + planStatName(stat) + "' is not set");
            return *value;
        }

        double PlanStats::get(PlanStat stat, double fallback) const
        {
            return values_[indexOf(stat)].value_or(fallback);
        }

        void PlanStats::erase(PlanStat stat)
        {
            values_[indexOf(stat)].reset();
        }

        void PlanStats::clear()
        {
            values_.fill(std::nullopt);
        }

        void PlanStats::update(const PlanStats &other)
        {
            for (std::size_t i = 0; i < planStatCount; ++i)
                if (other.values_[i])
                    values_[i] = other.values_[i];
        }

        void PlanStats::addMissing(const PlanStats &other)
        {
            for (std::size_t i = 0; i < planStatCount; ++i)
                if (!values_[i])
                    values_[i] = other.values_[i];
        }

        bool PlanStats::empty() const
        {
            for (const auto &value : values_)
                if (value)
                    return false;
            return true;
        }

        std::vector<PlanStats::Entry> PlanStats::entries() const
        {
            std::vector<Entry> out;
            for (std::size_t i = 0; i < planStatCount; ++i)
                if (values_[i])
                    out.emplace_back(static_cast<PlanStat>(i), *values_[i]);
            return out;
        }

        bool PlanStats::operator==(const PlanStats &other) const
        {
            return values_ == other.values_;
        }
    }  // namespace glider
}  // namespace ompl
