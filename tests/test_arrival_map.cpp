// The earliest-arrival lattice against analytic Zermelo times: uniform currents along lattice directions, a current
// that grows in time, a cross current stronger than the vehicle, and an island the route must go round.
#define BOOST_TEST_MODULE arrival_map
#include <boost/test/unit_test.hpp>

#include <cmath>
#include "TestFlows.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/steer/ArrivalMap.hpp"

using namespace ompl::glider;

namespace
{
    /** An eastward current growing linearly in time: u = a + b t. */
    class RampFlow : public FlowField
    {
    public:
        RampFlow(double a, double b) : a_(a), b_(b) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &, double t) const override { return {a_ + b_ * t, 0.0, 0.0}; }
        bool isTimeVarying() const override { return true; }
        double maxSpeed() const override { return 10.0; }
        std::string typeName() const override { return "test_ramp"; }

    private:
        double a_, b_;
    };

    /** A 12 x 6 km box of 125 m cells, still water 100 m deep. */
    ArrivalQuery boxQuery(const Eigen::Vector2d &start, const Eigen::Vector2d &goal)
    {
        ArrivalQuery q;
        q.lower = {0.0, 0.0};
        q.upper = {12000.0, 6000.0};
        q.depths = {50.0};
        q.speed = 1.0;
        q.start = start;
        q.goal = goal;
        q.goalTolerance = 1.0;
        q.cellsAcross = 96;
        return q;
    }

    const Environment &openBox()
    {
        static const Environment env(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(12000.0, 6000.0, 100.0));
        return env;
    }

    /** Ground speed of a vehicle of speed V holding a line along unit u against current c (Zermelo). */
    double zermelo(const Eigen::Vector2d &c, const Eigen::Vector2d &u, double V)
    {
        const double cross = u.x() * c.y() - u.y() * c.x();
        return c.dot(u) + std::sqrt(V * V - cross * cross);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_current_along_lattice_directions_is_exact)
{
    const testflows::UniformFlow flow(Eigen::Vector3d(0.3, 0.2, 0.0));
    // Cell centres at 62.5 + 125 k: east, a diagonal and a knight's move from the start.
    const Eigen::Vector2d start(1062.5, 1062.5);
    for (const Eigen::Vector2d &goal :
         {Eigen::Vector2d(11062.5, 1062.5), Eigen::Vector2d(5062.5, 5062.5), Eigen::Vector2d(9062.5, 5062.5)})
    {
        const ArrivalMap map(flow, openBox(), boxQuery(start, goal));
        BOOST_REQUIRE(map.reachesGoal());
        const Eigen::Vector2d d = goal - start;
        const double exact = d.norm() / zermelo(Eigen::Vector2d(0.3, 0.2), d.normalized(), 1.0);
        BOOST_TEST(map.fastestArrival() == exact, boost::test_tools::tolerance(1e-6));
        BOOST_TEST(map.timeToGo(start) == exact, boost::test_tools::tolerance(1e-5));
        BOOST_TEST(map.timeToGo(goal) == 0.0);
        // Every route point lies on the straight line, in order of time.
        for (std::size_t k = 1; k < map.route().size(); ++k)
        {
            const Eigen::Vector2d r = map.route()[k].xy - start;
            BOOST_TEST(std::abs(r.x() * d.y() - r.y() * d.x()) / d.norm() < 1e-6);
            BOOST_TEST(map.route()[k].t >= map.route()[k - 1].t);
        }
    }
}

BOOST_AUTO_TEST_CASE(current_growing_in_time)
{
    // u = a + b t east: the goal D east is reached at T with (V + a) T + b T^2 / 2 = D.
    const double a = -0.4, b = 2e-4, V = 1.0, D = 10000.0;
    const RampFlow flow(a, b);
    const ArrivalMap map(flow, openBox(), boxQuery({1062.5, 3062.5}, {1062.5 + D, 3062.5}));
    BOOST_REQUIRE(map.reachesGoal());
    const double exact = (-(V + a) + std::sqrt((V + a) * (V + a) + 2.0 * b * D)) / b;
    BOOST_TEST(map.fastestArrival() == exact, boost::test_tools::tolerance(0.005));
}

BOOST_AUTO_TEST_CASE(cross_current_stronger_than_the_vehicle_has_no_way)
{
    // 1.5 m/s north against a 1 m/s vehicle: every way north-east drifts, the goal due east is out of reach.
    const testflows::UniformFlow flow(Eigen::Vector3d(0.0, 1.5, 0.0));
    const ArrivalMap map(flow, openBox(), boxQuery({1062.5, 1062.5}, {11062.5, 1062.5}));
    BOOST_TEST(!map.reachesGoal());
    BOOST_TEST(std::isinf(map.fastestArrival()));
    BOOST_TEST(!map.aim({1062.5, 1062.5}, 1000.0).has_value());
    // Downstream the same current carries it.
    const ArrivalMap down(flow, openBox(), boxQuery({1062.5, 1062.5}, {3062.5, 5062.5}));
    BOOST_TEST(down.reachesGoal());
}

