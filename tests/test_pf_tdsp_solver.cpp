// PfTdspSolver on the thesis's worked examples (Fig. 5.2, examples 5.1 and 5.2) and on the edge cases of the
// solver's contract: convergence and the iteration cap, unreachable nodes, goals, null pieces, ties, determinism,
// and the stop callback.
#define BOOST_TEST_MODULE pf_tdsp_solver
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>
#include "ompl_glider/tdsp/PfTdspSolver.hpp"

using namespace ompl::glider;
namespace tt = boost::test_tools;

namespace
{
    constexpr double inf = std::numeric_limits<double>::infinity();

    /** Fig. 5.2 with the edge times of eq. 5.5: C_s0s1 = 5.1 then 1.2 from 3.5, self-loop C_s0s0 = 1.6. */
    struct Figure52
    {
        TimeDependentGraph graph;
        std::size_t s0, s1, direct, loop;

        explicit Figure52(const PiecewiseConstant &directTime = PiecewiseConstant({0.0, 3.5}, {5.1, 1.2}),
                          const PiecewiseConstant &loopTime = PiecewiseConstant::constant(1.6, 0.0))
        {
            s0 = graph.addNode("s0");
            s1 = graph.addNode("s1");
            graph.addGoal(s1);
            direct = graph.addEdge(s0, s1, directTime);
            loop = graph.addEdge(s0, s0, loopTime);
        }
    };

    void checkFunction(const PiecewiseConstant &f, const std::vector<double> &times, const std::vector<double> &values)
    {
        BOOST_REQUIRE_EQUAL(f.size(), times.size());
        for (std::size_t i = 0; i < times.size(); ++i)
        {
            BOOST_TEST(f.times()[i] == times[i], tt::tolerance(1e-12));
            BOOST_TEST(f.values()[i] == values[i], tt::tolerance(1e-12));
        }
    }

