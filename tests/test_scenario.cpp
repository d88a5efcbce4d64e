// Scenario loader: good scenarios build what they say, and every bad input is one line naming the file, the line and
// the key (table-driven, issue 10's list).
#define BOOST_TEST_MODULE Scenario
#include <boost/test/unit_test.hpp>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Mission.hpp"
#include "ompl_glider/app/ScenarioSummary.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
using Eigen::Vector3d;
namespace tt = boost::test_tools;

namespace
{
    const double deg = 0.017453292519943295;

    // Line numbers matter: the bad-input table below names them.
    const std::string base = R"(name: test
vehicle:
  type: glider
  energy: {eta_pump: 1, hotel_w: 2}
flow:
  type: uniform
  velocity: [0.1, 0, 0]
bounds:
  x: [0, 1000]
  y: [-200, 200]
  z: [0, 200]
environment:
  seabed: {type: flat, depth: 180}
  islands:
    - {center: [500, 0], semi_axes: [100, 50]}
  zones:
    - {center: [800, 150], radius: 30}
start: {x: 50, y: 0, z: 5}
goal: {x: 950, y: 0, z: 5, tolerance_m: 10}
planner: {name: TrimFMT, time_limit_s: 10, seed: 3}
objective: energy
)";

    /** base with some lines (1-based) replaced by text (which may hold several lines, or none). */
    std::string withLines(const std::map<int, std::string> &replacements)
    {
        std::istringstream in(base);
        std::string out, l;
        for (int n = 1; std::getline(in, l); ++n)
        {
            const auto it = replacements.find(n);
            if (it == replacements.end())
                out += l + "\n";
            else if (!it->second.empty())
                out += it->second + "\n";
        }
        return out;
    }

    std::string withLine(int line, const std::string &text)
    {
        return withLines({{line, text}});
    }

    Scenario load(const std::string &text, const ScenarioLoadOptions &options = {})
    {
        return loadScenarioFromString(text, "bad.yaml", "", options);
    }

    std::string errorOf(const std::string &text, const ScenarioLoadOptions &options = {})
    {
        try
        {
            load(text, options);
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "(no error)";
    }

    std::filesystem::path tempDir()
    {
        auto dir = std::filesystem::temp_directory_path() / ("ompl_glider_test_scenario_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(base_scenario_builds_what_it_says)
{
    const Scenario s = load(base);
    BOOST_TEST(s.name == "test");
    BOOST_TEST((s.vehicle == VehicleKind::Glider));
    BOOST_TEST(s.energy.hotelW == 2.0);
    BOOST_TEST(s.energy.etaMass == 1.0);  // default
    BOOST_TEST(s.flow->typeName() == "uniform");
    BOOST_TEST(s.flow->velocity(Vector3d(1, 2, 3), 0).x() == 0.1);
    BOOST_TEST(s.environment->lower() == Vector3d(0, -200, 0));
    BOOST_TEST(s.environment->upper() == Vector3d(1000, 200, 200));
    BOOST_TEST((s.environment->seabed().type == SeabedType::Flat));
    BOOST_TEST(s.environment->seabedClearance() == 0.0);
    BOOST_TEST(s.environment->islands().size() == 1u);
    BOOST_TEST(s.environment->zones().size() == 1u);
    BOOST_TEST(s.start.position == Vector3d(50, 0, 5));
    // defaults: the thesis's -0.2 rad dive with a full tank, heading at the goal (east)
    BOOST_TEST(s.start.attitude.glideAngle == -0.2);
    BOOST_TEST(s.start.attitude.ballast == s.gliderParams.mbMax);
    BOOST_TEST(s.start.attitude.heading == 0.0);
    BOOST_TEST(s.goal.position == Vector3d(950, 0, 5));
    BOOST_TEST(s.goal.tolerance == 10.0);
    BOOST_TEST(!s.goal.attitude.has_value());
    BOOST_TEST(!s.goal.anyDepth);
    BOOST_TEST(s.planner.name == "TrimFMT");
    BOOST_TEST(s.planner.timeLimit == 10.0);
    BOOST_TEST(s.planner.seed == 3u);
    BOOST_TEST((s.objective == ObjectiveKind::Energy));
    BOOST_TEST(!s.geo.has_value());
    BOOST_TEST(s.benchmark.planners.empty());
    // thesis section 4.4: +-30 deg glide and +-45 deg heading changes; glide limits [eq. 4.7, 60 deg]
    BOOST_TEST(s.maxGlideChange == 30 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.maxHeadingChange == 45 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.glideAngleMin / deg == 3.7395, tt::tolerance(1e-4));
    BOOST_TEST(s.glideAngleMax / deg == 60.0, tt::tolerance(1e-12));
    // the source is recorded as typed JSON
    const auto json = nlohmann::json::parse(s.sourceJson);
    BOOST_TEST(json["bounds"]["x"][1].get<int>() == 1000);
    BOOST_TEST(json["objective"].get<std::string>() == "energy");
    // key lines for later checks
    BOOST_TEST(s.where("planner.name") == "bad.yaml:20: key 'planner.name': ");
    BOOST_TEST(s.where("planner.params.rewire") == "bad.yaml:20: key 'planner.params.rewire': ");
    BOOST_TEST(s.where("goal.tolerance_m") == "bad.yaml:19: key 'goal.tolerance_m': ");
}

BOOST_AUTO_TEST_CASE(every_key_is_read)
{
    const std::string text = R"(name: everything
description: a scenario that sets every key
vehicle:
  type: glider
  params: {KD0: 4.5, mbMax: 2.2}
  energy: {eta_pump: 0.8, eta_mass: 2, eta_heading: 3, hotel_w: 0.5}
  glide_angle_deg: [10, 45]
  max_glide_change_deg: 20
  max_heading_change_deg: 60
flow: {type: depth_decaying, surface_velocity: [-0.3, 0], decay_depth: 300}
bounds: {x: [0, 1000], y: [0, 0], z: [0, 400]}
environment:
  seabed: {type: dunes, depth: 250, amplitude: 125, count: 2}
  seabed_clearance_m: 5
  land_mask_spacing_m: 20
departure_time: 2026-01-15T06:00:00Z
departure_window_s: [0, 3600]
start: {x: 50, y: 0, z: 5, glide_angle_deg: -20, heading_deg: 0, ballast: full}
goal: {x: 950, y: 0, z: 5, tolerance_m: 25, any_depth: false, glide_angle_deg: 15, heading_deg: 10, ballast: empty}
planner:
  name: TrimFMT
  time_limit_s: 30
  seed: 42
  params: {samples: 2000, depth_samples: [50, 250], radius_multiplier: 1.1}
objective: time
benchmark: {planners: [TrimFMT, RRTstar], runs: 5, time_limit_s: 2.5, memory_limit_mb: 1024}
)";
    const Scenario s = load(text);
    BOOST_TEST(s.description == "a scenario that sets every key");
    BOOST_TEST(s.gliderParams.KD0 == 4.5);
    BOOST_TEST(s.gliderParams.mbMax == 2.2);
    BOOST_TEST(s.gliderParams.KD == 20.0);
    BOOST_TEST(s.energy.etaPump == 0.8);
    BOOST_TEST(s.energy.etaMass == 2.0);
    BOOST_TEST(s.energy.etaHeading == 3.0);
    BOOST_TEST(s.energy.hotelW == 0.5);
    BOOST_TEST(s.glideAngleMin == 10 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.glideAngleMax == 45 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.gliderModel().glideAngleMax() == 45 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.maxGlideChange == 20 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.maxHeadingChange == 60 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.environment->isDegenerate(1));
    BOOST_TEST((s.environment->seabed().type == SeabedType::Dunes));
    BOOST_TEST(s.environment->seabedDepth(250, 0) == 125.0, tt::tolerance(1e-12));
    BOOST_TEST(s.environment->seabedClearance() == 5.0);
    BOOST_TEST(s.environment->landMaskSpacing() == 20.0);
    BOOST_TEST(s.departureIso == "2026-01-15T06:00:00Z");
    BOOST_TEST(s.departureTime == 0.0);
    BOOST_TEST(s.departureWindow->first == 0.0);
    BOOST_TEST(s.departureWindow->second == 3600.0);
    BOOST_TEST(s.start.attitude.glideAngle == -20 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.start.attitude.ballast == 2.2);
    BOOST_TEST(s.goal.tolerance == 25.0);
    BOOST_TEST(s.goal.attitude->glideAngle == 15 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.goal.attitude->heading == 10 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.goal.attitude->ballast == 0.0);
    BOOST_TEST(s.planner.seed == 42u);
    BOOST_TEST(s.planner.params.at("samples") == "2000");
    BOOST_TEST(s.planner.params.at("depth_samples") == "50,250");
    BOOST_TEST(s.planner.params.at("radius_multiplier") == "1.1");
    BOOST_TEST((s.objective == ObjectiveKind::Time));
    BOOST_TEST((s.benchmark.planners == std::vector<std::string>{"TrimFMT", "RRTstar"}));
    BOOST_TEST(s.benchmark.runs == 5u);
    BOOST_TEST(s.benchmark.timeLimit == 2.5);
    BOOST_TEST(s.benchmark.memoryLimitMb == 1024.0);
    BOOST_TEST(s.energyModel().coefficients().etaHeading == 3.0);
    const std::string summary = summarizeScenario(s);
    BOOST_TEST(summary.find("depth_decaying") != std::string::npos);
    BOOST_TEST(summary.find("2 cosine dunes") != std::string::npos);
    BOOST_TEST(summary.find("(xz plane)") != std::string::npos);
    BOOST_TEST(summary.find("INVALID") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(json_loads_the_same_as_yaml)
{
    const std::string json = R"({"name": "j", "flow": {"type": "uniform", "velocity": [0.1, 0, 0]},
        "bounds": {"x": [0, 1000], "y": [-200, 200], "z": [0, 200]},
        "start": {"x": 50, "y": 0, "z": 5}, "goal": {"x": 950, "y": 0, "z": 5, "tolerance_m": 10}})";
    const Scenario s = load(json);
    BOOST_TEST(s.start.position == Vector3d(50, 0, 5));
    BOOST_TEST(s.goal.tolerance == 10.0);
    BOOST_TEST(s.environment->upper() == Vector3d(1000, 200, 200));
    const std::string bad = R"({"name": "j",
        "bounds": {"x": [0, 1000], "y": [-200, 200], "z": [0, 200]},
        "start": {"x": 50, "y": 0, "z": 5, "heading": 3},
        "goal": {"x": 950, "y": 0, "z": 5}})";
    BOOST_TEST(errorOf(bad) == "bad.yaml:3: key 'start.heading': unknown key (did you mean 'heading_deg'?)");
}

