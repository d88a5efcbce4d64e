#include "ompl_glider/tdsp/FlowGraph.hpp"

#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include "ompl_glider/util/ThreadPool.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** Fraction of a state line's length at each end within which a crossing counts as through a vertex. */
            constexpr double kVertexMargin = 1e-3;

            std::vector<Eigen::Vector3d> polyline(const Trajectory &trajectory)
            {
                std::vector<Eigen::Vector3d> points;
                points.reserve(trajectory.size());
                for (const auto &sample : trajectory)
                    points.push_back(sample.p);
                return points;
            }

            // Signed distance to the boundary of an (x, y) box: positive inside, so integrateUntil stops where a
            // trajectory first leaves it.
            double boxDistance(const Eigen::Vector2d &lower, const Eigen::Vector2d &upper, const Eigen::Vector3d &p)
            {
                return std::min(std::min(p.x() - lower.x(), upper.x() - p.x()),
                                std::min(p.y() - lower.y(), upper.y() - p.y()));
            }

            /** The leg a shot from \a startTime flies, if it landed. */
            std::optional<FlowLeg> legFromShot(const Shot &shot, double startTime)
            {
                if (!shot.feasible() || shot.trajectory.empty())
                    return std::nullopt;
                FlowLeg leg;
                leg.startTime = startTime;
                leg.duration = shot.duration;
                leg.trim = shot.trim;
                leg.trajectory = shot.trajectory;
                return leg;
            }
        }  // namespace

        const char *graphKindName(GraphKind kind)
        {
            return kind == GraphKind::Roadmap ? "prm" : "grid";
        }

        std::optional<GraphKind> graphKindFromName(const std::string &name)
        {
            if (name == "grid")
                return GraphKind::Grid;
            if (name == "prm")
                return GraphKind::Roadmap;
            return std::nullopt;
        }

        bool parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)> &task,
                         const StopRequest &stop)
        {
            // Once stopped, no pool: starting and joining its workers waits for the scheduler twice, which on a
            // loaded machine takes longer than a stop may (0.15-0.38 s with two busy loops on two cores).
            if (stop && stop())
                return false;
            return parallelRun(n, threads, task, stop);
        }

        Eigen::Vector3d nearSideOfGoal(const Eigen::Vector3d &start, const Eigen::Vector3d &end,
                                       const Eigen::Vector3d &water, double duration, const Eigen::Vector3d &goal,
                                       double radius)
        {
            const Eigen::Vector2d centre = start.head<2>() + (end - start - water * duration).head<2>();
            const Eigen::Vector2d away = centre - goal.head<2>();
            Eigen::Vector3d aim = goal;
            if (away.norm() > 0.0)
                aim.head<2>() += 0.9 * radius * away.normalized();
            aim.z() = end.z();
            return aim;
        }

        EdgeProfile mergePieces(const EdgeProfile &profile, double tolerance)
        {
            EdgeProfile merged;
            for (std::size_t i = 0; i < profile.times.size(); ++i)
            {
                const auto &value = profile.values[i];
                if (!merged.values.empty())
                {
                    const auto &run = merged.values.back();
                    const bool same = (!run && !value) || (run && value && std::abs(*run - *value) <= tolerance);
                    if (same)
                        continue;
                }
                merged.times.push_back(profile.times[i]);
                merged.values.push_back(value);
            }
            return merged;
        }

        int FlowGraph::nodeIndex(const std::string &name) const
        {
            for (std::size_t i = 0; i < nodes_.size(); ++i)
                if (nodes_[i].name == name)
                    return static_cast<int>(i);
            return -1;
        }

        int FlowGraph::regionAt(double x, double y) const
        {
            if (regions_.empty())
                return -1;
            const Eigen::Vector2d lower = problem_.lower.head<2>(), upper = problem_.upper.head<2>();
            if (x < lower.x() || x > upper.x() || y < lower.y() || y > upper.y())
                return -1;
            const double dx = (upper.x() - lower.x()) / settings_.cellsX;
            const double dy = (upper.y() - lower.y()) / settings_.cellsY;
            const int ix = std::min(settings_.cellsX - 1, static_cast<int>(std::floor((x - lower.x()) / dx)));
            const int iy = std::min(settings_.cellsY - 1, static_cast<int>(std::floor((y - lower.y()) / dy)));
            return iy * settings_.cellsX + ix;
        }

        std::pair<Eigen::Vector2d, Eigen::Vector2d> FlowGraph::box(int node) const
        {
            const auto &regions = nodes_.at(node).regions;
            if (regions.empty())
                throw std::invalid_argument("FlowGraph::box: node " + nodes_.at(node).name + " has no regions");
            Eigen::Vector2d lower = regions_[regions.front()].lower, upper = regions_[regions.front()].upper;
            for (int r : regions)
            {
                lower = lower.cwiseMin(regions_[r].lower);
                upper = upper.cwiseMax(regions_[r].upper);
            }
            return {lower, upper};
        }

        std::vector<FlowControl> FlowGraph::controls() const
        {
            const auto &vehicle = problem_.vehicle;
            std::vector<double> glides{0.0};
            if (vehicle.isGlider())
            {
                glides = vehicle.glideAngles;
                if (glides.empty())
                {
                    const double lo = vehicle.glider.glideAngleMin(), hi = vehicle.glider.glideAngleMax();
                    glides = {lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo), lo + 0.75 * (hi - lo)};
                }
            }
            std::vector<FlowControl> result;
            for (double glide : glides)
                for (int k = 0; k < vehicle.headings; ++k)
                    result.push_back({boost::math::double_constants::two_pi * k / vehicle.headings, glide});
            return result;
        }

        bool FlowGraph::atGoal(const Eigen::Vector3d &p) const
        {
            Eigen::Vector3d d = p - problem_.goal;
            if (problem_.goalAnyDepth || !problem_.vehicle.isGlider())
                d.z() = 0.0;
            return d.norm() <= problem_.goalTolerance;
        }

        FlowHold FlowGraph::hold(const FlowVehicleState &from, const FlowControl &control, double maxDuration,
                                 const std::function<double(const Eigen::Vector3d &)> &stopAt,
                                 const IntegratorSettings *integrator) const
        {
            FlowHold held;
            held.end = from;
            const auto &vehicle = problem_.vehicle;
            const auto &flow = *problem_.flow;
            FlowVehicleState &state = held.end;
            const double tEnd = from.t + maxDuration;
            // A glider that starts at a depth limit inverts at once rather than stalling there.
            if (vehicle.isGlider())
            {
                if (state.diving && state.p.z() >= vehicle.depthMax)
                    state.diving = false;
                else if (!state.diving && state.p.z() <= vehicle.depthMin)
                    state.diving = true;
            }
            // A sawtooth needs one leg per depth limit; the cap only guards against a degenerate band.
            for (int leg = 0; leg < 10000 && state.t < tEnd; ++leg)
            {
                Attitude trim;
                trim.heading = control.heading;
                Eigen::Vector3d water;
                std::function<double(const Eigen::Vector3d &)> distance = stopAt;
                if (vehicle.isGlider())
                {
                    trim.glideAngle = state.diving ? -control.glideAngle : control.glideAngle;
                    trim.ballast = vehicle.glider.ballastFor(trim.glideAngle);
                    water = vehicle.glider.waterVelocity(trim);
                    const bool diving = state.diving;
                    const double zMin = vehicle.depthMin, zMax = vehicle.depthMax;
                    distance = [&stopAt, diving, zMin, zMax](const Eigen::Vector3d &p)
                    { return std::min(stopAt(p), diving ? zMax - p.z() : p.z() - zMin); };
                }
                else
                    water = AsvModel(vehicle.asvSpeed).waterVelocity(control.heading);
                FlowLeg piece;
                piece.startTime = state.t;
                piece.trim = trim;
                bool stopped = false;
                try
                {
                    stopped = integrateUntil(flow, water, state.p, state.t, tEnd - state.t, distance, piece.trajectory,
                                             integrator ? *integrator : settings_.integrator);
                }
                catch (const OutOfDomainError &)
                {
                    held.failed = true;
                    return held;
                }
                if (piece.trajectory.empty())
                {
                    held.failed = true;
                    return held;
                }
                piece.duration = piece.trajectory.back().t - piece.startTime;
                state.p = piece.trajectory.back().p;
                state.t = piece.trajectory.back().t;
                held.legs.push_back(std::move(piece));
                if (!stopped)
                    return held;
                const double toLimit = vehicle.isGlider() ? (state.diving ? vehicle.depthMax - state.p.z()
                                                                          : state.p.z() - vehicle.depthMin)
                                                          : std::numeric_limits<double>::infinity();
                if (toLimit < stopAt(state.p))
                {
                    state.diving = !state.diving;
                    continue;
                }
                held.stopped = true;
                return held;
            }
            return held;
        }

        FlowCrossing FlowGraph::propagate(int node, const FlowVehicleState &from, const FlowControl &control,
                                          double maxDuration) const
        {
            FlowCrossing crossing;
            const auto [lower, upper] = box(node);
            FlowHold held =
                hold(from, control, maxDuration,
                     [lower = lower, upper = upper](const Eigen::Vector3d &p) { return boxDistance(lower, upper, p); });
            if (held.failed)
                return crossing;
            if (problem_.environment)
                for (const auto &leg : held.legs)
                    if (!problem_.environment->isPathValid(polyline(leg.trajectory)))
                        return crossing;
            crossing.legs = std::move(held.legs);
            if (!held.stopped)
                return crossing;
            const FlowVehicleState &state = held.end;
            // Left the box: the side nearest to the exit point is the one crossed.
            const double distances[4] = {state.p.x() - lower.x(), upper.x() - state.p.x(), state.p.y() - lower.y(),
                                         upper.y() - state.p.y()};
            const int side = static_cast<int>(std::min_element(distances, distances + 4) - distances);
            const double gx = problem_.lower.x(), gy = problem_.lower.y();
            const double dx = (problem_.upper.x() - gx) / settings_.cellsX;
            const double dy = (problem_.upper.y() - gy) / settings_.cellsY;
            int target = -1;
            if (side < 2)
            {
                const int i = static_cast<int>(std::lround(((side == 0 ? lower.x() : upper.x()) - gx) / dx));
                const int j =
                    std::clamp(static_cast<int>(std::floor((state.p.y() - gy) / dy)), 0, settings_.cellsY - 1);
                if (i > 0 && i < settings_.cellsX)
                    target = verticalLines_[static_cast<std::size_t>(j * (settings_.cellsX - 1) + (i - 1))];
            }
            else
            {
                const int j = static_cast<int>(std::lround(((side == 2 ? lower.y() : upper.y()) - gy) / dy));
                const int i =
                    std::clamp(static_cast<int>(std::floor((state.p.x() - gx) / dx)), 0, settings_.cellsX - 1);
                if (j > 0 && j < settings_.cellsY)
                    target = horizontalLines_[static_cast<std::size_t>((j - 1) * settings_.cellsX + i)];
            }
            if (target < 0)
                return crossing;
            // An exit through a grid vertex belongs to no line (and a path running along a line exits only
            // through vertices), so it is not a crossing; neither is one that takes no time.
            const auto &line = nodes_[static_cast<std::size_t>(target)];
            const Eigen::Vector2d along = line.lineB - line.lineA;
            const double u = (state.p.head<2>() - line.lineA).dot(along) / along.squaredNorm();
            if (u < kVertexMargin || u > 1.0 - kVertexMargin || !(state.t > from.t))
                return crossing;
            crossing.crossed = true;
            crossing.node = target;
            crossing.arrival = state;
            return crossing;
        }

        std::optional<FlowLeg> FlowGraph::shoot(const FlowVehicleState &from, int target) const
        {
            const auto &vehicle = problem_.vehicle;
            const Eigen::Vector3d goalPosition = nodes_.at(target).position;
            if (!vehicle.isGlider())
            {
                Eigen::Vector3d aim = goalPosition;
                aim.z() = from.p.z();
                return legFromShot(headingShooter_->shoot(from.p, aim, from.t), from.t);
            }
            VehicleState start;
            start.position = from.p;
            // The shooter wants a steady-glide node attitude; with the change limits lifted its value does not matter.
            const double glide = 0.5 * (vehicle.glider.glideAngleMin() + vehicle.glider.glideAngleMax());
            start.attitude.glideAngle = from.diving ? -glide : glide;
            start.attitude.ballast = vehicle.glider.ballastFor(start.attitude.glideAngle);
            // Aim at the target's depth; when the goal takes any depth, aim where each glide of the control set
            // meets the goal's vertical, in the current phase, and keep the fastest shot that stays in the band.
            std::vector<double> depths{goalPosition.z()};
            if (target == goal_ && problem_.goalAnyDepth)
            {
                depths.clear();
                const double reach = (goalPosition.head<2>() - from.p.head<2>()).norm();
                for (const auto &control : controls())
                {
                    const double z = from.p.z() + (from.diving ? 1.0 : -1.0) * reach * std::tan(control.glideAngle);
                    if (z >= vehicle.depthMin && z <= vehicle.depthMax &&
                        std::find(depths.begin(), depths.end(), z) == depths.end())
                        depths.push_back(z);
                }
                if (depths.empty())
                    depths.push_back(from.diving ? vehicle.depthMax : vehicle.depthMin);
            }
            std::optional<FlowLeg> best;
            for (double z : depths)
            {
                Eigen::Vector3d aim = goalPosition;
                aim.z() = z;
                auto leg = legFromShot(trimShooter_->shoot(start, aim, from.t), from.t);
                if (leg && (!best || leg->duration < best->duration))
                    best = std::move(leg);
            }
            return best;
        }

        std::optional<FlowLeg> FlowGraph::shootFar(const FlowVehicleState &from, const Eigen::Vector3d &target,
                                                   double maxDuration) const
        {
            if (problem_.vehicle.isGlider() || !(maxDuration > 0.0))
                return std::nullopt;
            ShooterSettings settings = shooterSettings_;
            settings.maxDuration = maxDuration;
            const HeadingShooter shooter(AsvModel(problem_.vehicle.asvSpeed), problem_.flow, problem_.environment,
                                         settings);
            return legFromShot(shooter.shoot(from.p, Eigen::Vector3d(target.x(), target.y(), from.p.z()), from.t),
                               from.t);
        }

    }  // namespace glider
}  // namespace ompl
