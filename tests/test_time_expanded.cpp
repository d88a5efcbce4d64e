#define BOOST_TEST_MODULE time_expanded
#include <boost/test/unit_test.hpp>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <array>
#include <cmath>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/util/Error.hpp"

// The time-expanded Dijkstra baseline executes its lattice path closed loop: its plans must arrive and be
// consistent (segments re-integrated by an independent RK4 land on their ends, the open-loop chain ends in the goal
// disc), and in a uniform current their executed time is bounded below by Zermelo's analytic optimum and tends to it
// as the lattice is refined.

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

    /** The re-integration check every flow planner's plan passes: each segment, re-integrated by RK4 from its
        'from', lands on its 'to'; the chain executed open loop from the start ends within the goal disc. */
    void checkConsistent(const Plan &plan, const FlowField &flow, const FlowGraphProblem &problem)
    {
        BOOST_REQUIRE(!plan.segments.empty());
        BOOST_CHECK_LE((plan.waypoints.front().state.position - problem.start).norm(), 1e-12);
        BOOST_CHECK_LE(testsupport::replayError(plan, flow, problem.vehicle.asvSpeed, GliderModel(), 1e-3), 1e-3);
        const Eigen::Vector3d end = testsupport::replayChain(plan, flow, problem.vehicle.asvSpeed, GliderModel(), 1e-3);
        BOOST_CHECK_LE((end - problem.goal).head<2>().norm(), problem.goalTolerance + 1e-3);
        BOOST_CHECK_CLOSE(plan.duration(),
                          plan.segments.back().startTime + plan.segments.back().duration - plan.departureTime, 1e-9);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_executed_time_converges_to_the_analytic_optimum)
{
    // T = [-d.w + sqrt((d.w)^2 + (V^2 - |w|^2)|d|^2)] / (V^2 - |w|^2) to the nearest point of the goal disc: the
    // optimum, and a lower bound for any plan that ends in the disc.
    const std::vector<Eigen::Vector2d> currents{{0.2, -0.1}, {-0.3, 0.1}, {0.0, 0.35}, {0.0, 0.0}};
    // Each level halves the cells and adds lattice headings (radius 1, 2, 3, 4: 8, 16, 32, 48 headings).
    const int levels = 4;
    for (const auto &w : currents)
    {
        auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
        const FlowGraphProblem problem = problemFor(flow, 0.05);
        const double lower = testsupport::uniformTimeToDisc(Eigen::Vector2d(7.6, 1.8), 0.05, w, 0.5);
        double previousGap = std::numeric_limits<double>::infinity();
        for (int level = 0; level < levels; ++level)
        {
            TimeExpandedSettings settings;
            settings.cellsX = 18 << level;
            settings.cellsY = 6 << level;
            settings.moveRadius = level + 1;
            settings.horizon = 120.0;
            const TimeExpandedResult result = planTimeExpanded(problem, 0.0, settings);
            BOOST_REQUIRE(result.reached);
            const Plan &plan = result.plan;
            BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
            const double gap = result.executedTime / lower - 1.0;
            BOOST_TEST_MESSAGE("w = " << w.transpose() << " level " << level << ": executed " << result.executedTime
                                      << " search " << result.travelTime << " T* " << lower << " gap " << gap);
            BOOST_CHECK_CLOSE(result.executedTime, plan.duration(), 1e-9);
            BOOST_CHECK_GE(result.executedTime, lower - 1e-6);
            // In a uniform current a straight move is exact: the shots reproduce the search's moves.
            BOOST_CHECK_CLOSE(result.travelTime, result.executedTime, 1e-4);
            BOOST_CHECK_EQUAL(result.openLoopMoves, 0u);
            BOOST_CHECK_LE(gap, previousGap + 1e-9);
            previousGap = gap;
            checkConsistent(plan, *flow, problem);
        }
        BOOST_CHECK_LE(previousGap, 0.01);
    }
}

