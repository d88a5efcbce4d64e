// PF-TDSP against an independent brute force: a forward Dijkstra over (node, time) states of the time-expanded
// graph, evaluating edges from the raw breakpoint vectors. Dyadic breakpoints and values keep every sum exact, so
// travel times, replayed paths and best departures must agree to the last bit.
#define BOOST_TEST_MODULE tdsp_oracle
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>
#include "ompl_glider/tdsp/DotSolver.hpp"
#include "ompl_glider/tdsp/PfTdspSolver.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double inf = std::numeric_limits<double>::infinity();

    /** An edge as the test wrote it (values: inf = null). */
    struct RawEdge
    {
        std::size_t from, to;
        std::vector<double> times, values;
    };

    struct RawGraph
    {
        std::size_t nodes{0};
        std::vector<std::size_t> goals;
        std::vector<RawEdge> edges;
    };

    /** Left-closed lookup by linear scan, written without PiecewiseConstant. */
    double cost(const RawEdge &e, double t)
    {
        double v = inf;
        for (std::size_t i = 0; i < e.times.size(); ++i)
            if (e.times[i] <= t)
                v = e.values[i];
        return v;
    }

    bool isGoal(const RawGraph &g, std::size_t s)
    {
        return std::find(g.goals.begin(), g.goals.end(), s) != g.goals.end();
    }

    /** Least travel time from (s, t0) to any goal, by Dijkstra on arrival time over the time-expanded graph.
        Any finite optimum is at most (last breakpoint - t0) + |S| max C: the walk can be cut where it first passes
        the last breakpoint and finished by a static shortest path. */
    double bruteForce(const RawGraph &g, std::size_t s, double t0)
    {
        if (isGoal(g, s))
            return 0.0;
        double last = 0.0, maxC = 0.0;
        for (const auto &e : g.edges)
        {
            last = std::max(last, e.times.back());
            for (double v : e.values)
                if (v != inf)
                    maxC = std::max(maxC, v);
        }
        const double horizon = t0 + std::max(0.0, last - t0) + static_cast<double>(g.nodes) * maxC;
        using State = std::pair<double, std::size_t>;
        std::priority_queue<State, std::vector<State>, std::greater<State>> open;
        std::set<State> seen;
        open.emplace(t0, s);
        while (!open.empty())
        {
            const State top = open.top();
            open.pop();
            if (!seen.insert(top).second)
                continue;
            if (isGoal(g, top.second))
                return top.first - t0;
            for (const auto &e : g.edges)
            {
                if (e.from != top.second)
                    continue;
                const double c = cost(e, top.first);
                if (c != inf && top.first + c <= horizon)
                    open.emplace(top.first + c, e.to);
            }
        }
        return inf;
    }

    TimeDependentGraph build(const RawGraph &raw)
    {
        TimeDependentGraph g;
        for (std::size_t i = 0; i < raw.nodes; ++i)
            g.addNode("s" + std::to_string(i));
        for (std::size_t goal : raw.goals)
            g.addGoal(goal);
        for (const auto &e : raw.edges)
            g.addEdge(e.from, e.to, PiecewiseConstant(e.times, e.values));
        return g;
    }

    /** Replay a solver path through the raw edges: consecutive times follow the edge costs exactly, the walk ends at
        its first goal; returns the replayed travel time. */
    double replay(const RawGraph &raw, const TdspPath &path, std::size_t s, double t0)
    {
        BOOST_REQUIRE(!path.nodes.empty());
        BOOST_REQUIRE_EQUAL(path.nodes.size(), path.times.size());
        BOOST_REQUIRE_EQUAL(path.edges.size() + 1, path.nodes.size());
        BOOST_CHECK_EQUAL(path.nodes.front(), s);
        BOOST_CHECK_EQUAL(path.times.front(), t0);
        for (std::size_t i = 0; i < path.edges.size(); ++i)
        {
            const RawEdge &e = raw.edges[path.edges[i]];
            BOOST_CHECK(!isGoal(raw, path.nodes[i]));
            BOOST_CHECK_EQUAL(e.from, path.nodes[i]);
            BOOST_CHECK_EQUAL(e.to, path.nodes[i + 1]);
            const double c = cost(e, path.times[i]);
            BOOST_REQUIRE(c != inf);
            BOOST_CHECK_EQUAL(path.times[i + 1], path.times[i] + c);
        }
        BOOST_CHECK(isGoal(raw, path.nodes.back()));
        return path.times.back() - t0;
    }

    /** What the random graphs exercised, so that the test proves it covered loops and unreachable departures. */
    struct Coverage
    {
        std::size_t checked{0}, unreachable{0}, loops{0}, selfLoops{0};
    };

    /** Check every node at many departures, the paths and the best departures against the brute force. */
    Coverage checkAgainstBruteForce(const RawGraph &raw, const std::vector<double> &departures, double step)
    {
        const TimeDependentGraph g = build(raw);
        PfTdspSolver solver(g);
        BOOST_REQUIRE(solver.solve());
        Coverage coverage;
        for (std::size_t s = 0; s < raw.nodes; ++s)
        {
            std::map<double, double> brute;
            for (double t0 : departures)
            {
                const double expected = bruteForce(raw, s, t0);
                brute[t0] = expected;
                BOOST_TEST_CONTEXT("node s" << s << " departure " << t0)
                {
                    BOOST_CHECK_EQUAL(solver.travelTime(s)(t0), expected);
                    const TdspPath path = solver.path(s, t0);
                    ++coverage.checked;
                    if (expected == inf)
                    {
                        ++coverage.unreachable;
                        BOOST_CHECK(path.nodes.empty());
                        continue;
                    }
                    BOOST_CHECK_EQUAL(replay(raw, path, s, t0), expected);
                    std::set<std::size_t> distinct(path.nodes.begin(), path.nodes.end());
                    coverage.loops += distinct.size() < path.nodes.size();
                    for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i)
                        if (path.nodes[i] == path.nodes[i + 1])
                        {
                            ++coverage.selfLoops;
                            break;
                        }
                }
            }
            // Best departure over windows whose ends are departures: T is constant on lattice cells, so the
            // window start and the lattice points inside it are the only candidates.
            for (std::size_t a = 0; a < departures.size(); a += 3)
                for (std::size_t b = a; b < departures.size(); b += 5)
                {
                    const double earliest = departures[a], latest = departures[b];
                    if (latest < earliest)
                        continue;
                    double bestT = bruteForce(raw, s, earliest), bestAt = earliest;
                    for (double t = std::ceil(earliest / step) * step; t <= latest; t += step)
                    {
                        const auto it = brute.find(t);
                        const double v = it != brute.end() ? it->second : bruteForce(raw, s, t);
                        if (v < bestT)
                        {
                            bestT = v;
                            bestAt = t;
                        }
                    }
                    const TdspDeparture best = solver.bestDeparture(s, earliest, latest);
                    BOOST_TEST_CONTEXT("node s" << s << " window [" << earliest << ", " << latest << "]")
                    {
                        BOOST_CHECK_EQUAL(best.travelTime, bestT);
                        if (bestT != inf)
                            BOOST_CHECK_EQUAL(best.departure, bestAt);
                    }
                }
        }
        // Algorithm 1's Jacobi schedule reaches the same fixed point.
        PfTdspSolver jacobi(g);
        BOOST_REQUIRE(jacobi.solve(100000, PfTdspSolver::Schedule::Jacobi));
        for (std::size_t s = 0; s < raw.nodes; ++s)
            BOOST_CHECK(jacobi.travelTime(s) == solver.travelTime(s));
        // The DOT baseline at the lattice resolution gives the very same functions.
        DotSolver dot(g, step);
        dot.solve();
        for (std::size_t s = 0; s < raw.nodes; ++s)
            BOOST_CHECK(dot.travelTimeFunction(s) == solver.travelTime(s));
        return coverage;
    }

    /** Deterministic small random generator (no distribution objects, whose output is library-defined). */
    struct Rng
    {
        std::uint64_t state;
        std::uint64_t next()
        {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            return state >> 33;
        }
        int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
    };

    RawGraph randomGraph(Rng &rng)
    {
        RawGraph g;
        g.nodes = 2 + static_cast<std::size_t>(rng.below(6));
        g.goals.push_back(static_cast<std::size_t>(rng.below(static_cast<int>(g.nodes))));
        if (g.nodes > 4 && rng.below(3) == 0)
            g.goals.push_back((g.goals[0] + 1) % g.nodes);
        const int edges = static_cast<int>(g.nodes) * 2 + rng.below(static_cast<int>(g.nodes) * 2);
        for (int k = 0; k < edges; ++k)
        {
            RawEdge e;
            e.from = static_cast<std::size_t>(rng.below(static_cast<int>(g.nodes)));
            // One edge in four is a self-loop, the loitering move of a non-FIFO optimum.
            e.to = rng.below(4) == 0 ? e.from : static_cast<std::size_t>(rng.below(static_cast<int>(g.nodes)));
            const int pieces = 1 + rng.below(4);
            double t = 0.25 * rng.below(5);
            for (int p = 0; p < pieces; ++p)
            {
                e.times.push_back(t);
                e.values.push_back(rng.below(5) == 0 ? inf : 0.25 * (1 + rng.below(24)));
                t += 0.25 * (1 + rng.below(12));
            }
            g.edges.push_back(std::move(e));
        }
        return g;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(random_non_fifo_graphs_match_brute_force)
{
    Rng rng{20240613};
    Coverage total;
    for (int trial = 0; trial < 150; ++trial)
    {
        const RawGraph raw = randomGraph(rng);
        double last = 0.0;
        for (const auto &e : raw.edges)
            last = std::max(last, e.times.back());
        std::vector<double> departures;
        for (double t = 0.0; t <= last + 2.0; t += 0.25)
            departures.push_back(t);
        // Off-lattice departures too: the arithmetic stays exact in eighths.
        for (double t = 0.125; t <= last + 1.0; t += 1.0)
            departures.push_back(t);
        std::sort(departures.begin(), departures.end());
        BOOST_TEST_CONTEXT("trial " << trial)
        {
            const Coverage c = checkAgainstBruteForce(raw, departures, 0.25);
            total.checked += c.checked;
            total.unreachable += c.unreachable;
            total.loops += c.loops;
            total.selfLoops += c.selfLoops;
        }
    }
    BOOST_TEST_MESSAGE("random graphs: " << total.checked << " (node, departure) pairs, " << total.unreachable
                                         << " unreachable, " << total.loops << " optimal walks with a cycle, "
                                         << total.selfLoops << " with a self-loop");
    BOOST_TEST(total.unreachable > 100u);
    BOOST_TEST(total.loops > 100u);
    BOOST_TEST(total.selfLoops > 50u);
}

BOOST_AUTO_TEST_CASE(grid_3x3_loops_twice_then_heads_for_goal)
{
    // Fig. 5.4 in spirit. Layout (s1 bottom left, goal s9 top right):
    //   s7 s8 s9
    //   s4 s5 s6
    //   s1 s2 s3
    // Neighbour edges take 25 except the cycle s1 s4 s5 s2 (1 each) and s6 -> s9 (1); s5 -> s6, s2 -> s3 and
    // s3 -> s6 drop from 25 to 1 at t = 10. Leaving s1 at 0, the fastest way is to circle twice and reach s5 at
    // exactly 10.
    RawGraph raw;
    raw.nodes = 10;  // index 0 unused so that indices match the thesis's names; it has no edges
    raw.goals = {9};
    auto fast = [](std::size_t a, std::size_t b) { return RawEdge{a, b, {0.0}, {1.0}}; };
    auto late = [](std::size_t a, std::size_t b) { return RawEdge{a, b, {0.0, 10.0}, {25.0, 1.0}}; };
    const std::vector<std::pair<std::size_t, std::size_t>> neighbours = {
        {1, 2}, {2, 3}, {4, 5}, {5, 6}, {7, 8}, {8, 9}, {1, 4}, {4, 7}, {2, 5}, {5, 8}, {3, 6}, {6, 9}};
    const std::set<std::pair<std::size_t, std::size_t>> cycle = {{1, 4}, {4, 5}, {5, 2}, {2, 1}, {6, 9}};
    const std::set<std::pair<std::size_t, std::size_t>> improving = {{5, 6}, {2, 3}, {3, 6}};
    for (const auto &[a, b] : neighbours)
        for (const auto &[from, to] : {std::make_pair(a, b), std::make_pair(b, a)})
        {
            if (cycle.count({from, to}))
                raw.edges.push_back(fast(from, to));
            else if (improving.count({from, to}))
                raw.edges.push_back(late(from, to));
            else
                raw.edges.push_back(RawEdge{from, to, {0.0}, {25.0}});
        }

    const TimeDependentGraph g = build(raw);
    PfTdspSolver solver(g);
    BOOST_REQUIRE(solver.solve());
    BOOST_TEST(solver.travelTime(1)(0.0) == 12.0);
    const TdspPath path = solver.path(1, 0.0);
    std::vector<std::size_t> expected = {1, 4, 5, 2, 1, 4, 5, 2, 1, 4, 5, 6, 9};
    BOOST_CHECK_EQUAL_COLLECTIONS(path.nodes.begin(), path.nodes.end(), expected.begin(), expected.end());
    BOOST_TEST(path.times.back() == 12.0);
    BOOST_TEST_MESSAGE("3x3 grid: " << solver.iterations() << " iterations, " << solver.totalBreakpoints()
                                    << " breakpoints");

    std::vector<double> departures;
    for (double t = 0.0; t <= 14.0; t += 0.5)
        departures.push_back(t);
    const Coverage c = checkAgainstBruteForce(raw, departures, 0.5);
    BOOST_TEST(c.loops > 0u);
}
