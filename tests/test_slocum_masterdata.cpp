// Slocum files a glider accepts: plans made with each glider preset are exported and every file is read back as
// GliderDos would read it, by a parser of this test's own, and checked against the limits of TWR's masterdata 8.3.
//
// The limits are transcribed from masterdata 8.3 as shipped with github.com/dsor-isr/slocum_glider @ 3aab275
// (slocum_glider_extctl_sim/example_gliders/bear/masterdata.mi), proprietary to TWR and so not copied here; each
// constant names its line. minPitch and maxPitch are symbolic there: the pitch autopilot deadband
// u_pitch_ap_deadband (a smaller command is never held) and u_max_expected_pitch bound them.
#define BOOST_TEST_MODULE test_slocum_masterdata
#include <sys/wait.h>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace
{
    namespace masterdata
    {
        constexpr double pitchDeadband = 0.0524;  // line 1388: sensor u_pitch_ap_deadband(rad) 0.0524
        constexpr double maxPitch = 0.872;        // line 1335: sensor u_max_expected_pitch(rad) 0.872
        constexpr int maxWaypoints = 8;           // line 6534: goto_list num_waypoints min 1, max 8
        constexpr int minInitialWpt = -2;         // line 6546: goto_list initial_wpt min -2, max 7
        constexpr int maxInitialWpt = 7;
        const std::set<int> listStopWhen{1, 2, 5, 7, 15};               // line 6554
        constexpr double minWptDist = 10.0;                             // line 6556: list_when_wpt_dist min 10
        const std::set<int> gotoEndAction{0, 6};                        // line 6560
        const std::set<int> yoStartWhen{0, 1, 2, 4, 7, 8, 15, 17, 18};  // line 6614
        const std::set<int> startDiving{0, 1, 2};  // line 6615: 0 climb first, 1 dive first, 2 continue
        constexpr double minTargetDepth = 3.0;     // lines 6621, 6647: d_/c_target_depth min 3, max 1000
        constexpr double maxTargetDepth = 1000.0;
        constexpr double minAltitude = -1.0;  // line 6622: d_target_altitude min -1, max 100
        constexpr double maxAltitude = 100.0;
        constexpr double maxBpump = 1000.0;     // lines 6624, 6650: d_/c_bpump_value in [-1000, 1000]
        const std::set<int> servoPitch{3};      // line 6625 (use_pitch 3: servo on pitch, rad)
        const std::set<int> yoEndAction{0, 2};  // line 6659
        const std::set<int> surfaceStartWhen{0, 1, 2, 3, 6, 7, 8, 9, 10, 11, 12, 13, 16};  // line 6416
        constexpr double minWhenSecs = 120.0;                                              // line 6417
        const std::set<int> surfaceEndAction{0, 1, 2, 3, 4, 5};                            // line 6427
        constexpr double minGpsWait = 120.0;                                               // line 6433
        constexpr double maxKeystrokeWait = 900.0;                                         // line 6436
        const std::set<int> prepareStartWhen{0, 1, 2};                                     // line 6667
    }                                                                                      // namespace masterdata

    fs::path scratch()
    {
        static const fs::path dir = []
        {
            auto d = fs::temp_directory_path() / ("ompl_glider_test_slocum_md_" + std::to_string(::getpid()));
            fs::remove_all(d);
            fs::create_directories(d);
            return d;
        }();
        return dir;
    }

    std::string slurp(const fs::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    struct Run
    {
        int code;
        std::string err;
    };

    Run cli(const std::string &args)
    {
        const fs::path err = scratch() / "stderr.txt";
        const std::string command =
            std::string("'") + OMPL_GLIDER_CLI + "' " + args + " > /dev/null 2>'" + err.string() + "'";
        const int status = std::system(command.c_str());
        BOOST_REQUIRE(WIFEXITED(status));
        return {WEXITSTATUS(status), slurp(err)};
    }

    // ---------------------------------------------------------------- the glider's reading of the files
    // A behaviour as GliderDos assembles it: its name and b_arg values (the unit in parentheses is part of the
    // declaration, not of the name), and for goto_list the waypoint lines.
    struct Behaviour
    {
        std::string name;
        std::map<std::string, double> args;
        std::map<std::string, std::string> units;
        std::vector<std::pair<double, double>> waypoints;  // (lon, lat) in DDMM.MMMM as written
    };

    const std::regex bArgLine(
        R"(^\s*b_arg:\s*([A-Za-z_0-9]+)\(([^)]*)\)\s+([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?\d+)?)\s*(#.*)?$)");

    std::string trimmed(const std::string &line)
    {
        const auto a = line.find_first_not_of(" \t\r");
        return a == std::string::npos ? "" : line.substr(a, line.find_last_not_of(" \t\r") - a + 1);
    }

    // An .ma file: behavior_name=NAME, then <start:b_arg> ... <end:b_arg> and (goto_list) <start:waypoints> ...
    Behaviour parseMa(const std::string &file, const std::string &text)
    {
        Behaviour b;
        std::istringstream in(text);
        std::string line, section;
        while (std::getline(in, line))
        {
            const std::string t = trimmed(line);
            if (t.empty() || t[0] == '#')
                continue;
            std::smatch m;
            if (t.rfind("behavior_name=", 0) == 0)
                b.name = t.substr(14);
            else if (t == "<start:b_arg>" || t == "<start:waypoints>")
                section = t.substr(7, t.size() - 8);
            else if (t == "<end:b_arg>" || t == "<end:waypoints>")
                section.clear();
            else if (section == "b_arg" && std::regex_match(t, m, bArgLine))
            {
                BOOST_CHECK_MESSAGE(!b.args.count(m[1]), file << ": b_arg " << m[1] << " given twice");
                b.args[m[1]] = std::stod(m[3]);
                b.units[m[1]] = m[2];
            }
            else if (section == "waypoints")
            {
                std::istringstream fields(t.substr(0, t.find('#')));
                double lon, lat;
                std::string rest;
                BOOST_REQUIRE_MESSAGE(fields >> lon >> lat && !(fields >> rest), file << ": bad waypoint " << t);
                b.waypoints.emplace_back(lon, lat);
            }
            else
                BOOST_ERROR(file << ": line GliderDos would reject: " << t);
        }
        BOOST_CHECK_MESSAGE(!b.name.empty(), file << ": no behavior_name");
        return b;
    }

    // An .mi file: `behavior: NAME` starts a behaviour, b_arg lines belong to the last one.
    std::vector<Behaviour> parseMi(const std::string &file, const std::string &text)
    {
        std::vector<Behaviour> behaviours;
        std::istringstream in(text);
        std::string line;
        const std::regex behaviourLine(R"(^behavior:\s*([a-z_]+)\s*(#.*)?$)");
        while (std::getline(in, line))
        {
            const std::string t = trimmed(line);
            std::smatch m;
            if (t.empty() || t[0] == '#')
                continue;
            if (std::regex_match(t, m, behaviourLine))
                behaviours.push_back({m[1], {}, {}, {}});
            else if (std::regex_match(t, m, bArgLine))
            {
                BOOST_REQUIRE_MESSAGE(!behaviours.empty(), file << ": b_arg before any behavior");
                behaviours.back().args[m[1]] = std::stod(m[3]);
                behaviours.back().units[m[1]] = m[2];
            }
            else
                BOOST_ERROR(file << ": line GliderDos would reject: " << t);
        }
        return behaviours;
    }

    double arg(const std::string &file, const Behaviour &b, const std::string &key)
    {
        BOOST_REQUIRE_MESSAGE(b.args.count(key), file << ": " << b.name << " lacks b_arg " << key);
        return b.args.at(key);
    }

    void inSet(const std::string &file, const Behaviour &b, const std::string &key, const std::set<int> &allowed)
    {
        const double v = arg(file, b, key);
        BOOST_CHECK_MESSAGE(v == std::round(v) && allowed.count(static_cast<int>(v)),
                            file << ": " << key << " " << v << " is not a masterdata choice");
    }

    void inRange(const std::string &file, const Behaviour &b, const std::string &key, double lo, double hi)
    {
        const double v = arg(file, b, key);
        BOOST_CHECK_MESSAGE(v >= lo && v <= hi,
                            file << ": " << key << " " << v << " outside [" << lo << ", " << hi << "]");
    }

    // The limits of the vehicle the plan was made for (within the masterdata's).
    struct PitchEnvelope
    {
        double minPitch, maxPitch, depthRating;
    };

    /** Check a whole export directory as the glider would load it; returns the plan waypoints covered, in order. */
    std::size_t checkExport(const fs::path &dir, const PitchEnvelope &vehicle)
    {
        std::map<std::string, std::string> files;
        for (const auto &entry : fs::directory_iterator(dir))
            files[entry.path().filename().string()] = slurp(entry.path());
        BOOST_REQUIRE(!files.empty());
        std::vector<std::string> missions;
        for (const auto &[name, text] : files)
        {
            // GliderDos's file system is 8.3.
            const auto dot = name.find('.');
            BOOST_CHECK_MESSAGE(dot != std::string::npos && dot <= 8 && name.size() - dot - 1 <= 3,
                                name << ": not 8.3");
            if (name.size() > 3 && name.substr(name.size() - 3) == ".mi")
                missions.push_back(name);
        }
        BOOST_REQUIRE_MESSAGE(!missions.empty(), "no .mi mission file");
        std::size_t waypoints = 0;
        std::set<std::string> loaded;
        for (const std::string &mission : missions)
        {
            const auto behaviours = parseMi(mission, files.at(mission));
            std::map<std::string, int> count;
            for (const Behaviour &b : behaviours)
            {
                ++count[b.name];
                if (b.name == "goto_list" || b.name == "yo")
                {
                    // args_from_file NN reads mafiles/goto_lNN.ma or mafiles/yoNN.ma.
                    const int nn = static_cast<int>(arg(mission, b, "args_from_file"));
                    std::ostringstream file;
                    file << (b.name == "yo" ? "yo" : "goto_l") << std::setw(2) << std::setfill('0') << nn << ".ma";
                    BOOST_REQUIRE_MESSAGE(files.count(file.str()), mission << " loads the missing " << file.str());
                    loaded.insert(file.str());
                    const Behaviour ma = parseMa(file.str(), files.at(file.str()));
                    BOOST_CHECK_EQUAL(ma.name, b.name);
                    const std::string &f = file.str();
                    if (b.name == "goto_list")
                    {
                        const double n = arg(f, ma, "num_waypoints");
                        BOOST_CHECK_GE(n, 1);
                        BOOST_CHECK_LE(n, masterdata::maxWaypoints);
                        BOOST_CHECK_EQUAL(n, ma.waypoints.size());
                        inRange(f, ma, "initial_wpt", masterdata::minInitialWpt, masterdata::maxInitialWpt);
                        BOOST_CHECK_EQUAL(arg(f, ma, "initial_wpt"), -1.0);
                        inSet(f, ma, "list_stop_when", masterdata::listStopWhen);
                        BOOST_CHECK_GE(arg(f, ma, "list_when_wpt_dist"), masterdata::minWptDist);
                        inSet(f, ma, "end_action", masterdata::gotoEndAction);
                        const double legs = arg(f, ma, "num_legs_to_run");
                        BOOST_CHECK(legs >= -2 && legs != 0);  // line 6538: min -2, 0 illegal
                        for (const auto &[lon, lat] : ma.waypoints)
                        {
                            // DDDMM.MMMM: the minutes below 60.
                            BOOST_CHECK_LT(std::fmod(std::abs(lon), 100.0), 60.0);
                            BOOST_CHECK_LT(std::fmod(std::abs(lat), 100.0), 60.0);
                        }
                        waypoints += ma.waypoints.size();
                    }
                    else
                    {
                        inSet(f, ma, "start_when", masterdata::yoStartWhen);
                        inSet(f, ma, "start_diving", masterdata::startDiving);
                        BOOST_CHECK_GE(arg(f, ma, "num_half_cycles_to_do"), -1.0);
                        inRange(f, ma, "d_target_depth", masterdata::minTargetDepth,
                                std::min(masterdata::maxTargetDepth, vehicle.depthRating));
                        inRange(f, ma, "c_target_depth", masterdata::minTargetDepth, masterdata::maxTargetDepth);
                        BOOST_CHECK_GT(arg(f, ma, "d_target_depth"), arg(f, ma, "c_target_depth"));
                        inRange(f, ma, "d_target_altitude", masterdata::minAltitude, masterdata::maxAltitude);
                        inRange(f, ma, "d_bpump_value", -masterdata::maxBpump, 0.0);
                        inRange(f, ma, "c_bpump_value", 0.0, masterdata::maxBpump);
                        inSet(f, ma, "d_use_pitch", masterdata::servoPitch);
                        inSet(f, ma, "c_use_pitch", masterdata::servoPitch);
                        // Servo pitch in rad: a dive below -minPitch, a climb above minPitch, both within maxPitch
                        // (lines 6626, 6652), and never inside the autopilot deadband.
                        const double dive = arg(f, ma, "d_pitch_value"), climb = arg(f, ma, "c_pitch_value");
                        BOOST_CHECK_LT(dive, -masterdata::pitchDeadband);
                        BOOST_CHECK_GT(climb, masterdata::pitchDeadband);
                        BOOST_CHECK_LT(dive, -vehicle.minPitch);
                        BOOST_CHECK_GE(dive, -vehicle.maxPitch);
                        BOOST_CHECK_GT(climb, vehicle.minPitch);
                        BOOST_CHECK_LE(climb, vehicle.maxPitch);
                        BOOST_CHECK_LE(vehicle.maxPitch, masterdata::maxPitch);
                        inSet(f, ma, "end_action", masterdata::yoEndAction);
                    }
                }
                else if (b.name == "surface")
                {
                    inSet(mission, b, "start_when", masterdata::surfaceStartWhen);
                    BOOST_CHECK_GE(arg(mission, b, "when_secs"), masterdata::minWhenSecs);
                    inSet(mission, b, "end_action", masterdata::surfaceEndAction);
                    BOOST_CHECK_GE(arg(mission, b, "gps_wait_time"), masterdata::minGpsWait);
                    inRange(mission, b, "keystroke_wait_time", 0.0, masterdata::maxKeystrokeWait);
                    BOOST_CHECK_GT(arg(mission, b, "c_pitch_value"), masterdata::pitchDeadband);
                }
                else if (b.name == "prepare_to_dive")
                    inSet(mission, b, "start_when", masterdata::prepareStartWhen);
                else if (b.name == "abend")
                    BOOST_CHECK_LE(arg(mission, b, "overdepth"), vehicle.depthRating);
            }
            // Each mission runs one list and one yo, with the safety behaviours a mission needs.
            for (const char *needed : {"abend", "surface", "goto_list", "yo", "prepare_to_dive", "sensors_in"})
                BOOST_CHECK_MESSAGE(std::string(needed) == "surface" ? count[needed] >= 1 : count[needed] == 1,
                                    mission << ": behaviour " << needed << " appears " << count[needed] << " times");
        }
        // Every .ma written is loaded by some mission.
        for (const auto &[name, text] : files)
            if (name.size() > 3 && name.substr(name.size() - 3) == ".ma")
                BOOST_CHECK_MESSAGE(loaded.count(name), name << " is loaded by no mission");
        return waypoints;
    }

    // ---------------------------------------------------------------- plans to export
    // A geographic mission off Sydney down a uniform eastward current, between 50 m and maxDepth, with the planner's
    // derived settings. A real vehicle inverts through more than the thesis's 30 deg of glide change (2 x 18.4 deg
    // for a Slocum), hence max_glide_change_deg 110.
    std::string scenario(const std::string &vehicle, double maxDepth, double current)
    {
        std::ostringstream y;
        y << "name: slocum_check\nvehicle: " << vehicle << "\n"
          << "flow: {type: uniform, velocity: [" << current << ", 0.0, 0.0]}\n"
          << "origin: {lon: 151.9, lat: -34.0}\n"
          << "bounds: {lon: [151.75, 152.05], lat: [-34.06, -33.94], z: [50, " << maxDepth << "]}\n"
          << "start: {lon: 151.78, lat: -34.0, z: 50}\n"
          << "goal: {lon: 152.02, lat: -34.0, z: 50, tolerance_m: 1500}\n"
          << "objective: energy\n"
          << "planner:\n  name: TrimFMT\n  time_limit_s: 300\n  seed: 1\n  params: {max_batches: 2}\n";
        return y.str();
    }

    std::string preset(const std::string &name)
    {
        return "{preset: " + name + ", max_glide_change_deg: 110}";
    }

    fs::path plan(const std::string &name, const std::string &vehicle, double maxDepth, double current = 0.3)
    {
        const fs::path file = scratch() / (name + ".yaml"), out = scratch() / name;
        std::ofstream(file) << scenario(vehicle, maxDepth, current);
        const Run r = cli("plan '" + file.string() + "' --out '" + out.string() + "'");
        BOOST_REQUIRE_MESSAGE(r.code == 0, name << ": plan exited " << r.code << ": " << r.err);
        const json result = json::parse(slurp(out / "result.json"));
        BOOST_REQUIRE_MESSAGE(result.value("solved", false), name << ": not solved");
        return out / "result.json";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_slocum_preset_exports_files_a_slocum_accepts)
{
    for (const auto &[name, depth] :
         {std::make_pair("slocum_g2_1000m", 650.0), std::make_pair("slocum_g2_200m", 190.0)})
    {
        BOOST_TEST_CONTEXT(name)
        {
            const fs::path result = plan(name, preset(name), depth);
            const json doc = json::parse(slurp(result));
            for (int perFile : {8, 3})
            {
                const fs::path out = scratch() / (std::string(name) + "_out" + std::to_string(perFile));
                const Run r = cli("export '" + result.string() + "' --format slocum --waypoints-per-file " +
                                  std::to_string(perFile) + " --out '" + out.string() + "'");
                BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
                const std::size_t covered = checkExport(
                    out / "slocum", {masterdata::pitchDeadband, masterdata::maxPitch, depth == 650.0 ? 1000.0 : 200.0});
                // The missions cover every plan waypoint after the start, once.
                BOOST_CHECK_EQUAL(covered, doc["waypoints"].size() - 1);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(a_seaglider_plan_is_not_a_slocum_mission_unless_forced)
{
    const fs::path result = plan("seaglider", preset("seaglider"), 650.0);
    const fs::path out = scratch() / "seaglider_out";
    const Run refused = cli("export '" + result.string() + "' --format slocum --out '" + out.string() + "'");
    BOOST_CHECK_EQUAL(refused.code, 1);
    BOOST_CHECK_MESSAGE(refused.err.find("Seaglider") != std::string::npos, refused.err);
    BOOST_CHECK_EQUAL(std::count(refused.err.begin(), refused.err.end(), '\n'), 1);
    BOOST_CHECK(!fs::exists(out / "slocum"));
    // Forced, the Seaglider's pitches (5-45 deg) still sit inside a Slocum's envelope.
    BOOST_REQUIRE_EQUAL(
        cli("export '" + result.string() + "' --format slocum --force --out '" + out.string() + "'").code, 0);
    checkExport(out / "slocum", {masterdata::pitchDeadband, masterdata::maxPitch, 1000.0});
}

BOOST_AUTO_TEST_CASE(a_thesis_glider_plan_is_refused_naming_the_vehicle_and_the_limit)
{
    // In still water (TrimFMT's thesis-glider connectivity in a current is issue 14's).
    const fs::path result = plan("thesis", "{type: glider}", 650.0, 0.0);
    const fs::path out = scratch() / "thesis_out";
    const Run refused = cli("export '" + result.string() + "' --format slocum --out '" + out.string() + "'");
    BOOST_CHECK_EQUAL(refused.code, 1);
    BOOST_TEST_INFO(refused.err);
    BOOST_CHECK(refused.err.find("thesis glider") != std::string::npos);
    BOOST_CHECK(refused.err.find("--force") != std::string::npos);
    BOOST_CHECK_EQUAL(std::count(refused.err.begin(), refused.err.end(), '\n'), 1);
    BOOST_CHECK(!fs::exists(out / "slocum"));
    BOOST_CHECK_EQUAL(cli("export '" + result.string() + "' --format slocum --force --out '" + out.string() + "'").code,
                      0);
    BOOST_CHECK(fs::exists(out / "slocum" / "ompl_10.mi"));
}

BOOST_AUTO_TEST_CASE(list_settings_outside_the_masterdata_are_refused)
{
    const fs::path result = plan("limits", preset("slocum_g2_1000m"), 650.0);
    const fs::path out = scratch() / "limits_out";
    const Run many =
        cli("export '" + result.string() + "' --format slocum --waypoints-per-file 20 --out '" + out.string() + "'");
    BOOST_CHECK_EQUAL(many.code, 1);
    BOOST_CHECK_MESSAGE(many.err.find("1-8") != std::string::npos, many.err);
    const Run close =
        cli("export '" + result.string() + "' --format slocum --waypoint-distance 5 --out '" + out.string() + "'");
    BOOST_CHECK_EQUAL(close.code, 1);
    BOOST_CHECK_MESSAGE(close.err.find(">= 10 m") != std::string::npos, close.err);
    BOOST_CHECK(!fs::exists(out / "slocum"));
}

BOOST_AUTO_TEST_CASE(the_default_mission_flown_in_the_demo_truth_arrives_with_files_a_slocum_accepts_at_every_surfacing)
{
    // The mission files a pilot would send at each surfacing of a closed-loop mission pass the same checks as the
    // plain export: the glider simulated following them arrives in a truth that differs from the forecast. The
    // plans get 2 s each, far from the 20 s a first batch of this mission takes, so that whether a batch ends just
    // inside a limit (which changes the route, and whether the jet sweeps the glider past the goal) does not decide
    // the test on a busy or an idle machine.
    const fs::path data = scratch() / "demo", out = scratch() / "simulate";
    BOOST_REQUIRE_EQUAL(cli("make-demo-data --forecasts --out '" + data.string() + "'").code, 0);
    const Run r = cli("simulate --truth '" + (data / "eac_truth.nc").string() + "' --forecasts '" +
                      (data / "forecasts.yaml").string() +
                      "' --assimilate-dac --time-limit 2 --replan-time-limit 2 --no-plots --no-page --out '" +
                      out.string() + "'");
    BOOST_TEST_INFO(r.err);
    BOOST_CHECK_EQUAL(r.code, 0);
    const json mission = json::parse(slurp(out / "mission.json"));
    BOOST_CHECK(mission.at("arrived").get<bool>());
    BOOST_CHECK_LE(mission.at("miss_m").get<double>(), 2000.0);
    BOOST_CHECK_GE(mission.at("replans").get<int>(), 1);
    std::size_t checked = 0;
    for (const auto &entry : fs::directory_iterator(out))
    {
        const std::string name = entry.path().filename().string();
        if (name.rfind("surfacing_", 0) != 0 || !fs::exists(entry.path() / "slocum"))
            continue;
        BOOST_TEST_CONTEXT(name)
        {
            checkExport(entry.path() / "slocum", {masterdata::pitchDeadband, masterdata::maxPitch, 1000.0});
        }
        ++checked;
    }
    BOOST_CHECK_GE(checked, 2u);
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(scratch());
}