BOOST_AUTO_TEST_CASE(surface_vessel)
{
    const std::string text = R"(vehicle: {type: asv, speed_mps: 0.5}
flow: {type: vortex_sequence}
bounds: {x: [0, 9], y: [0, 3]}
start: {x: 0.5, y: 1.5, heading_deg: 90}
goal: {x: 8.5, y: 1.5, tolerance_m: 0.2}
objective: time
)";
    const Scenario s = load(text);
    BOOST_TEST((s.vehicle == VehicleKind::Asv));
    BOOST_TEST(s.asvSpeed == 0.5);
    BOOST_TEST(s.environment->isDegenerate(2));
    BOOST_TEST(s.start.position == Vector3d(0.5, 1.5, 0));
    BOOST_TEST(s.start.attitude.heading == 90 * deg, tt::tolerance(1e-12));
    BOOST_TEST(s.name == "bad");  // the file's stem when no name is given
    // no vehicle block: the glider defaults still hold
    const Scenario noVehicle = load(withLines({{2, ""}, {3, ""}, {4, ""}}));
    BOOST_TEST(noVehicle.glideAngleMin / deg == 3.7395, tt::tolerance(1e-4));
    BOOST_TEST(noVehicle.glideAngleMax / deg == 60.0, tt::tolerance(1e-12));
    BOOST_TEST(summarizeScenario(s).find("surface vessel at 0.50 m/s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_scenario_that_names_no_planner_gets_one_that_plans_it)
{
    // base names TrimFMT on line 20 and the energy objective on line 21.
    BOOST_TEST(load(withLine(20, "")).planner.name == "TrimFMT");
    BOOST_TEST(load(withLines({{20, ""}, {21, ""}})).planner.name == "TrimFMT");
    const Scenario time = load(withLines({{20, "planner: {time_limit_s: 5}"}, {21, "objective: time"}}));
    BOOST_TEST(time.planner.name == "PFTDSP");
    BOOST_TEST(time.planner.timeLimit == 5.0);
    BOOST_TEST(summarizeScenario(time).find(
                   "planner    PFTDSP (no planner.name: the default for this vehicle and objective)") !=
               std::string::npos);
    // A named planner is kept, even where it cannot plan the scenario: that is refused with its line later.
    BOOST_TEST(load(withLine(21, "objective: time")).planner.name == "TrimFMT");
    const Scenario vessel = load(R"(vehicle: {type: asv, speed_mps: 0.5}
flow: {type: uniform, velocity: [0.1, 0, 0]}
bounds: {x: [0, 100], y: [-10, 10]}
start: {x: 5, y: 0}
goal: {x: 95, y: 0, tolerance_m: 1}
)");
    BOOST_TEST(vessel.planner.name == "PFTDSP");
    BOOST_TEST(toString(makeMission(vessel).objective) == std::string("time"));
}

BOOST_AUTO_TEST_CASE(geographic_scenario_uses_a_local_cartesian_frame)
{
    const std::string text = R"(origin: {lon: 152.3, lat: -33.6}
flow: {type: uniform, velocity: [0, -0.5, 0]}
bounds: {lon: [151.9, 152.7], lat: [-34.2, -33.1], z: [0, 700]}
environment:
  islands:
    - polygon: [{lon: 152.2, lat: -33.5}, {lon: 152.25, lat: -33.5}, {lon: 152.25, lat: -33.45}]
  zones:
    - {center: {lon: 152.6, lat: -33.2}, radius: 2000}
start: {lon: 152.5, lat: -33.23, z: 50}
goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}
)";
    const Scenario s = load(text);
    BOOST_TEST_REQUIRE(s.geo.has_value());
    const GeographicLib::LocalCartesian oracle(-33.6, 152.3, 0.0);
    double x, y, z;
    oracle.Forward(-33.23, 152.5, 0.0, x, y, z);
    BOOST_TEST(std::abs(s.start.position.x() - x) < 1e-3);
    BOOST_TEST(std::abs(s.start.position.y() - y) < 1e-3);
    BOOST_TEST(s.start.position.z() == 50.0);
    oracle.Forward(-34.03, 152.0, 0.0, x, y, z);
    BOOST_TEST(std::abs(s.goal.position.x() - x) < 1e-3);
    BOOST_TEST(std::abs(s.goal.position.y() - y) < 1e-3);
    // the bounds hold every corner of the lon/lat rectangle
    for (double lon : {151.9, 152.7})
        for (double lat : {-34.2, -33.1})
        {
            oracle.Forward(lat, lon, 0.0, x, y, z);
            BOOST_TEST(s.environment->inBounds(Vector3d(x, y, 10)));
        }
    oracle.Forward(-33.2, 152.6, 0.0, x, y, z);
    BOOST_TEST(!s.environment->isValid(Vector3d(x + 100, y, 10)));
    // default heading: from the start towards the goal (south-west)
    const Eigen::Vector2d leg = (s.goal.position - s.start.position).head<2>();
    BOOST_TEST(s.start.attitude.heading == std::atan2(leg.y(), leg.x()), tt::tolerance(1e-12));
    BOOST_TEST(summarizeScenario(s).find("152.5000E 33.2300S") != std::string::npos);

    // without an origin the frame sits at the start
    const Scenario atStart = load(R"(bounds: {lon: [151.9, 152.7], lat: [-34.2, -33.1], z: [0, 700]}
start: {lon: 152.5, lat: -33.23, z: 50}
goal: {lon: 152.0, lat: -34.03, z: 50}
)");
    BOOST_TEST(atStart.geo->lon0() == 152.5);
    BOOST_TEST(atStart.geo->lat0() == -33.23);
    BOOST_TEST(atStart.start.position.head<2>().norm() < 1e-6);
}

