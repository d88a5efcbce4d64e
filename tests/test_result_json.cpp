#define BOOST_TEST_MODULE test_result_json
#include <GeographicLib/LocalCartesian.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
using nlohmann::json;

namespace
{
    // (u, v, w) = (0.3, -0.1, 0) until tEnd; beyond it the "forecast" ends.
    class WindowedUniformFlow : public FlowField
    {
    public:
        explicit WindowedUniformFlow(double tEnd) : tEnd_(tEnd) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &, double t) const override
        {
            if (t > tEnd_)
                throw OutOfDomainError("t beyond forecast");
            return {0.3, -0.1, 0.0};
        }
        bool isTimeVarying() const override { return true; }
        double maxSpeed() const override { return 0.4; }
        std::string typeName() const override { return "windowed_uniform"; }

    private:
        double tEnd_;
    };

    Plan gliderPlan()
    {
        Plan plan;
        plan.solved = true;
        plan.planner = "TrimFMT";
        plan.objective = ObjectiveKind::Energy;
        plan.departureTime = 100.0;
        const double gamma = 0.35;
        plan.waypoints = {{100.0, {{0.0, 0.0, 5.0}, {-gamma, 0.1, 0.5}}},
                          {700.0, {{300.0, 40.0, 150.0}, {gamma, 0.2, 0.0}}},
                          {1300.0, {{610.0, 70.0, 4.0}, {gamma, 0.2, 0.0}}}};
        plan.segments = {{100.0, 600.0, {0.0, 0.0, 5.0}, {300.0, 40.0, 150.0}, {-gamma, 0.12, 0.5}},
                         {700.0, 600.0, {300.0, 40.0, 150.0}, {610.0, 70.0, 4.0}, {gamma, 0.21, 0.0}}};
        for (int i = 0; i <= 12; ++i)
        {
            const double s = i / 12.0;
            plan.trajectory.push_back({100.0 + 1200.0 * s, {610.0 * s, 70.0 * s, 5.0 + 145.0 * std::sin(M_PI * s)}});
        }
        plan.energy.buoyancy = 123.456789;
        plan.energy.movingMass = 1.0 / 3.0;
        plan.energy.heading = 0.1;
        plan.energy.hotel = 1200.0;
        plan.stats = {{PlanStat::SolveTime, 1.25}, {PlanStat::Samples, 500}, {PlanStat::Shots, 12345}};
        return plan;
    }

    Scenario geographicScenario(double flowEnd)
    {
        Scenario scenario;
        scenario.name = "round_trip";
        scenario.path = "/tmp/round_trip.yaml";
        scenario.sourceJson = R"({"name": "round_trip", "vehicle": {"type": "glider"}})";
        scenario.geo = GeoFrame(151.5, -33.9);
        auto env = std::make_shared<Environment>(Eigen::Vector3d(-100, -100, 0), Eigen::Vector3d(700, 200, 200));
        IslandSpec island;
        island.center = {400, 150};
        island.semiAxes = {30, 20};
        env->addIsland(island);
        env->addZone({{200, -50}, 25});
        scenario.environment = env;
        scenario.flow = std::make_shared<WindowedUniformFlow>(flowEnd);
        scenario.start.position = {0, 0, 5};
        scenario.goal.position = {610, 70, 4};
        scenario.goal.tolerance = 10;
        return scenario;
    }

    void checkSamePlan(const Plan &a, const Plan &b)
    {
        BOOST_CHECK_EQUAL(a.solved, b.solved);
        BOOST_CHECK_EQUAL(a.approximate, b.approximate);
        BOOST_CHECK_EQUAL(a.planner, b.planner);
        BOOST_CHECK(a.objective == b.objective);
        BOOST_CHECK(a.vehicle == b.vehicle);
        BOOST_CHECK_EQUAL(a.failureReason, b.failureReason);
        BOOST_CHECK_EQUAL(a.departureTime, b.departureTime);
        BOOST_CHECK_EQUAL(a.energy.buoyancy, b.energy.buoyancy);
        BOOST_CHECK_EQUAL(a.energy.movingMass, b.energy.movingMass);
        BOOST_CHECK_EQUAL(a.energy.heading, b.energy.heading);
        BOOST_CHECK_EQUAL(a.energy.hotel, b.energy.hotel);
        BOOST_CHECK(a.stats == b.stats);
        BOOST_REQUIRE_EQUAL(a.waypoints.size(), b.waypoints.size());
        for (std::size_t i = 0; i < a.waypoints.size(); ++i)
        {
            BOOST_CHECK_EQUAL(a.waypoints[i].t, b.waypoints[i].t);
            BOOST_CHECK(a.waypoints[i].state.position == b.waypoints[i].state.position);
            BOOST_CHECK_EQUAL(a.waypoints[i].state.attitude.glideAngle, b.waypoints[i].state.attitude.glideAngle);
            BOOST_CHECK_EQUAL(a.waypoints[i].state.attitude.heading, b.waypoints[i].state.attitude.heading);
            BOOST_CHECK_EQUAL(a.waypoints[i].state.attitude.ballast, b.waypoints[i].state.attitude.ballast);
        }
        BOOST_REQUIRE_EQUAL(a.segments.size(), b.segments.size());
        for (std::size_t i = 0; i < a.segments.size(); ++i)
        {
            BOOST_CHECK_EQUAL(a.segments[i].startTime, b.segments[i].startTime);
            BOOST_CHECK_EQUAL(a.segments[i].duration, b.segments[i].duration);
            BOOST_CHECK(a.segments[i].from == b.segments[i].from);
            BOOST_CHECK(a.segments[i].to == b.segments[i].to);
            BOOST_CHECK_EQUAL(a.segments[i].trim.glideAngle, b.segments[i].trim.glideAngle);
            BOOST_CHECK_EQUAL(a.segments[i].trim.heading, b.segments[i].trim.heading);
            BOOST_CHECK_EQUAL(a.segments[i].trim.ballast, b.segments[i].trim.ballast);
        }
        BOOST_REQUIRE_EQUAL(a.trajectory.size(), b.trajectory.size());
        for (std::size_t i = 0; i < a.trajectory.size(); ++i)
        {
            BOOST_CHECK_EQUAL(a.trajectory[i].t, b.trajectory[i].t);
            BOOST_CHECK(a.trajectory[i].p == b.trajectory[i].p);
        }
        BOOST_REQUIRE_EQUAL(a.discrete.has_value(), b.discrete.has_value());
        if (a.discrete)
        {
            BOOST_CHECK(a.discrete->nodes == b.discrete->nodes);
            BOOST_CHECK(a.discrete->scheduleS == b.discrete->scheduleS);
            BOOST_CHECK_EQUAL(a.discrete->travelTimeS, b.discrete->travelTimeS);
        }
    }

    std::string tempDir(const std::string &name)
    {
        auto dir = std::filesystem::temp_directory_path() / ("ompl_glider_test_result_json_" + name);
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir.string();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(glider_plan_round_trips_exactly_through_text)
{
    const Plan plan = gliderPlan();
    const Scenario scenario = geographicScenario(1e9);
    const json parsed = json::parse(planToJson(plan, &scenario).dump(2));
    checkSamePlan(plan, planFromJson(parsed));
}

BOOST_AUTO_TEST_CASE(pinned_fields_have_their_names_and_values)
{
    const Plan plan = gliderPlan();
    const json j = planToJson(plan, nullptr);
    for (const char *key : {"solved", "planner", "objective", "energy_J", "energy_breakdown_J", "duration_s",
                            "departure_time_s", "stats", "waypoints", "segments", "trajectory", "vehicle",
                            "approximate", "failure_reason", "inversions", "distance_m"})
        BOOST_CHECK_MESSAGE(j.contains(key), key);
    BOOST_CHECK_CLOSE(j["energy_J"].get<double>(), 123.456789 + 1.0 / 3.0 + 0.1 + 1200.0, 1e-12);
    for (const char *key : {"buoyancy", "moving_mass", "heading", "hotel"})
        BOOST_CHECK_MESSAGE(j["energy_breakdown_J"].contains(key), key);
    BOOST_CHECK_EQUAL(j["duration_s"].get<double>(), 1200.0);
    BOOST_CHECK_EQUAL(j["stats"]["shots"].get<double>(), 12345.0);
    for (const char *key : {"t", "x", "y", "z", "glide_angle_rad", "heading_rad", "ballast_kg"})
        BOOST_CHECK_MESSAGE(j["waypoints"][0].contains(key), key);
    BOOST_CHECK(!j["waypoints"][0].contains("lon"));
    for (const char *key : {"start_time_s", "duration_s", "from", "to", "glide_angle_rad", "heading_rad", "ballast_kg"})
        BOOST_CHECK_MESSAGE(j["segments"][1].contains(key), key);
    BOOST_CHECK(j["trajectory"][3].is_array() && j["trajectory"][3].size() == 4);
    // Ballast 0.5 at the start, 0.5 on segment 0, then 0: one inversion.
    BOOST_CHECK_EQUAL(j["inversions"].get<int>(), 1);
    BOOST_CHECK(!j.contains("discrete"));
    BOOST_CHECK(!j.contains("origin"));
}

BOOST_AUTO_TEST_CASE(an_ensemble_search_records_every_member_of_both_plans)
{
    const Plan plan = gliderPlan();
    ResultExtras extras;
    EnsembleReport report;
    report.sources = {"e.nc[realization=0]", "e.nc[realization=1]", "e.nc[realization=2]"};
    report.planning = {0, 1};
    report.heldOut = {2};
    report.candidates = 2;
    report.predictedArrival = 1.0;
    auto candidate = [](std::vector<bool> arrived)
    {
        EnsembleCandidate c;
        c.basis = {0, 1};
        c.solved = true;
        c.energy = 5.0;
        c.duration = 60.0;
        for (bool a : arrived)
        {
            MemberReplay r;
            r.arrived = a;
            r.goalDistance = a ? 10.0 : 900.0;
            for (int i = 0; i <= 500; ++i)
                r.track.push_back({static_cast<double>(i), Eigen::Vector3d(i, 0.0, 50.0)});
            c.members.push_back(r);
        }
        return c;
    };
    report.chosen = candidate({true, false, true});
    report.meanPlan = candidate({false, false, false});
    report.meanPlan.members[1].goalDistance = std::nan("");  // left the member's window
    extras.ensemble = report;
    const json j = planToJson(plan, nullptr, extras);
    const json &e = j.at("ensemble");
    BOOST_TEST(e["members"].size() == 3u);
    BOOST_TEST(e["members"][2]["role"].get<std::string>() == "held_out");
    BOOST_TEST(e["predicted_arrival"].get<double>() == 1.0);
    BOOST_TEST(e["chosen"]["arrived_planning"].get<int>() == 1);
    BOOST_TEST(e["chosen"]["arrived_held_out"].get<int>() == 1);
    BOOST_TEST(e["mean_plan"]["members"][1]["miss_m"].is_null());
    const json &track = e["chosen"]["members"][0]["track"];
    // At most 200 points of a member's 501, the last one kept.
    BOOST_TEST(track.size() <= 201u);
    BOOST_TEST(track.back()[0].get<double>() == 500.0);
}

BOOST_AUTO_TEST_CASE(asv_segments_carry_only_a_heading_and_discrete_round_trips)
{
    Plan plan = gliderPlan();
    plan.vehicle = VehicleKind::Asv;
    plan.objective = ObjectiveKind::Time;
    plan.planner = "PFTDSP";
    for (auto &s : plan.segments)
        s.trim.glideAngle = s.trim.ballast = 0.0;
    for (auto &w : plan.waypoints)
        w.state.attitude.glideAngle = w.state.attitude.ballast = 0.0;
    plan.discrete = DiscreteSchedule{{"s0", "s7", "s9"}, {100.0, 650.0, 1290.0}, 1190.0};
    const json j = json::parse(planToJson(plan, nullptr).dump());
    BOOST_CHECK(j["segments"][0].contains("heading_rad"));
    BOOST_CHECK(!j["segments"][0].contains("glide_angle_rad"));
    BOOST_CHECK(!j["segments"][0].contains("ballast_kg"));
    BOOST_CHECK_EQUAL(j["discrete"]["travel_time_s"].get<double>(), 1190.0);
    BOOST_CHECK_EQUAL(j["inversions"].get<int>(), 0);
    checkSamePlan(plan, planFromJson(j));
}

BOOST_AUTO_TEST_CASE(geographic_points_carry_lon_lat_of_the_origin_frame)
{
    const Plan plan = gliderPlan();
    const Scenario scenario = geographicScenario(1e9);
    const json j = planToJson(plan, &scenario);
    BOOST_CHECK_EQUAL(j["origin"]["lon"].get<double>(), 151.5);
    BOOST_CHECK_EQUAL(j["origin"]["lat"].get<double>(), -33.9);
    // Oracle: GeographicLib's own local frame at the same origin, on the WGS84 ellipsoid surface.
    const GeographicLib::LocalCartesian frame(-33.9, 151.5, 0.0);
    for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
    {
        double x, y, z;
        frame.Forward(j["waypoints"][i]["lat"].get<double>(), j["waypoints"][i]["lon"].get<double>(), 0.0, x, y, z);
        BOOST_CHECK_SMALL(x - plan.waypoints[i].state.position.x(), 0.01);
        BOOST_CHECK_SMALL(y - plan.waypoints[i].state.position.y(), 0.01);
    }
    BOOST_REQUIRE_EQUAL(j["trajectory_lonlat"].size(), plan.trajectory.size());
    double x, y, z;
    frame.Forward(j["trajectory_lonlat"][12][1].get<double>(), j["trajectory_lonlat"][12][0].get<double>(), 0.0, x, y,
                  z);
    BOOST_CHECK_SMALL(x - 610.0, 0.01);
    BOOST_CHECK_SMALL(y - 70.0, 0.01);
    BOOST_CHECK_EQUAL(j["scenario"]["name"], "round_trip");
    BOOST_CHECK_EQUAL(j["scenario"]["source"]["vehicle"]["type"], "glider");
    BOOST_CHECK_EQUAL(j["environment"]["islands"][0]["semi_axes"][0].get<double>(), 30.0);
    BOOST_CHECK_EQUAL(j["environment"]["zones"][0]["radius_m"].get<double>(), 25.0);
    BOOST_CHECK_EQUAL(j["environment"]["goal"]["tolerance_m"].get<double>(), 10.0);
}

BOOST_AUTO_TEST_CASE(non_finite_numbers_are_refused_by_name)
{
    Plan plan = gliderPlan();
    plan.segments[1].to.y() = std::nan("");
    try
    {
        planToJson(plan, nullptr);
        BOOST_FAIL("expected an exception");
    }
    catch (const std::invalid_argument &e)
    {
        BOOST_CHECK(std::string(e.what()).find("segments[1].to") != std::string::npos);
    }
    plan = gliderPlan();
    plan.stats.set(PlanStat::SolveTime, std::numeric_limits<double>::infinity());
    BOOST_CHECK_THROW(planToJson(plan, nullptr), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(missing_or_mistyped_fields_are_input_errors_naming_the_key)
{
    json j = planToJson(gliderPlan(), nullptr);
    j["segments"][0].erase("duration_s");
    try
    {
        planFromJson(j);
        BOOST_FAIL("expected an InputError");
    }
    catch (const InputError &e)
    {
        BOOST_CHECK(std::string(e.what()).find("'duration_s'") != std::string::npos);
    }
    j = planToJson(gliderPlan(), nullptr);
    j["waypoints"][1]["x"] = "east";
    BOOST_CHECK_THROW(planFromJson(j), InputError);
    j = planToJson(gliderPlan(), nullptr);
    j["trajectory"][2] = json::array({1.0, 2.0});
    BOOST_CHECK_THROW(planFromJson(j), InputError);
}

BOOST_AUTO_TEST_CASE(written_files_load_back_with_origin_and_flow_samples)
{
    const std::string dir = tempDir("write");
    const Plan plan = gliderPlan();
    // The forecast ends half way through the plan: later samples must be null, not invented.
    const Scenario scenario = geographicScenario(700.0);
    writeResultJson(plan, scenario, dir + "/result.json");
    const ResultFile loaded = loadResultJson(dir + "/result.json");
    checkSamePlan(plan, loaded.plan);
    BOOST_REQUIRE(loaded.origin.has_value());
    BOOST_CHECK_EQUAL(loaded.origin->first, 151.5);
    BOOST_CHECK_EQUAL(loaded.scenarioName, "round_trip");

    std::ifstream in(dir + "/flow_samples.json");
    BOOST_REQUIRE(in.good());
    const json samples = json::parse(in);
    const auto &xs = samples["x_m"];
    const auto &ys = samples["y_m"];
    BOOST_CHECK_EQUAL(xs.front().get<double>(), -100.0);
    BOOST_CHECK_EQUAL(xs.back().get<double>(), 700.0);
    BOOST_CHECK_EQUAL(ys.back().get<double>(), 200.0);
    const auto &times = samples["times_s"];
    BOOST_REQUIRE_GE(times.size(), 2u);
    BOOST_CHECK_EQUAL(times.front().get<double>(), 100.0);
    BOOST_CHECK_EQUAL(times.back().get<double>(), 1300.0);
    BOOST_CHECK_EQUAL(samples["u_ms"][0][3][4].get<double>(), 0.3);
    BOOST_CHECK_EQUAL(samples["v_ms"][0][3][4].get<double>(), -0.1);
    BOOST_CHECK(samples["u_ms"][times.size() - 1][3][4].is_null());
    BOOST_CHECK(samples["land"][0][0].get<bool>() == false);
    // Along-track current at the first section column: (0.3, -0.1) projected on the track direction.
    const Eigen::Vector2d dir0 = Eigen::Vector2d(610.0, 70.0).normalized();
    BOOST_CHECK_CLOSE(samples["section"]["along_track_ms"][0][0].get<double>(), 0.3 * dir0.x() - 0.1 * dir0.y(), 1e-9);
    std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(unreadable_files_are_input_errors_naming_the_file)
{
    const std::string dir = tempDir("bad");
    BOOST_CHECK_THROW(loadResultJson(dir + "/missing.json"), InputError);
    std::ofstream(dir + "/garbage.json") << "{ not json";
    try
    {
        loadResultJson(dir + "/garbage.json");
        BOOST_FAIL("expected an InputError");
    }
    catch (const InputError &e)
    {
        BOOST_CHECK(std::string(e.what()).find("garbage.json") != std::string::npos);
    }
    std::ofstream(dir + "/partial.json") << R"({"solved": true, "planner": "X"})";
    try
    {
        loadResultJson(dir + "/partial.json");
        BOOST_FAIL("expected an InputError");
    }
    catch (const InputError &e)
    {
        const std::string what = e.what();
        BOOST_CHECK(what.find("partial.json") != std::string::npos);
        BOOST_CHECK(what.find("'objective'") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(glider_segments_record_pitch_and_energy_from_the_model)
{
    Plan plan = gliderPlan();
    const double gamma = 0.35;
    plan.waypoints[0].state.attitude = {-gamma, 0.1, 2.0};
    plan.waypoints[1].state.attitude = {gamma, 0.2, 0.0};
    plan.waypoints[2].state.attitude = {gamma, 0.2, 0.0};
    plan.segments[0].trim = {-gamma, 0.12, 2.0};
    plan.segments[1].trim = {gamma, 0.21, 0.0};
    Scenario scenario = geographicScenario(1e9);
    const json j = planToJson(plan, &scenario);
    // Oracle: appendix A's angle of attack with table A.1, theta = gamma + alpha.
    auto alpha = [](double g)
    {
        const double KL = 306.0, KD = 20.0, KD0 = 5.0, KL0 = 0.0, cot = 1.0 / std::tan(g);
        return KL / (2 * KD) * std::tan(g) * (-1 + std::sqrt(1 - 4 * KD / (KL * KL) * cot * (KD0 * cot + KL0)));
    };
    BOOST_CHECK_CLOSE(j["segments"][0]["pitch_rad"].get<double>(), -gamma + alpha(-gamma), 1e-9);
    BOOST_CHECK_CLOSE(j["segments"][1]["pitch_rad"].get<double>(), gamma + alpha(gamma), 1e-9);
    // Hotel alone (1 W by default) is 600 J per segment, so each segment costs at least that; the waypoints carry
    // the running sum.
    BOOST_CHECK_GE(j["segments"][0]["energy_J"].get<double>(), 600.0);
    BOOST_CHECK_EQUAL(j["waypoints"][0]["energy_J"].get<double>(), 0.0);
    BOOST_CHECK_CLOSE(j["waypoints"][2]["energy_J"].get<double>(),
                      j["segments"][0]["energy_J"].get<double>() + j["segments"][1]["energy_J"].get<double>(), 1e-12);
    // Pumping 2 kg out at 150 m happens where segment 0's full-tank trim meets waypoint 1's empty tank.
    BOOST_CHECK_GE(j["segments"][0]["energy_J"].get<double>() + j["segments"][1]["energy_J"].get<double>(),
                   1200.0 + 9.81 * 150.0 * 2.0 * 0.999);
}

BOOST_AUTO_TEST_CASE(stats_keys_are_the_plan_stat_table_and_unknown_ones_are_refused)
{
    std::set<std::string> names;
    for (const PlanStatInfo &info : planStats())
    {
        BOOST_CHECK_MESSAGE(names.insert(info.name).second, "two statistics named " << info.name);
        BOOST_CHECK(planStatNamed(info.name) == info.stat);
    }
    BOOST_CHECK(!planStatNamed("best_cost"));

    json j = planToJson(gliderPlan(), nullptr);
    j["stats"]["best_cost"] = 1.0;
    try
    {
        planFromJson(j);
        BOOST_FAIL("expected an InputError");
    }
    catch (const InputError &e)
    {
        BOOST_CHECK(std::string(e.what()).find("'stats.best_cost'") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(docs_list_every_statistic_with_its_unit_and_meaning)
{
    // docs/result-json.md's table under "### stats" is the PlanStat table, row for row.
    std::ifstream doc(std::string(OMPL_GLIDER_SOURCE_DIR) + "/docs/result-json.md");
    BOOST_REQUIRE(doc);
    std::string line, listed;
    bool inSection = false;
    while (std::getline(doc, line))
    {
        if (line.rfind("#", 0) == 0)
            inSection = line == "### stats";
        else if (inSection && line.rfind("| `", 0) == 0)
            listed += line + "\n";
    }
    std::string expected;
    for (const PlanStatInfo &info : planStats())
        expected += std::string("| `") + info.name + "` | " + info.unit + " | " + info.description + " |\n";
    BOOST_CHECK_MESSAGE(listed == expected, "docs/result-json.md's stats table should read:\n" << expected);
}

BOOST_AUTO_TEST_CASE(plan_stats_hold_one_value_per_statistic_in_table_order)
{
    PlanStats stats{{PlanStat::Shots, 3.0}, {PlanStat::SolveTime, 1.5}, {PlanStat::Shots, 4.0}};
    BOOST_CHECK(stats.has(PlanStat::Shots) && !stats.has(PlanStat::Samples));
    BOOST_CHECK_EQUAL(stats.get(PlanStat::Shots), 4.0);
    BOOST_CHECK_EQUAL(stats.get(PlanStat::Samples, -1.0), -1.0);
    BOOST_CHECK_THROW(stats.get(PlanStat::Samples), std::out_of_range);
    const auto entries = stats.entries();
    BOOST_REQUIRE_EQUAL(entries.size(), 2u);
    BOOST_CHECK(entries[0].first == PlanStat::SolveTime && entries[1].first == PlanStat::Shots);

    PlanStats other{{PlanStat::Shots, 9.0}, {PlanStat::Samples, 7.0}};
    PlanStats kept = stats;
    kept.addMissing(other);
    BOOST_CHECK_EQUAL(kept.get(PlanStat::Shots), 4.0);
    BOOST_CHECK_EQUAL(kept.get(PlanStat::Samples), 7.0);
    PlanStats updated = stats;
    updated.update(other);
    BOOST_CHECK_EQUAL(updated.get(PlanStat::Shots), 9.0);
    BOOST_CHECK(updated != kept);
    updated.erase(PlanStat::Shots);
    kept.erase(PlanStat::Shots);
    BOOST_CHECK(updated == kept);
    kept.clear();
    BOOST_CHECK(kept.empty());
}
