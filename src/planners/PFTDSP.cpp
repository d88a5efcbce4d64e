#include "ompl_glider/planners/PFTDSP.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/GliderValidityChecker.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"
#include "ompl_glider/tdsp/TimeDependentGraph.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kDegree = 3.14159265358979323846 / 180.0;

            double secondsSince(std::chrono::steady_clock::time_point begin)
            {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            }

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

            FlowVehicleState endOf(const FlowLeg &leg, bool diving)
            {
                return {leg.trajectory.back().p, leg.startTime + leg.duration, diving};
            }

            std::vector<double> parseNumbers(const std::string &text, const std::string &key)
            {
                std::vector<double> numbers;
                std::string item;
                std::stringstream in(text);
                while (std::getline(in, item, ','))
                {
                    if (item.find_first_not_of(" \t[]") == std::string::npos)
                        continue;
                    std::size_t used = 0;
                    const std::string trimmed = item.substr(item.find_first_not_of(" \t["));
                    double value = 0.0;
                    try
                    {
                        value = std::stod(trimmed, &used);
                    }
                    catch (const std::exception &)
                    {
                        throw InputError("PFTDSP: parameter '" + key + "': '" + text + "' is not a list of numbers");
                    }
                    if (!std::isfinite(value) || trimmed.find_first_not_of(" \t]", used) != std::string::npos)
                        throw InputError("PFTDSP: parameter '" + key + "': '" + text + "' is not a list of numbers");
                    numbers.push_back(value);
                }
                return numbers;
            }
        }  // namespace

        DiscreteSolution solveDiscrete(const FlowGraph &graph, double departure,
                                       const std::optional<std::pair<double, double>> &window, const StopRequest &stop)
        {
            DiscreteSolution solution;
            solution.departure = departure;
            if (stop && stop())
                return solution;
            const auto begin = std::chrono::steady_clock::now();
            const TimeDependentGraph tdg = toTimeDependentGraph(graph);
            PfTdspSolver solver(tdg);
            solver.solve();
            solution.converged = solver.converged();
            solution.iterations = solver.iterations();
            solution.breakpoints = solver.totalBreakpoints();
            const auto start = static_cast<std::size_t>(graph.startNode());
            if (window)
                solution.departure = solver.bestDeparture(start, window->first, window->second).departure;
            const TdspPath path = solver.path(start, solution.departure);
            solution.solveSeconds = secondsSince(begin);
            if (path.nodes.empty())
                return solution;
            solution.reachable = true;
            for (std::size_t k = 0; k < path.nodes.size(); ++k)
            {
                solution.nodes.push_back(static_cast<int>(path.nodes[k]));
                solution.times.push_back(path.times[k]);
            }
            solution.travelTime = solution.times.back() - solution.times.front();
            return solution;
        }

        SynthesisResult synthesiseBranching(const FlowGraph &graph, const DiscreteSolution &discrete,
                                            const SynthesisSettings &settings, const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            SynthesisResult result;
            if (!discrete.reachable || discrete.nodes.empty())
            {
                result.failure = "the goal cannot be reached on the graph from this departure";
                return result;
            }
            const bool glider = graph.problem().vehicle.isGlider();
            const auto controls = graph.controls();
            const bool roadmap = graph.kind() == "prm";
            std::vector<SynthesisBranch> branches;
            const Eigen::Vector3d startPosition = graph.problem().start;
            branches.push_back({{startPosition, discrete.departure, true}, {}});
            if (glider)
                branches.push_back({{startPosition, discrete.departure, false}, {}});
            std::atomic<std::size_t> integrations{0};
            const int branchCap = std::max(1, settings.branches);

            for (std::size_t k = 0; k + 1 < discrete.nodes.size(); ++k)
            {
                if (stop && stop())
                {
                    result.failure = "stopped by the termination condition during synthesis";
                    break;
                }
                const int node = discrete.nodes[k], target = discrete.nodes[k + 1];
                const double scheduled = discrete.times[k + 1];
                // An added goal node (or any roadmap edge) is reached by a shot; a state line by propagation.
                const bool shotStage = roadmap || !graph.nodes()[static_cast<std::size_t>(target)].hasLine;
                const std::size_t width = shotStage ? 1 : controls.size();
                std::vector<std::optional<SynthesisBranch>> slots(branches.size() * width);
                parallelFor(
                    slots.size(), settings.threads,
                    [&](std::size_t task)
                    {
                        const auto &branch = branches[task / width];
                        SynthesisBranch next{branch.state, branch.legs};
                        if (shotStage)
                        {
                            const auto leg = graph.shoot(branch.state, target);
                            ++integrations;
                            if (!leg)
                                return;
                            next.state = endOf(*leg, glider ? leg->trim.glideAngle < 0.0 : true);
                            next.legs.push_back(*leg);
                        }
                        else
                        {
                            const auto crossing =
                                graph.propagate(node, branch.state, controls[task % width], settings.maxStageDuration);
                            ++integrations;
                            if (!crossing.crossed || crossing.node != target)
                                return;
                            next.state = crossing.arrival;
                            next.legs.insert(next.legs.end(), crossing.legs.begin(), crossing.legs.end());
                        }
                        slots[task] = std::move(next);
                    },
                    stop);
                std::vector<SynthesisBranch> candidates;
                for (auto &slot : slots)
                    if (slot)
                        candidates.push_back(std::move(*slot));
                if (candidates.empty())
                {
                    result.failure = "no control carries the vehicle from " + graph.nodes()[node].name + " across " +
                                     graph.nodes()[target].name + " (stage " + std::to_string(k + 1) + " of " +
                                     std::to_string(discrete.nodes.size() - 1) + ")";
                    break;
                }
                // Keep the N branches whose arrival is closest to the schedule (ties keep generation order).
                std::stable_sort(candidates.begin(), candidates.end(),
                                 [scheduled](const SynthesisBranch &a, const SynthesisBranch &b)
                                 { return std::abs(a.state.t - scheduled) < std::abs(b.state.t - scheduled); });
                if (candidates.size() > static_cast<std::size_t>(branchCap))
                    candidates.resize(static_cast<std::size_t>(branchCap));
                branches = std::move(candidates);
                result.stages = k + 1;
            }
            result.best = branches.front();
            if (result.stages + 1 == discrete.nodes.size())
            {
                // The last crossing may already be within the goal's tolerance; otherwise one shot finishes.
                std::optional<SynthesisBranch> fastest;
                for (const auto &branch : branches)
                {
                    SynthesisBranch done = branch;
                    if (!graph.atGoal(done.state.p))
                    {
                        const auto leg = graph.shoot(done.state, graph.goalNode());
                        ++integrations;
                        if (!leg || !graph.atGoal(leg->trajectory.back().p))
                            continue;
                        done.state = endOf(*leg, glider ? leg->trim.glideAngle < 0.0 : true);
                        done.legs.push_back(*leg);
                    }
                    if (!fastest || done.state.t < fastest->state.t)
                        fastest = std::move(done);
                }
                if (fastest)
                {
                    result.reached = true;
                    result.best = std::move(*fastest);
                }
                else
                    result.failure = "no branch reaches the goal within its tolerance after the last state line";
            }
            result.integrations = integrations;
            result.seconds = secondsSince(begin);
            return result;
        }

        Plan assembleFlowPlan(const FlowGraph &graph, const DiscreteSolution &discrete, const SynthesisBranch &branch,
                              bool reached, const std::string &plannerName)
        {
            const auto &vehicle = graph.problem().vehicle;
            Plan plan;
            plan.planner = plannerName;
            plan.objective = "time";
            plan.vehicle = vehicle.isGlider() ? "glider" : "asv";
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
            plan.stats["t_lambda_s"] = discrete.travelTime;
            plan.stats["t_sigma_s"] = plan.duration();
            plan.stats["tdsp_iterations"] = static_cast<double>(discrete.iterations);
            plan.stats["tdsp_breakpoints"] = static_cast<double>(discrete.breakpoints);
            plan.stats["graph_nodes"] = static_cast<double>(graph.nodes().size());
            plan.stats["graph_edges"] = static_cast<double>(graph.edges().size());
            plan.stats["graph_partitions"] = static_cast<double>(graph.partitionTimes().size());
            plan.stats["graph_pieces"] = static_cast<double>(graph.stats().piecesAfterMerge);
            plan.stats["graph_merge_tolerance_s"] = graph.stats().mergeTolerance;
            plan.stats["graph_integrations"] = static_cast<double>(graph.stats().integrations);
            if (graph.kind() == "prm")
                plan.stats["prm_radius_m"] = graph.stats().radius;
            return plan;
        }

        PFTDSP::PFTDSP(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow, EnvironmentPtr environment,
                       const FlowGraphVehicle &vehicle)
            : ompl::base::Planner(si, "PFTDSP"),
              flow_(std::move(flow)),
              environment_(std::move(environment)),
              vehicle_(vehicle)
        {
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = true;
            specs_.directed = true;
            specs_.multithreaded = true;

            auto &p = params();
            p.declareParam<std::string>(
                "graph", [this](const std::string &v) { graphSettings_.kind = v; },
                [this] { return graphSettings_.kind; });
            p.declareParam<std::string>(
                "cells",
                [this](const std::string &v)
                {
                    const auto n = parseNumbers(v, "cells");
                    if (n.size() != 2 || n[0] < 1 || n[1] < 1 || n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]))
                        throw InputError("PFTDSP: parameter 'cells': '" + v + "' is not two positive integers nx,ny");
                    graphSettings_.cellsX = static_cast<int>(n[0]);
                    graphSettings_.cellsY = static_cast<int>(n[1]);
                },
                [this] { return std::to_string(graphSettings_.cellsX) + "," + std::to_string(graphSettings_.cellsY); });
            p.declareParam<int>(
                "samples", [this](int v) { graphSettings_.samples = v; }, [this] { return graphSettings_.samples; });
            p.declareParam<int>(
                "partitions", [this](int v) { graphSettings_.partitions = v; },
                [this] { return graphSettings_.partitions; });
            p.declareParam<double>(
                "horizon_s", [this](double v) { graphSettings_.horizon = v; },
                [this] { return graphSettings_.horizon; });
            p.declareParam<int>(
                "headings", [this](int v) { vehicle_.headings = v; }, [this] { return vehicle_.headings; });
            p.declareParam<std::string>(
                "glide_angles_deg",
                [this](const std::string &v)
                {
                    vehicle_.glideAngles.clear();
                    for (double degrees : parseNumbers(v, "glide_angles_deg"))
                        vehicle_.glideAngles.push_back(std::abs(degrees) * kDegree);
                },
                [this]
                {
                    std::string text;
                    for (double a : vehicle_.glideAngles)
                        text += (text.empty() ? "" : ",") + std::to_string(a / kDegree);
                    return text;
                });
            p.declareParam<std::string>(
                "depth_band_m",
                [this](const std::string &v)
                {
                    const auto n = parseNumbers(v, "depth_band_m");
                    if (n.size() != 2 || !(n[0] < n[1]))
                        throw InputError("PFTDSP: parameter 'depth_band_m': '" + v + "' is not min,max with min < max");
                    vehicle_.depthMin = n[0];
                    vehicle_.depthMax = n[1];
                },
                [this] { return std::to_string(vehicle_.depthMin) + "," + std::to_string(vehicle_.depthMax); });
            p.declareParam<int>(
                "branches", [this](int v) { synthesisSettings_.branches = v; },
                [this] { return synthesisSettings_.branches; });
            p.declareParam<double>(
                "merge_tolerance_s", [this](double v) { graphSettings_.mergeTolerance = v; },
                [this] { return graphSettings_.mergeTolerance; });
            p.declareParam<double>(
                "max_edge_duration_s",
                [this](double v)
                {
                    graphSettings_.maxEdgeDuration = v;
                    synthesisSettings_.maxStageDuration = v;
                },
                [this] { return graphSettings_.maxEdgeDuration; });
            p.declareParam<double>(
                "radius", [this](double v) { graphSettings_.radius = v; }, [this] { return graphSettings_.radius; });
            p.declareParam<double>(
                "beta", [this](double v) { graphSettings_.beta = v; }, [this] { return graphSettings_.beta; });
            p.declareParam<double>(
                "shot_tolerance_m", [this](double v) { graphSettings_.shooter.tolerance = v; },
                [this] { return graphSettings_.shooter.tolerance; });
            p.declareParam<double>(
                "integrator_max_step_s",
                [this](double v)
                {
                    graphSettings_.integrator.maxStep = v;
                    graphSettings_.integrator.initialStep = std::min(graphSettings_.integrator.initialStep, v);
                },
                [this] { return graphSettings_.integrator.maxStep; });
            p.declareParam<unsigned>(
                "threads",
                [this](unsigned v)
                {
                    graphSettings_.threads = v;
                    synthesisSettings_.threads = v;
                },
                [this] { return graphSettings_.threads; });
            p.declareParam<unsigned long>(
                "seed", [this](unsigned long v) { graphSettings_.seed = v; }, [this] { return graphSettings_.seed; });
            p.declareParam<double>(
                "departure_s", [this](double v) { departure_ = v; }, [this] { return departure_; });
            p.declareParam<std::string>(
                "departure_window_s",
                [this](const std::string &v)
                {
                    const auto n = parseNumbers(v, "departure_window_s");
                    if (n.empty())
                        window_.reset();
                    else if (n.size() != 2 || n[1] < n[0])
                        throw InputError("PFTDSP: parameter 'departure_window_s': '" + v +
                                         "' is not earliest,latest with earliest <= latest");
                    else
                        window_ = std::make_pair(n[0], n[1]);
                },
                [this] {
                    return window_ ? std::to_string(window_->first) + "," + std::to_string(window_->second)
                                   : std::string();
                });
            p.declareParam<bool>(
                "goal_any_depth", [this](bool v) { goalAnyDepth_ = v; }, [this] { return goalAnyDepth_; });
        }

        PFTDSP::~PFTDSP() = default;

        void PFTDSP::clear()
        {
            ompl::base::Planner::clear();
            graph_.reset();
            discrete_ = DiscreteSolution();
            plan_ = Plan();
        }

        ompl::base::PlannerStatus PFTDSP::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto begin = std::chrono::steady_clock::now();
            const auto space = si_->getStateSpace();
            const auto *gliderSpace = dynamic_cast<const GliderTrimStateSpace *>(space.get());
            const auto *vectorSpace = dynamic_cast<const ompl::base::RealVectorStateSpace *>(space.get());
            if ((gliderSpace != nullptr) != vehicle_.isGlider() || (!gliderSpace && !vectorSpace))
            {
                OMPL_ERROR("%s: a glider needs a GliderTrimStateSpace, an ASV a RealVectorStateSpace",
                           getName().c_str());
                return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            }
            auto position = [&](const ompl::base::State *state)
            {
                if (gliderSpace)
                    return gliderSpace->toVehicleState(state).position;
                const auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                return Eigen::Vector3d(values[0], values[1], vectorSpace->getDimension() > 2 ? values[2] : 0.0);
            };
            const ompl::base::State *start = pis_.nextStart();
            auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
            if (!start || !goal || !goal->canSample())
            {
                OMPL_ERROR("%s: needs a start state and a sampleable goal region", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_GOAL;
            }
            FlowGraphProblem problem;
            problem.flow = flow_;
            problem.environment = environment_;
            problem.vehicle = vehicle_;
            if (gliderSpace)
            {
                problem.lower = gliderSpace->lowerBounds();
                problem.upper = gliderSpace->upperBounds();
            }
            else
            {
                const auto &bounds = vectorSpace->getBounds();
                for (unsigned i = 0; i < std::min(3u, vectorSpace->getDimension()); ++i)
                {
                    problem.lower[i] = bounds.low[i];
                    problem.upper[i] = bounds.high[i];
                }
            }
            if (problem.vehicle.isGlider() && !(problem.vehicle.depthMin < problem.vehicle.depthMax))
            {
                problem.vehicle.depthMin = problem.lower.z();
                problem.vehicle.depthMax = problem.upper.z();
            }
            problem.start = position(start);
            ompl::base::State *goalState = si_->allocState();
            goal->sampleGoal(goalState);
            problem.goal = position(goalState);
            si_->freeState(goalState);
            problem.goalTolerance = goal->getThreshold();
            problem.goalAnyDepth = goalAnyDepth_;

            FlowGraphSettings settings = graphSettings_;
            // The partitions must cover every departure the policy is asked about.
            settings.t0 = window_ ? std::min(window_->first, departure_) : departure_;
            if (!flow_->isTimeVarying())
                settings.partitions = 1;
            const StopRequest stop = [&ptc] { return ptc.eval(); };

            plan_ = Plan();
            plan_.planner = getName();
            try
            {
                graph_ = std::make_shared<const FlowGraph>(buildFlowGraph(problem, settings, stop));
            }
            catch (const InputError &e)
            {
                OMPL_ERROR("%s: %s", getName().c_str(), e.what());
                plan_.failureReason = e.what();
                return ompl::base::PlannerStatus::INVALID_START;
            }
            const double buildSeconds = graph_->stats().buildSeconds;
            if (!graph_->stats().complete)
            {
                plan_.failureReason = "stopped by the termination condition while building the graph";
                plan_.stats["build_time_s"] = buildSeconds;
                return ompl::base::PlannerStatus::TIMEOUT;
            }
            discrete_ = solveDiscrete(*graph_, departure_, window_, stop);
            if (!discrete_.reachable)
            {
                plan_.failureReason = ptc.eval() ? "stopped by the termination condition before solving"
                                                 : "the goal cannot be reached on the graph from this departure";
                plan_.stats["build_time_s"] = buildSeconds;
                plan_.stats["tdsp_solve_time_s"] = discrete_.solveSeconds;
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }
            const SynthesisResult synthesis = synthesiseBranching(*graph_, discrete_, synthesisSettings_, stop);
            plan_ = assembleFlowPlan(*graph_, discrete_, synthesis.best, synthesis.reached, getName());
            plan_.failureReason = synthesis.failure;
            plan_.stats["build_time_s"] = buildSeconds;
            plan_.stats["tdsp_solve_time_s"] = discrete_.solveSeconds;
            plan_.stats["synthesis_time_s"] = synthesis.seconds;
            plan_.stats["synthesis_integrations"] = static_cast<double>(synthesis.integrations);
            plan_.stats["synthesis_stages"] = static_cast<double>(synthesis.stages);
            plan_.stats["branches"] = synthesisSettings_.branches;
            plan_.stats["solve_time_s"] = secondsSince(begin);
            if (window_)
                plan_.stats["best_departure_s"] = discrete_.departure;

            if (plan_.waypoints.size() < 2)
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (const auto &waypoint : plan_.waypoints)
            {
                ompl::base::State *state = si_->allocState();
                if (gliderSpace)
                    gliderSpace->fromVehicleState(waypoint.state, state);
                else
                {
                    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    for (unsigned i = 0; i < std::min(3u, vectorSpace->getDimension()); ++i)
                        values[i] = waypoint.state.position[i];
                }
                path->append(state);
                si_->freeState(state);
            }
            Eigen::Vector3d miss = plan_.waypoints.back().state.position - problem.goal;
            if (problem.goalAnyDepth || !problem.vehicle.isGlider())
                miss.z() = 0.0;
            pdef_->addSolutionPath(path, !synthesis.reached, synthesis.reached ? 0.0 : miss.norm(), getName());
            return synthesis.reached ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                     : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }

        void PFTDSP::getPlannerData(ompl::base::PlannerData &data) const
        {
            ompl::base::Planner::getPlannerData(data);
            if (!graph_)
                return;
            const auto space = si_->getStateSpace();
            const auto *gliderSpace = dynamic_cast<const GliderTrimStateSpace *>(space.get());
            std::vector<ompl::base::State *> states;
            for (const auto &node : graph_->nodes())
            {
                ompl::base::State *state = si_->allocState();
                if (gliderSpace)
                {
                    VehicleState v;
                    v.position = node.position;
                    v.attitude.glideAngle = -vehicle_.glider.glideAngleMax();
                    v.attitude.ballast = vehicle_.glider.params().mbMax;
                    gliderSpace->fromVehicleState(v, state);
                }
                else
                {
                    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    const unsigned dims = std::min(3u, space->as<ompl::base::RealVectorStateSpace>()->getDimension());
                    for (unsigned i = 0; i < dims; ++i)
                        values[i] = node.position[i];
                }
                states.push_back(state);
            }
            for (std::size_t i = 0; i < states.size(); ++i)
            {
                if (static_cast<int>(i) == graph_->startNode())
                    data.addStartVertex(ompl::base::PlannerDataVertex(states[i]));
                else if (static_cast<int>(i) == graph_->goalNode())
                    data.addGoalVertex(ompl::base::PlannerDataVertex(states[i]));
                else
                    data.addVertex(ompl::base::PlannerDataVertex(states[i]));
            }
            for (const auto &edge : graph_->edges())
            {
                const auto &values = edge.travelTime.values;
                const auto first =
                    std::find_if(values.begin(), values.end(), [](const auto &v) { return v.has_value(); });
                const double weight = first != values.end() ? **first : std::numeric_limits<double>::infinity();
                data.addEdge(ompl::base::PlannerDataVertex(states[static_cast<std::size_t>(edge.from)]),
                             ompl::base::PlannerDataVertex(states[static_cast<std::size_t>(edge.to)]),
                             ompl::base::PlannerDataEdge(), ompl::base::Cost(weight));
            }
            // PlannerData keeps pointers; give it its own copies before these states go.
            data.decoupleFromPlanner();
            for (auto *state : states)
                si_->freeState(state);
        }

        Plan planPftdspScenario(const Scenario &scenario)
        {
            const bool glider = scenario.vehicleType == "glider";
            const auto &env = scenario.environment;
            if (!env)
                throw InputError(scenario.path + ": PFTDSP needs the scenario's bounds");
            FlowGraphVehicle vehicle;
            vehicle.type = scenario.vehicleType;
            vehicle.asvSpeed = scenario.asvSpeed;
            vehicle.glider = scenario.gliderModel();
            vehicle.energy = scenario.energy;
            ompl::base::SpaceInformationPtr si;
            if (glider)
            {
                auto space = std::make_shared<GliderTrimStateSpace>(vehicle.glider, env->lower(), env->upper());
                si = std::make_shared<ompl::base::SpaceInformation>(space);
                si->setStateValidityChecker(std::make_shared<GliderValidityChecker>(si, env));
            }
            else
            {
                auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
                ompl::base::RealVectorBounds bounds(2);
                for (int i = 0; i < 2; ++i)
                {
                    bounds.setLow(i, env->lower()[i]);
                    bounds.setHigh(i, env->upper()[i]);
                }
                space->setBounds(bounds);
                si = std::make_shared<ompl::base::SpaceInformation>(space);
                const double z = scenario.start.position.z();
                si->setStateValidityChecker(
                    [env, z](const ompl::base::State *state)
                    {
                        const auto *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                        return env->isValid(Eigen::Vector3d(v[0], v[1], z));
                    });
            }
            si->setup();
            auto planner = std::make_shared<PFTDSP>(si, scenario.flow, env, vehicle);
            for (const auto &[key, value] : scenario.planner.params)
            {
                if (!planner->params().hasParam(key))
                    throw InputError(scenario.path + ": key 'planner.params." + key +
                                     "': PFTDSP has no such parameter");
                if (!planner->params().setParam(key, value))
                    throw InputError(scenario.path + ": key 'planner.params." + key + "': cannot use '" + value + "'");
            }
            planner->setDeparture(scenario.departureTime);
            if (scenario.departureWindow)
                planner->setDepartureWindow(scenario.departureWindow);
            planner->setGoalAnyDepth(scenario.goal.anyDepth);

            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            auto toState = [&](const VehicleState &v, ompl::base::State *state)
            {
                if (glider)
                    si->getStateSpace()->as<GliderTrimStateSpace>()->fromVehicleState(v, state);
                else
                {
                    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    values[0] = v.position.x();
                    values[1] = v.position.y();
                }
            };
            ompl::base::ScopedState<> start(si), goalState(si);
            VehicleState startState = scenario.start;
            if (glider &&
                !vehicle.glider.admitsSteadyGlide(startState.attitude.glideAngle, startState.attitude.ballast))
            {
                // The planner chooses the first trim itself; a node state only needs to be a valid trim.
                startState.attitude.glideAngle = -vehicle.glider.glideAngleMax();
                startState.attitude.ballast = vehicle.glider.params().mbMax;
            }
            toState(startState, start.get());
            VehicleState goal;
            goal.position = scenario.goal.position;
            goal.attitude = startState.attitude;
            toState(goal, goalState.get());
            pdef->addStartState(start);
            auto goalRegion = std::make_shared<ompl::base::GoalState>(si);
            goalRegion->setState(goalState);
            goalRegion->setThreshold(scenario.goal.tolerance);
            pdef->setGoal(goalRegion);
            planner->setProblemDefinition(pdef);
            planner->setup();
            planner->solve(ompl::base::timedPlannerTerminationCondition(scenario.planner.timeLimit));
            Plan plan = planner->plan();
            plan.planner = "PFTDSP";
            return plan;
        }
    }  // namespace glider
}  // namespace ompl
