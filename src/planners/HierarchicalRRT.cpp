#include "ompl_glider/planners/HierarchicalRRT.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include "AsvProblem.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            // Crossings this close to a grid vertex (as a fraction of the line) belong to no line, as in FlowGraph.
            constexpr double kVertexMargin = 1e-3;

            double secondsSince(std::chrono::steady_clock::time_point begin)
            {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            }

            /** A vertex of a stage's forest: a root (one of the kept branches) or the end of a tree edge. */
            struct Vertex
            {
                FlowVehicleState state;
                int parent{-1};
                int root{-1};
                FlowLeg leg;
                bool arrived{false};
            };

            /** The water velocity that carries the vehicle straight towards \a target in the local current \a w,
                or straight at it when the current is too strong to compensate; with the ground speed along it. */
            std::pair<double, double> steer(const Eigen::Vector2d &from, const Eigen::Vector2d &target,
                                            const Eigen::Vector2d &w, double speed)
            {
                const Eigen::Vector2d d = target - from;
                const double length = d.norm();
                if (length <= 0.0)
                    return {0.0, 0.0};
                const Eigen::Vector2d along = d / length;
                const Eigen::Vector2d across = w - w.dot(along) * along;
                const double cross2 = across.squaredNorm();
                if (cross2 >= speed * speed)
                    return {std::atan2(d.y(), d.x()), std::max(0.0, speed + w.dot(along))};
                const double forward = std::sqrt(speed * speed - cross2);
                const Eigen::Vector2d water = forward * along - across;
                return {std::atan2(water.y(), water.x()), forward + w.dot(along)};
            }

            class Stage
            {
            public:
                Stage(const FlowGraph &graph, int fromNode, int target, const EnvironmentPtr &environment)
                    : graph_(graph), target_(target), environment_(environment)
                {
                    const auto &nodes = graph.nodes();
                    for (int node : {fromNode, target})
                        for (int region : nodes[static_cast<std::size_t>(node)].regions)
                            if (std::find(regions_.begin(), regions_.end(), region) == regions_.end())
                                regions_.push_back(region);
                    for (int region : regions_)
                    {
                        const auto &r = graph.regions()[static_cast<std::size_t>(region)];
                        area_.push_back((r.upper - r.lower).prod() + (area_.empty() ? 0.0 : area_.back()));
                    }
                }

                /** Signed distance to the target: the state line (positive on the side of \a reference) or the goal
                    disc (positive outside). */
                std::function<double(const Eigen::Vector3d &)> distance(const Eigen::Vector3d &reference) const
                {
                    const auto &node = graph_.nodes()[static_cast<std::size_t>(target_)];
                    if (target_ == graph_.goalNode())
                    {
                        const Eigen::Vector2d goal = graph_.problem().goal.head<2>();
                        // The crossing is located to within the integrator's tolerance: aim that much inside, so
                        // that it lands within the goal's radius rather than on it.
                        const double tolerance =
                            std::max(0.0, graph_.problem().goalTolerance - 10.0 * graph_.settings().integrator.absTol);
                        return [goal, tolerance](const Eigen::Vector3d &p)
                        { return (p.head<2>() - goal).norm() - tolerance; };
                    }
                    const Eigen::Vector2d a = node.lineA, along = (node.lineB - node.lineA).normalized();
                    auto side = [a, along](const Eigen::Vector3d &p)
                    {
                        const Eigen::Vector2d r = p.head<2>() - a;
                        return along.x() * r.y() - along.y() * r.x();
                    };
                    const double sign = side(reference) < 0.0 ? -1.0 : 1.0;
                    return [side, sign](const Eigen::Vector3d &p) { return sign * side(p); };
                }

                /** True if a crossing of the target's line (or disc) at \a p counts as arriving there. */
                bool arrives(const Eigen::Vector3d &p) const
                {
                    if (target_ == graph_.goalNode())
                        return graph_.atGoal(p);
                    const auto &node = graph_.nodes()[static_cast<std::size_t>(target_)];
                    const Eigen::Vector2d along = node.lineB - node.lineA;
                    const double u = (p.head<2>() - node.lineA).dot(along) / along.squaredNorm();
                    return u >= kVertexMargin && u <= 1.0 - kVertexMargin;
                }

                /** Cut the trajectory before its first sample outside the stage's regions (an edge that leaves
                    them ends at their border, as the RRT's extend step would); true if something of it is left and
                    that is free of obstacles. */
                bool clip(Trajectory &trajectory) const
                {
                    constexpr double slack = 1e-6;
                    auto inside = [&](const Eigen::Vector3d &p)
                    {
                        return std::any_of(regions_.begin(), regions_.end(),
                                           [&](int region)
                                           {
                                               const auto &r = graph_.regions()[static_cast<std::size_t>(region)];
                                               return p.x() >= r.lower.x() - slack && p.x() <= r.upper.x() + slack &&
                                                      p.y() >= r.lower.y() - slack && p.y() <= r.upper.y() + slack;
                                           });
                    };
                    const auto out = std::find_if(trajectory.begin(), trajectory.end(),
                                                  [&](const TrajectoryPoint &sample) { return !inside(sample.p); });
                    trajectory.erase(out, trajectory.end());
                    if (trajectory.size() < 2)
                        return false;
                    std::vector<Eigen::Vector3d> polyline;
                    polyline.reserve(trajectory.size());
                    for (const auto &sample : trajectory)
                        polyline.push_back(sample.p);
                    return !environment_ || environment_->isPathValid(polyline);
                }

                /** A sample: on the target with probability \a bias, else uniform over the regions by area. */
                Eigen::Vector2d sample(std::mt19937_64 &rng, double bias) const
                {
                    std::uniform_real_distribution<double> unit(0.0, 1.0);
                    const double pick = unit(rng);
                    const double u = unit(rng), v = unit(rng);
                    const auto &node = graph_.nodes()[static_cast<std::size_t>(target_)];
                    if (pick < bias)
                    {
                        if (target_ == graph_.goalNode() || !node.hasLine)
                            return node.position.head<2>();
                        return node.lineA + u * (node.lineB - node.lineA);
                    }
                    const double at = v * area_.back();
                    const std::size_t i = static_cast<std::size_t>(
                        std::min<long>(std::upper_bound(area_.begin(), area_.end(), at) - area_.begin(),
                                       static_cast<long>(area_.size()) - 1));
                    const auto &r = graph_.regions()[static_cast<std::size_t>(regions_[i])];
                    const double w = unit(rng);
                    return {r.lower.x() + u * (r.upper.x() - r.lower.x()),
                            r.lower.y() + w * (r.upper.y() - r.lower.y())};
                }

            private:
                const FlowGraph &graph_;
                int target_;
                EnvironmentPtr environment_;
                std::vector<int> regions_;
                std::vector<double> area_;
            };

            SynthesisBranch branchOf(const std::vector<Vertex> &forest, int vertex,
                                     const std::vector<SynthesisBranch> &roots)
            {
                std::vector<const FlowLeg *> legs;
                int v = vertex;
                for (; forest[static_cast<std::size_t>(v)].parent >= 0; v = forest[static_cast<std::size_t>(v)].parent)
                    legs.push_back(&forest[static_cast<std::size_t>(v)].leg);
                SynthesisBranch branch = roots[static_cast<std::size_t>(forest[static_cast<std::size_t>(v)].root)];
                for (auto it = legs.rbegin(); it != legs.rend(); ++it)
                    branch.legs.push_back(**it);
                branch.state = forest[static_cast<std::size_t>(vertex)].state;
                return branch;
            }
        }  // namespace

        SynthesisResult synthesiseRrt(const FlowGraph &graph, const DiscreteSolution &discrete,
                                      const RrtSynthesisSettings &settings, const EnvironmentPtr &environment,
                                      const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            SynthesisResult result;
            if (!discrete.reachable || discrete.nodes.empty())
            {
                result.failure = "the goal cannot be reached on the graph from this departure";
                return result;
            }
            if (graph.kind() != "grid" || graph.problem().vehicle.isGlider())
                throw InputError("HierarchicalRRT: RRT synthesis needs a state-line grid and an ASV");
            const double speed = graph.problem().vehicle.asvSpeed;
            const FlowField &flow = *graph.problem().flow;
            const IntegratorSettings &integrator = graph.settings().integrator;
            const auto count = static_cast<std::size_t>(std::max(1, settings.branches));
            std::vector<SynthesisBranch> beam{{{graph.problem().start, discrete.departure, true}, {}}};
            std::size_t integrations = 0;
            for (std::size_t k = 0; k + 1 < discrete.nodes.size(); ++k)
            {
                const int target = discrete.nodes[k + 1];
                const bool last = target == graph.goalNode();
                const double scheduled = discrete.times[k + 1];
                const Stage stage(graph, discrete.nodes[k], target, environment);
                const auto distance = stage.distance(beam.front().state.p);
                std::vector<Vertex> forest;
                for (std::size_t r = 0; r < beam.size(); ++r)
                    forest.push_back({beam[r].state, -1, static_cast<int>(r), {}});
                std::vector<int> arrivals;
                std::mt19937_64 rng(settings.seed * 1000003ULL + k);
                for (int s = 0; s < settings.samplesPerStage; ++s)
                {
                    if (stop && stop())
                    {
                        result.failure = "stopped by the termination condition during synthesis";
                        break;
                    }
                    const Eigen::Vector2d q = stage.sample(rng, settings.goalBias);
                    std::size_t nearest = 0;
                    double best = std::numeric_limits<double>::infinity();
                    for (std::size_t v = 0; v < forest.size(); ++v)
                    {
                        if (forest[v].arrived)
                            continue;
                        const double d2 = (forest[v].state.p.head<2>() - q).squaredNorm();
                        if (d2 < best)
                        {
                            best = d2;
                            nearest = v;
                        }
                    }
                    const FlowVehicleState from = forest[nearest].state;
                    Eigen::Vector2d current = Eigen::Vector2d::Zero();
                    try
                    {
                        current = flow.velocity(from.p, from.t).head<2>();
                    }
                    catch (const OutOfDomainError &)
                    {
                        continue;
                    }
                    const auto [heading, ground] = steer(from.p.head<2>(), q, current, speed);
                    const double length = std::sqrt(best);
                    const double duration =
                        ground > 0.0 ? std::min(settings.maxEdgeDuration, length / ground) : settings.maxEdgeDuration;
                    if (!(duration > 0.0))
                        continue;
                    FlowLeg leg;
                    leg.startTime = from.t;
                    leg.trim.heading = heading;
                    bool crossed = false;
                    ++integrations;
                    try
                    {
                        crossed = integrateUntil(flow, AsvModel(speed).waterVelocity(heading), from.p, from.t, duration,
                                                 distance, leg.trajectory, integrator);
                    }
                    catch (const OutOfDomainError &)
                    {
                        continue;
                    }
                    const std::size_t integrated = leg.trajectory.size();
                    if (!stage.clip(leg.trajectory))
                        continue;
                    crossed = crossed && leg.trajectory.size() == integrated;
                    const Eigen::Vector3d end = leg.trajectory.back().p;
                    if (crossed && !stage.arrives(end))
                        continue;
                    leg.duration = leg.trajectory.back().t - leg.startTime;
                    forest.push_back({{end, leg.trajectory.back().t, true},
                                      static_cast<int>(nearest),
                                      forest[nearest].root,
                                      std::move(leg),
                                      crossed});
                    if (crossed)
                        arrivals.push_back(static_cast<int>(forest.size()) - 1);
                }
                if (arrivals.empty())
                {
                    if (result.failure.empty())
                        result.failure = "the RRT found no path from " +
                                         graph.nodes()[static_cast<std::size_t>(discrete.nodes[k])].name + " to " +
                                         graph.nodes()[static_cast<std::size_t>(target)].name + " (stage " +
                                         std::to_string(k + 1) + " of " + std::to_string(discrete.nodes.size() - 1) +
                                         ") in " + std::to_string(settings.samplesPerStage) + " samples";
                    break;
                }
                // Thesis 7.3: keep the arrivals closest to the schedule; at the goal the fastest wins.
                auto score = [&](int v)
                {
                    const double t = forest[static_cast<std::size_t>(v)].state.t;
                    return last ? t : std::abs(t - scheduled);
                };
                std::stable_sort(arrivals.begin(), arrivals.end(), [&](int a, int b) { return score(a) < score(b); });
                if (arrivals.size() > count)
                    arrivals.resize(count);
                std::vector<SynthesisBranch> next;
                for (int v : arrivals)
                    next.push_back(branchOf(forest, v, beam));
                beam = std::move(next);
                result.stages = k + 1;
                if (!result.failure.empty())
                    break;
            }
            result.reached = result.stages + 1 == discrete.nodes.size() && result.failure.empty();
            result.best = beam.front();
            result.integrations = integrations;
            result.seconds = secondsSince(begin);
            return result;
        }

        HierarchicalRRT::HierarchicalRRT(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow,
                                         EnvironmentPtr environment, const FlowGraphVehicle &vehicle)
            : ompl::base::Planner(si, "HierarchicalRRT"),
              flow_(std::move(flow)),
              environment_(std::move(environment)),
              vehicle_(vehicle)
        {
            if (!flow_)
                throw InputError("HierarchicalRRT: no flow field given");
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = false;
            graphSettings_.kind = "grid";
            auto &p = params();
            p.declareParam<std::string>(
                "cells",
                [this](const std::string &v)
                {
                    int nx = 0, ny = 0;
                    char comma = 0;
                    std::istringstream in(v);
                    if (v == "auto")
                        nx = ny = 0;
                    else if (!(in >> nx >> comma >> ny) || comma != ',' || nx < 1 || ny < 1 || !in.eof())
                        throw InputError("HierarchicalRRT: parameter 'cells': '" + v +
                                         "' is not two positive integers nx,ny");
                    graphSettings_.cellsX = nx;
                    graphSettings_.cellsY = ny;
                },
                [this]
                {
                    return graphSettings_.cellsX == 0
                               ? std::string("auto")
                               : std::to_string(graphSettings_.cellsX) + "," + std::to_string(graphSettings_.cellsY);
                });
            p.declareParam<int>(
                "partitions", [this](int v) { graphSettings_.partitions = v; },
                [this] { return graphSettings_.partitions; });
            p.declareParam<double>(
                "horizon_s", [this](double v) { graphSettings_.horizon = v; },
                [this] { return graphSettings_.horizon; });
            p.declareParam<int>(
                "headings", [this](int v) { vehicle_.headings = v; }, [this] { return vehicle_.headings; });
            p.declareParam<double>(
                "max_edge_duration_s", [this](double v) { graphSettings_.maxEdgeDuration = v; },
                [this] { return graphSettings_.maxEdgeDuration; });
            p.declareParam<double>(
                "merge_tolerance_s", [this](double v) { graphSettings_.mergeTolerance = v; },
                [this] { return graphSettings_.mergeTolerance; });
            p.declareParam<unsigned>(
                "threads", [this](unsigned v) { graphSettings_.threads = v; },
                [this] { return graphSettings_.threads; });
            p.declareParam<int>(
                "branches",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError("HierarchicalRRT: parameter 'branches': must be at least 1");
                    synthesisSettings_.branches = v;
                },
                [this] { return synthesisSettings_.branches; });
            p.declareParam<int>(
                "rrt_samples",
                [this](int v)
                {
                    if (v < 1)
                        throw InputError("HierarchicalRRT: parameter 'rrt_samples': must be at least 1");
                    synthesisSettings_.samplesPerStage = v;
                },
                [this] { return synthesisSettings_.samplesPerStage; });
            p.declareParam<double>(
                "rrt_edge_duration_s",
                [this](double v)
                {
                    if (!(v > 0.0) || !std::isfinite(v))
                        throw InputError("HierarchicalRRT: parameter 'rrt_edge_duration_s': must be positive");
                    synthesisSettings_.maxEdgeDuration = v;
                },
                [this] { return synthesisSettings_.maxEdgeDuration; });
            p.declareParam<double>(
                "rrt_goal_bias",
                [this](double v)
                {
                    if (!(v >= 0.0 && v <= 1.0))
                        throw InputError("HierarchicalRRT: parameter 'rrt_goal_bias': must lie in [0, 1]");
                    synthesisSettings_.goalBias = v;
                },
                [this] { return synthesisSettings_.goalBias; });
            p.declareParam<unsigned long>(
                "seed", [this](unsigned long v) { synthesisSettings_.seed = v; },
                [this] { return synthesisSettings_.seed; });
            p.declareParam<double>(
                "departure_s", [this](double v) { departure_ = v; }, [this] { return departure_; });
            p.declareParam<bool>(
                "obstacles_in_graph", [this](bool v) { obstaclesInGraph_ = v; }, [this] { return obstaclesInGraph_; });
        }

        HierarchicalRRT::~HierarchicalRRT() = default;

        void HierarchicalRRT::clear()
        {
            ompl::base::Planner::clear();
            graph_.reset();
            discrete_ = DiscreteSolution();
            plan_ = Plan();
        }

        ompl::base::PlannerStatus HierarchicalRRT::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto begin = std::chrono::steady_clock::now();
            plan_ = Plan();
            plan_.planner = getName();
            auto query = detail::asvProblem(si_, pis_.nextStart(), pdef_->getGoal());
            if (!query || vehicle_.isGlider())
            {
                OMPL_ERROR("%s: needs an ASV on a RealVectorStateSpace, a start and a sampleable goal region",
                           getName().c_str());
                plan_.failureReason = "HierarchicalRRT needs an ASV on a RealVectorStateSpace, a start and a goal";
                return ompl::base::PlannerStatus::INVALID_GOAL;
            }
            FlowGraphProblem problem = *query;
            problem.flow = flow_;
            problem.environment = obstaclesInGraph_ ? environment_ : nullptr;
            problem.vehicle = vehicle_;

            FlowGraphSettings settings = graphSettings_;
            settings.kind = "grid";
            settings.t0 = departure_;
            if (!flow_->isTimeVarying())
                settings.partitions = 1;
            const StopRequest stop = [&ptc] { return ptc.eval(); };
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
            plan_.stats["build_time_s"] = graph_->stats().buildSeconds;
            if (!graph_->stats().complete)
            {
                plan_.failureReason = "stopped by the termination condition while building the graph";
                return ompl::base::PlannerStatus::TIMEOUT;
            }
            discrete_ = solveDiscrete(*graph_, departure_, std::nullopt, stop);
            if (!discrete_.reachable)
            {
                plan_.failureReason = ptc.eval() ? "stopped by the termination condition before solving"
                                                 : "the goal cannot be reached on the graph from this departure";
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }
            const SynthesisResult synthesis = synthesiseRrt(*graph_, discrete_, synthesisSettings_, environment_, stop);
            const double buildSeconds = graph_->stats().buildSeconds;
            plan_ = assembleFlowPlan(*graph_, discrete_, synthesis.best, synthesis.reached, getName());
            plan_.failureReason = synthesis.failure;
            plan_.stats["build_time_s"] = buildSeconds;
            plan_.stats["tdsp_solve_time_s"] = discrete_.solveSeconds;
            plan_.stats["synthesis_time_s"] = synthesis.seconds;
            plan_.stats["synthesis_integrations"] = static_cast<double>(synthesis.integrations);
            plan_.stats["synthesis_stages"] = static_cast<double>(synthesis.stages);
            plan_.stats["branches"] = synthesisSettings_.branches;
            plan_.stats["rrt_samples"] = synthesisSettings_.samplesPerStage;
            plan_.stats["solve_time_s"] = secondsSince(begin);
            if (plan_.waypoints.size() < 2)
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            detail::addPlanPath(si_, pdef_, plan_, problem.goal, synthesis.reached, getName());
            return synthesis.reached ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                     : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
    }  // namespace glider
}  // namespace ompl
