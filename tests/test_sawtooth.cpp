// Regular sawtooth baselines (thesis 4.3.4) against hand-computed energies, the physical lower bound, and the
// 4.3.4 property on a grid: trim-based FMT* costs no more than the best sawtooth on the same grid, and random
// sampling comes closer to the lower bound than the grid allows.
#define BOOST_TEST_MODULE sawtooth
#include <boost/test/unit_test.hpp>

#include <cmath>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/steer/Sawtooth.hpp"

using namespace ompl::glider;

namespace
{
    const double kDeg = M_PI / 180.0;

    struct Baselines
    {
        GliderModel model;
        EnergyCoefficients coefficients;
        EnergyModel energy;
        FlowFieldPtr flow;
        ShooterSettings settings;
        TrimShooter shooter;
        PlanBuilder builder;
        VehicleState start{{0, 0, 0}, {-0.2, 0, 2.0}};
        VehicleState goal{{1000, 0, 0}, {-0.2, 0, 2.0}};
        SawtoothBaseline baseline;

        explicit Baselines(double hotel = 0.0)
            : coefficients(withHotel(hotel)),
              energy(model, coefficients),
              flow(makeAnalyticFlow("none", {})),
              shooter(model, energy, flow, nullptr, settings),
              builder(model, energy, flow),
              baseline(shooter, builder, start, goal, 0.0)
        {
        }

        static EnergyCoefficients withHotel(double hotel)
        {
            EnergyCoefficients c;
            c.hotelW = hotel;
            return c;
        }
    };

