#define BOOST_TEST_MODULE hierarchical_rrt
#include <boost/test/unit_test.hpp>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <cmath>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "GliderBasin.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{

    /** An ASV problem on R^2 in [0, upper] with circular zones. */
    struct RrtCase
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<HierarchicalRRT> planner;
        std::shared_ptr<const FlowField> flow;
        std::vector<ZoneSpec> zones;

        RrtCase(std::shared_ptr<const FlowField> field, const Eigen::Vector2d &upper, const Eigen::Vector2d &start,
                const Eigen::Vector2d &goal, double tolerance, std::vector<ZoneSpec> obstacles = {})
            : flow(std::move(field)), zones(std::move(obstacles))
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0.0);
            bounds.setHigh(0, upper.x());
            bounds.setHigh(1, upper.y());
            space->setBounds(bounds);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setup();
            auto env =
                std::make_shared<Environment>(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(upper.x(), upper.y(), 0));
            for (const auto &zone : zones)
                env->addZone(zone);
            FlowGraphVehicle vehicle;
            vehicle.asvSpeed = 0.5;
            vehicle.headings = 36;
            planner = std::make_shared<HierarchicalRRT>(si, flow, env, vehicle);
            auto pdef = makeAsvProblem(si, start, goal, tolerance);
            planner->setProblemDefinition(pdef);
        }

        ob::PlannerStatus solve(double seconds = 60.0)
        {
            planner->setup();
            const auto status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                BOOST_TEST_MESSAGE("not solved: " << planner->plan().failureReason);
            return status;
        }

        /** Smallest clearance (m) of the re-integrated plan (fixed-step RK4, 1 ms) from the zones' rims. */
        double clearance(const Plan &plan) const
        {
            double worst = std::numeric_limits<double>::infinity();
            for (const auto &segment : plan.segments)
            {
                const Eigen::Vector3d water = testsupport::waterVelocity(plan, segment, 0.5, GliderModel());
                const int n = std::max(1, static_cast<int>(std::ceil(segment.duration / 0.01)));
                for (int i = 0; i <= n; ++i)
                {
                    const Eigen::Vector3d p =
                        testsupport::rk4(*flow, water, segment.from, segment.startTime, segment.duration * i / n, 1e-3);
                    for (const auto &zone : zones)
                        worst = std::min(worst, (p.head<2>() - zone.center).norm() - zone.radius);
                }
            }
            return worst;
        }
    };

    /** Segment by segment the plan re-integrates to 1 mm; open loop over the whole chain it ends within the goal
        radius plus \a chainSlack (a vortex field amplifies the integrators' differences). */
    void checkConsistent(const Plan &plan, const FlowField &flow, const Eigen::Vector2d &goal, double tolerance,
                         double chainSlack = 1e-2)
    {
        BOOST_REQUIRE(plan.solved);
        BOOST_REQUIRE(!plan.segments.empty());
        BOOST_CHECK_LE(testsupport::replayError(plan, flow, 0.5, GliderModel(), 1e-3), 1e-3);
        const Eigen::Vector3d end = testsupport::replayChain(plan, flow, 0.5, GliderModel(), 1e-3);
        BOOST_CHECK_LE((end.head<2>() - goal).norm(), tolerance + chainSlack);
        BOOST_REQUIRE(plan.discrete);
        BOOST_CHECK_CLOSE(plan.duration(), plan.stats.get(PlanStat::TSigma), 1e-9);
    }

    /** Distance from a point to a segment. */
    double segmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d ab = b - a;
        const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        return (a + u * ab - p).norm();
    }

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_never_below_the_analytic_optimum)
{
    const std::vector<Eigen::Vector2d> currents{{0.2, -0.1}, {-0.3, 0.1}, {0.0, 0.0}};
    for (const auto &w : currents)
    {
        auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
        RrtCase c(flow, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.1);
        BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
        const Plan &plan = c.planner->plan();
        const double optimum = testsupport::uniformTimeToDisc(Eigen::Vector2d(7.6, 1.8), 0.1, w, 0.5);
        BOOST_TEST_MESSAGE("w = " << w.transpose() << ": T_sigma " << plan.duration() << " T*(disc) " << optimum
                                  << " T_Lambda " << plan.discrete->travelTimeS);
        BOOST_CHECK_GE(plan.duration(), optimum - 1e-6);
        // RRT paths are jagged (thesis 7.3.2); straight connections from every root keep them near the optimum in
        // a uniform current: issue 7 asks for 3% with the default settings (measured with 16 branches: 0.6-2.5%).
        BOOST_CHECK_LE(plan.duration(), 1.03 * optimum);
        checkConsistent(plan, *flow, {8.3, 2.4}, 0.1);
    }
}

