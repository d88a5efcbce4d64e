#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"

#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            double horizontalSpeed(const FlowGraphVehicle &vehicle)
            {
                return vehicle.isGlider() ? vehicle.glider.maxHorizontalSpeed() : vehicle.asvSpeed;
            }

            /** The largest of \a measure(p, t) over a 17 x 17 grid of the domain (three depths of a glider's band)
                at nine times in [t0, t0 + span] (one for a steady flow), off land; samples the flow refuses (outside
                its domain or forecast) and values that are not finite are skipped. */
            template <typename Measure>
            double largestSample(const FlowGraphProblem &problem, double t0, double span, const Measure &measure)
            {
                const auto &flow = *problem.flow;
                const int n = 17, times = flow.isTimeVarying() ? 9 : 1;
                std::vector<double> depths{problem.start.z()};
                if (problem.vehicle.isGlider() && problem.vehicle.depthMin < problem.vehicle.depthMax)
                    depths = {problem.vehicle.depthMin, 0.5 * (problem.vehicle.depthMin + problem.vehicle.depthMax),
                              problem.vehicle.depthMax};
                double largest = 0.0;
                for (int k = 0; k < times; ++k)
                    for (double z : depths)
                        for (int i = 0; i < n; ++i)
                            for (int j = 0; j < n; ++j)
                            {
                                const Eigen::Vector3d p(
                                    problem.lower.x() + (problem.upper.x() - problem.lower.x()) * i / (n - 1),
                                    problem.lower.y() + (problem.upper.y() - problem.lower.y()) * j / (n - 1), z);
                                try
                                {
                                    if (flow.isLand(p))
                                        continue;
                                    const double s = measure(p, t0 + (times > 1 ? span * k / (times - 1) : 0.0));
                                    if (std::isfinite(s))
                                        largest = std::max(largest, s);
                                }
                                catch (const std::exception &)
                                {
                                }
                            }
                return largest;
            }

            /** The largest current over the samples of largestSample. */
            double sampledCurrent(const FlowGraphProblem &problem, double t0, double span)
            {
                return largestSample(problem, t0, span,
                                     [&](const Eigen::Vector3d &p, double t)
                                     { return problem.flow->velocity(p, t).norm(); });
            }

            /** The largest rate of change of the current (m/s^2) over the samples of largestSample, by central
                differences a thousandth of \a span wide. */
            double sampledCurrentRate(const FlowGraphProblem &problem, double t0, double span)
            {
                const double h = 5e-4 * span;
                return largestSample(problem, t0, span,
                                     [&](const Eigen::Vector3d &p, double t)
                                     {
                                         const Eigen::Vector3d later = problem.flow->velocity(p, t + h);
                                         const Eigen::Vector3d earlier = problem.flow->velocity(p, t - h);
                                         return (later - earlier).norm() / (2.0 * h);
                                     });
            }

            std::string format(const char *pattern, double value)
            {
                char buffer[64];
                std::snprintf(buffer, sizeof buffer, pattern, value);
                return buffer;
            }
        }  // namespace

        double currentSpeedBound(const FlowGraphProblem &problem, double t0, double span)
        {
            // Over the domain only: a forecast file's strongest current often lies outside it.
            const double bound = problem.flow->maxSpeedIn(problem.lower, problem.upper);
            if (std::isfinite(bound))
                return bound;
            return std::max(1.5 * sampledCurrent(problem, t0, span), 1e-6 * horizontalSpeed(problem.vehicle));
        }

        ProblemScales problemScales(const FlowGraphProblem &problem, double t0)
        {
            if (!problem.flow)
                throw InputError("time-optimal defaults: no flow field");
            ProblemScales scales;
            scales.vehicleSpeed = horizontalSpeed(problem.vehicle);
            if (!(scales.vehicleSpeed > 0.0) || !std::isfinite(scales.vehicleSpeed))
                throw InputError("time-optimal defaults: the vehicle needs a positive finite speed");
            scales.domain = (problem.upper - problem.lower).head<2>().norm();
            scales.distance = (problem.goal - problem.start).head<2>().norm();
            scales.timeVarying = problem.flow->isTimeVarying();
            if (const auto *gridded = dynamic_cast<const GriddedFlow *>(problem.flow.get()))
                if (gridded->times().size() > 1)
                {
                    const auto &times = gridded->times();
                    scales.forecastStep = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
                    scales.forecastEnd = times.back();
                }
            // Sample the window the vehicle can use: the forecast's, or a few straight crossings at V.
            double span = 4.0 * std::max(scales.distance, scales.domain) / scales.vehicleSpeed;
            if (scales.forecastEnd && *scales.forecastEnd > t0)
                span = *scales.forecastEnd - t0;
            const double sampled = sampledCurrent(problem, t0, span);
            const double bound = problem.flow->maxSpeedIn(problem.lower, problem.upper);
            scales.currentSpeed = std::isfinite(bound) ? std::min(bound, sampled) : sampled;
            scales.slowestGroundSpeed = std::max(scales.vehicleSpeed - scales.currentSpeed, 0.25 * scales.vehicleSpeed);
            scales.travelBound = 2.0 * std::max(scales.distance, 1e-9 * scales.domain) / scales.slowestGroundSpeed;
            if (scales.timeVarying && span > 0.0)
            {
                const double rate = sampledCurrentRate(problem, t0, span);
                if (rate > 0.0 && scales.currentSpeed > 0.0)
                    scales.flowTimeScale = scales.currentSpeed / rate;
            }
            return scales;
        }

        TimeOptimalDefaults chooseTimeOptimalDefaults(const FlowGraphProblem &problem, double t0,
                                                      const std::optional<std::pair<double, double>> &window,
                                                      const std::optional<std::pair<int, int>> &cells)
        {
            TimeOptimalDefaults d;
            d.scales = problemScales(problem, t0);
            const ProblemScales &s = d.scales;
            const double wx = problem.upper.x() - problem.lower.x(), wy = problem.upper.y() - problem.lower.y();
            const double speed = s.vehicleSpeed;

            // Near-square cells, 16 along the longer side, at least 8 along the trip, at most 64 per side.
            const double distance = std::max(s.distance, 1e-9 * s.domain);
            const double cell = std::min(std::max(wx, wy) / 16.0, distance / 8.0);
            auto count = [](double extent, double size)
            { return std::clamp(static_cast<int>(std::lround(extent / size)), 1, 64); };
            d.cellsX = count(wx, cell);
            d.cellsY = count(wy, cell);
            if (d.cellsX * d.cellsY < 2)
                (wx >= wy ? d.cellsX : d.cellsY) = 2;
            if (cells)
            {
                d.cellsX = cells->first;
                d.cellsY = cells->second;
            }
            const double cellSize = std::min(wx / d.cellsX, wy / d.cellsY);
            const double crossing = cellSize / speed;

            const double departures = window ? std::max(0.0, window->second - t0) : 0.0;
            d.horizon = departures + s.travelBound;
            if (s.timeVarying && s.forecastEnd && *s.forecastEnd - t0 > departures)
                d.horizon = std::min(d.horizon, *s.forecastEnd - t0);
            double width = 0.5 * crossing;
            if (s.forecastStep)
                width = std::min(width, 0.5 * *s.forecastStep);
            d.partitions = s.timeVarying ? std::clamp(static_cast<int>(std::ceil(d.horizon / width)), 1, 120) : 1;
            // At most a quarter of the time the trip may take: without a forecast end that is what four cells at
            // the slowest ground speed come to anyway (a cell is at most an eighth of the distance); a forecast that
            // ends sooner (7.2: 15 days, against 34 for four of its cells at a quarter of V in a current that
            // outruns the vessel) shortens it, and with it the propagations that loiter in a box (eddies).
            d.maxEdgeDuration = std::min(4.0 * cellSize / s.slowestGroundSpeed, 0.25 * (d.horizon - departures));
            d.shotTolerance = std::min(0.25 * problem.goalTolerance, cellSize / 20.0);
            d.rrtEdgeDuration = 2.0 * crossing;

            // The lattice: 96 cells along the longer side, at least 24 along the trip, at most 400 per side.
            const double lattice = std::min(std::max(wx, wy) / 96.0, distance / 24.0);
            auto latticeCount = [](double extent, double size)
            { return std::clamp(static_cast<int>(std::lround(extent / size)), 1, 400); };
            d.latticeX = latticeCount(wx, lattice);
            d.latticeY = latticeCount(wy, lattice);
            d.latticeTimeStep = std::min(wx / d.latticeX, wy / d.latticeY) / speed;
            d.latticeHorizon = s.travelBound;
            d.latticeMoveRadius = 4;
            return d;
        }

        std::vector<std::pair<std::string, std::string>> defaultParameters(const TimeOptimalDefaults &d, bool lattice,
                                                                           bool rrt)
        {
            if (lattice)
                return {{"cells_x", std::to_string(d.latticeX)},
                        {"cells_y", std::to_string(d.latticeY)},
                        {"time_step_s", format("%.6g", d.latticeTimeStep)},
                        {"horizon_s", format("%.6g", d.latticeHorizon)},
                        {"move_radius", std::to_string(d.latticeMoveRadius)}};
            std::vector<std::pair<std::string, std::string>> values{
                {"horizon_s", format("%.6g", d.horizon)},
                {"partitions", std::to_string(d.partitions)},
                {"cells", std::to_string(d.cellsX) + "," + std::to_string(d.cellsY)},
                {"max_edge_duration_s", format("%.6g", d.maxEdgeDuration)},
                {"shot_tolerance_m", format("%.3g", d.shotTolerance)}};
            if (rrt)
                values.emplace_back("rrt_edge_duration_s", format("%.6g", d.rrtEdgeDuration));
            return values;
        }

        double expectedSettleSpan(const TimeOptimalDefaults &d, double t0,
                                  const std::optional<std::pair<double, double>> &window)
        {
            const ProblemScales &s = d.scales;
            const double departures = window ? std::max(0.0, window->second - t0) : 0.0;
            const double trip = s.distance / std::sqrt(s.vehicleSpeed * s.slowestGroundSpeed);
            return std::min(d.horizon, departures + 1.25 * trip);
        }

        double horizonForPartitions(const TimeOptimalDefaults &d, int partitions, double t0,
                                    const std::optional<std::pair<double, double>> &window)
        {
            const double piece = 0.5 * boost::math::double_constants::pi * d.scales.flowTimeScale;
            if (partitions < 1 || !std::isfinite(piece))
                return d.horizon;
            return std::min(d.horizon, std::max(expectedSettleSpan(d, t0, window), partitions * piece));
        }

        int partitionsToSettle(int partitions, double horizon, double settleSpan)
        {
            if (partitions <= 1 || !(horizon > 0.0))
                return std::max(1, partitions);
            const double needed = std::ceil(settleSpan / horizon * partitions - 1e-9);
            const int chunk = std::max(1, partitions / 16);
            const int chunks = static_cast<int>(std::ceil(std::max(1.0, needed) / chunk));
            return std::min(partitions, chunks * chunk);
        }

        int partitionsWithin(int most, double horizon, double settleSpan, double partitionSeconds, double budget)
        {
            for (int q = std::max(1, most); q > 1; --q)
                if (partitionsToSettle(q, horizon, settleSpan) * partitionSeconds <= budget)
                    return q;
            // Nothing fits: as few evaluated as can be, and as fine as that allows.
            for (int q = std::max(1, most); q > 1; --q)
                if (partitionsToSettle(q, horizon, settleSpan) == 1)
                    return q;
            return 1;
        }

        int fewestPartitions(const TimeOptimalDefaults &d, double horizon, double settleSpan)
        {
            const double width = d.scales.forecastStep ? 0.5 * *d.scales.forecastStep : 0.25 * settleSpan;
            if (!(width > 0.0) || !(horizon > 0.0))
                return 1;
            return std::clamp(static_cast<int>(std::ceil(horizon / width - 1e-9)), 1, 10000);
        }

        int stateLines(int cellsX, int cellsY)
        {
            return cellsX * (cellsY - 1) + cellsY * (cellsX - 1);
        }

        std::pair<int, int> cellsWithin(int cellsX, int cellsY, double partitionSeconds, double budget)
        {
            if (!(partitionSeconds > budget))
                return {cellsX, cellsY};
            const double lines = stateLines(cellsX, cellsY);
            if (!(lines > 0.0))
                return {cellsX, cellsY};
            std::pair<int, int> best{std::min(cellsX, 2), std::min(cellsY, 2)};
            // Shrink both sides alike, so the cells keep their shape, to the largest grid within the budget.
            for (double f = 1.0; f > 0.0; f -= 1.0 / 64.0)
            {
                const int x = std::max(std::min(cellsX, 2), static_cast<int>(std::lround(cellsX * f)));
                const int y = std::max(std::min(cellsY, 2), static_cast<int>(std::lround(cellsY * f)));
                if (partitionSeconds * stateLines(x, y) / lines <= budget)
                    return {x, y};
            }
            return best;
        }

        std::string describeScales(const ProblemScales &s)
        {
            std::string out = "V " + format("%.3g m/s", s.vehicleSpeed) + ", current up to " +
                              format("%.3g m/s", s.currentSpeed) + ", distance " + format("%.6g m", s.distance) +
                              ", travel bound " + format("%.6g s", s.travelBound);
            if (s.forecastStep)
                out += ", forecast step " + format("%.6g s", *s.forecastStep) + " until " +
                       format("%.6g s", *s.forecastEnd);
            return out;
        }
    }  // namespace glider
}  // namespace ompl
