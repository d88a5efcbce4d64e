#define BOOST_TEST_MODULE pftdsp
#include <boost/test/unit_test.hpp>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "GliderBasin.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    /** An ASV problem on R^2 with the planner at its defaults. */
    struct AsvCase
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<FlowGraphPlanner> planner;
        std::shared_ptr<const FlowField> flow;
        double speed;

        AsvCase(std::shared_ptr<const FlowField> field, double vesselSpeed, const Eigen::Vector2d &upper,
                const Eigen::Vector2d &start, const Eigen::Vector2d &goal, double tolerance)
            : flow(std::move(field)), speed(vesselSpeed)
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, 0.0);
            bounds.setLow(1, 0.0);
            bounds.setHigh(0, upper.x());
            bounds.setHigh(1, upper.y());
            space->setBounds(bounds);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setup();
            FlowGraphVehicle vehicle;
            vehicle.kind = VehicleKind::Asv;
            vehicle.asvSpeed = speed;
            planner = std::make_shared<PFTDSP>(si, flow, nullptr, vehicle);
            auto pdef = makeAsvProblem(si, start, goal, tolerance);
            planner->setProblemDefinition(pdef);
        }

        ob::PlannerStatus solve(double seconds = 120.0)
        {
            planner->setup();
            return planner->solve(ob::timedPlannerTerminationCondition(seconds));
        }
    };

    void checkConsistent(const Plan &plan, const FlowField &flow, double speed, const Eigen::Vector3d &goal,
                         double tolerance, const GliderModel &glider = GliderModel())
    {
        BOOST_REQUIRE(plan.solved);
        BOOST_REQUIRE(!plan.segments.empty());
        BOOST_REQUIRE_EQUAL(plan.waypoints.size(), plan.segments.size() + 1);
        // Independent integrator settings: a fixed-step RK4, segment by segment and open loop over the chain.
        BOOST_CHECK_LE(testsupport::replayError(plan, flow, speed, glider, 1e-3), 1e-3);
        Eigen::Vector3d end = testsupport::replayChain(plan, flow, speed, glider, 1e-3);
        Eigen::Vector3d miss = end - goal;
        miss.z() = 0.0;
        BOOST_CHECK_LE(miss.norm(), tolerance + 1e-2);
        BOOST_CHECK_CLOSE(plan.duration(), plan.stats.get(PlanStat::TSigma), 1e-9);
        BOOST_REQUIRE(plan.discrete);
        BOOST_CHECK_EQUAL(plan.discrete->nodes.size(), plan.discrete->scheduleS.size());
        BOOST_CHECK_CLOSE(plan.discrete->travelTimeS,
                          plan.discrete->scheduleS.back() - plan.discrete->scheduleS.front(), 1e-9);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_time_within_three_percent_and_never_below)
{
    // Several currents: following, crossing and opposing (all weaker than the vessel).
    const std::vector<Eigen::Vector2d> currents{{0.2, -0.1}, {-0.3, 0.1}, {0.0, 0.35}, {0.0, 0.0}};
    for (const auto &w : currents)
    {
        auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
        AsvCase c(flow, 0.5, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.05);
        BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
        const Plan &plan = c.planner->plan();
        const double optimum = testsupport::uniformTime(Eigen::Vector2d(7.6, 1.8), w, 0.5);
        BOOST_TEST_MESSAGE("w = " << w.transpose() << ": T_sigma " << plan.duration() << " T* " << optimum
                                  << " T_Lambda " << plan.discrete->travelTimeS);
        // The final shot may stop anywhere within the goal's 5 cm, which can save up to 5 cm of travel.
        const double slack = 0.05 / (0.5 - w.norm());
        BOOST_CHECK_GE(plan.duration(), optimum - slack);
        BOOST_CHECK_LE(plan.duration(), 1.03 * optimum);
        checkConsistent(plan, *flow, 0.5, Eigen::Vector3d(8.3, 2.4, 0.0), 0.05);
        // A static flow gives one-piece profiles.
        BOOST_CHECK_EQUAL(plan.stats.get(PlanStat::GraphPartitions), 1.0);
    }
}

