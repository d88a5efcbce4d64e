// Issue 10: every planner solveScenario() runs returns within its time limit + 5% + 0.1 s, whichever phase the
// limit falls in: sampling, graph (edge) building, the search, or the synthesis of the plan. The limits are tight
// against problems sized so that each phase alone takes longer than the limit.
#define BOOST_TEST_MODULE termination
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <map>
#include "ReliabilityTestSupport.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Memory.hpp"

namespace
{
    using namespace reliability;

    double timedSolve(const ompl::glider::Scenario &scenario, double limit, ompl::glider::Plan &plan)
    {
        ompl::glider::SolveOptions options;
        options.timeLimit = limit;
        const auto start = std::chrono::steady_clock::now();
        plan = ompl::glider::solveScenario(scenario, options);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
}  // namespace

namespace
{
    /** \brief The glider scenario of the reliability tests with \a planner and \a params, in a strong shear that
        makes shots expensive. */
    std::string gliderScenario(const std::string &planner, const std::string &params)
    {
        return smallScenario("planner: {name: " + planner + ", time_limit_s: 10, seed: 1, params: {" + params + "}}\n",
                             "flow: {type: linear_shear, rate: 0.002, y_range: [-50, 50]}\n");
    }

    /** \brief The same domain and shear for a surface vessel. */
    std::string vesselScenario(const std::string &planner, const std::string &params)
    {
        return "name: small-asv\n"
               "vehicle: {type: asv, speed_mps: 0.5}\n"
               "flow: {type: linear_shear, rate: 0.002, y_range: [-50, 50]}\n"
               "bounds: {x: [0, 600], y: [-50, 50]}\n"
               "start: {x: 50, y: 0}\n"
               "goal: {x: 550, y: 0, tolerance_m: 2}\n"
               "objective: time\n"
               "planner: {name: " +
               planner + ", time_limit_s: 10, seed: 1, params: {" + params + "}}\n";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_planner_keeps_tight_time_limits)
{
    // Per planner, problems where one phase alone takes longer than the largest limit. TrimFMT: 2500 positions and 6
    // million candidate pairs make sampling and edge building the long phase, then the search. The time-optimal
    // planners: a PRM* roadmap and a fine state-line grid with many departure partitions (graph building), many
    // branches (synthesis); the time-expanded baseline: a fine lattice with fine time buckets (the search).
    const std::map<std::string, std::vector<std::string>> sizes{
        {"TrimFMT",
         {gliderScenario("TrimFMT", "num_positions: 2500, threads: 2"),
          gliderScenario("TrimFMT", "num_positions: 3000, threads: 2")}},
        {"PFTDSP",
         {gliderScenario("PFTDSP", "graph: prm, samples: 3000, partitions: 64, threads: 2"),
          gliderScenario("PFTDSP", "graph: grid, cells: '60,10', partitions: 64, threads: 2"),
          gliderScenario("PFTDSP", "graph: grid, cells: '12,3', partitions: 8, branches: 400, threads: 2"),
          vesselScenario("PFTDSP", "graph: grid, cells: '120,20', partitions: 64, threads: 2")}},
        {"HierarchicalRRT",
         {gliderScenario("HierarchicalRRT", "cells: '60,10', partitions: 64, threads: 2"),
          vesselScenario("HierarchicalRRT", "cells: '12,3', partitions: 8, branches: 200, threads: 2"),
          vesselScenario("HierarchicalRRT", "cells: '120,20', partitions: 64, threads: 2")}},
        {"TimeExpandedDijkstra",
         {vesselScenario("TimeExpandedDijkstra", "cells_x: 1200, cells_y: 200, move_radius: 3, time_step_s: 0.01")}}};
    for (const std::string &planner : ompl::glider::PlannerRegistry::global().names())
    {
        if (planner.rfind("ompl::", 0) == 0)
            continue;  // OMPL's own planners poll the condition as OMPL wrote them

        const auto own = sizes.find(planner);
        if (own == sizes.end())
        {
            BOOST_ERROR("no termination problem sizes for planner " << planner);
            continue;
        }
        for (const std::string &text : own->second)
            for (const double limit : {0.05, 0.2, 0.6})
            {
                const std::size_t params = text.rfind("params: {");
                const std::string size = text.substr(params + 9, text.rfind("}}") - params - 9);
                BOOST_TEST_CONTEXT(planner << " with " << size << ", limit " << limit << " s")
                {
                    const auto scenario = ompl::glider::loadScenarioFromString(text, "termination.yaml", ".");
                    ompl::glider::Plan plan;
                    const double seconds = timedSolve(scenario, limit, plan);
                    BOOST_TEST_MESSAGE(planner << " " << size << " limit " << limit << " s: returned after " << seconds
                                               << " s");
                    BOOST_TEST(seconds <= limit * 1.05 + 0.1, "took " << seconds << " s");
                    // Cut short, the plan is never passed off as a solution that reaches the goal.
                    if (!plan.solved)
                        BOOST_TEST(!plan.failureReason.empty());
                    BOOST_TEST(plan.stats.get(ompl::glider::PlanStat::TimeLimit) == limit);
                }
            }
    }
}

BOOST_AUTO_TEST_CASE(graphs_beyond_the_memory_limit_are_refused_up_front)
{
    // benchmark.memory_limit_mb as the benchmark command sets it: 20000 positions x 8 angle pairs need far more
    // than 8 MB, and the refusal must come before the allocation, quickly, with the estimate.
    const std::string text = smallScenario(
        "planner: {name: TrimFMT, time_limit_s: 10, seed: 1, params: "
        "{num_positions: 20000}}\nbenchmark: {memory_limit_mb: 8}\n");
    const auto scenario = ompl::glider::loadScenarioFromString(text, "memory.yaml", ".");
    BOOST_TEST(scenario.benchmark.memoryLimitMb == 8.0);
    ompl::glider::setMemoryLimitMb(scenario.benchmark.memoryLimitMb);
    const auto start = std::chrono::steady_clock::now();
    try
    {
        ompl::glider::solveScenario(scenario);
        BOOST_ERROR("a graph far over the memory limit was planned");
    }
    catch (const ompl::glider::InputError &e)
    {
        const std::string what = e.what();
        BOOST_TEST(what.find("needs about") != std::string::npos, what);
        BOOST_TEST(what.find("the memory limit of 8 MB (benchmark.memory_limit_mb)") != std::string::npos, what);
        BOOST_TEST(what.find("use fewer samples") != std::string::npos, what);
    }
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0);
    // PFTDSP's edge profiles too: a 400 x 100 state-line grid (about 80 000 lines, up to 6 neighbours each) needs
    // about 69 MB even with one partition (the flow is static).
    const auto pftdsp = ompl::glider::loadScenarioFromString(
        smallScenario("planner: {name: PFTDSP, time_limit_s: 10, seed: 1, params: {graph: grid, cells: '400,100', "
                      "partitions: 4}}\n"),
        "memory_pftdsp.yaml", ".");
    const auto pftdspStart = std::chrono::steady_clock::now();
    const ompl::glider::Plan refused = ompl::glider::solveScenario(pftdsp);
    BOOST_TEST(!refused.solved);
    BOOST_TEST(refused.failureReason.find("needs about") != std::string::npos, refused.failureReason);
    BOOST_TEST(refused.failureReason.find("the memory limit of 8 MB") != std::string::npos, refused.failureReason);
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - pftdspStart).count() < 1.0);
    // A small graph under a generous limit still plans.
    ompl::glider::setMemoryLimitMb(512);
    const auto small = ompl::glider::loadScenarioFromString(smallScenario(), "small.yaml", ".");
    BOOST_TEST(ompl::glider::solveScenario(small).solved);
    ompl::glider::setMemoryLimitMb(0);
}