BOOST_AUTO_TEST_CASE(files_resolve_relative_paths_and_name_themselves)
{
    const auto dir = tempDir();
    const auto path = (dir / "mission.yaml").string();
    std::ofstream(path) << withLine(6, "  type: lava");
    try
    {
        loadScenario(path);
        BOOST_FAIL("expected an error");
    }
    catch (const InputError &e)
    {
        BOOST_TEST(std::string(e.what()).rfind(path + ":6: key 'flow.type': unknown flow type 'lava'", 0) == 0);
    }
    std::ofstream(path) << base;
    const Scenario s = loadScenario(path);
    BOOST_TEST(s.path == path);
    BOOST_CHECK_THROW(loadScenario((dir / "missing.yaml").string()), InputError);
    std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(planner_name_hook)
{
    ScenarioLoadOptions options;
    options.checkPlannerName = [](const std::string &name)
    { return name == "TrimFMT" || name == "RRTstar" ? std::string() : "unknown planner '" + name + "'"; };
    BOOST_TEST(load(base, options).planner.name == "TrimFMT");
    BOOST_TEST(errorOf(withLine(20, "planner: {name: TrimFTM}"), options) ==
               "bad.yaml:20: key 'planner.name': unknown planner 'TrimFTM'");
    BOOST_TEST(errorOf(withLine(21, "benchmark:\n  planners: [RRTstar, Nope]"), options) ==
               "bad.yaml:22: key 'benchmark.planners[1]': unknown planner 'Nope'");
}

struct BadCase
{
    const char *what;
    std::string text;
    std::string expected;  // the message starts with this
};

BOOST_AUTO_TEST_CASE(bad_inputs_name_file_line_and_key)
{
    const std::vector<BadCase> cases{
        {"empty file", "", "bad.yaml:1: the file is empty"},
        {"only a comment", "# nothing\n", "bad.yaml:1: the file is empty"},
        {"broken syntax", withLine(9, "  x: [0, 1000"), "bad.yaml:10: syntax error"},
        {"bad indentation", withLine(10, "   y: [-200, 200]"), "bad.yaml:10: syntax error"},
        {"not a mapping", "- a\n- b\n", "bad.yaml:1: expected a mapping of scenario keys, got a list"},
        {"a scalar", "hello\n", "bad.yaml:1: expected a mapping of scenario keys, got 'hello'"},
        {"unknown top key", withLine(21, "objectiv: energy"),
         "bad.yaml:21: key 'objectiv': unknown key (did you mean 'objective'?)"},
        {"unknown nested key", withLine(19, "goal: {x: 950, y: 0, z: 5, tolerence_m: 10}"),
         "bad.yaml:19: key 'goal.tolerence_m': unknown key (did you mean 'tolerance_m'?)"},
        {"unknown glider parameter", withLine(4, "  params: {KD00: 5}"),
         "bad.yaml:4: key 'vehicle.params.KD00': unknown key (did you mean 'KD0'?)"},
        {"duplicate key", withLine(11, "  z: [0, 200]\n  x: [0, 10]"), "bad.yaml:12: key 'bounds.x': duplicate key"},
        {"wrong type: text for a list", withLine(9, "  x: abc"), "bad.yaml:9: key 'bounds.x': expected a list"},
        {"wrong type: list for a number", withLine(18, "start: {x: [1, 2], y: 0, z: 5}"),
         "bad.yaml:18: key 'start.x': expected a number, got a list"},
        {"wrong type: text for a number", withLine(18, "start: {x: fifty, y: 0, z: 5}"),
         "bad.yaml:18: key 'start.x': expected a number, got 'fifty'"},
        {"wrong type: mapping for a block", withLine(20, "planner: TrimFMT"),
         "bad.yaml:20: key 'planner': expected a mapping, got 'TrimFMT'"},
        {"wrong type: boolean", withLine(19, "goal: {x: 950, y: 0, z: 5, any_depth: maybe}"),
         "bad.yaml:19: key 'goal.any_depth': expected true or false"},
        {"wrong arity", withLine(7, "  velocity: [0.1, 0]"), "bad.yaml:7: key 'flow.velocity': expected 3 numbers"},
        {"NaN", withLine(18, "start: {x: .nan, y: 0, z: 5}"),
         "bad.yaml:18: key 'start.x': must be a finite number, got '.nan'"},
        {"infinity", withLine(11, "  z: [0, .inf]"), "bad.yaml:11: key 'bounds.z[1]': must be a finite number"},
        {"NaN in a flow parameter", withLine(7, "  velocity: [0.1, nan, 0]"),
         "bad.yaml:7: key 'flow.velocity[1]': must be a finite number"},
        {"inverted bounds", withLine(9, "  x: [1000, 0]"), "bad.yaml:9: key 'bounds.x': inverted range [1000, 0]"},
        {"empty bounds", withLine(10, "  y: []"), "bad.yaml:10: key 'bounds.y': empty range"},
        {"missing bounds axis", withLine(11, ""), "bad.yaml:8: key 'bounds.z': missing (required)"},
        {"no horizontal extent", withLines({{9, "  x: [5, 5]"}, {10, "  y: [0, 0]"}}),
         "bad.yaml:8: key 'bounds': x and y are both single values"},
        {"bounds above the surface", withLine(11, "  z: [-10, 200]"),
         "bad.yaml:11: key 'bounds.z': depths are positive down"},
        {"start outside the bounds", withLine(18, "start: {x: -50, y: 0, z: 5}"),
         "bad.yaml:18: key 'start': start (-50, 0, 5) is not valid: outside bounds: x = -50 m not in [0, 1000]"},
        {"goal outside the bounds", withLine(19, "goal: {x: 950, y: 0, z: 500}"),
         "bad.yaml:19: key 'goal': goal (950, 0, 500) is not valid: outside bounds: z = 500 m"},
        {"start inside an island", withLine(18, "start: {x: 500, y: 10, z: 5}"),
         "bad.yaml:18: key 'start': start (500, 10, 5) is not valid: inside island 0"},
        {"goal inside a zone", withLine(19, "goal: {x: 800, y: 140, z: 5}"),
         "bad.yaml:19: key 'goal': goal (800, 140, 5) is not valid: inside zone 0"},
        {"start under the seabed", withLine(18, "start: {x: 50, y: 0, z: 190}"),
         "bad.yaml:18: key 'start': start (50, 0, 190) is not valid: too close to the seabed"},
        {"a clearance deeper than the water",
         withLine(13,
                  "  seabed: {type: flat, depth: 180}\n  "
                  "seabed_clearance_m: 500"),
         "bad.yaml:19: key 'start': start (50, 0, 5) is not valid: too close to the seabed"},
        {"negative speed",
         "vehicle: {type: asv, speed_mps: -1}\nbounds: {x: [0, 9], y: [0, 3]}\n"
         "start: {x: 1, y: 1}\ngoal: {x: 8, y: 1}\n",
         "bad.yaml:1: key 'vehicle.speed_mps': must be positive, got -1"},
        {"speed for a glider", withLine(3, "  type: glider\n  speed_mps: 1"),
         "bad.yaml:4: key 'vehicle.speed_mps': applies to an asv only"},
        {"negative time limit", withLine(20, "planner: {name: TrimFMT, time_limit_s: -5}"),
         "bad.yaml:20: key 'planner.time_limit_s': must be positive, got -5"},
        {"zero benchmark time limit", withLine(21, "benchmark: {planners: [TrimFMT], time_limit_s: 0}"),
         "bad.yaml:21: key 'benchmark.time_limit_s': must be positive, got 0"},
        {"negative seed", withLine(20, "planner: {seed: -1}"), "bad.yaml:20: key 'planner.seed': must not be negative"},
        {"zero runs", withLine(21, "benchmark: {runs: 0}"), "bad.yaml:21: key 'benchmark.runs': must be between 1"},
        {"negative energy coefficient", withLine(4, "  energy: {eta_pump: -1}"),
         "bad.yaml:4: key 'vehicle.energy.eta_pump': must not be negative"},
        {"unknown flow type", withLine(6, "  type: lava"), "bad.yaml:6: key 'flow.type': unknown flow type 'lava'"},
        {"missing flow type", withLine(6, ""), "bad.yaml:5: key 'flow.type': missing (required)"},
        {"unknown flow parameter", withLine(7, "  velocity: [0.1, 0, 0]\n  speed: 3"),
         "bad.yaml:8: key 'flow.speed': unknown parameter for flow type 'uniform'"},
        {"missing flow parameter", withLine(7, ""), "bad.yaml:5: key 'flow.velocity': required for flow type"},
        {"unknown vehicle type", withLine(3, "  type: submarine"),
         "bad.yaml:3: key 'vehicle.type': unknown value 'submarine' (expected one of: glider, asv)"},
        {"unknown objective", withLine(21, "objective: fun"), "bad.yaml:21: key 'objective': unknown value 'fun'"},
        {"unknown seabed type", withLine(13, "  seabed: {type: lava}"),
         "bad.yaml:13: key 'environment.seabed.type': unknown value 'lava'"},
        {"impossible glider parameters", withLine(4, "  params: {mh: 20}"),
         "bad.yaml:4: key 'vehicle.params': need 0 < m - mh - mBar < mbMax"},
        {"glide limits below eq. 4.7", withLine(4, "  glide_angle_deg: [2, 40]"),
         "bad.yaml:4: key 'vehicle.glide_angle_deg': need 3.739"},
        {"start glide outside the limits", withLine(18, "start: {x: 50, y: 0, z: 5, glide_angle_deg: -2}"),
         "bad.yaml:18: key 'start.glide_angle_deg': no steady glide at -2 deg"},
        {"ballast against the glide", withLine(18, "start: {x: 50, y: 0, z: 5, glide_angle_deg: 20, ballast: full}"),
         "bad.yaml:18: key 'start.ballast': 'full' cannot climb"},
        {"bad ballast word", withLine(18, "start: {x: 50, y: 0, z: 5, ballast: half}"),
         "bad.yaml:18: key 'start.ballast': unknown value 'half'"},
        {"both x and lon", withLine(18, "start: {x: 50, lon: 152, y: 0, z: 5}"),
         "bad.yaml:18: key 'start': give either x, y (m) or lon, lat (deg), not both"},
        {"lon/lat without a frame", withLine(15, "    - {center: {lon: 152, lat: -33}, semi_axes: [100, 50]}"),
         "bad.yaml:15: key 'environment.islands[0].center': lon/lat needs a geographic scenario"},
        {"missing start", withLine(18, ""), "bad.yaml:1: key 'start': missing (required)"},
        {"bad island", withLine(15, "    - {center: [500, 0], semi_axes: [100, -5]}"),
         "bad.yaml:15: key 'environment.islands[0]': island semi-axes must be positive"},
        {"negative zone radius", withLine(17, "    - {center: [800, 150], radius: -3}"),
         "bad.yaml:17: key 'environment.zones[0].radius': must be positive"},
        {"bad departure time", withLine(21, "objective: energy\ndeparture_time: yesterday"),
         "bad.yaml:22: key 'departure_time': expected an ISO-8601 UTC time"},
        {"impossible date", withLine(21, "objective: energy\ndeparture_time: 2026-13-01T00:00:00Z"),
         "bad.yaml:22: key 'departure_time': not a valid date and time"},
        {"two departure times", withLine(21, "departure_time: 2026-01-01T00:00:00Z\ndeparture_time_s: 5"),
         "bad.yaml:22: key 'departure_time_s': give departure_time or departure_time_s, not both"},
        {"inverted departure window", withLine(21, "departure_window_s: [100, 0]"),
         "bad.yaml:21: key 'departure_window_s': inverted range"},
        {"missing netcdf flow", withLine(6, "  type: netcdf\n  path: nowhere.nc"), "bad.yaml:7: key 'flow.path': "},
        {"missing netcdf seabed", withLine(13, "  seabed: {type: netcdf, path: nowhere.nc}"),
         "bad.yaml:13: key 'environment.seabed.path': NetCDF bathymetry needs a geographic scenario"},
    };
    for (const auto &c : cases)
    {
        const std::string message = errorOf(c.text);
        BOOST_TEST_CONTEXT(c.what)
        {
            BOOST_TEST(message.rfind(c.expected, 0) == 0, "got: " << message << "\nexpected: " << c.expected);
            BOOST_TEST(message.find('\n') == std::string::npos);
        }
    }
}

BOOST_AUTO_TEST_CASE(bundled_scenarios_load_and_are_feasible)
{
    std::size_t loaded = 0;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(OMPL_GLIDER_SOURCE_DIR "/scenarios"))
    {
        const auto ext = entry.path().extension();
        if (!entry.is_regular_file() || (ext != ".yaml" && ext != ".json"))
            continue;
        BOOST_TEST_CONTEXT(entry.path().string())
        {
            Scenario s;
            try
            {
                s = loadScenario(entry.path().string());
            }
            catch (const std::exception &e)
            {
                BOOST_ERROR(e.what());
                continue;
            }
            ++loaded;
            BOOST_TEST(s.environment->isValid(s.start.position));
            BOOST_TEST(summarizeScenario(s).find("INVALID") == std::string::npos);
        }
    }
    BOOST_TEST(loaded >= 6u);
}

