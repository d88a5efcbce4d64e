// PFTDSP fits its graph to the time limit when the defaults are left alone: it returns within the limit (plus the
// overshoot a stop may cost on a loaded machine) with a plan that reaches the goal when flown in the flow.
#define BOOST_TEST_MODULE pftdsp_time_limit
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <string>
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"

namespace
{
    /** \brief A surface vessel across the sweeping Taylor-Green vortices (time-varying, as fast as the vessel), with
        no planner settings but the limit the build is fitted to. */
    std::string sweepingScenario(double limit)
    {
        const std::string seconds = std::to_string(limit);
        return "name: sweeping\n"
               "vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}\n"
               "flow: {type: taylor_green_sweeping}\n"
               "bounds: {x: [0, 9.42477796], y: [0, 6.28318531]}\n"
               "start: {x: 0.4, y: 0.4, heading_deg: 0}\n"
               "goal: {x: 9.0, y: 5.9, tolerance_m: 0.25}\n"
               "departure_time_s: 0\n"
               "objective: time\n"
               "planner: {name: PFTDSP, time_limit_s: " +
               seconds + ", seed: 1, params: {time_limit_s: " + seconds + "}}\n";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(pftdsp_fits_its_build_to_the_limit_and_plans_consistently)
{
    for (const double limit : {4.0, 10.0})
    {
        const auto scenario = ompl::glider::loadScenarioFromString(sweepingScenario(limit), "sweeping.yaml", ".");
        ompl::glider::SolveOptions options;
        options.timeLimit = limit;
        const auto start = std::chrono::steady_clock::now();
        const ompl::glider::Plan plan = ompl::glider::solveScenario(scenario, options);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        BOOST_TEST_MESSAGE("limit " << limit << " s: " << seconds << " s, partitions "
                                    << plan.stats.get(ompl::glider::PlanStat::GraphPartitions, 0.0) << ", T_sigma "
                                    << plan.duration() << " s");
        // A stop costs at most a task in flight and a scheduler's delay on a loaded machine: half the limit again,
        // and a second, is generous for both.
        BOOST_TEST(seconds <= 1.5 * limit + 1.0, "limit " << limit << " s: returned after " << seconds << " s");
        BOOST_TEST_REQUIRE(plan.solved, "limit " << limit << " s: " << plan.failureReason);
        BOOST_TEST(plan.stats.has(ompl::glider::PlanStat::GraphBuildBudget));
        BOOST_TEST(plan.stats.get(ompl::glider::PlanStat::GraphBuildBudget) <= limit);
        // The plan flown open loop in the flow from the departure must end inside the goal.
        BOOST_TEST_REQUIRE(plan.stats.has(ompl::glider::PlanStat::ReplayGoalDistance));
        BOOST_TEST(plan.stats.get(ompl::glider::PlanStat::ReplayGoalDistance) <= 0.25,
                   "limit " << limit << " s: the replay ends "
                            << plan.stats.get(ompl::glider::PlanStat::ReplayGoalDistance) << " m from the goal");
    }
}
