// `ompl_glider benchmark` end to end: the logs load into Debian's ompl_benchmark_statistics, the database has every
// run of every planner with the glider columns, -p plots them, shards merge into the same database, and bad input
// is one line and exit code 1.
#define BOOST_TEST_MODULE benchmark_cli
#include <boost/test/unit_test.hpp>
#include <algorithm>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "ompl_glider/app/RunColumns.hpp"

namespace fs = std::filesystem;

namespace
{
    const fs::path work = fs::path(OMPL_GLIDER_BINARY_DIR) / "test_benchmark_cli";

    const char *const scenarioText = R"(name: bench_cli
vehicle: {type: glider}
flow: {type: uniform, velocity: [0.035, 0.035, 0.0]}
bounds: {x: [-20, 220], y: [-40, 40], z: [0, 80]}
start: {x: 0, y: 0, z: 10, glide_angle_deg: -11.46, heading_deg: 0, ballast: full}
goal: {x: 200, y: 0, z: 40, tolerance_m: 10}
objective: energy
planner: {name: TrimFMT, seed: 1, params: {sampler: random, num_positions: 120}}
benchmark:
  planners: [TrimFMT, ompl::control::SST, ompl::geometric::RRTstar]
  runs: 3
  time_limit_s: 0.5
  memory_limit_mb: 2048
)";

    struct Result
    {
        int status;
        std::string output;
    };

    Result run(const std::string &command)
    {
        Result result{0, ""};
        FILE *pipe = popen((command + " 2>&1").c_str(), "r");
        BOOST_REQUIRE(pipe);
        char buffer[4096];
        while (fgets(buffer, sizeof buffer, pipe))
            result.output += buffer;
        const int status = pclose(pipe);
        result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return result;
    }

    std::string quoted(const fs::path &p)
    {
        return "'" + p.string() + "'";
    }

    fs::path writeScenario(const std::string &name, const std::string &text)
    {
        fs::create_directories(work);
        const fs::path path = work / name;
        std::ofstream(path) << text;
        return path;
    }

    /** One query's rows, "|"-separated, through python3's sqlite3 (an independent reader of the database). */
    std::string query(const fs::path &db, const std::string &sql)
    {
        const Result r =
            run("python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
                "print('\\n'.join('|'.join(str(v) for v in row) for row in c.execute(sys.argv[2])))\" " +
                quoted(db) + " \"" + sql + "\"");
        BOOST_REQUIRE_MESSAGE(r.status == 0, r.output);
        return r.output;
    }

    std::string benchmarkCommand(const fs::path &scenario, const fs::path &out, const std::string &extra = "")
    {
        return std::string(OMPL_GLIDER_CLI) + " benchmark " + quoted(scenario) + " --out " + quoted(out) + extra;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(logs_load_into_ompl_benchmark_statistics_with_the_glider_columns)
{
    const fs::path scenario = writeScenario("bench_cli.yaml", scenarioText);
    const fs::path out = work / "logs";
    fs::remove_all(out);
    const Result bench = run(benchmarkCommand(scenario, out));
    BOOST_REQUIRE_MESSAGE(bench.status == 0, bench.output);
    BOOST_REQUIRE(fs::exists(out / "bench_cli.geometric.log"));
    BOOST_REQUIRE(fs::exists(out / "bench_cli.control.log"));

    // Debian's build leaves the version empty; the log carries the real one.
    std::ifstream log(out / "bench_cli.geometric.log");
    std::string first;
    std::getline(log, first);
    BOOST_CHECK_EQUAL(first, "OMPL version 1.5.2");

    const fs::path db = work / "bench.db";
    fs::remove(db);
    const Result stats =
        run("cd " + quoted(work) + " && ompl_benchmark_statistics " + quoted(out / "bench_cli.geometric.log") + " " +
            quoted(out / "bench_cli.control.log") + " -d " + quoted(db) + " -p");
    BOOST_REQUIRE_MESSAGE(stats.status == 0, stats.output);
    BOOST_CHECK(fs::exists(work / "bench.pdf"));
    BOOST_CHECK_GT(fs::file_size(work / "bench.pdf"), 1000u);

    BOOST_CHECK_EQUAL(query(db,
                            "SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                            "GROUP BY p.name ORDER BY p.name"),
                      "control_ompl::control::SST|3\ngeometric_TrimFMT|3\ngeometric_ompl::geometric::RRTstar|3\n");
    const std::string columns = query(db, "SELECT name FROM pragma_table_info('runs')");
    for (const char *column : {"energy", "travel_time", "shots", "inversions", "plan_consistent", "goal_distance"})
        BOOST_CHECK_MESSAGE(columns.find(std::string("\n") + column + "\n") != std::string::npos, column);
    // plots.py reads the glider columns under the names the database has, and its cost panel draws the
    // objective's column (energy here), not the solution length.
    std::string expected;
    std::vector<std::string> names;
    for (const auto &info : ompl::glider::runColumns())
        names.push_back(ompl::glider::databaseColumn(info.column));
    std::sort(names.begin(), names.end());
    for (const auto &name : names)
    {
        BOOST_CHECK_MESSAGE(columns.find("\n" + name + "\n") != std::string::npos, name);
        expected += (expected.empty() ? "" : " ") + name;
    }
    const Result plotted =
        run("cd " + quoted(work) +
            " && MPLBACKEND=Agg /usr/bin/python3 -c \"import sys; sys.path.insert(0, "
            "sys.argv[1]); from ompl_glider import plots; print(' '.join(sorted(plots.RUN_COLUMNS))); "
            "fig = plots.benchmark_figures(sys.argv[2])[0][1]; print(fig.axes[2].get_ylabel())\" " +
            quoted(OMPL_GLIDER_SOURCE_DIR) + " " + quoted(db));
    BOOST_REQUIRE_MESSAGE(plotted.status == 0, plotted.output);
    BOOST_CHECK_EQUAL(plotted.output, expected + "\nenergy (J)\n");
    // Every runs column plots.py reads by name (the glider ones, each objective's, OMPL's own) is one this benchmark
    // wrote (tests/python/test_plots.py checks that plots.py reads the runs table by no other name).
    const Result read =
        run("MPLBACKEND=Agg /usr/bin/python3 -c \"import sys; sys.path.insert(0, sys.argv[1]); from ompl_glider "
            "import plots; print('\\n'.join(sorted(set(plots.RUN_COLUMNS) | "
            "set(plots.OBJECTIVE_COLUMN.values()) | set(plots.OMPL_RUN_COLUMNS))))\" " +
            quoted(OMPL_GLIDER_SOURCE_DIR));
    BOOST_REQUIRE_MESSAGE(read.status == 0, read.output);
    std::istringstream readNames(read.output);
    std::size_t readCount = 0;
    for (std::string name; std::getline(readNames, name); ++readCount)
        BOOST_CHECK_MESSAGE(columns.find("\n" + name + "\n") != std::string::npos,
                            "plots.py reads runs column '" << name << "', which the benchmark does not write");
    BOOST_CHECK_EQUAL(readCount, ompl::glider::runColumns().size() + 2);
    const Result cli = run("cd " + quoted(OMPL_GLIDER_SOURCE_DIR) +
                           " && MPLBACKEND=Agg /usr/bin/python3 -m ompl_glider "
                           "plot " +
                           quoted(db) + " --out " + quoted(work / "db_plots"));
    BOOST_REQUIRE_MESSAGE(cli.status == 0, cli.output);
    BOOST_CHECK(fs::exists(work / "db_plots" / "benchmark_bench_cli.png"));
    BOOST_CHECK_EQUAL(query(db,
                            "SELECT DISTINCT version, ompl_version, scenario, flow_type, objective FROM "
                            "experiments"),
                      "OMPL 1.5.2|1.5.2|bench_cli|uniform|energy\n");
    // TrimFMT solves this well within the limit: every run has an energy, shots and a plan that re-integrates.
    BOOST_CHECK_EQUAL(query(db,
                            "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE "
                            "p.name = 'geometric_TrimFMT' AND solved = 1 AND energy > 0 AND plan_consistent = 1 "
                            "AND shots > 0"),
                      "3\n");
    // Every solved run, of any planner, has the glider properties.
    BOOST_CHECK_EQUAL(query(db,
                            "SELECT COUNT(*) FROM runs WHERE solved = 1 AND (energy IS NULL OR travel_time IS "
                            "NULL OR inversions IS NULL OR plan_consistent IS NULL)"),
                      "0\n");
}

BOOST_AUTO_TEST_CASE(shards_merge_into_the_runs_of_one_benchmark)
{
    std::string text = scenarioText;
    text.replace(text.find("[TrimFMT, ompl::control::SST, ompl::geometric::RRTstar]"), 55, "[TrimFMT]");
    const fs::path scenario = writeScenario("bench_shards.yaml", text);
    const fs::path out = work / "shards";
    fs::remove_all(out);
    for (const char *shard : {"0/2", "1/2"})
    {
        const Result r = run(benchmarkCommand(scenario, out, std::string(" --shard ") + shard));
        BOOST_REQUIRE_MESSAGE(r.status == 0, r.output);
    }
    BOOST_REQUIRE(fs::exists(out / "bench_cli.geometric.shard-0-of-2.log"));
    BOOST_REQUIRE(fs::exists(out / "bench_cli.geometric.shard-1-of-2.log"));
    BOOST_CHECK(!fs::exists(out / "bench_cli.control.shard-0-of-2.log"));
    const fs::path db = work / "shards.db";
    fs::remove(db);
    const Result stats = run("ompl_benchmark_statistics " + quoted(out / "bench_cli.geometric.shard-0-of-2.log") + " " +
                             quoted(out / "bench_cli.geometric.shard-1-of-2.log") + " -d " + quoted(db));
    BOOST_REQUIRE_MESSAGE(stats.status == 0, stats.output);
    // Runs 0 and 2 fall to shard 0, run 1 to shard 1.
    BOOST_CHECK_EQUAL(query(db, "SELECT shard, runcount FROM experiments ORDER BY shard"), "0/2|2\n1/2|1\n");
    BOOST_CHECK_EQUAL(query(db, "SELECT COUNT(*) FROM runs"), "3\n");
}

BOOST_AUTO_TEST_CASE(bad_input_is_one_line_and_exit_code_one)
{
    std::string text = scenarioText;
    text.replace(text.find("ompl::control::SST"), 18, "ompl::control::SSTT");
    const fs::path unknown = writeScenario("bench_unknown.yaml", text);
    const Result r = run(benchmarkCommand(unknown, work / "none"));
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK_NE(r.output.find("unknown planner 'ompl::control::SSTT'"), std::string::npos);
    BOOST_CHECK_NE(r.output.find("ompl::control::SST,"), std::string::npos);  // the known names are listed
    BOOST_CHECK_NE(r.output.find("bench_unknown.yaml:"), std::string::npos);

    const fs::path scenario = writeScenario("bench_cli.yaml", scenarioText);
    for (const char *shard : {"2/2", "x", "1/0"})
    {
        const Result s = run(benchmarkCommand(scenario, work / "none", std::string(" --shard ") + shard));
        BOOST_CHECK_EQUAL(s.status, 1);
        BOOST_CHECK_NE(s.output.find("--shard"), std::string::npos);
    }

    std::string badParam = scenarioText;
    badParam.replace(badParam.find("num_positions: 120"), 18, "num_position: 120");
    const fs::path param = writeScenario("bench_param.yaml", badParam);
    const Result p = run(benchmarkCommand(param, work / "none"));
    BOOST_CHECK_EQUAL(p.status, 1);
    BOOST_CHECK_NE(p.output.find("'num_position'"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(memory_limit_refuses_a_graph_up_front)
{
    // benchmark.memory_limit_mb reaches the planners' own estimates: 20000 positions of 4 attitudes need about
    // 15 MB, over a limit of 8 MB, so the run is refused before sampling, with the estimate, and recorded as failed.
    std::string text = scenarioText;
    auto change = [&text](const std::string &from, const std::string &to)
    { text.replace(text.find(from), from.size(), to); };
    change("sampler: random, num_positions: 120", "num_positions: 20000");
    change("planners: [TrimFMT, ompl::control::SST, ompl::geometric::RRTstar]", "planners: [TrimFMT]");
    change("runs: 3", "runs: 1");
    change("memory_limit_mb: 2048", "memory_limit_mb: 8");
    const fs::path scenario = writeScenario("bench_memory.yaml", text);
    const fs::path out = work / "memory";
    fs::remove_all(out);
    const auto start = std::chrono::steady_clock::now();
    const Result r = run(benchmarkCommand(scenario, out));
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5.0);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.output.find("more than the memory limit of 8 MB (benchmark.memory_limit_mb)"), std::string::npos);
    BOOST_CHECK(fs::exists(out / "bench_cli.geometric.log"));
}
