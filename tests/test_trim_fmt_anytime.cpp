// Issue 14: TrimFMT plans in still water and weak currents with no planner parameters, improves with its batches
// and never gets worse, and never claims less energy than the physical bounds: the 4.3.4 pumping bound
// (L/2) tan(gamma_min) eta g m_b over the distance the goal ball leaves, and its own reported lower bound.
#define BOOST_TEST_MODULE trim_fmt_anytime
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/steer/PlanCheck.hpp"
#include "ompl_glider/steer/Sawtooth.hpp"

using namespace ompl::glider;

namespace
{
    /** The still-water 4.3.4 problem (1 km in the xz-plane, hotel 0) with the random sampler and \a params. */
    Scenario sawtooth(const std::string &params)
    {
        const std::string text = R"(
name: t434
vehicle: {type: glider, energy: {eta_pump: 1.0, eta_mass: 1.0, eta_heading: 1.0, hotel_w: 0.0}}
flow: {type: none}
bounds: {x: [0, 1000], y: [0, 0], z: [0, 150]}
start: {x: 0, y: 0, z: 0, glide_angle_deg: -11.459155902616466, heading_deg: 0, ballast: full}
goal: {x: 1000, y: 0, z: 0, tolerance_m: 1.0, glide_angle_deg: -11.459155902616466, heading_deg: 0, ballast: full}
planner: {name: TrimFMT, time_limit_s: 300, seed: 1, params: {sampler: random)" +
                                 params + "}}\n";
        return loadScenarioFromString(text, "t434.yaml", ".");
    }

    /** The default mission's geometry (bundled bathymetry, bounds, start, goal) in a given flow, no planner params. */
    Scenario defaultGeometry(const std::string &flow, double seconds)
    {
        const std::string data = std::string(OMPL_GLIDER_SOURCE_DIR) + "/data/";
        const std::string text = "name: default_geometry\nvehicle: {type: glider}\nflow: " + flow +
                                 "\norigin: {lon: 152.25, lat: -33.63}\n"
                                 "bounds: {lon: [151.8, 152.8], lat: [-34.3, -32.95], z: [50, 650]}\n"
                                 "environment: {seabed: {type: netcdf, path: " +
                                 data +
                                 "eac_bathymetry.nc}, seabed_clearance_m: 10}\n"
                                 "start: {lon: 152.5, lat: -33.23, z: 50}\n"
                                 "goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}\n"
                                 "objective: energy\n"
                                 "planner: {name: TrimFMT, time_limit_s: " +
                                 std::to_string(seconds) + ", seed: 1}\n";
        return loadScenarioFromString(text, "default_geometry.yaml", ".");
    }

    void requireConsistent(const Plan &plan, const Scenario &scenario)
    {
        BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
        const PlanCheckReport check = checkScenarioPlan(plan, scenario);
        BOOST_TEST(check.ok(), check.summary());
        // Never below the bound the planner itself reports, which holds for every plan by construction.
        BOOST_TEST(plan.energy.total() >= plan.stats.get(PlanStat::EnergyLowerBound) - 1e-9);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(more_batches_never_cost_more_and_stay_above_the_physical_bound)
{
    // Batch counts instead of seconds, so that the comparison does not depend on the machine's load.
    double previous = std::numeric_limits<double>::infinity();
    for (const int batches : {1, 4, 16})
    {
        const Scenario s = sawtooth(", max_batches: " + std::to_string(batches) + ", stall_batches: 0");
        const Plan plan = solveScenario(s);
        requireConsistent(plan, s);
        // The 1 m goal ball lets the last metre of depth be a pump-free dive, which advances up to 1 m / tan(gamma_min)
        // (and the ball's radius) without the climb that (L/2) tan(gamma_min) counts.
        const double unpaired = 1.0 + 1.0 / std::tan(s.gliderModel().glideAngleMin());
        const double bound = inversionLowerBound(s.gliderModel(), s.energy, 1000.0 - unpaired);
        BOOST_TEST(plan.energy.total() >= bound);
        BOOST_TEST(plan.energy.total() <= previous + 1e-9, batches << " batches: " << plan.energy.total() << " J");
        previous = plan.energy.total();
    }
    // Sixteen batches already beat every sawtooth on the thesis's grid (727.6258 J, docs/thesis-reproduction.md).
    BOOST_TEST(previous < 727.6258);
}

BOOST_AUTO_TEST_CASE(the_reported_bound_is_the_pumping_bound_in_still_water)
{
    // Hotel 0: the bound is the pump the flattest glide forces, less what the 1 m goal tolerance saves.
    const Scenario s = sawtooth(", max_batches: 1");
    const Plan plan = solveScenario(s);
    requireConsistent(plan, s);
    const double unpaired = 1.0 + 1.0 / std::tan(s.gliderModel().glideAngleMin());
    const double physical = inversionLowerBound(s.gliderModel(), s.energy, 1000.0 - unpaired);
    BOOST_TEST(plan.stats.get(PlanStat::EnergyLowerBound) <= physical);
    BOOST_TEST(plan.stats.get(PlanStat::EnergyLowerBound) > 0.98 * physical);
}

BOOST_AUTO_TEST_CASE(default_geometry_in_still_water_and_weak_currents)
{
    // The default mission's 100 km with no planner parameters: in still water, and in a 0.1 m/s current with,
    // across and against the route (which runs towards compass 207.6 deg). The budgets are short; the first batch
    // alone must plan.
    const double route = (90.0 - 207.6) * M_PI / 180.0;
    std::vector<std::string> flows{"{type: none}"};
    for (const double turn : {0.0, 0.5 * M_PI, M_PI})
    {
        const double u = 0.1 * std::cos(route + turn), v = 0.1 * std::sin(route + turn);
        flows.push_back("{type: uniform, velocity: [" + std::to_string(u) + ", " + std::to_string(v) + ", 0]}");
    }
    for (const std::string &flow : flows)
        BOOST_TEST_CONTEXT(flow)
        {
            const Scenario s = defaultGeometry(flow, 25.0);
            requireConsistent(solveScenario(s), s);
        }
}

BOOST_AUTO_TEST_CASE(thesis_scenarios_plan_with_no_parameters_for_several_seeds)
{
    // The cheap thesis cases (1 km domains), with the planner's derived settings, seeds 1 to 5 (4.3.4 refines until
    // its limit, so it gets a shorter one: its first plan comes within a second).
    for (const char *file :
         {"thesis_4_3_4_sawtooth.yaml", "thesis_4_4_1_opposing_current.yaml", "thesis_4_4_3_source_sink_island.yaml"})
        for (int seed = 1; seed <= 5; ++seed)
            BOOST_TEST_CONTEXT(file << ", seed " << seed)
            {
                Scenario s = loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/" + file);
                s.planner.params.clear();
                s.planner.seed = static_cast<unsigned long>(seed);
                SolveOptions options;
                options.timeLimit = std::string(file) == "thesis_4_3_4_sawtooth.yaml" ? 4.0 : 10.0;
                const Plan plan = solveScenario(s, options);
                requireConsistent(plan, s);
                if (std::string(file) == "thesis_4_3_4_sawtooth.yaml")
                {
                    // The physical pumping bound of reaching the goal ball by a climb (see the first case).
                    const double unpaired = 1.0 + 1.0 / std::tan(s.gliderModel().glideAngleMin());
                    BOOST_TEST(plan.energy.total() >=
                               inversionLowerBound(s.gliderModel(), s.energy, 1000.0 - unpaired));
                }
            }
}