BOOST_AUTO_TEST_CASE(routes_around_an_obstacle_on_the_straight_discrete_path)
{
    // Still water: the discrete path runs straight along y = 1.5; a zone on it blocks every straight stage.
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d::Zero());
    const std::vector<ZoneSpec> zones{{Eigen::Vector2d(4.5, 1.5), 0.35}};
    RrtCase c(flow, {9, 3}, {0.5, 1.5}, {8.5, 1.5}, 0.2, zones);
    c.planner->params().setParam("cells", "9,3");
    BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = c.planner->plan();
    checkConsistent(plan, *flow, {8.5, 1.5}, 0.2);
    // The discrete path (node to node) crosses the zone: the continuous path must leave it.
    const auto &graph = *c.planner->graph();
    const auto &nodes = c.planner->discrete().nodes;
    double blocked = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
        blocked = std::min(
            blocked,
            segmentDistance(zones[0].center, graph.nodes()[static_cast<std::size_t>(nodes[k])].position.head<2>(),
                            graph.nodes()[static_cast<std::size_t>(nodes[k + 1])].position.head<2>()));
    BOOST_CHECK_LT(blocked, zones[0].radius);
    BOOST_CHECK_GT(c.clearance(plan), -1e-3);
    // A detour around the zone costs time over the straight 8 m (minus the goal radius) at 0.5 m/s.
    BOOST_CHECK_GT(plan.duration(), 7.8 / 0.5);
    BOOST_TEST_MESSAGE("obstacle: T_sigma " << plan.duration() << " T_Lambda " << plan.discrete->travelTimeS
                                            << " clearance " << c.clearance(plan));
}

BOOST_AUTO_TEST_CASE(time_varying_vortices_with_obstacles_stay_consistent)
{
    // Thesis 7.3 (Fig. 7.5b) at reduced resolution: circular obstacles on the vortex-sequence discrete path.
    std::shared_ptr<const FlowField> flow = makeAnalyticFlow("vortex_sequence", {});
    // The zone sits on the straight segment between the first two state-line midpoints, (1, 0.5) and (1.5, 1).
    const std::vector<ZoneSpec> zones{{Eigen::Vector2d(1.25, 0.75), 0.12}};
    RrtCase c(flow, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5, zones);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("partitions", "60");
    c.planner->params().setParam("horizon_s", "60");
    BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = c.planner->plan();
    checkConsistent(plan, *flow, {8.5, 2.0}, 0.5, 5e-2);
    BOOST_CHECK_GT(c.clearance(plan), -1e-3);
    BOOST_TEST_MESSAGE("7.3 reduced: T_Lambda " << plan.discrete->travelTimeS << " T_sigma " << plan.duration());
}