BOOST_AUTO_TEST_CASE(route_goes_round_an_island)
{
    Environment env(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(12000.0, 6000.0, 100.0));
    IslandSpec island;
    island.center = {6000.0, 3000.0};
    island.semiAxes = {1000.0, 2000.0};
    env.addIsland(island);
    const testflows::UniformFlow still;
    const Eigen::Vector2d start(1062.5, 3062.5), goal(11062.5, 3062.5);
    const ArrivalMap map(still, env, boxQuery(start, goal));
    BOOST_REQUIRE(map.reachesGoal());
    // Longer than the straight line, and no longer than a way over the island's tip (10.81 km) plus the lattice's
    // heading error (at most 2.7 % for 16 directions) and a cell at each end.
    BOOST_TEST(map.fastestArrival() > 10000.0 * 1.02);
    BOOST_TEST(map.fastestArrival() < 2.0 * std::hypot(5000.0, 2062.5) * 1.027 + 250.0);
    for (const auto &r : map.route())
    {
        const Eigen::Vector2d e = (r.xy - island.center).cwiseQuotient(island.semiAxes);
        BOOST_TEST(e.norm() > 1.0);
    }
}

BOOST_AUTO_TEST_CASE(aim_leads_along_the_way)
{
    const testflows::UniformFlow flow(Eigen::Vector3d(0.3, 0.0, 0.0));
    const Eigen::Vector2d start(1062.5, 3062.5), goal(11062.5, 3062.5);
    const ArrivalMap map(flow, openBox(), boxQuery(start, goal));
    const auto aim = map.aim({3000.0, 3062.5}, 1000.0);
    BOOST_REQUIRE(aim.has_value());
    BOOST_TEST(aim->x() >= 4000.0 - 125.0);
    BOOST_TEST(aim->x() <= 4000.0 + 250.0);
    BOOST_TEST(std::abs(aim->y() - 3062.5) < 1e-9);
    // Near the goal it aims at the goal itself.
    const auto last = map.aim({10500.0, 3062.5}, 5000.0);
    BOOST_REQUIRE(last.has_value());
    BOOST_TEST((*last - goal).norm() < 1e-9);
    // Outside the box there is no way on.
    BOOST_TEST(!map.aim({-500.0, 3000.0}, 1000.0).has_value());
    BOOST_CHECK_THROW(ArrivalMap(flow, openBox(),
                                 []
                                 {
                                     ArrivalQuery q;
                                     return q;
                                 }()),
                      std::exception);
}

BOOST_AUTO_TEST_CASE(duration_bound_is_below_zermelos_fastest_time)
{
    // In a uniform current the straight line at full speed is the fastest way (Zermelo); the bound lies below it
    // from every direction, with and against the current, and is not far below it.
    for (const Eigen::Vector2d &c : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(-0.6, 0.1)})
    {
        const testflows::UniformFlow flow(Eigen::Vector3d(c.x(), c.y(), 0.0));
        for (const Eigen::Vector2d &goal :
             {Eigen::Vector2d(11000.0, 3000.0), Eigen::Vector2d(1000.0, 5500.0), Eigen::Vector2d(8000.0, 500.0)})
        {
            ArrivalQuery q = boxQuery({1000.0, 3000.0}, goal);
            q.goalTolerance = 200.0;
            const Eigen::Vector2d d = goal - q.start;
            const double reach = d.norm() - q.goalTolerance;
            const double exact = reach / zermelo(c, d.normalized(), q.speed);
            const double bound = fastestArrivalBound(flow, q, 0.0, 100.0);
            BOOST_TEST_CONTEXT("current " << c.transpose() << ", goal " << goal.transpose())
            {
                BOOST_TEST(bound <= exact);
                BOOST_TEST(bound >= 0.5 * reach / (q.speed + c.norm()));
            }
        }
    }
}

namespace
{
    /** 0.1 m/s east west of x = 10 km, a 2 m/s jet north beyond it: a strong current off the route. */
    class JetFlow : public FlowField
    {
    public:
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            return p.x() < 10000.0 ? Eigen::Vector3d(0.1, 0.0, 0.0) : Eigen::Vector3d(0.0, 2.0, 0.0);
        }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return 2.0; }
        double maxSpeedIn(const Eigen::Vector3d &, const Eigen::Vector3d &upper) const override
        {
            return upper.x() < 10000.0 ? 0.1 : 2.0;
        }
        std::string typeName() const override { return "test_jet"; }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(duration_bound_lets_only_currents_near_the_route_help)
{
    // An 8 km route in the 0.1 m/s water 2 km from the jet: the fastest way takes 8000 / 1.1 s; the box's
    // strongest current would allow 8000 / 3 s.
    const JetFlow flow;
    ArrivalQuery q = boxQuery({1000.0, 1000.0}, {9000.0, 1000.0});
    const double exact = 8000.0 / 1.1, bound = fastestArrivalBound(flow, q, 0.0, 100.0);
    BOOST_TEST_MESSAGE("bound " << bound << " s, fastest " << exact << " s, box-wide " << 8000.0 / 3.0 << " s");
    BOOST_TEST(bound <= exact);
    BOOST_TEST(bound >= 0.75 * exact);
}
