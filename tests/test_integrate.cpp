// Integration of p' = v_water + v_flow against closed forms and against an independent fixed-step RK4.
#define BOOST_TEST_MODULE integrate
#include <boost/test/unit_test.hpp>
#include "SteerTestSupport.hpp"
#include "ompl_glider/steer/Integrate.hpp"

using namespace ompl::glider;
using namespace steer_test;

namespace
{
    void checkSamples(const Trajectory &trajectory, double t0, double tEnd, double maxStep)
    {
        BOOST_REQUIRE(trajectory.size() >= 2);
        BOOST_TEST(trajectory.front().t == t0);
        BOOST_TEST(trajectory.back().t == tEnd);
        for (std::size_t i = 1; i < trajectory.size(); ++i)
        {
            BOOST_TEST(trajectory[i].t > trajectory[i - 1].t);
            BOOST_TEST(trajectory[i].t - trajectory[i - 1].t <= maxStep + 1e-9);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_is_a_straight_line)
{
    const UniformFlow flow({0.2, -0.1, 0.05});
    const Eigen::Vector3d water(0.5, 0.3, -0.1);  // east, north, up: sinking at 0.1 m/s
    const Eigen::Vector3d p0(10.0, -20.0, 5.0);
    IntegratorSettings settings;
    const Trajectory trajectory = integrateConstantVelocity(flow, water, p0, 100.0, 900.0, settings);
    checkSamples(trajectory, 100.0, 1000.0, settings.maxStep);
    // z is depth: up velocity -0.1 + 0.05 = -0.05 m/s makes it grow by 45 m.
    const Eigen::Vector3d expected = p0 + 900.0 * Eigen::Vector3d(0.7, 0.2, 0.05);
    BOOST_TEST((trajectory.back().p - expected).norm() <= 1e-9);
    for (const auto &sample : trajectory)
        BOOST_TEST((sample.p - (p0 + (sample.t - 100.0) * Eigen::Vector3d(0.7, 0.2, 0.05))).norm() <= 1e-9);
}

BOOST_AUTO_TEST_CASE(depth_decaying_flow_closed_form)
{
    // Diving at w (up) = -0.2 m/s from z0 = 10 m: z(t) = z0 + 0.2 t, and
    // x(t) = x0 + a t + u0 (t - z0 t / D - 0.2 t^2 / (2 D)) while z < D.
    const double u0 = 0.4, v0 = -0.3, decay = 500.0, z0 = 10.0, a = 0.6, t = 2000.0;
    const DepthDecayingFlow flow(u0, v0, decay);
    const Trajectory trajectory =
        integrateConstantVelocity(flow, {a, 0.0, -0.2}, {0.0, 0.0, z0}, 0.0, t, IntegratorSettings());
    const double drift = t - z0 * t / decay - 0.2 * t * t / (2.0 * decay);
    const Eigen::Vector3d expected(a * t + u0 * drift, v0 * drift, z0 + 0.2 * t);
    BOOST_TEST((trajectory.back().p - expected).norm() <= 1e-6);
}

BOOST_AUTO_TEST_CASE(taylor_green_against_rk4)
{
    const TaylorGreenFlow flow(0.5, 800.0);
    Random random(7);
    for (int i = 0; i < 20; ++i)
    {
        const Eigen::Vector3d p0(random.uniform(-1000, 1000), random.uniform(-1000, 1000), random.uniform(0, 200));
        const double heading = random.uniform(-kPi, kPi);
        const Eigen::Vector3d water(0.8 * std::cos(heading), 0.8 * std::sin(heading), random.uniform(-0.2, 0.2));
        const double duration = random.uniform(10.0, 3000.0);
        const Trajectory trajectory = integrateConstantVelocity(flow, water, p0, 0.0, duration);
        checkSamples(trajectory, 0.0, duration, IntegratorSettings().maxStep);
        const Eigen::Vector3d reference = rk4(flow, water, p0, 0.0, duration, 0.1);
        BOOST_TEST((trajectory.back().p - reference).norm() <= 2e-3);
    }
}

BOOST_AUTO_TEST_CASE(hold_depth_ignores_vertical_motion)
{
    const UniformFlow flow({0.1, 0.0, 0.3});
    IntegratorSettings settings;
    settings.holdDepth = true;
    const Trajectory trajectory = integrateConstantVelocity(flow, {1.0, 0.0, -0.5}, {0, 0, 0}, 0.0, 100.0, settings);
    BOOST_TEST((trajectory.back().p - Eigen::Vector3d(110.0, 0.0, 0.0)).norm() <= 1e-9);
    for (const auto &sample : trajectory)
        BOOST_TEST(sample.p.z() == 0.0);
}

BOOST_AUTO_TEST_CASE(until_a_plane_in_uniform_flow)
{
    const UniformFlow flow({0.25, 0.0, 0.0});
    IntegratorSettings settings;
    Trajectory trajectory;
    const auto plane = [](const Eigen::Vector3d &p) { return p.x() - 300.0; };
    BOOST_TEST(integrateUntil(flow, {0.75, 0.1, 0.0}, {0, 0, 0}, 50.0, 3600.0, plane, trajectory, settings));
    // x = 1.0 t reaches 300 m at t = 300 s after departure.
    BOOST_TEST(std::abs(trajectory.back().t - 350.0) <= 2.0 * settings.absTol);
    BOOST_TEST(plane(trajectory.back().p) >= 0.0);
    BOOST_TEST(plane(trajectory.back().p) <= settings.absTol);
    for (std::size_t i = 0; i + 1 < trajectory.size(); ++i)
        BOOST_TEST(plane(trajectory[i].p) < 0.0);

    // Never reaching the plane: the whole trajectory comes back.
    BOOST_TEST(!integrateUntil(flow, {-0.75, 0.1, 0.0}, {0, 0, 0}, 0.0, 600.0, plane, trajectory, settings));
    BOOST_TEST(trajectory.back().t == 600.0);

    // Starting on the line is not a crossing; coming back to it is.
    const auto line = [](const Eigen::Vector3d &p) { return p.y(); };
    const TaylorGreenFlow gyre(0.0, 1.0);
    BOOST_TEST(!integrateUntil(gyre, {1.0, 0.5, 0.0}, {0, 0, 0}, 0.0, 100.0, line, trajectory, settings));
}

BOOST_AUTO_TEST_CASE(until_a_circle_in_a_gyre)
{
    // The first exit from a circle of radius 150 m around the start, in the gyre, checked against RK4: the
    // trajectory up to the reported time matches the reference and ends on the circle.
    const TaylorGreenFlow flow(0.6, 500.0);
    const Eigen::Vector3d p0(120.0, 60.0, 20.0);
    const Eigen::Vector3d water(0.3, -0.2, 0.0);
    const auto circle = [&](const Eigen::Vector3d &p) { return (p - p0).norm() - 150.0; };
    Trajectory trajectory;
    IntegratorSettings settings;
    BOOST_REQUIRE(integrateUntil(flow, water, p0, 0.0, 5000.0, circle, trajectory, settings));
    BOOST_TEST(std::abs(circle(trajectory.back().p)) <= 1e-4);
    const Eigen::Vector3d reference = rk4(flow, water, p0, 0.0, trajectory.back().t, 0.05);
    BOOST_TEST((reference - trajectory.back().p).norm() <= 1e-3);
    for (std::size_t i = 0; i + 1 < trajectory.size(); ++i)
        BOOST_TEST(circle(trajectory[i].p) < 0.0);
}

BOOST_AUTO_TEST_CASE(errors_propagate)
{
    const ForecastFlow forecast({0.1, 0.0, 0.0}, 500.0);
    BOOST_CHECK_THROW(integrateConstantVelocity(forecast, {1, 0, 0}, {0, 0, 0}, 0.0, 1000.0), OutOfDomainError);
    BOOST_CHECK_NO_THROW(integrateConstantVelocity(forecast, {1, 0, 0}, {0, 0, 0}, 0.0, 400.0));
    const UniformFlow still({0, 0, 0});
    BOOST_CHECK_THROW(integrateConstantVelocity(still, {1, 0, 0}, {0, 0, 0}, 0.0, -1.0), std::invalid_argument);
    BOOST_CHECK_THROW(integrateConstantVelocity(still, {1, 0, 0}, {0, 0, 0}, 0.0, std::nan("")), std::invalid_argument);
    const Trajectory single = integrateConstantVelocity(still, {1, 0, 0}, {1, 2, 3}, 5.0, 0.0);
    BOOST_TEST(single.size() == 1u);
    BOOST_TEST(single.front().t == 5.0);
}
