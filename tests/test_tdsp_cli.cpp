// `ompl_glider tdsp` end to end: the issue's example gives the pinned output, the bundled 3x3 grid its looping
// path, and every class of bad graph a one-line error naming the edge or node, a non-zero exit and no output file.
#define BOOST_TEST_MODULE tdsp_cli
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace
{
    const std::string dataDir = std::string(OMPL_GLIDER_SOURCE_DIR) + "/tests/data/tdsp/";
    const std::string workDir = std::string(OMPL_GLIDER_BINARY_DIR) + "/tdsp_cli_test/";

    std::string slurp(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    struct Run
    {
        int status;
        std::string err;
    };

    Run runTdsp(const std::string &graph, const std::string &out, const std::string &extra = "")
    {
        fs::create_directories(workDir);
        const std::string errFile = workDir + "stderr.txt";
        const std::string cmd = std::string("'") + OMPL_GLIDER_CLI + "' tdsp --graph '" + graph + "' --out '" + out +
                                "' " + extra + " > /dev/null 2> '" + errFile + "'";
        const int status = std::system(cmd.c_str());
        return {status, slurp(errFile)};
    }

    /** Write \a text as a graph file and expect the command to refuse it with a message containing \a needle. */
    void expectRejected(const std::string &name, const std::string &text, const std::string &needle)
    {
        BOOST_TEST_CONTEXT(name)
        {
            fs::create_directories(workDir);
            const std::string graph = workDir + name + ".json", out = workDir + name + ".result.json";
            std::ofstream(graph) << text;
            fs::remove(out);
            const Run r = runTdsp(graph, out);
            BOOST_TEST(r.status != 0);
            BOOST_TEST(!fs::exists(out));
            BOOST_TEST(r.err.find(needle) != std::string::npos, "stderr: " << r.err);
            BOOST_TEST(r.err.find(graph) != std::string::npos, "stderr names the file: " << r.err);
            // One line.
            BOOST_TEST(!r.err.empty());
            BOOST_TEST(r.err.find('\n') == r.err.size() - 1, "stderr: " << r.err);
        }
    }

    std::string withEdges(const std::string &edges, const std::string &rest = "")
    {
        return R"({"nodes": ["s0", "s1"], "goals": ["s1"], "edges": [)" + edges + "]" + rest + "}";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(issue_example_gives_the_pinned_output)
{
    const std::string out = workDir + "example_5_2.result.json";
    fs::remove(out);
    const Run r = runTdsp(dataDir + "example_5_2.json", out);
    BOOST_REQUIRE_EQUAL(r.status, 0);
    json result = json::parse(slurp(out));
    BOOST_TEST(result["solve_seconds"].is_number());
    BOOST_TEST(result["solve_seconds"].get<double>() >= 0.0);
    result.erase("solve_seconds");
    const json expected = json::parse(R"({
        "converged": true, "iterations": 4,
        "travel_time": {"s0": {"times": [0, 0.3, 1.9, 3.5], "values": [5.1, 4.4, 2.8, 1.2]},
                        "s1": {"times": [0], "values": [0]}},
        "policy": {"s0": {"times": [0, 0.3, 3.5], "next": ["s1", "s0", "s1"]},
                   "s1": {"times": [0], "next": [null]}},
        "queries": [{"from": "s0", "departure": 0.3, "travel_time": 4.4, "arrival": 4.7,
                     "path": ["s0", "s0", "s0", "s1"], "times": [0.3, 1.9, 3.5, 4.7]}],
        "departure_windows": [{"from": "s0", "earliest": 0, "latest": 10, "best_departure": 3.5,
                               "travel_time": 1.2}]})");
    BOOST_TEST(result == expected, "got " << result.dump());
    // Key order as pinned.
    const std::string text = slurp(out);
    BOOST_TEST(text.find("\"converged\"") < text.find("\"iterations\""));
    BOOST_TEST(text.find("\"travel_time\"") < text.find("\"policy\""));
    BOOST_TEST(text.find("\"policy\"") < text.find("\"queries\""));
}

BOOST_AUTO_TEST_CASE(grid_example_and_unreachable_answers)
{
    const std::string out = workDir + "grid_3x3.result.json";
    BOOST_REQUIRE_EQUAL(runTdsp(dataDir + "grid_3x3.json", out).status, 0);
    const json result = json::parse(slurp(out));
    BOOST_TEST(result["converged"].get<bool>());
    const json &q = result["queries"];
    BOOST_REQUIRE_EQUAL(q.size(), 3u);
    BOOST_TEST(q[0]["travel_time"].get<double>() == 12.0);
    BOOST_TEST(q[0]["path"] == json::parse(R"(["s1","s4","s5","s2","s1","s4","s5","s2","s1","s4","s5","s6","s9"])"));
    BOOST_TEST(q[2]["path"] == json::parse(R"(["s5","s6","s9"])"));
    BOOST_TEST(result["departure_windows"][0]["best_departure"].get<double>() == 8.0);
    BOOST_TEST(result["departure_windows"][0]["travel_time"].get<double>() == 4.0);

    // Unreachable: null travel time and arrival, an empty path, null pieces in the PF and the policy.
    const std::string graph = workDir + "unreachable.json", out2 = workDir + "unreachable.result.json";
    std::ofstream(graph) << R"({"nodes": ["a", "g", "lost"], "goals": ["g"],
        "edges": [{"from": "a", "to": "g", "times": [2, 4], "values": [1, null]}],
        "queries": [{"from": "a", "departure": 5}, {"from": "lost", "departure": 0}, {"from": "g", "departure": 1},
                    {"from": "a", "departure": 2}],
        "departure_windows": [{"from": "lost", "earliest": 0, "latest": 1}]})";
    BOOST_REQUIRE_EQUAL(runTdsp(graph, out2).status, 0);
    const json u = json::parse(slurp(out2));
    BOOST_TEST(u["travel_time"]["a"] == json::parse(R"({"times": [0, 2, 4], "values": [null, 1, null]})"));
    BOOST_TEST(u["travel_time"]["lost"] == json::parse(R"({"times": [0], "values": [null]})"));
    BOOST_TEST(u["policy"]["a"] == json::parse(R"({"times": [0, 2, 4], "next": [null, "g", null]})"));
    BOOST_TEST(u["queries"][0]["travel_time"].is_null());
    BOOST_TEST(u["queries"][0]["arrival"].is_null());
    BOOST_TEST(u["queries"][0]["path"].empty());
    BOOST_TEST(u["queries"][1]["travel_time"].is_null());
    BOOST_TEST(u["queries"][2]["travel_time"].get<double>() == 0.0);
    BOOST_TEST(u["queries"][2]["path"] == json::parse(R"(["g"])"));
    BOOST_TEST(u["queries"][3]["arrival"].get<double>() == 3.0);
    BOOST_TEST(u["departure_windows"][0]["best_departure"].is_null());
    BOOST_TEST(u["departure_windows"][0]["travel_time"].is_null());
}

