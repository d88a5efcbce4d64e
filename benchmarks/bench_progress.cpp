// Does progress reporting slow a hot loop? Times the same loop without progress, with a Progress tick per iteration
// and with a ProgressBatch tick, for a tiny work item (a few ns, the worst case) and a shot-sized one (~1 us), on 1
// and 2 threads. Prints the fastest of several interleaved repetitions and the ratios (docs/bench/progress.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <thread>
#include <vector>
#include "ompl_glider/util/Progress.hpp"

using namespace ompl::glider;

namespace
{
    // A dependent chain the compiler cannot fold: xorshift plus a square root per step.
    double work(std::uint64_t &state, int steps)
    {
        double sum = 0.0;
        for (int i = 0; i < steps; ++i)
        {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            sum += std::sqrt(static_cast<double>(state & 0xffff));
        }
        return sum;
    }

    double runLoop(std::uint64_t iterations, int steps, int threads, Progress *progress, bool batched)
    {
        std::vector<double> sinks(threads, 0.0);
        const auto start = std::chrono::steady_clock::now();
        std::vector<std::thread> pool;
        for (int k = 0; k < threads; ++k)
            pool.emplace_back(
                [&, k]
                {
                    std::uint64_t state = 88172645463325252ull + k;
                    double sum = 0.0;
                    if (progress && batched)
                    {
                        ProgressBatch batch(*progress);
                        for (std::uint64_t i = 0; i < iterations / threads; ++i)
                        {
                            sum += work(state, steps);
                            batch.tick();
                        }
                    }
                    else
                        for (std::uint64_t i = 0; i < iterations / threads; ++i)
                        {
                            sum += work(state, steps);
                            if (progress)
                                progress->tick();
                        }
                    sinks[k] = sum;
                });
        for (auto &t : pool)
            t.join();
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        volatile double sink = 0.0;
        for (double s : sinks)
            sink = sink + s;
        return seconds;
    }

    // The fastest repetition: on a shared machine the neighbours' load only ever adds time, so the minimum is the
    // best estimate of a variant's own cost.
    double fastest(const std::vector<double> &v)
    {
        return *std::min_element(v.begin(), v.end());
    }
}  // namespace

int main()
{
    const int repetitions = 7;
    struct Case
    {
        const char *name;
        std::uint64_t iterations;
        int steps;
        int threads;
    };
    const Case cases[] = {{"tiny item (1 step), 1 thread", 50000000, 1, 1},
                          {"tiny item (1 step), 2 threads", 50000000, 1, 2},
                          {"shot-sized item (~1 us), 1 thread", 400000, 400, 1},
                          {"shot-sized item (~1 us), 2 threads", 400000, 400, 2}};
    std::printf("%-36s %12s %12s %8s %12s %8s\n", "case", "without (s)", "tick (s)", "ratio", "batched (s)", "ratio");
    for (const Case &c : cases)
    {
        std::vector<double> without, with, batched;
        for (int r = 0; r < repetitions; ++r)
        {
            // Interleaved, so that frequency scaling and the neighbours' load hit every variant alike.
            without.push_back(runLoop(c.iterations, c.steps, c.threads, nullptr, false));
            for (bool batch : {false, true})
            {
                std::ostringstream sink;
                ProgressOptions options;
                options.quiet = false;
                options.out = &sink;
                options.style = ProgressStyle::Lines;
                options.lineIntervalS = 0.5;
                Progress progress("bench", c.iterations, options);
                (batch ? batched : with).push_back(runLoop(c.iterations, c.steps, c.threads, &progress, batch));
                progress.finish();
                if (progress.count() != c.iterations / c.threads * c.threads)
                {
                    std::fprintf(stderr, "bench_progress: lost ticks\n");
                    return 1;
                }
            }
        }
        const double a = fastest(without), b = fastest(with), d = fastest(batched);
        std::printf("%-36s %12.4f %12.4f %8.3f %12.4f %8.3f\n", c.name, a, b, b / a, d, d / a);
    }
    return 0;
}