BOOST_AUTO_TEST_CASE(vortex_sequence_plan_arrives_and_is_consistent)
{
    // Thesis 6.3.1's timed vortices (1 m/s, twice the vessel's speed): the search's straight moves in an averaged
    // current miss the goal by metres when held open loop; executed by shots, the plan arrives.
    FlowFieldPtr flow = makeAnalyticFlow("vortex_sequence", {});
    FlowGraphProblem problem;
    problem.flow = flow;
    problem.upper = Eigen::Vector3d(9, 3, 0);
    problem.vehicle.asvSpeed = 0.5;
    problem.start = Eigen::Vector3d(0.5, 1.0, 0);
    problem.goal = Eigen::Vector3d(8.5, 2.0, 0);
    problem.goalTolerance = 0.5;
    // The benchmark's first three levels, and a finer time bucket.
    const std::vector<std::array<double, 4>> levels{
        {18, 6, 1.0, 2}, {36, 12, 0.5, 3}, {36, 12, 0.1, 2}, {72, 24, 0.25, 4}};
    for (const auto &[cellsX, cellsY, bucket, radius] : levels)
    {
        TimeExpandedSettings settings;
        settings.cellsX = static_cast<int>(cellsX);
        settings.cellsY = static_cast<int>(cellsY);
        settings.timeStep = bucket;
        settings.moveRadius = static_cast<int>(radius);
        settings.horizon = 60.0;
        const TimeExpandedResult result = planTimeExpanded(problem, 0.0, settings);
        BOOST_REQUIRE(result.reached);
        BOOST_TEST_MESSAGE("vortices " << cellsX << "x" << cellsY << " bucket " << bucket << " radius " << radius
                                       << ": search " << result.travelTime << " executed " << result.executedTime
                                       << " shots " << result.shots << " open loop " << result.openLoopMoves
                                       << " settled " << result.settled);
        BOOST_REQUIRE_MESSAGE(result.plan.solved, result.plan.failureReason);
        // Labels per cell and bucket, not per cell.
        BOOST_CHECK_GT(result.settled, static_cast<std::size_t>(settings.cellsX * settings.cellsY));
        checkConsistent(result.plan, *flow, problem);
        // Nothing reaches the goal faster than at the vessel's speed plus the strongest current along the distance.
        BOOST_CHECK_GE(result.executedTime, (std::hypot(8.0, 1.0) - 0.5) / (0.5 + flow->maxSpeed()));
    }
}

BOOST_AUTO_TEST_CASE(time_varying_turning_flow_plan_arrives_and_is_consistent)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.2, 2.0 * kPi / 30.0);
    const FlowGraphProblem problem = problemFor(flow, 0.1);
    TimeExpandedSettings settings;
    settings.cellsX = 54;
    settings.cellsY = 18;
    settings.timeStep = 0.25;
    const auto result = planTimeExpanded(problem, 0.0, settings);
    BOOST_REQUIRE(result.reached);
    BOOST_TEST_MESSAGE("turning flow: search " << result.travelTime << " executed " << result.executedTime);
    BOOST_REQUIRE_MESSAGE(result.plan.solved, result.plan.failureReason);
    checkConsistent(result.plan, *flow, problem);
    // The search takes each move's current at its departure; this one turns against the vessel during the moves
    // (12 deg/s), so the shots that execute them take a little longer (3% here), not more.
    BOOST_CHECK_GE(result.executedTime, result.travelTime);
    BOOST_CHECK_LE(result.executedTime, 1.05 * result.travelTime);
}

BOOST_AUTO_TEST_CASE(finer_resolution_never_slower_than_coarser_in_still_water)
{
    // In still water 8 lattice headings zig-zag; 32 come closer to the straight line |d| / V, never below it.
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    TimeExpandedSettings coarse;
    coarse.cellsX = 45;
    coarse.cellsY = 15;
    coarse.moveRadius = 1;
    TimeExpandedSettings fine = coarse;
    fine.moveRadius = 3;
    const auto a = planTimeExpanded(problemFor(flow, 0.05), 0.0, coarse);
    const auto b = planTimeExpanded(problemFor(flow, 0.05), 0.0, fine);
    BOOST_REQUIRE(a.plan.solved && b.plan.solved);
    BOOST_CHECK_LT(b.executedTime, a.executedTime);
    BOOST_CHECK_GE(b.executedTime, (std::hypot(7.6, 1.8) - 0.05) / 0.5 - 1e-6);
}