BOOST_AUTO_TEST_CASE(bad_graphs_are_refused)
{
    const std::string ok = R"({"from": "s0", "to": "s1", "times": [0], "values": [1]})";
    expectRejected("unknown_node", withEdges(R"({"from": "s0", "to": "s9", "times": [0], "values": [1]})"),
                   "edges[0] (s0 -> s9): to: unknown node 's9'");
    expectRejected("non_ascending",
                   withEdges(ok + R"(, {"from": "s0", "to": "s0", "times": [0, 2, 2], "values": [1, 2, 3]})"),
                   "edges[1] (s0 -> s0): times not strictly ascending");
    expectRejected("negative_time", withEdges(R"({"from": "s0", "to": "s1", "times": [-1], "values": [1]})"),
                   "edges[0] (s0 -> s1): times[0] is negative");
    expectRejected("zero_travel_time", withEdges(R"({"from": "s0", "to": "s1", "times": [0], "values": [0]})"),
                   "edges[0] (s0 -> s1): values[0] = 0: travel times must be > 0");
    expectRejected("negative_travel_time",
                   withEdges(R"({"from": "s0", "to": "s1", "times": [0, 1], "values": [2, -1]})"),
                   "values[1] = -1: travel times must be > 0");
    expectRejected("length_mismatch", withEdges(R"({"from": "s0", "to": "s1", "times": [0, 1], "values": [2]})"),
                   "edges[0] (s0 -> s1): 2 times but 1 values");
    expectRejected("no_goals", R"({"nodes": ["s0"], "goals": [], "edges": []})", "goals: no goals");
    expectRejected("unknown_goal", R"({"nodes": ["s0"], "goals": ["x"], "edges": []})",
                   "goals[0]: goal: unknown node 'x'");
    expectRejected("query_unknown_node", withEdges(ok, R"(, "queries": [{"from": "s7", "departure": 0}])"),
                   "queries[0]: from: unknown node 's7'");
    expectRejected("window_unknown_node",
                   withEdges(ok, R"(, "departure_windows": [{"from": "zz", "earliest": 0, "latest": 1}])"),
                   "departure_windows[0]: from: unknown node 'zz'");
    expectRejected("window_reversed",
                   withEdges(ok, R"(, "departure_windows": [{"from": "s0", "earliest": 3, "latest": 1}])"),
                   "departure_windows[0]: latest is before earliest");
    expectRejected("duplicate_node", R"({"nodes": ["s0", "s0"], "goals": ["s0"], "edges": []})",
                   "nodes[1]: node 's0' is listed twice");
    expectRejected("typo_key", withEdges(ok, R"(, "querys": [])"), "unknown key 'querys'");
    expectRejected("missing_values", withEdges(R"({"from": "s0", "to": "s1", "times": [0]})"), "missing key 'values'");
    // Errors give the line where the offending element starts.
    expectRejected("line_number",
                   "{\"nodes\": [\"s0\", \"s1\"],\n \"goals\": [\"s1\"],\n \"edges\": [\n  " + ok +
                       ",\n  {\"from\": \"s1\",\n   \"to\": \"s0\", \"times\": [0], \"values\": [-2]}]}",
                   "line_number.json:5: edges[1] (s1 -> s0): values[0] = -2");
    expectRejected("syntax", "{\"nodes\": [\"s0\",", "parse error");
    // A missing input file is refused the same way.
    const std::string out = workDir + "missing.result.json";
    fs::remove(out);
    const Run r = runTdsp(workDir + "does_not_exist.json", out);
    BOOST_TEST(r.status != 0);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(r.err.find("cannot read") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(resolution_and_breakpoint_budget)
{
    // --resolution 0.25: 5.1 -> 5.25, 1.2 -> 1.25, 1.6 -> 1.75 (rounded up), exact on the lattice. From 0, two
    // self-loops now reach 3.5 exactly: 1.75 + 1.75 + 1.25 = 4.75 beats 5.25.
    const std::string out = workDir + "example_quantized.result.json";
    BOOST_REQUIRE_EQUAL(runTdsp(dataDir + "example_5_2.json", out, "--resolution 0.25").status, 0);
    const json r = json::parse(slurp(out));
    BOOST_TEST(r["travel_time"]["s0"]["values"][0].get<double>() == 4.75);
    BOOST_TEST(r["departure_windows"][0]["travel_time"].get<double>() == 1.25);

    const std::string bad = workDir + "example_bad_resolution.result.json";
    fs::remove(bad);
    Run run = runTdsp(dataDir + "example_5_2.json", bad, "--resolution 0.3");
    BOOST_TEST(run.status != 0);
    BOOST_TEST(!fs::exists(bad));
    BOOST_TEST(run.err.find("must be a power of two") != std::string::npos, run.err);

    run = runTdsp(dataDir + "grid_3x3.json", bad, "--max-breakpoints 5");
    BOOST_TEST(run.status != 0);
    BOOST_TEST(!fs::exists(bad));
    BOOST_TEST(run.err.find("outgrew 5 breakpoints") != std::string::npos, run.err);
    BOOST_TEST(run.err.find("--resolution") != std::string::npos, run.err);
}
