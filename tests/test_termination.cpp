// Issue 10: every planner solveScenario() runs returns within its time limit + 5% + 0.1 s, whichever phase the
// limit falls in: sampling, graph (edge) building, the search, or the synthesis of the plan. The limits are tight
// against problems sized so that each phase alone takes longer than the limit.
//
// On a loaded virtual machine the host takes a virtual CPU away for 0.1 s at a time: a thread that only reads the
// clock in a loop then sees 0.1 s pass in one step, and its CPU clock counts that time as its own, so neither wall
// nor CPU time then says how long the planner ran on after its stop. Watchers on every CPU see such stalls, and a
// measurement during which one happened is repeated (up to 10 times). The allowance is the same whatever the repeats.
#define BOOST_TEST_MODULE termination
#include <boost/test/unit_test.hpp>
#include <pthread.h>
#include <sched.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>
#include "ReliabilityTestSupport.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/PlannerRegistry.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/util/Error.hpp"
#include "ompl_glider/util/Memory.hpp"

namespace
{
    using namespace reliability;
    using Clock = std::chrono::steady_clock;

    /** \brief One watcher thread per CPU, pinned there at the lowest real-time priority, waking every millisecond.
        A wake more than 20 ms late means that CPU ran nothing of this machine's meanwhile: at real-time priority
        only the host can hold such a thread back (the busy processes of the test cannot). Without the privilege
        for real-time threads, the watchers are ordinary ones and their late wakes are counted as stalls too, which
        only repeats more measurements. */
    class StallWatch
    {
    public:
        StallWatch()
        {
            const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
            for (unsigned cpu = 0; cpu < cpus; ++cpu)
                watchers_.emplace_back([this, cpu] { watch(cpu); });
        }

        ~StallWatch()
        {
            running_ = false;
            for (auto &watcher : watchers_)
                watcher.join();
        }

        StallWatch(const StallWatch &) = delete;
        StallWatch &operator=(const StallWatch &) = delete;

        /** \brief True if a CPU stalled at some time in [from, to]. */
        bool stalledDuring(Clock::time_point from, Clock::time_point to) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (const auto &[begin, end] : stalls_)
                if (begin <= to && end >= from)
                    return true;
            return false;
        }

    private:
        void watch(unsigned cpu)
        {
            cpu_set_t set;
            CPU_ZERO(&set);
            CPU_SET(cpu, &set);
            pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
            const sched_param realTime{sched_get_priority_min(SCHED_FIFO)};
            pthread_setschedparam(pthread_self(), SCHED_FIFO, &realTime);
            auto last = Clock::now();
            while (running_)
            {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
                const auto now = Clock::now();
                if (now - last > std::chrono::milliseconds(20))
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    stalls_.emplace_back(last, now);
                }
                last = now;
            }
        }

        std::atomic<bool> running_{true};
        mutable std::mutex mutex_;
        std::vector<std::pair<Clock::time_point, Clock::time_point>> stalls_;
        std::vector<std::thread> watchers_;
    };

    /** \brief A solve's wall time (s), and whether a CPU stalled between its limit and its return. */
    struct Timing
    {
        /** \brief Wall time (s) from the call to the return. */
        double seconds{0.0};
        /** \brief A CPU stalled between the limit and the return: the measurement says nothing. */
        bool stalled{false};
    };

    Timing timedSolve(const ompl::glider::Scenario &scenario, double limit, const StallWatch &watch,
                      ompl::glider::Plan &plan)
    {
        ompl::glider::SolveOptions options;
        options.timeLimit = limit;
        const auto start = Clock::now();
        plan = ompl::glider::solveScenario(scenario, options);
        const auto end = Clock::now();
        const auto stop = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
        return {std::chrono::duration<double>(end - start).count(), watch.stalledDuring(stop, end)};
    }
}  // namespace

namespace
{
    /** \brief The glider scenario of the reliability tests with \a planner and \a params, in a strong shear that
        makes shots expensive. */
    std::string gliderScenario(const std::string &planner, const std::string &params)
    {
        return smallScenario("planner: {name: " + planner + ", time_limit_s: 10, seed: 1, params: {" + params + "}}\n",
                             "flow: {type: linear_shear, rate: 0.002, y_range: [-50, 50]}\n");
    }

