// The closed-loop simulation against theory: in uniform currents the dead-reckoning error is exact, so the measured
// depth-averaged current must be the truth's and an open-loop flight must end where the plan ends plus the current
// error times the duration; in the forecast itself the simulator's own RK4 vehicle must stay on the planner's
// trajectory; bad truth files are refused with one line.
#define BOOST_TEST_MODULE test_closed_loop
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <sstream>
#include "ReliabilityTestSupport.hpp"
#include "ompl_glider/app/ClosedLoop.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/io/SlocumMission.hpp"
#include "ompl_glider/steer/Flight.hpp"

namespace og = ompl::glider;
using namespace reliability;

namespace
{
    /** A Slocum mission 22 km east off Sydney in a uniform eastward forecast current; the truth (if any) differs. */
    std::string uniformMission(const std::string &truth, const std::string &extra = "")
    {
        std::ostringstream y;
        y << "name: uniform_closed_loop\n"
          << "vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
          << "flow: {type: uniform, velocity: [0.3, 0.0, 0.0]}\n"
          << (truth.empty() ? "" : "truth: " + truth + "\n") << "origin: {lon: 151.9, lat: -34.0}\n"
          << "bounds: {lon: [151.75, 152.05], lat: [-34.12, -33.88], z: [50, 650]}\n"
          << "start: {lon: 151.78, lat: -34.0, z: 50}\n"
          << "goal: {lon: 152.02, lat: -34.0, z: 50, tolerance_m: 1500}\n"
          << "objective: energy\n"
          << "planner: {name: TrimFMT, time_limit_s: 60, seed: 1, params: {max_batches: 1}}\n"
          << extra;
        return y.str();
    }

    og::Scenario load(const std::string &text)
    {
        return og::loadScenarioFromString(text, "test", "");
    }

