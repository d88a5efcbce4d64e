// Trim-based FMT* performance (issue 5), printed as Markdown tables for docs/bench/trim_fmt.md:
//  1. solve time (TrimFMT's first solution is its only one) and energy against the sample count (thesis 4.4.1);
//  2. shots pruned by the reach bound against shots made, as the edge duration limit shrinks;
//  3. wall time with 1 and 2 threads on the same problem (ratio; the plans must be identical);
//  4. random sampling on the 4.3.4 sawtooth problem converging towards the physical lower bound;
//  5. the thesis-7.1 mission (100 km across the EAC) against the thesis's 11.2 hours.
// Usage: bench_trim_fmt [section ...] (default: all); sections: samples pruning threads convergence eac.
#include <chrono>
#include <ompl/util/Console.h>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/steer/Sawtooth.hpp"

using namespace ompl::glider;

namespace
{
    const std::string kScenarios = std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/";

    double stat(const Plan &plan, PlanStat key)
    {
        return plan.stats.get(key, 0.0);
    }

    struct Run
    {
        Plan plan;
        double wall;
    };

    Run run(const Scenario &scenario, const std::map<std::string, std::string> &params, double timeLimit = 600.0)
    {
        SolveOptions options;
        options.params = params;
        options.timeLimit = timeLimit;
        const auto t0 = std::chrono::steady_clock::now();
        Plan plan = solveScenario(scenario, options);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return {std::move(plan), wall};
    }

    void samples()
    {
        const Scenario s = loadScenario(kScenarios + "thesis_4_4_1_opposing_current.yaml");
        std::printf("\n### Solve time and energy against the sample count (4.4.1, random positions, one batch)\n\n");
        std::printf(
            "| N_p | samples | solved | energy J | inversions | shots | solve s | shots/s | time ratio vs "
            "N_p=100 |\n|---|---|---|---|---|---|---|---|---|\n");
        double base = 0.0;
        for (int np : {100, 200, 400, 800})
        {
            const Run r = run(s, {{"num_positions", std::to_string(np)}, {"max_batches", "1"}});
            const double t = stat(r.plan, PlanStat::SolveTime);
            if (base == 0.0)
                base = t;
            std::printf("| %d | %.0f | %s | %.2f | %d | %.0f | %.2f | %.0f | %.2f |\n", np,
                        stat(r.plan, PlanStat::Samples), r.plan.solved ? "yes" : "no", r.plan.energy.total(),
                        r.plan.inversions(), stat(r.plan, PlanStat::Shots), t, stat(r.plan, PlanStat::Shots) / t,
                        t / base);
            std::fflush(stdout);
        }
    }

    void pruning()
    {
        const Scenario s = loadScenario(kScenarios + "thesis_4_4_1_opposing_current.yaml");
        std::printf("\n### Shots pruned by the reach bound against shots made (4.4.1, N_p = 400, one batch)\n\n");
        std::printf(
            "| max edge s | pairs in reach | pruned | shots made | pruned / (pruned + made) | solved | energy "
            "J | solve s |\n|---|---|---|---|---|---|---|---|\n");
        for (double d : {3600.0, 1200.0, 600.0, 400.0})
        {
            const Run r =
                run(s, {{"num_positions", "400"}, {"max_batches", "1"}, {"max_edge_duration_s", std::to_string(d)}});
            const double pruned = stat(r.plan, PlanStat::Pruned), shots = stat(r.plan, PlanStat::Shots);
            std::printf("| %.0f | %.0f | %.0f | %.0f | %.3f | %s | %.2f | %.2f |\n", d,
                        stat(r.plan, PlanStat::CandidatePairs), pruned, shots, pruned / (pruned + shots),
                        r.plan.solved ? "yes" : "no", r.plan.energy.total(), stat(r.plan, PlanStat::SolveTime));
            std::fflush(stdout);
        }
    }