BOOST_AUTO_TEST_CASE(synthesis_limits_are_declared_parameters)
{
    // The policy search's expansion limit is a declared parameter (ompl::tools::Benchmark records it): with room to
    // expand it plans, with one expansion it must say that it ran out, not return a plan.
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.2, -0.1, 0.0));
    AsvCase roomy(flow, 0.5, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.05);
    BOOST_REQUIRE(roomy.planner->params().setParam("max_expansions", "20000"));
    BOOST_REQUIRE(roomy.planner->params().setParam("max_stage_duration_s", "60"));
    BOOST_CHECK_EQUAL(roomy.planner->params().getParam("max_expansions")->getValue(), "20000");
    BOOST_CHECK_EQUAL(roomy.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    AsvCase starved(flow, 0.5, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.05);
    BOOST_REQUIRE(starved.planner->params().setParam("max_expansions", "1"));
    BOOST_CHECK(starved.solve() != ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_CHECK_NE(starved.planner->plan().failureReason.find("limit of 1 branches"), std::string::npos);
    BOOST_CHECK_THROW(starved.planner->params().setParam("max_expansions", "0"), InputError);
}

BOOST_AUTO_TEST_CASE(time_varying_flow_plan_is_consistent_and_keeps_to_its_schedule)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * kPi / 30.0);
    AsvCase c(flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("headings", "36");
    c.planner->params().setParam("partitions", "20");
    c.planner->params().setParam("horizon_s", "40");
    BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = c.planner->plan();
    checkConsistent(plan, *flow, 0.5, Eigen::Vector3d(8.5, 2.0, 0.0), 0.5);
    BOOST_CHECK_GT(plan.stats.get(PlanStat::GraphPieces), plan.stats.get(PlanStat::GraphEdges));
    // The continuous path stays near the discrete schedule (which measures from line midpoints, so it may be
    // optimistic or pessimistic by a share of a region's crossing).
    BOOST_TEST_MESSAGE("turning flow: T_Lambda " << plan.discrete->travelTimeS << " T_sigma " << plan.duration());
    BOOST_CHECK_LE(std::abs(plan.duration() - plan.discrete->travelTimeS), 0.35 * plan.discrete->travelTimeS);
    // Segments are constant headings whose ends are state-line crossings.
    for (const auto &segment : plan.segments)
    {
        BOOST_CHECK_GT(segment.duration, 0.0);
        BOOST_CHECK_EQUAL(segment.trim.glideAngle, 0.0);
    }
}