    /** The plan's position at time t (linear between its trajectory samples). */
    Eigen::Vector3d planAt(const og::Plan &plan, double t)
    {
        const auto &path = plan.trajectory;
        for (std::size_t i = 1; i < path.size(); ++i)
            if (path[i].t >= t)
            {
                const double f = (t - path[i - 1].t) / std::max(path[i].t - path[i - 1].t, 1e-12);
                return path[i - 1].p + f * (path[i].p - path[i - 1].p);
            }
        return path.back().p;
    }
    /** A 3 x 3 x 2 truth file of 1 deg cells from (lon0, lat0), 6-hourly, with the same (u, v) everywhere. */
    std::string writeTruth(const fs::path &dir, const std::string &name, double lon0, double lat0, int times,
                           const std::string &u, const std::string &v)
    {
        std::ostringstream c;
        c << "netcdf " << name << " {\ndimensions: time = " << times << "; depth = 2; lat = 3; lon = 3;\n"
          << "variables:\n double time(time); time:units = \"hours since 2024-01-01 00:00:00\";\n"
          << " double depth(depth); depth:units = \"m\"; depth:positive = \"down\";\n"
          << " double lat(lat); lat:units = \"degrees_north\";\n double lon(lon); lon:units = \"degrees_east\";\n"
          << " float water_u(time, depth, lat, lon); water_u:units = \"m/s\";\n"
          << " float water_v(time, depth, lat, lon); water_v:units = \"m/s\";\ndata:\n time = ";
        for (int t = 0; t < times; ++t)
            c << (t ? ", " : "") << 6 * t;
        c << ";\n depth = 0, 1000;\n lat = " << lat0 << ", " << lat0 + 1 << ", " << lat0 + 2 << ";\n lon = " << lon0
          << ", " << lon0 + 1 << ", " << lon0 + 2 << ";\n";
        for (const auto &[variable, value] : {std::make_pair("water_u", u), std::make_pair("water_v", v)})
        {
            c << " " << variable << " = ";
            for (int i = 0; i < times * 18; ++i)
                c << (i ? ", " : "") << value;
            c << ";\n";
        }
        c << "}\n";
        writeFile(dir / (name + ".cdl"), c.str());
        const std::string command =
            "ncgen -o '" + (dir / (name + ".nc")).string() + "' '" + (dir / (name + ".cdl")).string() + "'";
        BOOST_REQUIRE_EQUAL(std::system(command.c_str()), 0);
        return (dir / (name + ".nc")).string();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(one_surfacing_measures_the_truths_current_and_the_closed_loop_arrives)
{
    const Eigen::Vector2d truth(0.3, 0.1);
    const og::Scenario scenario = load(uniformMission("{type: uniform, velocity: [0.3, 0.1, 0.0]}"));
    for (const og::FollowMode follow : {og::FollowMode::Exports, og::FollowMode::Trims})
    {
        BOOST_TEST_CONTEXT((follow == og::FollowMode::Exports ? "exports" : "trims"))
        {
            og::SimulateOptions options;
            options.follow = follow;
            options.replanTimeLimit = 5.0;
            const og::SimulationResult r = og::simulateScenario(scenario, options);
            BOOST_REQUIRE(!r.surfacings.empty());
            // Dead reckoning integrates the same water velocity as the truth, so its error is the current error.
            BOOST_CHECK_LT((r.surfacings.front().dac - truth).norm(), 0.02);
            BOOST_CHECK_LT((r.surfacings.front().dacForecast - Eigen::Vector2d(0.3, 0.0)).norm(), 1e-9);
            BOOST_CHECK_MESSAGE(r.arrived, "ended " << og::toString(r.end) << " " << r.miss << " m from the goal");
            BOOST_CHECK_LE(r.miss, scenario.goal.tolerance + 1.0);
        }
    }
}

// A replan aims at the inner half of the goal circle until the fix is within one surfacing interval's glide of the
// circle, and then at the whole circle; it starts on the bearing from the fix to the goal. Against a head current the
// glider makes good less than its top speed through the water, so no dive can carry it across the last interval's
// band: some replan starts in it whatever plans the replans find.
BOOST_AUTO_TEST_CASE(a_replan_aims_at_the_inner_half_until_the_circle_is_one_interval_away)
{
    std::string text = uniformMission("");
    const std::string eastward = "velocity: [0.3, 0.0, 0.0]", start = "start: {lon: 151.78,";
    text.replace(text.find(eastward), eastward.size(), "velocity: [-0.1, 0.0, 0.0]");
    text.replace(text.find(start), start.size(), "start: {lon: 151.96,");
    const og::Scenario scenario = load(text);
    og::SimulateOptions options;
    options.replanTimeLimit = 5.0;
    options.surfaceEvery = 1800.0;
    const og::SimulationResult r = og::simulateScenario(scenario, options);
    BOOST_REQUIRE_MESSAGE(r.arrived, "ended " << og::toString(r.end));
    const double interval = 1800.0 * scenario.gliderModel().maxHorizontalSpeed();
    int far = 0, near = 0;
    for (const og::SurfacingRecord &s : r.surfacings)
    {
        if (!s.plan)
            continue;
        // The replan starts where the vehicle is after its time at the surface.
        const nlohmann::json &env = s.result.at("environment");
        const Eigen::Vector2d from(env.at("start").at("x").get<double>(), env.at("start").at("y").get<double>());
        const Eigen::Vector2d towards = scenario.goal.position.head<2>() - from;
        const bool within = towards.norm() - scenario.goal.tolerance <= interval;
        (within ? near : far) += 1;
        BOOST_TEST(env.at("goal").at("tolerance_m").get<double>() ==
                       (within ? scenario.goal.tolerance : 0.5 * scenario.goal.tolerance),
                   "replan " << towards.norm() << " m from the goal");
        BOOST_TEST(env.at("start").at("heading_rad").get<double>() == std::atan2(towards.y(), towards.x()),
                   boost::test_tools::tolerance(1e-9));
    }
    BOOST_TEST_MESSAGE(far << " replans aimed at the inner half, " << near << " at the whole circle");
    BOOST_TEST(far > 0);
    BOOST_TEST(near > 0);
}

BOOST_AUTO_TEST_CASE(open_loop_misses_by_the_current_error_times_the_duration)
{
    const Eigen::Vector2d error(0.0, 0.1);
    const og::Scenario scenario = load(uniformMission("{type: uniform, velocity: [0.3, 0.1, 0.0]}"));
    og::SimulateOptions options;
    options.openLoop = true;
    options.follow = og::FollowMode::Trims;
    const og::SimulationResult r = og::simulateScenario(scenario, options);
    const og::Plan &plan = r.firstPlan;
    BOOST_REQUIRE(plan.solved);
    BOOST_CHECK_EQUAL(r.replans, 0);
    BOOST_CHECK(r.end == og::FlightEnd::Exhausted);
    // In uniform currents the flown end is the planned end shifted by the current error over the plan's duration.
    const Eigen::Vector2d predicted = plan.trajectory.back().p.head<2>() + error * plan.duration();
    BOOST_CHECK_LT((r.track.back().p.head<2>() - predicted).norm(), 1.0);
    BOOST_CHECK_CLOSE(r.miss, (predicted - scenario.goal.position.head<2>()).norm(), 0.1);
    BOOST_CHECK_GT(r.miss, scenario.goal.tolerance);
}

BOOST_AUTO_TEST_CASE(the_simulators_integrator_stays_on_the_planners_trajectory_in_the_forecast)
{
    // The default mission's forecast varies in space and time; flown open loop in it, the trims land where the
    // planner's adaptive integration put them.
    og::Scenario scenario = og::loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/default.yaml");
    og::SimulateOptions options;
    options.openLoop = true;
    options.follow = og::FollowMode::Trims;
    options.solve.timeLimit = 5.0;
    const og::SimulationResult r = og::simulateScenario(scenario, options);
    BOOST_REQUIRE(r.firstPlan.solved);
    double worst = 0.0;
    for (const og::FlightPoint &f : r.track)
        worst = std::max(worst, (f.p - planAt(r.firstPlan, f.t)).norm());
    BOOST_TEST_MESSAGE("worst distance from the plan " << worst << " m over " << r.track.size() << " points");
    BOOST_CHECK_LT(worst, 1.0);
    BOOST_CHECK_GT(r.track.back().t - r.track.front().t, 0.9 * r.firstPlan.duration());
}

BOOST_AUTO_TEST_CASE(exported_files_read_back_as_the_runs_the_vehicle_flies)
{
    // degreesFromSlocum is the inverse of the exporter's DDDMM.MMMM.
    BOOST_CHECK_CLOSE(og::degreesFromSlocum(-3314.6378), -(33.0 + 14.6378 / 60.0), 1e-12);
    BOOST_CHECK_CLOSE(og::degreesFromSlocum(15229.0635), 152.0 + 29.0635 / 60.0, 1e-12);
    const og::Scenario scenario = load(uniformMission(""));
    const og::SimulationResult r = og::simulateScenario(scenario, og::SimulateOptions{});
    BOOST_REQUIRE(!r.firstMissionFiles.empty());
    const auto runs = og::readSlocumRuns(r.firstMissionFiles, *scenario.geo);
    std::size_t waypoints = 0;
    for (const auto &run : runs)
    {
        waypoints += run.waypoints.size();
        BOOST_CHECK_GE(run.waypointDistance, 10.0);
        BOOST_CHECK_LT(run.yo.divePitch, 0.0);
        BOOST_CHECK_GT(run.yo.climbPitch, 0.0);
    }
    BOOST_CHECK_EQUAL(waypoints, r.firstPlan.waypoints.size() - 1);
    // With a perfect forecast and an onboard estimate equal to it, the aim points are the plan's waypoints.
    const auto aims = og::aimPoints(r.firstPlan, *scenario.flow, Eigen::Vector2d(0.3, 0.0));
    for (std::size_t i = 0; i < aims.size(); ++i)
        BOOST_CHECK_LT((aims[i] - r.firstPlan.waypoints[i].state.position.head<2>()).norm(), 1e-6);
}

BOOST_AUTO_TEST_CASE(bad_truth_files_are_refused_with_one_line)
{
    const fs::path dir = scratch("closed_loop_bad_truth");
    auto cdl = [&](const std::string &name, double lon0, double lat0, int times, const std::string &value)
    { return writeTruth(dir, name, lon0, lat0, times, value, value); };
    const std::string scenario = std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/default.yaml";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {cdl("elsewhere", -76.0, 34.0, 3, "0.1"), "does not cover the start"},
        {cdl("nan", 151.0, -35.0, 3, "NaNf"), "land or fill"},
        {cdl("short", 151.0, -35.0, 3, "0.1"), "shorter than the mission"}};
    for (const auto &[file, expected] : cases)
    {
        BOOST_TEST_CONTEXT(file)
        {
            const RunResult r = runCli({"simulate", scenario, "--truth", file, "--time-limit", "2", "--no-plots",
                                        "--no-page", "--quiet", "--out", (dir / "out").string()},
                                       dir);
            BOOST_CHECK_EQUAL(r.exitCode, 1);
            BOOST_CHECK_MESSAGE(r.err.find(expected) != std::string::npos, r.err);
            BOOST_CHECK_EQUAL(std::count(r.err.begin(), r.err.end(), '\n'), 1);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_glider_carried_out_of_the_planning_bounds_flies_on_and_is_replanned_from_there)
{
    // The forecast has no current north, the truth 0.15 m/s: between fixes the glider drifts over a kilometre
    // north, out of bounds 1.1 km either side of the route, but still well inside the truth.
    const fs::path dir = scratch("closed_loop_out_of_bounds");
    const std::string truth = writeTruth(dir, "north", 151.0, -35.0, 12, "0.3", "0.15");
    const std::string forecast = writeTruth(dir, "east", 151.0, -35.0, 12, "0.3", "0.0");
    std::string text = uniformMission("{type: netcdf, path: " + truth + "}");
    for (const auto &[from, to] :
         {std::make_pair(std::string("lat: [-34.12, -33.88]"), std::string("lat: [-34.01, -33.99]")),
          std::make_pair(std::string("{type: uniform, velocity: [0.3, 0.0, 0.0]}"),
                         "{type: netcdf, path: " + forecast + "}")})
        text.replace(text.find(from), from.size(), to);
    const og::Scenario scenario = load(text);
    og::SimulateOptions options;
    options.replanTimeLimit = 5.0;
    const og::SimulationResult r = og::simulateScenario(scenario, options);
    const double north = scenario.environment->upper().y();
    bool outside = false;
    for (const og::SurfacingRecord &s : r.surfacings)
        outside = outside || s.fix.y() > north;
    BOOST_CHECK_MESSAGE(outside, "no fix outside the planning bounds");
    BOOST_CHECK_MESSAGE(r.arrived, "ended " << og::toString(r.end) << " " << r.miss << " m from the goal");
}

BOOST_AUTO_TEST_CASE(with_assimilation_each_ensemble_member_is_corrected_by_its_own_innovations)
{
    // Three members 0.05 m/s apart north, all short of the truth's 0.1 m/s. A dive corrects member k by its own
    // error, 0.8 of it at the dive (noise ratio 0.25) fading to about 0.6 across the route (L = 30 km), so the
    // members close up on the truth: one plan's replays in them end at most 0.4 x 0.1 m/s x T apart, against
    // 0.1 m/s x T if one shared innovation corrected them all alike (or none did).
    og::Scenario scenario = load(uniformMission("{type: uniform, velocity: [0.3, 0.1, 0.0]}"));
    og::ForecastEnsemble ensemble;
    for (const double v : {-0.05, 0.0, 0.05})
    {
        ensemble.members.push_back(og::makeAnalyticFlow("uniform", {{"velocity", {0.3, v, 0.0}}}));
        ensemble.sources.push_back("v " + std::to_string(v));
    }
    ensemble.mean = og::makeAnalyticFlow("uniform", {{"velocity", {0.3, 0.0, 0.0}}});
    scenario.ensemble = ensemble;
    og::SimulateOptions options;
    options.follow = og::FollowMode::Trims;
    options.replanTimeLimit = 5.0;
    options.assimilateDac = true;
    const og::SimulationResult r = og::simulateScenario(scenario, options);
    BOOST_REQUIRE(!r.surfacings.empty());
    const og::SurfacingRecord &first = r.surfacings.front();
    BOOST_REQUIRE_MESSAGE(first.result.contains("ensemble") && first.plan,
                          "the replan was not an ensemble plan: " << first.replanProblem);
    const nlohmann::json &members = first.result["ensemble"]["chosen"]["members"];
    BOOST_REQUIRE_EQUAL(members.size(), 3u);
    double south = 1e300, north = -1e300;
    for (const nlohmann::json &m : members)
    {
        const double y = m["track"].back()[2].get<double>();
        south = std::min(south, y);
        north = std::max(north, y);
    }
    const double uncorrected = 0.1 * first.plan->duration();
    BOOST_TEST_MESSAGE("members' ends " << north - south << " m apart; uncorrected " << uncorrected << " m");
    BOOST_CHECK_LT(north - south, 0.45 * uncorrected);
    BOOST_CHECK_GT(north - south, 0.1 * uncorrected);
    BOOST_CHECK_MESSAGE(r.arrived, "ended " << og::toString(r.end) << " " << r.miss << " m from the goal");
}
