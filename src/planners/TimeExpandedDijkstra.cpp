#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include "AsvProblem.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kInfinity = std::numeric_limits<double>::infinity();

            /** How a (node, step) label was reached: from which label, by a move (heading held for tau) or a wait. */
            struct Label
            {
                long step{0};
                long parent{-1};
                double heading{0.0};
                double tau{0.0};
                bool wait{false};
            };

            /** The heading that carries the vessel straight from p to q in the current w, and the travel time, or
                +infinity when the current cannot be stemmed across the line. */
            std::pair<double, double> straightMove(const Eigen::Vector2d &p, const Eigen::Vector2d &q,
                                                   const Eigen::Vector2d &w, double speed)
            {
                const Eigen::Vector2d d = q - p;
                const double length = d.norm();
                const Eigen::Vector2d along = d / length;
                const Eigen::Vector2d across = w - w.dot(along) * along;
                if (across.squaredNorm() >= speed * speed)
                    return {0.0, kInfinity};
                const double forward = std::sqrt(speed * speed - across.squaredNorm());
                const double ground = forward + w.dot(along);
                if (!(ground > 0.0))
                    return {0.0, kInfinity};
                const Eigen::Vector2d water = forward * along - across;
                return {std::atan2(water.y(), water.x()), length / ground};
            }
        }  // namespace

        TimeExpandedResult planTimeExpanded(const FlowGraphProblem &problem, double departure,
                                            const TimeExpandedSettings &settings, const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            if (settings.cellsX < 1 || settings.cellsY < 1 || !(settings.timeStep > 0.0) || !(settings.horizon > 0.0) ||
                settings.moveRadius < 1 || !problem.flow)
                throw InputError(
                    "TimeExpandedDijkstra: cells, time step, horizon and move radius must be positive "
                    "and a flow given");
            const double speed = problem.vehicle.asvSpeed;
            const FlowField &flow = *problem.flow;
            const auto &env = problem.environment;
            const int nx = settings.cellsX, ny = settings.cellsY;
            const double dx = (problem.upper.x() - problem.lower.x()) / nx;
            const double dy = (problem.upper.y() - problem.lower.y()) / ny;
            const long cells = static_cast<long>(nx) * ny;
            const long source = cells;
            const long steps = static_cast<long>(std::ceil(settings.horizon / settings.timeStep));
            const bool timeInvariant = !flow.isTimeVarying();
            const double dt = settings.timeStep;
            const Eigen::Vector2d goal = problem.goal.head<2>();

            std::vector<std::pair<int, int>> offsets;
            for (int di = -settings.moveRadius; di <= settings.moveRadius; ++di)
                for (int dj = -settings.moveRadius; dj <= settings.moveRadius; ++dj)
                    if (std::gcd(std::abs(di), std::abs(dj)) == 1)
                        offsets.push_back({di, dj});
            const double reach = settings.moveRadius * std::hypot(dx, dy);
            auto position = [&](long node) -> Eigen::Vector2d
            {
                if (node == source)
                    return problem.start.head<2>();
                return {problem.lower.x() + (static_cast<double>(node % nx) + 0.5) * dx,
                        problem.lower.y() + (static_cast<double>(node / nx) + 0.5) * dy};
            };
            auto free = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
                return !env ||
                       env->isPathValid({Eigen::Vector3d(a.x(), a.y(), 0.0), Eigen::Vector3d(b.x(), b.y(), 0.0)});
            };
            // The environment is static: a lattice move is checked once, whatever its departure.
            std::vector<signed char> moveFree(static_cast<std::size_t>(cells * static_cast<long>(offsets.size())), -1);
            auto current = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b, double t)
            {
                // The current averaged over the move's ends and middle at its departure.
                Eigen::Vector2d w = Eigen::Vector2d::Zero();
                for (const Eigen::Vector2d &p : {a, Eigen::Vector2d(0.5 * (a + b)), b})
                    w += flow.velocity(Eigen::Vector3d(p.x(), p.y(), problem.start.z()), t).head<2>();
                return Eigen::Vector2d(w / 3.0);
            };

            const long stride = timeInvariant ? 0 : steps + 1;
            auto key = [&](long node, long step) { return timeInvariant ? node : node * stride + step; };
            auto nodeOf = [&](long k) { return timeInvariant ? k : k / stride; };
            std::unordered_map<long, Label> labels;
            std::unordered_map<long, bool> settled;
            std::vector<std::vector<long>> buckets(static_cast<std::size_t>(steps + 1));
            auto offer = [&](long node, long step, const Label &label)
            {
                if (step > steps)
                    return;
                const long k = key(node, step);
                const auto it = labels.find(k);
                if (it != labels.end() && it->second.step <= step)
                    return;
                Label l = label;
                l.step = step;
                labels[k] = l;
                buckets[static_cast<std::size_t>(step)].push_back(k);
            };
            TimeExpandedResult result;
            labels[key(source, 0)] = Label{};
            buckets[0].push_back(key(source, 0));
            double goalArrival = kInfinity;
            Label goalLabel;
            for (long step = 0; step <= steps && departure + static_cast<double>(step) * dt < goalArrival; ++step)
            {
                if (stop && stop())
                {
                    result.failure = "stopped by the termination condition";
                    break;
                }
                for (std::size_t b = 0; b < buckets[static_cast<std::size_t>(step)].size(); ++b)
                {
                    const long k = buckets[static_cast<std::size_t>(step)][b];
                    if (labels[k].step != step || settled[k])
                        continue;
                    settled[k] = true;
                    ++result.settled;
                    const long node = nodeOf(k);
                    const Eigen::Vector2d p = position(node);
                    const double t = departure + static_cast<double>(step) * dt;
                    try
                    {
                        if ((p - goal).norm() <= problem.goalTolerance)
                        {
                            if (t < goalArrival)
                            {
                                goalArrival = t;
                                goalLabel = Label{step, k, 0.0, 0.0, false};
                            }
                            continue;
                        }
                        if ((goal - p).norm() <= reach && free(p, goal))
                        {
                            const auto [heading, tau] = straightMove(p, goal, current(p, goal, t), speed);
                            if (t + tau < goalArrival)
                            {
                                goalArrival = t + tau;
                                goalLabel = Label{step, k, heading, tau, false};
                            }
                        }
                        const long ci = node == source ? std::clamp(static_cast<long>((p.x() - problem.lower.x()) / dx),
                                                                    0L, static_cast<long>(nx) - 1)
                                                       : node % nx;
                        const long cj = node == source ? std::clamp(static_cast<long>((p.y() - problem.lower.y()) / dy),
                                                                    0L, static_cast<long>(ny) - 1)
                                                       : node / nx;
                        for (std::size_t o = 0; o <= offsets.size(); ++o)
                        {
                            // The source also moves to the centre of its own cell.
                            if (o == offsets.size() && node != source)
                                break;
                            const long i = ci + (o < offsets.size() ? offsets[o].first : 0);
                            const long j = cj + (o < offsets.size() ? offsets[o].second : 0);
                            if (i < 0 || j < 0 || i >= nx || j >= ny)
                                continue;
                            const long next = j * nx + i;
                            const Eigen::Vector2d q = position(next);
                            if (node == source)
                            {
                                if (!free(p, q))
                                    continue;
                            }
                            else
                            {
                                auto &cached = moveFree[static_cast<std::size_t>(
                                    node * static_cast<long>(offsets.size()) + static_cast<long>(o))];
                                if (cached < 0)
                                    cached = free(p, q) ? 1 : 0;
                                if (cached == 0)
                                    continue;
                            }
                            const auto [heading, tau] = straightMove(p, q, current(p, q, t), speed);
                            if (!std::isfinite(tau))
                                continue;
                            const long arrival = step + std::max(1L, static_cast<long>(std::ceil(tau / dt - 1e-9)));
                            offer(next, arrival, Label{0, k, heading, tau, false});
                        }
                        // Waiting is station keeping: only where the vessel can stem the current.
                        if (!timeInvariant &&
                            flow.velocity(Eigen::Vector3d(p.x(), p.y(), problem.start.z()), t).head<2>().norm() < speed)
                        {
                            const Eigen::Vector2d w =
                                flow.velocity(Eigen::Vector3d(p.x(), p.y(), problem.start.z()), t).head<2>();
                            offer(node, step + 1, Label{0, k, std::atan2(-w.y(), -w.x()), dt, true});
                        }
                    }
                    catch (const OutOfDomainError &)
                    {
                        continue;
                    }
                }
            }
            result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            Plan &plan = result.plan;
            plan.planner = "TimeExpandedDijkstra";
            plan.objective = "time";
            plan.vehicle = "asv";
            plan.departureTime = departure;
            plan.stats["te_settled"] = static_cast<double>(result.settled);
            plan.stats["te_cells_x"] = nx;
            plan.stats["te_cells_y"] = ny;
            plan.stats["te_time_step_s"] = dt;
            plan.stats["te_move_radius"] = settings.moveRadius;
            plan.stats["solve_time_s"] = result.seconds;
            if (!std::isfinite(goalArrival))
            {
                if (result.failure.empty())
                    result.failure = "the goal cannot be reached within the horizon on this grid";
                plan.failureReason = result.failure;
                return result;
            }
            result.reached = true;
            result.travelTime = goalArrival - departure;
            plan.stats["te_travel_time_s"] = result.travelTime;

            // The actions from the start: the final move to the goal, then back through the labels.
            std::vector<Label> actions;
            if (goalLabel.tau > 0.0)
                actions.push_back(goalLabel);
            for (long k = goalLabel.parent; labels[k].parent >= 0; k = labels[k].parent)
                actions.push_back(labels[k]);
            std::reverse(actions.begin(), actions.end());
            // Executed open loop, each move as soon as the previous one ends, as a vessel would.
            IntegratorSettings integrator;
            integrator.holdDepth = true;
            integrator.maxStep = std::min(dt, 0.05 * std::min(dx, dy) / speed);
            integrator.initialStep = std::min(integrator.initialStep, integrator.maxStep);
            const AsvModel asv(speed);
            PlanWaypoint waypoint;
            waypoint.t = departure;
            waypoint.state.position = problem.start;
            plan.waypoints.push_back(waypoint);
            try
            {
                for (const auto &action : actions)
                {
                    PlanSegment segment;
                    segment.startTime = waypoint.t;
                    segment.duration = action.tau;
                    segment.from = waypoint.state.position;
                    segment.trim.heading = action.heading;
                    const Trajectory piece =
                        integrateConstantVelocity(flow, asv.waterVelocity(action.heading), segment.from,
                                                  segment.startTime, action.tau, integrator);
                    segment.to = piece.back().p;
                    plan.trajectory.insert(plan.trajectory.end(), piece.begin() + (plan.trajectory.empty() ? 0 : 1),
                                           piece.end());
                    plan.segments.push_back(segment);
                    waypoint.t += action.tau;
                    waypoint.state.position = segment.to;
                    waypoint.state.attitude.heading = action.heading;
                    plan.waypoints.push_back(waypoint);
                }
            }
            catch (const OutOfDomainError &e)
            {
                plan.failureReason = std::string("the open-loop execution left the flow's domain: ") + e.what();
            }
            const double miss = (plan.waypoints.back().state.position.head<2>() - goal).norm();
            plan.stats["replay_miss_m"] = miss;
            plan.solved = plan.failureReason.empty() && miss <= problem.goalTolerance + 1e-6;
            plan.approximate = !plan.solved;
            if (!plan.solved && plan.failureReason.empty())
                plan.failureReason = "the open-loop execution ends " + std::to_string(miss) + " m from the goal";
            return result;
        }

        TimeExpandedDijkstra::TimeExpandedDijkstra(const ompl::base::SpaceInformationPtr &si, FlowFieldPtr flow,
                                                   EnvironmentPtr environment, double speed)
            : ompl::base::Planner(si, "TimeExpandedDijkstra"),
              flow_(std::move(flow)),
              environment_(std::move(environment)),
              speed_(speed)
        {
            if (!flow_ || !(speed_ > 0.0))
                throw InputError("TimeExpandedDijkstra: needs a flow field and a positive speed");
            specs_.approximateSolutions = true;
            auto &p = params();
            auto positive = [](const std::string &name, double v)
            {
                if (!(v > 0.0) || !std::isfinite(v))
                    throw InputError("TimeExpandedDijkstra: parameter '" + name + "': must be positive");
                return v;
            };
            p.declareParam<int>(
                "cells_x", [this, positive](int v) { settings_.cellsX = static_cast<int>(positive("cells_x", v)); },
                [this] { return settings_.cellsX; });
            p.declareParam<int>(
                "cells_y", [this, positive](int v) { settings_.cellsY = static_cast<int>(positive("cells_y", v)); },
                [this] { return settings_.cellsY; });
            p.declareParam<double>(
                "time_step_s", [this, positive](double v) { settings_.timeStep = positive("time_step_s", v); },
                [this] { return settings_.timeStep; });
            p.declareParam<double>(
                "horizon_s", [this, positive](double v) { settings_.horizon = positive("horizon_s", v); },
                [this] { return settings_.horizon; });
            p.declareParam<int>(
                "move_radius",
                [this, positive](int v) { settings_.moveRadius = static_cast<int>(positive("move_radius", v)); },
                [this] { return settings_.moveRadius; });
            p.declareParam<double>(
                "departure_s", [this](double v) { departure_ = v; }, [this] { return departure_; });
        }

        void TimeExpandedDijkstra::clear()
        {
            ompl::base::Planner::clear();
            result_ = TimeExpandedResult();
        }

        ompl::base::PlannerStatus TimeExpandedDijkstra::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            result_ = TimeExpandedResult();
            auto query = detail::asvProblem(si_, pis_.nextStart(), pdef_->getGoal());
            if (!query)
            {
                OMPL_ERROR("%s: needs a RealVectorStateSpace, a start and a sampleable goal region", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_GOAL;
            }
            query->flow = flow_;
            query->environment = environment_;
            query->vehicle.asvSpeed = speed_;
            result_ = planTimeExpanded(*query, departure_, settings_, [&ptc] { return ptc.eval(); });
            if (!result_.reached || result_.plan.waypoints.size() < 2)
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            detail::addPlanPath(si_, pdef_, result_.plan, query->goal, result_.plan.solved, getName());
            return result_.plan.solved ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                       : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
    }  // namespace glider
}  // namespace ompl
