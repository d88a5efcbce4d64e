// Trim-based FMT*: it solves, its plans are consistent, it is deterministic and thread-count independent, it honours
// the termination condition, and its reachability pruning never throws away a feasible shot.
#define BOOST_TEST_MODULE trim_fmt
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <random>
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/GliderSetup.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/steer/Sawtooth.hpp"
#include "ompl_glider/planners/TrimFMT.hpp"

using namespace ompl::glider;

namespace
{
    const double kDeg = M_PI / 180.0;

    /** A planning problem built the way solveScenario builds it, small enough for a unit test. */
    struct Problem
    {
        GliderModel model;
        EnergyModel energy;
        FlowFieldPtr flow;
        EnvironmentPtr env;
        ShooterSettings settings;
        GliderContext context;
        ompl::base::SpaceInformationPtr si;
        VehicleState start;
        VehicleState goal;
        std::shared_ptr<ompl::base::ProblemDefinition> pdef;

        Problem(FlowFieldPtr f, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, const VehicleState &s,
                const VehicleState &g, const EnergyCoefficients &coefficients, EnvironmentPtr e = nullptr)
            : energy(model, coefficients), flow(std::move(f)), env(std::move(e)), start(s), goal(g)
        {
            context = makeGliderContext(model, energy, flow, env, settings, 0.0, lower, upper);
            si = makeGeometricSpaceInformation(context);
            pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> startState(si);
            context.space->fromVehicleState(s, startState.get());
            pdef->addStartState(startState);
            pdef->setGoal(std::make_shared<GliderGoal>(si, g.position, 1.0, false, g.attitude));
            pdef->setOptimizationObjective(makeObjective(si, context, ObjectiveKind::Energy));
        }

        std::shared_ptr<TrimFMT> planner(const std::map<std::string, std::string> &params) const
        {
            auto p = std::make_shared<TrimFMT>(si, context.cache->shooterPtr(), context.cache->departureTime());
            p->setProblemDefinition(pdef);
            for (const auto &kv : params)
                BOOST_REQUIRE_MESSAGE(p->params().setParam(kv.first, kv.second), "parameter " << kv.first);
            p->setup();
            return p;
        }

        Plan plan(TrimFMT &planner, double seconds = 60.0) const
        {
            pdef->clearSolutionPaths();
            const auto status = planner.solve(ompl::base::timedPlannerTerminationCondition(seconds));
            Plan plan;
            if (!planner.solution())
                return plan;
            PlanBuilder builder(model, energy, flow, settings.integrator);
            plan = builder.build(planner.solution()->nodes, planner.solution()->legs, 0.0);
            plan.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
            plan.approximate = status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
            return plan;
        }

        PlanCheckReport check(const Plan &plan) const
        {
            PlanCheckTarget target{start.position, goal.position, 1.0, false};
            return checkPlan(plan, *flow, model, energy, target);
        }
    };

    VehicleState state(double x, double y, double z, double gamma, double heading, double ballast)
    {
        return {{x, y, z}, {gamma, heading, ballast}};
    }

    /** Thesis 4.3.4 on a coarser grid: still water, the xz-plane, 1 km, gamma = -0.2 rad and full ballast at both
        ends, hotel 0. */
    Problem sawtoothProblem()
    {
        EnergyCoefficients c;
        c.hotelW = 0.0;
        return Problem(makeAnalyticFlow("none", {}), {0, 0, 0}, {1000, 0, 60}, state(0, 0, 0, -0.2, 0, 2.0),
                       state(1000, 0, 0, -0.2, 0, 2.0), c);
    }

    const std::map<std::string, std::string> kSawtoothGrid{
        {"sampler", "grid"}, {"grid_spacing_m", "50,1,7.413"}, {"max_batches", "1"}};
}  // namespace