BOOST_AUTO_TEST_CASE(deterministic_and_honours_termination)
{
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0));
    RrtCase a(flow, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.1, {{Eigen::Vector2d(4.5, 1.5), 0.3}});
    RrtCase b(flow, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.1, {{Eigen::Vector2d(4.5, 1.5), 0.3}});
    BOOST_REQUIRE_EQUAL(a.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE_EQUAL(b.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE_EQUAL(a.planner->plan().segments.size(), b.planner->plan().segments.size());
    BOOST_CHECK_EQUAL(a.planner->plan().duration(), b.planner->plan().duration());
    // The graph is built on every core; the plan does not depend on how many.
    b.planner->params().setParam("threads", "1");
    b.planner->clear();
    BOOST_REQUIRE_EQUAL(b.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK_EQUAL(a.planner->plan().duration(), b.planner->plan().duration());
    b.planner->params().setParam("seed", "7");
    b.planner->clear();
    BOOST_REQUIRE_EQUAL(b.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK_NE(a.planner->plan().duration(), b.planner->plan().duration());

    RrtCase stopped(flow, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.1);
    stopped.planner->setup();
    const auto status = stopped.planner->solve(ob::PlannerTerminationCondition([] { return true; }));
    BOOST_CHECK(status != ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK(!stopped.planner->plan().solved);
    BOOST_CHECK_THROW(stopped.planner->params().setParam("rrt_goal_bias", "2"), InputError);
    // PFTDSP's pipeline, RRT synthesis: only the state-line grid, and the RRT's own name.
    BOOST_CHECK(stopped.planner->params().setParam("graph", "grid"));
    BOOST_CHECK_THROW(stopped.planner->params().setParam("graph", "prm"), InputError);
    BOOST_CHECK(!stopped.planner->params().hasParam("heuristic_weight"));
    BOOST_CHECK_EQUAL(stopped.planner->getName(), "HierarchicalRRT");
}

BOOST_AUTO_TEST_CASE(scenario_7_3_loads_and_its_parameters_are_the_planners)
{
    const Scenario scenario =
        loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/thesis_7_3_rrt_obstacles.yaml");
    BOOST_CHECK_EQUAL(scenario.planner.name, "HierarchicalRRT");
    BOOST_REQUIRE_EQUAL(scenario.environment->zones().size(), 1u);
    RrtCase c(scenario.flow, {9, 3}, scenario.start.position.head<2>(), scenario.goal.position.head<2>(),
              scenario.goal.tolerance, scenario.environment->zones());
    for (const auto &[key, value] : scenario.planner.params)
        BOOST_CHECK_MESSAGE(c.planner->params().setParam(key, value), "parameter " << key);
    // The zone lies on the straight segment between the first two state-line midpoints of the 6.3.1 path.
    const ZoneSpec &zone = scenario.environment->zones().front();
    BOOST_CHECK_LT(segmentDistance(zone.center, {1.0, 0.5}, {1.5, 1.0}), zone.radius);
}

namespace
{
    /** A glider in the basin, sawing between 0 and 1 m, reaching the goal at any depth. */
    struct GliderCase : testsupport::GliderBasin
    {
        std::shared_ptr<HierarchicalRRT> planner;

        explicit GliderCase(const std::shared_ptr<const FlowField> &flow)
        {
            planner = std::make_shared<HierarchicalRRT>(si, flow, nullptr, vehicle());
            planner->setGoalAnyDepth(true);
            planner->params().setParam("cells", "9,3");
            planner->setProblemDefinition(pdef);
        }

        /** Solve; then the plan is a 3-D sawtooth of admissible trims that re-integrates segment by segment and,
            open loop, ends at the goal (any depth), and pays for its inversions. */
        const Plan &solveConsistent(const FlowField &flow)
        {
            planner->setup();
            BOOST_REQUIRE_EQUAL(planner->solve(ob::timedPlannerTerminationCondition(60.0)),
                                ob::PlannerStatus::EXACT_SOLUTION);
            const Plan &plan = planner->plan();
            BOOST_TEST_MESSAGE("build " << plan.stats.get(PlanStat::BuildTime) << " s, synthesis "
                                        << plan.stats.get(PlanStat::SynthesisTime) << " s");
            BOOST_CHECK_EQUAL(plan.planner, "HierarchicalRRT");
            BOOST_REQUIRE(plan.solved);
            BOOST_CHECK_LE(testsupport::replayError(plan, flow, 0.0, model, 1e-3), 1e-3);
            const Eigen::Vector3d end = testsupport::replayChain(plan, flow, 0.0, model, 1e-3);
            BOOST_CHECK_LE((end - goal).head<2>().norm(), tolerance + 1e-2);
            checkSawtooth(plan);
            return plan;
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(glider_in_uniform_flow_saws_near_the_horizontal_optimum)
{
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0));
    GliderCase c(flow);
    const Plan &plan = c.solveConsistent(*flow);
    // No glide is faster over the ground than the model's best horizontal speed plus the current, so the
    // analytic time at that speed to the goal disc bounds every plan from below.
    const double optimum = testsupport::uniformTimeToDisc(Eigen::Vector2d(8.0, 1.0), 0.5, Eigen::Vector2d(0.1, 0.0),
                                                          c.model.maxHorizontalSpeed());
    BOOST_TEST_MESSAGE("glider, uniform: T_sigma " << plan.duration() << " T* " << optimum << " T_Lambda "
                                                   << plan.discrete->travelTimeS << ", " << plan.inversions()
                                                   << " inversions");
    BOOST_CHECK_GE(plan.duration(), optimum - 1e-6);
    BOOST_CHECK_LE(plan.duration(), 1.05 * optimum);
}

BOOST_AUTO_TEST_CASE(glider_reaches_a_goal_at_its_depth)
{
    // Without any_depth the goal is a ball: the last stage aims at it in 3-D (or shoots a trim into it).
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0));
    GliderCase c(flow);
    c.planner->setGoalAnyDepth(false);
    c.planner->setup();
    BOOST_REQUIRE_EQUAL(c.planner->solve(ob::timedPlannerTerminationCondition(60.0)),
                        ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = c.planner->plan();
    BOOST_CHECK_LE(testsupport::replayError(plan, *flow, 0.0, c.model, 1e-3), 1e-3);
    const Eigen::Vector3d end = testsupport::replayChain(plan, *flow, 0.0, c.model, 1e-3);
    BOOST_CHECK_LE((end - c.goal).norm(), c.tolerance + 1e-2);
    c.checkSawtooth(plan);
    BOOST_TEST_MESSAGE("glider, goal at 0.5 m: T_sigma " << plan.duration() << ", ends at depth " << end.z());
}

BOOST_AUTO_TEST_CASE(glider_in_the_vortex_sequence_stays_consistent)
{
    std::shared_ptr<const FlowField> flow = makeAnalyticFlow("vortex_sequence", {});
    GliderCase c(flow);
    // One |gamma| (near the best horizontal speed) and 20 partitions keep the 3-D graph quick to build.
    c.planner->params().setParam("glide_angles_deg", "32");
    c.planner->params().setParam("partitions", "20");
    c.planner->params().setParam("horizon_s", "60");
    const Plan &plan = c.solveConsistent(*flow);
    BOOST_TEST_MESSAGE("glider, vortex sequence: T_sigma " << plan.duration() << " T_Lambda "
                                                           << plan.discrete->travelTimeS);
}
