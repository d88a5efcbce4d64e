// One path from a scenario to a planner (issue 15): `ompl_glider plan` makes every planner through the registry,
// so planner.seed reaches every seeded planner exactly as --set seed=N does, one scenario plans the same through
// plan, benchmark and Python, OMPL's stock planners plan a scenario with a consistent result.json, --quiet is
// quiet and a bad planner parameter is reported at its line.
#define BOOST_TEST_MODULE mission_layer
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include "ReliabilityTestSupport.hpp"

using namespace reliability;
using nlohmann::json;

namespace
{
    const char *const kAsv =
        "name: asv\n"
        "vehicle: {type: asv, speed_mps: 1.0}\n"
        "flow: {type: uniform, velocity: [0.3, 0.1, 0]}\n"
        "bounds: {x: [0, 1000], y: [0, 1000]}\n"
        "start: {x: 100, y: 100}\n"
        "goal: {x: 900, y: 800, tolerance_m: 20}\n"
        "objective: time\n";

    /** plan DIR/NAME.yaml into DIR/NAME/ and return its result.json. */
    json plan(const fs::path &dir, const std::string &name, const std::string &text,
              const std::vector<std::string> &extra = {})
    {
        writeFile(dir / (name + ".yaml"), text);
        std::vector<std::string> args{"plan", name + ".yaml", "--out", name, "--no-plots", "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = runCli(args, dir);
        BOOST_TEST_INFO(name << ": " << r.err);
        BOOST_REQUIRE_EQUAL(r.exitCode, 0);
        return json::parse(readFile(dir / name / "result.json"));
    }

    /** The figures that tell two plans apart. */
    std::string fingerprint(const json &result)
    {
        char text[200];
        std::snprintf(text, sizeof text, "%.12g J, %.12g s, %zu waypoints", result["energy_J"].get<double>(),
                      result["duration_s"].get<double>(), result["waypoints"].size());
        return text;
    }

    std::string withSeed(std::string text, int seed)
    {
        return std::regex_replace(text, std::regex("seed: 1"), "seed: " + std::to_string(seed));
    }
}  // namespace

BOOST_AUTO_TEST_CASE(planner_seed_reaches_every_seeded_planner_as_set_seed_does)
{
    const fs::path dir = scratch("mission_seed");
    const std::vector<std::pair<std::string, std::string>> cases{
        {"trimfmt", smallScenario("planner: {name: TrimFMT, time_limit_s: 60, seed: 1, params: {sampler: random, "
                                  "num_positions: 150, max_batches: 1}}\n")},
        {"pftdsp", std::string(kAsv) + "planner: {name: PFTDSP, time_limit_s: 60, seed: 1, params: {graph: prm, "
                                       "samples: 40, synthesis: schedule, shortcut: false}}\n"},
        {"hrrt", std::string(kAsv) + "planner: {name: HierarchicalRRT, time_limit_s: 60, seed: 1, params: "
                                     "{cells: '6,6', partitions: 4}}\n"},
        {"control_rrt", smallScenario("planner: {name: ompl::control::RRT, time_limit_s: 60, seed: 1}\n")}};
    for (const auto &[name, text] : cases)
    {
        BOOST_TEST_CONTEXT(name)
        {
            const std::string one = fingerprint(plan(dir, name + "_1", text));
            const std::string two = fingerprint(plan(dir, name + "_2", withSeed(text, 2)));
            const std::string set = fingerprint(plan(dir, name + "_set", text, {"--set", "seed=2"}));
            BOOST_TEST_MESSAGE(name << ": seed 1 " << one << "; seed 2 " << two << "; --set seed=2 " << set);
            BOOST_CHECK_EQUAL(two, set);
            BOOST_CHECK_NE(one, two);
            // And the same seed twice gives the same plan.
            BOOST_CHECK_EQUAL(fingerprint(plan(dir, name + "_1_again", text)), one);
        }
    }
}

BOOST_AUTO_TEST_CASE(one_scenario_plans_alike_through_plan_benchmark_and_python)
{
    const fs::path dir = scratch("mission_paths");
    const std::string text = smallScenario(
                                 "planner: {name: TrimFMT, time_limit_s: 60, seed: 3, params: {sampler: "
                                 "random, num_positions: 150, max_batches: 1}}\n") +
                             "benchmark: {planners: [TrimFMT], runs: 1, time_limit_s: 60}\n";
    const double energy = plan(dir, "paths", text)["energy_J"].get<double>();

    const RunResult bench = runCli({"benchmark", "paths.yaml", "--out", "logs"}, dir);
    BOOST_REQUIRE_MESSAGE(bench.exitCode == 0, bench.err);
    const std::string log = readFile(dir / "logs" / "small.geometric.log");
    // The run's properties follow the property names in the order the log declares them.
    std::istringstream lines(log);
    std::vector<std::string> names;
    std::string line, values;
    bool inRuns = false;
    std::size_t properties = 0;
    while (std::getline(lines, line))
    {
        if (!inRuns && line.find("properties for each run") != std::string::npos)
        {
            properties = std::stoul(line);
            for (std::size_t i = 0; i < properties && std::getline(lines, line); ++i)
                names.push_back(line);
            inRuns = true;
        }
        else if (inRuns && line.find("runs") != std::string::npos && std::isdigit(static_cast<unsigned char>(line[0])))
        {
            std::getline(lines, values);
            break;
        }
    }
    BOOST_REQUIRE(!names.empty());
    std::vector<std::string> fields;
    std::istringstream split(values);
    for (std::string field; std::getline(split, field, ';');)
        fields.push_back(field);
    double logged = NAN;
    for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i)
        if (names[i] == "energy REAL")
            logged = std::stod(fields[i]);
    BOOST_CHECK_CLOSE(logged, energy, 1e-9);

