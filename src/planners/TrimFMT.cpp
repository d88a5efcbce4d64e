#include "ompl_glider/planners/TrimFMT.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <thread>
#include "ompl_glider/base/GliderSamplers.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/util/Memory.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kInf = std::numeric_limits<double>::infinity();

            /** \brief Persistent workers running fn(i) for i in [0, n); the calling thread takes part. Every item
                writes only its own slot, so the outcome does not depend on how items are spread over threads. */
            class WorkerPool
            {
            public:
                explicit WorkerPool(unsigned int threads)
                {
                    for (unsigned int i = 1; i < threads; ++i)
                        workers_.emplace_back([this] { work(); });
                }

                ~WorkerPool()
                {
                    {
                        std::lock_guard<std::mutex> lock(mutex_);
                        stop_ = true;
                    }
                    wake_.notify_all();
                    for (std::thread &t : workers_)
                        t.join();
                }

                unsigned int size() const { return static_cast<unsigned int>(workers_.size()) + 1; }

                void run(std::size_t n, const std::function<void(std::size_t)> &fn)
                {
                    // Small batches cost more to hand out than to do.
                    if (workers_.empty() || n < 8)
                    {
                        for (std::size_t i = 0; i < n; ++i)
                            fn(i);
                        return;
                    }
                    {
                        std::lock_guard<std::mutex> lock(mutex_);
                        job_ = &fn;
                        count_ = n;
                        next_ = 0;
                        busy_ = workers_.size();
                        ++generation_;
                    }
                    wake_.notify_all();
                    drain(fn, n);
                    std::unique_lock<std::mutex> lock(mutex_);
                    done_.wait(lock, [this] { return busy_ == 0; });
                    job_ = nullptr;
                }

            private:
                void drain(const std::function<void(std::size_t)> &fn, std::size_t n)
                {
                    for (std::size_t i = next_.fetch_add(1); i < n; i = next_.fetch_add(1))
                        fn(i);
                }

                void work()
                {
                    unsigned long seen = 0;
                    for (;;)
                    {
                        const std::function<void(std::size_t)> *fn;
                        std::size_t n;
                        {
                            std::unique_lock<std::mutex> lock(mutex_);
                            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
                            if (stop_)
                                return;
                            seen = generation_;
                            fn = job_;
                            n = count_;
                        }
                        drain(*fn, n);
                        std::lock_guard<std::mutex> lock(mutex_);
                        if (--busy_ == 0)
                            done_.notify_one();
                    }
                }

                std::vector<std::thread> workers_;
                std::mutex mutex_;
                std::condition_variable wake_, done_;
                const std::function<void(std::size_t)> *job_{nullptr};
                std::size_t count_{0};
                std::atomic<std::size_t> next_{0};
                std::size_t busy_{0};
                unsigned long generation_{0};
                bool stop_{false};
            };

            /** \brief The attitudes for goal nodes at a goal position without a required attitude: those of the
                first sample position when the sampler repeats one attitude set at every position (structured,
                grid), else climbs and dives at 15 and 30 degrees (within the limits) towards eight headings. */
            std::vector<Attitude> goalAttitudes(const std::vector<VehicleState> &samples, const GliderModel &model)
            {
                std::vector<Attitude> attitudes;
                for (const VehicleState &v : samples)
                {
                    if (v.position != samples.front().position)
                        break;
                    attitudes.push_back(v.attitude);
                }
                if (attitudes.size() > 1)
                    return attitudes;
                attitudes.clear();
                for (double degrees : {15.0, 30.0})
                {
                    const double magnitude =
                        std::clamp(degrees * M_PI / 180.0, model.glideAngleMin(), model.glideAngleMax());
                    for (int h = 0; h < 8; ++h)
                        for (double sign : {1.0, -1.0})
                            attitudes.push_back(
                                {sign * magnitude, -M_PI + h * M_PI / 4.0, model.ballastFor(sign * magnitude)});
                }
                return attitudes;
            }

            /** \brief In a vertical plane (one horizontal axis fixed) only the two headings along the plane keep a
                glide in it, so a sampled heading is snapped to the nearer of them; elsewhere it is kept. */
            double inPlaneHeading(const GliderTrimStateSpace &space, double heading)
            {
                const bool fixedX = space.isDegenerate(0), fixedY = space.isDegenerate(1);
                if (fixedX == fixedY)
                    return heading;
                const double along = fixedY ? 0.0 : M_PI / 2.0;
                return std::abs(wrapAngle(heading - along)) <= M_PI / 2.0 ? along : wrapAngle(along + M_PI);
            }
        }  // namespace

        Eigen::Vector3d parseGridSpacing(const std::string &text)
        {
            std::string s = text;
            std::replace(s.begin(), s.end(), ',', ' ');
            std::istringstream in(s);
            Eigen::Vector3d v;
            if (!(in >> v[0] >> v[1] >> v[2]))
                throw std::invalid_argument("grid_spacing_m: expected \"dx,dy,dz\", got \"" + text + "\"");
            std::string rest;
            if (in >> rest)
                throw std::invalid_argument("grid_spacing_m: expected three numbers, got \"" + text + "\"");
            return v;
        }

        struct TrimFMT::Impl
        {
            enum : std::uint8_t
            {
                Unvisited,
                Open,
                Closed
            };
            enum : std::uint8_t
            {
                NotShot,
                Feasible,
                Infeasible
            };
            enum : std::uint8_t
            {
                Unchecked,
                Free,
                Blocked
            };

            struct Node
            {
                int position;
                Attitude attitude;
                double cost{kInf};
                int parent{-1};
                std::size_t edge{0};
                std::uint8_t state{Unvisited};
                bool goal{false};
            };

            /** \brief The shot between an ordered pair of sample positions: the position-level part of every
                node-to-node edge between them. */
            /** \brief The trim and duration a feasible shot found. */
            struct Leg
            {
                Attitude trim;
                double duration{0.0};
            };
            static constexpr std::uint32_t kNoLeg = std::numeric_limits<std::uint32_t>::max();
            /** \brief A candidate pair. Graphs hold millions of them and only a few thousand get shot, so the shot's
                result lives in legs_ and an unshot pair costs 12 bytes. */
            struct Edge
            {
                int to;
                std::uint32_t leg{kNoLeg};
                std::uint8_t status{NotShot};
                std::uint8_t collision{Unchecked};
            };

            struct Group
            {
                int position;
                std::vector<int> nodes;
            };

            struct Choice
            {
                int node;
                int parent;
                std::size_t edge;
                double cost;
            };

            Impl(const ompl::base::SpaceInformationPtr &si, const TrimShooter &original, ShotMethod method,
                 double maxDuration, unsigned int seeds, double departure, unsigned int threads)
                : si_(si),
                  space_(si->getStateSpace()->as<GliderTrimStateSpace>()),
                  model_(original.model()),
                  energy_(original.energyModel()),
                  flow_(original.flow()),
                  env_(original.environment()),
                  maxGlideChange_(original.settings().maxGlideChange),
                  maxHeadingChange_(original.settings().maxHeadingChange),
                  integrator_(original.settings().integrator),
                  shooter_(original.model(), original.energyModel(), original.flow(), nullptr,
                           relaxed(original.settings(), method, maxDuration, seeds)),
                  departure_(departure),
                  pool_(threads),
                  scratch_(si->allocState())
            {
            }

            ~Impl()
            {
                for (ompl::base::State *s : states_)
                    if (s)
                        si_->freeState(s);
                si_->freeState(scratch_);
            }

            /** \brief The shooter settings for position-level shots: no environment and no change limits (both are
                applied per node pair afterwards), the requested method and longest duration. */
            static ShooterSettings relaxed(ShooterSettings settings, ShotMethod method, double maxDuration,
                                           unsigned int seeds)
            {
                settings.method = method;
                settings.seedGlideAngles = static_cast<int>(seeds);
                settings.maxDuration = maxDuration;
                settings.maxGlideChange = 4.0 * M_PI;
                settings.maxHeadingChange = 4.0 * M_PI;
                return settings;
            }

            bool compatible(const Attitude &node, const Attitude &trim) const
            {
                return std::abs(trim.glideAngle - node.glideAngle) <= maxGlideChange_ &&
                       std::abs(wrapAngle(trim.heading - node.heading)) <= maxHeadingChange_;
            }

            int addPosition(const Eigen::Vector3d &p)
            {
                const auto key = std::array<double, 3>{p.x(), p.y(), p.z()};
                auto it = positionIndex_.find(key);
                if (it != positionIndex_.end())
                    return it->second;
                const int id = static_cast<int>(positions_.size());
                positionIndex_.emplace(key, id);
                positions_.push_back(p);
                nodesAt_.emplace_back();
                return id;
            }

            /** \brief Add a node unless it is invalid or a duplicate; returns its index or -1. Nodes keep no OMPL
                state: graphs have ~10^5 nodes and a compound state is ten allocations, which made freeing a
                graph cut short by its time limit cost more than the limit's slack. */
            int addNode(const VehicleState &v, const ompl::base::Goal *goal)
            {
                space_->fromVehicleState(v, scratch_);
                if (!si_->isValid(scratch_))
                    return -1;
                const VehicleState snapped = space_->toVehicleState(scratch_);
                const int p = addPosition(snapped.position);
                const bool satisfied = goal && goal->isSatisfied(scratch_);
                for (int other : nodesAt_[p])
                    if (sameAttitude(nodes_[other].attitude, snapped.attitude))
                    {
                        nodes_[other].goal = nodes_[other].goal || satisfied;
                        return other;
                    }
                Node node;
                node.position = p;
                node.attitude = snapped.attitude;
                node.goal = satisfied;
                nodes_.push_back(node);
                states_.push_back(nullptr);
                const int id = static_cast<int>(nodes_.size()) - 1;
                nodesAt_[p].push_back(id);
                return id;
            }

            static bool sameAttitude(const Attitude &a, const Attitude &b)
            {
                return a.glideAngle == b.glideAngle && a.heading == b.heading && a.ballast == b.ballast;
            }

            /** \brief Node \a id as an OMPL state, made on first use and owned by the graph. */
            const ompl::base::State *state(int id)
            {
                if (!states_[id])
                {
                    states_[id] = si_->allocState();
                    space_->fromVehicleState({positions_[nodes_[id].position], nodes_[id].attitude}, states_[id]);
                }
                return states_[id];
            }

            /** \brief The candidate pairs: every ordered pair of distinct positions within the reach bound. Refuses
                (InputError) a graph whose estimated size exceeds the memory budget before allocating it; returns
                early, with no pairs, when \a ptc fires (the loop is quadratic in the positions). */
            void buildEdges(const ompl::base::PlannerTerminationCondition &ptc)
            {
                const double reach = shooter_.reachBound();
                const std::size_t n = positions_.size();
                // Estimate the pair count from the neighbours of up to 256 evenly spread positions.
                const std::size_t stride = std::max<std::size_t>(1, n / 256);
                std::size_t probed = 0, neighbours = 0;
                for (std::size_t p = 0; p < n && !ptc(); p += stride, ++probed)
                    for (std::size_t q = 0; q < n; ++q)
                        neighbours += q != p && (positions_[q] - positions_[p]).norm() <= reach;
                const double pairs = probed == 0 ? 0.0 : static_cast<double>(neighbours) / probed * n;
                checkMemoryEstimate("TrimFMT's graph of " + std::to_string(nodes_.size()) + " nodes at " +
                                        std::to_string(n) + " positions (about " +
                                        std::to_string(static_cast<long long>(pairs)) + " candidate pairs)",
                                    pairs * (sizeof(Edge) + sizeof(bwd_[0]) + sizeof(sourceOf_[0])),
                                    "use fewer samples (num_positions, num_samples, a coarser grid_spacing_m)");
                // Each pass below is linear in the pairs (millions on large graphs), so each polls ptc per position.
                auto abandoned = [&]
                {
                    if (!ptc())
                        return false;
                    edges_.clear();
                    bwd_.clear();
                    sourceOf_.clear();
                    fwdBegin_.assign(n + 1, 0);
                    bwdBegin_.assign(n + 1, 0);
                    return true;
                };
                fwdBegin_.assign(n + 1, 0);
                edges_.clear();
                edges_.reserve(static_cast<std::size_t>(1.05 * pairs));
                std::vector<std::size_t> inDegree(n, 0);
                for (std::size_t p = 0; p < n; ++p)
                {
                    if (abandoned())
                        return;
                    fwdBegin_[p] = edges_.size();
                    for (std::size_t q = 0; q < n; ++q)
                    {
                        if (p == q)
                            continue;
                        if ((positions_[q] - positions_[p]).norm() > reach)
                        {
                            ++pruned_;
                            continue;
                        }
                        Edge e;
                        e.to = static_cast<int>(q);
                        edges_.push_back(e);
                        ++inDegree[q];
                    }
                }
                fwdBegin_[n] = edges_.size();
                if (abandoned())
                    return;
                bwdBegin_.assign(n + 1, 0);
                for (std::size_t q = 0; q < n; ++q)
                    bwdBegin_[q + 1] = bwdBegin_[q] + inDegree[q];
                bwd_.resize(edges_.size());
                std::vector<std::size_t> fill(bwdBegin_.begin(), bwdBegin_.end() - 1);
                sourceOf_.resize(edges_.size());
                for (std::size_t p = 0; p < n; ++p)
                {
                    if (abandoned())
                        return;
                    for (std::size_t e = fwdBegin_[p]; e < fwdBegin_[p + 1]; ++e)
                    {
                        bwd_[fill[edges_[e].to]++] = e;
                        sourceOf_[e] = static_cast<int>(p);
                    }
                }
            }

            /** \brief The still-water attitude from p towards q, clamped into the limits: a neutral starting
                attitude for position-level shots that depends on the positions only. */
            Attitude towards(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const
            {
                const Eigen::Vector3d d = q - p;
                const double horizontal = d.head<2>().norm();
                double gamma = std::atan2(-d.z(), horizontal);
                const double sign = gamma >= 0.0 ? 1.0 : -1.0;
                gamma = sign * std::clamp(std::abs(gamma), model_.glideAngleMin(), model_.glideAngleMax());
                return {gamma, horizontal > 0.0 ? std::atan2(d.y(), d.x()) : 0.0, model_.ballastFor(gamma)};
            }

            /** \brief Run \a work(i) for i in [0, n) in the pool; false if \a ptc stopped it (each worker polls it
                before an item, so a stop costs at most one item per thread). */
            template <typename Work>
            bool runCancellable(std::size_t n, const ompl::base::PlannerTerminationCondition &ptc, const Work &work)
            {
                std::atomic<bool> stopped{false};
                pool_.run(n,
                          [&](std::size_t i)
                          {
                              if (stopped.load(std::memory_order_relaxed))
                                  return;
                              if (ptc())
                              {
                                  stopped = true;
                                  return;
                              }
                              work(i);
                          });
                return !stopped;
            }

            /** \brief runCancellable over the edges of \a list: \a work gets the edge index. */
            template <typename Work>
            bool forEachEdge(const std::vector<std::size_t> &list, const ompl::base::PlannerTerminationCondition &ptc,
                             const Work &work)
            {
                return runCancellable(list.size(), ptc, [&](std::size_t i) { work(list[i]); });
            }

            /** \brief Shoot every listed edge not shot yet; false if \a ptc stopped it (done shots are kept). */
            bool shoot(std::vector<std::size_t> &list, const ompl::base::PlannerTerminationCondition &ptc)
            {
                list.erase(std::remove_if(list.begin(), list.end(),
                                          [this](std::size_t e)
                                          {
                                              const bool done = edges_[e].status != NotShot;
                                              return done;
                                          }),
                           list.end());
                // Legs are handed out before the parallel loop so that the workers write disjoint slots; a shot cut
                // short keeps its slot for the next attempt.
                for (std::size_t e : list)
                    if (edges_[e].leg == kNoLeg)
                    {
                        edges_[e].leg = static_cast<std::uint32_t>(legs_.size());
                        legs_.emplace_back();
                    }
                const bool finished = forEachEdge(
                    list, ptc,
                    [&](std::size_t index)
                    {
                        Edge &e = edges_[index];
                        const Eigen::Vector3d &from = positions_[sourceOf_[index]];
                        const Eigen::Vector3d &to = positions_[e.to];
                        const Shot shot = shooter_.shoot(VehicleState{from, towards(from, to)}, to, departure_);
                        legs_[e.leg] = Leg{shot.trim, shot.duration};
                        e.status = shot.feasible() ? Feasible : Infeasible;
                    });
                for (std::size_t e : list)
                    if (edges_[e].status != NotShot)
                    {
                        ++shots_;
                        shotsFeasible_ += edges_[e].status == Feasible;
                    }
                return finished;
            }

            /** \brief Collision-check every listed edge not checked yet along its integrated trajectory. */
            bool checkCollisions(std::vector<std::size_t> &list, const ompl::base::PlannerTerminationCondition &ptc)
            {
                std::sort(list.begin(), list.end());
                list.erase(std::unique(list.begin(), list.end()), list.end());
                list.erase(std::remove_if(list.begin(), list.end(),
                                          [this](std::size_t e) { return edges_[e].collision != Unchecked; }),
                           list.end());
                const bool finished =
                    forEachEdge(list, ptc,
                                [&](std::size_t index)
                                {
                                    Edge &e = edges_[index];
                                    e.collision = trajectoryFree(positions_[sourceOf_[index]], e) ? Free : Blocked;
                                });
                for (std::size_t e : list)
                    if (edges_[e].collision != Unchecked)
                    {
                        ++collisionChecks_;
                        collisions_ += edges_[e].collision == Blocked;
                    }
                return finished;
            }

            bool trajectoryFree(const Eigen::Vector3d &from, const Edge &e) const
            {
                try
                {
                    const Leg &leg = legs_[e.leg];
                    const Trajectory path = integrateConstantVelocity(*flow_, model_.waterVelocity(leg.trim), from,
                                                                      departure_, leg.duration, integrator_);
                    std::vector<Eigen::Vector3d> polyline;
                    polyline.reserve(path.size());
                    const double slack = 1e-6;
                    for (const TrajectoryPoint &point : path)
                    {
                        for (int axis = 0; axis < 3; ++axis)
                            if (point.p[axis] < space_->lowerBounds()[axis] - slack ||
                                point.p[axis] > space_->upperBounds()[axis] + slack)
                                return false;
                        polyline.push_back(point.p);
                    }
                    return !env_ || env_->isPathValid(polyline);
                }
                catch (const std::exception &)
                {
                    // A trajectory the flow cannot follow (beyond its window or extent) is no usable edge.
                    return false;
                }
            }

            /** \brief The best Open parent of each node of a group (all at one position) over every Open node that
                reaches it. */
            std::vector<Choice> bestParents(const Group &group) const
            {
                const int q = group.position;
                const double zQ = positions_[q].z();
                std::vector<Choice> best(group.nodes.size(), Choice{-1, -1, 0, kInf});
                for (std::size_t k = 0; k < group.nodes.size(); ++k)
                    best[k].node = group.nodes[k];
                for (std::size_t b = bwdBegin_[q]; b < bwdBegin_[q + 1]; ++b)
                {
                    const std::size_t e = bwd_[b];
                    const int r = sourceOf_[e];
                    const Edge &edge = edges_[e];
                    // An edge already found blocked cannot be the best parent's: skipping it lets x connect to the
                    // best collision-free parent now instead of waiting for the blocked one to close.
                    if (openAt_[r].empty() || edge.status != Feasible || edge.collision == Blocked)
                        continue;
                    const Leg &leg = legs_[edge.leg];
                    // The departure part of the edge cost depends on the parent only; find the best parent here.
                    double bestFrom = kInf;
                    int parent = -1;
                    for (int y : openAt_[r])
                    {
                        const Node &ny = nodes_[y];
                        if (!compatible(ny.attitude, leg.trim))
                            continue;
                        const double c = ny.cost + energy_.transition(ny.attitude, leg.trim, positions_[r].z()).total();
                        if (c < bestFrom || (c == bestFrom && y < parent))
                        {
                            bestFrom = c;
                            parent = y;
                        }
                    }
                    if (parent < 0)
                        continue;
                    const double held = bestFrom + energy_.hotel(leg.duration).total();
                    for (std::size_t k = 0; k < group.nodes.size(); ++k)
                    {
                        const Node &nx = nodes_[group.nodes[k]];
                        if (!compatible(nx.attitude, leg.trim))
                            continue;
                        const double c = held + energy_.transition(leg.trim, nx.attitude, zQ).total();
                        if (c < best[k].cost || (c == best[k].cost && parent < best[k].parent))
                            best[k] = Choice{group.nodes[k], parent, e, c};
                    }
                }
                best.erase(std::remove_if(best.begin(), best.end(), [](const Choice &c) { return c.parent < 0; }),
                           best.end());
                return best;
            }

            /** \brief Run FMT* from the start nodes; returns the popped goal node, or -1. Sets interrupted_ if
                \a ptc ended it. */
            int run(const ompl::base::PlannerTerminationCondition &ptc)
            {
                using Entry = std::pair<double, int>;
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
                openAt_.assign(positions_.size(), {});
                unvisitedAt_.assign(positions_.size(), 0);
                for (const Node &n : nodes_)
                    ++unvisitedAt_[n.position];
                auto open = [&](int id)
                {
                    Node &n = nodes_[id];
                    n.state = Open;
                    openAt_[n.position].push_back(id);
                    --unvisitedAt_[n.position];
                    heap.emplace(n.cost, id);
                };
                for (int s : starts_)
                {
                    nodes_[s].cost = 0.0;
                    open(s);
                }
                while (!heap.empty())
                {
                    if (ptc())
                    {
                        interrupted_ = true;
                        return -1;
                    }
                    const int zi = heap.top().second;
                    heap.pop();
                    if (nodes_[zi].goal)
                        return zi;
                    ++iterations_;
                    const int p = nodes_[zi].position;
                    const Attitude za = nodes_[zi].attitude;

                    std::vector<std::size_t> forward;
                    for (std::size_t e = fwdBegin_[p]; e < fwdBegin_[p + 1]; ++e)
                        if (unvisitedAt_[edges_[e].to] > 0)
                        {
                            forward.push_back(e);
                            cacheHits_ += edges_[e].status != NotShot;
                        }
                    std::vector<std::size_t> toShoot = forward;
                    if (!shoot(toShoot, ptc))
                    {
                        interrupted_ = true;
                        return -1;
                    }

                    std::vector<Group> groups;
                    for (std::size_t e : forward)
                    {
                        const Edge &edge = edges_[e];
                        if (edge.status != Feasible || !compatible(za, legs_[edge.leg].trim))
                            continue;
                        Group g{edge.to, {}};
                        for (int x : nodesAt_[edge.to])
                            if (nodes_[x].state == Unvisited && compatible(nodes_[x].attitude, legs_[edge.leg].trim))
                                g.nodes.push_back(x);
                        if (!g.nodes.empty())
                            groups.push_back(std::move(g));
                    }

                    if (!groups.empty())
                    {
                        std::vector<std::size_t> backward;
                        for (const Group &g : groups)
                            for (std::size_t b = bwdBegin_[g.position]; b < bwdBegin_[g.position + 1]; ++b)
                                if (!openAt_[sourceOf_[bwd_[b]]].empty())
                                {
                                    backward.push_back(bwd_[b]);
                                    cacheHits_ += edges_[bwd_[b]].status != NotShot;
                                }
                        if (!shoot(backward, ptc))
                        {
                            interrupted_ = true;
                            return -1;
                        }

                        // The first expansions scan every backward edge of thousands of groups: poll here too.
                        std::vector<std::vector<Choice>> choices(groups.size());
                        if (!runCancellable(groups.size(), ptc,
                                            [&](std::size_t i) { choices[i] = bestParents(groups[i]); }))
                        {
                            interrupted_ = true;
                            return -1;
                        }

                        std::vector<std::size_t> chosen;
                        for (const auto &list : choices)
                            for (const Choice &c : list)
                                chosen.push_back(c.edge);
                        if (!checkCollisions(chosen, ptc))
                        {
                            interrupted_ = true;
                            return -1;
                        }

                        std::vector<int> opened;
                        for (const auto &list : choices)
                            for (const Choice &c : list)
                                if (edges_[c.edge].collision == Free)
                                {
                                    Node &x = nodes_[c.node];
                                    x.cost = c.cost;
                                    x.parent = c.parent;
                                    x.edge = c.edge;
                                    opened.push_back(c.node);
                                }
                        for (int x : opened)
                            open(x);
                    }

                    nodes_[zi].state = Closed;
                    auto &here = openAt_[p];
                    here.erase(std::find(here.begin(), here.end(), zi));
                }
                return -1;
            }

            TrimFMTSolution chainTo(int id) const
            {
                TrimFMTSolution solution;
                solution.cost = nodes_[id].cost;
                for (int n = id; n >= 0; n = nodes_[n].parent)
                {
                    solution.nodes.push_back({positions_[nodes_[n].position], nodes_[n].attitude});
                    if (nodes_[n].parent >= 0)
                    {
                        const Leg &leg = legs_[edges_[nodes_[n].edge].leg];
                        solution.legs.push_back({leg.trim, leg.duration});
                    }
                }
                std::reverse(solution.nodes.begin(), solution.nodes.end());
                std::reverse(solution.legs.begin(), solution.legs.end());
                return solution;
            }

            ompl::base::SpaceInformationPtr si_;
            const GliderTrimStateSpace *space_;
            GliderModel model_;
            EnergyModel energy_;
            FlowFieldPtr flow_;
            EnvironmentPtr env_;
            double maxGlideChange_;
            double maxHeadingChange_;
            IntegratorSettings integrator_;
            TrimShooter shooter_;
            double departure_;
            WorkerPool pool_;

            std::map<std::array<double, 3>, int> positionIndex_;
            std::vector<Eigen::Vector3d> positions_;
            std::vector<std::vector<int>> nodesAt_;
            std::vector<Node> nodes_;
            /** \brief OMPL states of the nodes that needed one (a path, planner data); null for the others. */
            std::vector<ompl::base::State *> states_;
            ompl::base::State *scratch_;
            std::vector<int> starts_;
            std::vector<std::size_t> fwdBegin_, bwdBegin_;
            std::vector<Edge> edges_;
            std::vector<int> sourceOf_;
            /** \brief Edge indices grouped by target position (bwdBegin_ delimits them). */
            std::vector<std::size_t> bwd_;
            std::vector<Leg> legs_;
            std::vector<std::vector<int>> openAt_;
            std::vector<int> unvisitedAt_;

            bool interrupted_{false};
            std::size_t pruned_{0}, shots_{0}, shotsFeasible_{0}, cacheHits_{0}, collisionChecks_{0}, collisions_{0},
                iterations_{0};
        };

        TrimFMT::TrimFMT(const ompl::base::SpaceInformationPtr &si, ShotCachePtr cache)
            : ompl::base::Planner(si, "TrimFMT"),
              cache_(std::move(cache)),
              maxEdgeDuration_(cache_ ? cache_->shooter().settings().maxDuration : 3600.0),
              shotMethod_(cache_ ? cache_->shooter().settings().method : ShotMethod::Newton),
              shotSeeds_(cache_ ? static_cast<unsigned int>(std::max(0, cache_->shooter().settings().seedGlideAngles))
                                : 0)
        {
            if (!cache_)
                throw std::invalid_argument("TrimFMT: no shot cache");
            specs_.approximateSolutions = true;
            specs_.directed = true;
            specs_.optimizingPaths = true;
            specs_.multithreaded = true;

            declareParam<std::string>("sampler", this, &TrimFMT::setSampler, &TrimFMT::getSampler,
                                      "random,structured,grid");
            declareParam<unsigned int>("num_positions", this, &TrimFMT::setNumPositions, &TrimFMT::getNumPositions,
                                       "1:1:100000");
            declareParam<unsigned int>("num_angle_pairs", this, &TrimFMT::setNumAnglePairs, &TrimFMT::getNumAnglePairs,
                                       "1:1:32");
            declareParam<unsigned int>("num_samples", this, &TrimFMT::setNumSamples, &TrimFMT::getNumSamples,
                                       "1:1:1000000");
            declareParam<std::string>("grid_spacing_m", this, &TrimFMT::setGridSpacing, &TrimFMT::getGridSpacing);
            declareParam<std::string>("grid_angles", this, &TrimFMT::setGridAngles, &TrimFMT::getGridAngles,
                                      "connecting,random");
            declareParam<unsigned int>("grid_angle_steps", this, &TrimFMT::setGridAngleSteps,
                                       &TrimFMT::getGridAngleSteps, "1:1:20");
            declareParam<double>("max_edge_duration_s", this, &TrimFMT::setMaxEdgeDuration,
                                 &TrimFMT::getMaxEdgeDuration, "1.:1.:86400.");
            declareParam<unsigned int>("threads", this, &TrimFMT::setThreads, &TrimFMT::getThreads, "0:1:64");
            declareParam<std::string>("shot_method", this, &TrimFMT::setShotMethod, &TrimFMT::getShotMethod,
                                      "newton,lookup");
            declareParam<unsigned int>("shot_seeds", this, &TrimFMT::setShotSeeds, &TrimFMT::getShotSeeds, "0:1:10");
            declareParam<unsigned long>("seed", this, &TrimFMT::setSeed, &TrimFMT::getSeed);
            declareParam<unsigned int>("goal_samples", this, &TrimFMT::setGoalSamples, &TrimFMT::getGoalSamples,
                                       "1:1:1000");
        }

        TrimFMT::~TrimFMT() = default;

        void TrimFMT::setSampler(const std::string &name)
        {
            if (name != "random" && name != "structured" && name != "grid")
                throw std::invalid_argument("sampler: expected random, structured or grid, got \"" + name + "\"");
            sampler_ = name;
        }

        void TrimFMT::setGridSpacing(const std::string &text)
        {
            gridSpacing_ = parseGridSpacing(text);
        }

        std::string TrimFMT::getGridSpacing() const
        {
            std::ostringstream out;
            out.precision(17);
            out << gridSpacing_[0] << "," << gridSpacing_[1] << "," << gridSpacing_[2];
            return out.str();
        }

        void TrimFMT::setGridAngles(const std::string &mode)
        {
            if (mode != "connecting" && mode != "random")
                throw std::invalid_argument("grid_angles: expected connecting or random, got \"" + mode + "\"");
            gridAngles_ = mode;
        }

        void TrimFMT::setMaxEdgeDuration(double seconds)
        {
            if (!(seconds > 0.0) || !std::isfinite(seconds))
                throw std::invalid_argument("max_edge_duration_s: must be a positive number");
            maxEdgeDuration_ = seconds;
        }

        void TrimFMT::setShotMethod(const std::string &name)
        {
            if (name == "newton")
                shotMethod_ = ShotMethod::Newton;
            else if (name == "lookup")
                shotMethod_ = ShotMethod::Lookup;
            else
                throw std::invalid_argument("shot_method: expected newton or lookup, got \"" + name + "\"");
        }

        std::string TrimFMT::getShotMethod() const
        {
            return shotMethod_ == ShotMethod::Newton ? "newton" : "lookup";
        }

        void TrimFMT::clear()
        {
            Planner::clear();
            impl_.reset();
            solution_.reset();
            stats_.clear();
        }

        void TrimFMT::setup()
        {
            Planner::setup();
            if (!dynamic_cast<const GliderTrimStateSpace *>(si_->getStateSpace().get()))
                throw ompl::Exception(getName(), "needs a GliderTrimStateSpace");
        }

        ompl::base::PlannerStatus TrimFMT::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto started = std::chrono::steady_clock::now();
            const auto *space = si_->getStateSpace()->as<GliderTrimStateSpace>();
            const GliderModel &model = space->model();
            const unsigned int threads = threads_ > 0 ? threads_ : std::max(1u, std::thread::hardware_concurrency());
            impl_ = std::make_unique<Impl>(si_, cache_->shooter(), shotMethod_, maxEdgeDuration_, shotSeeds_,
                                           cache_->departureTime(), threads);
            solution_.reset();
            stats_.clear();
            Impl &im = *impl_;
            const ompl::base::Goal *goal = pdef_->getGoal().get();

            while (const ompl::base::State *s = pis_.nextStart())
            {
                const int id = im.addNode(space->toVehicleState(s), nullptr);
                if (id >= 0 && std::find(im.starts_.begin(), im.starts_.end(), id) == im.starts_.end())
                    im.starts_.push_back(id);
            }
            if (im.starts_.empty())
            {
                OMPL_ERROR("%s: no valid start state", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }

            // A sample costs its VehicleState, its node and its OMPL state (twice the serialised size, for the
            // allocator); refuse a count that cannot fit before sampling it.
            const double bytesPerSample =
                sizeof(VehicleState) + sizeof(Impl::Node) + 2.0 * si_->getStateSpace()->getSerializationLength();
            const double requested = sampler_ == "random"       ? numSamples_
                                     : sampler_ == "structured" ? double(numPositions_) * numAnglePairs_
                                                                : 0.0;
            const std::string fewer = "use fewer samples (num_positions, num_samples, a coarser grid_spacing_m)";
            checkMemoryEstimate("TrimFMT with " + std::to_string(static_cast<long long>(requested)) + " samples",
                                requested * bytesPerSample, fewer);
            SampleBounds bounds{space->lowerBounds(), space->upperBounds()};
            std::vector<VehicleState> samples;
            if (sampler_ == "random")
                samples = sampleUniformStates(model, bounds, numSamples_, seed_);
            else if (sampler_ == "structured")
                samples = sampleStructuredStates(model, bounds, numPositions_, numAnglePairs_, seed_);
            else if (gridAngles_ == "connecting")
                samples = sampleGridStates(
                    bounds, gridSpacing_,
                    gridConnectingAttitudes(model, bounds, gridSpacing_, static_cast<int>(gridAngleSteps_)));
            else
                samples = sampleGridStates(model, bounds, gridSpacing_, numAnglePairs_, seed_);

            checkMemoryEstimate("TrimFMT with " + std::to_string(samples.size()) + " samples",
                                static_cast<double>(samples.size()) * bytesPerSample, fewer);

            const auto *gliderGoal = dynamic_cast<const GliderGoal *>(goal);
            std::vector<VehicleState> goals;
            if (gliderGoal)
            {
                // Deterministic goal nodes: the goal position with the required attitude, or with the attitudes the
                // sampler puts at every position.
                if (gliderGoal->attitude())
                    goals.push_back({gliderGoal->position(), *gliderGoal->attitude()});
                else
                    for (const Attitude &a : goalAttitudes(samples, model))
                        goals.push_back({gliderGoal->position(), a});
            }
            else if (const auto *gs = dynamic_cast<const ompl::base::GoalSampleableRegion *>(goal))
            {
                ompl::base::State *s = si_->allocState();
                const unsigned int count = std::min(gs->maxSampleCount(), goalSamples_);
                for (unsigned int i = 0; i < count; ++i)
                {
                    gs->sampleGoal(s);
                    goals.push_back(space->toVehicleState(s));
                }
                si_->freeState(s);
            }
            for (const VehicleState &g : goals)
                im.addNode(g, goal);
            std::size_t validSamples = 0;
            for (VehicleState v : samples)
            {
                if (ptc())
                    break;
                v.attitude.heading = inPlaneHeading(*space, v.attitude.heading);
                validSamples += im.addNode(v, goal) >= 0;
            }
            std::size_t goalNodes = 0;
            for (const auto &n : im.nodes_)
                goalNodes += n.goal;
            if (!ptc())
                im.buildEdges(ptc);
            OMPL_INFORM("%s: %zu valid samples of %zu, %zu nodes at %zu positions, %zu candidate pairs",
                        getName().c_str(), validSamples, samples.size(), im.nodes_.size(), im.positions_.size(),
                        im.edges_.size());

            const int found = ptc() ? -1 : im.run(ptc);
            if (ptc())
                im.interrupted_ = true;

            int best = found;
            if (best < 0)
                for (std::size_t i = 0; i < im.nodes_.size(); ++i)
                    if (im.nodes_[i].goal && im.nodes_[i].state != Impl::Unvisited &&
                        (best < 0 || im.nodes_[i].cost < im.nodes_[best].cost))
                        best = static_cast<int>(i);
            bool approximate = false;
            double approximateDifference = 0.0;
            if (best < 0)
            {
                double nearest = kInf;
                for (std::size_t i = 0; i < im.nodes_.size(); ++i)
                {
                    if (im.nodes_[i].state == Impl::Unvisited)
                        continue;
                    double d = kInf;
                    if (gliderGoal)
                    {
                        Eigen::Vector3d offset = im.positions_[im.nodes_[i].position] - gliderGoal->position();
                        if (gliderGoal->anyDepth())
                            offset.z() = 0.0;
                        d = offset.norm();
                    }
                    else
                        goal->isSatisfied(im.state(static_cast<int>(i)), &d);
                    if (d < nearest)
                    {
                        nearest = d;
                        best = static_cast<int>(i);
                    }
                }
                approximate = best >= 0;
                approximateDifference = nearest;
            }

            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::size_t connected = 0;
            for (const auto &n : im.nodes_)
                connected += n.state != Impl::Unvisited;
            stats_ = {{"samples", static_cast<double>(im.nodes_.size())},
                      {"positions", static_cast<double>(im.positions_.size())},
                      {"goal_nodes", static_cast<double>(goalNodes)},
                      {"nodes_connected", static_cast<double>(connected)},
                      {"iterations", static_cast<double>(im.iterations_)},
                      {"candidate_pairs", static_cast<double>(im.edges_.size())},
                      {"pruned", static_cast<double>(im.pruned_)},
                      {"shots", static_cast<double>(im.shots_)},
                      {"shots_feasible", static_cast<double>(im.shotsFeasible_)},
                      {"cache_hits", static_cast<double>(im.cacheHits_)},
                      {"collision_checks", static_cast<double>(im.collisionChecks_)},
                      {"collisions", static_cast<double>(im.collisions_)},
                      {"threads", static_cast<double>(im.pool_.size())},
                      {"interrupted", im.interrupted_ ? 1.0 : 0.0},
                      {"solve_time_s", seconds}};

            if (best < 0)
            {
                OMPL_INFORM("%s: no solution (%zu nodes connected)", getName().c_str(), connected);
                return im.interrupted_ ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::ABORT;
            }

            solution_ = im.chainTo(best);
            solution_->exact = !approximate;
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (int n = best; n >= 0; n = im.nodes_[n].parent)
                path->append(im.state(n));
            path->reverse();
            ompl::base::PlannerSolution psol(path);
            psol.setPlannerName(getName());
            if (approximate)
                psol.setApproximate(approximateDifference);
            if (pdef_->hasOptimizationObjective())
                psol.setOptimized(pdef_->getOptimizationObjective(), ompl::base::Cost(solution_->cost), !approximate);
            pdef_->addSolutionPath(psol);
            OMPL_INFORM("%s: %s solution of %zu nodes, %.4f J, after %zu shots (%zu pruned) in %.2f s",
                        getName().c_str(), approximate ? "approximate" : "exact", solution_->nodes.size(),
                        solution_->cost, im.shots_, im.pruned_, seconds);
            return {true, approximate};
        }

        void TrimFMT::getPlannerData(ompl::base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            if (!impl_)
                return;
            // Planner data needs every connected node as a state; the graph makes them on demand.
            Impl &im = *impl_;
            for (int s : im.starts_)
                data.addStartVertex(ompl::base::PlannerDataVertex(im.state(s)));
            for (std::size_t i = 0; i < im.nodes_.size(); ++i)
            {
                const auto &n = im.nodes_[i];
                if (n.goal && n.state != Impl::Unvisited)
                    data.addGoalVertex(ompl::base::PlannerDataVertex(im.state(static_cast<int>(i))));
                if (n.parent >= 0)
                    data.addEdge(ompl::base::PlannerDataVertex(im.state(n.parent)),
                                 ompl::base::PlannerDataVertex(im.state(static_cast<int>(i))));
            }
        }
    }  // namespace glider
}  // namespace ompl