BOOST_AUTO_TEST_CASE(sawtooth_grid_plan_beats_every_grid_sawtooth)
{
    const Problem problem = sawtoothProblem();
    auto planner = problem.planner(kSawtoothGrid);
    const Plan plan = problem.plan(*planner);
    BOOST_REQUIRE(plan.solved);
    const PlanCheckReport report = problem.check(plan);
    BOOST_TEST(report.ok(), report.summary());

    PlanBuilder builder(problem.model, problem.energy, problem.flow);
    TrimShooter shooter(problem.model, problem.energy, problem.flow, nullptr, problem.settings);
    SawtoothBaseline baseline(shooter, builder, problem.start, problem.goal, 0.0);
    SawtoothTableSettings table;
    table.maxDepth = 60.0;
    table.grid = Eigen::Vector2d(50.0, 7.413);
    const auto best = cheapestSawtooth(baseline.table(table), true);
    BOOST_REQUIRE(best);
    // The grid's shallowest admissible inversion is 5 * 7.413 m at x = 500 m, one cycle.
    BOOST_TEST(best->cyclesPerKm == 1.0);
    BOOST_TEST(best->depth == 5 * 7.413, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(plan.energy.total() <= best->plan.energy.total() + 1e-9);
    BOOST_TEST(plan.energy.total() >= inversionLowerBound(problem.model, problem.energy.coefficients(), 1000.0));
    BOOST_TEST(plan.inversions() == 2);  // pump out once at the bottom, fill again at the goal
    BOOST_TEST(std::abs(plan.energy.total() - planner->solution()->cost) < 1e-9);
}

BOOST_AUTO_TEST_CASE(same_seed_same_plan_for_any_thread_count)
{
    EnergyCoefficients c;
    const Problem problem(
        makeAnalyticFlow("depth_decaying", {{"surface_velocity", {-0.2, 0.0}}, {"decay_depth", {100}}}), {0, -100, 0},
        {600, 100, 100}, state(50, 0, 5, -0.2, 0, 2.0), state(550, 0, 5, 0.2, 0, 0.0), c);
    // A batch limit fixes the work, so that no run is cut short by the clock.
    std::map<std::string, std::string> params{
        {"sampler", "random"}, {"num_positions", "60"}, {"seed", "7"}, {"max_batches", "4"}};
    params["threads"] = "1";
    auto one = problem.planner(params);
    const Plan a = problem.plan(*one);
    params["threads"] = "2";
    auto two = problem.planner(params);
    const Plan b = problem.plan(*two);
    BOOST_REQUIRE(a.solved);
    BOOST_REQUIRE(b.solved);
    BOOST_TEST(problem.check(a).ok(), problem.check(a).summary());
    BOOST_REQUIRE_EQUAL(a.waypoints.size(), b.waypoints.size());
    for (std::size_t i = 0; i < a.waypoints.size(); ++i)
    {
        BOOST_TEST(a.waypoints[i].state.position == b.waypoints[i].state.position);
        BOOST_TEST(a.waypoints[i].state.attitude.glideAngle == b.waypoints[i].state.attitude.glideAngle);
        BOOST_TEST(a.waypoints[i].t == b.waypoints[i].t);
    }
    BOOST_TEST(a.energy.total() == b.energy.total());
    BOOST_TEST(one->statistics().get(PlanStat::Shots) == two->statistics().get(PlanStat::Shots));

    params["seed"] = "8";
    auto other = problem.planner(params);
    const Plan c8 = problem.plan(*other);
    BOOST_REQUIRE(c8.solved);
    BOOST_TEST(c8.waypoints[1].state.position != a.waypoints[1].state.position);
}

BOOST_AUTO_TEST_CASE(reach_bound_never_prunes_a_feasible_shot)
{
    // Targets on both sides of the bound, in still water and against a current: every target the bound prunes is
    // shot anyway, and none of them may be reachable.
    GliderModel model;
    EnergyModel energy(model);
    ShooterSettings settings;
    settings.maxDuration = 300.0;
    settings.maxGlideChange = 4 * M_PI;
    settings.maxHeadingChange = 4 * M_PI;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int prunedCount = 0;
    for (const auto &flow :
         {makeAnalyticFlow("none", {}),
          makeAnalyticFlow("depth_decaying", {{"surface_velocity", {-0.3, 0.1}}, {"decay_depth", {200}}}),
          makeAnalyticFlow("taylor_green", {})})
    {
        TrimShooter shooter(model, energy, flow, nullptr, settings);
        const double reach = shooter.reachBound();
        for (int i = 0; i < 150; ++i)
        {
            const Eigen::Vector3d from(0, 0, 100);
            // Directions within the glide cone so that angle limits do not hide what the bound does.
            const double horizontal = (0.7 + 0.8 * std::abs(unit(rng))) * reach;
            const double heading = M_PI * unit(rng);
            const double dz =
                horizontal * std::tan((10.0 + 20.0 * std::abs(unit(rng))) * kDeg) * (unit(rng) > 0 ? 1 : -1);
            const Eigen::Vector3d to =
                from + Eigen::Vector3d(horizontal * std::cos(heading), horizontal * std::sin(heading), dz);
            if ((to - from).norm() <= reach)
                continue;
            ++prunedCount;
            const double gamma = std::atan2(-dz, horizontal);
            const Shot shot = shooter.shoot(VehicleState{from, {gamma, heading, model.ballastFor(gamma)}}, to, 0.0);
            BOOST_TEST(!shot.feasible(),
                       "pruned target at " << (to - from).norm() << " m (bound " << reach << " m) is reachable");
        }
    }
    BOOST_TEST(prunedCount > 100);
}

BOOST_AUTO_TEST_CASE(termination_returns_best_so_far_flagged_approximate)
{
    const Problem problem = sawtoothProblem();
    const double grid = problem.plan(*problem.planner(kSawtoothGrid)).energy.total();
    // Without a batch limit the planner refines until the condition stops it. Conditions that stop after a number
    // of checks (one per sample, per position, per popped label and per shot): early, before the first search
    // reaches the goal; later, after it did, when later batches are refining.
    // One thread, so that the checks come in the same order every run and the early stop always lands between the
    // same two events.
    auto unlimited = kSawtoothGrid;
    unlimited.erase("max_batches");
    unlimited["threads"] = "1";
    for (const int limit : {525, 20000})
    {
        auto planner = problem.planner(unlimited);
        problem.pdef->clearSolutionPaths();
        int calls = 0;
        ompl::base::PlannerTerminationCondition ptc([&calls, limit] { return ++calls > limit; });
        const auto status = planner->solve(ptc);
        BOOST_TEST(planner->statistics().get(PlanStat::Interrupted) == 1.0);
        BOOST_REQUIRE(planner->solution());
        if (limit == 525)
        {
            BOOST_TEST(status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
            BOOST_TEST(!planner->solution()->exact);
            BOOST_TEST(problem.pdef->hasApproximateSolution());
        }
        else
        {
            BOOST_TEST(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
            BOOST_TEST(planner->solution()->exact);
            // Anytime: never worse than the first batch (the grid), never below the physical bound.
            BOOST_TEST(planner->solution()->cost <= grid + 1e-9);
            BOOST_TEST(planner->solution()->cost >=
                       inversionLowerBound(problem.model, problem.energy.coefficients(), 1000.0) - 1e-9);
        }
    }
}

BOOST_AUTO_TEST_CASE(parameters_are_declared_and_checked)
{
    const Problem problem = sawtoothProblem();
    TrimFMT planner(problem.si, problem.context.cache->shooterPtr(), problem.context.cache->departureTime());
    for (const char *name : {"sampler", "num_positions", "depth_levels", "grid_spacing_m", "max_edge_duration_s",
                             "batch_positions", "max_batches", "stall_batches", "improvement_tolerance", "threads",
                             "shot_method", "seed", "goal_samples", "shot_seeds"})
        BOOST_TEST(planner.params().hasParam(name), name);
    BOOST_TEST(planner.getSpecs().directed);
    BOOST_TEST(planner.getSpecs().optimizingPaths);
    BOOST_TEST(planner.params().setParam("grid_spacing_m", "10,0,7.413"));
    BOOST_TEST(planner.getGridSpacing() == "10,0,7.4130000000000003");
    BOOST_TEST(!planner.params().setParam("sampler", "halton"));
    BOOST_TEST(!planner.params().setParam("grid_spacing_m", "10,7"));
    BOOST_TEST(!planner.params().setParam("shot_method", "guess"));
    BOOST_TEST(planner.params().setParam("shot_method", "lookup"));
    BOOST_TEST(planner.getShotMethod() == "lookup");
}