BOOST_AUTO_TEST_CASE(missing_or_garbage_netcdf_files_name_the_key)
{
    const auto dir = tempDir();
    const std::string garbage = (dir / "garbage.nc").string(), missing = (dir / "missing.nc").string();
    std::ofstream(garbage) << "CDF\x01 this is not a NetCDF file";
    for (const std::string &file : {garbage, missing})
    {
        BOOST_TEST_CONTEXT(file)
        {
            const std::string flow = errorOf(withLine(6, "  type: netcdf\n  path: " + file));
            BOOST_TEST(flow.rfind("bad.yaml:7: key 'flow.path': " + file, 0) == 0, flow);
            const std::string seabed = errorOf(withLine(13, "  seabed: {type: netcdf, path: " + file + "}") +
                                               "origin: {lon: 152, lat: -33}\n");
            BOOST_TEST(seabed.rfind("bad.yaml:13: key 'environment.seabed.path': " + file, 0) == 0, seabed);
        }
    }
    std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(mutated_scenarios_fail_cleanly)
{
    // 1500 byte-level mutations of a good scenario: each either loads or gives one located line, never another
    // exception.
    std::mt19937 rng(2024);
    const std::string alphabet = "{}[],:-#'\"\n .0123456789abcxyz\t&*!|>%@`";
    std::size_t loaded = 0, rejected = 0;
    for (int k = 0; k < 1500; ++k)
    {
        std::string text = base;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e)
        {
            const std::size_t at = rng() % text.size();
            switch (rng() % 3)
            {
                case 0:
                    text.erase(at, 1 + rng() % 3);
                    break;
                case 1:
                    text.insert(at, 1, alphabet[rng() % alphabet.size()]);
                    break;
                default:
                    text[at] = alphabet[rng() % alphabet.size()];
            }
        }
        try
        {
            load(text);
            ++loaded;
        }
        catch (const InputError &e)
        {
            ++rejected;
            const std::string message = e.what();
            BOOST_TEST((message.rfind("bad.yaml:", 0) == 0 && message.find('\n') == std::string::npos),
                       "mutation " << k << ": " << message);
        }
        catch (const std::exception &e)
        {
            BOOST_ERROR("mutation " << k << " threw a non-input error: " << e.what() << "\n" << text);
        }
    }
    BOOST_TEST(loaded > 25u);
    BOOST_TEST(rejected > 500u);
}

