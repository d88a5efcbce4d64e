#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>
#include "ompl_glider/planners/ParamRanges.hpp"
#include "ompl_glider/steer/Plan.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"
#include "ompl_glider/tdsp/FlowGraph.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Bounds, start, goal and goal radius of an ASV query (x y [z] on a RealVectorStateSpace), or nothing
                when the space, the start or the goal does not fit. */
            std::optional<FlowGraphProblem> asvProblem(const ompl::base::SpaceInformationPtr &si,
                                                       const ompl::base::State *start,
                                                       const ompl::base::GoalPtr &goalPtr)
            {
                const auto *space = dynamic_cast<const ompl::base::RealVectorStateSpace *>(si->getStateSpace().get());
                auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(goalPtr.get());
                if (!space || !start || !goal || !goal->canSample())
                    return std::nullopt;
                const unsigned dims = std::min(3u, space->getDimension());
                auto position = [dims](const ompl::base::State *state)
                {
                    const auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    Eigen::Vector3d p = Eigen::Vector3d::Zero();
                    for (unsigned i = 0; i < dims; ++i)
                        p[i] = values[i];
                    return p;
                };
                FlowGraphProblem problem;
                for (unsigned i = 0; i < dims; ++i)
                {
                    problem.lower[i] = space->getBounds().low[i];
                    problem.upper[i] = space->getBounds().high[i];
                }
                problem.start = position(start);
                ompl::base::State *goalState = si->allocState();
                goal->sampleGoal(goalState);
                problem.goal = position(goalState);
                si->freeState(goalState);
                problem.goalTolerance = goal->getThreshold();
                return problem;
            }

            /** Give the plan's waypoints to the problem definition as a path: exact when \a reached, else
                approximate with the end's distance from the goal. */
            void addPlanPath(const ompl::base::SpaceInformationPtr &si, const ompl::base::ProblemDefinitionPtr &pdef,
                             const Plan &plan, const Eigen::Vector3d &goal, bool reached, const std::string &name)
            {
                const unsigned dims =
                    std::min(3u, si->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getDimension());
                auto path = std::make_shared<ompl::geometric::PathGeometric>(si);
                for (const auto &waypoint : plan.waypoints)
                {
                    ompl::base::State *state = si->allocState();
                    auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    for (unsigned i = 0; i < dims; ++i)
                        values[i] = waypoint.state.position[i];
                    path->append(state);
                    si->freeState(state);
                }
                Eigen::Vector3d miss = plan.waypoints.back().state.position - goal;
                miss.z() = 0.0;
                pdef->addSolutionPath(path, !reached, reached ? 0.0 : miss.norm(), name);
            }
        }  // namespace

        namespace
        {
            constexpr double kInfinity = std::numeric_limits<double>::infinity();

            /** When a (node, time bucket) label is reached (s), from which label, by which move (heading held for
                tau). */
            struct Label
            {
                double time{0.0};
                long parent{-1};
                double heading{0.0};
                double tau{0.0};
                bool settled{false};
            };

            /** One move of the lattice path: its target (a cell centre or the goal) and the search's estimate of it. */
            struct Move
            {
                Eigen::Vector2d target;
                double heading{0.0};
                double tau{0.0};
            };

            /** The heading that carries the vessel straight from p to q in the current w, and the travel time, or
                +infinity when the current cannot be stemmed across the line. */
            std::pair<double, double> straightMove(const Eigen::Vector2d &p, const Eigen::Vector2d &q,
                                                   const Eigen::Vector2d &w, double speed)
            {
                const Eigen::Vector2d d = q - p;
                const double length = d.norm();
                if (!(length > 0.0))
                    return {0.0, kInfinity};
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

            /** The current averaged over a move's ends and middle at its departure: the search's model of a move. */
            Eigen::Vector2d averagedCurrent(const FlowField &flow, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                            double z, double t)
            {
                Eigen::Vector2d w = Eigen::Vector2d::Zero();
                for (const Eigen::Vector2d &p : {a, Eigen::Vector2d(0.5 * (a + b)), b})
                    w += flow.velocity(Eigen::Vector3d(p.x(), p.y(), z), t).head<2>();
                return w / 3.0;
            }

            std::string where(const Eigen::Vector2d &p)
            {
                return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
            }

            /** The vessel executing a lattice path: where it is, when, and the plan it has flown so far. */
            class PathExecutor
            {
            public:
                PathExecutor(const FlowGraphProblem &problem, double departure, double cell, double horizon,
                             TimeExpandedResult &result)
                    : problem_(problem),
                      departure_(departure),
                      speed_(problem.vehicle.asvSpeed),
                      asv_(speed_),
                      shooting_(shooterSettings(problem, cell, horizon)),
                      shooter_(asv_, problem.flow, problem.environment, shooting_),
                      z_(problem.start.z()),
                      result_(result),
                      plan_(result.plan)
                {
                    waypoint_.t = departure;
                    waypoint_.state.position = problem.start;
                    plan_.waypoints.push_back(waypoint_);
                }

                /** How close to a cell centre a shot lands. */
                double tolerance() const { return shooting_.tolerance; }

                double distanceTo(const Eigen::Vector2d &target) const
                {
                    return (waypoint_.state.position.head<2>() - target).norm();
                }

                /** Shoot from where the vessel is onto \a target and fly the shot; false when none reaches it. */
                bool shootAt(const Eigen::Vector2d &target)
                {
                    Shot shot = shooter_.shoot(waypoint_.state.position, Eigen::Vector3d(target.x(), target.y(), z_),
                                               waypoint_.t);
                    if (!shot.feasible())
                        return false;
                    ++result_.shots;
                    append(shot.trim.heading, shot.trajectory);
                    return true;
                }

                // One open-loop move by the search's model from where the vessel is, or with the search's own heading
                // and duration when the model sees no way there now. Returns why it cannot be made, or "".
                std::string reaim(const Move &move)
                {
                    const FlowField &flow = *problem_.flow;
                    const Eigen::Vector2d p = waypoint_.state.position.head<2>();
                    auto [heading, tau] =
                        straightMove(p, move.target, averagedCurrent(flow, p, move.target, z_, waypoint_.t), speed_);
                    if (!std::isfinite(tau))
                    {
                        heading = move.heading;
                        tau = move.tau;
                    }
                    if (!(tau > 0.0))
                        return "no shot reaches " + where(move.target) + " and the current there cannot be stemmed";
                    ++result_.openLoopMoves;
                    const Trajectory piece =
                        integrateConstantVelocity(flow, asv_.waterVelocity(heading), waypoint_.state.position,
                                                  waypoint_.t, tau, shooting_.integrator);
                    std::vector<Eigen::Vector3d> polyline;
                    for (const auto &sample : piece)
                        polyline.push_back(sample.p);
                    if (problem_.environment && !problem_.environment->isPathValid(polyline))
                        return "no shot reaches " + where(move.target) + " and the open-loop move there collides";
                    append(heading, piece);
                    return "";
                }

                /** From every waypoint one shot straight onto \a goal: the earliest arrival replaces the rest. */
                void shortcut(const Eigen::Vector2d &goal)
                {
                    const Eigen::Vector3d aim(goal.x(), goal.y(), z_);
                    std::optional<std::pair<std::size_t, Shot>> best;
                    double arrival = waypoint_.t;
                    for (std::size_t k = 0; k + 1 < plan_.waypoints.size(); ++k)
                    {
                        const PlanWaypoint &from = plan_.waypoints[k];
                        auto offer = [&](Shot shot)
                        {
                            if (!shot.feasible() || !(from.t + shot.duration < arrival) ||
                                (shot.trajectory.back().p - aim).head<2>().norm() > problem_.goalTolerance)
                                return false;
                            arrival = from.t + shot.duration;
                            best = std::make_pair(k, std::move(shot));
                            return true;
                        };
                        const Shot centre = shooter_.shoot(from.state.position, aim, from.t);
                        if (!centre.feasible())
                            continue;
                        offer(centre);
                        offer(shooter_.shoot(from.state.position,
                                             nearSideOfGoal(from.state.position, centre.trajectory.back().p,
                                                            asv_.waterVelocity(centre.trim.heading), centre.duration,
                                                            aim, problem_.goalTolerance),
                                             from.t));
                    }
                    if (!best)
                        return;
                    const std::size_t k = best->first;
                    waypoint_ = plan_.waypoints[k];
                    plan_.waypoints.resize(k + 1);
                    plan_.segments.resize(k);
                    while (!plan_.trajectory.empty() && plan_.trajectory.back().t > waypoint_.t)
                        plan_.trajectory.pop_back();
                    plan_.energy.hotel = asv_.hotelW() * (waypoint_.t - departure_);
                    ++result_.shots;
                    ++result_.shortcuts;
                    append(best->second.trim.heading, best->second.trajectory);
                }

            private:
                static ShooterSettings shooterSettings(const FlowGraphProblem &problem, double cell, double horizon)
                {
                    ShooterSettings shooting;
                    // Landing errors at cell centres are taken up by the next shot; the goal's needs the margin.
                    shooting.tolerance = 0.01 * std::min(problem.goalTolerance, cell);
                    shooting.maxDuration = horizon;
                    // Samples dense enough to draw the path and to check it against the environment.
                    shooting.integrator.maxStep = 0.05 * cell / problem.vehicle.asvSpeed;
                    shooting.integrator.initialStep =
                        std::min(shooting.integrator.initialStep, shooting.integrator.maxStep);
                    return shooting;
                }

                void append(double heading, const Trajectory &piece)
                {
                    PlanSegment segment;
                    segment.startTime = waypoint_.t;
                    segment.duration = piece.back().t - piece.front().t;
                    segment.from = waypoint_.state.position;
                    segment.to = piece.back().p;
                    segment.trim.heading = heading;
                    plan_.trajectory.insert(plan_.trajectory.end(), piece.begin() + (plan_.trajectory.empty() ? 0 : 1),
                                            piece.end());
                    plan_.segments.push_back(segment);
                    plan_.energy.hotel += asv_.hotelW() * segment.duration;
                    waypoint_.t += segment.duration;
                    waypoint_.state.position = segment.to;
                    waypoint_.state.attitude.heading = heading;
                    plan_.waypoints.push_back(waypoint_);
                }

                const FlowGraphProblem &problem_;
                const double departure_;
                const double speed_;
                const AsvModel asv_;
                const ShooterSettings shooting_;
                const HeadingShooter shooter_;
                const double z_;
                TimeExpandedResult &result_;
                Plan &plan_;
                PlanWaypoint waypoint_;
            };

            /** Execute the lattice path in the flow as a vessel would, closed loop: the search's straight moves in
                an averaged current are only estimates, and held open loop their errors add up along the path (1.8 to
                3.3 m of miss in the 6.3.1 vortices). So each move is shot from where the vessel actually is, at the
                time it is there, onto its target; the vessel departs as soon as it arrives. Moves are never skipped,
                even when a later target could be shot: a loiter (out and back) keeps the schedule that the search
                chose. When a target cannot be shot (the shooter seeds from the currents at the two ends, which in a
                vortex may both exceed the vessel's speed where their average does not), the vessel re-aims by the
                search's own model from where it is, and the next shot takes up the deviation. The goal is approached
                the same way when the path ends outside its disc. */
            void execute(const FlowGraphProblem &problem, double departure, const std::vector<Move> &moves, double cell,
                         double horizon, bool shortcut, const StopRequest &stop, TimeExpandedResult &result)
            {
                PathExecutor vessel(problem, departure, cell, horizon, result);
                const Eigen::Vector2d goal = problem.goal.head<2>();
                Plan &plan = result.plan;
                try
                {
                    for (std::size_t i = 0; i < moves.size() && plan.failureReason.empty(); ++i)
                    {
                        if (stop && stop())
                        {
                            plan.failureReason = "stopped by the termination condition while executing the path";
                            break;
                        }
                        // The start may sit on its cell's centre: nothing to shoot.
                        if (vessel.distanceTo(moves[i].target) > vessel.tolerance() && !vessel.shootAt(moves[i].target))
                            plan.failureReason = vessel.reaim(moves[i]);
                    }
                    // A few re-aimed approaches: each lands closer, as the model's error shrinks with the distance.
                    for (int attempt = 0;
                         attempt < 3 && plan.failureReason.empty() && vessel.distanceTo(goal) > problem.goalTolerance;
                         ++attempt)
                        if (!vessel.shootAt(goal))
                            plan.failureReason = vessel.reaim(Move{goal, 0.0, 0.0});
                    // Lattice moves turn between a few dozen headings at cell centres; in a current uniform in space
                    // the fastest path holds one heading (Zermelo). So from every waypoint one shot straight onto the
                    // goal (the shooter checks the environment) and the earliest arrival replaces the rest.
                    if (shortcut && plan.failureReason.empty() && vessel.distanceTo(goal) <= problem.goalTolerance &&
                        !(stop && stop()))
                        vessel.shortcut(goal);
                }
                catch (const OutOfDomainError &e)
                {
                    plan.failureReason = std::string("the execution left the flow's domain: ") + e.what();
                }
                const double miss = vessel.distanceTo(goal);
                result.executedTime = plan.duration();
                plan.stats.set(PlanStat::ReplayMiss, miss);
                plan.stats.set(PlanStat::TeExecutedTime, result.executedTime);
                plan.stats.set(PlanStat::TeShots, static_cast<double>(result.shots));
                plan.stats.set(PlanStat::TeOpenLoopMoves, static_cast<double>(result.openLoopMoves));
                plan.stats.set(PlanStat::TeShortcuts, static_cast<double>(result.shortcuts));
                plan.solved = plan.failureReason.empty() && miss <= problem.goalTolerance;
                plan.approximate = !plan.solved;
                if (!plan.solved && plan.failureReason.empty())
                    plan.failureReason = "the executed path ends " + std::to_string(miss) + " m from the goal";
            }

            /** The search over the lattice: Dijkstra on (cell, time bucket) labels from the start, each move a
                straight line to a cell centre within the move radius, timed in the current averaged along it. */
            class LatticeSearch
            {
            public:
                LatticeSearch(const FlowGraphProblem &problem, double departure, const TimeExpandedSettings &settings)
                    : problem_(problem),
                      departure_(departure),
                      settings_(settings),
                      nx_(settings.cellsX),
                      ny_(settings.cellsY),
                      dx_((problem.upper.x() - problem.lower.x()) / nx_),
                      dy_((problem.upper.y() - problem.lower.y()) / ny_),
                      source_(static_cast<long>(nx_) * ny_),
                      buckets_(static_cast<long>(std::ceil(settings.horizon / settings.timeStep))),
                      timeInvariant_(!problem.flow->isTimeVarying()),
                      goal_(problem.goal.head<2>()),
                      goalMove_{goal_, 0.0, 0.0}
                {
                    for (int di = -settings.moveRadius; di <= settings.moveRadius; ++di)
                        for (int dj = -settings.moveRadius; dj <= settings.moveRadius; ++dj)
                            if (std::gcd(std::abs(di), std::abs(dj)) == 1)
                                offsets_.push_back({di, dj});
                    reach_ = settings.moveRadius * std::hypot(dx_, dy_);
                    // The environment is static: a lattice move is checked once, whatever its departure.
                    moveFree_.assign(static_cast<std::size_t>(source_ * static_cast<long>(offsets_.size())), -1);
                    // A cell keeps one label, its earliest arrival, per time bucket of width dt (per cell in a static
                    // flow, where arriving later never helps). Labels carry their exact times: rounding arrivals up
                    // to the bucket would delay the search's schedule by up to dt a move against the executed one,
                    // and in a time-varying flow a plan executed on another schedule meets another current.
                    stride_ = timeInvariant_ ? 0 : buckets_ + 1;
                }

                /** The cells' smaller side. */
                double cell() const { return std::min(dx_, dy_); }

                /** The earliest arrival found at the goal, or +infinity. */
                double goalArrival() const { return goalArrival_; }

                /** Settle labels in order of time until none is earlier than the goal's arrival, or until \a stop. */
                void run(const StopRequest &stop, TimeExpandedResult &result)
                {
                    labels_[key(source_, departure_)] = Label{departure_};
                    queue_.push({departure_, key(source_, departure_)});
                    for (std::size_t popped = 0; !queue_.empty() && queue_.top().first < goalArrival_; ++popped)
                    {
                        // A label's moves (every heading, each averaging the current) take tens of microseconds:
                        // polling every 64 labels sees a stop within milliseconds even on a loaded machine.
                        if (popped % 64 == 0 && stop && stop())
                        {
                            result.failure = "stopped by the termination condition";
                            break;
                        }
                        const auto [t, k] = queue_.top();
                        queue_.pop();
                        Label &here = labels_[k];
                        if (here.time != t || here.settled)
                            continue;
                        here.settled = true;
                        ++result.settled;
                        try
                        {
                            expand(k, t);
                        }
                        catch (const OutOfDomainError &)
                        {
                            continue;
                        }
                    }
                }

                /** The moves from the start: back from the goal through the labels. */
                std::vector<Move> moves()
                {
                    std::vector<Move> moves;
                    if (goalMove_.tau > 0.0)
                        moves.push_back(goalMove_);
                    for (long k = goalParent_; labels_[k].parent >= 0; k = labels_[k].parent)
                        moves.push_back({position(nodeOf(k)), labels_[k].heading, labels_[k].tau});
                    std::reverse(moves.begin(), moves.end());
                    return moves;
                }

            private:
                Eigen::Vector2d position(long node) const
                {
                    if (node == source_)
                        return problem_.start.head<2>();
                    return {problem_.lower.x() + (static_cast<double>(node % nx_) + 0.5) * dx_,
                            problem_.lower.y() + (static_cast<double>(node / nx_) + 0.5) * dy_};
                }

                bool free(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
                {
                    const auto &env = problem_.environment;
                    return !env ||
                           env->isPathValid({Eigen::Vector3d(a.x(), a.y(), 0.0), Eigen::Vector3d(b.x(), b.y(), 0.0)});
                }

                Eigen::Vector2d current(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double t) const
                {
                    return averagedCurrent(*problem_.flow, a, b, problem_.start.z(), t);
                }

                long key(long node, double t) const
                {
                    return timeInvariant_
                               ? node
                               : node * stride_ +
                                     std::min(buckets_, static_cast<long>((t - departure_) / settings_.timeStep));
                }

                long nodeOf(long k) const { return timeInvariant_ ? k : k / stride_; }

                void offer(long node, const Label &label)
                {
                    if (label.time - departure_ > settings_.horizon)
                        return;
                    const long k = key(node, label.time);
                    const auto it = labels_.find(k);
                    if (it != labels_.end() && it->second.time <= label.time)
                        return;
                    labels_[k] = label;
                    queue_.push({label.time, k});
                }

                /** The moves of the label \a k settled at \a t: onto the goal when it is in reach, else to the cell
                    centres around. */
                void expand(long k, double t)
                {
                    const double speed = problem_.vehicle.asvSpeed;
                    const long node = nodeOf(k);
                    const Eigen::Vector2d p = position(node);
                    if ((p - goal_).norm() <= problem_.goalTolerance)
                    {
                        goalArrival_ = t;
                        goalParent_ = k;
                        goalMove_ = Move{goal_, 0.0, 0.0};
                        return;
                    }
                    if ((goal_ - p).norm() <= reach_ && free(p, goal_))
                    {
                        const auto [heading, tau] = straightMove(p, goal_, current(p, goal_, t), speed);
                        if (t + tau < goalArrival_)
                        {
                            goalArrival_ = t + tau;
                            goalParent_ = k;
                            goalMove_ = Move{goal_, heading, tau};
                        }
                    }
                    const long ci = node == source_ ? std::clamp(static_cast<long>((p.x() - problem_.lower.x()) / dx_),
                                                                 0L, static_cast<long>(nx_) - 1)
                                                    : node % nx_;
                    const long cj = node == source_ ? std::clamp(static_cast<long>((p.y() - problem_.lower.y()) / dy_),
                                                                 0L, static_cast<long>(ny_) - 1)
                                                    : node / nx_;
                    for (std::size_t o = 0; o <= offsets_.size(); ++o)
                    {
                        // The source also moves to the centre of its own cell.
                        if (o == offsets_.size() && node != source_)
                            break;
                        const long i = ci + (o < offsets_.size() ? offsets_[o].first : 0);
                        const long j = cj + (o < offsets_.size() ? offsets_[o].second : 0);
                        if (i < 0 || j < 0 || i >= nx_ || j >= ny_)
                            continue;
                        const long next = j * nx_ + i;
                        const Eigen::Vector2d q = position(next);
                        if (node == source_)
                        {
                            if (!free(p, q))
                                continue;
                        }
                        else
                        {
                            auto &cached = moveFree_[static_cast<std::size_t>(
                                node * static_cast<long>(offsets_.size()) + static_cast<long>(o))];
                            if (cached < 0)
                                cached = free(p, q) ? 1 : 0;
                            if (cached == 0)
                                continue;
                        }
                        const auto [heading, tau] = straightMove(p, q, current(p, q, t), speed);
                        if (std::isfinite(tau))
                            offer(next, Label{t + tau, k, heading, tau, false});
                    }
                }

                using Entry = std::pair<double, long>;

                const FlowGraphProblem &problem_;
                const double departure_;
                const TimeExpandedSettings &settings_;
                const int nx_, ny_;
                const double dx_, dy_;
                // The start's node, after the cells'.
                const long source_;
                const long buckets_;
                const bool timeInvariant_;
                const Eigen::Vector2d goal_;
                std::vector<std::pair<int, int>> offsets_;
                double reach_{0.0};
                std::vector<signed char> moveFree_;
                long stride_{0};
                std::unordered_map<long, Label> labels_;
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
                double goalArrival_{kInfinity};
                // The label the goal is reached from, and the last move onto the goal (tau 0: the cell lies in the
                // disc).
                long goalParent_{-1};
                Move goalMove_;
            };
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
            TimeExpandedResult result;
            LatticeSearch search(problem, departure, settings);
            search.run(stop, result);
            result.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            Plan &plan = result.plan;
            plan.planner = "TimeExpandedDijkstra";
            plan.objective = ObjectiveKind::Time;
            plan.vehicle = VehicleKind::Asv;
            plan.departureTime = departure;
            plan.stats.set(PlanStat::TeSettled, static_cast<double>(result.settled));
            plan.stats.set(PlanStat::TeCellsX, settings.cellsX);
            plan.stats.set(PlanStat::TeCellsY, settings.cellsY);
            plan.stats.set(PlanStat::TeTimeStep, settings.timeStep);
            plan.stats.set(PlanStat::TeMoveRadius, settings.moveRadius);
            plan.stats.set(PlanStat::TeSearchTime, result.searchSeconds);
            if (!std::isfinite(search.goalArrival()))
            {
                if (result.failure.empty())
                    result.failure = "the goal cannot be reached within the horizon on this grid";
                plan.failureReason = result.failure;
                result.seconds = result.searchSeconds;
                plan.stats.set(PlanStat::SolveTime, result.seconds);
                return result;
            }
            result.reached = true;
            result.travelTime = search.goalArrival() - departure;
            plan.stats.set(PlanStat::TeTravelTime, result.travelTime);
            execute(problem, departure, search.moves(), search.cell(), settings.horizon, settings.shortcut, stop,
                    result);
            result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            plan.stats.set(PlanStat::SolveTime, result.seconds);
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
            // 0 = chosen from the scenario's scales at solve().
            settings_.cellsX = settings_.cellsY = 0;
            settings_.timeStep = settings_.horizon = 0.0;
            settings_.moveRadius = 0;
            auto &p = params();
            auto positive = [](const std::string &name, double v)
            {
                if (!(v > 0.0) || !std::isfinite(v))
                    throw InputError("TimeExpandedDijkstra: parameter '" + name + "': must be positive");
                return v;
            };
            declareRangedParam<int>(
                p, "cells_x", "1:1:4000",
                [this, positive](int v) { settings_.cellsX = static_cast<int>(positive("cells_x", v)); },
                [this] { return settings_.cellsX; });
            declareRangedParam<int>(
                p, "cells_y", "1:1:4000",
                [this, positive](int v) { settings_.cellsY = static_cast<int>(positive("cells_y", v)); },
                [this] { return settings_.cellsY; });
            declareRangedParam<double>(
                p, "time_step_s", "1e-6:1.:86400.",
                [this, positive](double v) { settings_.timeStep = positive("time_step_s", v); },
                [this] { return settings_.timeStep; });
            declareRangedParam<double>(
                p, "horizon_s", "1e-6:3600.:31536000.",
                [this, positive](double v) { settings_.horizon = positive("horizon_s", v); },
                [this] { return settings_.horizon; });
            declareRangedParam<int>(
                p, "move_radius", "1:1:8",
                [this, positive](int v) { settings_.moveRadius = static_cast<int>(positive("move_radius", v)); },
                [this] { return settings_.moveRadius; });
            declareRangedParam<double>(
                p, "departure_s", "-31536000.:3600.:31536000.", [this](double v) { departure_ = v; },
                [this] { return departure_; });
            declareRangedParam<bool>(
                p, "shortcut", "0,1", [this](bool v) { settings_.shortcut = v; },
                [this] { return settings_.shortcut; });
            settings_.shortcut = true;
        }

        Plan TimeExpandedDijkstra::lastPlan() const
        {
            Plan plan = result_.plan;
            plan.planner = getName();
            return plan;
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
            auto query = asvProblem(si_, pis_.nextStart(), pdef_->getGoal());
            if (!query)
            {
                OMPL_ERROR("%s: needs a RealVectorStateSpace, a start and a sampleable goal region", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_GOAL;
            }
            query->flow = flow_;
            query->environment = environment_;
            query->vehicle.asvSpeed = speed_;
            try
            {
                TimeExpandedSettings settings = settings_;
                const TimeOptimalDefaults defaults = chooseTimeOptimalDefaults(*query, departure_);
                if (settings.cellsX <= 0)
                    settings.cellsX = defaults.latticeX;
                if (settings.cellsY <= 0)
                    settings.cellsY = defaults.latticeY;
                if (!(settings.timeStep > 0.0))
                    settings.timeStep = defaults.latticeTimeStep;
                if (!(settings.horizon > 0.0))
                    settings.horizon = defaults.latticeHorizon;
                if (settings.moveRadius <= 0)
                    settings.moveRadius = defaults.latticeMoveRadius;
                result_ = planTimeExpanded(*query, departure_, settings, [&ptc] { return ptc.eval(); });
                result_.plan.stats.set(PlanStat::TeHorizon, settings.horizon);
            }
            catch (const std::exception &e)
            {
                OMPL_ERROR("%s: %s", getName().c_str(), e.what());
                result_.plan.planner = getName();
                result_.plan.failureReason = e.what();
                result_.failure = e.what();
                return dynamic_cast<const InputError *>(&e) ? ompl::base::PlannerStatus::INVALID_START
                                                            : ompl::base::PlannerStatus::ABORT;
            }
            if (!result_.reached || result_.plan.waypoints.size() < 2)
                return ptc.eval() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            addPlanPath(si_, pdef_, result_.plan, query->goal, result_.plan.solved, getName());
            return result_.plan.solved ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                       : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
    }  // namespace glider
}  // namespace ompl
