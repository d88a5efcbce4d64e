// HeadingShooter (surface vessel) against the closed forms, an independent RK4 and impossible targets.
#define BOOST_TEST_MODULE heading_shooter
#include <boost/test/unit_test.hpp>
#include "SteerTestSupport.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

#include <memory>
#include <vector>

using namespace ompl::glider;
using namespace steer_test;

namespace
{
    std::string statusName(ShotStatus status)
    {
        return toString(status);
    }

    // Independent oracle for a uniform current: the ground velocity V u(phi) + c must point at the target. Scan
    // phi for zeros of cross(ground, delta) with a positive closing speed and keep the fastest arrival.
    double uniformOracle(double speed, const Eigen::Vector2d &current, const Eigen::Vector2d &delta, double &headingOut)
    {
        const auto cross = [&](double phi)
        {
            const Eigen::Vector2d g = speed * Eigen::Vector2d(std::cos(phi), std::sin(phi)) + current;
            return g.x() * delta.y() - g.y() * delta.x();
        };
        double best = 0.0;
        const int n = 7200;
        for (int i = 0; i < n; ++i)
        {
            double a = -kPi + 2.0 * kPi * i / n, b = -kPi + 2.0 * kPi * (i + 1) / n;
            const double fa = cross(a);
            if ((fa > 0.0) == (cross(b) > 0.0))
                continue;
            for (int k = 0; k < 100; ++k)
            {
                const double m = 0.5 * (a + b);
                ((cross(m) > 0.0) == (fa > 0.0) ? a : b) = m;
            }
            const double phi = 0.5 * (a + b);
            const Eigen::Vector2d g = speed * Eigen::Vector2d(std::cos(phi), std::sin(phi)) + current;
            const double closing = g.dot(delta.normalized());
            if (closing <= 0.0)
                continue;
            const double t = delta.norm() / closing;
            if (best == 0.0 || t < best)
            {
                best = t;
                headingOut = phi;
            }
        }
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(still_water_closed_form)
{
    const AsvModel asv(1.2, 15.0);
    const HeadingShooter shooter(asv, std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()), nullptr);
    Random random(3);
    for (int i = 0; i < 100; ++i)
    {
        const Eigen::Vector3d from(random.uniform(-500, 500), random.uniform(-500, 500), 0.0);
        const Eigen::Vector3d target = from + Eigen::Vector3d(random.uniform(-900, 900), random.uniform(-900, 900), 30);
        const Shot shot = shooter.shoot(from, target, 10.0);
        BOOST_REQUIRE(shot.feasible());
        const Eigen::Vector2d d = (target - from).head<2>();
        BOOST_TEST(std::abs(wrapAngle(shot.trim.heading - std::atan2(d.y(), d.x()))) <= 1e-12);
        BOOST_TEST(std::abs(shot.duration - d.norm() / 1.2) <= 1e-9 * shot.duration);
        BOOST_TEST(shot.residual <= 1e-9);
        BOOST_TEST(shot.trim.glideAngle == 0.0);
        BOOST_TEST(shot.trim.ballast == 0.0);
        // Depth is kept, the target's ignored; energy is hotel only.
        BOOST_TEST(shot.trajectory.back().p.z() == 0.0);
        BOOST_TEST(std::abs(shot.energy.hotel - 15.0 * shot.duration) <= 1e-9);
        BOOST_TEST(shot.energy.total() == shot.energy.hotel);
    }
}

BOOST_AUTO_TEST_CASE(uniform_flow_closed_form)
{
    const AsvModel asv(1.0);
    Random random(8);
    int compared = 0;
    for (int i = 0; i < 60; ++i)
    {
        const Eigen::Vector3d current(random.uniform(-0.9, 0.9), random.uniform(-0.9, 0.9), 0.0);
        const HeadingShooter shooter(asv, std::make_shared<UniformFlow>(current), nullptr);
        const Eigen::Vector3d from(0, 0, 0);
        const Eigen::Vector3d target(random.uniform(-900, 900), random.uniform(-900, 900), 0.0);
        const Shot shot = shooter.shoot(from, target, 0.0);
        double heading = 0.0;
        const double oracle = uniformOracle(1.0, current.head<2>(), target.head<2>(), heading);
        if (oracle == 0.0 || oracle > shooter.settings().maxDuration)
        {
            BOOST_TEST(!shot.feasible());
            continue;
        }
        ++compared;
        BOOST_REQUIRE(shot.feasible());
        BOOST_TEST(std::abs(shot.duration - oracle) <= 1e-6 * oracle);
        BOOST_TEST(std::abs(wrapAngle(shot.trim.heading - heading)) <= 1e-9);
        BOOST_TEST(shot.residual <= 1e-6);
    }
    BOOST_TEST(compared >= 40);
}

BOOST_AUTO_TEST_CASE(gyre_and_depth_decaying_random_targets)
{
    struct Case
    {
        double speed;
        FlowFieldPtr flow;
        double minFeasible;
    };
    // The last gyre is nearly as fast as the vessel: only mean-current restarts find most of its connections.
    const std::vector<Case> cases = {{0.8, std::make_shared<TaylorGreenFlow>(0.5, 600.0), 0.9},
                                     {0.8, std::make_shared<DepthDecayingFlow>(0.4, 0.3, 100.0), 0.9},
                                     {1.0, std::make_shared<TaylorGreenFlow>(0.9, 400.0), 0.85}};
    for (const auto &c : cases)
    {
        const AsvModel asv(c.speed);
        const HeadingShooter shooter(asv, c.flow, nullptr);
        Random random(17);
        int feasible = 0;
        const int count = 120;
        for (int i = 0; i < count; ++i)
        {
            const Eigen::Vector3d from(random.uniform(-1000, 1000), random.uniform(-1000, 1000), random.uniform(0, 50));
            const double bearing = random.uniform(-kPi, kPi), range = random.uniform(20, 1000);
            const Eigen::Vector3d target =
                from + Eigen::Vector3d(range * std::cos(bearing), range * std::sin(bearing), 7);
            const double t0 = random.uniform(0, 500);
            const Shot shot = shooter.shoot(from, target, t0);
            if (!shot.feasible())
            {
                BOOST_TEST(statusName(shot.status) == "unreachable");
                continue;
            }
            ++feasible;
            const Eigen::Vector3d goal(target.x(), target.y(), from.z());
            BOOST_TEST(shot.residual <= shooter.settings().tolerance);
            BOOST_TEST((shot.trajectory.back().p - goal).norm() <= shooter.settings().tolerance);
            const Eigen::Vector3d end =
                rk4(*c.flow, asv.waterVelocity(shot.trim.heading), from, t0, shot.duration, 0.25, true);
            BOOST_TEST((end - goal).norm() <= shooter.settings().tolerance);
        }
        BOOST_TEST_MESSAGE(c.flow->typeName()
                           << " at " << c.flow->maxSpeed() << " m/s: " << feasible << " of " << count << " feasible");
        BOOST_TEST(feasible >= c.minFeasible * count);
    }
}

BOOST_AUTO_TEST_CASE(impossible_targets)
{
    const AsvModel asv(1.0);
    const HeadingShooter against(asv, std::make_shared<UniformFlow>(Eigen::Vector3d(1.5, 0, 0)), nullptr);
    BOOST_TEST(statusName(against.shoot({0, 0, 0}, {-500, 0, 0}, 0).status) == "unreachable");
    BOOST_TEST(against.shoot({0, 0, 0}, {500, 100, 0}, 0).feasible());
    const HeadingShooter calm(asv, std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()), nullptr);
    BOOST_TEST(statusName(calm.shoot({0, 0, 0}, {4000, 0, 0}, 0).status) == "unreachable");  // > maxDuration

    auto env = std::make_shared<Environment>(Eigen::Vector3d(-1000, -1000, 0), Eigen::Vector3d(1000, 1000, 0));
    IslandSpec island;
    island.center = {200, 0};
    island.semiAxes = {60, 30};
    env->addIsland(island);
    const HeadingShooter boxed(asv, std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()), env);
    BOOST_TEST(statusName(boxed.shoot({0, 0, 0}, {400, 0, 0}, 0).status) == "collision");
    BOOST_TEST(boxed.shoot({0, 0, 0}, {400, 300, 0}, 0).feasible());

    const HeadingShooter forecast(asv, std::make_shared<ForecastFlow>(Eigen::Vector3d(0.2, 0, 0), 300.0), nullptr);
    BOOST_TEST(statusName(forecast.shoot({0, 0, 0}, {800, 0, 0}, 0).status) == "beyond_forecast");
    BOOST_TEST(statusName(forecast.shoot({0, 0, 0}, {100, 0, 0}, 400).status) == "beyond_forecast");
    BOOST_TEST(forecast.shoot({0, 0, 0}, {200, 0, 0}, 0).feasible());
}
