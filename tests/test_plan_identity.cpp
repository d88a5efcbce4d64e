// Issue 28, "nothing changes for users": every scenario in scenarios/ plans, through the command, with the same seed
// and a deterministic budget, to the energy, duration, solved flag and waypoint count recorded in
// tests/data/plan_identity.json (energy and duration to 1e-9 relative). A refactoring that moves a plan fails here,
// naming the scenario and the figure.
//
// The scenarios' own budgets end on the clock, so each run here replaces them with one that ends on a count: TrimFMT
// plans one batch (max_batches) under a limit far above its solve time; the graph planners take time_limit_s=0, so
// no build is fitted to a measured cost and no build budget cuts the partitions, and their partitions, cells and
// samples are set small enough for the whole test to run in a few minutes. The baseline holds these settings beside
// the figures; a run whose settings differ from the baseline's is an error, not a comparison.
//
// Regenerate the baseline (after a change that is meant to move plans, saying which and why):
//     build/tests/test_plan_identity -- --regenerate
// which plans every run and rewrites tests/data/plan_identity.json in the source tree (docs/reliability.md).
#define BOOST_TEST_MODULE plan_identity
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>
#include "ReliabilityTestSupport.hpp"

namespace
{
    using namespace reliability;

    /** One scenario and the settings that make its plan deterministic. */
    struct Run
    {
        /** Path under the source tree. */
        std::string scenario;
        /** --time-limit (s): far above the solve time, so that the count, not the clock, ends the run. */
        double timeLimit;
        /** --set KEY=VALUE overrides, in order. */
        std::vector<std::string> set;
    };

    /** A scenario the test does not plan, with the reason. */
    struct LeftOut
    {
        std::string scenario;
        std::string reason;
    };

    const std::vector<std::string> kOneBatch{"max_batches=1"};
    const std::vector<std::string> kNoFit{"time_limit_s=0"};

