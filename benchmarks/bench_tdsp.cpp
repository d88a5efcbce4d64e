// PF-TDSP solver benchmark.
//  1. Against Chabini's decreasing-order-of-time (DOT) algorithm on the time-expanded graph, at the lattice
//     resolution that gives the same answers (every breakpoint and value an integer number of steps), on grid
//     graphs with self-loops of 10 to 10,000 nodes and 1 to 100 time partitions. Both answers are compared.
//  2. Against the thesis's MATLAB timings, on synthetic graphs of the same size: the 3x3 grid of 5.5.1, a
//     200-node PRM*-like roadmap over a sweeping vortex field (5.5.2) and the 370-state state-line grid of a
//     20 x 10 discretisation (7.2).
// Usage: bench_tdsp [--quick]   (--quick: small sizes only, for a smoke run)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <limits>
#include <string>
#include <vector>
#include "ompl_glider/tdsp/DotSolver.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double inf = std::numeric_limits<double>::infinity();

    struct Rng
    {
        std::uint64_t state;
        std::uint64_t next()
        {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            return state >> 33;
        }
        int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
        double uniform() { return static_cast<double>(next() % (1ULL << 30)) / static_cast<double>(1ULL << 30); }
    };

    /** Best-of-\a repeats timing of \a f: wall seconds and process CPU seconds (the machine is shared, so CPU
        time is the steadier figure for a single-threaded solver). */
    struct Timing
    {
        double wall{inf}, cpu{inf};
    };

    Timing timeIt(const std::function<void()> &f, int repeats)
    {
        Timing best;
        for (int r = 0; r < repeats; ++r)
        {
            const auto start = std::chrono::steady_clock::now();
            const std::clock_t cpuStart = std::clock();
            f();
            best.cpu = std::min(best.cpu, static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
            best.wall =
                std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        return best;
    }

    /** A side x side grid, 4-neighbour edges both ways plus a self-loop per node (the only way to wait); goal in
        the far corner. Every edge has \a partitions pieces of width 8 time units with random travel times in
        [1, 16] that are multiples of \a resolution (one piece in twenty null), so the graph is non-FIFO and all
        data lie on the lattice of that step. */
    TimeDependentGraph latticeGrid(int side, int partitions, double resolution, Rng &rng)
    {
        TimeDependentGraph g;
        for (int i = 0; i < side * side; ++i)
            g.addNode("n" + std::to_string(i));
        g.addGoal(static_cast<std::size_t>(side * side - 1));
        auto edge = [&](int a, int b)
        {
            std::vector<double> t, v;
            for (int q = 0; q < partitions; ++q)
            {
                t.push_back(q * 8.0);
                const int levels = static_cast<int>(15.0 / resolution) + 1;
                v.push_back(rng.below(20) == 0 && q + 1 < partitions ? inf : 1.0 + resolution * rng.below(levels));
            }
            g.addEdge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), PiecewiseConstant(t, v));
        };
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x)
            {
                const int i = y * side + x;
                edge(i, i);
                if (x + 1 < side)
                {
                    edge(i, i + 1);
                    edge(i + 1, i);
                }
                if (y + 1 < side)
                {
                    edge(i, i + side);
                    edge(i + side, i);
                }
            }
        return g;
    }

    void dotComparison(bool quick)
    {
        std::printf(
            "== PF-TDSP vs DOT (Chabini) at the resolution giving the same answers ==\n"
            "grid graphs with a self-loop per node, partitions of 8 time units, values multiples of the step; "
            "CPU seconds, best of 3 (1 for big cases)\n");
        std::printf("%7s %6s %7s %7s %9s %6s %12s %10s %10s %8s %s\n", "nodes", "parts", "edges", "step", "lattice",
                    "iters", "breakpoints", "pf_cpu_s", "dot_cpu_s", "dot/pf", "same answers");
        struct Case
        {
            int side, parts;
            double step;
        };
        std::vector<Case> cases;
        const std::vector<int> sides = quick ? std::vector<int>{3, 10} : std::vector<int>{3, 10, 32, 100};
        const std::vector<int> parts = quick ? std::vector<int>{1, 10} : std::vector<int>{1, 10, 100};
        for (double step : {1.0, 0.0625})
            for (int side : sides)
                for (int q : parts)
                    cases.push_back({side, q, step});
        for (const Case &c : cases)
        {
            Rng rng{static_cast<std::uint64_t>(c.side * 1000 + c.parts + (c.step < 1.0 ? 7 : 0))};
            const TimeDependentGraph g = latticeGrid(c.side, c.parts, c.step, rng);
            const double lattice = (g.lastBreakpoint() - g.firstBreakpoint()) / c.step;
            // Past about 5e7 table entries (200 MB) or 2e10 edge-steps DOT is not run; the PF side alone then.
            const bool runDot = lattice * static_cast<double>(g.numNodes()) <= 5e7 &&
                                lattice * static_cast<double>(g.numEdges()) <= 2e10;
            const int repeats = g.numNodes() * static_cast<std::size_t>(c.parts) >= 100000 ? 1 : 3;
            PfTdspSolver pf(g);
            PfTdspSolver::Options options;
            options.maxBreakpoints = 10000000;
            const Timing pfTime = timeIt([&] { pf.solve(options); }, repeats);
            if (!runDot)
            {
                std::printf("%7zu %6d %7zu %7g %9.0f %6zu %12zu %10.4f %10s %8s %s\n", g.numNodes(), c.parts,
                            g.numEdges(), c.step, lattice, pf.iterations(), pf.totalBreakpoints(), pfTime.cpu,
                            "(memory)", "-", pf.converged() ? "-" : "PF did not converge");
                std::fflush(stdout);
                continue;
            }
            DotSolver dot(g, c.step);
            const Timing dotTime = timeIt([&] { dot.solve(); }, repeats);
            // Same answers: every lattice departure of every node, and two past the end.
            bool agree = pf.converged();
            for (std::size_t s = 0; s < g.numNodes() && agree; ++s)
                for (long k = 0; k <= static_cast<long>(dot.steps()) + 2 && agree; ++k)
                    agree = dot.travelTime(s, k) == pf.travelTime(s)(static_cast<double>(k) * c.step);
            std::printf("%7zu %6d %7zu %7g %9.0f %6zu %12zu %10.4f %10.4f %8.3f %s\n", g.numNodes(), c.parts,
                        g.numEdges(), c.step, lattice, pf.iterations(), pf.totalBreakpoints(), pfTime.cpu, dotTime.cpu,
                        dotTime.cpu / pfTime.cpu, agree ? "yes" : "NO");
            std::fflush(stdout);
        }
    }

    /** The 3x3 grid of Fig. 5.4 (as in tests/data/tdsp/grid_3x3.json). */
    TimeDependentGraph grid3x3()
    {
        TimeDependentGraph g;
        for (int i = 1; i <= 9; ++i)
            g.addNode("s" + std::to_string(i));
        g.addGoal(8);
        const int pairs[12][2] = {{1, 2}, {2, 3}, {4, 5}, {5, 6}, {7, 8}, {8, 9},
                                  {1, 4}, {4, 7}, {2, 5}, {5, 8}, {3, 6}, {6, 9}};
        auto in = [](int a, int b, std::initializer_list<std::pair<int, int>> set)
        {
            for (const auto &p : set)
                if (p.first == a && p.second == b)
                    return true;
            return false;
        };
        for (const auto &p : pairs)
            for (const auto &[a, b] : {std::make_pair(p[0], p[1]), std::make_pair(p[1], p[0])})
            {
                PiecewiseConstant c = PiecewiseConstant::constant(25.0, 0.0);
                if (in(a, b, {{1, 4}, {4, 5}, {5, 2}, {2, 1}, {6, 9}}))
                    c = PiecewiseConstant::constant(1.0, 0.0);
                else if (in(a, b, {{5, 6}, {2, 3}, {3, 6}}))
                    c = PiecewiseConstant({0.0, 10.0}, {25.0, 1.0});
                g.addEdge(static_cast<std::size_t>(a - 1), static_cast<std::size_t>(b - 1), c);
            }
        return g;
    }

    /** Travel time of a vessel at speed 1 relative to the water along a straight leg in a sweeping Taylor-Green
        vortex field frozen at the partition's start time (the edge-cost model of 5.4.2, without shooting). */
    double legTime(double x0, double y0, double x1, double y1, double t)
    {
        const double dx = x1 - x0, dy = y1 - y0, d = std::hypot(dx, dy);
        double along = 0.0;
        const int samples = 8;
        for (int i = 0; i < samples; ++i)
        {
            const double s = (i + 0.5) / samples, x = x0 + s * dx - 0.1 * t, y = y0 + s * dy;
            const double u = -0.8 * std::sin(M_PI * x) * std::cos(M_PI * y),
                         v = 0.8 * std::cos(M_PI * x) * std::sin(M_PI * y);
            along += (u * dx + v * dy) / d / samples;
        }
        const double ground = 1.0 + along;
        return ground > 0.05 ? d / ground : inf;
    }

    /** 200 random states in a 4 x 4 square connected within a radius giving about 12 neighbours (PRM*-like),
        edges both ways, 50 partitions of 1 time unit. */
    TimeDependentGraph roadmap200(Rng &rng)
    {
        const int n = 200, partitions = 50;
        std::vector<double> xs(n), ys(n);
        TimeDependentGraph g;
        for (int i = 0; i < n; ++i)
        {
            xs[i] = 4.0 * rng.uniform();
            ys[i] = 4.0 * rng.uniform();
            g.addNode("p" + std::to_string(i));
        }
        g.addGoal(static_cast<std::size_t>(n - 1));
        const double radius = 0.78;
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b)
                if (a != b && std::hypot(xs[a] - xs[b], ys[a] - ys[b]) < radius)
                {
                    std::vector<double> t, v;
                    for (int q = 0; q < partitions; ++q)
                    {
                        t.push_back(q);
                        v.push_back(legTime(xs[a], ys[a], xs[b], ys[b], q));
                    }
                    g.addEdge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), PiecewiseConstant(t, v));
                }
        return g;
    }

    /** The state-line graph of section 6.1.1 on a 20 x 10 grid of cells: a state at the midpoint of every inner
        cell side (19 * 10 + 20 * 9 = 370), neighbours the other inner sides of both adjoining cells. Edge times
        in days for a 0.3 m/s vessel crossing 40 km cells in a southward jet that meanders daily, 30 daily
        partitions. */
    TimeDependentGraph stateLineGrid370()
    {
        const int nx = 20, ny = 10, partitions = 30;
        struct Side
        {
            double x, y;
        };
        std::vector<Side> sides;
        std::vector<std::vector<int>> cellSides(nx * ny);
        TimeDependentGraph g;
        // Vertical inner sides between cells (i, j) and (i + 1, j); horizontal between (i, j) and (i, j + 1).
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i)
            {
                cellSides[j * nx + i].push_back(static_cast<int>(sides.size()));
                cellSides[j * nx + i + 1].push_back(static_cast<int>(sides.size()));
                sides.push_back({i + 1.0, j + 0.5});
            }
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                cellSides[j * nx + i].push_back(static_cast<int>(sides.size()));
                cellSides[(j + 1) * nx + i].push_back(static_cast<int>(sides.size()));
                sides.push_back({i + 0.5, j + 1.0});
            }
        for (std::size_t s = 0; s < sides.size(); ++s)
            g.addNode("l" + std::to_string(s));
        g.addGoal(0);
        const double cell = 40e3, speed = 0.3, day = 86400.0;
        for (const auto &cs : cellSides)
            for (int a : cs)
                for (int b : cs)
                    if (a != b)
                    {
                        std::vector<double> t, v;
                        const double dx = (sides[b].x - sides[a].x) * cell, dy = (sides[b].y - sides[a].y) * cell;
                        const double d = std::hypot(dx, dy), mx = 0.5 * (sides[a].x + sides[b].x),
                                     my = 0.5 * (sides[a].y + sides[b].y);
                        for (int q = 0; q < partitions; ++q)
                        {
                            // A jet centred on a meandering column, flowing towards -x (the goal side).
                            const double centre = 10.0 + 4.0 * std::sin(0.4 * q + 0.5 * my);
                            const double u = -0.6 * std::exp(-std::pow((mx - centre) / 3.0, 2.0));
                            const double ground = speed + (u * dx) / d;
                            t.push_back(q);
                            v.push_back(ground > 0.03 ? d / ground / day : inf);
                        }
                        g.addEdge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), PiecewiseConstant(t, v));
                    }
        return g;
    }

    void thesisComparison()
    {
        std::printf(
            "\n== Against the thesis's MATLAB timings (synthetic graphs of the same size; CPU seconds, best of "
            "3) ==\n");
        std::printf("%-40s %6s %7s %6s %6s %12s %10s %10s %9s %s\n", "graph", "nodes", "edges", "parts", "iters",
                    "breakpoints", "ours_s", "thesis_s", "speed-up", "goal");
        auto row = [](const std::string &name, const TimeDependentGraph &g, int parts, double thesis, double goal,
                      const char *note, std::size_t budget = 20000000)
        {
            PfTdspSolver solver(g);
            PfTdspSolver::Options options;
            options.maxBreakpoints = budget;
            const Timing t = timeIt([&] { solver.solve(options); }, 3);
            const char *status = solver.converged()                                       ? ""
                                 : solver.status() == PfTdspSolver::Status::BreakpointCap ? " STOPPED: budget"
                                                                                          : " STOPPED: cap";
            std::printf("%-40s %6zu %7zu %6d %6zu %12zu %10.4f %10.2f %9.0f %s (%s, %s)%s\n", name.c_str(),
                        g.numNodes(), g.numEdges(), parts, solver.iterations(), solver.totalBreakpoints(), t.cpu,
                        thesis, thesis / t.cpu, solver.converged() && t.cpu <= goal ? "met" : "MISSED",
                        (std::string("goal <= ") + std::to_string(goal).substr(0, 5) + " s").c_str(), note, status);
            std::fflush(stdout);
        };
        const TimeDependentGraph grid = grid3x3();
        row("3x3 grid (5.5.1), exact", grid, 2, 0.418, 1e-3, "thesis: 14 iterations");
        Rng rng{583};
        const TimeDependentGraph roadmap = roadmap200(rng);
        row("200-node roadmap (5.5.2), exact", roadmap, 50, 583.0, 0.5, "thesis: 44 iterations");
        row("200-node roadmap, step 2^-6", roadmap.quantized(1.0 / 64), 50, 583.0, 0.5, "thesis: 44 iterations");
        const TimeDependentGraph lines = stateLineGrid370();
        row("370-state line grid (7.2), exact", lines, 30, 440.77, 1.0, "budget 2e6 breakpoints", 2000000);
        row("370-state line grid, step 2^-6 day", lines.quantized(1.0 / 64), 30, 440.77, 1.0, "22.5 min lattice");
        row("370-state line grid, step 2^-4 day", lines.quantized(1.0 / 16), 30, 440.77, 1.0, "1.5 h lattice");
    }
}  // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    dotComparison(quick);
    thesisComparison();
    return 0;
}
