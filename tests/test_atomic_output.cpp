// Issue 10: an interrupted run leaves result.json either as it was or complete, never torn, and SIGINT stops a
// run cleanly: the best solution so far is written and the command says so.
#define BOOST_TEST_MODULE atomic_output
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include "ReliabilityTestSupport.hpp"

namespace
{
    using namespace reliability;

    /** A run that spends seconds building its graph and planning (many samples), so that kills land mid-way. */
    std::string slowScenario()
    {
        return smallScenario("planner: {name: TrimFMT, time_limit_s: 30, seed: 3, params: {num_positions: 3000}}\n");
    }

    /** The outputs a plan run writes. */
    const std::vector<std::string> outputs{"result.json", "summary.txt", "flow_samples.json"};
}  // namespace

BOOST_AUTO_TEST_CASE(killed_runs_leave_the_old_file_or_a_whole_new_one)
{
    const fs::path dir = scratch("atomic_kill");
    writeFile(dir / "scenario.yaml", slowScenario());
    // A complete earlier run supplies the "old" files; each killed run must leave them or whole replacements.
    writeFile(dir / "quick.yaml", smallScenario());
    const RunResult first = runCli({"plan", "quick.yaml", "--out", "out", "--quiet"}, dir);
    BOOST_REQUIRE_MESSAGE(first.exitCode == 0, first.err);
    std::map<std::string, std::string> old;
    for (const auto &name : outputs)
        old[name] = readFile(dir / "out" / name);
    int untouched = 0, replaced = 0;
    // Kill times from process start through graph building and search to the writing of the outputs.
    for (const double at : {0.02, 0.1, 0.3, 0.6, 1.0, 1.5, 2.2, 3.0})
    {
        BOOST_TEST_CONTEXT("SIGKILL after " << at << " s")
        {
            runCli({"plan", "scenario.yaml", "--out", "out", "--quiet"}, dir, at, SIGKILL);
            for (const auto &name : outputs)
            {
                const std::string now = readFile(dir / "out" / name);
                if (now == old[name])
                {
                    ++untouched;
                    continue;
                }
                ++replaced;
                if (name != "summary.txt")
                    BOOST_CHECK_NO_THROW(nlohmann::json::parse(now));
                else
                    BOOST_TEST(now.find("plan (TrimFMT)") != std::string::npos);
                old[name] = now;
            }
        }
    }
    BOOST_TEST(untouched > 0);  // some kills landed before the writing, as intended
}

BOOST_AUTO_TEST_CASE(sigint_keeps_the_best_solution_and_says_so)
{
    const fs::path dir = scratch("atomic_sigint");
    writeFile(dir / "scenario.yaml", slowScenario());
    // 30 s limit, interrupted after 2 s: the run must stop promptly and write what it has.
    const RunResult r = runCli({"plan", "scenario.yaml", "--out", "out", "--quiet"}, dir, 2.0, SIGINT);
    BOOST_TEST(r.exitCode == 130, "exit " << r.exitCode << ", stderr: " << r.err);
    BOOST_TEST(r.seconds < 2.0 + 1.5);
    BOOST_TEST(r.err.find("ompl_glider plan: interrupted; ") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("result.json") != std::string::npos, r.err);
    const nlohmann::json result = nlohmann::json::parse(readFile(dir / "out" / "result.json"));
    // Either the search had already finished (solved, not interrupted), or it was cut short: then the best partial
    // chain is kept, marked approximate, or, stopped before any chain existed, the plan is a failure with a reason.
    const bool solved = result["solved"].get<bool>();
    BOOST_TEST((result["stats"]["interrupted"].get<double>() == 1.0 || solved));
    if (!solved)
    {
        BOOST_TEST(!result["failure_reason"].get<std::string>().empty());
        const bool kept = result["approximate"].get<bool>();
        BOOST_TEST((r.err.find(kept ? "kept the best solution so far" : "no solution had been found yet") !=
                    std::string::npos),
                   r.err);
    }
    for (const auto &entry : fs::directory_iterator(dir / "out"))
        BOOST_TEST(entry.path().filename().string().find(".tmp.") == std::string::npos);
}
