// The flow graph's builder: geometry (state-line grid or roadmap), the travel-time profiles of every edge over the
// partitions in parallel, their deterministic assembly, and the measurement that sizes a build to a time limit.
#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>
#include "ompl_glider/tdsp/FlowGraph.hpp"
#include "ompl_glider/tdsp/TimeOptimalDefaults.hpp"
#include "ompl_glider/util/Clock.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Memory.hpp"
#include "ompl_glider/util/ThreadPool.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double pi = boost::math::double_constants::pi;

            std::string invalidSetting(const std::string &key, const std::string &problem)
            {
                return "flow graph: setting '" + key + "': " + problem;
            }
        }  // namespace

        /** Builds a graph in stages: geometry first, then every (node, partition) task in parallel into its own
            slot, then the deterministic assembly of profiles. */
        struct FlowGraph::Builder
        {
            using Profiles = std::map<std::pair<int, int>, std::vector<std::optional<double>>>;

            FlowGraph &graph;
            const StopRequest &stop;
            std::atomic<std::size_t> integrations{0};
            std::atomic<bool> interrupted{false};

            /** Polled inside the tasks, between propagations, so that one long task cannot hold up a stop. */
            /** Refuse, before allocating them, travel-time profiles that cannot fit: per candidate edge, Q
                optional durations, the profile built from them and its merged copy (about 56 bytes a partition)
                plus the map node. */
            void checkProfileMemory(std::size_t edges, std::size_t partitions, const std::string &what)
            {
                checkMemoryEstimate("the flow graph's " + std::to_string(edges) + " candidate edges (" + what + ") x " +
                                        std::to_string(partitions) + " departure partitions",
                                    static_cast<double>(edges) * (56.0 * static_cast<double>(partitions) + 96.0),
                                    "use fewer cells or samples, fewer partitions, or a shorter horizon");
            }

            bool halted()
            {
                if (!interrupted && stop && stop())
                    interrupted = true;
                return interrupted;
            }

            const FlowGraphProblem &problem() const { return graph.problem_; }
            const FlowGraphSettings &settings() const { return graph.settings_; }

            void validate() const
            {
                const auto &s = settings();
                const auto &p = problem();
                if (s.partitions < 1)
                    throw InputError(invalidSetting("partitions", "must be at least 1"));
                if (!(s.horizon > 0.0) || !std::isfinite(s.horizon))
                    throw InputError(invalidSetting("horizon_s", "must be positive and finite"));
                if (s.kind == GraphKind::Grid && (s.cellsX < 1 || s.cellsY < 1 || s.cellsX * s.cellsY < 2))
                    throw InputError(invalidSetting("cells", "need at least two regions"));
                if (s.kind == GraphKind::Roadmap && s.samples < 1)
                    throw InputError(invalidSetting("samples", "must be at least 1"));
                if (s.timeResolution < 0.0 || !std::isfinite(s.timeResolution))
                    throw InputError(invalidSetting("time_resolution_s", "must be a finite number >= 0"));
                if (!(s.maxEdgeDuration > 0.0))
                    throw InputError(invalidSetting("max_edge_duration_s", "must be positive"));
                if (!(s.stepFraction > 0.0) || !(s.stepFraction <= 1.0))
                    throw InputError(invalidSetting("step_fraction", "must lie in (0, 1]"));
                if (s.mergeTolerance < 0.0)
                    throw InputError(invalidSetting("merge_tolerance_s", "must not be negative"));
                if (p.vehicle.headings < 1)
                    throw InputError(invalidSetting("headings", "must be at least 1"));
                if (!p.flow)
                    throw InputError("flow graph: no flow field");
                if (!(p.lower.x() < p.upper.x()) || !(p.lower.y() < p.upper.y()))
                    throw InputError("flow graph: the domain needs a positive x and y extent");
                if (p.vehicle.isGlider() && !(p.vehicle.depthMin < p.vehicle.depthMax))
                    throw InputError("flow graph: a glider needs a depth band depthMin < depthMax for its sawtooth");
                auto inside = [&](const Eigen::Vector3d &q) {
                    return q.x() >= p.lower.x() && q.x() <= p.upper.x() && q.y() >= p.lower.y() && q.y() <= p.upper.y();
                };
                if (!inside(p.start))
                    throw InputError("flow graph: the start lies outside the domain");
                if (!inside(p.goal))
                    throw InputError("flow graph: the goal lies outside the domain");
            }

            double nodeDepth() const
            {
                const auto &v = problem().vehicle;
                return v.isGlider() ? 0.5 * (v.depthMin + v.depthMax) : problem().start.z();
            }

            bool free(const Eigen::Vector3d &p) const
            {
                const auto &env = problem().environment;
                if (env && !env->isValid(p))
                    return false;
                return !problem().flow->isLand(p);
            }

            int addNode(const std::string &name, const Eigen::Vector3d &position)
            {
                FlowGraphNode node;
                node.name = name;
                node.position = position;
                graph.nodes_.push_back(node);
                return static_cast<int>(graph.nodes_.size()) - 1;
            }

            // Regions whose closed rectangle holds (x, y): 1 inside a cell, 2 on an edge, 4 at a corner.
            std::vector<int> regionsHolding(const Eigen::Vector3d &p) const
            {
                std::vector<int> result;
                const double eps = 1e-9 * (problem().upper - problem().lower).head<2>().norm();
                for (std::size_t r = 0; r < graph.regions_.size(); ++r)
                {
                    const auto &region = graph.regions_[r];
                    if (p.x() >= region.lower.x() - eps && p.x() <= region.upper.x() + eps &&
                        p.y() >= region.lower.y() - eps && p.y() <= region.upper.y() + eps)
                        result.push_back(static_cast<int>(r));
                }
                return result;
            }

            void buildGridGeometry()
            {
                const auto &s = settings();
                const Eigen::Vector2d lower = problem().lower.head<2>(), upper = problem().upper.head<2>();
                const double dx = (upper.x() - lower.x()) / s.cellsX, dy = (upper.y() - lower.y()) / s.cellsY;
                for (int iy = 0; iy < s.cellsY; ++iy)
                    for (int ix = 0; ix < s.cellsX; ++ix)
                        graph.regions_.push_back({lower + Eigen::Vector2d(ix * dx, iy * dy),
                                                  lower + Eigen::Vector2d((ix + 1) * dx, (iy + 1) * dy), ix, iy});
                const double z = nodeDepth();
                auto addLine = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b, int regionA, int regionB)
                {
                    const Eigen::Vector2d mid = 0.5 * (a + b);
                    const Eigen::Vector3d position(mid.x(), mid.y(), z);
                    if (!free(position))
                        return -1;
                    const int index = addNode("s" + std::to_string(graph.nodes_.size()), position);
                    auto &node = graph.nodes_[index];
                    node.hasLine = true;
                    node.lineA = a;
                    node.lineB = b;
                    node.regions = {regionA, regionB};
                    return index;
                };
                // Vertical state lines x = x0 + i dx between cells (i-1, j) and (i, j); horizontal ones between
                // rows, in row-major order so that names follow the grid.
                graph.verticalLines_.assign(static_cast<std::size_t>((s.cellsX - 1) * s.cellsY), -1);
                graph.horizontalLines_.assign(static_cast<std::size_t>(s.cellsX * (s.cellsY - 1)), -1);
                for (int j = 0; j < s.cellsY; ++j)
                {
                    for (int i = 1; i < s.cellsX; ++i)
                        graph.verticalLines_[static_cast<std::size_t>(j * (s.cellsX - 1) + (i - 1))] = addLine(
                            lower + Eigen::Vector2d(i * dx, j * dy), lower + Eigen::Vector2d(i * dx, (j + 1) * dy),
                            j * s.cellsX + i - 1, j * s.cellsX + i);
                    if (j + 1 < s.cellsY)
                        for (int i = 0; i < s.cellsX; ++i)
                            graph.horizontalLines_[static_cast<std::size_t>(j * s.cellsX + i)] =
                                addLine(lower + Eigen::Vector2d(i * dx, (j + 1) * dy),
                                        lower + Eigen::Vector2d((i + 1) * dx, (j + 1) * dy), j * s.cellsX + i,
                                        (j + 1) * s.cellsX + i);
                }
                const double eps = 1e-9 * (upper - lower).norm();
                auto stateAt = [&](const Eigen::Vector3d &p)
                {
                    for (std::size_t k = 0; k < graph.nodes_.size(); ++k)
                        if ((graph.nodes_[k].position.head<2>() - p.head<2>()).norm() <= eps)
                            return static_cast<int>(k);
                    return -1;
                };
                graph.start_ = stateAt(problem().start);
                if (graph.start_ < 0)
                {
                    graph.start_ = addNode("start", problem().start);
                    graph.nodes_[graph.start_].regions = regionsHolding(problem().start);
                }
                else
                    graph.nodes_[graph.start_].position.z() = problem().start.z();
                graph.goal_ = stateAt(problem().goal);
                if (graph.goal_ < 0)
                {
                    graph.goal_ = addNode("goal", problem().goal);
                    graph.nodes_[graph.goal_].regions = regionsHolding(problem().goal);
                }
            }

            void buildRoadmapGeometry()
            {
                const auto &s = settings();
                const auto &p = problem();
                const bool threeD = p.vehicle.isGlider();
                Eigen::Vector3d lower = p.lower, upper = p.upper;
                if (threeD)
                {
                    lower.z() = p.vehicle.depthMin;
                    upper.z() = p.vehicle.depthMax;
                }
                graph.start_ = addNode("start", p.start);
                graph.goal_ = addNode("goal", p.goal);
                std::mt19937_64 rng(s.seed);
                std::uniform_real_distribution<double> unit(0.0, 1.0);
                std::size_t drawn = 0;
                const std::size_t maxDraws = 1000u * static_cast<std::size_t>(s.samples);
                while (graph.nodes_.size() < static_cast<std::size_t>(s.samples) + 2 && drawn < maxDraws &&
                       !(drawn % 256 == 0 && halted()))
                {
                    ++drawn;
                    Eigen::Vector3d q(lower.x() + unit(rng) * (upper.x() - lower.x()),
                                      lower.y() + unit(rng) * (upper.y() - lower.y()), p.start.z());
                    if (threeD)
                        q.z() = lower.z() + unit(rng) * (upper.z() - lower.z());
                    if (free(q))
                        addNode("s" + std::to_string(graph.nodes_.size() - 2), q);
                }
                const double n = static_cast<double>(graph.nodes_.size());
                const double d = threeD ? 3.0 : 2.0;
                double radius = s.radius;
                if (radius <= 0.0)
                {
                    double beta = s.beta;
                    if (beta <= 0.0)
                    {
                        double measure = (upper.x() - lower.x()) * (upper.y() - lower.y());
                        if (threeD)
                            measure *= upper.z() - lower.z();
                        measure *= static_cast<double>(graph.nodes_.size() - 2) / static_cast<double>(drawn);
                        const double unitBall = threeD ? 4.0 / 3.0 * pi : pi;
                        beta = 2.0 * std::pow(1.0 + 1.0 / d, 1.0 / d) * std::pow(measure / unitBall, 1.0 / d);
                    }
                    radius = beta * std::pow(std::log(n) / n, 1.0 / d);
                }
                graph.stats_.radius = radius;
            }

            // Grid: one task per (node, partition) propagates every control and keeps the fastest arrival at each
            // crossed line. Roadmap: one task per (edge, partition) shoots. Either way a task owns its slot.
            struct Slot
            {
                std::vector<std::pair<int, double>> arrivals;
            };

            /** The grid's sources (every node but the goal) and, of them, the goal's feeders. */
            struct GridSources
            {
                std::vector<int> nodes;
                std::vector<std::vector<int>> lines;
                std::vector<bool> feeds;
            };

            GridSources gridSources() const
            {
                const auto &s = settings();
                GridSources result;
                for (std::size_t k = 0; k < graph.nodes_.size(); ++k)
                    if (static_cast<int>(k) != graph.goal_ && !graph.nodes_[k].regions.empty())
                        result.nodes.push_back(static_cast<int>(k));
                // Lines on the boundary of the goal's regions and of the regions around them lead to an added goal
                // node by a final shot. In a current stronger than the vessel every line of the goal's own region
                // can lie downstream of the goal (7.2: from day 3.5 the eddy's edge sweeps the vessel south-west past
                // it from each of them), while a line one region upstream still reaches it.
                std::vector<int> goalRegions;
                if (graph.nodes_[graph.goal_].name == "goal")
                    for (int r : graph.nodes_[graph.goal_].regions)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx)
                            {
                                const int ix = graph.regions_[static_cast<std::size_t>(r)].ix + dx;
                                const int iy = graph.regions_[static_cast<std::size_t>(r)].iy + dy;
                                if (ix >= 0 && iy >= 0 && ix < s.cellsX && iy < s.cellsY)
                                    goalRegions.push_back(iy * s.cellsX + ix);
                            }
                for (int k : result.nodes)
                {
                    const auto &regions = graph.nodes_[k].regions;
                    result.feeds.push_back(
                        std::any_of(regions.begin(), regions.end(), [&](int r)
                                    { return std::count(goalRegions.begin(), goalRegions.end(), r) > 0; }));
                    // A state line's neighbours are the other lines of the (at most two) regions it borders.
                    result.lines.push_back(boxLines(k));
                }
                return result;
            }

            /** The fastest arrival at each line of source \a k's box (and at the goal, for a feeder) departing at
                \a t: every control in \a order, in both sawtooth phases of a glider. Nothing once halted. */
            std::vector<std::pair<int, double>> gridArrivals(const GridSources &sources, std::size_t k, double t,
                                                             const std::vector<FlowControl> &controls,
                                                             const std::vector<std::size_t> &order)
            {
                const auto &s = settings();
                const int node = sources.nodes[k];
                const auto &lines = sources.lines[k];
                const bool glider = problem().vehicle.isGlider();
                std::map<int, double> best;
                double limit = s.maxEdgeDuration;
                for (int phase = 0; phase < (glider ? 2 : 1); ++phase)
                {
                    FlowVehicleState from{graph.nodes_[node].position, t, phase == 0};
                    for (std::size_t c : order)
                    {
                        if (halted())
                            return {};
                        const auto crossing = graph.propagate(node, from, controls[c], limit);
                        if (!crossing.crossed)
                            continue;
                        const double duration = crossing.arrival.t - t;
                        auto it = best.find(crossing.node);
                        if (duration > 0.0 && (it == best.end() || duration < it->second))
                            best[crossing.node] = duration;
                        if (s.pruneByBound && !lines.empty() &&
                            std::all_of(lines.begin(), lines.end(), [&](int line) { return best.count(line) > 0; }))
                        {
                            double slowest = 0.0;
                            for (int line : lines)
                                slowest = std::max(slowest, best[line]);
                            limit = std::min(s.maxEdgeDuration, slowest);
                        }
                    }
                    integrations += controls.size();
                }
                if (sources.feeds[k])
                    for (int phase = 0; phase < (glider ? 2 : 1); ++phase)
                    {
                        if (halted())
                            return {};
                        const auto leg = graph.shoot({graph.nodes_[node].position, t, phase == 0}, graph.goal_);
                        ++integrations;
                        if (leg && leg->duration > 0.0)
                        {
                            auto it = best.find(graph.goal_);
                            if (it == best.end() || leg->duration < it->second)
                                best[graph.goal_] = leg->duration;
                        }
                    }
                return {best.begin(), best.end()};
            }

            /** The fastest shot along roadmap pair \a pair departing at \a t, in either sawtooth phase of a glider. */
            std::optional<double> roadmapDuration(const std::pair<int, int> &pair, double t)
            {
                const bool threeD = problem().vehicle.isGlider();
                std::optional<double> best;
                for (int phase = 0; phase < (threeD ? 2 : 1); ++phase)
                {
                    if (halted())
                        return std::nullopt;
                    const auto leg = graph.shoot({graph.nodes_[pair.first].position, t, phase == 0}, pair.second);
                    ++integrations;
                    if (leg && leg->duration > 0.0 && (!best || leg->duration < *best))
                        best = leg->duration;
                }
                return best;
            }

            /** Evaluate the partitions [first, last) of every grid edge into \a profiles. */
            void evaluateGrid(const GridSources &sources, Profiles &profiles, std::size_t first, std::size_t last)
            {
                const auto &s = settings();
                const auto controls = graph.controls();
                const std::size_t q = graph.partitionTimes_.size();
                const std::size_t n = last - first;
                checkProfileMemory(sources.nodes.size() * 6, q, "at most 6 per state line");
                std::vector<Slot> slots(sources.nodes.size() * n);
                const auto order = spreadOrder(controls.size());
                const bool finished = parallelFor(
                    slots.size(), s.threads,
                    [&](std::size_t task)
                    {
                        slots[task].arrivals = gridArrivals(sources, task / n,
                                                            graph.partitionTimes_[first + task % n], controls, order);
                    },
                    stop);
                graph.stats_.complete = graph.stats_.complete && finished && !interrupted;
                if (!graph.stats_.complete)
                    return;
                for (std::size_t task = 0; task < slots.size(); ++task)
                    for (const auto &[to, duration] : slots[task].arrivals)
                    {
                        auto &values = profiles[{sources.nodes[task / n], to}];
                        values.resize(q);
                        values[first + task % n] = duration;
                    }
            }

            /** The state lines on the boundary of a node's box: the only nodes its propagations can cross into. */
            std::vector<int> boxLines(int node) const
            {
                const auto &s = settings();
                const auto &regions = graph.nodes_[static_cast<std::size_t>(node)].regions;
                auto inBox = [&](int ix, int iy)
                {
                    return ix >= 0 && iy >= 0 && ix < s.cellsX && iy < s.cellsY &&
                           std::count(regions.begin(), regions.end(), iy * s.cellsX + ix) > 0;
                };
                std::vector<int> lines;
                auto add = [&](int line)
                {
                    if (line >= 0 && line != node && std::count(lines.begin(), lines.end(), line) == 0)
                        lines.push_back(line);
                };
                for (int r : regions)
                {
                    const int ix = graph.regions_[static_cast<std::size_t>(r)].ix;
                    const int iy = graph.regions_[static_cast<std::size_t>(r)].iy;
                    if (ix > 0 && !inBox(ix - 1, iy))
                        add(graph.verticalLines_[static_cast<std::size_t>(iy * (s.cellsX - 1) + ix - 1)]);
                    if (ix + 1 < s.cellsX && !inBox(ix + 1, iy))
                        add(graph.verticalLines_[static_cast<std::size_t>(iy * (s.cellsX - 1) + ix)]);
                    if (iy > 0 && !inBox(ix, iy - 1))
                        add(graph.horizontalLines_[static_cast<std::size_t>((iy - 1) * s.cellsX + ix)]);
                    if (iy + 1 < s.cellsY && !inBox(ix, iy + 1))
                        add(graph.horizontalLines_[static_cast<std::size_t>(iy * s.cellsX + ix)]);
                }
                return lines;
            }

            /** The control indices in an order that spreads the headings early (halving the gaps, as a van der
                Corput sequence does), so that every line of a box has an arrival, and the pruning bound, soon. Once
                m reaches a power of two >= n the fractions are spaced at most 1 / n apart, so every index comes. */
            static std::vector<std::size_t> spreadOrder(std::size_t n)
            {
                std::vector<std::size_t> order;
                std::vector<bool> taken(n, false);
                for (std::size_t m = 0; order.size() < n; ++m)
                {
                    double fraction = 0.0, base = 0.5;
                    for (std::size_t k = m; k > 0; k >>= 1, base *= 0.5)
                        if (k & 1)
                            fraction += base;
                    const auto i = std::min(n - 1, static_cast<std::size_t>(fraction * static_cast<double>(n)));
                    if (!taken[i])
                    {
                        taken[i] = true;
                        order.push_back(i);
                    }
                }
                return order;
            }

            /** The roadmap's candidate edges: the pairs within the connection radius. */
            std::vector<std::pair<int, int>> roadmapPairs()
            {
                const double radius = graph.stats_.radius;
                const bool threeD = problem().vehicle.isGlider();
                std::vector<std::pair<int, int>> pairs;
                for (std::size_t i = 0; i < graph.nodes_.size() && !halted(); ++i)
                {
                    if (static_cast<int>(i) == graph.goal_)
                        continue;
                    for (std::size_t j = 0; j < graph.nodes_.size(); ++j)
                    {
                        if (i == j)
                            continue;
                        Eigen::Vector3d d = graph.nodes_[j].position - graph.nodes_[i].position;
                        if (!threeD)
                            d.z() = 0.0;
                        if (d.norm() <= radius)
                            pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
                    }
                }
                checkProfileMemory(pairs.size(), graph.partitionTimes_.size(), "roadmap pairs within r");
                return pairs;
            }

            /** Evaluate the partitions [first, last) of every roadmap pair into \a profiles (a pair that is never
                reachable gets no profile). */
            void evaluateRoadmap(const std::vector<std::pair<int, int>> &pairs, Profiles &profiles, std::size_t first,
                                 std::size_t last)
            {
                const auto &s = settings();
                const std::size_t q = graph.partitionTimes_.size();
                const std::size_t n = last - first;
                std::vector<std::optional<double>> durations(pairs.size() * n);
                const bool finished = parallelFor(
                    durations.size(), s.threads,
                    [&](std::size_t task)
                    { durations[task] = roadmapDuration(pairs[task / n], graph.partitionTimes_[first + task % n]); },
                    stop);
                graph.stats_.complete = graph.stats_.complete && finished && !interrupted;
                if (!graph.stats_.complete)
                    return;
                for (std::size_t k = 0; k < pairs.size(); ++k)
                {
                    const auto begin = durations.begin() + static_cast<long>(k * n);
                    if (std::none_of(begin, begin + static_cast<long>(n), [](const auto &v) { return v.has_value(); }))
                        continue;
                    auto &values = profiles[pairs[k]];
                    values.resize(q);
                    std::copy(begin, begin + static_cast<long>(n), values.begin() + static_cast<long>(first));
                }
            }

            /** The edges of the profiles evaluated so far (partitions not evaluated yet are unreachable), their
                times rounded up to the lattice and equal neighbours merged. */
            void assemble(const Profiles &profiles)
            {
                const auto &s = settings();
                auto &stats = graph.stats_;
                stats.piecesBeforeMerge = stats.piecesAfterMerge = stats.nullPieces = 0;
                graph.edges_.clear();
                const double lattice = stats.timeResolution;
                std::size_t merged = 0;
                for (const auto &[key, evaluated] : profiles)
                {
                    // Tens of thousands of edges take 0.01 s and more to merge.
                    if (++merged % 256 == 0 && halted())
                    {
                        stats.complete = false;
                        return;
                    }
                    EdgeProfile raw{graph.partitionTimes_, evaluated};
                    if (lattice > 0.0)
                        for (auto &value : raw.values)
                            if (value)
                                value = std::max(1.0, std::ceil(*value / lattice - 1e-9)) * lattice;
                    stats.piecesBeforeMerge += raw.times.size();
                    FlowGraphEdge edge{key.first, key.second, mergePieces(raw, s.mergeTolerance)};
                    stats.piecesAfterMerge += edge.travelTime.times.size();
                    stats.nullPieces += static_cast<std::size_t>(
                        std::count_if(edge.travelTime.values.begin(), edge.travelTime.values.end(),
                                      [](const auto &value) { return !value.has_value(); }));
                    graph.edges_.push_back(std::move(edge));
                }
            }

            /** Everything before the edges: geometry, step sizes, shooters, partitions. */
            void prepare()
            {
                auto &s0 = graph.settings_;
                if (s0.cellsX == 0 && s0.cellsY == 0)
                {
                    const double wx = problem().upper.x() - problem().lower.x();
                    const double wy = problem().upper.y() - problem().lower.y();
                    const double longer = std::max(wx, wy);
                    const int across =
                        longer > 0.0 ? std::max(1, static_cast<int>(std::lround(16.0 * std::min(wx, wy) / longer))) : 1;
                    s0.cellsX = wx >= wy ? 16 : across;
                    s0.cellsY = wx >= wy ? across : 16;
                }
                validate();
                const auto &s = settings();
                // The geometry first: a roadmap's step follows from its connection radius.
                if (s.kind == GraphKind::Grid)
                    buildGridGeometry();
                else
                    buildRoadmapGeometry();
                // integrateUntil looks for a sign change only between steps, so a step must be short against the
                // smallest feature a crossing can hide in: a region, the depth band, or a roadmap edge.
                const auto &v = problem().vehicle;
                // An unbounded analytic field (a shear) has no finite maxSpeed(); its speed over the domain bounds it.
                const double speed =
                    (v.isGlider() ? v.glider.maxSpeed() : v.asvSpeed) + currentSpeedBound(problem(), s.t0, s.horizon);
                const double wx = problem().upper.x() - problem().lower.x();
                const double wy = problem().upper.y() - problem().lower.y();
                double feature = s.kind == GraphKind::Grid ? std::min(wx / s.cellsX, wy / s.cellsY) : graph.stats_.radius;
                if (v.isGlider())
                    feature = std::min(feature, v.depthMax - v.depthMin);
                if (std::isfinite(feature) && feature > 0.0 && speed > 0.0)
                {
                    // Crossings are checked (and samples kept for the environment) on the dense output every
                    // stepFraction of the feature; the steps themselves may span a whole feature where the
                    // tolerances allow.
                    graph.settings_.integrator.sampleStep = s.stepFraction * feature / speed;
                    graph.settings_.integrator.maxStep = std::min(s.integrator.maxStep, feature / speed);
                    graph.settings_.integrator.initialStep =
                        std::min(s.integrator.initialStep, graph.settings_.integrator.maxStep);
                }
                auto shooterSettings = s.shooter;
                // Graph nodes carry no attitude, so the node-to-trim change limits do not apply to graph shots.
                shooterSettings.maxGlideChange = boost::math::double_constants::two_pi;
                shooterSettings.maxHeadingChange = boost::math::double_constants::two_pi;
                shooterSettings.maxDuration = s.maxEdgeDuration;
                shooterSettings.integrator = graph.settings_.integrator;
                graph.shooterSettings_ = shooterSettings;
                graph.headingShooter_ = std::make_shared<HeadingShooter>(AsvModel(v.asvSpeed), problem().flow,
                                                                         problem().environment, shooterSettings);
                graph.trimShooter_ = std::make_shared<TrimShooter>(
                    v.glider, EnergyModel(v.glider, v.energy), problem().flow, problem().environment, shooterSettings);
                for (int a = 0; a < s.partitions; ++a)
                    graph.partitionTimes_.push_back(s.t0 + a * s.horizon / s.partitions);
                auto &stats = graph.stats_;
                stats.timeResolution =
                    s.partitions > 1 ? (s.timeResolution > 0.0 ? s.timeResolution : s.horizon / s.partitions / 16.0)
                                     : 0.0;
                stats.mergeTolerance = s.mergeTolerance;
                stats.threads = s.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : s.threads;
            }

            void run(const SettledBefore &settledBefore)
            {
                const auto begin = std::chrono::steady_clock::now();
                prepare();
                const auto &s = settings();
                auto &stats = graph.stats_;
                const auto pairs = s.kind == GraphKind::Grid ? std::vector<std::pair<int, int>>() : roadmapPairs();
                const GridSources sources = s.kind == GraphKind::Grid ? gridSources() : GridSources();
                // Partitions in time order, a chunk at a time when the caller can tell that its answer is settled:
                // no edge departing at or after the first partition not yet evaluated can change an answer
                // reached before it.
                const std::size_t q = graph.partitionTimes_.size();
                const bool untilSettled = settledBefore && s.untilSettled;
                const std::size_t chunk = untilSettled ? std::max<std::size_t>(1, q / 16) : q;
                double slowestChunk = 0.0;
                Profiles profiles;
                for (std::size_t first = 0; first < q && !halted();)
                {
                    const auto chunkBegin = std::chrono::steady_clock::now();
                    const std::size_t last = std::min(q, first + chunk);
                    if (s.kind == GraphKind::Grid)
                        evaluateGrid(sources, profiles, first, last);
                    else
                        evaluateRoadmap(pairs, profiles, first, last);
                    // A chunk cut short is dropped: storing and merging its profiles took 0.02 s after the stop on
                    // a 120 x 20 grid, for a graph nobody plans on. The edges stay those of the chunks before it.
                    if (!stats.complete)
                        break;
                    assemble(profiles);
                    stats.partitionsEvaluated = last;
                    first = last;
                    slowestChunk = std::max(slowestChunk, secondsSince(chunkBegin));
                    if (first >= q || !untilSettled || !stats.complete)
                        continue;
                    const double settled = settledBefore(graph);
                    if (settled <= graph.partitionTimes_[first])
                        break;
                    // Over budget with an answer in hand: a next chunk that would end past the budget is skipped,
                    // for an answer that is not the best is worth more than a build the deadline cuts.
                    if (std::isfinite(settled) && secondsSince(begin) + slowestChunk > s.buildBudget)
                    {
                        stats.budgetStopped = true;
                        break;
                    }
                }
                if (interrupted)
                    stats.complete = false;
                stats.integrations = integrations;
                stats.buildSeconds = secondsSince(begin);
            }

            /** Time a sample of the tasks one partition consists of (see measureBuildCost); this builder's stop
                ends the sample, \a outer tells whether the caller's own stop did. */
            FlowGraphCost measure(double span, const StopRequest &outer)
            {
                const auto begin = std::chrono::steady_clock::now();
                prepare();
                const auto &s = settings();
                const bool grid = s.kind == GraphKind::Grid;
                const auto pairs = grid ? std::vector<std::pair<int, int>>() : roadmapPairs();
                const GridSources sources = grid ? gridSources() : GridSources();
                const auto controls = graph.controls();
                const auto order = spreadOrder(controls.size());
                FlowGraphCost cost;
                cost.tasksPerPartition = grid ? sources.nodes.size() : pairs.size();
                cost.threads = graph.stats_.threads;
                if (cost.tasksPerPartition == 0)
                {
                    cost.seconds = secondsSince(begin);
                    return cost;
                }
                // Enough tasks to keep every thread busy several times over, spread over the sources (a stride
                // prime to their count) and over the departures the build will evaluate (golden-ratio steps).
                const std::size_t samples = std::min<std::size_t>(cost.tasksPerPartition, 8 * cost.threads);
                std::size_t stride = std::max<std::size_t>(1, cost.tasksPerPartition / samples);
                while (std::gcd(stride, cost.tasksPerPartition) != 1)
                    ++stride;
                std::vector<double> seconds(samples, -1.0);
                parallelFor(
                    samples, s.threads,
                    [&](std::size_t k)
                    {
                        const auto taskBegin = std::chrono::steady_clock::now();
                        const std::size_t index = (k * stride) % cost.tasksPerPartition;
                        const double t = s.t0 + span * std::fmod(0.6180339887498949 * static_cast<double>(k), 1.0);
                        if (grid)
                            gridArrivals(sources, index, t, controls, order);
                        else
                            roadmapDuration(pairs[index], t);
                        if (!halted())
                            seconds[k] = secondsSince(taskBegin);
                    },
                    stop);
                double total = 0.0;
                for (double value : seconds)
                    if (value >= 0.0)
                    {
                        total += value;
                        ++cost.sampled;
                    }
                cost.seconds = secondsSince(begin);
                // A sample cut by its time cap says only that a task takes longer than the whole cap.
                const double perTask = cost.sampled > 0 ? total / static_cast<double>(cost.sampled) : cost.seconds;
                cost.partitionSeconds =
                    perTask * static_cast<double>(cost.tasksPerPartition) / static_cast<double>(cost.threads);
                cost.stopped = outer && outer();
                return cost;
            }
        };

        FlowGraph buildFlowGraph(const FlowGraphProblem &problem, const FlowGraphSettings &settings,
                                 const StopRequest &stop, const SettledBefore &settledBefore)
        {
            FlowGraph graph;
            graph.problem_ = problem;
            graph.settings_ = settings;
            FlowGraph::Builder builder{graph, stop};
            builder.run(settledBefore);
            return graph;
        }

        FlowGraphCost measureBuildCost(const FlowGraphProblem &problem, const FlowGraphSettings &settings,
                                       double span, double maxSeconds, const StopRequest &stop)
        {
            FlowGraph graph;
            graph.problem_ = problem;
            graph.settings_ = settings;
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(maxSeconds);
            const StopRequest capped = [&] { return (stop && stop()) || std::chrono::steady_clock::now() > deadline; };
            FlowGraph::Builder builder{graph, capped};
            return builder.measure(span, stop);
        }
    }  // namespace glider
}  // namespace ompl
