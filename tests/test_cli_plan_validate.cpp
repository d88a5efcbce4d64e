// `ompl_glider plan --validate-only` as a user runs it: exit codes, the summary, one-line errors on stderr, and no
// output on error. Bad scenarios are also run without --validate-only: loading fails before any planning.
#define BOOST_TEST_MODULE CliPlanValidate
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
    struct Run
    {
        int code;
        std::string out;
        std::string err;
    };

    fs::path scratch()
    {
        static const fs::path dir = []
        {
            auto d = fs::temp_directory_path() / ("ompl_glider_test_cli_plan_" + std::to_string(::getpid()));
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

    Run run(const std::string &args)
    {
        const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
        const std::string command =
            std::string("'") + OMPL_GLIDER_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
        const int status = std::system(command.c_str());
        BOOST_REQUIRE(WIFEXITED(status));
        return {WEXITSTATUS(status), slurp(out), slurp(err)};
    }

    fs::path write(const std::string &name, const std::string &text)
    {
        const fs::path path = scratch() / name;
        std::ofstream(path) << text;
        return path;
    }

    const std::string good = R"(name: cli-good
flow: {type: depth_decaying, surface_velocity: [-0.4, 0], decay_depth: 200}
bounds: {x: [0, 1000], y: [0, 0], z: [0, 300]}
environment:
  seabed: {type: dunes, depth: 200, amplitude: 100, count: 3}
start: {x: 50, y: 0, z: 5}
goal: {x: 950, y: 0, z: 5, tolerance_m: 10}
)";
}  // namespace

BOOST_AUTO_TEST_CASE(help_lists_plan)
{
    const Run r = run("plan --help");
    BOOST_TEST(r.code == 0);
    BOOST_TEST(r.out.find("--out") != std::string::npos);
    BOOST_TEST(r.out.find("--quiet") != std::string::npos);
    BOOST_TEST(r.out.find("--validate-only") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bundled_examples_validate)
{
    for (const auto &entry : fs::directory_iterator(OMPL_GLIDER_SOURCE_DIR "/scenarios/examples"))
    {
        const Run r = run("plan --validate-only '" + entry.path().string() + "'");
        BOOST_TEST_CONTEXT(entry.path().string())
        {
            BOOST_TEST(r.code == 0, "stderr: " << r.err);
            BOOST_TEST(r.out.find("INVALID") == std::string::npos);
        }
    }
}

BOOST_AUTO_TEST_CASE(good_scenario_prints_its_summary_and_writes_it)
{
    const fs::path scenario = write("good.yaml", good);
    const fs::path out = scratch() / "good_out";
    const Run r = run("plan --validate-only '" + scenario.string() + "' --out '" + out.string() + "'");
    BOOST_TEST(r.code == 0);
    BOOST_TEST(r.err.empty(), "stderr: " << r.err);
    BOOST_TEST(r.out.find("scenario   cli-good") == 0);
    BOOST_TEST(r.out.find("flow       depth_decaying (steady)") != std::string::npos);
    BOOST_TEST(r.out.find("current at the start: u -0.390") != std::string::npos);  // -0.4 (1 - 5/200)
    BOOST_TEST(r.out.find("3 cosine dunes") != std::string::npos);
    BOOST_TEST(r.out.find("INVALID") == std::string::npos);
    BOOST_TEST(slurp(out / "summary.txt") == r.out);
    // the same input gives the same output
    BOOST_TEST(run("plan --validate-only '" + scenario.string() + "'").out == r.out);
}

BOOST_AUTO_TEST_CASE(quiet_prints_nothing)
{
    const Run r = run("plan --validate-only '" + write("quiet.yaml", good).string() + "' --quiet");
    BOOST_TEST(r.code == 0);
    BOOST_TEST(r.out.empty());
    BOOST_TEST(r.err.empty());
}

BOOST_AUTO_TEST_CASE(bad_scenarios_fail_with_one_line_and_write_nothing)
{
    struct Case
    {
        std::string file, text, expected;
    };
    const std::vector<Case> cases{
        {"syntax.yaml", "name: x\nbounds: {x: [0, 1\n", ":3: syntax error"},
        {"unknown.yaml", good + "planer: {name: TrimFMT}\n", ":8: key 'planer': unknown key (did you mean 'planner'?)"},
        {"nan.yaml", good + "departure_time_s: .nan\n", ":8: key 'departure_time_s': must be a finite number"},
        {"outside.yaml",
         "bounds: {x: [0, 10], y: [0, 10], z: [0, 5]}\nstart: {x: 1, y: 1, z: 9}\n"
         "goal: {x: 2, y: 2, z: 1}\n",
         ":2: key 'start': start (1, 1, 9) is not valid: outside bounds: z = 9 m not in [0, 5]"},
        {"empty.yaml", "", ":1: the file is empty"},
        {"list.json", "[1, 2, 3]", ":1: expected a mapping of scenario keys, got a list"},
    };
    for (const auto &c : cases)
    {
        const fs::path scenario = write(c.file, c.text);
        const fs::path out = scratch() / ("out_" + c.file);
        for (const std::string mode : {"--validate-only ", ""})
        {
            const Run r = run("plan " + mode + "'" + scenario.string() + "' --out '" + out.string() + "'");
            BOOST_TEST_CONTEXT(c.file << " " << mode)
            {
                BOOST_TEST(r.code == 1);
                BOOST_TEST(r.out.empty());
                const std::string expected = "ompl_glider: error: " + scenario.string() + c.expected;
                BOOST_TEST(r.err.rfind(expected, 0) == 0, "stderr: " << r.err << "expected: " << expected);
                BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1);
                BOOST_TEST(!fs::exists(out));
            }
        }
    }
    const Run missing = run("plan '" + (scratch() / "missing.yaml").string() + "'");
    BOOST_TEST(missing.code == 1);
    BOOST_TEST(missing.err == "ompl_glider: error: " + (scratch() / "missing.yaml").string() +
                                  ": cannot open the scenario file (no such file)\n");
}

BOOST_AUTO_TEST_CASE(validation_refuses_a_planner_that_does_not_minimise_the_objective)
{
    // TrimFMT minimises energy: a time objective is refused at its line before any summary, as planning refuses it.
    const fs::path scenario = write("mismatch.yaml", good + "objective: time\nplanner: {name: TrimFMT}\n");
    const Run r = run("plan --validate-only '" + scenario.string() + "'");
    BOOST_TEST(r.code == 1);
    BOOST_TEST(r.out.empty(), "stdout: " << r.out);
    const std::string expected =
        "ompl_glider: error: " + scenario.string() + ":8: key 'objective': TrimFMT does not minimise time\n";
    BOOST_TEST(r.err == expected);
}

BOOST_AUTO_TEST_CASE(no_arguments_summarises_the_default_mission)
{
    const Run r = run("plan --validate-only");
    BOOST_TEST(r.code == 0, "stderr: " << r.err);
    BOOST_TEST(r.err.empty(), "stderr: " << r.err);
    BOOST_TEST(r.out.find("scenario   default") == 0);
    BOOST_TEST(r.out.find("flow       netcdf") != std::string::npos);
    BOOST_TEST(r.out.find("time window") != std::string::npos);
    BOOST_TEST(r.out.find("current at the start: u ") != std::string::npos);
    BOOST_TEST(r.out.find("152.5000E 33.2300S") != std::string::npos);
    BOOST_TEST(r.out.find("152.0000E 34.0300S") != std::string::npos);
    BOOST_TEST(r.out.find("INVALID") == std::string::npos);
    BOOST_TEST(r.out.find("land mask from the flow") != std::string::npos);
}
