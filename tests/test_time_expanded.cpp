#define BOOST_TEST_MODULE time_expanded
#include <boost/test/unit_test.hpp>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <cmath>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    FlowGraphProblem problemFor(std::shared_ptr<const FlowField> flow, double tolerance)
    {
        FlowGraphProblem problem;
        problem.flow = std::move(flow);
        problem.upper = Eigen::Vector3d(9, 3, 0);
        problem.vehicle.asvSpeed = 0.5;
        problem.start = Eigen::Vector3d(0.7, 0.6, 0);
        problem.goal = Eigen::Vector3d(8.3, 2.4, 0);
        problem.goalTolerance = tolerance;
        return problem;
    }

    /** The analytic optimum to the nearest point of the goal disc (minimised over 1e4 rim points). */
    double uniformTimeToDisc(const Eigen::Vector2d &d, double tolerance, const Eigen::Vector2d &w, double speed)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 10000; ++i)
        {
            const double a = 2.0 * kPi * i / 10000.0;
            best = std::min(
                best, testsupport::uniformTime(d + tolerance * Eigen::Vector2d(std::cos(a), std::sin(a)), w, speed));
        }
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_against_the_analytic_optimum)
{
    const std::vector<Eigen::Vector2d> currents{{0.2, -0.1}, {-0.3, 0.1}, {0.0, 0.35}, {0.0, 0.0}};
    TimeExpandedSettings settings;
    settings.cellsX = 90;
    settings.cellsY = 30;
    // Arrivals round up to the step: it must be small against a move's duration (0.2 s to 1 s here).
    settings.timeStep = 0.005;
    settings.moveRadius = 4;
    for (const auto &w : currents)
    {
        auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
        const TimeExpandedResult result = planTimeExpanded(problemFor(flow, 0.05), 0.0, settings);
        BOOST_REQUIRE(result.reached);
        const Plan &plan = result.plan;
        BOOST_REQUIRE(plan.solved);
        const double optimum = uniformTimeToDisc(Eigen::Vector2d(7.6, 1.8), 0.05, w, 0.5);
        BOOST_TEST_MESSAGE("w = " << w.transpose() << ": executed " << plan.duration() << " search "
                                  << result.travelTime << " T*(disc) " << optimum);
        // Straight moves in a uniform current are exact: never below the optimum, rounding only adds.
        BOOST_CHECK_GE(plan.duration(), optimum - 1e-6);
        BOOST_CHECK_GE(result.travelTime, plan.duration() - 1e-9);
        BOOST_CHECK_LE(plan.duration(), 1.03 * optimum);
        BOOST_CHECK_LE(result.travelTime, 1.06 * optimum);
        BOOST_CHECK_LE(testsupport::replayError(plan, *flow, 0.5, GliderModel(), 1e-3), 1e-3);
        const Eigen::Vector3d end = testsupport::replayChain(plan, *flow, 0.5, GliderModel(), 1e-3);
        BOOST_CHECK_LE((end.head<2>() - Eigen::Vector2d(8.3, 2.4)).norm(), 0.05 + 1e-3);
    }
}

BOOST_AUTO_TEST_CASE(finer_resolution_never_slower_than_coarser_in_still_water)
{
    // In still water 8 lattice headings zig-zag; 32 come closer to the straight line |d| / V, never below it.
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    TimeExpandedSettings coarse;
    coarse.cellsX = 45;
    coarse.cellsY = 15;
    coarse.moveRadius = 1;
    coarse.timeStep = 0.005;
    TimeExpandedSettings fine = coarse;
    fine.moveRadius = 3;
    const auto a = planTimeExpanded(problemFor(flow, 0.05), 0.0, coarse);
    const auto b = planTimeExpanded(problemFor(flow, 0.05), 0.0, fine);
    BOOST_REQUIRE(a.reached && b.reached);
    BOOST_CHECK_LT(b.plan.duration(), a.plan.duration());
    BOOST_CHECK_GE(b.plan.duration(), (std::hypot(7.6, 1.8) - 0.05) / 0.5 - 1e-6);
}

BOOST_AUTO_TEST_CASE(obstacles_and_the_planner_interface)
{
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.05, 0.0));
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(0, 9.0);
    bounds.setHigh(1, 3.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto env = std::make_shared<Environment>(Eigen::Vector3d::Zero(), Eigen::Vector3d(9, 3, 0));
    env->addZone({Eigen::Vector2d(4.5, 1.5), 0.6});
    auto planner = std::make_shared<TimeExpandedDijkstra>(si, flow, env, 0.5);
    planner->params().setParam("cells_x", "54");
    planner->params().setParam("cells_y", "18");
    planner->params().setParam("time_step_s", "0.25");
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(si), g(si);
    s[0] = 0.5;
    s[1] = 1.5;
    g[0] = 8.5;
    g[1] = 1.5;
    pdef->addStartState(s);
    auto goal = std::make_shared<ob::GoalState>(si);
    goal->setState(g);
    goal->setThreshold(0.5);
    pdef->setGoal(goal);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto status = planner->solve(ob::timedPlannerTerminationCondition(30.0));
    BOOST_REQUIRE(planner->result().reached);
    const Plan &plan = planner->result().plan;
    BOOST_TEST_MESSAGE("zone: search " << planner->result().travelTime << " executed " << plan.duration() << " miss "
                                       << plan.stats.at("replay_miss_m") << " settled " << planner->result().settled);
    BOOST_CHECK_EQUAL(status, ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK(pdef->hasSolution());
    // In a uniform current the executed path is the lattice path: it goes round the zone.
    double clearance = std::numeric_limits<double>::infinity();
    for (const auto &sample : plan.trajectory)
        clearance = std::min(clearance, (sample.p.head<2>() - Eigen::Vector2d(4.5, 1.5)).norm() - 0.6);
    BOOST_CHECK_GT(clearance, -1e-3);
    BOOST_CHECK_GT(plan.duration(), 8.0 / 0.6);
    BOOST_CHECK_THROW(planner->params().setParam("time_step_s", "-1"), InputError);
    TimeExpandedSettings bad;
    bad.cellsX = 0;
    BOOST_CHECK_THROW(planTimeExpanded(problemFor(flow, 0.5), 0.0, bad), InputError);
}

BOOST_AUTO_TEST_CASE(time_varying_flow_plan_records_what_its_headings_do)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.2, 2.0 * kPi / 30.0);
    TimeExpandedSettings settings;
    settings.cellsX = 54;
    settings.cellsY = 18;
    settings.timeStep = 0.25;
    const auto result = planTimeExpanded(problemFor(flow, 0.5), 0.0, settings);
    BOOST_REQUIRE(result.reached);
    BOOST_CHECK_GT(result.settled, 54u * 18u);  // one label per cell and step, not per cell
    BOOST_CHECK_LE(testsupport::replayError(result.plan, *flow, 0.5, GliderModel(), 1e-3), 1e-3);
    BOOST_TEST_MESSAGE("turning flow: search " << result.travelTime << " executed " << result.plan.duration()
                                               << " miss " << result.plan.stats.at("replay_miss_m"));
    // The open-loop execution of averaged-current moves stays near the goal.
    BOOST_CHECK_LE(result.plan.stats.at("replay_miss_m"), 1.0);
}
