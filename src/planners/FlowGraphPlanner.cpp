#include "ompl_glider/planners/FlowGraphPlanner.hpp"

#include <boost/math/constants/constants.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>
#include "ompl_glider/planners/ParamRanges.hpp"
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"
#include "ompl_glider/util/Clock.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kDegree = boost::math::double_constants::degree;
            /** The fewest headings a build fitted to a time limit keeps (one every 15 degrees). */
            constexpr int kFewestHeadings = 24;

            std::vector<double> parseNumbers(const std::string &text, const std::string &owner, const std::string &key)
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
                        throw InputError(owner + ": parameter '" + key + "': '" + text + "' is not a list of numbers");
                    }
                    if (!std::isfinite(value) || trimmed.find_first_not_of(" \t]", used) != std::string::npos)
                        throw InputError(owner + ": parameter '" + key + "': '" + text + "' is not a list of numbers");
                    numbers.push_back(value);
                }
                return numbers;
            }
        }  // namespace

        FlowGraphPlanner::FlowGraphPlanner(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow,
                                           EnvironmentPtr environment, const FlowGraphVehicle &vehicle,
                                           const std::string &name, Graphs graphs)
            : ompl::base::Planner(si, name),
              flow_(std::move(flow)),
              environment_(std::move(environment)),
              vehicle_(vehicle),
              graphs_(graphs)
        {
            if (!flow_)
                throw InputError(name + ": no flow field given");
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = true;
            specs_.directed = true;
            specs_.multithreaded = true;
            // 0 = chosen from the scenario's scales at solve().
            graphSettings_.horizon = 0.0;
            graphSettings_.partitions = 0;
            graphSettings_.maxEdgeDuration = 0.0;
            graphSettings_.shooter.tolerance = 0.0;

            // In the ranges, 0 (or "auto") leaves a setting to the scenario's scales; lists are comma-separated.
            declareShapeParams();
            declareBuildParams();
            declareRunParams();
        }

        void FlowGraphPlanner::declareShapeParams()
        {
            auto &p = params();
            declareRangedParam<std::string>(
                p, "graph", graphs_ == Graphs::GridOnly ? "grid" : "grid,prm",
                [this](const std::string &v)
                {
                    const auto kind = graphKindFromName(v);
                    if (!kind)
                        throw InputError(getName() + ": parameter 'graph': '" + v + "' is not grid or prm");
                    if (graphs_ == Graphs::GridOnly && *kind != GraphKind::Grid)
                        throw InputError(getName() + ": parameter 'graph': '" + v +
                                         "': its synthesis needs the state-line grid");
                    graphSettings_.kind = *kind;
                },
                [this] { return std::string(graphKindName(graphSettings_.kind)); });
            declareRangedParam<std::string>(
                p, "cells", "auto or nx,ny with 1:1:400 each",
                [this](const std::string &v)
                {
                    if (v == "auto")
                    {
                        graphSettings_.cellsX = graphSettings_.cellsY = 0;
                        return;
                    }
                    const auto n = parseNumbers(v, getName(), "cells");
                    if (n.size() != 2 || n[0] < 1 || n[1] < 1 || n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]))
                        throw InputError(getName() + ": parameter 'cells': '" + v +
                                         "' is not two positive integers nx,ny");
                    graphSettings_.cellsX = static_cast<int>(n[0]);
                    graphSettings_.cellsY = static_cast<int>(n[1]);
                },
                [this]
                {
                    return graphSettings_.cellsX == 0
                               ? std::string("auto")
                               : std::to_string(graphSettings_.cellsX) + "," + std::to_string(graphSettings_.cellsY);
                });
            declareRangedParam<int>(
                p, "partitions", "0:1:10000", [this](int v) { graphSettings_.partitions = v; },
                [this] { return graphSettings_.partitions; });
            declareRangedParam<double>(
                p, "horizon_s", "0.:3600.:31536000.", [this](double v) { graphSettings_.horizon = v; },
                [this] { return graphSettings_.horizon; });
            declareRangedParam<int>(
                p, "headings", "1:1:720",
                [this](int v)
                {
                    vehicle_.headings = v;
                    headingsSet_ = true;
                },
                [this] { return vehicle_.headings; });
            declareRangedParam<std::string>(
                p, "glide_angles_deg", "|gamma| list, each 0.:1.:90.",
                [this](const std::string &v)
                {
                    vehicle_.glideAngles.clear();
                    for (double degrees : parseNumbers(v, getName(), "glide_angles_deg"))
                        vehicle_.glideAngles.push_back(std::abs(degrees) * kDegree);
                },
                [this]
                {
                    std::string text;
                    for (double a : vehicle_.glideAngles)
                        text += (text.empty() ? "" : ",") + std::to_string(a / kDegree);
                    return text;
                });
            declareRangedParam<std::string>(
                p, "depth_band_m", "min,max with 0.:10.:11000. each",
                [this](const std::string &v)
                {
                    const auto n = parseNumbers(v, getName(), "depth_band_m");
                    if (n.size() != 2 || !(n[0] < n[1]))
                        throw InputError(getName() + ": parameter 'depth_band_m': '" + v +
                                         "' is not min,max with min < max");
                    vehicle_.depthMin = n[0];
                    vehicle_.depthMax = n[1];
                },
                [this] { return std::to_string(vehicle_.depthMin) + "," + std::to_string(vehicle_.depthMax); });
        }

        void FlowGraphPlanner::declareBuildParams()
        {
            auto &p = params();
            if (graphs_ == Graphs::GridOrRoadmap)
            {
                declareRangedParam<int>(
                    p, "samples", "1:10:1000000", [this](int v) { graphSettings_.samples = v; },
                    [this] { return graphSettings_.samples; });
                declareRangedParam<double>(
                    p, "radius", "0.:1.:10000000.", [this](double v) { graphSettings_.radius = v; },
                    [this] { return graphSettings_.radius; });
                declareRangedParam<double>(
                    p, "beta", "0.:0.1:1000.", [this](double v) { graphSettings_.beta = v; },
                    [this] { return graphSettings_.beta; });
            }
            declareRangedParam<double>(
                p, "time_resolution_s", "0.:1.:86400.", [this](double v) { graphSettings_.timeResolution = v; },
                [this] { return graphSettings_.timeResolution; });
            declareRangedParam<double>(
                p, "merge_tolerance_s", "0.:1.:86400.", [this](double v) { graphSettings_.mergeTolerance = v; },
                [this] { return graphSettings_.mergeTolerance; });
            declareRangedParam<double>(
                p, "max_edge_duration_s", "0.:60.:31536000.",
                [this](double v)
                {
                    graphSettings_.maxEdgeDuration = v;
                    branching_.maxStageDuration = v;
                },
                [this] { return graphSettings_.maxEdgeDuration; });
            declareRangedParam<double>(
                p, "shot_tolerance_m", "0.:1.:100000.", [this](double v) { graphSettings_.shooter.tolerance = v; },
                [this] { return graphSettings_.shooter.tolerance; });
            declareRangedParam<double>(
                p, "integrator_tolerance", "1e-12:1e-7:1.",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'integrator_tolerance': must be a positive number");
                    graphSettings_.integrator.absTol = graphSettings_.integrator.relTol = v;
                },
                [this] { return graphSettings_.integrator.absTol; });
            declareRangedParam<double>(
                p, "integrator_max_step_s", "1e-6:1.:inf",
                [this](double v)
                {
                    graphSettings_.integrator.maxStep = v;
                    graphSettings_.integrator.initialStep = std::min(graphSettings_.integrator.initialStep, v);
                },
                [this] { return graphSettings_.integrator.maxStep; });
            declareRangedParam<double>(
                p, "step_fraction", "0.01:0.01:1.",
                [this](double v)
                {
                    if (!(v > 0.0 && v <= 1.0))
                        throw InputError(getName() + ": parameter 'step_fraction': must lie in (0, 1]");
                    graphSettings_.stepFraction = v;
                },
                [this] { return graphSettings_.stepFraction; });
            declareRangedParam<bool>(
                p, "prune_by_bound", "0,1", [this](bool v) { graphSettings_.pruneByBound = v; },
                [this] { return graphSettings_.pruneByBound; });
            declareRangedParam<bool>(
                p, "until_settled", "0,1", [this](bool v) { graphSettings_.untilSettled = v; },
                [this] { return graphSettings_.untilSettled; });
            declareRangedParam<double>(
                p, "shot_rough_fraction", "0.:0.001:1.",
                [this](double v)
                {
                    if (!(v >= 0.0 && v <= 1.0))
                        throw InputError(getName() + ": parameter 'shot_rough_fraction': must lie in [0, 1]");
                    graphSettings_.shooter.roughFraction = v;
                },
                [this] { return graphSettings_.shooter.roughFraction; });
            declareRangedParam<bool>(
                p, "shortcut", "0,1", [this](bool v) { shortcut_ = v; }, [this] { return shortcut_; });
        }

        void FlowGraphPlanner::declareRunParams()
        {
            auto &p = params();
            declareRangedParam<unsigned>(
                p, "threads", "0:1:256",
                [this](unsigned v)
                {
                    graphSettings_.threads = v;
                    branching_.threads = v;
                },
                [this] { return graphSettings_.threads; });
            declareRangedParam<unsigned long>(
                p, "seed", "0:1:4294967295", [this](unsigned long v) { graphSettings_.seed = v; },
                [this] { return graphSettings_.seed; });
            declareRangedParam<double>(
                p, "time_limit_s", "0.:1.:31536000.",
                [this](double v)
                {
                    if (!(v >= 0.0) || !std::isfinite(v))
                        throw InputError(getName() + ": parameter 'time_limit_s': must be 0 (unknown) or positive");
                    timeLimit_ = v;
                },
                [this] { return timeLimit_; });
            declareRangedParam<double>(
                p, "build_fraction", "0.05:0.05:0.95",
                [this](double v)
                {
                    if (!(v > 0.0 && v < 1.0))
                        throw InputError(getName() + ": parameter 'build_fraction': must lie in (0, 1)");
                    buildFraction_ = v;
                },
                [this] { return buildFraction_; });
            declareRangedParam<double>(
                p, "departure_s", "-31536000.:3600.:31536000.", [this](double v) { departure_ = v; },
                [this] { return departure_; });
            declareRangedParam<std::string>(
                p, "departure_window_s", "earliest,latest with -31536000.:3600.:31536000. each, or empty",
                [this](const std::string &v)
                {
                    const auto n = parseNumbers(v, getName(), "departure_window_s");
                    if (n.empty())
                        window_.reset();
                    else if (n.size() != 2 || n[1] < n[0])
                        throw InputError(getName() + ": parameter 'departure_window_s': '" + v +
                                         "' is not earliest,latest with earliest <= latest");
                    else
                        window_ = std::make_pair(n[0], n[1]);
                },
                [this] {
                    return window_ ? std::to_string(window_->first) + "," + std::to_string(window_->second)
                                   : std::string();
                });
            declareRangedParam<bool>(
                p, "goal_any_depth", "0,1", [this](bool v) { goalAnyDepth_ = v; }, [this] { return goalAnyDepth_; });
        }

        FlowGraphPlanner::~FlowGraphPlanner() = default;

        void FlowGraphPlanner::declareSynthesisParams(int &branches, SynthesisMode &mode)
        {
            declareRangedParam<int>(
                params(), "branches", "1:1:10000",
                [this, &branches](int v)
                {
                    if (v < 1)
                        throw InputError(getName() + ": parameter 'branches': must be at least 1");
                    branches = v;
                },
                [&branches] { return branches; });
            declareRangedParam<std::string>(
                params(), "synthesis", "policy,schedule",
                [this, &mode](const std::string &v)
                {
                    const auto parsed = synthesisModeFromName(v);
                    if (!parsed)
                        throw InputError(getName() + ": parameter 'synthesis': '" + v + "' is not policy or schedule");
                    mode = *parsed;
                },
                [&mode] { return std::string(synthesisModeName(mode)); });
        }

        Plan FlowGraphPlanner::lastPlan() const
        {
            Plan plan = plan_;
            plan.stats.set(PlanStat::Shots, plan.stats.get(PlanStat::GraphIntegrations, 0.0) +
                                                plan.stats.get(PlanStat::SynthesisIntegrations, 0.0));
            plan.planner = getName();
            return plan;
        }

        void FlowGraphPlanner::clear()
        {
            ompl::base::Planner::clear();
            graph_.reset();
            discrete_ = DiscreteSolution();
            plan_ = Plan();
        }

        ompl::base::PlannerStatus FlowGraphPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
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
            problem.environment = graphEnvironment();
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
            problem.goalTolerance = goal->getThreshold();
            problem.goalAnyDepth = goalAnyDepth_;
            // A GliderGoal samples anywhere in its ball; the graph's goal is its centre.
            if (const auto *glider = dynamic_cast<const GliderGoal *>(goal))
            {
                problem.goal = glider->position();
                problem.goalAnyDepth = problem.goalAnyDepth || glider->anyDepth();
            }
            else
            {
                ompl::base::State *goalState = si_->allocState();
                goal->sampleGoal(goalState);
                problem.goal = position(goalState);
                si_->freeState(goalState);
            }

            plan_ = Plan();
            plan_.planner = getName();
            try
            {
                return solveProblem(problem, ptc, begin);
            }
            catch (const InputError &e)
            {
                OMPL_ERROR("%s: %s", getName().c_str(), e.what());
                plan_.failureReason = e.what();
                return ompl::base::PlannerStatus::INVALID_START;
            }
            catch (const std::exception &e)
            {
                OMPL_ERROR("%s: %s", getName().c_str(), e.what());
                plan_.failureReason = e.what();
                return ompl::base::PlannerStatus::ABORT;
            }
        }

        ompl::base::PlannerStatus FlowGraphPlanner::solveProblem(const FlowGraphProblem &given,
                                                                 const ompl::base::PlannerTerminationCondition &ptc,
                                                                 std::chrono::steady_clock::time_point begin)
        {
            FlowGraphProblem problem = given;
            const auto space = si_->getStateSpace();
            const auto *gliderSpace = dynamic_cast<const GliderTrimStateSpace *>(space.get());
            const auto *vectorSpace = dynamic_cast<const ompl::base::RealVectorStateSpace *>(space.get());
            FlowGraphSettings settings = graphSettings_;
            // The partitions must cover every departure the policy is asked about.
            settings.t0 = window_ ? std::min(window_->first, departure_) : departure_;
            std::optional<std::pair<int, int>> cells;
            if (settings.cellsX > 0)
                cells = std::make_pair(settings.cellsX, settings.cellsY);
            const bool partitionsFree = settings.partitions <= 0 && flow_->isTimeVarying();
            const bool cellsFree = !cells && settings.kind == GraphKind::Grid;
            TimeOptimalDefaults defaults = chooseTimeOptimalDefaults(problem, settings.t0, window_, cells);
            if (!(settings.horizon > 0.0))
                settings.horizon = settings.partitions > 0
                                       ? horizonForPartitions(defaults, settings.partitions, settings.t0, window_)
                                       : defaults.horizon;
            if (settings.partitions <= 0)
                settings.partitions = defaults.partitions;
            if (settings.cellsX <= 0)
            {
                settings.cellsX = defaults.cellsX;
                settings.cellsY = defaults.cellsY;
            }
            if (!(settings.maxEdgeDuration > 0.0))
                settings.maxEdgeDuration = defaults.maxEdgeDuration;
            if (!(settings.shooter.tolerance > 0.0))
                settings.shooter.tolerance = defaults.shotTolerance;
            if (!flow_->isTimeVarying())
                settings.partitions = 1;
            const StopRequest stop = [&ptc] { return ptc.eval(); };
            std::string fit;
            partitionSeconds_ = 0.0;
            if (timeLimit_ > 0.0)
            {
                if (partitionsFree || cellsFree)
                    fit = fitToTimeLimit(problem, settings, defaults, partitionsFree, cellsFree, begin, stop);
                settings.buildBudget = std::max(0.0, buildFraction_ * timeLimit_ - secondsSince(begin));
            }

            if (graphs_ == Graphs::GridOnly && settings.kind != GraphKind::Grid)
                throw InputError(getName() + ": its synthesis needs a state-line grid, not graph '" +
                                 graphKindName(settings.kind) + "'");
            // The query's answer is settled once the partitions cover its latest departure plus its travel time,
            // with a quarter of that time to spare for synthesis, whose branches may run later than the schedule.
            const SettledBefore settled = [&](const FlowGraph &graph)
            {
                const DiscreteSolution answer = solveDiscrete(graph, departure_, window_, stop);
                return answer.reachable ? (window_ ? window_->second : answer.departure) + 1.25 * answer.travelTime
                                        : std::numeric_limits<double>::infinity();
            };
            graph_ = std::make_shared<const FlowGraph>(buildFlowGraph(problem, settings, stop, settled));
            double buildSeconds = graph_->stats().buildSeconds;
            if (!fit.empty())
                OMPL_INFORM("%s: %s; build %.1f s, %zu of %zu partitions evaluated%s", getName().c_str(), fit.c_str(),
                            buildSeconds, graph_->stats().partitionsEvaluated, graph_->partitionTimes().size(),
                            graph_->stats().budgetStopped ? " (stopped at the budget with an answer)" : "");
            if (!graph_->stats().complete)
            {
                plan_.failureReason = "stopped by the termination condition while building the graph";
                plan_.stats.set(PlanStat::BuildTime, buildSeconds);
                return ompl::base::PlannerStatus::TIMEOUT;
            }
            discrete_ = solveDiscrete(*graph_, departure_, window_, stop);
            if (!discrete_.reachable)
            {
                plan_.failureReason = discrete_.stopped
                                          ? "stopped by the termination condition while solving the policy"
                                          : "the goal cannot be reached on the graph from this departure";
                plan_.stats.set(PlanStat::BuildTime, buildSeconds);
                plan_.stats.set(PlanStat::TdspSolveTime, discrete_.solveSeconds);
                return discrete_.stopped ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }
            SynthesisResult synthesis = synthesise(*graph_, discrete_, stop);
            if (!synthesis.reached && graph_->stats().partitionsEvaluated < graph_->partitionTimes().size() &&
                !ptc.eval())
            {
                // The partitions after the settled answer cannot change it, but the synthesis runs off its schedule:
                // on a sparse roadmap the edge times of shots at the partitions' starts can be wrong by more than
                // the quarter kept to spare, and the branches, their remaining times and the edges they shoot along
                // then lie in the partitions not evaluated. Evaluate them all and synthesise again.
                OMPL_INFORM(
                    "%s: no synthesis on the %zu of %zu partitions that settle the answer (%s); evaluating "
                    "them all",
                    getName().c_str(), graph_->stats().partitionsEvaluated, graph_->partitionTimes().size(),
                    synthesis.failure.c_str());
                FlowGraphSettings whole = settings;
                whole.untilSettled = false;
                auto graph = std::make_shared<const FlowGraph>(buildFlowGraph(problem, whole, stop));
                if (graph->stats().complete)
                {
                    DiscreteSolution discrete = solveDiscrete(*graph, departure_, window_, stop);
                    if (discrete.reachable)
                    {
                        buildSeconds += graph->stats().buildSeconds;
                        graph_ = std::move(graph);
                        discrete_ = std::move(discrete);
                        synthesis = synthesise(*graph_, discrete_, stop);
                    }
                }
            }
            const double shortcut =
                shortcut_ && synthesis.reached ? shortcutToGoal(*graph_, synthesis.best, environment_, stop) : 0.0;
            plan_ = assembleFlowPlan(*graph_, discrete_, synthesis.best, synthesis.reached, getName());
            plan_.stats.set(PlanStat::ShortcutGain, shortcut);
            plan_.failureReason = synthesis.failure;
            plan_.stats.set(PlanStat::BuildTime, buildSeconds);
            plan_.stats.set(PlanStat::GraphPartitionsEvaluated,
                            static_cast<double>(graph_->stats().partitionsEvaluated));
            if (partitionSeconds_ > 0.0)
                plan_.stats.set(PlanStat::GraphPartitionCost, partitionSeconds_);
            if (std::isfinite(settings.buildBudget))
                plan_.stats.set(PlanStat::GraphBuildBudget, settings.buildBudget);
            plan_.stats.set(PlanStat::TdspSolveTime, discrete_.solveSeconds);
            plan_.stats.set(PlanStat::SynthesisTime, synthesis.seconds);
            plan_.stats.set(PlanStat::SynthesisIntegrations, static_cast<double>(synthesis.integrations));
            plan_.stats.set(PlanStat::SynthesisStages, static_cast<double>(synthesis.stages));
            plan_.stats.update(synthesis.stats);
            plan_.stats.set(PlanStat::SolveTime, secondsSince(begin));
            if (window_)
                plan_.stats.set(PlanStat::BestDeparture, discrete_.departure);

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

        std::string FlowGraphPlanner::fitToTimeLimit(FlowGraphProblem &problem, FlowGraphSettings &settings,
                                                     TimeOptimalDefaults &defaults, bool partitionsFree, bool cellsFree,
                                                     std::chrono::steady_clock::time_point begin,
                                                     const StopRequest &stop)
        {
            // The sample may take a twentieth of the limit: a few tasks per thread, timed under the machine's load.
            const double settleSpan = expectedSettleSpan(defaults, settings.t0, window_);
            const FlowGraphCost cost = measureBuildCost(problem, settings, settleSpan, 0.05 * timeLimit_, stop);
            const double budget = buildFraction_ * timeLimit_ - secondsSince(begin);
            double partitionSeconds = cost.partitionSeconds;
            const int firstPartitions = settings.partitions;
            const auto firstCells = std::make_pair(settings.cellsX, settings.cellsY);
            const int firstHeadings = problem.vehicle.headings;
            const int settling = partitionsToSettle(settings.partitions, settings.horizon, settleSpan);
            std::string reason;
            if (partitionSeconds * settling <= budget)
                reason = "the defaults fit in";
            else
            {
                // Coarser than the flow's own time scale, edge times would describe another flow than the one the
                // synthesis meets: the partitions go no coarser than this floor, and the cells take the rest.
                const int fewest = partitionsFree ? std::min(settings.partitions,
                                                             fewestPartitions(defaults, settings.horizon, settleSpan))
                                                  : settings.partitions;
                const int floorSettling = partitionsToSettle(fewest, settings.horizon, settleSpan);
                // Then fewer headings, down to one every 15 degrees: a task's cost is its controls', and on the
                // lines of a box a coarser fan loses less than coarser cells do.
                int &headings = problem.vehicle.headings;
                if (!headingsSet_ && headings > kFewestHeadings && partitionSeconds * floorSettling > budget)
                {
                    const int fewer =
                        std::max(kFewestHeadings,
                                 static_cast<int>(std::floor(headings * budget / (partitionSeconds * floorSettling))));
                    partitionSeconds *= static_cast<double>(fewer) / headings;
                    headings = fewer;
                }
                if (cellsFree && partitionSeconds * floorSettling > budget)
                {
                    const auto cells =
                        cellsWithin(settings.cellsX, settings.cellsY, partitionSeconds, budget / floorSettling);
                    partitionSeconds *= static_cast<double>(stateLines(cells.first, cells.second)) /
                                        stateLines(settings.cellsX, settings.cellsY);
                    const double horizon = settings.horizon;
                    const bool ownEdges = settings.maxEdgeDuration == defaults.maxEdgeDuration;
                    const bool ownTolerance = settings.shooter.tolerance == defaults.shotTolerance;
                    defaults = chooseTimeOptimalDefaults(problem, settings.t0, window_, cells);
                    settings.cellsX = cells.first;
                    settings.cellsY = cells.second;
                    settings.horizon = horizon;
                    if (ownEdges)
                        settings.maxEdgeDuration = defaults.maxEdgeDuration;
                    if (ownTolerance)
                        settings.shooter.tolerance = defaults.shotTolerance;
                    if (partitionsFree)
                        settings.partitions = defaults.partitions;
                }
                if (partitionsFree)
                {
                    const int finest = settings.partitions;
                    settings.partitions =
                        std::max(std::min(finest, fewest),
                                 partitionsWithin(finest, settings.horizon, settleSpan, partitionSeconds, budget));
                    // Fewer partitions need not mean coarser edge times: keep the lattice the finest would have.
                    if (settings.partitions < finest && !(settings.timeResolution > 0.0))
                        settings.timeResolution = settings.horizon / finest / 16.0;
                }
                reason = "fitted to";
            }
            partitionSeconds_ = partitionSeconds;
            char text[512];
            std::snprintf(text, sizeof text,
                          "%s the %.3g s limit (build budget %.3g s, %.0f%% of it): partitions %d, cells %d x %d, "
                          "headings %d, ~%.3g s a partition, %d to settle the departures up to %.6g s (measured ~%.3g "
                          "s a partition for partitions %d, cells %d x %d, headings %d, on %zu tasks in %.2f s)",
                          reason.c_str(), timeLimit_, budget, 100.0 * buildFraction_, settings.partitions,
                          settings.cellsX, settings.cellsY, problem.vehicle.headings, partitionSeconds,
                          partitionsToSettle(settings.partitions, settings.horizon, settleSpan), settleSpan,
                          cost.partitionSeconds, firstPartitions, firstCells.first, firstCells.second, firstHeadings,
                          cost.sampled, cost.seconds);
            return text;
        }

        void FlowGraphPlanner::getPlannerData(ompl::base::PlannerData &data) const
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

    }  // namespace glider
}  // namespace ompl
