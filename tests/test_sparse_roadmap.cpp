// Issue 28, "a regression": a sparse PRM roadmap (40 samples, radius 3, 5 partitions, shot tolerance 0.05 m) in the
// sweeping Taylor-Green gyre, an ASV at 0.5 m/s from (0.4, 0.4) to (9.0, 5.9), solved at 20cfeac and failed synthesis
// for seeds 1, 2 and 3 since the scale-free defaults, with the horizon and every other setting left to them. Three
// causes, each fixed where it lies (docs/thesis-reproduction-tdsp.md, docs/tdsp.md): the derived horizon spread the
// five partitions over the 163 s travel bound (32.7 s each, while the gyre's cells pass in 31 s); the build stopped at
// the partitions that settle the discrete answer, but the synthesis ran later than that schedule; and the policy's
// walk fell off an unreachable piece by an ulp. The plans go through the command as a user runs them.
#define BOOST_TEST_MODULE sparse_roadmap
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <cmath>
#include <string>
#include "ReliabilityTestSupport.hpp"

namespace
{
    using namespace reliability;

    const double kGoalX = 9.0, kGoalY = 5.9, kTolerance = 0.05;

    std::string scenario(int seed)
    {
        return "name: sparse-prm\n"
               "vehicle: {type: asv, speed_mps: 0.5, max_heading_change_deg: 180}\n"
               "flow: {type: taylor_green_sweeping}\n"
               "bounds: {x: [0, 9.42477796], y: [0, 6.28318531]}\n"
               "start: {x: 0.4, y: 0.4, heading_deg: 0}\n"
               "goal: {x: 9.0, y: 5.9, tolerance_m: 0.05}\n"
               "departure_time_s: 0\n"
               "objective: time\n"
               "planner: {name: PFTDSP, time_limit_s: 120, seed: " +
               std::to_string(seed) +
               ", params: {graph: prm, samples: 40, radius: 3, partitions: 5, shot_tolerance_m: 0.05}}\n";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_sparse_roadmap_plans_with_the_derived_horizon_for_seeds_1_2_3)
{
    const fs::path dir = scratch("sparse_roadmap");
    for (int seed : {1, 2, 3})
    {
        BOOST_TEST_CONTEXT("seed " << seed)
        {
            const std::string name = "seed" + std::to_string(seed);
            writeFile(dir / (name + ".yaml"), scenario(seed));
            const RunResult r =
                runCli({"plan", name + ".yaml", "--out", name, "--quiet", "--no-plots", "--no-page"}, dir);
            BOOST_TEST(r.exitCode == 0, "plan failed: " << r.err);
            const nlohmann::json j = nlohmann::json::parse(readFile(dir / name / "result.json"));
            BOOST_REQUIRE(j.at("solved").get<bool>());
            BOOST_TEST(j.at("failure_reason").get<std::string>().empty());
            const nlohmann::json &stats = j.at("stats");
            // The horizon follows the flow's time scale (a quarter period per partition), not the travel bound.
            const double horizon = stats.at("graph_horizon_s").get<double>();
            BOOST_TEST(horizon < 100.0);
            BOOST_TEST(horizon > 51.0);
            BOOST_TEST(stats.at("graph_partitions").get<double>() == 5.0);

            // The plan reaches the goal: its last waypoint, the integrated path's end and the open-loop replay of
            // its segments in the true flow all lie within the goal's tolerance.
            const auto &last = j.at("waypoints").back();
            BOOST_TEST(std::hypot(last.at("x").get<double>() - kGoalX, last.at("y").get<double>() - kGoalY) <=
                       kTolerance + 1e-9);
            const auto &end = j.at("trajectory").back();
            BOOST_TEST(std::hypot(end[1].get<double>() - kGoalX, end[2].get<double>() - kGoalY) <= kTolerance + 1e-9);
            BOOST_TEST(stats.at("replay_goal_distance_m").get<double>() <= kTolerance + 1e-3);

            // Consistent: the segments join the waypoints end to end in time, the duration is theirs and T_sigma,
            // and the discrete schedule is a walk from the departure.
            const auto &waypoints = j.at("waypoints");
            const auto &segments = j.at("segments");
            BOOST_REQUIRE(!segments.empty());
            BOOST_REQUIRE_EQUAL(waypoints.size(), segments.size() + 1);
            double sum = 0.0;
            for (std::size_t i = 0; i < segments.size(); ++i)
            {
                const double start = segments[i].at("start_time_s").get<double>();
                const double duration = segments[i].at("duration_s").get<double>();
                BOOST_TEST(duration > 0.0);
                BOOST_TEST(std::abs(start - waypoints[i].at("t").get<double>()) <= 1e-9);
                BOOST_TEST(std::abs(start + duration - waypoints[i + 1].at("t").get<double>()) <= 1e-9);
                sum += duration;
            }
            const double duration = j.at("duration_s").get<double>();
            BOOST_TEST(std::abs(sum - duration) <= 1e-9 * duration);
            BOOST_TEST(std::abs(stats.at("t_sigma_s").get<double>() - duration) <= 1e-9 * duration);
            const auto &discrete = j.at("discrete");
            const auto &schedule = discrete.at("schedule_s");
            BOOST_REQUIRE_EQUAL(discrete.at("nodes").size(), schedule.size());
            BOOST_TEST(schedule.front().get<double>() == 0.0);
            BOOST_TEST(std::abs(discrete.at("travel_time_s").get<double>() - schedule.back().get<double>()) <= 1e-9);
            // A trip of 9.6 m at 0.5 m/s through the water, helped and hindered by a 1 m/s gyre.
            BOOST_TEST(duration > 10.0);
            BOOST_TEST(duration < 60.0);
        }
    }
}