    /** The 4.3.4 scenario as bundled, with the sampler swapped for a quicker test. */
    Scenario scenario434(const std::string &params, double depth)
    {
        const std::string text = R"(
name: t434
vehicle: {type: glider, energy: {eta_pump: 1.0, eta_mass: 1.0, eta_heading: 1.0, hotel_w: 0.0}}
flow: {type: none}
bounds: {x: [0, 1000], y: [0, 0], z: [0, )" +
                                 std::to_string(depth) + R"(]}
start: {x: 0, y: 0, z: 0, glide_angle_deg: -11.459155902616466, heading_deg: 0, ballast: full}
goal: {x: 1000, y: 0, z: 0, tolerance_m: 1.0, glide_angle_deg: -11.459155902616466, heading_deg: 0, ballast: full}
planner: {name: TrimFMT, time_limit_s: 120, seed: 3, params: )" +
                                 params + "}\n";
        return loadScenarioFromString(text, "t434.yaml", ".");
    }
}  // namespace

BOOST_AUTO_TEST_CASE(one_cycle_sawtooth_matches_the_hand_computed_energy)
{
    // Issue 4's hand-built sawtooth: dive at -4.24 deg to 37.065 m at x = 500 m, pump out there, climb at +4.24 deg.
    Baselines b;
    const SawtoothResult r = b.baseline.make(1.0, 37.065);
    BOOST_REQUIRE(r.feasible);
    BOOST_TEST(r.plan.energy.buoyancy == 2.0 * 9.81 * 37.065, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.plan.energy.buoyancy == 727.2153, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(r.plan.energy.movingMass == 0.41053, boost::test_tools::tolerance(1e-4));
    BOOST_TEST(r.plan.energy.hotel == 0.0);
    BOOST_TEST(r.plan.segments.size() == 2u);
    BOOST_TEST(r.plan.segments[0].trim.glideAngle == -std::atan(37.065 / 500.0), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.plan.segments[1].trim.glideAngle == std::atan(37.065 / 500.0), boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.plan.inversions() == 2);

    const PlanCheckReport check =
        checkPlan(r.plan, *b.flow, b.model, b.energy, PlanCheckTarget{b.start.position, b.goal.position, 1.0, false});
    BOOST_TEST(check.ok(), check.summary());
}

BOOST_AUTO_TEST_CASE(pumping_scales_with_frequency_times_depth)
{
    Baselines b;
    for (int f = 1; f <= 5; ++f)
    {
        const double depth = 40.0 / f + 5.0;
        const SawtoothResult r = b.baseline.make(f, depth);
        BOOST_REQUIRE_MESSAGE(r.feasible, r.reason);
        BOOST_TEST(r.plan.energy.buoyancy == f * 2.0 * 9.81 * depth, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(r.plan.segments.size() == static_cast<std::size_t>(2 * f));
        BOOST_TEST(r.plan.inversions() == 2 * f);
    }
}

BOOST_AUTO_TEST_CASE(shallowest_depth_and_lower_bound_follow_the_glide_angle_limit)
{
    Baselines b;
    const double gammaMin = b.model.glideAngleMin();
    BOOST_TEST(gammaMin / kDeg == 3.7395, boost::test_tools::tolerance(1e-4));
    for (int f = 1; f <= 5; ++f)
        BOOST_TEST(b.baseline.shallowestDepth(f) == 500.0 / f * std::tan(gammaMin),
                   boost::test_tools::tolerance(1e-12));
    const double bound = inversionLowerBound(b.model, b.coefficients, 1000.0);
    BOOST_TEST(bound == 641.18, boost::test_tools::tolerance(2e-5));
    // Every frequency at its shallowest depth pumps exactly the bound; deeper costs more.
    for (int f = 1; f <= 5; ++f)
    {
        const SawtoothResult r = b.baseline.make(f, b.baseline.shallowestDepth(f) * (1 + 1e-9));
        BOOST_REQUIRE_MESSAGE(r.feasible, r.reason);
        BOOST_TEST(r.plan.energy.buoyancy == bound, boost::test_tools::tolerance(1e-6));
    }
    BOOST_TEST(!b.baseline.make(1, 0.9 * b.baseline.shallowestDepth(1)).feasible);
}

BOOST_AUTO_TEST_CASE(steep_inversions_turn_through_an_admissible_attitude)
{
    // 4 cycles at 38 m: +-16.9 deg legs, a 33.8 deg inversion, more than the 30 deg change limit in one step.
    Baselines b;
    const SawtoothResult r = b.baseline.make(4.0, 38.0);
    BOOST_REQUIRE_MESSAGE(r.feasible, r.reason);
    const double limit = b.settings.maxGlideChange;
    for (std::size_t i = 0; i < r.plan.segments.size(); ++i)
    {
        BOOST_TEST(std::abs(r.plan.segments[i].trim.glideAngle - r.plan.waypoints[i].state.attitude.glideAngle) <=
                   limit + 1e-12);
        BOOST_TEST(std::abs(r.plan.segments[i].trim.glideAngle - r.plan.waypoints[i + 1].state.attitude.glideAngle) <=
                   limit + 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(table_lists_regular_and_grid_sawtooths)
{
    Baselines b;
    SawtoothTableSettings settings;
    settings.maxDepth = 60.0;
    settings.grid = Eigen::Vector2d(10.0, 7.413);
    const auto table = b.baseline.table(settings);
    const auto best = cheapestSawtooth(table, false);
    const auto bestOnGrid = cheapestSawtooth(table, true);
    BOOST_REQUIRE(best);
    BOOST_REQUIRE(bestOnGrid);
    BOOST_TEST(bestOnGrid->depth == 37.065, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(bestOnGrid->cyclesPerKm == 1.0);
    BOOST_TEST(bestOnGrid->plan.energy.total() == 727.2153 + 0.41053, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(best->plan.energy.total() < bestOnGrid->plan.energy.total());
    // 3 cycles/km turn every 166.7 m: not on a 10 m grid.
    for (const auto &row : table)
        BOOST_TEST(!(row.onGrid && row.cyclesPerKm == 3.0));
    BOOST_TEST(formatSawtoothTable(table).find("727.6258") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(grid_plan_costs_no_more_than_the_best_grid_sawtooth)
{
    // The bundled 4.3.4 setup on 20 m columns (the thesis: 10 m) and the thesis's 7.413 m depth steps.
    const Scenario s = scenario434("{sampler: grid, grid_spacing_m: [20, 0, 7.413], max_batches: 1}", 45.0);
    BOOST_REQUIRE(hasSawtoothBaselines(s));
    const Plan plan = solveScenario(s);
    BOOST_REQUIRE(plan.solved);
    const auto table = sawtoothBaselines(s);
    const auto bestOnGrid = cheapestSawtooth(table, true);
    BOOST_REQUIRE(bestOnGrid);
    BOOST_TEST(plan.energy.total() <= bestOnGrid->plan.energy.total() + 1e-9);
    const double bound = inversionLowerBound(s.gliderModel(), s.energy, 1000.0);
    BOOST_TEST(plan.energy.total() >= bound);
    const PlanCheckReport check = checkPlan(plan, *s.flow, s.gliderModel(), s.energyModel(),
                                            PlanCheckTarget{s.start.position, s.goal.position, 1.0, false});
    BOOST_TEST(check.ok(), check.summary());
}

BOOST_AUTO_TEST_CASE(random_sampling_gets_below_the_grid_towards_the_bound)
{
    // Off the grid the inversion can sit shallower than 37.065 m, down to the 32.68 m the glide limit allows.
    const Scenario s = scenario434("{sampler: random, num_positions: 1200, max_batches: 1}", 40.0);
    const Plan plan = solveScenario(s);
    BOOST_REQUIRE(plan.solved);
    const double bound = inversionLowerBound(s.gliderModel(), s.energy, 1000.0);
    BOOST_TEST(plan.energy.total() >= bound);
    BOOST_TEST(plan.energy.total() < 727.2153 + 0.41053, "random plan " << plan.energy.total() << " J");
}