BOOST_AUTO_TEST_CASE(best_departure_is_the_policy_minimum)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * kPi / 30.0);
    AsvCase c(flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("headings", "36");
    c.planner->params().setParam("partitions", "20");
    c.planner->params().setParam("horizon_s", "40");
    c.planner->params().setParam("departure_window_s", "0,20");
    BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan best = c.planner->plan();
    const double t0 = best.stats.get(PlanStat::BestDeparture);
    BOOST_CHECK_GE(t0, 0.0);
    BOOST_CHECK_LE(t0, 20.0);
    BOOST_CHECK_EQUAL(best.departureTime, t0);
    // No departure in the window has a shorter discrete travel time.
    for (double t : {0.0, 3.0, 7.5, 12.0, 19.0})
    {
        c.planner->clear();
        c.planner->params().setParam("departure_window_s", "");
        c.planner->setDeparture(t);
        c.planner->getProblemDefinition()->clearSolutionPaths();
        c.solve();
        BOOST_CHECK_GE(c.planner->discrete().travelTime, best.discrete->travelTimeS - 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(a_query_evaluates_only_the_partitions_its_answer_needs)
{
    // Edges departing after the answer's arrival cannot change it: the build stops evaluating partitions there, and
    // the answer, for one departure and for the best of a window, is that of the whole graph.
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 2.0 * kPi / 30.0);
    for (const std::string window : {"", "0,10"})
    {
        std::optional<double> travelTime, departure;
        for (const std::string untilSettled : {"0", "1"})
        {
            AsvCase c(flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
            c.planner->params().setParam("cells", "9,3");
            c.planner->params().setParam("headings", "24");
            c.planner->params().setParam("partitions", "40");
            c.planner->params().setParam("horizon_s", "120");
            c.planner->params().setParam("departure_window_s", window);
            BOOST_REQUIRE(c.planner->params().setParam("until_settled", untilSettled));
            BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
            const Plan &plan = c.planner->plan();
            checkConsistent(plan, *flow, 0.5, Eigen::Vector3d(8.5, 2.0, 0.0), 0.5);
            const double evaluated = plan.stats.get(PlanStat::GraphPartitionsEvaluated);
            BOOST_TEST_MESSAGE("window '" << window << "', until_settled " << untilSettled << ": " << evaluated
                                          << " of 40 partitions, T_Lambda " << plan.discrete->travelTimeS);
            if (untilSettled == "0")
            {
                BOOST_CHECK_EQUAL(evaluated, 40.0);
                travelTime = plan.discrete->travelTimeS;
                departure = plan.departureTime;
                continue;
            }
            BOOST_CHECK_LT(evaluated, 40.0);
            // The partitions cover the latest departure plus 1.25 times the answer's travel time.
            const double latest = window.empty() ? 0.0 : 10.0;
            BOOST_CHECK_GE(evaluated * 3.0, latest + 1.25 * plan.discrete->travelTimeS);
            BOOST_CHECK_EQUAL(plan.discrete->travelTimeS, *travelTime);
            BOOST_CHECK_EQUAL(plan.departureTime, *departure);
        }
    }
}

BOOST_AUTO_TEST_CASE(vortex_sequence_loiters_and_stays_consistent)
{
    // The thesis's 6.3.1 case at reduced resolution (fewer headings and partitions keep the test fast).
    std::shared_ptr<const FlowField> flow = makeAnalyticFlow("vortex_sequence", {});
    AsvCase c(flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("headings", "24");
    c.planner->params().setParam("partitions", "30");
    c.planner->params().setParam("horizon_s", "60");
    c.planner->params().setParam("branches", "4");
    BOOST_REQUIRE_EQUAL(c.solve(600.0), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = c.planner->plan();
    checkConsistent(plan, *flow, 0.5, Eigen::Vector3d(8.5, 2.0, 0.0), 0.5);
    // The westward current near the goal cannot be stemmed before the last vortex appears (t >= 25).
    BOOST_CHECK_GT(plan.waypoints.back().t, 25.0);
    BOOST_TEST_MESSAGE("6.3.1 reduced: T_Lambda " << plan.discrete->travelTimeS << " T_sigma " << plan.duration());
}

BOOST_AUTO_TEST_CASE(glider_saws_in_three_d_and_pays_for_inversions)
{
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0));
    const testsupport::GliderBasin basin;
    const GliderModel &model = basin.model;
    auto planner = std::make_shared<PFTDSP>(basin.si, flow, nullptr, basin.vehicle());
    planner->setGoalAnyDepth(true);
    planner->params().setParam("cells", "9,3");
    planner->setProblemDefinition(basin.pdef);
    planner->setup();
    BOOST_REQUIRE_EQUAL(planner->solve(ob::timedPlannerTerminationCondition(120.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan &plan = planner->plan();
    checkConsistent(plan, *flow, 0.0, basin.goal, basin.tolerance, model);
    basin.checkSawtooth(plan);
}

BOOST_AUTO_TEST_CASE(termination_and_determinism)
{
    auto flow = std::make_shared<testsupport::TurningFlow>(0.3, 0.2);
    AsvCase c(flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("partitions", "10");
    c.planner->params().setParam("horizon_s", "40");
    c.planner->params().setParam("headings", "24");
    c.planner->setup();
    BOOST_CHECK_EQUAL(c.planner->solve(ob::PlannerTerminationCondition([] { return true; })),
                      ob::PlannerStatus::TIMEOUT);
    BOOST_CHECK(!c.planner->plan().solved);

    c.planner->params().setParam("threads", "1");
    c.planner->clear();
    c.solve();
    const Plan one = c.planner->plan();
    c.planner->params().setParam("threads", "2");
    c.planner->clear();
    c.planner->getProblemDefinition()->clearSolutionPaths();
    c.solve();
    const Plan two = c.planner->plan();
    BOOST_REQUIRE(one.solved && two.solved);
    BOOST_REQUIRE_EQUAL(one.segments.size(), two.segments.size());
    for (std::size_t i = 0; i < one.segments.size(); ++i)
    {
        BOOST_CHECK_EQUAL(one.segments[i].duration, two.segments[i].duration);
        BOOST_CHECK_EQUAL(one.segments[i].trim.heading, two.segments[i].trim.heading);
    }
}

BOOST_AUTO_TEST_CASE(every_phase_keeps_tight_time_limits)
{
    // Issue 10: return within limit * 1.05 + 0.1 s whichever phase the limit falls in. Each problem makes one phase
    // alone far longer than every limit: a 60 x 20 grid with 40 partitions and 72 headings takes over a minute to
    // build; on a 9 x 3 grid in a steady current the graph takes milliseconds but 2000 schedule branches of 72
    // headings (PFTDSP) or 200,000 RRT samples per stage (HierarchicalRRT) take seconds to synthesise. (The policy
    // solve's own stop is tested in test_pf_tdsp_solver.)
    struct Phase
    {
        std::string phase;
        std::shared_ptr<const FlowField> flow;
        std::vector<std::pair<std::string, std::string>> params;
        std::string reason;
    };
    const std::vector<std::pair<std::string, std::string>> bigGrid{
        {"cells", "60,20"}, {"partitions", "40"}, {"horizon_s", "60"}, {"headings", "72"}};
    const std::vector<Phase> phases{
        {"build PFTDSP", std::make_shared<testsupport::TurningFlow>(0.3, 0.2), bigGrid, "building the graph"},
        {"build HierarchicalRRT", std::make_shared<testsupport::TurningFlow>(0.3, 0.2), bigGrid, "building the graph"},
        {"synthesis PFTDSP",
         std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0)),
         {{"cells", "9,3"}, {"headings", "72"}, {"synthesis", "schedule"}, {"branches", "2000"}},
         "synthesis"},
        {"synthesis HierarchicalRRT",
         std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0)),
         {{"cells", "9,3"}, {"rrt_samples", "200000"}},
         "synthesis"}};
    for (const auto &phase : phases)
        for (double limit : {0.05, 0.2, 0.6})
        {
            AsvCase c(phase.flow, 0.5, {9, 3}, {0.5, 1.0}, {8.5, 2.0}, 0.5);
            if (phase.phase.find("HierarchicalRRT") != std::string::npos)
            {
                FlowGraphVehicle vehicle;
                vehicle.asvSpeed = 0.5;
                c.planner = std::make_shared<HierarchicalRRT>(c.si, phase.flow, nullptr, vehicle);
                c.planner->setProblemDefinition(makeAsvProblem(c.si, {0.5, 1.0}, {8.5, 2.0}, 0.5));
            }
            for (const auto &[key, value] : phase.params)
                BOOST_REQUIRE(c.planner->params().setParam(key, value));
            c.planner->setup();
            const auto begin = std::chrono::steady_clock::now();
            const auto status = c.planner->solve(ob::timedPlannerTerminationCondition(limit));
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            const Plan &plan = c.planner->plan();
            BOOST_TEST_MESSAGE(phase.phase << ", limit " << limit << " s: returned after " << wall << " s ("
                                           << status.asString() << ": " << plan.failureReason << ")");
            BOOST_CHECK_LE(wall, 1.05 * limit + 0.1);
            BOOST_CHECK(status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
            BOOST_CHECK(!plan.solved);
            BOOST_CHECK(!c.planner->getProblemDefinition()->hasExactSolution());
            // The limit fell in the phase under test, and the plan says so.
            BOOST_CHECK_MESSAGE(plan.failureReason.find(phase.reason) != std::string::npos,
                                phase.phase << ": '" << plan.failureReason << "'");
        }
}

BOOST_AUTO_TEST_CASE(every_setting_declares_a_range)
{
    // Each declared parameter tells a user (and OMPL's tools) the values it takes.
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(0.1, 0.0, 0.0));
    AsvCase c(flow, 0.5, {9, 3}, {0.7, 0.6}, {8.3, 2.4}, 0.05);
    FlowGraphVehicle vehicle;
    vehicle.kind = VehicleKind::Asv;
    vehicle.asvSpeed = 0.5;
    const std::vector<std::shared_ptr<ob::Planner>> planners{
        c.planner, std::make_shared<HierarchicalRRT>(c.si, flow, nullptr, vehicle),
        std::make_shared<TimeExpandedDijkstra>(c.si, flow, nullptr, 0.5)};
    for (const auto &planner : planners)
    {
        BOOST_TEST_REQUIRE(!planner->params().getParams().empty());
        for (const auto &[name, param] : planner->params().getParams())
            BOOST_TEST(!param->getRangeSuggestion().empty(), planner->getName() << " parameter " << name);
    }
}

BOOST_AUTO_TEST_CASE(a_goal_downstream_of_its_own_regions_lines_is_fed_from_the_regions_around_it)
{
    // A uniform current of 0.495 m/s towards the south-west, faster than the 0.3 m/s vessel: a point is reachable
    // only inside a +-37 degree cone downstream of where the vessel is. The goal sits in the north-east corner of its
    // region, so every line of that region lies outside the cone (downstream or across); the lines of the region
    // north-east of it do not.
    const Eigen::Vector2d w(-0.35, -0.35), start(8.5, 2.8), goal(4.9, 1.9);
    const double speed = 0.3, tolerance = 0.02;
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
    AsvCase c(flow, speed, {9, 3}, start, goal, tolerance);
    c.planner->params().setParam("cells", "9,3");
    c.planner->params().setParam("headings", "36");
    BOOST_REQUIRE_EQUAL(c.solve(), ob::PlannerStatus::EXACT_SOLUTION);
    const FlowGraph &graph = *c.planner->graph();
    const int goalRegion = graph.regionAt(goal.x(), goal.y());
    int feeders = 0;
    for (const auto &edge : graph.edges())
        if (edge.to == graph.goalNode())
        {
            const auto &regions = graph.nodes()[static_cast<std::size_t>(edge.from)].regions;
            BOOST_CHECK(std::count(regions.begin(), regions.end(), goalRegion) == 0);
            ++feeders;
        }
    BOOST_CHECK_GT(feeders, 0);
    // In a uniform current the reachable set after T is the disc of radius V T round start + w T: the optimum is the
    // first T at which it touches the goal disc.
    auto touches = [&](double t) { return (goal - start - w * t).norm() <= speed * t + tolerance; };
    double lo = 0.0, hi = 0.0;
    while (!touches(hi))
        hi += 1e-3;
    lo = hi - 1e-3;
    for (int i = 0; i < 60; ++i)
        (touches(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    const Plan &plan = c.planner->plan();
    BOOST_TEST_MESSAGE("goal fed by " << feeders << " lines; T_sigma " << plan.duration() << ", optimum " << hi);
    BOOST_CHECK_GE(plan.duration(), hi - 1e-6);
    BOOST_CHECK_LE(plan.duration(), 1.03 * hi);
    checkConsistent(plan, *flow, speed, Eigen::Vector3d(goal.x(), goal.y(), 0.0), tolerance);
}
