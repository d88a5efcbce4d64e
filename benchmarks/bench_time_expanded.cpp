// Time-optimal planning benchmarks of the hierarchical planners.
//  1. PFTDSP against the time-expanded-grid Dijkstra baseline at equal final travel time, on thesis 6.3.1's vortex
//     sequence (reduced) and on Bryson & Ho's linear shear: the baseline's lattice is refined (cells doubled, time
//     buckets halved, one more ring of move headings per level) until its executed plan, which arrives, takes no
//     longer than 1% over PFTDSP's T_sigma; the wall times of the two are compared at that level, in this run. Then
//     the other way round: for every level the baseline solves, the smallest graph of a ladder (fewer headings and
//     partitions, or fewer cells) whose T_sigma comes within 1% of the baseline's executed time; for the two coarsest
//     levels, its policy for every departure (build + solve, every partition evaluated) against one query of that
//     level, and 100 departures through it (synthesiseDepartures) against 100 queries, with the mean travel time of
//     each. The full-resolution reference graph is compared by its policy alone (its syntheses take tens of seconds).
//  2. HierarchicalRRT against branching synthesis (PFTDSP's policy and schedule modes) on scenario 7.3
//     (scenarios/thesis_7_3_rrt_obstacles.yaml): travel time, wall time and clearance from the obstacles.
// Usage: bench_time_expanded [--quick]   (--quick: coarser PFTDSP settings, for a smoke run)
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/tdsp/BranchingSynthesis.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    double now()
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }

    /** Smallest clearance (m) of a plan's recorded trajectory from the scenario's zones. */
    double clearance(const Plan &plan, const Environment &env)
    {
        double worst = std::numeric_limits<double>::infinity();
        for (const auto &sample : plan.trajectory)
            for (const auto &zone : env.zones())
                worst = std::min(worst, (sample.p.head<2>() - zone.center).norm() - zone.radius);
        return worst;
    }

    /** The re-integration check, with an integrator much tighter than the planners': the worst distance (m) between
        a segment re-integrated from its 'from' and its 'to', and where the chain executed open loop from the start
        ends (distance from the goal, m). */
    std::pair<double, double> reintegrate(const Plan &plan, const FlowField &flow, double speed,
                                          const Eigen::Vector3d &goal)
    {
        const IntegratorSettings tight{1e-10, 1e-10, 0.01, 0.05, true};
        const AsvModel asv(speed);
        double worst = 0.0;
        Eigen::Vector3d chain = plan.waypoints.front().state.position;
        for (const auto &segment : plan.segments)
        {
            const Eigen::Vector3d water = asv.waterVelocity(segment.trim.heading);
            worst = std::max(
                worst, (integrateConstantVelocity(flow, water, segment.from, segment.startTime, segment.duration, tight)
                            .back()
                            .p -
                        segment.to)
                           .norm());
            chain = integrateConstantVelocity(flow, water, chain, segment.startTime, segment.duration, tight).back().p;
        }
        return {worst, (chain - goal).head<2>().norm()};
    }

    /** One case of the equal-travel-time comparison. */
    struct EqualTimeCase
    {
        std::string title;
        FlowFieldPtr flow;
        Eigen::Vector2d lower, upper, start, goal;
        double tolerance{0.5};
        double speed{0.5};
        /** PFTDSP's parameters beyond its defaults. */
        std::vector<std::pair<std::string, std::string>> pftdspParams;
        /** Smaller PFTDSP graphs (parameters over pftdspParams), cheapest first, for the all-departures comparison. */
        std::vector<std::vector<std::pair<std::string, std::string>>> ladder;
        /** The baseline's coarsest level. */
        TimeExpandedSettings coarsest;
        /** Zermelo's analytic optimum when known (NaN otherwise). */
        double optimum{std::nan("")};
    };

    /** A PFTDSP run: the planner (its graph and policy stay for other departures), its plan and wall time. */
    struct PftdspRun
    {
        std::shared_ptr<PFTDSP> planner;
        Plan plan;
        double seconds{0.0};
    };

    /** PFTDSP on the case with \a extra over its parameters: its plan and wall time, reported as one line. Every
        departure partition is evaluated (until_settled 0): the graph is the policy for every departure. */
    PftdspRun runPftdsp(const EqualTimeCase &c, const std::vector<std::pair<std::string, std::string>> &extra)
    {
        const AsvQuery query = makeAsvQuery(c.lower, c.upper, c.start, c.goal, c.tolerance);
        FlowGraphVehicle vehicle;
        vehicle.asvSpeed = c.speed;
        auto pftdsp = std::make_shared<PFTDSP>(query.si, c.flow, nullptr, vehicle);
        auto params = c.pftdspParams;
        params.emplace_back("until_settled", "0");
        params.insert(params.end(), extra.begin(), extra.end());
        std::string settings;
        for (const auto &[key, value] : params)
        {
            pftdsp->params().setParam(key, value);
            settings += (settings.empty() ? "" : ", ") + key + " " + value;
        }
        pftdsp->setProblemDefinition(query.pdef);
        pftdsp->setup();
        const double begin = now();
        pftdsp->solve(ob::timedPlannerTerminationCondition(1200.0));
        const double seconds = now() - begin;
        const Plan &plan = pftdsp->plan();
        auto stat = [&](PlanStat key) { return plan.stats.get(key, 0.0); };
        std::printf(
            "   PFTDSP (%s): solved %d, T_Lambda %.3f s, T_sigma %.3f s, graph %.0f nodes %.0f edges, wall %.3f s "
            "(build %.3f, policy %.3f, synthesis %.3f)\n",
            settings.empty() ? "defaults" : settings.c_str(), plan.solved ? 1 : 0,
            plan.discrete ? plan.discrete->travelTimeS : 0.0, plan.duration(), stat(PlanStat::GraphNodes),
            stat(PlanStat::GraphEdges), seconds, stat(PlanStat::BuildTime), stat(PlanStat::TdspSolveTime),
            stat(PlanStat::SynthesisTime));
        const Eigen::Vector3d goal(c.goal.x(), c.goal.y(), 0.0);
        if (plan.solved)
        {
            const auto [worst, chain] = reintegrate(plan, *c.flow, c.speed, goal);
            std::printf(
                "   PFTDSP re-integrated: worst segment landing %.2e m, open-loop chain ends %.3f m from the goal\n",
                worst, chain);
        }
        else
            std::printf("   PFTDSP did not solve: %s\n", plan.failureReason.c_str());
        return {pftdsp, plan, seconds};
    }

    /** Issue 16: PFTDSP's product is the policy for every departure. Its cost (graph and policy) against one
        baseline query at equal travel time, and \a count departures (evenly over the first half of the horizon)
        through the policy (synthesiseDepartures: one solve, then each departure's synthesis, shifted in a steady flow
        and started from the previous departure's path in a time-varying one; all of them run and timed) against
        \a count baseline queries (10 of them timed and scaled by count / 10). Every departure's plan is
        re-integrated; the mean travel times are over the 10 departures both ran. With \a count 0, only the policy
        against one query. */
    void allDepartures(const PftdspRun &run, const FlowGraphProblem &problem, const TimeExpandedSettings &level,
                       double baselineSeconds, int count)
    {
        auto stat = [&](PlanStat key) { return run.plan.stats.get(key, 0.0); };
        const double policy = stat(PlanStat::BuildTime) + stat(PlanStat::TdspSolveTime);
        std::printf(
            "   policy for all departures (graph %.3f s + solve %.4f s) = %.3f s = %.2fx one baseline query "
            "(%.3f s)\n",
            stat(PlanStat::BuildTime), stat(PlanStat::TdspSolveTime), policy, policy / baselineSeconds,
            baselineSeconds);
        if (count == 0)
            return;
        const auto &graph = *run.planner->graph();
        const double span = 0.5 * run.plan.stats.get(PlanStat::GraphHorizon);
        std::vector<double> departures;
        for (int k = 0; k < count; ++k)
            departures.push_back(span * k / count);
        const std::size_t stride = static_cast<std::size_t>(count / 10);
        const double scale = count / 10.0;
        double begin = now();
        const std::vector<DepartureSynthesis> all =
            synthesiseDepartures(graph, departures, run.planner->branchingSettings());
        const double pftdsp = now() - begin;
        double baseline = 0.0, pftdspTime = 0.0, baselineTime = 0.0, allTime = 0.0, worst = 0.0, chainWorst = 0.0;
        int solved = 0, baselineSolved = 0, allSolved = 0;
        for (std::size_t k = 0; k < all.size(); ++k)
        {
            const SynthesisResult &synthesis = all[k].synthesis;
            if (!synthesis.reached)
                continue;
            ++allSolved;
            const double travel = synthesis.best.state.t - departures[k];
            allTime += travel;
            const Plan plan = assembleFlowPlan(graph, all[k].discrete, synthesis.best, true, "PFTDSP");
            const auto [landing, chain] = reintegrate(plan, *problem.flow, problem.vehicle.asvSpeed, problem.goal);
            worst = std::max(worst, landing);
            chainWorst = std::max(chainWorst, chain);
            if (k % stride == 0)
            {
                ++solved;
                pftdspTime += travel;
            }
        }
        for (std::size_t k = 0; k < departures.size(); k += stride)
        {
            begin = now();
            const TimeExpandedResult result = planTimeExpanded(problem, departures[k], level);
            baseline += now() - begin;
            baselineSolved += result.plan.solved ? 1 : 0;
            if (result.plan.solved)
                baselineTime += result.executedTime;
        }
        std::printf(
            "   %d departures in [0, %.3g] s: PFTDSP graph + %d departures = %.3f + %.3f s (%d/%d solved, mean "
            "T_sigma %.3f s over all, %.3f s over the 10 the baseline ran, %d/10 solved), baseline %d queries ~ %.3f "
            "s (%d/10 solved, mean T_exec %.3f s): ratio %.3f (PFTDSP / baseline); every plan re-integrated: worst "
            "segment landing %.2e m, chain ends at most %.3f m from the goal\n",
            count, span, count, policy, pftdsp, allSolved, count, allSolved > 0 ? allTime / allSolved : 0.0,
            solved > 0 ? pftdspTime / solved : 0.0, solved, count, scale * baseline, baselineSolved,
            baselineSolved > 0 ? baselineTime / baselineSolved : 0.0, (policy + pftdsp) / (scale * baseline), worst,
            chainWorst);
    }

    /** One level of the baseline's lattice, as run. */
    struct BaselineLevel
    {
        TimeExpandedSettings settings;
        bool solved{false};
        double executedTime{0.0};
        double seconds{0.0};
    };

    /** Equal final travel time the other way round: for each level the baseline solves, the smallest graph of the
        case's ladder whose T_sigma comes within 1% of the baseline's executed time (PFTDSP needs no more than that
        to match the baseline); for the two coarsest of them, its policy for every departure against that level's
        query, and 100 departures against 100 queries (the finer levels' 10 timed queries took 12 s and 233 s on the
        vortices, and the baseline only gets dearer as it refines). */
    void smallestMatchingGraph(const EqualTimeCase &c, const FlowGraphProblem &problem,
                               const std::vector<BaselineLevel> &levels)
    {
        if (c.ladder.empty())
            return;
        std::printf("   the ladder of smaller PFTDSP graphs (over the parameters above):\n");
        std::vector<PftdspRun> ladder;
        for (const auto &extra : c.ladder)
            ladder.push_back(runPftdsp(c, extra));
        int compared = 0;
        for (const auto &level : levels)
        {
            if (!level.solved)
                continue;
            const auto match =
                std::find_if(ladder.begin(), ladder.end(),
                             [&](const PftdspRun &run)
                             { return run.plan.solved && run.plan.duration() <= 1.01 * level.executedTime; });
            std::printf("   baseline %dx%d, bucket %.4f s, radius %d: T_exec %.3f s in %.3f s; ", level.settings.cellsX,
                        level.settings.cellsY, level.settings.timeStep, level.settings.moveRadius, level.executedTime,
                        level.seconds);
            if (match == ladder.end())
            {
                std::printf("no ladder graph comes within 1%%\n");
                continue;
            }
            std::printf("ladder graph %zu: T_sigma %.3f s (%+.2f%%)\n",
                        static_cast<std::size_t>(match - ladder.begin()) + 1, match->plan.duration(),
                        100.0 * (match->plan.duration() / level.executedTime - 1.0));
            if (compared++ < 2)
                allDepartures(*match, problem, level.settings, level.seconds, 100);
        }
    }

    void equalTravelTime(const EqualTimeCase &c, int levels)
    {
        std::printf("\n1. %s\n", c.title.c_str());
        PftdspRun run = runPftdsp(c, {});
        // The thesis's own synthesis (6.1.2: one control per stage, closest to the schedule) when the default fails.
        if (!run.plan.solved)
            run = runPftdsp(c, {{"synthesis", "schedule"}});
        const Plan &reference = run.plan;
        const double pftdspSeconds = run.seconds;
        const double target = reference.duration();
        const Eigen::Vector3d goal(c.goal.x(), c.goal.y(), 0.0);
        if (std::isfinite(c.optimum))
            std::printf("   Zermelo optimum T* = %.4f s: PFTDSP T_sigma / T* = %.4f\n", c.optimum, target / c.optimum);
        if (!reference.solved)
        {
            std::printf("   no equal-time comparison\n");
            return;
        }
        std::printf("   %-10s %-8s %-6s %-10s %-10s %-8s %-9s %-8s %-6s %-6s %-10s %-9s %-9s\n", "cells", "bucket_s",
                    "radius", "T_search", "T_exec", "miss_m", "reint_m", "chain_m", "shots", "open", "settled",
                    "search_s", "wall_s");
        FlowGraphProblem problem;
        problem.flow = c.flow;
        problem.lower = Eigen::Vector3d(c.lower.x(), c.lower.y(), 0);
        problem.upper = Eigen::Vector3d(c.upper.x(), c.upper.y(), 0);
        problem.vehicle.asvSpeed = c.speed;
        problem.start = Eigen::Vector3d(c.start.x(), c.start.y(), 0);
        problem.goal = Eigen::Vector3d(c.goal.x(), c.goal.y(), 0);
        problem.goalTolerance = c.tolerance;
        // Every level is run, so that the table shows how the baseline converges; the first level whose executed
        // plan arrives within 1% over T_sigma is the equal-time point.
        bool matched = false;
        std::vector<BaselineLevel> ran;
        for (int level = 0; level < levels; ++level)
        {
            TimeExpandedSettings s = c.coarsest;
            s.cellsX <<= level;
            s.cellsY <<= level;
            s.timeStep /= 1 << level;
            s.moveRadius += level;
            const double begin = now();
            const TimeExpandedResult result = planTimeExpanded(problem, 0.0, s);
            const double seconds = now() - begin;
            const Plan &plan = result.plan;
            ran.push_back({s, plan.solved, result.executedTime, seconds});
            const bool equal = !matched && plan.solved && result.executedTime <= 1.01 * target;
            const auto [worst, chain] = plan.segments.empty() ? std::pair<double, double>{-1.0, -1.0}
                                                              : reintegrate(plan, *c.flow, c.speed, goal);
            std::printf(
                "   %4dx%-5d %-8.4f %-6d %-10.3f %-10.3f %-8.3f %-9.2e %-8.3f %-6zu %-6zu %-10zu %-9.3f %-9.3f%s%s\n",
                s.cellsX, s.cellsY, s.timeStep, s.moveRadius, result.travelTime, result.executedTime,
                result.reached ? plan.stats.get(PlanStat::ReplayMiss) : -1.0, worst, chain, result.shots,
                result.openLoopMoves, result.settled, result.searchSeconds, seconds, equal ? " <- equal time" : "",
                plan.solved ? "" : (" (" + plan.failureReason + ")").c_str());
            if (equal)
            {
                matched = true;
                std::printf(
                    "   equal time at %dx%d, bucket %.4f s, radius %d: T_exec %.3f s vs T_sigma %.3f s (%+.2f%%); "
                    "wall %.3f s vs %.3f s: ratio %.2e (Dijkstra / PFTDSP)\n",
                    s.cellsX, s.cellsY, s.timeStep, s.moveRadius, result.executedTime, target,
                    100.0 * (result.executedTime / target - 1.0), seconds, pftdspSeconds, seconds / pftdspSeconds);
                // The policy only: each departure's synthesis on the full-resolution graph takes tens of seconds (10
                // of them, 362 s on a loaded machine); the comparisons at 100 departures are the ladder's below.
                allDepartures(run, problem, s, seconds, 0);
            }
        }
        if (!matched)
            std::printf("   the baseline's executed plan did not come within 1%% of T_sigma in %d levels\n", levels);
        smallestMatchingGraph(c, problem, ran);
    }

    void equalTravelTime(bool quick)
    {
        EqualTimeCase vortices;
        vortices.title =
            "PFTDSP vs time-expanded Dijkstra at equal final travel time: vortex sequence (6.3.1), ASV 0.5 m/s, "
            "(0.5, 1) -> (8.5, 2), goal radius 0.5 m, departing at 0";
        vortices.flow = makeAnalyticFlow("vortex_sequence", {});
        vortices.lower = {0, 0};
        vortices.upper = {9, 3};
        vortices.start = {0.5, 1.0};
        vortices.goal = {8.5, 2.0};
        vortices.pftdspParams = {{"cells", "9,3"},
                                 {"headings", quick ? "36" : "72"},
                                 {"partitions", quick ? "60" : "240"},
                                 {"horizon_s", "60"},
                                 {"threads", "1"}};
        // Fewer stretches per line (branches) prune the synthesis harder: cheaper, and enough on small graphs. (The
        // schedule mode alone would be cheaper still, but dead-ends on some departures here.)
        for (const auto &[headings, partitions, branches] :
             std::vector<std::tuple<const char *, const char *, const char *>>{{"12", "15", "2"},
                                                                               {"12", "20", "2"},
                                                                               {"18", "20", "2"},
                                                                               {"18", "20", "8"},
                                                                               {"24", "30", "8"},
                                                                               {"36", "60", "8"}})
            vortices.ladder.push_back({{"headings", headings}, {"partitions", partitions}, {"branches", branches}});
        vortices.coarsest.cellsX = 18;
        vortices.coarsest.cellsY = 6;
        vortices.coarsest.timeStep = 1.0;
        vortices.coarsest.horizon = 60.0;
        vortices.coarsest.moveRadius = 2;
        equalTravelTime(vortices, 4);

        EqualTimeCase shear;
        shear.title =
            "PFTDSP vs time-expanded Dijkstra at equal final travel time: linear shear u = -V y / h (Bryson & Ho), "
            "V = h = 1, (3.66, -1.86) -> (0, 0), goal radius 0.01 m";
        shear.flow = makeAnalyticFlow("linear_shear", {{"rate", {-1.0}}, {"y_range", {-2.5, 1.5}}});
        shear.lower = {-1.0, -2.5};
        shear.upper = {6.0, 1.5};
        shear.start = {3.66, -1.86};
        shear.goal = {0.0, 0.0};
        shear.tolerance = 0.01;
        shear.speed = 1.0;
        shear.pftdspParams = {{"threads", "1"}};
        for (const auto &[cells, headings] : std::vector<std::pair<const char *, const char *>>{
                 {"7,4", "24"}, {"7,4", "36"}, {"10,6", "36"}, {"14,8", "36"}, {"14,8", "72"}})
            shear.ladder.push_back({{"cells", cells}, {"headings", headings}});
        shear.coarsest.cellsX = 28;
        shear.coarsest.cellsY = 16;
        shear.coarsest.horizon = 60.0;
        // Radius 1 (8 headings) cannot stem the 1.86 m/s current at the start.
        shear.coarsest.moveRadius = 2;
        shear.optimum = 5.457865;
        equalTravelTime(shear, 5);
    }

    void rrtAgainstBranching(bool quick)
    {
        std::printf("\n2. HierarchicalRRT vs branching on scenario 7.3 (obstacles on the discrete path)\n");
        const Scenario scenario =
            loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/thesis_7_3_rrt_obstacles.yaml");
        // The planners check the environment themselves: the query's states are all valid.
        const AsvQuery query =
            makeAsvQuery(scenario.environment->lower().head<2>(), scenario.environment->upper().head<2>(),
                         scenario.start.position.head<2>(), scenario.goal.position.head<2>(), scenario.goal.tolerance);
        const ob::SpaceInformationPtr &si = query.si;
        const ob::ProblemDefinitionPtr &pdef = query.pdef;
        FlowGraphVehicle vehicle;
        vehicle.asvSpeed = scenario.asvSpeed;
        std::printf("   %-28s %-8s %-10s %-10s %-12s %-9s\n", "planner", "solved", "T_Lambda", "T_sigma", "clearance_m",
                    "wall_s");
        auto report = [&](const std::string &name, const Plan &plan, double seconds)
        {
            std::printf("   %-28s %-8d %-10.3f %-10.3f %-12.3f %-9.3f\n", name.c_str(), plan.solved ? 1 : 0,
                        plan.discrete ? plan.discrete->travelTimeS : 0.0, plan.duration(),
                        clearance(plan, *scenario.environment), seconds);
        };
        {
            auto rrt = std::make_shared<HierarchicalRRT>(si, scenario.flow, scenario.environment, vehicle);
            for (const auto &[key, value] : scenario.planner.params)
                rrt->params().setParam(key, value);
            if (quick)
                rrt->params().setParam("partitions", "60");
            rrt->setProblemDefinition(pdef);
            rrt->setup();
            const double begin = now();
            rrt->solve(ob::timedPlannerTerminationCondition(scenario.planner.timeLimit));
            report("HierarchicalRRT", rrt->plan(), now() - begin);
            std::printf("   (RRT synthesis alone: %.3f s of it)\n", rrt->plan().stats.get(PlanStat::SynthesisTime));
        }
        for (const std::string mode : {"policy", "schedule"})
        {
            pdef->clearSolutionPaths();
            // Branching in the same environment: its graph knows the obstacles, its stages hold one heading.
            auto pftdsp = std::make_shared<PFTDSP>(si, scenario.flow, scenario.environment, vehicle);
            for (const char *key : {"cells", "partitions", "horizon_s", "headings", "branches"})
                if (scenario.planner.params.count(key))
                    pftdsp->params().setParam(key, scenario.planner.params.at(key));
            if (quick)
                pftdsp->params().setParam("partitions", "60");
            pftdsp->params().setParam("synthesis", mode);
            pftdsp->setProblemDefinition(pdef);
            pftdsp->setup();
            const double begin = now();
            pftdsp->solve(ob::timedPlannerTerminationCondition(scenario.planner.timeLimit));
            report("PFTDSP branching (" + mode + ")", pftdsp->plan(), now() - begin);
            if (!pftdsp->plan().solved)
                std::printf("   (%s)\n", pftdsp->plan().failureReason.c_str());
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::time_t t = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    std::printf("bench_time_expanded%s, %s\n", quick ? " --quick" : "", date);
    equalTravelTime(quick);
    rrtAgainstBranching(quick);
    return 0;
}