    std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string> &more)
    {
        base.insert(base.end(), more.begin(), more.end());
        return base;
    }

    const std::vector<Run> kRuns{
        // TrimFMT: one batch of a few positions (the grid samplers keep their grid, 7.1's made coarser).
        {"scenarios/default.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/examples/geographic_cmems.json", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/examples/grid_seabed.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/examples/islands_and_zones.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/examples/glider_every_vehicle_key.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        // Unsolved in one batch of 150 (two batches take minutes): its approximate plan is compared.
        {"scenarios/real_glorys_rockall_slocum.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/real_hycom_hatteras_abyssal_glider.yaml", 600, with(kOneBatch, {"num_positions=80"})},
        {"scenarios/real_hycom_hatteras_deep_seaglider.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/real_hycom_hatteras_deep_slocum.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/real_hycom_hatteras_east_glider.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/real_hycom_hatteras_glider.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/real_hycom_hatteras_midwater_glider.yaml", 600, with(kOneBatch, {"num_positions=80"})},
        {"scenarios/seaglider_eac.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/slocum_g2_200m_eac.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_3_4_sawtooth.yaml", 900, kOneBatch},
        {"scenarios/thesis_4_4_1_opposing_current.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_4_2_dunes_2.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_4_2_dunes_3.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_4_3_source_sink_island.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_4_4_taylor_green_500_250.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_4_4_4_taylor_green_500_500.yaml", 600, with(kOneBatch, {"num_positions=150"})},
        {"scenarios/thesis_7_1_eac.yaml", 600, with(kOneBatch, {"grid_spacing_m=4000,4000,200"})},
        // The graph planners: no fit to a measured cost (time_limit_s=0), fewer partitions, cells and samples.
        {"scenarios/examples/asv_time_window.yaml", 600, with(kNoFit, {"partitions=24"})},
        {"scenarios/real_hfradar_maracoos_asv.yaml", 600, kNoFit},
        {"scenarios/thesis_5_5_2_prm_taylor_green.yaml", 600, with(kNoFit, {"samples=100", "partitions=10"})},
        {"scenarios/thesis_5_5_2_prm_taylor_green_t12.yaml", 600, with(kNoFit, {"samples=100", "partitions=10"})},
        {"scenarios/thesis_5_5_2_prm_taylor_green_t25.yaml", 600, with(kNoFit, {"samples=100", "partitions=10"})},
        {"scenarios/thesis_6_3_1_asv_vortex.yaml", 600, with(kNoFit, {"partitions=12"})},
        {"scenarios/thesis_6_3_1_asv_vortex_best_departure.yaml", 600, with(kNoFit, {"partitions=12"})},
        {"scenarios/thesis_6_3_2_glider_vortex.yaml", 600, with(kNoFit, {"partitions=10"})},
        {"scenarios/thesis_7_2_asv_eac.yaml", 600, with(kNoFit, {"partitions=10", "cells=5,10"})},
        {"scenarios/thesis_7_2_asv_eac_frozen_day0.yaml", 600, with(kNoFit, {"partitions=10", "cells=5,10"})},
        {"scenarios/thesis_7_2_asv_eac_frozen_day9.yaml", 600, with(kNoFit, {"partitions=10", "cells=5,10"})},
        {"scenarios/thesis_7_3_rrt_no_obstacles.yaml", 600, with(kNoFit, {"partitions=20", "rrt_samples=200"})},
        {"scenarios/thesis_7_3_rrt_obstacles.yaml", 600, with(kNoFit, {"partitions=20", "rrt_samples=200"})},
        // Every setting derived from the scenario, the fit to the time limit aside.
        {"scenarios/zermelo_bryson_ho_shear_asv.yaml", 600, kNoFit},
    };

    const std::vector<LeftOut> kLeftOut{};

    constexpr double kRelativeTolerance = 1e-9;

    const fs::path kSource(OMPL_GLIDER_SOURCE_DIR);
    const fs::path kBaseline = kSource / "tests" / "data" / "plan_identity.json";

    bool regenerating()
    {
        const auto &suite = boost::unit_test::framework::master_test_suite();
        for (int i = 1; i < suite.argc; ++i)
            if (std::string(suite.argv[i]) == "--regenerate")
                return true;
        return false;
    }

    nlohmann::json settingsOf(const Run &run)
    {
        return {{"scenario", run.scenario}, {"time_limit_s", run.timeLimit}, {"set", run.set}};
    }

    /** The figures of \a run's plan: planned through the command into a scratch directory. */
    nlohmann::json plan(const Run &run, const fs::path &dir, std::size_t index)
    {
        const std::string out = "run_" + std::to_string(index);
        std::vector<std::string> args{"plan", (kSource / run.scenario).string(), "--out", out, "--quiet",
                                      "--no-plots", "--no-page", "--time-limit", std::to_string(run.timeLimit)};
        for (const auto &kv : run.set)
        {
            args.push_back("--set");
            args.push_back(kv);
        }
        const RunResult r = runCli(args, dir);
        const fs::path result = dir / out / "result.json";
        BOOST_REQUIRE_MESSAGE(fs::exists(result),
                              run.scenario << ": no result.json (exit " << r.exitCode << "): " << r.err);
        const nlohmann::json j = nlohmann::json::parse(readFile(result));
        nlohmann::json figures = settingsOf(run);
        figures["planner"] = j.at("planner");
        figures["solved"] = j.at("solved");
        figures["energy_J"] = j.at("energy_J");
        figures["duration_s"] = j.at("duration_s");
        figures["waypoints"] = j.at("waypoints").size();
        figures["plan_seconds"] = r.seconds;
        BOOST_TEST_MESSAGE(run.scenario << ": " << figures.dump());
        fs::remove_all(dir / out);
        return figures;
    }

    bool sameTo(double a, double b)
    {
        return a == b || std::abs(a - b) <= kRelativeTolerance * std::max(std::abs(a), std::abs(b));
    }

    std::vector<fs::path> scenarioFiles()
    {
        std::vector<fs::path> files;
        for (const auto &entry : fs::recursive_directory_iterator(kSource / "scenarios"))
        {
            const std::string ext = entry.path().extension().string();
            if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml" || ext == ".json"))
                files.push_back(fs::relative(entry.path(), kSource));
        }
        std::sort(files.begin(), files.end());
        return files;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_scenario_is_planned_or_left_out_with_a_reason)
{
    std::multiset<std::string> listed;
    for (const auto &run : kRuns)
        listed.insert(run.scenario);
    for (const auto &out : kLeftOut)
    {
        listed.insert(out.scenario);
        BOOST_TEST(!out.reason.empty(), out.scenario << " is left out without a reason");
    }
    const auto files = scenarioFiles();
    BOOST_TEST(files.size() >= 30u);
    for (const auto &file : files)
        BOOST_TEST(listed.count(file.string()) == 1u,
                   file.string() << " is listed " << listed.count(file.string()) << " times (planned or left out)");
    for (const auto &name : listed)
        BOOST_TEST(fs::exists(kSource / name), name << " is listed but not in scenarios/");
}

BOOST_AUTO_TEST_CASE(every_plan_matches_the_baseline)
{
    const fs::path dir = scratch("plan_identity");
    if (regenerating())
    {
        nlohmann::json runs = nlohmann::json::array();
        for (std::size_t i = 0; i < kRuns.size(); ++i)
        {
            nlohmann::json figures = plan(kRuns[i], dir, i);
            figures.erase("plan_seconds");
            runs.push_back(figures);
        }
        nlohmann::json leftOut = nlohmann::json::array();
        for (const auto &out : kLeftOut)
            leftOut.push_back({{"scenario", out.scenario}, {"reason", out.reason}});
        const nlohmann::json baseline{{"format", "ompl_glider.plan_identity"},
                                      {"relative_tolerance", kRelativeTolerance},
                                      {"runs", runs},
                                      {"left_out", leftOut}};
        writeFile(kBaseline, baseline.dump(2) + "\n");
        BOOST_TEST_MESSAGE("wrote " << kBaseline.string());
        return;
    }

    BOOST_REQUIRE_MESSAGE(fs::exists(kBaseline), kBaseline.string() << " is missing (see --regenerate)");
    const nlohmann::json baseline = nlohmann::json::parse(readFile(kBaseline));
    const nlohmann::json &expected = baseline.at("runs");
    BOOST_REQUIRE_MESSAGE(expected.size() == kRuns.size(), "the baseline has " << expected.size()
                                                                                << " runs, the test " << kRuns.size()
                                                                                << ": regenerate it");
    double total = 0.0;
    for (std::size_t i = 0; i < kRuns.size(); ++i)
    {
        const Run &run = kRuns[i];
        const nlohmann::json &want = expected[i];
        BOOST_TEST_CONTEXT(run.scenario)
        {
            // Same settings, or the comparison means nothing.
            const nlohmann::json settings = settingsOf(run);
            BOOST_TEST(want.at("scenario") == settings.at("scenario"));
            BOOST_TEST(want.at("time_limit_s") == settings.at("time_limit_s"));
            BOOST_TEST(want.at("set") == settings.at("set"), "settings differ from the baseline's: regenerate it");
            const nlohmann::json got = plan(run, dir, i);
            total += got.at("plan_seconds").get<double>();
            BOOST_TEST(got.at("planner") == want.at("planner"));
            BOOST_TEST(got.at("solved").get<bool>() == want.at("solved").get<bool>(),
                       "solved flag moved: " << got.at("solved") << " against the baseline's " << want.at("solved"));
            BOOST_TEST(
                got.at("waypoints").get<std::size_t>() == want.at("waypoints").get<std::size_t>(),
                "waypoint count moved: " << got.at("waypoints") << " against the baseline's " << want.at("waypoints"));
            for (const char *figure : {"energy_J", "duration_s"})
            {
                const double a = got.at(figure).get<double>(), b = want.at(figure).get<double>();
                BOOST_TEST(sameTo(a, b), figure << " moved: " << a << " against the baseline's " << b);
            }
        }
    }
    BOOST_TEST_MESSAGE("planned " << kRuns.size() << " scenarios in " << total << " s");
}