    std::vector<std::size_t> nodesOf(const TdspPath &p)
    {
        return p.nodes;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(example_5_2_optimal_policy)
{
    Figure52 fig;
    PfTdspSolver solver(fig.graph);
    BOOST_REQUIRE(solver.solve());
    BOOST_TEST(solver.converged());
    // T^1..T^4 from T^0 = (0 at the goal, +inf elsewhere); T^4 = T^3. The thesis reports 5 because its T^0 is 0
    // everywhere (approach from below, one sweep more here).
    BOOST_TEST(solver.iterations() == 4u);
    // Eq. 5.13, left-closed: 5.1 on [0, 0.3), 4.4 on [0.3, 1.9), 2.8 on [1.9, 3.5), 1.2 from 3.5.
    const auto &T = solver.travelTime(fig.s0);
    checkFunction(T, {0.0, 0.3, 1.9, 3.5}, {5.1, 4.4, 2.8, 1.2});
    BOOST_TEST(solver.breakpoints(fig.s0) == 4u);
    // The decimal boundaries themselves belong to the piece they open.
    BOOST_TEST(T(0.0) == 5.1, tt::tolerance(1e-12));
    BOOST_TEST(T(0.3) == 4.4, tt::tolerance(1e-12));
    BOOST_TEST(T(1.9) == 2.8, tt::tolerance(1e-12));
    BOOST_TEST(T(3.5) == 1.2, tt::tolerance(1e-12));
    BOOST_TEST(T(-0.1) == inf);
    BOOST_TEST(solver.travelTime(fig.s1)(-5.0) == 0.0);

    // The policy: s1 on [0, 0.3), loiter on [0.3, 3.5), s1 from 3.5.
    const TdspPolicy &pi = solver.policy(fig.s0);
    BOOST_REQUIRE_EQUAL(pi.times.size(), 3u);
    BOOST_TEST(pi.times[0] == 0.0);
    BOOST_TEST(pi.times[1] == 0.3, tt::tolerance(1e-12));
    BOOST_TEST(pi.times[2] == 3.5);
    BOOST_TEST(pi.edges == (std::vector<long>{long(fig.direct), long(fig.loop), long(fig.direct)}), tt::per_element());
    BOOST_TEST(solver.policy(fig.s1).edgeAt(1.0) == -1);

    // Paths: from 0.3 loiter twice; from 0 go straight; from 1.9 loiter once.
    const TdspPath p03 = solver.path(fig.s0, 0.3);
    BOOST_TEST(nodesOf(p03) == (std::vector<std::size_t>{0, 0, 0, 1}), tt::per_element());
    const std::vector<double> expectedTimes = {0.3, 1.9, 3.5, 4.7};
    for (std::size_t i = 0; i < expectedTimes.size(); ++i)
        BOOST_TEST(p03.times[i] == expectedTimes[i], tt::tolerance(1e-12));
    BOOST_TEST(nodesOf(solver.path(fig.s0, 0.0)) == (std::vector<std::size_t>{0, 1}), tt::per_element());
    BOOST_TEST(nodesOf(solver.path(fig.s0, 1.9)) == (std::vector<std::size_t>{0, 0, 1}), tt::per_element());
    BOOST_TEST(nodesOf(solver.path(fig.s1, 2.0)) == (std::vector<std::size_t>{1}), tt::per_element());

    // Best departure in [0, 10] is 3.5 (travel 1.2); in [0, 3] it is 1.9 (2.8); a window inside one piece
    // returns its start.
    TdspDeparture best = solver.bestDeparture(fig.s0, 0.0, 10.0);
    BOOST_TEST(best.departure == 3.5);
    BOOST_TEST(best.travelTime == 1.2);
    best = solver.bestDeparture(fig.s0, 0.0, 3.0);
    BOOST_TEST(best.departure == 1.9, tt::tolerance(1e-12));
    BOOST_TEST(best.travelTime == 2.8, tt::tolerance(1e-12));
    best = solver.bestDeparture(fig.s0, 2.0, 3.0);
    BOOST_TEST(best.departure == 2.0);
    BOOST_CHECK_THROW(solver.bestDeparture(fig.s0, 3.0, 2.0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(example_5_1_fixed_policy_evaluation)
{
    // Policy (5.6): s1 from 3 on, the self-loop before. First as the thesis computes it (eq. 5.7) with the PF
    // operations, from T^0 = 0: T^{k+1} = (C_s0s1 + T_s1) conditioned on t >= 3, merged with 1.6 + T^k(t + 1.6).
    const PiecewiseConstant c01({0.0, 3.5}, {5.1, 1.2}), c00 = PiecewiseConstant::constant(1.6, 0.0);
    const PiecewiseConstant goal = PiecewiseConstant::constant(0.0, 0.0);
    PiecewiseConstant T = goal, previous;
    int k = 0;
    do
    {
        previous = T;
        T = PiecewiseConstant::merged(goal.relaxed(c01).conditioned(3.0), previous.relaxed(c00));
        ++k;
        if (k == 1)
            checkFunction(T, {0.0, 3.0, 3.5}, {1.6, 5.1, 1.2});
        if (k == 2)
            checkFunction(T, {0.0, 1.4, 1.9, 3.0, 3.5}, {3.2, 6.7, 2.8, 5.1, 1.2});
    } while (T != previous && k < 20);
    BOOST_TEST(k == 4);  // "converges after 4 iterations (T^4 = T^3)"
    // Eq. 5.9, left-closed.
    const std::vector<double> times = {0.0, 0.3, 1.4, 1.9, 3.0, 3.5}, values = {8.3, 4.4, 6.7, 2.8, 5.1, 1.2};
    checkFunction(T, times, values);

    // The same evaluation by the solver, the policy imposed through the graph: C_s0s1 only from 3, the self-loop
    // only before 3. With a single choice at every time the optimum is the policy's travel time.
    Figure52 fig(c01.conditioned(3.0), PiecewiseConstant({0.0, 3.0}, {1.6, inf}));
    PfTdspSolver solver(fig.graph);
    BOOST_REQUIRE(solver.solve());
    checkFunction(solver.travelTime(fig.s0), times, values);
    // From 0: two self-transitions (3.2 s), then 5.1 s to s1: 8.3 s.
    const TdspPath p = solver.path(fig.s0, 0.0);
    BOOST_TEST(nodesOf(p) == (std::vector<std::size_t>{0, 0, 0, 1}), tt::per_element());
    BOOST_TEST(p.times.back() == 8.3, tt::tolerance(1e-12));
    // Under the thesis's left-open pieces T(0.3) would be 8.3; left-closed, 0.3 opens the 4.4 piece.
    BOOST_TEST(solver.travelTime(fig.s0)(0.3) == 4.4, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(iteration_cap_gives_realisable_upper_bounds)
{
    Figure52 fig;
    PfTdspSolver solver(fig.graph);
    BOOST_CHECK(solver.status() == PfTdspSolver::Status::Unsolved);
    BOOST_TEST(!solver.solve(2, PfTdspSolver::Schedule::Jacobi));
    BOOST_CHECK(solver.status() == PfTdspSolver::Status::IterationCap);
    BOOST_TEST(solver.iterations() == 2u);
    // T^2: walks of at most two edges.
    checkFunction(solver.travelTime(fig.s0), {0.0, 1.9, 3.5}, {5.1, 2.8, 1.2});
    const TdspPath p = solver.path(fig.s0, 1.0);
    BOOST_TEST(p.times.back() - 1.0 <= solver.travelTime(fig.s0)(1.0) + 1e-12);
    BOOST_TEST(solver.solve());
    BOOST_TEST(solver.iterations() == 4u);
}

BOOST_AUTO_TEST_CASE(unreachable_nodes_null_pieces_and_windows)
{
    TimeDependentGraph g;
    const auto a = g.addNode("a"), b = g.addNode("b"), goal = g.addNode("goal"), island = g.addNode("island");
    (void)island;
    g.addGoal(goal);
    // a -> goal only during [2, 4); b -> a always 1, b can loiter from 1.5 on.
    g.addEdge(a, goal, PiecewiseConstant({2.0, 4.0}, {1.0, inf}));
    g.addEdge(b, a, PiecewiseConstant::constant(1.0, 0.0));
    g.addEdge(b, b, PiecewiseConstant::constant(0.5, 1.5));
    PfTdspSolver solver(g);
    BOOST_REQUIRE(solver.solve());
    checkFunction(solver.travelTime(a), {2.0, 4.0}, {1.0, inf});
    // b: direct to a arriving in [2, 4) for t in [1, 3); before 1 loitering is not yet possible (from 1.5), so
    // [0, 1) is unreachable; from 3 on no walk reaches a in time.
    checkFunction(solver.travelTime(b), {1.0, 3.0}, {2.0, inf});
    BOOST_TEST(solver.travelTime(island).empty());
    BOOST_TEST(solver.path(island, 0.0).nodes.empty());
    BOOST_TEST(solver.path(b, 5.0).nodes.empty());
    BOOST_TEST(solver.policy(b).edgeAt(5.0) == -1);
    const TdspDeparture none = solver.bestDeparture(b, 5.0, 9.0);
    BOOST_TEST(none.travelTime == inf);
    const TdspDeparture some = solver.bestDeparture(b, 0.0, 9.0);
    BOOST_TEST(some.departure == 1.0);
    BOOST_TEST(some.travelTime == 2.0);
}

BOOST_AUTO_TEST_CASE(loiter_until_an_edge_opens)
{
    // The goal edge opens at 10; the self-loop (1 s) is the only way to wait. Departing at 0.5 loiters 10 times.
    TimeDependentGraph g;
    const auto s = g.addNode("s"), goal = g.addNode("goal");
    g.addGoal(goal);
    g.addEdge(s, goal, PiecewiseConstant({0.0, 10.0}, {inf, 2.0}));
    g.addEdge(s, s, PiecewiseConstant::constant(1.0, 0.0));
    PfTdspSolver solver(g);
    BOOST_REQUIRE(solver.solve());
    BOOST_TEST(solver.travelTime(s)(0.5) == 12.0);  // 10 loops to 10.5, then 2
    BOOST_TEST(solver.travelTime(s)(0.0) == 12.0);  // 10 loops to exactly 10
    BOOST_TEST(solver.path(s, 0.5).nodes.size() == 12u);
    BOOST_TEST(solver.iterations() >= 11u);
}

BOOST_AUTO_TEST_CASE(parallel_edges_ties_and_determinism)
{
    TimeDependentGraph g;
    const auto s = g.addNode("s"), goal = g.addNode("goal");
    g.addGoal(goal);
    const auto slow = g.addEdge(s, goal, PiecewiseConstant({0.0, 5.0}, {3.0, 1.0}));
    const auto fast = g.addEdge(s, goal, PiecewiseConstant({0.0, 5.0}, {2.0, 1.0}));
    g.addEdge(s, goal, PiecewiseConstant({0.0}, {inf}));  // never traversable: an empty function
    PfTdspSolver solver(g);
    BOOST_REQUIRE(solver.solve());
    BOOST_TEST(solver.policy(s).edgeAt(1.0) == long(fast));
    BOOST_TEST(solver.policy(s).edgeAt(6.0) == long(slow));  // tie: the first edge
    PfTdspSolver again(g);
    again.solve();
    BOOST_CHECK(again.travelTime(s) == solver.travelTime(s));
    BOOST_TEST(again.policy(s).times == solver.policy(s).times, tt::per_element());
    BOOST_TEST(again.policy(s).edges == solver.policy(s).edges, tt::per_element());
}

BOOST_AUTO_TEST_CASE(graph_validation)
{
    TimeDependentGraph g;
    const auto a = g.addNode("a");
    BOOST_CHECK_THROW(g.addNode("a"), std::invalid_argument);
    BOOST_CHECK_THROW(g.addEdge(a, 7, PiecewiseConstant::constant(1.0, 0.0)), std::invalid_argument);
    BOOST_CHECK_THROW(g.addEdge(a, a, PiecewiseConstant::constant(0.0, 0.0)), std::invalid_argument);
    BOOST_CHECK_THROW(g.addEdge(a, a, PiecewiseConstant::constant(-1.0, 0.0)), std::invalid_argument);
    BOOST_CHECK_THROW(g.addGoal(3), std::invalid_argument);
    BOOST_TEST(g.findNode("a").value() == a);
    BOOST_TEST(!g.findNode("b").has_value());
    BOOST_TEST(g.minTravelTime() == inf);
}

BOOST_AUTO_TEST_CASE(jacobi_iterates_are_walks_of_at_most_k_edges)
{
    // A chain a -> b -> c -> goal: under Jacobi, T_a is finite only from the third iteration on; Gauss-Seidel in
    // goal-first order gets it in the first. Both end at the same T*.
    TimeDependentGraph g;
    const auto a = g.addNode("a"), b = g.addNode("b"), c = g.addNode("c"), goal = g.addNode("goal");
    g.addGoal(goal);
    g.addEdge(a, b, PiecewiseConstant::constant(1.0, 0.0));
    g.addEdge(b, c, PiecewiseConstant::constant(1.0, 0.0));
    g.addEdge(c, goal, PiecewiseConstant::constant(1.0, 0.0));
    PfTdspSolver jacobi(g), gauss(g);
    jacobi.solve(2, PfTdspSolver::Schedule::Jacobi);
    BOOST_TEST(jacobi.travelTime(a).empty());
    BOOST_TEST(jacobi.travelTime(b)(0.0) == 2.0);
    gauss.solve(1, PfTdspSolver::Schedule::GaussSeidel);
    BOOST_TEST(gauss.travelTime(a)(0.0) == 3.0);
    BOOST_TEST(jacobi.solve(100, PfTdspSolver::Schedule::Jacobi));
    BOOST_TEST(jacobi.iterations() == 3u);  // one per edge of the longest walk; nothing is dirty after
    BOOST_TEST(gauss.solve());
    BOOST_TEST(gauss.iterations() == 1u);
    for (std::size_t s = 0; s < g.numNodes(); ++s)
        BOOST_CHECK(jacobi.travelTime(s) == gauss.travelTime(s));
}

BOOST_AUTO_TEST_CASE(breakpoint_budget_stops_with_valid_bounds)
{
    Figure52 fig;
    PfTdspSolver solver(fig.graph);
    PfTdspSolver::Options options;
    options.maxBreakpoints = 3;
    BOOST_TEST(!solver.solve(options));
    BOOST_CHECK(solver.status() == PfTdspSolver::Status::BreakpointCap);
    BOOST_TEST(solver.totalBreakpoints() > 3u);
    const double t = solver.travelTime(fig.s0)(1.0);
    const TdspPath p = solver.path(fig.s0, 1.0);
    BOOST_TEST(p.times.back() - 1.0 <= t + 1e-12);
    options.maxBreakpoints = 100;
    BOOST_TEST(solver.solve(options));
    BOOST_TEST(solver.totalBreakpoints() == 5u);
}

BOOST_AUTO_TEST_CASE(quantized_graph_rounds_to_a_power_of_two_lattice)
{
    Figure52 fig;
    const TimeDependentGraph q = fig.graph.quantized(0.25);
    // 5.1 -> 5.25 (up), 1.2 -> 1.25, 3.5 stays, self-loop 1.6 -> 1.75.
    BOOST_CHECK(q.edge(fig.direct).travelTime == PiecewiseConstant({0.0, 3.5}, {5.25, 1.25}));
    BOOST_CHECK(q.edge(fig.loop).travelTime == PiecewiseConstant::constant(1.75, 0.0));
    BOOST_TEST(q.isGoal(fig.s1));
    BOOST_TEST(q.name(fig.s0) == "s0");
    // Breakpoints round to the nearest lattice point; a piece rounding leaves empty disappears.
    TimeDependentGraph g;
    const auto a = g.addNode("a");
    g.addEdge(a, a, PiecewiseConstant({0.1, 0.2, 0.9}, {1.0, 2.0, 3.0}));
    BOOST_CHECK(g.quantized(1.0).edge(0).travelTime == PiecewiseConstant({0.0, 1.0}, {2.0, 3.0}));
    BOOST_CHECK_THROW(g.quantized(0.3), std::invalid_argument);
    BOOST_CHECK_THROW(g.quantized(0.0), std::invalid_argument);
    // On the lattice every breakpoint of the solution is a multiple of the step.
    PfTdspSolver solver(q);
    BOOST_REQUIRE(solver.solve());
    for (double t : solver.travelTime(fig.s0).times())
        BOOST_TEST(std::fmod(t, 0.25) == 0.0);
}

BOOST_AUTO_TEST_CASE(stop_callback_ends_the_solve_within_its_limit)
{
    // A 100 x 100 lattice of two-way edges with 50 random pieces each: Jacobi needs about 200 iterations and a
    // second of this machine to converge, longer than every limit below.
    constexpr int n = 100;
    constexpr int pieces = 50;
    TimeDependentGraph graph;
    for (int i = 0; i < n * n; ++i)
        graph.addNode("s" + std::to_string(i));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> value(1.0, 3.0);
    auto edge = [&](int a, int b)
    {
        std::vector<double> times, values;
        for (int k = 0; k < pieces; ++k)
        {
            times.push_back(100.0 * k / pieces);
            // On a quarter-second lattice the functions stay bounded (no combinatorial breakpoint growth).
            values.push_back(std::ceil(value(rng) * 4.0) / 4.0);
        }
        graph.addEdge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), PiecewiseConstant(times, values));
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
            const int i = y * n + x;
            if (x + 1 < n)
            {
                edge(i, i + 1);
                edge(i + 1, i);
            }
            if (y + 1 < n)
            {
                edge(i, i + n);
                edge(i + n, i);
            }
        }
    graph.addGoal(static_cast<std::size_t>(n * n - 1));
    for (double limit : {0.05, 0.2, 0.6})
    {
        PfTdspSolver solver(graph);
        PfTdspSolver::Options options;
        options.schedule = PfTdspSolver::Schedule::Jacobi;
        const auto begin = std::chrono::steady_clock::now();
        auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        options.stop = [&] { return elapsed() > limit; };
        BOOST_TEST(!solver.solve(options));
        const double wall = elapsed();
        BOOST_TEST_MESSAGE("limit " << limit << " s: stopped after " << wall << " s, " << solver.iterations()
                                    << " iterations");
        // Stopped, not converged: the solve alone takes longer than the limit.
        BOOST_CHECK(solver.status() == PfTdspSolver::Status::Stopped);
        BOOST_TEST(wall <= 1.05 * limit + 0.1);
    }
}
