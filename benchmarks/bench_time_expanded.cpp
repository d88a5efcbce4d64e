// Time-optimal planning benchmarks of the hierarchical planners.
//  1. PFTDSP against the time-expanded-grid Dijkstra baseline at equal final travel time: the baseline is refined
//     (cells and time step halved) until its executed plan reaches the goal no later than PFTDSP's T_sigma, and
//     the wall times of the two are compared at that resolution (thesis 6.3.1's vortex sequence, reduced).
//  2. HierarchicalRRT against branching synthesis (PFTDSP's policy and schedule modes) on scenario 7.3
//     (scenarios/thesis_7_3_rrt_obstacles.yaml): travel time, wall time and clearance from the obstacles.
// Usage: bench_time_expanded [--quick]   (--quick: coarser settings, for a smoke run)
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <string>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/steer/Integrate.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    double now()
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }

    /** An ASV query on [lower, upper] with a start, a goal disc and an always-valid checker (the planners check
        the environment themselves). */
    ob::ProblemDefinitionPtr asvQuery(ob::SpaceInformationPtr &si, const Eigen::Vector2d &lower,
                                      const Eigen::Vector2d &upper, const Eigen::Vector2d &start,
                                      const Eigen::Vector2d &goal, double tolerance)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        for (int i = 0; i < 2; ++i)
        {
            bounds.setLow(i, lower[i]);
            bounds.setHigh(i, upper[i]);
        }
        space->setBounds(bounds);
        si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> s(si), g(si);
        s[0] = start.x();
        s[1] = start.y();
        g[0] = goal.x();
        g[1] = goal.y();
        pdef->addStartState(s);
        auto goalState = std::make_shared<ob::GoalState>(si);
        goalState->setState(g);
        goalState->setThreshold(tolerance);
        pdef->setGoal(goalState);
        return pdef;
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

    void equalTravelTime(bool quick)
    {
        std::printf(
            "\n1. PFTDSP vs time-expanded Dijkstra at equal final travel time (vortex sequence, ASV 0.5 m/s,"
            " (0.5, 1) -> (8.5, 2), goal radius 0.5 m)\n");
        FlowFieldPtr flow = makeAnalyticFlow("vortex_sequence", {});
        ob::SpaceInformationPtr si;
        auto pdef = asvQuery(si, {0, 0}, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
        FlowGraphVehicle vehicle;
        vehicle.asvSpeed = 0.5;
        auto pftdsp = std::make_shared<PFTDSP>(si, flow, nullptr, vehicle);
        pftdsp->params().setParam("cells", "9,3");
        pftdsp->params().setParam("headings", quick ? "36" : "72");
        pftdsp->params().setParam("partitions", quick ? "60" : "240");
        pftdsp->params().setParam("horizon_s", "60");
        pftdsp->params().setParam("threads", "1");
        pftdsp->setProblemDefinition(pdef);
        pftdsp->setup();
        double begin = now();
        pftdsp->solve(ob::timedPlannerTerminationCondition(600.0));
        const double pftdspSeconds = now() - begin;
        const Plan &reference = pftdsp->plan();
        const double target = reference.duration();
        std::printf(
            "   PFTDSP (9x3 grid, %s headings, %s partitions, 1 thread): solved %d, T_Lambda %.3f s, "
            "T_sigma %.3f s, wall %.3f s\n",
            quick ? "36" : "72", quick ? "60" : "240", reference.solved ? 1 : 0,
            reference.discrete ? reference.discrete->travelTimeS : 0.0, target, pftdspSeconds);
        std::printf("   %-10s %-8s %-6s %-10s %-10s %-9s %-10s %-9s\n", "cells", "dt_s", "radius", "T_search", "T_exec",
                    "miss_m", "settled", "wall_s");
        FlowGraphProblem problem;
        problem.flow = flow;
        problem.upper = Eigen::Vector3d(9, 3, 0);
        problem.vehicle.asvSpeed = 0.5;
        problem.start = Eigen::Vector3d(0.5, 1.0, 0);
        problem.goal = Eigen::Vector3d(8.5, 2.0, 0);
        problem.goalTolerance = 0.5;
        bool matched = false;
        const int levels = quick ? 3 : 5;
        for (int level = 0; level < levels && !matched; ++level)
        {
            TimeExpandedSettings settings;
            settings.cellsX = 18 << level;
            settings.cellsY = 6 << level;
            settings.timeStep = 1.0 / (1 << level);
            settings.horizon = 60.0;
            settings.moveRadius = 2;
            begin = now();
            const TimeExpandedResult result = planTimeExpanded(problem, 0.0, settings);
            const double seconds = now() - begin;
            const Plan &plan = result.plan;
            const double executed = plan.duration();
            const double miss = result.reached ? plan.stats.at("replay_miss_m") : -1.0;
            std::printf("   %4dx%-5d %-8.4f %-6d %-10.3f %-10.3f %-9.3f %-10zu %-9.3f\n", settings.cellsX,
                        settings.cellsY, settings.timeStep, settings.moveRadius, result.travelTime, executed, miss,
                        result.settled, seconds);
            if (result.reached && plan.solved && executed <= target)
            {
                matched = true;
                std::printf(
                    "   matched at %dx%d, dt %.4f s: Dijkstra %.3f s vs PFTDSP %.3f s: ratio %.2f "
                    "(Dijkstra / PFTDSP wall time)\n",
                    settings.cellsX, settings.cellsY, settings.timeStep, seconds, pftdspSeconds,
                    seconds / pftdspSeconds);
            }
        }
        if (!matched)
            std::printf(
                "   the baseline did not reach PFTDSP's T_sigma with an executable plan at these resolutions\n");
    }

    void rrtAgainstBranching(bool quick)
    {
        std::printf("\n2. HierarchicalRRT vs branching on scenario 7.3 (obstacles on the discrete path)\n");
        const Scenario scenario =
            loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/thesis_7_3_rrt_obstacles.yaml");
        ob::SpaceInformationPtr si;
        const Eigen::Vector3d lower = scenario.environment->lower(), upper = scenario.environment->upper();
        auto pdef = asvQuery(si, lower.head<2>(), upper.head<2>(), scenario.start.position.head<2>(),
                             scenario.goal.position.head<2>(), scenario.goal.tolerance);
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
            std::printf("   (RRT synthesis alone: %.3f s of it)\n", rrt->plan().stats.at("synthesis_time_s"));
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
    const std::time_t t = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    std::printf("bench_time_expanded%s, %s\n", quick ? " --quick" : "", date);
    equalTravelTime(quick);
    rrtAgainstBranching(quick);
    return 0;
}