    writeFile(dir / "plan.py",
              "import sys, ompl_glider\n"
              "r = ompl_glider.plan(ompl_glider.load_scenario(sys.argv[1]), flow_samples=False)\n"
              "print(repr(r['energy_J']))\n");
    const std::string python = "cd '" + dir.string() + "' && PYTHONPATH='" + std::string(OMPL_GLIDER_SOURCE_DIR) +
                               "' OMPL_GLIDER_CORE_DIR='" + std::string(OMPL_GLIDER_BINARY_DIR) +
                               "/python' /usr/bin/python3 plan.py paths.yaml 2>&1";
    FILE *pipe = popen(python.c_str(), "r");
    BOOST_REQUIRE(pipe);
    char buffer[4096];
    std::string out;
    while (fgets(buffer, sizeof buffer, pipe))
        out += buffer;
    const int status = pclose(pipe);
    if (WEXITSTATUS(status) == 0)
        BOOST_CHECK_CLOSE(std::stod(out), energy, 1e-9);
    else
        BOOST_CHECK_MESSAGE(out.find("needs the compiled module") != std::string::npos, out);
}

BOOST_AUTO_TEST_CASE(stock_planners_plan_a_scenario_through_plan)
{
    const fs::path dir = scratch("mission_stock");
    const std::string config =
        readFile(fs::path(OMPL_GLIDER_SOURCE_DIR) / "benchmarks" / "configs" / "thesis_4_4_1_opposing_current.yaml");
    for (const std::string name : {"ompl::control::SST", "ompl::geometric::RRTstar"})
    {
        BOOST_TEST_CONTEXT(name)
        {
            std::string text = std::regex_replace(config, std::regex("name: TrimFMT"), "name: " + name);
            text = std::regex_replace(text, std::regex("  params: \\{[^}]*\\}\\n"), "  time_limit_s: 30\n");
            const std::string file = name.substr(name.rfind(':') + 1);
            writeFile(dir / (file + ".yaml"), text);
            const RunResult r = runCli({"plan", file + ".yaml", "--out", file}, dir);
            BOOST_TEST_INFO(r.out << r.err);
            BOOST_REQUIRE_EQUAL(r.exitCode, 0);
            const json result = json::parse(readFile(dir / file / "result.json"));
            BOOST_CHECK_EQUAL(result["planner"], name);
            BOOST_CHECK(result["solved"].get<bool>());
            BOOST_CHECK_GT(result["energy_J"].get<double>(), 0.0);
            BOOST_CHECK_NE(r.out.find("consistency consistent"), std::string::npos);
            // The plots are a convenience (no matplotlib, no pictures), but where they are drawn, they are drawn.
            if (r.out.find("wrote ") != std::string::npos)
                BOOST_CHECK(fs::exists(dir / file / "top_view.png"));
        }
    }
}

BOOST_AUTO_TEST_CASE(quiet_is_quiet_and_bad_parameters_name_their_line)
{
    const fs::path dir = scratch("mission_quiet");
    writeFile(dir / "quiet.yaml", smallScenario("planner: {name: TrimFMT, time_limit_s: 60, seed: 1, params: "
                                                "{sampler: random, num_positions: 150, max_batches: 1}}\n"));
    const RunResult quiet = runCli({"plan", "quiet.yaml", "--out", "quiet", "--no-plots", "--quiet"}, dir);
    BOOST_CHECK_EQUAL(quiet.exitCode, 0);
    BOOST_CHECK_EQUAL(quiet.out, "");
    BOOST_CHECK_EQUAL(quiet.err, "");

    writeFile(dir / "bad.yaml", std::string(kAsv) + "planner:\n  name: PFTDSP\n  params:\n    synthesis: foo\n");
    const RunResult bad = runCli({"plan", "bad.yaml", "--out", "bad", "--no-plots"}, dir);
    BOOST_CHECK_NE(bad.exitCode, 0);
    BOOST_CHECK_MESSAGE(bad.err.find("bad.yaml:11:") != std::string::npos, bad.err);
    BOOST_CHECK_MESSAGE(bad.err.find("synthesis") != std::string::npos, bad.err);
    BOOST_CHECK_MESSAGE(bad.err.find("terminate") == std::string::npos, bad.err);

    // A number out of its range is as bad as a word out of its list: refused at its line, not planned with a guess.
    writeFile(dir / "negative.yaml", std::string(kAsv) + "planner:\n  name: PFTDSP\n  params:\n    branches: -3\n");
    const RunResult negative = runCli({"plan", "negative.yaml", "--out", "negative", "--no-plots"}, dir);
    BOOST_CHECK_NE(negative.exitCode, 0);
    BOOST_CHECK_MESSAGE(negative.err.find("negative.yaml:11:") != std::string::npos, negative.err);
    BOOST_CHECK_MESSAGE(negative.err.find("branches") != std::string::npos, negative.err);
}
