// PFTDSP timings on the thesis scenarios: graph building, policy solve and synthesis, next to the thesis's MATLAB
// figures (5.5.2: 583 s to solve; 7.2: 440.77 s discrete + 642.26 s continuous). Same-run baselines: graph building
// on one thread (ratio against all threads) and the thesis's own schedule-following synthesis (ratio of time and
// of T_sigma against the default policy-guided synthesis).
//
//   bench_pftdsp [SCENARIO.yaml ...]     (default: the 5.5.2, 6.3.1 and 7.2 scenarios)
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>
#include "ompl_glider/io/PftdspSolve.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;

namespace
{
    double stat(const Plan &plan, const char *key)
    {
        const auto it = plan.stats.find(key);
        return it == plan.stats.end() ? 0.0 : it->second;
    }

    struct Thesis
    {
        const char *what;
        double seconds;
    };
}  // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i)
        paths.push_back(argv[i]);
    if (paths.empty())
        for (const char *name : {"thesis_5_5_2_prm_taylor_green", "thesis_6_3_1_asv_vortex", "thesis_7_2_asv_eac"})
            paths.push_back(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const std::map<std::string, Thesis> thesis{{"thesis-5.5.2-prm-taylor-green", {"policy solve", 583.0}},
                                               {"thesis-6.3.1-asv-vortex", {"(no timing given)", 0.0}},
                                               {"thesis-7.2-asv-eac", {"discrete 440.77 s + continuous", 642.26}}};
    std::printf("hardware threads: %u\n", std::thread::hardware_concurrency());
    for (const auto &path : paths)
    {
        const Scenario scenario = loadScenario(path);
        SolveOptions options;
        options.timeLimit = 3600.0;
        const Plan plan = solvePftdspScenario(scenario, options);
        std::printf("\n%s: %s, T_Lambda %.3f s, T_sigma %.3f s\n", scenario.name.c_str(),
                    plan.solved ? "solved" : ("FAILED: " + plan.failureReason).c_str(),
                    plan.discrete ? plan.discrete->travelTimeS : 0.0, plan.duration());
        std::printf("  graph %.0f nodes %.0f edges %.0f partitions %.0f pieces, %.0f integrations\n",
                    stat(plan, "graph_nodes"), stat(plan, "graph_edges"), stat(plan, "graph_partitions"),
                    stat(plan, "graph_pieces"), stat(plan, "graph_integrations"));
        std::printf("  build %.3f s   solve %.4f s (%.0f iterations)   synthesis %.3f s   total %.3f s\n",
                    stat(plan, "build_time_s"), stat(plan, "tdsp_solve_time_s"), stat(plan, "tdsp_iterations"),
                    stat(plan, "synthesis_time_s"), stat(plan, "solve_time_s"));
        if (const auto it = thesis.find(scenario.name); it != thesis.end() && it->second.seconds > 0.0)
            std::printf("  thesis (MATLAB, i5 laptop / 3.1 GHz): %s %.2f s\n", it->second.what, it->second.seconds);

        SolveOptions single = options;
        single.params["threads"] = "1";
        const Plan one = solvePftdspScenario(scenario, single);
        std::printf("  build on 1 thread %.3f s: all threads are %.2fx faster\n", stat(one, "build_time_s"),
                    stat(one, "build_time_s") / std::max(1e-9, stat(plan, "build_time_s")));

        SolveOptions schedule = options;
        schedule.params["synthesis"] = "schedule";
        const Plan thesisSynthesis = solvePftdspScenario(scenario, schedule);
        std::printf(
            "  thesis schedule synthesis: %s, T_sigma %.3f s in %.3f s (policy synthesis: T_sigma x%.4f, "
            "time x%.2f)\n",
            thesisSynthesis.solved ? "solved" : ("failed: " + thesisSynthesis.failureReason).c_str(),
            thesisSynthesis.duration(), stat(thesisSynthesis, "synthesis_time_s"),
            thesisSynthesis.solved ? plan.duration() / thesisSynthesis.duration() : 0.0,
            stat(plan, "synthesis_time_s") / std::max(1e-9, stat(thesisSynthesis, "synthesis_time_s")));
    }
    return 0;
}
