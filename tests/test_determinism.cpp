// Issue 10: the same scenario and seed give a byte-identical result.json, apart from the timing fields, with one
// thread or two, through the command, for the energy-optimal and the time-optimal planner. The run-dependent fields
// are the wall-clock times (stats keys ending in _time_s) and the thread count itself; they are blanked in both
// files before the byte comparison.
#define BOOST_TEST_MODULE determinism
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include "ReliabilityTestSupport.hpp"

namespace
{
    using namespace reliability;

    /** The result.json text with the timing fields and the thread count blanked, re-serialised without any change
        to the other bytes' meaning (nlohmann keeps key order sorted, as the writer does). */
    std::string withoutTiming(const fs::path &path)
    {
        const std::string raw = readFile(path);
        BOOST_REQUIRE(!raw.empty());
        nlohmann::json j = nlohmann::json::parse(raw);
        BOOST_REQUIRE_MESSAGE(j["stats"].contains("solve_time_s"), "result.json has no stats.solve_time_s");
        const std::string timing = "_time_s";
        for (auto &[key, value] : j["stats"].items())
            if (key == "threads" ||
                (key.size() > timing.size() && key.compare(key.size() - timing.size(), timing.size(), timing) == 0))
                value = nullptr;
        return j.dump(1);
    }

    std::string plan(const fs::path &dir, const std::string &name, int threads)
    {
        const RunResult r = runCli({"plan", "scenario.yaml", "--out", name, "--quiet", "--no-plots", "--set",
                                    "threads=" + std::to_string(threads)},
                                   dir);
        BOOST_REQUIRE_MESSAGE(r.exitCode == 0, "plan failed: " << r.err);
        return withoutTiming(dir / name / "result.json");
    }
}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_same_result_for_one_or_two_threads)
{
    const fs::path dir = scratch("determinism");
    // A mildly sheared current, so that the shots differ from pair to pair and a scheduling-dependent order would
    // show; the time limit is far above the solve time so that no run is cut short by the clock.
    writeFile(dir / "scenario.yaml",
              smallScenario("planner: {name: TrimFMT, time_limit_s: 120, seed: 7, params: {num_positions: 120}}\n",
                            "flow: {type: linear_shear, rate: 0.0004, y_range: [-50, 50]}\n"));
    const std::string one = plan(dir, "one", 1);
    const std::string oneAgain = plan(dir, "one_again", 1);
    const std::string two = plan(dir, "two", 2);
    const std::string twoAgain = plan(dir, "two_again", 2);
    BOOST_TEST(one == oneAgain);
    BOOST_TEST(one == two);
    BOOST_TEST(two == twoAgain);
    // The comparison must be about a real plan, not two identical failures.
    BOOST_TEST(nlohmann::json::parse(one)["solved"].get<bool>());
}

BOOST_AUTO_TEST_CASE(time_optimal_plans_are_deterministic_too)
{
    // PFTDSP on a seeded PRM* roadmap in the sweeping Taylor-Green gyre (thesis 5.5.2, smaller): the roadmap's
    // samples, the parallel edge PFs and the branching synthesis must not depend on the thread schedule.
    const fs::path dir = scratch("determinism_pftdsp");
    writeFile(dir / "scenario.yaml",
              "name: small-5.5.2\n"
              "vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}\n"
              "flow: {type: taylor_green_sweeping}\n"
              "bounds: {x: [0, 9.42477796], y: [0, 6.28318531]}\n"
              "start: {x: 0.4, y: 0.4, heading_deg: 0}\n"
              "goal: {x: 9.0, y: 5.9, tolerance_m: 0.05}\n"
              "objective: time\n"
              "planner: {name: PFTDSP, time_limit_s: 120, seed: 1, params: {graph: prm, samples: 60, partitions: 8, "
              "horizon_s: 120, shot_tolerance_m: 0.02}}\n");
    const std::string one = plan(dir, "one", 1);
    const std::string two = plan(dir, "two", 2);
    const std::string twoAgain = plan(dir, "two_again", 2);
    BOOST_TEST(one == two);
    BOOST_TEST(two == twoAgain);
    BOOST_TEST(nlohmann::json::parse(one)["solved"].get<bool>());
}
