// PFTDSP timings on the thesis scenarios: graph building, policy solve and synthesis, next to the thesis's MATLAB
// figures (5.5.2: 583 s to solve; 7.2: 440.77 s discrete + 642.26 s continuous). Same-run baselines: the previous
// version's graph building (a largest step of a twentieth of a region, at most 60 s, one sample per step, every
// propagation held for the whole edge duration, no shortcut, 120 s edges and 0.1 m shots where the scenario gives
// none: ratio of time and of T_sigma), the graph as issue 16's first round built it (Newton's iterates at the asked
// integrator tolerance, every departure partition evaluated),
// graph building on one thread (ratio against all threads) and the thesis's own schedule-following synthesis
// (ratio of time and of T_sigma against the default policy-guided synthesis).
//
//   bench_pftdsp [SCENARIO.yaml ...]     (default: the 5.5.2, 6.3.1 and 7.2 scenarios)
//   bench_pftdsp --hrrt [--quick]       HierarchicalRRT against PFTDSP's branching on 6.3.1 (ASV), 6.3.2 (glider)
//                                       and 7.3 (obstacles on the discrete path; PFTDSP's graph knows them, the
//                                       RRT's does not, as in the thesis): times and T_sigma against PFTDSP's
//                                       policy synthesis in the same run; then both planners' overshoot of tight
//                                       time limits in each phase.
//                                       --quick: Q = 20 instead of the scenarios' own.
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <thread>
#include <vector>
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    double stat(const Plan &plan, PlanStat key)
    {
        return plan.stats.get(key, 0.0);
    }

    struct Thesis
    {
        const char *what;
        double seconds;
    };
    double seconds(std::chrono::steady_clock::time_point begin)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    }

    /** A scenario's query as the PFTDSP-family planners take it (every state valid: they check the environment
        themselves), with the vehicle. */
    struct Query
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        FlowGraphVehicle vehicle;
    };

    Query queryOf(const Scenario &scenario)
    {
        Query q;
        q.vehicle.kind = scenario.vehicle;
        q.vehicle.asvSpeed = scenario.asvSpeed;
        q.vehicle.glider = scenario.gliderModel();
        q.vehicle.energy = scenario.energy;
        const auto &env = *scenario.environment;
        std::shared_ptr<GliderTrimStateSpace> glider;
        if (q.vehicle.isGlider())
        {
            glider = std::make_shared<GliderTrimStateSpace>(q.vehicle.glider, env.lower(), env.upper());
            q.si = std::make_shared<ob::SpaceInformation>(glider);
        }
        else
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            ob::RealVectorBounds bounds(2);
            for (int i = 0; i < 2; ++i)
            {
                bounds.setLow(i, env.lower()[i]);
                bounds.setHigh(i, env.upper()[i]);
            }
            space->setBounds(bounds);
            q.si = std::make_shared<ob::SpaceInformation>(space);
        }
        q.si->setStateValidityChecker([](const ob::State *) { return true; });
        q.si->setup();
        q.pdef = std::make_shared<ob::ProblemDefinition>(q.si);
        ob::ScopedState<> s(q.si), g(q.si);
        VehicleState goal = scenario.start;
        goal.position = scenario.goal.position;
        if (glider)
        {
            glider->fromVehicleState(scenario.start, s.get());
            glider->fromVehicleState(goal, g.get());
        }
        else
            for (int i = 0; i < 2; ++i)
            {
                s[i] = scenario.start.position[i];
                g[i] = scenario.goal.position[i];
            }
        q.pdef->addStartState(s);
        auto goalState = std::make_shared<ob::GoalState>(q.si);
        goalState->setState(g);
        goalState->setThreshold(scenario.goal.tolerance);
        q.pdef->setGoal(goalState);
        return q;
    }

    /** PFTDSP or HierarchicalRRT on \a query with the scenario's parameters (those the planner has), then
        \a extra. */
    std::shared_ptr<FlowGraphPlanner> makePlanner(bool rrt, const Scenario &scenario, const Query &query,
                                                  const std::map<std::string, std::string> &extra)
    {
        std::shared_ptr<FlowGraphPlanner> planner;
        if (rrt)
            planner = std::make_shared<HierarchicalRRT>(query.si, scenario.flow, scenario.environment, query.vehicle);
        else
            planner = std::make_shared<PFTDSP>(query.si, scenario.flow, scenario.environment, query.vehicle);
        planner->setGoalAnyDepth(scenario.goal.anyDepth);
        planner->setDeparture(scenario.departureTime);
        for (const auto *params : {&scenario.planner.params, &extra})
            for (const auto &[key, value] : *params)
                if (planner->params().hasParam(key))
                    planner->params().setParam(key, value);
        query.pdef->clearSolutionPaths();
        planner->setProblemDefinition(query.pdef);
        planner->setup();
        return planner;
    }

    /** The previous version's largest step (s): a twentieth of a grid region (a glider's depth band if smaller)
        over the fastest ground speed, at most 60 s (a roadmap: 60 s). With step_fraction 1 the samples are then one
        per step, as they were. */
    std::string previousStep(const Scenario &scenario)
    {
        double step = 60.0;
        const auto cells = scenario.planner.params.find("cells");
        const auto graph = scenario.planner.params.find("graph");
        if (cells != scenario.planner.params.end() &&
            (graph == scenario.planner.params.end() || graph->second == "grid"))
        {
            const auto comma = cells->second.find(',');
            const Eigen::Vector3d extent = scenario.environment->upper() - scenario.environment->lower();
            double feature = std::min(extent.x() / std::stod(cells->second.substr(0, comma)),
                                      extent.y() / std::stod(cells->second.substr(comma + 1)));
            const bool glider = scenario.vehicle == VehicleKind::Glider;
            if (glider)
                feature = std::min(feature, extent.z());
            const double speed =
                (glider ? scenario.gliderModel().maxSpeed() : scenario.asvSpeed) + scenario.flow->maxSpeed();
            step = std::min(step, 0.05 * feature / speed);
        }
        return std::to_string(step);
    }

    void compareSyntheses(bool quick)
    {
        std::printf(
            "\n1. HierarchicalRRT against PFTDSP branching (same graph settings; ratios against PFTDSP policy)\n");
        for (const char *name : {"thesis_6_3_1_asv_vortex", "thesis_6_3_2_glider_vortex", "thesis_7_3_rrt_obstacles"})
        {
            const Scenario scenario =
                loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
            const Query query = queryOf(scenario);
            std::map<std::string, std::string> extra;
            if (quick)
                extra["partitions"] = "20";
            std::printf("\n%s (%s)\n   %-28s %-7s %-9s %-9s %-9s %-11s %-9s %-9s\n", scenario.name.c_str(),
                        toString(query.vehicle.kind), "planner", "solved", "build_s", "T_Lambda", "T_sigma",
                        "synthesis_s", "T_sigma/", "synth/");
            double baseSigma = 0.0, baseSynthesis = 0.0;
            for (const auto &[rrt, mode] : std::vector<std::pair<bool, std::string>>{
                     {false, "policy"}, {false, "schedule"}, {true, "policy"}, {true, "schedule"}})
            {
                extra["synthesis"] = mode;
                auto planner = makePlanner(rrt, scenario, query, extra);
                planner->solve(ob::timedPlannerTerminationCondition(scenario.planner.timeLimit));
                const Plan &plan = planner->plan();
                if (!rrt && mode == "policy")
                {
                    baseSigma = plan.duration();
                    baseSynthesis = stat(plan, PlanStat::SynthesisTime);
                }
                std::printf("   %-28s %-7d %-9.2f %-9.3f %-9.3f %-11.3f %-9.3f %-9.2f%s%s\n",
                            (std::string(rrt ? "HierarchicalRRT" : "PFTDSP") + " (" + mode + ")").c_str(),
                            plan.solved ? 1 : 0, stat(plan, PlanStat::BuildTime),
                            plan.discrete ? plan.discrete->travelTimeS : 0.0, plan.duration(),
                            stat(plan, PlanStat::SynthesisTime), baseSigma > 0.0 ? plan.duration() / baseSigma : 0.0,
                            baseSynthesis > 0.0 ? stat(plan, PlanStat::SynthesisTime) / baseSynthesis : 0.0,
                            plan.solved ? "" : "  ", plan.solved ? "" : plan.failureReason.c_str());
            }
        }
    }

    void termination()
    {
        std::printf("\n2. Time limits kept (issue 10: wall <= limit * 1.05 + 0.1 s), wall - limit per phase\n");
        const Scenario scenario =
            loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/thesis_6_3_1_asv_vortex.yaml");
        const Query query = queryOf(scenario);
        // Graph building: a 60 x 20 grid with 72 headings (over a minute to build). Synthesis: the scenario's 9 x 3
        // grid with Q = 2 and 12 headings builds in milliseconds, and 2000 schedule branches (PFTDSP) or 200,000
        // RRT samples per stage (HierarchicalRRT) take seconds to synthesise.
        const std::vector<std::pair<std::string, std::map<std::string, std::string>>> phases{
            {"build", {{"cells", "60,20"}, {"partitions", "40"}, {"headings", "72"}}},
            {"synthesis", {{"cells", "9,3"}, {"partitions", "2"}, {"headings", "12"}}}};
        std::printf("   %-18s %-10s %-8s %-9s %-9s %-9s %s\n", "planner", "phase", "limit_s", "wall_s", "over_s",
                    "bound_s", "reason");
        double worst = -1.0;
        for (bool rrt : {false, true})
            for (const auto &[phase, params] : phases)
                for (double limit : {0.05, 0.2, 0.6, 1.0})
                {
                    auto extra = params;
                    if (phase == "synthesis")
                    {
                        extra[rrt ? "rrt_samples" : "branches"] = rrt ? "200000" : "2000";
                        extra["synthesis"] = "schedule";
                    }
                    auto planner = makePlanner(rrt, scenario, query, extra);
                    const auto begin = std::chrono::steady_clock::now();
                    planner->solve(ob::timedPlannerTerminationCondition(limit));
                    const double wall = seconds(begin);
                    worst = std::max(worst, wall - limit);
                    std::printf("   %-18s %-10s %-8.2f %-9.3f %-9.3f %-9.3f %s\n", rrt ? "HierarchicalRRT" : "PFTDSP",
                                phase.c_str(), limit, wall, wall - limit, 1.05 * limit + 0.1,
                                planner->plan().failureReason.c_str());
                }
        std::printf("   largest overshoot %.3f s\n", worst);
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc > 1 && std::strcmp(argv[1], "--hrrt") == 0)
    {
        const bool quick = argc > 2 && std::strcmp(argv[2], "--quick") == 0;
        const std::time_t t = std::time(nullptr);
        char date[64];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
        std::printf("bench_pftdsp --hrrt%s, %s, hardware threads %u\n", quick ? " --quick" : "", date,
                    std::thread::hardware_concurrency());
        compareSyntheses(quick);
        termination();
        return 0;
    }
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i)
        paths.push_back(argv[i]);
    if (paths.empty())
        for (const char *name : {"thesis_5_5_2_prm_taylor_green", "thesis_6_3_1_asv_vortex", "thesis_7_2_asv_eac"})
            paths.push_back(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const std::map<std::string, Thesis> thesis{{"thesis-5.5.2-prm-taylor-green", {"policy solve", 583.0}},
                                               {"thesis-6.3.1-asv-vortex", {"(no timing given)", 0.0}},
                                               {"thesis-7.2-asv-eac", {"discrete 440.77 s + continuous", 642.26}}};
    std::printf("hardware threads: %u\n", std::thread::hardware_concurrency());
    for (const auto &path : paths)
    {
        const Scenario scenario = loadScenario(path);
        SolveOptions options;
        options.timeLimit = 3600.0;
        SolveOptions previousOptions = options;
        previousOptions.params = {{"integrator_max_step_s", previousStep(scenario)},
                                  {"step_fraction", "1"},
                                  {"prune_by_bound", "0"},
                                  {"max_expansions", "20000"},
                                  {"shortcut", "0"},
                                  {"shot_rough_fraction", "0"},
                                  {"until_settled", "0"}};
        for (const auto &[key, value] :
             std::map<std::string, std::string>{{"max_edge_duration_s", "120"}, {"shot_tolerance_m", "0.1"}})
            if (!scenario.planner.params.count(key))
                previousOptions.params[key] = value;
        // Issue 16's second round, in the same run: Newton's iterates at the asked integrator tolerance and every
        // departure partition evaluated, as before it.
        SolveOptions roundOneOptions = options;
        roundOneOptions.params = {{"shot_rough_fraction", "0"}, {"until_settled", "0"}};
        const Plan previous = solveScenario(scenario, previousOptions);
        const Plan roundOne = solveScenario(scenario, roundOneOptions);
        // CPU time of all threads as well as wall time: on a shared machine the wall time says little about 2 idle
        // cores, the CPU time bounds it (wall on 2 cores >= CPU / 2).
        const std::clock_t cpuBegin = std::clock();
        const auto wallBegin = std::chrono::steady_clock::now();
        const Plan plan = solveScenario(scenario, options);
        const double wall = seconds(wallBegin);
        const double cpu = static_cast<double>(std::clock() - cpuBegin) / CLOCKS_PER_SEC;
        std::printf("\n%s: %s, T_Lambda %.3f s, T_sigma %.3f s\n", scenario.name.c_str(),
                    plan.solved ? "solved" : ("FAILED: " + plan.failureReason).c_str(),
                    plan.discrete ? plan.discrete->travelTimeS : 0.0, plan.duration());
        std::printf("  graph %.0f nodes %.0f edges %.0f partitions %.0f pieces, %.0f integrations\n",
                    stat(plan, PlanStat::GraphNodes), stat(plan, PlanStat::GraphEdges),
                    stat(plan, PlanStat::GraphPartitions), stat(plan, PlanStat::GraphPieces),
                    stat(plan, PlanStat::GraphIntegrations));
        std::printf(
            "  build %.3f s (%.0f of %.0f partitions)   solve %.4f s (%.0f iterations)   synthesis %.3f s   "
            "total %.3f s\n",
            stat(plan, PlanStat::BuildTime), stat(plan, PlanStat::GraphPartitionsEvaluated),
            stat(plan, PlanStat::GraphPartitions), stat(plan, PlanStat::TdspSolveTime),
            stat(plan, PlanStat::TdspIterations), stat(plan, PlanStat::SynthesisTime), stat(plan, PlanStat::SolveTime));
        std::printf("  solveScenario: wall %.3f s, CPU %.3f s over all threads\n", wall, cpu);
        std::printf(
            "  every partition, Newton at the asked tolerance (shot_rough_fraction 0, until_settled 0): %s, "
            "T_Lambda %.3f s, T_sigma %.3f s, build %.3f s, %.0f integrations, synthesis %.3f s, total %.3f s: "
            "now %.1fx faster end to end (build %.1fx), T_sigma x%.4f\n",
            roundOne.solved ? "solved" : ("FAILED: " + roundOne.failureReason).c_str(),
            roundOne.discrete ? roundOne.discrete->travelTimeS : 0.0, roundOne.duration(),
            stat(roundOne, PlanStat::BuildTime), stat(roundOne, PlanStat::GraphIntegrations),
            stat(roundOne, PlanStat::SynthesisTime), stat(roundOne, PlanStat::SolveTime),
            stat(roundOne, PlanStat::SolveTime) / std::max(1e-9, stat(plan, PlanStat::SolveTime)),
            stat(roundOne, PlanStat::BuildTime) / std::max(1e-9, stat(plan, PlanStat::BuildTime)),
            roundOne.solved ? plan.duration() / roundOne.duration() : 0.0);
        std::printf(
            "  previous version: %s, T_sigma %.3f s, build %.3f s, %.0f integrations, total %.3f s: now %.1fx "
            "faster end to end (build %.1fx), T_sigma x%.4f\n",
            previous.solved ? "solved" : ("FAILED: " + previous.failureReason).c_str(), previous.duration(),
            stat(previous, PlanStat::BuildTime), stat(previous, PlanStat::GraphIntegrations),
            stat(previous, PlanStat::SolveTime),
            stat(previous, PlanStat::SolveTime) / std::max(1e-9, stat(plan, PlanStat::SolveTime)),
            stat(previous, PlanStat::BuildTime) / std::max(1e-9, stat(plan, PlanStat::BuildTime)),
            previous.solved ? plan.duration() / previous.duration() : 0.0);
        if (const auto it = thesis.find(scenario.name); it != thesis.end() && it->second.seconds > 0.0)
            std::printf("  thesis (MATLAB, i5 laptop / 3.1 GHz): %s %.2f s\n", it->second.what, it->second.seconds);

        SolveOptions single = options;
        single.params["threads"] = "1";
        const Plan one = solveScenario(scenario, single);
        std::printf("  build on 1 thread %.3f s: all threads are %.2fx faster\n", stat(one, PlanStat::BuildTime),
                    stat(one, PlanStat::BuildTime) / std::max(1e-9, stat(plan, PlanStat::BuildTime)));

        SolveOptions schedule = options;
        schedule.params["synthesis"] = "schedule";
        const Plan thesisSynthesis = solveScenario(scenario, schedule);
        std::printf(
            "  thesis schedule synthesis: %s, T_sigma %.3f s in %.3f s (policy synthesis: T_sigma x%.4f, "
            "time x%.2f)\n",
            thesisSynthesis.solved ? "solved" : ("failed: " + thesisSynthesis.failureReason).c_str(),
            thesisSynthesis.duration(), stat(thesisSynthesis, PlanStat::SynthesisTime),
            thesisSynthesis.solved ? plan.duration() / thesisSynthesis.duration() : 0.0,
            stat(plan, PlanStat::SynthesisTime) / std::max(1e-9, stat(thesisSynthesis, PlanStat::SynthesisTime)));
    }
    return 0;
}