    /** \brief The same domain and shear for a surface vessel. */
    std::string vesselScenario(const std::string &planner, const std::string &params)
    {
        return "name: small-asv\n"
               "vehicle: {type: asv, speed_mps: 0.5}\n"
               "flow: {type: linear_shear, rate: 0.002, y_range: [-50, 50]}\n"
               "bounds: {x: [0, 600], y: [-50, 50]}\n"
               "start: {x: 50, y: 0}\n"
               "goal: {x: 550, y: 0, tolerance_m: 2}\n"
               "objective: time\n"
               "planner: {name: " +
               planner + ", time_limit_s: 10, seed: 1, params: {" + params + "}}\n";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_planner_keeps_tight_time_limits)
{
    // Per planner, problems where one phase alone takes longer than the largest limit. TrimFMT: 2500 positions and 6
    // million candidate pairs make sampling and edge building the long phase, then the search. The time-optimal
    // planners: a PRM* roadmap and a fine state-line grid with many departure partitions (graph building), many
    // branches (synthesis); the time-expanded baseline: a fine lattice with fine time buckets (the search).
    const std::map<std::string, std::vector<std::string>> sizes{
        {"TrimFMT",
         {gliderScenario("TrimFMT", "num_positions: 2500, threads: 2"),
          gliderScenario("TrimFMT", "num_positions: 3000, threads: 2")}},
        {"PFTDSP",
         {gliderScenario("PFTDSP", "graph: prm, samples: 3000, partitions: 64, threads: 2"),
          gliderScenario("PFTDSP", "graph: grid, cells: '60,10', partitions: 64, threads: 2"),
          gliderScenario("PFTDSP", "graph: grid, cells: '12,3', partitions: 8, branches: 400, threads: 2"),
          vesselScenario("PFTDSP", "graph: grid, cells: '120,20', partitions: 64, threads: 2")}},
        {"HierarchicalRRT",
         {gliderScenario("HierarchicalRRT", "cells: '60,10', partitions: 64, threads: 2"),
          vesselScenario("HierarchicalRRT", "cells: '12,3', partitions: 8, branches: 200, threads: 2"),
          vesselScenario("HierarchicalRRT", "cells: '120,20', partitions: 64, threads: 2")}},
        {"TimeExpandedDijkstra",
         {vesselScenario("TimeExpandedDijkstra", "cells_x: 1200, cells_y: 200, move_radius: 3, time_step_s: 0.01")}}};
    const StallWatch watch;
    for (const std::string &planner : ompl::glider::PlannerRegistry::global().names())
    {
        if (planner.rfind("ompl::", 0) == 0)
            continue;  // OMPL's own planners poll the condition as OMPL wrote them

        const auto own = sizes.find(planner);
        if (own == sizes.end())
        {
            BOOST_ERROR("no termination problem sizes for planner " << planner);
            continue;
        }
        for (const std::string &text : own->second)
            for (const double limit : {0.05, 0.2, 0.6})
            {
                const std::size_t params = text.rfind("params: {");
                const std::string size = text.substr(params + 9, text.rfind("}}") - params - 9);
                BOOST_TEST_CONTEXT(planner << " with " << size << ", limit " << limit << " s")
                {
                    const auto scenario = ompl::glider::loadScenarioFromString(text, "termination.yaml", ".");
                    ompl::glider::Plan plan;
                    Timing timing = timedSolve(scenario, limit, watch, plan);
                    int repeats = 0;
                    for (; timing.stalled && repeats < 10; ++repeats)
                        timing = timedSolve(scenario, limit, watch, plan);
                    BOOST_TEST_MESSAGE(planner << " " << size << " limit " << limit << " s: returned after "
                                               << timing.seconds << " s (" << repeats << " repeats for a stalled CPU)");
                    BOOST_TEST(timing.seconds <= limit * 1.05 + 0.1,
                               "took " << timing.seconds << " s"
                                       << (timing.stalled ? " (a CPU stalled after the limit in every run)" : ""));
                    // Cut short, the plan is never passed off as a solution that reaches the goal.
                    if (!plan.solved)
                        BOOST_TEST(!plan.failureReason.empty());
                    BOOST_TEST(plan.stats.get(ompl::glider::PlanStat::TimeLimit) == limit);
                }
            }
    }
}

BOOST_AUTO_TEST_CASE(graphs_beyond_the_memory_limit_are_refused_up_front)
{
    // benchmark.memory_limit_mb as the benchmark command sets it: 20000 positions x 8 angle pairs need far more
    // than 8 MB, and the refusal must come before the allocation, quickly, with the estimate.
    const std::string text = smallScenario(
        "planner: {name: TrimFMT, time_limit_s: 10, seed: 1, params: "
        "{num_positions: 20000}}\nbenchmark: {memory_limit_mb: 8}\n");
    const auto scenario = ompl::glider::loadScenarioFromString(text, "memory.yaml", ".");
    BOOST_TEST(scenario.benchmark.memoryLimitMb == 8.0);
    ompl::glider::setMemoryLimitMb(scenario.benchmark.memoryLimitMb);
    const auto start = std::chrono::steady_clock::now();
    try
    {
        ompl::glider::solveScenario(scenario);
        BOOST_ERROR("a graph far over the memory limit was planned");
    }
    catch (const ompl::glider::InputError &e)
    {
        const std::string what = e.what();
        BOOST_TEST(what.find("needs about") != std::string::npos, what);
        BOOST_TEST(what.find("the memory limit of 8 MB (benchmark.memory_limit_mb)") != std::string::npos, what);
        BOOST_TEST(what.find("use fewer samples") != std::string::npos, what);
    }
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0);
    // PFTDSP's edge profiles too: a 400 x 100 state-line grid (about 80 000 lines, up to 6 neighbours each) needs
    // about 69 MB even with one partition (the flow is static).
    const auto pftdsp = ompl::glider::loadScenarioFromString(
        smallScenario("planner: {name: PFTDSP, time_limit_s: 10, seed: 1, params: {graph: grid, cells: '400,100', "
                      "partitions: 4}}\n"),
        "memory_pftdsp.yaml", ".");
    const auto pftdspStart = std::chrono::steady_clock::now();
    const ompl::glider::Plan refused = ompl::glider::solveScenario(pftdsp);
    BOOST_TEST(!refused.solved);
    BOOST_TEST(refused.failureReason.find("needs about") != std::string::npos, refused.failureReason);
    BOOST_TEST(refused.failureReason.find("the memory limit of 8 MB") != std::string::npos, refused.failureReason);
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - pftdspStart).count() < 1.0);
    // A small graph under a generous limit still plans.
    ompl::glider::setMemoryLimitMb(512);
    const auto small = ompl::glider::loadScenarioFromString(smallScenario(), "small.yaml", ".");
    BOOST_TEST(ompl::glider::solveScenario(small).solved);
    ompl::glider::setMemoryLimitMb(0);
}