BOOST_AUTO_TEST_CASE(obstacles_and_the_planner_interface)
{
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.05, 0.0));
    auto env = std::make_shared<Environment>(Eigen::Vector3d::Zero(), Eigen::Vector3d(9, 3, 0));
    env->addZone({Eigen::Vector2d(4.5, 1.5), 0.6});
    const AsvQuery query = makeAsvQuery({0, 0}, {9, 3}, {0.5, 1.5}, {8.5, 1.5}, 0.5, env);
    auto planner = std::make_shared<TimeExpandedDijkstra>(query.si, flow, env, 0.5);
    planner->params().setParam("cells_x", "54");
    planner->params().setParam("cells_y", "18");
    planner->params().setParam("time_step_s", "0.25");
    planner->setProblemDefinition(query.pdef);
    planner->setup();
    const auto status = planner->solve(ob::timedPlannerTerminationCondition(30.0));
    BOOST_REQUIRE(planner->result().reached);
    const Plan &plan = planner->result().plan;
    BOOST_TEST_MESSAGE("zone: search " << planner->result().travelTime << " executed " << plan.duration() << " miss "
                                       << plan.stats.get(PlanStat::ReplayMiss) << " settled "
                                       << planner->result().settled);
    BOOST_CHECK_EQUAL(status, ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK(query.pdef->hasSolution());
    double clearance = std::numeric_limits<double>::infinity();
    for (const auto &sample : plan.trajectory)
        clearance = std::min(clearance, (sample.p.head<2>() - Eigen::Vector2d(4.5, 1.5)).norm() - 0.6);
    BOOST_CHECK_GT(clearance, -1e-3);
    // Round the zone takes longer than Zermelo's straight optimum onto the goal disc through open water.
    BOOST_CHECK_GT(plan.duration(), testsupport::uniformTimeToDisc(Eigen::Vector2d(8.0, 0.0), 0.5, {0.1, 0.05}, 0.5));
    BOOST_CHECK_THROW(planner->params().setParam("time_step_s", "-1"), InputError);
    TimeExpandedSettings bad;
    bad.cellsX = 0;
    BOOST_CHECK_THROW(planTimeExpanded(problemFor(flow, 0.5), 0.0, bad), InputError);
}

BOOST_AUTO_TEST_CASE(asv_query_bounds_validity_and_bad_input)
{
    auto env = std::make_shared<Environment>(Eigen::Vector3d::Zero(), Eigen::Vector3d(9, 3, 10));
    env->addZone({Eigen::Vector2d(4.5, 1.5), 0.6});
    const AsvQuery query = makeAsvQuery({0, 0}, {9, 3}, {0.5, 1.5}, {8.5, 1.5}, 0.25, env, 2.0);
    const auto *space = query.si->getStateSpace()->as<ob::RealVectorStateSpace>();
    BOOST_CHECK_EQUAL(space->getDimension(), 2u);
    BOOST_CHECK_EQUAL(space->getBounds().high[0], 9.0);
    BOOST_CHECK_EQUAL(space->getBounds().high[1], 3.0);
    ob::ScopedState<> inZone(query.si), open(query.si);
    inZone[0] = 4.5;
    inZone[1] = 1.6;
    open[0] = 2.0;
    open[1] = 0.5;
    BOOST_CHECK(!query.si->isValid(inZone.get()));
    BOOST_CHECK(query.si->isValid(open.get()));
    const auto *goal = query.pdef->getGoal()->as<ob::GoalState>();
    BOOST_CHECK_EQUAL(goal->getThreshold(), 0.25);
    BOOST_CHECK_EQUAL(goal->getState()->as<ob::RealVectorStateSpace::StateType>()->values[0], 8.5);
    BOOST_CHECK_EQUAL(query.pdef->getStartStateCount(), 1u);
    // Without an environment every state in the bounds is valid.
    BOOST_CHECK(makeAsvQuery({0, 0}, {9, 3}, {0.5, 1.5}, {8.5, 1.5}, 0.25).si->isValid(inZone.get()));
    BOOST_CHECK_THROW(makeAsvQuery({0, 0}, {0, 3}, {0, 1}, {0, 2}, 0.25), InputError);
    BOOST_CHECK_THROW(makeAsvQuery({0, 0}, {9, 3}, {0.5, 1.5}, {9.5, 1.5}, 0.25), InputError);
    BOOST_CHECK_THROW(makeAsvQuery({0, 0}, {9, 3}, {0.5, 1.5}, {8.5, 1.5}, 0.0), InputError);
    BOOST_CHECK_THROW(makeAsvQuery({0, 0}, {9, 3}, {std::nan(""), 1.5}, {8.5, 1.5}, 0.25), InputError);
}
