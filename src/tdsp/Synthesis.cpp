#include "ompl_glider/tdsp/Synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/tdsp/TimeDependentGraph.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            TimeDependentGraph toTimeDependentGraph(const FlowGraph &graph)
            {
                TimeDependentGraph tdg;
                for (const auto &node : graph.nodes())
                    tdg.addNode(node.name);
                for (const auto &edge : graph.edges())
                {
                    std::vector<double> values;
                    values.reserve(edge.travelTime.values.size());
                    for (const auto &value : edge.travelTime.values)
                        values.push_back(value ? *value : PiecewiseConstant::infinity);
                    tdg.addEdge(static_cast<std::size_t>(edge.from), static_cast<std::size_t>(edge.to),
                                PiecewiseConstant(edge.travelTime.times, std::move(values)));
                }
                tdg.addGoal(static_cast<std::size_t>(graph.goalNode()));
                return tdg;
            }
        }  // namespace

        FlowVehicleState stateAfter(const FlowLeg &leg, bool diving)
        {
            return {leg.trajectory.back().p, leg.startTime + leg.duration, diving};
        }

        namespace
        {
            /** The policy solved once, with the fields every departure's solution shares. */
            struct SolvedPolicy
            {
                DiscreteSolution shared;
                std::optional<PfTdspSolver> solver;
            };

            SolvedPolicy solvePolicy(const TimeDependentGraph &tdg, const StopRequest &stop)
            {
                SolvedPolicy policy;
                if (stop && stop())
                {
                    policy.shared.stopped = true;
                    return policy;
                }
                PfTdspSolver &solver = policy.solver.emplace(tdg);
                PfTdspSolver::Options options;
                options.stop = stop;
                solver.solve(options);
                DiscreteSolution &shared = policy.shared;
                shared.converged = solver.converged();
                if (solver.status() == PfTdspSolver::Status::Stopped)
                {
                    shared.stopped = true;
                    return policy;
                }
                shared.iterations = solver.iterations();
                shared.breakpoints = solver.totalBreakpoints();
                for (std::size_t node = 0; node < tdg.numNodes(); ++node)
                {
                    const auto &travel = solver.travelTime(node);
                    EdgeProfile profile;
                    profile.times = travel.times();
                    for (double value : travel.values())
                        profile.values.push_back(std::isfinite(value) ? std::optional<double>(value) : std::nullopt);
                    shared.travelTimes.push_back(std::move(profile));
                }
                return policy;
            }

            /** Follow the solved policy from the start at \a solution.departure. */
            void follow(const PfTdspSolver &solver, const FlowGraph &graph, DiscreteSolution &solution)
            {
                const TdspPath path = solver.path(static_cast<std::size_t>(graph.startNode()), solution.departure);
                if (path.nodes.empty())
                    return;
                solution.reachable = true;
                for (std::size_t k = 0; k < path.nodes.size(); ++k)
                {
                    solution.nodes.push_back(static_cast<int>(path.nodes[k]));
                    solution.times.push_back(path.times[k]);
                }
                solution.travelTime = solution.times.back() - solution.times.front();
            }
        }  // namespace

        const char *synthesisModeName(SynthesisMode mode)
        {
            return mode == SynthesisMode::Schedule ? "schedule" : "policy";
        }

        std::optional<SynthesisMode> synthesisModeFromName(const std::string &name)
        {
            if (name == "policy")
                return SynthesisMode::Policy;
            if (name == "schedule")
                return SynthesisMode::Schedule;
            return std::nullopt;
        }

        DiscreteSolution solveDiscrete(const FlowGraph &graph, double departure,
                                       const std::optional<std::pair<double, double>> &window, const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            const TimeDependentGraph tdg = toTimeDependentGraph(graph);
            SolvedPolicy policy = solvePolicy(tdg, stop);
            DiscreteSolution solution = std::move(policy.shared);
            solution.departure = departure;
            if (!solution.stopped)
            {
                if (window)
                    solution.departure =
                        policy.solver
                            ->bestDeparture(static_cast<std::size_t>(graph.startNode()), window->first, window->second)
                            .departure;
                follow(*policy.solver, graph, solution);
            }
            if (policy.solver)
                solution.solveSeconds = secondsSince(begin);
            return solution;
        }

        std::vector<DiscreteSolution> solveDiscreteAt(const FlowGraph &graph, const std::vector<double> &departures,
                                                      const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            const TimeDependentGraph tdg = toTimeDependentGraph(graph);
            SolvedPolicy policy = solvePolicy(tdg, stop);
            policy.shared.solveSeconds = policy.solver ? secondsSince(begin) : 0.0;
            std::vector<DiscreteSolution> solutions;
            for (double departure : departures)
            {
                DiscreteSolution solution = policy.shared;
                solution.departure = departure;
                if (!solution.stopped)
                    follow(*policy.solver, graph, solution);
                solutions.push_back(std::move(solution));
            }
            return solutions;
        }

        long lineStretch(const FlowGraphNode &node, const Eigen::Vector3d &p, long stretches)
        {
            if (!node.hasLine || stretches < 1)
                return 0;
            const Eigen::Vector2d along = node.lineB - node.lineA;
            const double u = (p.head<2>() - node.lineA).dot(along) / along.squaredNorm();
            return std::clamp(static_cast<long>(std::floor(u * static_cast<double>(stretches))), 0L, stretches - 1);
        }

        std::optional<double> profileAt(const EdgeProfile &profile, double t)
        {
            const auto it = std::upper_bound(profile.times.begin(), profile.times.end(), t);
            if (it == profile.times.begin())
                return std::nullopt;
            return profile.values[static_cast<std::size_t>(it - profile.times.begin()) - 1];
        }

        double shortcutToGoal(const FlowGraph &graph, SynthesisBranch &branch, const EnvironmentPtr &environment,
                              const StopRequest &stop)
        {
            if (graph.problem().vehicle.isGlider() || branch.legs.empty())
                return 0.0;
            const double arrival = branch.state.t;
            std::optional<std::pair<std::size_t, FlowLeg>> best;
            const auto &problem = graph.problem();
            auto end = [&] { return best ? best->second.startTime + best->second.duration : arrival; };
            auto offer = [&](std::size_t k, const std::optional<FlowLeg> &leg)
            {
                if (!leg || !graph.atGoal(leg->trajectory.back().p) || !(leg->startTime + leg->duration < end()))
                    return;
                if (environment)
                {
                    std::vector<Eigen::Vector3d> polyline;
                    for (const auto &sample : leg->trajectory)
                        polyline.push_back(sample.p);
                    if (!environment->isPathValid(polyline))
                        return;
                }
                best = std::make_pair(k, *leg);
            };
            for (std::size_t k = 0; k < branch.legs.size() && !(stop && stop()); ++k)
            {
                const FlowVehicleState from{branch.legs[k].trajectory.front().p, branch.legs[k].startTime, true};
                const auto centre = graph.shootFar(from, problem.goal, end() - from.t);
                if (!centre)
                    continue;
                offer(k, centre);
                const Eigen::Vector3d water = AsvModel(problem.vehicle.asvSpeed).waterVelocity(centre->trim.heading);
                offer(k, graph.shootFar(from,
                                        nearSideOfGoal(from.p, centre->trajectory.back().p, water, centre->duration,
                                                       problem.goal, problem.goalTolerance),
                                        end() - from.t));
            }
            if (!best)
                return 0.0;
            branch.legs.resize(best->first);
            branch.legs.push_back(best->second);
            branch.state = stateAfter(best->second, true);
            return arrival - branch.state.t;
        }

        Plan assembleFlowPlan(const FlowGraph &graph, const DiscreteSolution &discrete, const SynthesisBranch &branch,
                              bool reached, const std::string &plannerName)
        {
            const auto &vehicle = graph.problem().vehicle;
            Plan plan;
            plan.planner = plannerName;
            plan.objective = ObjectiveKind::Time;
            plan.vehicle = vehicle.kind;
            plan.departureTime = discrete.departure;
            plan.solved = reached;
            plan.approximate = !reached && !branch.legs.empty();
            const EnergyModel energy(vehicle.glider, vehicle.energy);
            PlanWaypoint first;
            first.t = discrete.departure;
            first.state.position = graph.problem().start;
            if (!branch.legs.empty())
                first.state.attitude = branch.legs.front().trim;
            plan.waypoints.push_back(first);
            for (const auto &leg : branch.legs)
            {
                PlanSegment segment;
                segment.startTime = leg.startTime;
                segment.duration = leg.duration;
                segment.from = leg.trajectory.front().p;
                segment.to = leg.trajectory.back().p;
                segment.trim = leg.trim;
                // The vehicle holds the trim into the next node, so a change is paid where the next leg starts.
                PlanWaypoint waypoint;
                waypoint.t = leg.startTime + leg.duration;
                waypoint.state.position = segment.to;
                waypoint.state.attitude = leg.trim;
                const auto &previous = plan.waypoints.back();
                if (vehicle.isGlider())
                    plan.energy += energy.edge(previous.state.attitude, leg.trim, waypoint.state.attitude,
                                               previous.state.position.z(), segment.to.z(), leg.duration);
                else
                    plan.energy += energy.hotel(leg.duration);
                plan.segments.push_back(segment);
                plan.waypoints.push_back(waypoint);
                for (std::size_t i = plan.trajectory.empty() ? 0 : 1; i < leg.trajectory.size(); ++i)
                    plan.trajectory.push_back(leg.trajectory[i]);
            }
            DiscreteSchedule schedule;
            for (int node : discrete.nodes)
                schedule.nodes.push_back(graph.nodes()[static_cast<std::size_t>(node)].name);
            schedule.scheduleS = discrete.times;
            schedule.travelTimeS = discrete.travelTime;
            plan.discrete = schedule;
            plan.stats.set(PlanStat::TLambda, discrete.travelTime);
            plan.stats.set(PlanStat::TSigma, plan.duration());
            plan.stats.set(PlanStat::TdspIterations, static_cast<double>(discrete.iterations));
            plan.stats.set(PlanStat::TdspBreakpoints, static_cast<double>(discrete.breakpoints));
            plan.stats.set(PlanStat::GraphNodes, static_cast<double>(graph.nodes().size()));
            plan.stats.set(PlanStat::GraphEdges, static_cast<double>(graph.edges().size()));
            plan.stats.set(PlanStat::GraphPartitions, static_cast<double>(graph.partitionTimes().size()));
            plan.stats.set(PlanStat::GraphPieces, static_cast<double>(graph.stats().piecesAfterMerge));
            plan.stats.set(PlanStat::GraphMergeTolerance, graph.stats().mergeTolerance);
            plan.stats.set(PlanStat::GraphTimeResolution, graph.stats().timeResolution);
            // Each edge time is rounded up to the lattice by less than one step: the exact functions' T_Lambda along
            // the same nodes is at most this much shorter.
            plan.stats.set(PlanStat::TLambdaRoundingBound,
                           static_cast<double>(discrete.nodes.empty() ? 0 : discrete.nodes.size() - 1) *
                               graph.stats().timeResolution);
            plan.stats.set(PlanStat::GraphIntegrations, static_cast<double>(graph.stats().integrations));
            plan.stats.set(PlanStat::GraphHorizon, graph.settings().horizon);
            plan.stats.set(PlanStat::GraphMaxEdgeDuration, graph.settings().maxEdgeDuration);
            plan.stats.set(PlanStat::GraphShotTolerance, graph.settings().shooter.tolerance);
            if (graph.kind() == GraphKind::Grid)
            {
                plan.stats.set(PlanStat::GraphCellsX, graph.settings().cellsX);
                plan.stats.set(PlanStat::GraphCellsY, graph.settings().cellsY);
            }
            if (graph.kind() == GraphKind::Roadmap)
                plan.stats.set(PlanStat::PrmRadius, graph.stats().radius);
            return plan;
        }

    }  // namespace glider
}  // namespace ompl