BOOST_AUTO_TEST_CASE(netcdf_land_is_an_obstacle)
{
    const std::string data = OMPL_GLIDER_SOURCE_DIR "/data/";
    const auto text = [&](const std::string &start)
    {
        return "flow: {type: netcdf, path: " + data + "eac_hycom.nc}\n" +
               "environment:\n  seabed: {type: netcdf, path: " + data + "eac_bathymetry.nc}\n" +
               "bounds: {lon: [151.05, 152.6], lat: [-34.2, -33.0], z: [0, 600]}\n" + "start: " + start +
               "\ngoal: {lon: 152.4, lat: -34.0, z: 20}\n";
    };
    const Scenario s = load(text("{lon: 152.5, lat: -33.23, z: 20}"));
    BOOST_TEST(s.geo->lon0() == 152.5);  // no origin: the frame sits at the start
    BOOST_TEST(s.environment->hasLandMask());
    BOOST_TEST(s.environment->seabedClearance() == 10.0);
    const Eigen::Vector2d inland = s.geo->toLocal(151.1, -33.5);
    const std::string why = s.environment->whyInvalid(Vector3d(inland.x(), inland.y(), 0));
    BOOST_TEST(why.rfind("on land", 0) == 0, why);
    // a straight leg from off Newcastle to inland Sydney crosses the coast
    BOOST_TEST(!s.environment->isPathValid({s.start.position, Vector3d(inland.x(), inland.y(), 20)}));
    BOOST_TEST(s.environment->isPathValid({s.start.position, s.goal.position}));
    const std::string onLand = errorOf(text("{lon: 151.1, lat: -33.5, z: 0}"));
    BOOST_TEST(onLand.rfind("bad.yaml:5: key 'start': start (", 0) == 0, onLand);
    BOOST_TEST(onLand.find("is not valid: on land") != std::string::npos, onLand);
}
