// The PF algebra of thesis section 3.4 under the left-closed convention, each operation checked pointwise against
// its definition at every breakpoint, just before it and between breakpoints (dyadic data: exact arithmetic).
#define BOOST_TEST_MODULE piecewise_constant
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>
#include "ompl_glider/tdsp/PiecewiseConstant.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double inf = std::numeric_limits<double>::infinity();

    /** Sample times: every breakpoint of the given functions, a quarter before and after, and far outside. */
    std::vector<double> samples(const std::vector<const PiecewiseConstant *> &fs)
    {
        std::set<double> ts = {-100.0, 100.0};
        for (const auto *f : fs)
            for (double t : f->times())
                for (double d : {-0.25, -0.125, 0.0, 0.125})
                    ts.insert(t + d);
        return {ts.begin(), ts.end()};
    }

    /** Deterministic dyadic random functions. */
    struct Rng
    {
        std::uint64_t state;
        int below(int n)
        {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(n));
        }
    };

    PiecewiseConstant randomFunction(Rng &rng, bool allowNull)
    {
        std::vector<double> t, v;
        double x = 0.25 * rng.below(8);
        const int n = 1 + rng.below(5);
        for (int i = 0; i < n; ++i)
        {
            t.push_back(x);
            v.push_back(allowNull && rng.below(4) == 0 ? inf : 0.25 * (1 + rng.below(20)));
            x += 0.25 * (1 + rng.below(10));
        }
        return PiecewiseConstant(t, v);
    }

    void checkCanonical(const PiecewiseConstant &f)
    {
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            if (i == 0)
                BOOST_CHECK(f.values()[0] != inf);
            else
            {
                BOOST_CHECK(f.times()[i - 1] < f.times()[i]);
                BOOST_CHECK(f.values()[i - 1] != f.values()[i]);
            }
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(left_closed_evaluation)
{
    // Example 3.2 (edge s0 -> s1 of Fig. 3.5) in this project's convention.
    const PiecewiseConstant f({0.0, 3.5}, {5.1, 1.2});
    BOOST_TEST(f(-0.5) == inf);  // undefined before the first breakpoint
    BOOST_TEST(f(0.0) == 5.1);   // the left end belongs to its piece
    BOOST_TEST(f(1.0) == 5.1);   // example 3.1: depart at 1, travel 5.1
    BOOST_TEST(f(std::nextafter(3.5, 0.0)) == 5.1);
    BOOST_TEST(f(3.5) == 1.2);
    BOOST_TEST(f(3.6) == 1.2);  // example 3.1: depart at 3.6, travel 1.2
    BOOST_TEST(f(1e9) == 1.2);  // the last value holds forever
    BOOST_TEST(f.pieceIndex(-1.0) == -1);
    BOOST_TEST(f.pieceIndex(3.5) == 1);
    BOOST_TEST(PiecewiseConstant()(0.0) == inf);
}

BOOST_AUTO_TEST_CASE(construction_is_canonical_and_validated)
{
    const PiecewiseConstant f({0.0, 1.0, 2.0, 3.0, 4.0}, {inf, 2.0, 2.0, inf, 1.0});
    BOOST_TEST(f.times() == (std::vector<double>{1.0, 3.0, 4.0}), boost::test_tools::per_element());
    BOOST_TEST(f.values() == (std::vector<double>{2.0, inf, 1.0}), boost::test_tools::per_element());
    BOOST_TEST(f(0.5) == inf);
    BOOST_TEST(f(2.5) == 2.0);
    BOOST_TEST(f(3.0) == inf);
    BOOST_TEST(PiecewiseConstant({0.0}, {inf}).empty());
    BOOST_TEST(f.minValue() == 1.0);
    BOOST_CHECK_THROW(PiecewiseConstant({0.0, 1.0}, {1.0}), std::invalid_argument);
    BOOST_CHECK_THROW(PiecewiseConstant({1.0, 1.0}, {1.0, 2.0}), std::invalid_argument);
    BOOST_CHECK_THROW(PiecewiseConstant({2.0, 1.0}, {1.0, 2.0}), std::invalid_argument);
    BOOST_CHECK_THROW(PiecewiseConstant({0.0}, {std::nan("")}), std::invalid_argument);
    BOOST_CHECK_THROW(PiecewiseConstant({inf}, {1.0}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(minimum_splits_at_argmin_changes_and_merges_back)
{
    // Value 2 throughout, first from a, then (a being undefined from 1) from b: the minimum keeps the split where
    // the argmin changes; merging equal neighbours removes it.
    const PiecewiseConstant a({0.0, 1.0}, {2.0, inf}), b({1.0}, {2.0});
    std::vector<int> argmin;
    PiecewiseConstant m = PiecewiseConstant::minimum({a, b}, &argmin);
    BOOST_TEST(m.times() == (std::vector<double>{0.0, 1.0}), boost::test_tools::per_element());
    BOOST_TEST(m.values() == (std::vector<double>{2.0, 2.0}), boost::test_tools::per_element());
    BOOST_TEST(argmin == (std::vector<int>{0, 1}), boost::test_tools::per_element());
    m.mergeEqualNeighbours();
    BOOST_CHECK(m == PiecewiseConstant::constant(2.0, 0.0));
    // Ties go to the first function.
    PiecewiseConstant::minimum({b, PiecewiseConstant::constant(2.0, 0.0)}, &argmin);
    BOOST_TEST(argmin == (std::vector<int>{1, 0}), boost::test_tools::per_element());
    m.clear();
    BOOST_TEST(m.empty());
}

BOOST_AUTO_TEST_CASE(operations_match_their_pointwise_definitions)
{
    Rng rng{7};
    for (int trial = 0; trial < 300; ++trial)
    {
        const PiecewiseConstant f = randomFunction(rng, true), g = randomFunction(rng, true);
        const double c = 0.25 * (rng.below(9) - 4), p = 0.25 * rng.below(40);
        const PiecewiseConstant sum = f + g;
        const PiecewiseConstant scaled = f.scaled(c);
        const PiecewiseConstant cond = f.conditioned(p);
        const PiecewiseConstant merged = PiecewiseConstant::merged(f, g);
        const PiecewiseConstant shifted = f.shifted(p);
        const PiecewiseConstant composed = f.composed(g);
        const PiecewiseConstant relaxed = f.relaxed(g);
        std::vector<int> argmin;
        const PiecewiseConstant h = randomFunction(rng, true);
        const PiecewiseConstant mn = PiecewiseConstant::minimum({f, g, h}, &argmin);
        BOOST_REQUIRE_EQUAL(argmin.size(), mn.size());
        for (const auto *r : {&sum, &scaled, &cond, &merged, &shifted, &composed, &relaxed})
            checkCanonical(*r);
        const double fStart = f.empty() ? inf : f.times().front();
        for (double t : samples({&f, &g, &h, &sum, &cond, &merged, &shifted, &composed, &relaxed, &mn}))
        {
            BOOST_TEST_CONTEXT("trial " << trial << " t = " << t)
            {
                BOOST_CHECK_EQUAL(sum(t), f(t) + g(t));
                BOOST_CHECK_EQUAL(scaled(t), f(t) == inf ? inf : c * f(t));
                BOOST_CHECK_EQUAL(cond(t), t >= p ? f(t) : inf);
                BOOST_CHECK_EQUAL(merged(t), t >= fStart ? f(t) : g(t));
                BOOST_CHECK_EQUAL(shifted(t), f(t + p));
                BOOST_CHECK_EQUAL(composed(t), g(t) == inf ? inf : f(t + g(t)));
                BOOST_CHECK_EQUAL(relaxed(t), g(t) + (g(t) == inf ? inf : f(t + g(t))));
                const double m = std::min({f(t), g(t), h(t)});
                BOOST_CHECK_EQUAL(mn(t), m);
                const long k = mn.pieceIndex(t);
                const int label = k < 0 ? -1 : argmin[static_cast<std::size_t>(k)];
                if (m == inf)
                    BOOST_CHECK_EQUAL(label, -1);
                else
                {
                    // The first function attaining the minimum.
                    const double vs[3] = {f(t), g(t), h(t)};
                    int first = 0;
                    while (vs[first] != m)
                        ++first;
                    BOOST_CHECK_EQUAL(label, first);
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(recursion_is_the_merge_of_conditioned_shifts)
{
    // Eq. 3.15: f(t + g(t)) = (f(t + p_1) - cond p_1) (+) ... (+) (f(t + p_n) - cond p_n), with g's breakpoints
    // p_k, written left-closed. f is finite everywhere it is defined, so merging by domain start is exact.
    const PiecewiseConstant f({0.0, 2.0, 5.0, 6.5}, {3.0, 1.0, 4.0, 0.5});
    const PiecewiseConstant g({0.0, 1.5, 4.0}, {2.0, 0.5, 1.0});
    PiecewiseConstant acc;
    for (std::size_t k = g.size(); k-- > 0;)
        acc = PiecewiseConstant::merged(acc, f.shifted(g.values()[k]).conditioned(g.times()[k]));
    BOOST_CHECK(acc == f.composed(g));
    // Worked by hand: t in [0, 1.5) arrives at t + 2 in [2, 3.5): 1; [1.5, 4) at t + 0.5 in [2, 4.5): 1;
    // [4, 4.5) at t + 1 in [5, 5.5): 4; from 5.5 on at t + 1 >= 6.5: 0.5.
    BOOST_CHECK(f.composed(g) == PiecewiseConstant({0.0, 4.0, 5.5}, {1.0, 4.0, 0.5}));
}

BOOST_AUTO_TEST_CASE(relaxation_of_a_non_fifo_edge)
{
    // The self-loop of Fig. 5.2 composed with the first iterate T^1_s0 = C_s0s1: 1.6 + T^1(t + 1.6).
    const PiecewiseConstant loop = PiecewiseConstant::constant(1.6, 0.0);
    const PiecewiseConstant t1({0.0, 3.5}, {5.1, 1.2});
    const PiecewiseConstant t2 = t1.relaxed(loop);
    BOOST_REQUIRE_EQUAL(t2.size(), 2u);
    BOOST_TEST(t2.times()[0] == 0.0);
    BOOST_TEST(t2.times()[1] == 1.9, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(t2.values()[0] == 6.7, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(t2.values()[1] == 2.8, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(preimage_is_consistent_with_forward_arithmetic)
{
    // Exact differences stay exact; inexact ones give the smallest double whose forward step reaches p.
    BOOST_TEST(PiecewiseConstant::preimage(10.0, 5.0) == 5.0);
    BOOST_TEST(PiecewiseConstant::preimage(3.5, 1.6) == 3.5 - 1.6);
    Rng rng{11};
    for (int i = 0; i < 2000; ++i)
    {
        const double p = 0.1 * rng.below(1000) + 0.01 * rng.below(100);
        const double c = 0.1 * (1 + rng.below(300)) + 0.001 * rng.below(10);
        const double t = PiecewiseConstant::preimage(p, c);
        BOOST_TEST_CONTEXT("p = " << p << " c = " << c)
        {
            BOOST_CHECK(t + c >= p);
            const double d = p - c, back = d - p;
            if ((p - (d - back)) + (-c - back) != 0.0)
                BOOST_CHECK(std::nextafter(t, -inf) + c < p);
            else
                BOOST_CHECK_EQUAL(t, d);
            // Decimal data: the relaxation at the breakpoint and just before agrees with a forward step.
            const PiecewiseConstant f({0.0, p}, {2.0, 1.0});
            const PiecewiseConstant r = f.relaxed(PiecewiseConstant::constant(c, -1e6));
            // In the exact case a double just below t may still round up onto p: the sub-ulp sliver documented in
            // docs/tdsp.md, where real arithmetic (not fl) decides.
            const bool exact = t == d;
            for (double x : {t, std::nextafter(t, inf), std::nextafter(t, -inf), t - 0.5})
                if (!exact || x >= t || x == t - 0.5)
                    BOOST_CHECK_EQUAL(r(x), c + f(x + c));
        }
    }
}

BOOST_AUTO_TEST_CASE(scale_rejects_non_finite_factors)
{
    BOOST_CHECK_THROW(PiecewiseConstant::constant(1.0, 0.0).scaled(inf), std::invalid_argument);
    BOOST_CHECK_THROW(PiecewiseConstant::constant(1.0, 0.0).shifted(inf), std::invalid_argument);
    BOOST_CHECK(PiecewiseConstant::merged(PiecewiseConstant(), PiecewiseConstant::constant(2.0, 1.0)) ==
                PiecewiseConstant::constant(2.0, 1.0));
}
