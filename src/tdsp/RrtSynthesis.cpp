#include "ompl_glider/tdsp/RrtSynthesis.hpp"

#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kPi = boost::math::double_constants::pi;
            // Crossings this close to a grid vertex (as a fraction of the line) belong to no line, as in FlowGraph.
            constexpr double kVertexMargin = 1e-3;

            /** A vertex of a stage's forest: a root (one of the kept branches) or the end of a tree edge. */
            struct Vertex
            {
                FlowVehicleState state;
                int parent{-1};
                int root{-1};
                std::vector<FlowLeg> legs;
                bool arrived{false};
            };

            /** The heading that carries the vehicle (horizontal water speed \a speed) straight towards \a target
                in the local current \a w, or straight at it when the current is too strong to compensate; with the
                ground speed along it. */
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

            /** The region union a stage grows in, its target (a state line or the goal region) and its sampler. */
            class Stage
            {
            public:
                Stage(const FlowGraph &graph, int fromNode, int target, const EnvironmentPtr &environment,
                      const Eigen::Vector3d &reference)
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
                    const auto &node = nodes[static_cast<std::size_t>(target)];
                    if (target == graph.goalNode())
                    {
                        // The crossing is located to within the integrator's tolerance: aim that much inside, so
                        // that it lands within the goal's radius rather than on it.
                        const auto &problem = graph.problem();
                        goal_ = problem.goal;
                        flat_ = problem.goalAnyDepth || !problem.vehicle.isGlider();
                        radius_ = std::max(0.0, problem.goalTolerance - 10.0 * graph.settings().integrator.absTol);
                    }
                    else
                    {
                        lineA_ = node.lineA;
                        along_ = (node.lineB - node.lineA).normalized();
                        sign_ = side(reference) < 0.0 ? -1.0 : 1.0;
                    }
                }

                /** Signed distance to the target, positive on the side the stage starts from: the state line (a
                    vertical plane for a glider) or the goal region (a disc, or a ball at a goal depth). */
                double toTarget(const Eigen::Vector3d &p) const
                {
                    if (target_ != graph_.goalNode())
                        return sign_ * side(p);
                    Eigen::Vector3d d = p - goal_;
                    if (flat_)
                        d.z() = 0.0;
                    return d.norm() - radius_;
                }

                /** True if reaching the target at \a p counts as arriving there (not through a grid vertex). */
                bool arrives(const Eigen::Vector3d &p) const
                {
                    if (target_ == graph_.goalNode())
                        return graph_.atGoal(p);
                    const auto &node = graph_.nodes()[static_cast<std::size_t>(target_)];
                    const Eigen::Vector2d along = node.lineB - node.lineA;
                    const double u = (p.head<2>() - node.lineA).dot(along) / along.squaredNorm();
                    return u >= kVertexMargin && u <= 1.0 - kVertexMargin;
                }

                /** Cut the legs before their first sample outside the stage's regions (an edge that leaves them
                    ends at their border, as the RRT's extend step would). Returns nothing if no motion is left or
                    what is left hits an obstacle, else whether it was cut. */
                std::optional<bool> clip(std::vector<FlowLeg> &legs) const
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
                    bool cut = false;
                    for (std::size_t i = 0; i < legs.size() && !cut; ++i)
                    {
                        auto &trajectory = legs[i].trajectory;
                        const auto out = std::find_if(trajectory.begin(), trajectory.end(),
                                                      [&](const TrajectoryPoint &sample) { return !inside(sample.p); });
                        if (out == trajectory.end())
                            continue;
                        cut = true;
                        trajectory.erase(out, trajectory.end());
                        legs.resize(trajectory.size() < 2 ? i : i + 1);
                    }
                    if (legs.empty())
                        return std::nullopt;
                    for (auto &leg : legs)
                    {
                        leg.duration = leg.trajectory.back().t - leg.startTime;
                        std::vector<Eigen::Vector3d> polyline;
                        polyline.reserve(leg.trajectory.size());
                        for (const auto &sample : leg.trajectory)
                            polyline.push_back(sample.p);
                        if (environment_ && !environment_->isPathValid(polyline))
                            return std::nullopt;
                    }
                    return cut;
                }

                /** The point at fraction \a u along the target line (the goal's centre for the goal). */
                Eigen::Vector2d along(double u) const
                {
                    const auto &node = graph_.nodes()[static_cast<std::size_t>(target_)];
                    if (target_ == graph_.goalNode() || !node.hasLine)
                        return node.position.head<2>();
                    return node.lineA + u * (node.lineB - node.lineA);
                }

                /** A sample (x, y): on the target with probability \a bias, else uniform over the regions by area. */
                Eigen::Vector2d sample(std::mt19937_64 &rng, double bias) const
                {
                    std::uniform_real_distribution<double> unit(0.0, 1.0);
                    const double pick = unit(rng);
                    const double u = unit(rng), v = unit(rng);
                    if (pick < bias)
                        return along(u);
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
                double side(const Eigen::Vector3d &p) const
                {
                    const Eigen::Vector2d r = p.head<2>() - lineA_;
                    return along_.x() * r.y() - along_.y() * r.x();
                }

                const FlowGraph &graph_;
                int target_;
                EnvironmentPtr environment_;
                std::vector<int> regions_;
                std::vector<double> area_;
                Eigen::Vector2d lineA_{Eigen::Vector2d::Zero()}, along_{Eigen::Vector2d::UnitX()};
                double sign_{1.0};
                Eigen::Vector3d goal_{Eigen::Vector3d::Zero()};
                bool flat_{true};
                double radius_{0.0};
            };

            /** A branch on a node's state line (or at the start or the goal) with its ranking score. */
            struct Ranked
            {
                SynthesisBranch branch;
                int node{-1};
                double score{0.0};
            };

            /** The \a count best-ranked branches (\a ranked is sorted by score), first the best one of every
                stretch (one of \a count per state line) so that branches crossing at different places survive:
                the line's T_s' ranks every crossing of it alike, and only where a branch crosses decides how
                straight it can go on. */
            std::vector<Ranked> keepSpread(std::vector<Ranked> ranked, const FlowGraph &graph, std::size_t count)
            {
                if (ranked.size() <= count)
                    return ranked;
                std::vector<bool> taken(ranked.size(), false);
                std::set<std::pair<int, long>> stretches;
                for (std::size_t i = 0; i < ranked.size() && stretches.size() < count; ++i)
                {
                    const long stretch = lineStretch(graph.nodes()[static_cast<std::size_t>(ranked[i].node)],
                                                     ranked[i].branch.state.p, static_cast<long>(count));
                    taken[i] = stretches.insert({ranked[i].node, stretch}).second;
                }
                std::vector<Ranked> kept;
                for (std::size_t i = 0; i < ranked.size(); ++i)
                    if (taken[i])
                        kept.push_back(std::move(ranked[i]));
                for (std::size_t i = 0; i < ranked.size() && kept.size() < count; ++i)
                    if (!taken[i])
                        kept.push_back(std::move(ranked[i]));
                std::stable_sort(kept.begin(), kept.end(),
                                 [](const Ranked &a, const Ranked &b) { return a.score < b.score; });
                return kept;
            }

            /** The solved policy's move from \a node at \a t: the out-edge minimising C(t) + T_to(t + C(t)), or -1;
                targets in \a excluded do not count. */
            int policyNext(const FlowGraph &graph, const DiscreteSolution &discrete, int node, double t,
                           const std::vector<int> &excluded = {})
            {
                int next = -1;
                double best = std::numeric_limits<double>::infinity();
                for (const auto &edge : graph.edges())
                {
                    if (edge.from != node || std::count(excluded.begin(), excluded.end(), edge.to) > 0)
                        continue;
                    const auto travel = profileAt(edge.travelTime, t);
                    if (!travel)
                        continue;
                    const auto rest = profileAt(discrete.travelTimes[static_cast<std::size_t>(edge.to)], t + *travel);
                    if (rest && *travel + *rest < best)
                    {
                        best = *travel + *rest;
                        next = edge.to;
                    }
                }
                return next;
            }

            /** The sawtooth phase a branch ends in: that of its last leg (an ASV always "dives"). */
            bool divingAfter(const FlowGraph &graph, const FlowLeg &leg)
            {
                return !graph.problem().vehicle.isGlider() || leg.trim.glideAngle < 0.0;
            }

            /** One stage's forest, grown from the kept branches (its roots) towards the stage's target. */
            class StageForest
            {
            public:
                StageForest(const FlowGraph &graph, const std::vector<SynthesisBranch> &roots, int fromNode, int target,
                            const RrtSynthesisSettings &settings, const EnvironmentPtr &environment, unsigned long seed,
                            const StopRequest &stop, std::size_t &integrations)
                    : graph_(graph),
                      roots_(roots),
                      settings_(settings),
                      stop_(stop),
                      integrations_(integrations),
                      stage_(graph, fromNode, target, environment, roots.front().state.p),
                      glides_(glideSpeeds(graph)),
                      integrator_(edgeIntegrator(graph, settings)),
                      rng_(seed)
                {
                    for (std::size_t r = 0; r < roots.size(); ++r)
                        forest_.push_back({roots[r].state, -1, static_cast<int>(r), {}, false});
                }

                /** Grow the forest with \a settings.samplesPerStage samples; returns the branches that arrived. Sets
                    \a stopped if the stop cut it short. */
                std::vector<SynthesisBranch> run(bool &stopped)
                {
                    // First every root tries straight connections to points spread along the target (in a steady
                    // current the fastest way across a stage is straight, which random extensions rarely find).
                    const std::size_t spread = static_cast<std::size_t>(std::max(1, settings_.branches));
                    // Each extension integrates a whole edge per candidate: the stop is polled before every one.
                    for (std::size_t r = 0; r < roots_.size(); ++r)
                        for (std::size_t i = 0; i < spread && !(stop_ && stop_()); ++i)
                            extend(r, stage_.along((static_cast<double>(i) + 0.5) / static_cast<double>(spread)), true);
                    for (int s = 0; s < settings_.samplesPerStage; ++s)
                    {
                        if (stop_ && stop_())
                        {
                            stopped = true;
                            break;
                        }
                        const Eigen::Vector2d q = stage_.sample(rng_, settings_.goalBias);
                        const std::optional<std::size_t> vertex = nearest(q);
                        if (!vertex)
                            break;
                        extend(*vertex, q, false);
                    }
                    if (stopped)
                        return {};
                    return arrivedBranches(stopped);
                }

            private:
                /** The |gamma| values of the glider's control set (0 for an ASV) with their horizontal speeds. */
                static std::vector<std::pair<double, double>> glideSpeeds(const FlowGraph &graph)
                {
                    const auto &vehicle = graph.problem().vehicle;
                    std::vector<std::pair<double, double>> glides;
                    for (const auto &control : graph.controls())
                        if (std::none_of(glides.begin(), glides.end(),
                                         [&](const auto &g) { return g.first == control.glideAngle; }))
                        {
                            Attitude trim;
                            trim.glideAngle = -control.glideAngle;
                            trim.ballast = vehicle.glider.ballastFor(trim.glideAngle);
                            glides.emplace_back(control.glideAngle,
                                                vehicle.isGlider() ? vehicle.glider.waterVelocity(trim).head<2>().norm()
                                                                   : vehicle.asvSpeed);
                        }
                    return glides;
                }

                /** The graph's integrator at the RRT's tolerance. Tree edges are short and cut at their first sample
                    outside the stage's regions: one sample per step, at most the graph's sample spacing apart. */
                static IntegratorSettings edgeIntegrator(const FlowGraph &graph, const RrtSynthesisSettings &settings)
                {
                    IntegratorSettings integrator = graph.settings().integrator;
                    integrator.absTol = integrator.relTol = settings.integratorTolerance;
                    if (integrator.sampleStep > 0.0)
                        integrator.maxStep = std::min(integrator.maxStep, integrator.sampleStep);
                    return integrator;
                }

                /** The vertex nearest to \a q in the plane that has not arrived, or nothing. */
                std::optional<std::size_t> nearest(const Eigen::Vector2d &q) const
                {
                    std::size_t closest = 0;
                    double best = std::numeric_limits<double>::infinity();
                    for (std::size_t v = 0; v < forest_.size(); ++v)
                    {
                        const double d2 = (forest_[v].state.p.head<2>() - q).squaredNorm();
                        if (!forest_[v].arrived && d2 < best)
                        {
                            best = d2;
                            closest = v;
                        }
                    }
                    if (!std::isfinite(best))
                        return std::nullopt;
                    return closest;
                }

                /** Extend vertex \a index towards \a q: the steered heading for every |gamma| and, unless
                    \a straight, evenly spaced headings from it cycling through the |gamma| values; the candidate
                    ending closest to q joins the forest. A straight connection is held until it crosses (or for the
                    longest edge). */
                void extend(std::size_t index, const Eigen::Vector2d &q, bool straight)
                {
                    const FlowVehicleState from = forest_[index].state;
                    Eigen::Vector2d current = Eigen::Vector2d::Zero();
                    try
                    {
                        current = graph_.problem().flow->velocity(from.p, from.t).head<2>();
                    }
                    catch (const OutOfDomainError &)
                    {
                        return;
                    }
                    const int extra = std::max(0, settings_.extendHeadings);
                    const double length = (from.p.head<2>() - q).norm();
                    std::optional<Vertex> chosen;
                    double chosenMiss = std::numeric_limits<double>::infinity();
                    const std::size_t candidates = glides_.size() + (straight ? 0 : static_cast<std::size_t>(extra));
                    double steered0 = 0.0;
                    for (std::size_t c = 0; c < candidates; ++c)
                    {
                        const auto &[glide, speed] = glides_[c % glides_.size()];
                        const auto [steered, ground] = steer(from.p.head<2>(), q, current, speed);
                        if (c == 0)
                            steered0 = steered;
                        const double heading =
                            c < glides_.size()
                                ? steered
                                : steered0 + 2.0 * kPi * static_cast<double>(c - glides_.size() + 1) / (extra + 1);
                        const double duration = ground > 0.0 && !straight
                                                    ? std::min(settings_.maxEdgeDuration, length / ground)
                                                    : settings_.maxEdgeDuration;
                        if (!(duration > 0.0))
                            continue;
                        // Each candidate integrates a whole edge (nine of them with the default extra headings).
                        if (stop_ && stop_())
                            return;
                        std::optional<Vertex> edge = edgeFrom(index, {heading, glide}, duration);
                        if (!edge)
                            continue;
                        const double miss = (edge->state.p.head<2>() - q).norm();
                        if (miss < chosenMiss)
                        {
                            chosenMiss = miss;
                            chosen = std::move(edge);
                        }
                    }
                    if (!chosen)
                        return;
                    forest_.push_back(std::move(*chosen));
                    if (forest_.back().arrived)
                        arrivals_.push_back(static_cast<int>(forest_.size()) - 1);
                }

                /** The tree edge holding \a control from vertex \a index for \a duration (or until it crosses the
                    target), cut to the stage's regions; nothing if it fails, hits an obstacle, does not advance in
                    time or reaches the target without arriving there. */
                std::optional<Vertex> edgeFrom(std::size_t index, const FlowControl &control, double duration)
                {
                    const FlowVehicleState &from = forest_[index].state;
                    ++integrations_;
                    FlowHold held = graph_.hold(
                        from, control, duration, [this](const Eigen::Vector3d &p) { return stage_.toTarget(p); },
                        &integrator_);
                    if (held.failed || held.legs.empty())
                        return std::nullopt;
                    const auto cut = stage_.clip(held.legs);
                    if (!cut)
                        return std::nullopt;
                    const TrajectoryPoint &end = held.legs.back().trajectory.back();
                    // An edge cut or timed out exactly on the target has arrived there too.
                    const bool arrived =
                        (held.stopped && !*cut) || stage_.toTarget(end.p) <= graph_.settings().integrator.absTol;
                    if ((arrived && !stage_.arrives(end.p)) || !(end.t > from.t))
                        return std::nullopt;
                    const bool diving = divingAfter(graph_, held.legs.back());
                    return Vertex{{end.p, end.t, diving},
                                  static_cast<int>(index),
                                  forest_[index].root,
                                  std::move(held.legs),
                                  arrived};
                }

                /** The arrived vertices' branches: each root's path followed by the tree edges to the vertex. Sets
                    \a stopped (and returns none) if the stop comes first. */
                std::vector<SynthesisBranch> arrivedBranches(bool &stopped) const
                {
                    std::vector<SynthesisBranch> arrived;
                    // Every arrival copies its root's whole path: 40,000 of them took 0.07 s in test_termination's
                    // 12 x 3 grid with 200 branches, so the stop is polled before each.
                    for (int vertex : arrivals_)
                    {
                        if (stop_ && stop_())
                        {
                            stopped = true;
                            arrived.clear();
                            return arrived;
                        }
                        std::vector<const Vertex *> chain;
                        int v = vertex;
                        for (; forest_[static_cast<std::size_t>(v)].parent >= 0;
                             v = forest_[static_cast<std::size_t>(v)].parent)
                            chain.push_back(&forest_[static_cast<std::size_t>(v)]);
                        SynthesisBranch branch =
                            roots_[static_cast<std::size_t>(forest_[static_cast<std::size_t>(v)].root)];
                        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                            branch.legs.insert(branch.legs.end(), (*it)->legs.begin(), (*it)->legs.end());
                        branch.state = forest_[static_cast<std::size_t>(vertex)].state;
                        arrived.push_back(std::move(branch));
                    }
                    return arrived;
                }

                const FlowGraph &graph_;
                const std::vector<SynthesisBranch> &roots_;
                const RrtSynthesisSettings &settings_;
                const StopRequest &stop_;
                std::size_t &integrations_;
                const Stage stage_;
                const std::vector<std::pair<double, double>> glides_;
                const IntegratorSettings integrator_;
                std::mt19937_64 rng_;
                std::vector<Vertex> forest_;
                std::vector<int> arrivals_;
            };

            /** The final shot of the thesis: from a branch on a line feeding the goal, one shot into its region,
                checked against the synthesis environment. */
            std::optional<SynthesisBranch> shootGoal(const FlowGraph &graph, const SynthesisBranch &branch,
                                                     const EnvironmentPtr &environment, std::size_t &integrations)
            {
                ++integrations;
                const auto leg = graph.shoot(branch.state, graph.goalNode());
                if (!leg || !graph.atGoal(leg->trajectory.back().p))
                    return std::nullopt;
                std::vector<Eigen::Vector3d> polyline;
                for (const auto &sample : leg->trajectory)
                    polyline.push_back(sample.p);
                if (environment && !environment->isPathValid(polyline))
                    return std::nullopt;
                SynthesisBranch done = branch;
                done.legs.push_back(*leg);
                done.state = {leg->trajectory.back().p, leg->startTime + leg->duration, divingAfter(graph, *leg)};
                return done;
            }
        }  // namespace

        SynthesisResult synthesiseRrt(const FlowGraph &graph, const DiscreteSolution &discrete,
                                      const RrtSynthesisSettings &requested, const EnvironmentPtr &environment,
                                      const StopRequest &stop)
        {
            const auto begin = std::chrono::steady_clock::now();
            RrtSynthesisSettings settings = requested;
            if (!(settings.maxEdgeDuration > 0.0) && !graph.regions().empty())
            {
                const auto &region = graph.regions().front();
                const auto &vehicle = graph.problem().vehicle;
                const double speed = vehicle.isGlider() ? vehicle.glider.maxHorizontalSpeed() : vehicle.asvSpeed;
                settings.maxEdgeDuration = 2.0 * (region.upper - region.lower).minCoeff() / speed;
            }
            SynthesisResult result;
            if (!discrete.reachable || discrete.nodes.empty())
            {
                result.failure = "the goal cannot be reached on the graph from this departure";
                return result;
            }
            if (graph.kind() != GraphKind::Grid)
                throw InputError("HierarchicalRRT: RRT synthesis needs a state-line grid (graph: grid)");
            const bool policy = settings.mode == SynthesisMode::Policy;
            const auto count = static_cast<std::size_t>(std::max(1, settings.branches));
            const std::size_t scheduled = discrete.nodes.size() - 1;
            // The policy may loop more or less often than Lambda does; this only bounds a branch that never ends.
            const std::size_t maxStages = policy ? 4 * scheduled + 8 : scheduled;
            std::vector<Ranked> beam;
            const Eigen::Vector3d start = graph.problem().start;
            beam.push_back({{{start, discrete.departure, true}, {}}, graph.startNode(), 0.0});
            if (graph.problem().vehicle.isGlider())
                beam.push_back({{{start, discrete.departure, false}, {}}, graph.startNode(), 0.0});
            std::optional<SynthesisBranch> fastest;
            std::size_t integrations = 0;
            bool stopped = false;
            for (std::size_t k = 0; k < maxStages && !beam.empty() && !stopped; ++k)
            {
                // Branches that share their line and their next one grow one forest (schedule: all of them).
                std::map<std::pair<int, int>, std::vector<SynthesisBranch>> groups;
                for (const auto &ranked : beam)
                {
                    const int target = policy ? policyNext(graph, discrete, ranked.node, ranked.branch.state.t)
                                              : discrete.nodes[k + 1];
                    if (target >= 0)
                        groups[{ranked.node, target}].push_back(ranked.branch);
                }
                std::vector<Ranked> next;
                std::string blocked;
                for (const auto &[key, roots] : groups)
                {
                    const int fromNode = key.first;
                    int target = key.second;
                    std::vector<SynthesisBranch> arrived;
                    // A stage the tree cannot cross (an obstacle the graph does not know fills it) is retried
                    // towards the policy's next best moves from there, a few of them.
                    std::vector<int> tried;
                    for (;;)
                    {
                        const unsigned long seed = settings.seed * 1000003ULL + k * 7919ULL +
                                                   static_cast<unsigned long>(fromNode) * 131ULL +
                                                   static_cast<unsigned long>(target);
                        arrived =
                            StageForest(graph, roots, fromNode, target, settings, environment, seed, stop, integrations)
                                .run(stopped);
                        if (stopped)
                            break;
                        // One final shot per root (hundreds with many branches): the stop is polled before each.
                        if (target == graph.goalNode())
                            for (const auto &root : roots)
                            {
                                if (stop && stop())
                                {
                                    stopped = true;
                                    break;
                                }
                                if (auto done = shootGoal(graph, root, environment, integrations))
                                    arrived.push_back(std::move(*done));
                            }
                        if (stopped)
                            break;
                        if (arrived.empty() && blocked.empty())
                            blocked = graph.nodes()[static_cast<std::size_t>(fromNode)].name + " to " +
                                      graph.nodes()[static_cast<std::size_t>(target)].name;
                        if (!arrived.empty() || !policy || tried.size() >= 3)
                            break;
                        tried.push_back(target);
                        const int alternative = policyNext(graph, discrete, fromNode, roots.front().state.t, tried);
                        if (alternative < 0)
                            break;
                        target = alternative;
                    }
                    if (stopped)
                        break;
                    for (auto &branch : arrived)
                    {
                        if (stop && stop())
                        {
                            stopped = true;
                            break;
                        }
                        const double t = branch.state.t;
                        if (target == graph.goalNode() || graph.atGoal(branch.state.p))
                        {
                            if (!fastest || t < fastest->state.t)
                                fastest = std::move(branch);
                            continue;
                        }
                        double score = std::abs(t - discrete.times[std::min(k + 1, scheduled)]);
                        if (policy)
                        {
                            const auto rest = profileAt(discrete.travelTimes[static_cast<std::size_t>(target)], t);
                            if (!rest)
                                continue;
                            score = t + *rest;
                        }
                        next.push_back({std::move(branch), target, score});
                    }
                }
                if (stopped)
                    break;
                result.stages = k + 1;
                std::stable_sort(next.begin(), next.end(),
                                 [](const Ranked &a, const Ranked &b) { return a.score < b.score; });
                // Policy: a branch whose predicted arrival is no earlier than a complete one's cannot win.
                if (policy && fastest)
                    next.erase(std::find_if(next.begin(), next.end(),
                                            [&](const Ranked &r) { return r.score >= fastest->state.t; }),
                               next.end());
                next = keepSpread(std::move(next), graph, count);
                if (next.empty() && !fastest && !blocked.empty())
                    result.failure = "the RRT found no path from " + blocked + " (stage " + std::to_string(k + 1) +
                                     ") in " + std::to_string(settings.samplesPerStage) + " samples";
                if (!next.empty())
                    beam = std::move(next);
                else
                    break;
            }
            // Cut short, a complete branch found so far is still shown (as approximate: a later stage might have
            // found a faster one), else the branch that got furthest.
            if (stopped)
                result.failure = "stopped by the termination condition during synthesis";
            result.reached = fastest && !stopped;
            result.best = fastest ? std::move(*fastest) : beam.front().branch;
            if (!fastest && result.failure.empty())
                result.failure = "no branch reaches the goal within its tolerance";
            result.integrations = integrations;
            result.seconds = secondsSince(begin);
            result.stats.set(PlanStat::Branches, settings.branches);
            result.stats.set(PlanStat::RrtSamples, settings.samplesPerStage);
            result.stats.set(PlanStat::RrtEdgeDuration, settings.maxEdgeDuration);
            return result;
        }
    }  // namespace glider
}  // namespace ompl
