#include "ompl_glider/tdsp/BranchingSynthesis.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <tuple>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            /** How far past a replayed path's arrival (a fraction of its travel time) the search started from it
                still expands: the predicted arrivals t' + T_s'(t') are not lower bounds, and a search cut at the
                replay's own arrival keeps it too often where another departure's path is no longer the best. */
            constexpr double kReplaySlack = 0.05;

            /** A branch with the node whose state line it last crossed and its ranking score. */
            struct Candidate
            {
                SynthesisBranch branch;
                int node{-1};
                double score{0.0};
            };

            /** Keep the \a count best-scored candidates. Stable: ties keep generation order, so the result does not
                depend on the thread count. */
            std::vector<Candidate> selectCandidates(std::vector<Candidate> candidates, std::size_t count)
            {
                std::stable_sort(candidates.begin(), candidates.end(),
                                 [](const Candidate &a, const Candidate &b) { return a.score < b.score; });
                if (candidates.size() > count)
                    candidates.resize(count);
                return candidates;
            }

            /** Expand every branch by every control (or by one shot to \a shotTarget when it is >= 0) in parallel;
                each crossing is offered to \a accept, which returns its score or nothing to drop it. */
            template <typename Accept>
            std::vector<Candidate> expand(const FlowGraph &graph, const std::vector<Candidate> &beam,
                                          const std::vector<FlowControl> &controls, int shotTarget,
                                          const SynthesisSettings &settings, const StopRequest &stop,
                                          std::atomic<std::size_t> &integrations, const Accept &accept)
            {
                const bool glider = graph.problem().vehicle.isGlider();
                const std::size_t width = shotTarget >= 0 ? 1 : controls.size();
                std::vector<std::optional<Candidate>> slots(beam.size() * width);
                parallelFor(
                    slots.size(), settings.threads,
                    [&](std::size_t task)
                    {
                        const auto &from = beam[task / width];
                        Candidate next{from.branch, -1, 0.0};
                        ++integrations;
                        if (shotTarget >= 0)
                        {
                            const auto leg = graph.shoot(from.branch.state, shotTarget);
                            if (!leg)
                                return;
                            next.branch.state = stateAfter(*leg, glider ? leg->trim.glideAngle < 0.0 : true);
                            next.branch.legs.push_back(*leg);
                            next.node = shotTarget;
                        }
                        else
                        {
                            const auto crossing = graph.propagate(from.node, from.branch.state, controls[task % width],
                                                                  settings.maxStageDuration);
                            if (!crossing.crossed)
                                return;
                            next.branch.state = crossing.arrival;
                            next.branch.legs.insert(next.branch.legs.end(), crossing.legs.begin(), crossing.legs.end());
                            next.node = crossing.node;
                        }
                        const std::optional<double> score = accept(next);
                        if (!score)
                            return;
                        next.score = *score;
                        slots[task] = std::move(next);
                    },
                    stop);
                std::vector<Candidate> candidates;
                for (auto &slot : slots)
                    if (slot)
                        candidates.push_back(std::move(*slot));
                return candidates;
            }

            /** Finish a branch at the goal: already within tolerance, or one more shot. */
            std::optional<SynthesisBranch> finish(const FlowGraph &graph, SynthesisBranch branch,
                                                  std::atomic<std::size_t> &integrations)
            {
                if (graph.atGoal(branch.state.p))
                    return branch;
                const auto leg = graph.shoot(branch.state, graph.goalNode());
                ++integrations;
                if (!leg || !graph.atGoal(leg->trajectory.back().p))
                    return std::nullopt;
                const bool diving = graph.problem().vehicle.isGlider() ? leg->trim.glideAngle < 0.0 : true;
                branch.state = stateAfter(*leg, diving);
                branch.legs.push_back(*leg);
                return branch;
            }

            bool hasEdge(const FlowGraph &graph, int from, int to)
            {
                return std::any_of(graph.edges().begin(), graph.edges().end(),
                                   [&](const FlowGraphEdge &e) { return e.from == from && e.to == to; });
            }

            /** Policy-guided best-first synthesis. A branch that crosses state line s' at t' is ranked by its
                predicted arrival t' + w T_s'(t'), with T_s' the exact travel-time function of the solved policy;
                branches are expanded best first, a fixed batch at a time (so the result does not depend on the
                thread count), and a branch is dropped when one that crossed the same stretch of the same line in the
                same time partition did so earlier (arriving earlier there is never worse within a partition, and a
                static flow has one partition). Completed branches compete in the same queue by their true arrival,
                so the first one popped is the fastest found. The search tree keeps only each branch's parent and
                control; the winner's legs are integrated again (deterministically) at the end. */
            class PolicySearch
            {
            public:
                PolicySearch(const FlowGraph &graph, const DiscreteSolution &discrete,
                             const std::vector<FlowControl> &controls, const SynthesisSettings &settings,
                             const StopRequest &stop, std::atomic<std::size_t> &integrations,
                             const std::vector<Candidate> &starts, std::optional<SynthesisBranch> &fastest,
                             double slack, std::string &failure)
                    : graph_(graph),
                      discrete_(discrete),
                      controls_(controls),
                      settings_(settings),
                      stop_(stop),
                      integrations_(integrations),
                      fastest_(fastest),
                      slack_(slack),
                      failure_(failure),
                      roadmap_(graph.kind() == GraphKind::Roadmap),
                      glider_(graph.problem().vehicle.isGlider()),
                      bins_(std::max(1, settings.branches))
                {
                    for (const auto &start : starts)
                        push({-1, -1, start.node, start.branch.state, false, 0.0}, 0.0);
                    firstArrival_ = bound();
                }

                /** Expand batch after batch until a completed branch is popped first, nothing open promises to
                    beat the bound, the queue runs dry, the expansion limit is reached or the stop comes. Returns the
                    expansions done. */
                std::size_t run()
                {
                    while (!open_.empty() && expansions_ < settings_.maxExpansions)
                    {
                        if (stop_ && stop_())
                        {
                            failure_ = "stopped by the termination condition during synthesis";
                            return expansions_;
                        }
                        const std::optional<std::vector<std::size_t>> batch = popBatch();
                        if (!batch)
                            return expansions_;
                        expansions_ += batch->size();
                        finishAtGoal(*batch);
                        expandBatch(*batch);
                    }
                    if (!fastest_)
                        failure_ = expansions_ >= settings_.maxExpansions
                                       ? "synthesis expanded its limit of " + std::to_string(settings_.maxExpansions) +
                                             " branches without reaching the goal"
                                       : "no branch reaches the goal within its tolerance";
                    return expansions_;
                }

            private:
                struct Entry
                {
                    long parent;  // -1 for a start
                    int control;  // index into controls; -1 for the final shot or a start
                    int node;     // the node reached (the goal for a completed branch)
                    FlowVehicleState state;
                    bool complete;
                    double limit;  // the longest hold of the propagation that reached it, to rebuild it exactly
                };
                using Key = std::pair<double, std::size_t>;

                void push(const Entry &entry, double score)
                {
                    open_.push({score, tree_.size()});
                    tree_.push_back(entry);
                }

                std::tuple<int, long, long> cell(const Entry &e) const
                {
                    const auto &times = graph_.partitionTimes();
                    const long bin = lineStretch(graph_.nodes()[static_cast<std::size_t>(e.node)], e.state.p, bins_);
                    const long partition =
                        static_cast<long>(std::upper_bound(times.begin(), times.end(), e.state.t) - times.begin());
                    return std::make_tuple(e.node, bin, partition);
                }

                /** A known path bounds the search at its arrival, or \a slack (a fraction of its travel time) later. */
                double bound() const
                {
                    return fastest_ ? fastest_->state.t + slack_ * (fastest_->state.t - discrete_.departure)
                                    : std::numeric_limits<double>::infinity();
                }

                /** Pop the next batch of branches to expand, dropping those whose cell was crossed earlier; nothing
                    when the search ends here (the bound is reached, or a completed branch comes first). */
                std::optional<std::vector<std::size_t>> popBatch()
                {
                    constexpr std::size_t kBatch = 8;
                    std::vector<std::size_t> batch;
                    while (!open_.empty() && batch.size() < kBatch)
                    {
                        const auto [score, index] = open_.top();
                        // A path already known (the schedule's) arrives no later than anything still open promises.
                        if (batch.empty() && !(score < bound()))
                            return std::nullopt;
                        if (tree_[index].complete)
                        {
                            if (batch.empty())
                            {
                                std::optional<SynthesisBranch> found = rebuild(index);
                                if (!found)
                                    failure_ = "stopped by the termination condition during synthesis";
                                else if (!fastest_ || found->state.t < fastest_->state.t)
                                    fastest_ = std::move(found);
                                return std::nullopt;
                            }
                            // Expand the batch first: one of its branches may still finish earlier.
                            break;
                        }
                        open_.pop();
                        const auto key = cell(tree_[index]);
                        const auto seen = earliest_.find(key);
                        if (seen != earliest_.end() && seen->second <= tree_[index].state.t)
                            continue;
                        earliest_[key] = tree_[index].state.t;
                        batch.push_back(index);
                    }
                    return batch;
                }

                /** Offer every branch of \a batch on a line feeding the goal (or at it) the final shot; the
                    completed ones join the queue by their true arrival. */
                void finishAtGoal(const std::vector<std::size_t> &batch)
                {
                    for (std::size_t index : batch)
                    {
                        const Entry &entry = tree_[index];
                        if (entry.node != graph_.goalNode() && !hasEdge(graph_, entry.node, graph_.goalNode()))
                            continue;
                        if (const auto done = finish(graph_, SynthesisBranch{entry.state, {}}, integrations_))
                        {
                            push({static_cast<long>(index), -1, graph_.goalNode(), done->state, true, 0.0},
                                 done->state.t);
                            firstArrival_ = std::min(firstArrival_, done->state.t);
                        }
                    }
                }

                /** Expand the branches of \a batch not at the goal in parallel; the children join the queue in task
                    order. */
                void expandBatch(const std::vector<std::size_t> &batch)
                {
                    // Grid: every control from every branch. Roadmap: a shot along every edge out of its node, at
                    // the branch's actual time (the option is then the edge index).
                    std::vector<std::pair<std::size_t, int>> tasks;
                    for (std::size_t parent : batch)
                    {
                        if (tree_[parent].node == graph_.goalNode())
                            continue;
                        if (!roadmap_)
                            for (std::size_t c = 0; c < controls_.size(); ++c)
                                tasks.emplace_back(parent, static_cast<int>(c));
                        else
                            for (std::size_t e = 0; e < graph_.edges().size(); ++e)
                                if (graph_.edges()[e].from == tree_[parent].node)
                                    tasks.emplace_back(parent, static_cast<int>(e));
                    }
                    std::vector<std::optional<std::pair<Entry, double>>> slots(tasks.size());
                    parallelFor(
                        slots.size(), settings_.threads,
                        [&](std::size_t task) { slots[task] = child(tasks[task].first, tasks[task].second); }, stop_);
                    for (const auto &slot : slots)
                        if (slot)
                            push(slot->first, slot->second);
                }

                /** The child of tree entry \a parent by control (grid) or edge (roadmap) \a option, with its
                    predicted arrival; nothing if it crosses no line or the policy does not reach the goal from it. */
                std::optional<std::pair<Entry, double>> child(std::size_t parent, int option) const
                {
                    const Entry &from = tree_[parent];
                    ++integrations_;
                    Entry next{static_cast<long>(parent), option, -1, from.state, false, 0.0};
                    if (roadmap_)
                    {
                        const int to = graph_.edges()[static_cast<std::size_t>(option)].to;
                        const auto leg = graph_.shoot(from.state, to);
                        if (!leg)
                            return std::nullopt;
                        next.node = to;
                        next.state = stateAfter(*leg, glider_ ? leg->trim.glideAngle < 0.0 : true);
                    }
                    else
                    {
                        const double limit = std::min(settings_.maxStageDuration, firstArrival_ - from.state.t);
                        if (!(limit > 0.0))
                            return std::nullopt;
                        const auto crossing =
                            graph_.propagate(from.node, from.state, controls_[static_cast<std::size_t>(option)], limit);
                        next.limit = limit;
                        if (!crossing.crossed)
                            return std::nullopt;
                        next.node = crossing.node;
                        next.state = crossing.arrival;
                    }
                    const auto remaining =
                        profileAt(discrete_.travelTimes[static_cast<std::size_t>(next.node)], next.state.t);
                    if (!remaining)
                        return std::nullopt;
                    return std::make_pair(next, next.state.t + settings_.heuristicWeight * *remaining);
                }

                /** Rebuild the legs of tree entry \a index by integrating its controls again from the root. Every
                    step starts from its parent's stored state, so the steps run in parallel and the stop is polled
                    between them (nothing is rebuilt if it comes first). */
                std::optional<SynthesisBranch> rebuild(std::size_t index) const
                {
                    std::vector<std::size_t> chain;
                    for (long i = static_cast<long>(index); i >= 0; i = tree_[static_cast<std::size_t>(i)].parent)
                        chain.push_back(static_cast<std::size_t>(i));
                    std::reverse(chain.begin(), chain.end());
                    std::vector<std::vector<FlowLeg>> steps(chain.size() - 1);
                    const bool finished = parallelFor(
                        steps.size(), settings_.threads,
                        [&](std::size_t k)
                        {
                            const Entry &step = tree_[chain[k + 1]];
                            const FlowVehicleState &from = tree_[static_cast<std::size_t>(step.parent)].state;
                            if (step.control >= 0 && roadmap_)
                            {
                                const int to = graph_.edges()[static_cast<std::size_t>(step.control)].to;
                                if (const auto leg = graph_.shoot(from, to))
                                    steps[k].push_back(*leg);
                            }
                            else if (step.control >= 0)
                                steps[k] = graph_
                                               .propagate(tree_[static_cast<std::size_t>(step.parent)].node, from,
                                                          controls_[static_cast<std::size_t>(step.control)], step.limit)
                                               .legs;
                            else if (const auto done = finish(graph_, SynthesisBranch{from, {}}, integrations_))
                                steps[k] = done->legs;
                        },
                        stop_);
                    if (!finished)
                        return std::nullopt;
                    SynthesisBranch branch{tree_[index].state, {}};
                    for (auto &legs : steps)
                        branch.legs.insert(branch.legs.end(), std::make_move_iterator(legs.begin()),
                                           std::make_move_iterator(legs.end()));
                    return branch;
                }

                const FlowGraph &graph_;
                const DiscreteSolution &discrete_;
                const std::vector<FlowControl> &controls_;
                const SynthesisSettings &settings_;
                const StopRequest &stop_;
                std::atomic<std::size_t> &integrations_;
                std::optional<SynthesisBranch> &fastest_;
                const double slack_;
                std::string &failure_;
                const bool roadmap_;
                const bool glider_;
                const long bins_;
                // Deques: the tree grows to millions of entries, and a vector's doubling copies them all at once,
                // where the stop cannot be polled (0.09 s on test_termination's 60 x 10 grid).
                std::deque<Entry> tree_;
                std::priority_queue<Key, std::deque<Key>, std::greater<Key>> open_;
                std::map<std::tuple<int, long, long>, double> earliest_;
                // The earliest completed arrival so far: a branch can only rank below it by crossing a line before
                // it (its score is at least its time), so no propagation needs to run past it. Updated between
                // batches only, so the search does not depend on the thread count.
                double firstArrival_{0.0};
                std::size_t expansions_{0};
            };
        }  // namespace

        std::size_t policyExpansionLimit(const FlowGraph &graph, const SynthesisSettings &settings)
        {
            if (settings.maxExpansions > 0)
                return settings.maxExpansions;
            // An expansion propagates every control, as a (node, partition) task of the build does: allow the
            // search about four times the build's work.
            const double tasks =
                4.0 * static_cast<double>(graph.nodes().size()) * static_cast<double>(graph.partitionTimes().size());
            return static_cast<std::size_t>(std::clamp(tasks, 2000.0, 400000.0));
        }

        SynthesisResult synthesiseBranching(const FlowGraph &graph, const DiscreteSolution &discrete,
                                            const SynthesisSettings &requested, const StopRequest &stop,
                                            const std::optional<SynthesisBranch> &known)
        {
            SynthesisSettings settings = requested;
            if (!(settings.maxStageDuration > 0.0))
                settings.maxStageDuration = graph.settings().maxEdgeDuration;
            settings.maxExpansions = policyExpansionLimit(graph, requested);
            const auto begin = std::chrono::steady_clock::now();
            SynthesisResult result;
            if (!discrete.reachable || discrete.nodes.empty())
            {
                result.failure = "the goal cannot be reached on the graph from this departure";
                return result;
            }
            const bool glider = graph.problem().vehicle.isGlider();
            const bool roadmap = graph.kind() == GraphKind::Roadmap;
            const auto controls = graph.controls();
            const auto count = static_cast<std::size_t>(std::max(1, settings.branches));
            std::atomic<std::size_t> integrations{0};
            std::vector<Candidate> beam;
            const Eigen::Vector3d startPosition = graph.problem().start;
            beam.push_back({{{startPosition, discrete.departure, true}, {}}, graph.startNode(), 0.0});
            if (glider)
                beam.push_back({{{startPosition, discrete.departure, false}, {}}, graph.startNode(), 0.0});
            std::optional<SynthesisBranch> fastest;
            auto offerComplete = [&](const std::vector<Candidate> &arrived)
            {
                // One shot per kept branch (hundreds with many branches): the stop is polled before each.
                for (const auto &candidate : arrived)
                {
                    if (stop && stop())
                        break;
                    auto done = finish(graph, candidate.branch, integrations);
                    if (done && (!fastest || done->state.t < fastest->state.t))
                        fastest = std::move(done);
                }
            };

            if (settings.mode == SynthesisMode::Schedule)
            {
                // Thesis 6.1.2: follow Lambda line by line, keeping the N arrivals closest to the schedule. On a
                // roadmap every stage is a shot to the next node at the actual time.
                for (std::size_t k = 0; k + 1 < discrete.nodes.size(); ++k)
                {
                    if (stop && stop())
                    {
                        result.failure = "stopped by the termination condition during synthesis";
                        break;
                    }
                    const int target = discrete.nodes[k + 1];
                    const double scheduled = discrete.times[k + 1];
                    const bool shot = roadmap || !graph.nodes()[static_cast<std::size_t>(target)].hasLine;
                    auto candidates = expand(graph, beam, controls, shot ? target : -1, settings, stop, integrations,
                                             [&](const Candidate &c) -> std::optional<double>
                                             {
                                                 if (c.node != target)
                                                     return std::nullopt;
                                                 return std::abs(c.branch.state.t - scheduled);
                                             });
                    // A stage cut short may have lost its best arrivals: report the stop rather than a worse path.
                    if (stop && stop())
                    {
                        result.failure = "stopped by the termination condition during synthesis";
                        break;
                    }
                    if (candidates.empty())
                    {
                        result.failure = "no control carries the vehicle from " +
                                         graph.nodes()[static_cast<std::size_t>(discrete.nodes[k])].name + " across " +
                                         graph.nodes()[static_cast<std::size_t>(target)].name + " (stage " +
                                         std::to_string(k + 1) + " of " + std::to_string(discrete.nodes.size() - 1) +
                                         ")";
                        break;
                    }
                    beam = selectCandidates(std::move(candidates), count);
                    result.stages = k + 1;
                }
                if (result.stages + 1 == discrete.nodes.size())
                    offerComplete(beam);
            }
            else
            {
                // A search sized from the graph (no explicit limit) starts from the schedule's path when it has one
                // (it costs a few stages): only branches that promise to arrive before it are expanded, it stands if
                // none does, and a search that runs out still leaves a solved graph with a plan.
                // A path known to reach the goal (another departure's, replayed) bounds the search the same way.
                SynthesisResult scheduled;
                if (known)
                    fastest = known;
                else if (requested.maxExpansions == 0)
                {
                    SynthesisSettings schedule = settings;
                    schedule.mode = SynthesisMode::Schedule;
                    scheduled = synthesiseBranching(graph, discrete, schedule, stop);
                    integrations += scheduled.integrations;
                    if (scheduled.reached)
                        fastest = std::move(scheduled.best);
                }
                result.stages = PolicySearch(graph, discrete, controls, settings, stop, integrations, beam, fastest,
                                             known ? kReplaySlack : 0.0, result.failure)
                                    .run();
                if (!fastest && !scheduled.failure.empty())
                    result.failure += "; in schedule mode: " + scheduled.failure;
            }
            if (fastest)
            {
                result.reached = true;
                result.best = std::move(*fastest);
            }
            else
            {
                if (!beam.empty())
                    result.best = beam.front().branch;
                if (result.failure.empty())
                    result.failure = "no branch reaches the goal within its tolerance";
            }
            result.integrations = integrations;
            result.seconds = secondsSince(begin);
            return result;
        }

        std::optional<SynthesisBranch> replayAt(const FlowGraph &graph, const SynthesisBranch &path, double departure,
                                                std::size_t &integrations)
        {
            if (graph.problem().vehicle.isGlider() || path.legs.empty())
                return std::nullopt;
            const auto &environment = graph.problem().environment;
            const Eigen::Vector2d lower = graph.problem().lower.head<2>(), upper = graph.problem().upper.head<2>();
            SynthesisBranch branch{{graph.problem().start, departure, true}, {}};
            const auto never = [](const Eigen::Vector3d &) { return 1.0; };
            for (const auto &leg : path.legs)
            {
                ++integrations;
                FlowHold held = graph.hold(branch.state, {leg.trim.heading, 0.0}, leg.duration, never);
                if (held.failed || held.legs.empty())
                    return std::nullopt;
                for (auto &piece : held.legs)
                {
                    std::vector<Eigen::Vector3d> polyline;
                    for (const auto &sample : piece.trajectory)
                    {
                        const Eigen::Vector2d p = sample.p.head<2>();
                        if ((p.array() < lower.array()).any() || (p.array() > upper.array()).any())
                            return std::nullopt;
                        polyline.push_back(sample.p);
                    }
                    if (environment && !environment->isPathValid(polyline))
                        return std::nullopt;
                    branch.legs.push_back(std::move(piece));
                }
                branch.state = stateAfter(branch.legs.back(), true);
            }
            std::atomic<std::size_t> shots{0};
            auto done = finish(graph, std::move(branch), shots);
            integrations += shots;
            return done;
        }

        std::vector<DepartureSynthesis> synthesiseDepartures(const FlowGraph &graph,
                                                             const std::vector<double> &departures,
                                                             const SynthesisSettings &settings, const StopRequest &stop)
        {
            std::vector<DepartureSynthesis> out;
            out.reserve(departures.size());
            std::vector<DiscreteSolution> discretes = solveDiscreteAt(graph, departures, stop);
            const bool steady = !graph.problem().flow->isTimeVarying();
            // The last departure that reached the goal: shifted (steady flow) or replayed (time-varying) to the next.
            std::optional<std::size_t> previous;
            for (std::size_t k = 0; k < departures.size(); ++k)
            {
                if (stop && stop())
                    break;
                const auto begin = std::chrono::steady_clock::now();
                DepartureSynthesis next{std::move(discretes[k]), {}};
                const double departure = next.discrete.departure;
                if (steady && previous && next.discrete.reachable)
                {
                    // The flow does not depend on time: a later departure's path is the earlier one shifted, exactly.
                    const double shift = departure - out[*previous].discrete.departure;
                    next.synthesis = out[*previous].synthesis;
                    SynthesisBranch &branch = next.synthesis.best;
                    branch.state.t += shift;
                    for (auto &leg : branch.legs)
                    {
                        leg.startTime += shift;
                        for (auto &sample : leg.trajectory)
                            sample.t += shift;
                    }
                    next.synthesis.integrations = 0;
                }
                else
                {
                    std::size_t replays = 0;
                    std::optional<SynthesisBranch> known;
                    if (previous && next.discrete.reachable && settings.mode == SynthesisMode::Policy)
                        known = replayAt(graph, out[*previous].synthesis.best, departure, replays);
                    next.synthesis = synthesiseBranching(graph, next.discrete, settings, stop, known);
                    next.synthesis.integrations += replays;
                }
                next.synthesis.seconds = secondsSince(begin);
                out.push_back(std::move(next));
                if (out.back().synthesis.reached)
                    previous = out.size() - 1;
            }
            return out;
        }
    }  // namespace glider
}  // namespace ompl