    void threads()
    {
        const Scenario s = loadScenario(kScenarios + "thesis_4_4_4_taylor_green_500_250.yaml");
        std::printf("\n### Wall time with 1 and 2 threads (4.4.4 to (500, 250), N_p = 400, one batch)\n\n");
        std::printf(
            "| threads | wall s | shots | energy J | speed-up vs 1 thread | same plan |\n|---|---|---|---|---|---|\n");
        double one = 0.0;
        Plan first;
        for (int n : {1, 2})
        {
            const Run r = run(s, {{"num_positions", "400"}, {"max_batches", "1"}, {"threads", std::to_string(n)}});
            if (n == 1)
            {
                one = r.wall;
                first = r.plan;
            }
            bool same =
                r.plan.waypoints.size() == first.waypoints.size() && r.plan.energy.total() == first.energy.total();
            for (std::size_t i = 0; same && i < r.plan.waypoints.size(); ++i)
                same = r.plan.waypoints[i].state.position == first.waypoints[i].state.position;
            std::printf("| %d | %.2f | %.0f | %.4f | %.2f | %s |\n", n, r.wall, stat(r.plan, PlanStat::Shots),
                        r.plan.energy.total(), one / r.wall, same ? "yes" : "NO");
            std::fflush(stdout);
        }
    }

    void convergence()
    {
        // Anytime: the random sampler with default counts, stopped at each budget; the bound is measured in the
        // same run and every row is its ratio to it.
        Scenario s = loadScenario(kScenarios + "thesis_4_3_4_sawtooth.yaml");
        const double bound = inversionLowerBound(s.gliderModel(), s.energy, 1000.0);
        const auto grid = cheapestSawtooth(sawtoothBaselines(s), true);
        std::printf(
            "\n### Anytime on 4.3.4, random sampler, default counts: best energy against the budget (bound "
            "%.2f J, best grid sawtooth %.4f J)\n\n",
            bound, grid ? grid->plan.energy.total() : 0.0);
        std::printf(
            "| budget s | seed | energy J | energy / bound | batches | positions | shots | returned after s "
            "|\n|---|---|---|---|---|---|---|---|\n");
        for (double budget : {1.0, 3.0, 10.0, 30.0, 60.0})
            for (int seed : {1, 2})
            {
                s.planner.params = {{"sampler", "random"}};
                s.planner.seed = static_cast<unsigned long>(seed);
                const Run r = run(s, {}, budget);
                std::printf("| %.0f | %d | %.4f | %.4f | %.0f | %.0f | %.0f | %.2f |\n", budget, seed,
                            r.plan.energy.total(), r.plan.energy.total() / bound, stat(r.plan, PlanStat::Batches),
                            stat(r.plan, PlanStat::Positions), stat(r.plan, PlanStat::Shots), r.wall);
                std::fflush(stdout);
            }
    }

    void eac()
    {
        const Scenario s = loadScenario(kScenarios + "thesis_7_1_eac.yaml");
        const double thesis = 11.2 * 3600.0;
        std::printf("\n### Thesis 7.1: Newcastle to Sydney across the EAC (thesis: 11.2 h of planning)\n\n");
        std::printf(
            "| threads | samples | positions | shots | pruned | solved | energy J | mission h | inversions | "
            "solve s | thesis time / ours |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (int n : {2})
        {
            const Run r = run(s, {{"threads", std::to_string(n)}}, s.planner.timeLimit);
            const double t = stat(r.plan, PlanStat::SolveTime);
            std::printf("| %d | %.0f | %.0f | %.0f | %.0f | %s | %.1f | %.2f | %d | %.1f | %.0f |\n", n,
                        stat(r.plan, PlanStat::Samples), stat(r.plan, PlanStat::Positions),
                        stat(r.plan, PlanStat::Shots), stat(r.plan, PlanStat::Pruned), r.plan.solved ? "yes" : "no",
                        r.plan.energy.total(), r.plan.duration() / 3600.0, r.plan.inversions(), t, thesis / t);
            std::fflush(stdout);
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::set<std::string> sections(argv + 1, argv + argc);
    auto want = [&sections](const char *name) { return sections.empty() || sections.count(name) > 0; };
    try
    {
        if (want("samples"))
            samples();
        if (want("pruning"))
            pruning();
        if (want("threads"))
            threads();
        if (want("convergence"))
            convergence();
        if (want("eac"))
            eac();
    }
    catch (const std::exception &e)
    {
        std::cerr << "bench_trim_fmt: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
