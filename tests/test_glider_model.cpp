// GliderModel against the test vectors (table A.1 defaults) and against the steady-glide force balance that
// eq. A.1 solves, which is an oracle independent of the closed forms.
#define BOOST_TEST_MODULE glider_model
#include <boost/test/unit_test.hpp>
#include "ompl_glider/model/GliderModel.hpp"

#include <cmath>

using namespace ompl::glider;

namespace
{
    constexpr double kDeg = 3.14159265358979323846 / 180.0;

    // True if value rounds to expected at the given number of decimals ("exactly to the digits given").
    bool matchesDigits(double value, double expected, int decimals)
    {
        return std::abs(value - expected) <= 0.5 * std::pow(10.0, -decimals);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(minimum_glide_angle_of_eq_4_7)
{
    const GliderModel model;
    BOOST_TEST(matchesDigits(model.minGlideAngle() / kDeg, 3.7395, 4));
    BOOST_TEST(model.glideAngleMin() == model.minGlideAngle());
    BOOST_TEST(matchesDigits(model.glideAngleMax() / kDeg, 60.0, 12));
}

BOOST_AUTO_TEST_CASE(glide_speed_test_vectors)
{
    const GliderModel model;
    const double mbMax = model.params().mbMax;
    const auto climb = model.glideSpeed(35.0 * kDeg, 0.0);
    BOOST_REQUIRE(climb.has_value());
    BOOST_TEST(matchesDigits(*climb, 1.05967, 5));
    BOOST_TEST(matchesDigits(*climb * std::cos(35.0 * kDeg), 0.86803, 5));
    const auto dive = model.glideSpeed(-30.0 * kDeg, mbMax);
    BOOST_REQUIRE(dive.has_value());
    // The brief lists 0.98893 m/s. Eq. A.1 with table A.1 gives 0.988861 (checked by hand and by the force balance
    // below), and the brief's own symmetry vector forces V(-30, full) = V(30, empty); 0.98893 satisfies neither, so
    // the value of eq. A.1 is pinned here.
    BOOST_TEST(matchesDigits(*dive, 0.98886, 5));
}

BOOST_AUTO_TEST_CASE(full_and_empty_are_mirror_images)
{
    const GliderModel model;
    for (double deg = 3.74; deg <= 90.0; deg += 0.73)
    {
        const auto up = model.glideSpeed(deg * kDeg, 0.0);
        const auto down = model.glideSpeed(-deg * kDeg, model.params().mbMax);
        BOOST_REQUIRE(up.has_value());
        BOOST_REQUIRE(down.has_value());
        BOOST_TEST(std::abs(*up - *down) <= 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(glide_speed_solves_the_force_balance)
{
    // Steady glide: drag D V^2 along -velocity, lift L V^2 normal to it and net weight (m_b + m_h + mBar - m) g
    // down sum to zero.
    const GliderModel model;
    const auto &p = model.params();
    for (double deg : {-60.0, -45.0, -12.0, -4.0, 4.0, 12.0, 33.0, 60.0})
    {
        const double gamma = deg * kDeg;
        const double ballast = model.ballastFor(gamma);
        const double alpha = model.angleOfAttack(gamma);
        const double v = *model.glideSpeed(gamma, ballast);
        const double drag = (p.KD0 + p.KD * alpha * alpha) * v * v;
        const double lift = (p.KL0 + p.KL * alpha) * v * v;
        const double weight = (ballast + p.mh + p.mBar - p.m) * p.g;
        const double along = -drag * std::cos(gamma) - lift * std::sin(gamma);
        const double vertical = -drag * std::sin(gamma) + lift * std::cos(gamma) - weight;
        BOOST_TEST(std::abs(along) <= 1e-12 * p.g);
        BOOST_TEST(std::abs(vertical) <= 1e-12 * p.g);
    }
}

BOOST_AUTO_TEST_CASE(moving_mass_test_vector)
{
    const GliderModel model;
    const auto xp = model.movingMassPosition(-0.2, model.params().mbMax);
    BOOST_REQUIRE(xp.has_value());
    BOOST_TEST(matchesDigits(*xp, -0.0348851, 7));
    // Mirror symmetry of the default parameters (KL0 = KM0 = 0) carries over to the moving mass.
    BOOST_TEST(std::abs(*model.movingMassPosition(0.2, 0.0) + *xp) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(no_steady_glide_below_the_minimum)
{
    const GliderModel model;
    const double mbMax = model.params().mbMax;
    for (double gamma : {0.0, 0.5 * model.minGlideAngle(), -0.99 * model.minGlideAngle(), 2.0, -1.8})
    {
        BOOST_TEST(!model.glideSpeed(gamma, model.ballastFor(gamma)).has_value());
        BOOST_TEST(!model.movingMassPosition(gamma, model.ballastFor(gamma)).has_value());
        BOOST_TEST(!model.admitsSteadyGlide(gamma, model.ballastFor(gamma)));
        BOOST_TEST(model.waterVelocity({gamma, 0.3, model.ballastFor(gamma)}).norm() == 0.0);
    }
    BOOST_CHECK_THROW(model.angleOfAttack(0.5 * model.minGlideAngle()), std::domain_error);
    BOOST_CHECK_THROW(model.angleOfAttack(0.0), std::domain_error);
    // Exactly at the minimum the glide exists.
    BOOST_TEST(model.glideSpeed(model.minGlideAngle(), 0.0).has_value());
    BOOST_TEST(model.glideSpeed(-model.minGlideAngle(), mbMax).has_value());
}

BOOST_AUTO_TEST_CASE(ballast_must_match_the_direction)
{
    const GliderModel model;
    const double mbMax = model.params().mbMax;
    BOOST_TEST(model.ballastFor(0.3) == 0.0);
    BOOST_TEST(model.ballastFor(-0.3) == mbMax);
    BOOST_TEST(model.admitsSteadyGlide(0.3, 0.0));
    BOOST_TEST(model.admitsSteadyGlide(-0.3, mbMax));
    BOOST_TEST(!model.admitsSteadyGlide(0.3, mbMax));
    BOOST_TEST(!model.admitsSteadyGlide(-0.3, 0.0));
    BOOST_TEST(!model.glideSpeed(0.3, mbMax).has_value());  // a full tank cannot climb
    BOOST_TEST(!model.glideSpeed(-0.3, 0.0).has_value());   // an empty one cannot dive
    // Beyond the configured 60 deg the physics still glides, the limits do not.
    BOOST_TEST(model.glideSpeed(70.0 * kDeg, 0.0).has_value());
    BOOST_TEST(!model.admitsSteadyGlide(70.0 * kDeg, 0.0));
}

BOOST_AUTO_TEST_CASE(water_velocity_of_eq_3_2)
{
    const GliderModel model;
    const double gamma = 35.0 * kDeg;
    const double heading = 2.0;
    const double v = *model.glideSpeed(gamma, 0.0);
    const Eigen::Vector3d w = model.waterVelocity({gamma, heading, 0.0});
    BOOST_TEST(std::abs(w.x() - v * std::cos(gamma) * std::cos(heading)) <= 1e-15);
    BOOST_TEST(std::abs(w.y() - v * std::cos(gamma) * std::sin(heading)) <= 1e-15);
    BOOST_TEST(std::abs(w.z() - v * std::sin(gamma)) <= 1e-15);  // up: a climb has w > 0
    BOOST_TEST(w.z() > 0.0);
    BOOST_TEST(std::abs(w.norm() - v) <= 1e-14);
    BOOST_TEST(model.waterVelocity({-gamma, heading, model.params().mbMax}).z() < 0.0);
}

BOOST_AUTO_TEST_CASE(speed_maxima_bound_every_allowed_glide)
{
    GliderModel model;
    const auto check = [&]()
    {
        double top = 0.0;
        double topHorizontal = 0.0;
        for (int i = 0; i <= 20000; ++i)
        {
            const double gamma = model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * i / 20000.0;
            const double v = *model.glideSpeed(gamma, 0.0);
            top = std::max(top, v);
            topHorizontal = std::max(topHorizontal, v * std::cos(gamma));
        }
        BOOST_TEST(model.maxSpeed() >= top);
        BOOST_TEST(model.maxSpeed() <= top + 1e-9);
        BOOST_TEST(model.maxHorizontalSpeed() >= topHorizontal - 1e-12);
        BOOST_TEST(model.maxHorizontalSpeed() <= topHorizontal + 1e-9);
    };
    check();
    // The thesis's "top horizontal speed 0.868 m/s" (section 7.3).
    BOOST_TEST(matchesDigits(model.maxHorizontalSpeed(), 0.868, 3));
    model.setGlideAngleLimits(10.0 * kDeg, 30.0 * kDeg);
    check();
    BOOST_TEST(std::abs(model.maxSpeed() - *model.glideSpeed(30.0 * kDeg, 0.0)) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(limits_and_parameters_are_validated)
{
    GliderModel model;
    BOOST_CHECK_THROW(model.setGlideAngleLimits(0.01, 0.5), std::invalid_argument);
    BOOST_CHECK_THROW(model.setGlideAngleLimits(0.2, 1.7), std::invalid_argument);
    BOOST_CHECK_THROW(model.setGlideAngleLimits(0.5, 0.2), std::invalid_argument);
    BOOST_CHECK_THROW(model.setGlideAngleLimits(std::nan(""), 0.5), std::invalid_argument);
    GliderParams heavy;
    heavy.mh = 12.0;  // sinks even when empty
    BOOST_CHECK_THROW(GliderModel{heavy}, std::invalid_argument);
    GliderParams noLift;
    noLift.KL = 0.0;
    BOOST_CHECK_THROW(GliderModel{noLift}, std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(asv_model)
{
    const AsvModel asv(1.5, 20.0);
    const Eigen::Vector3d v = asv.waterVelocity(0.5 * 3.14159265358979323846);
    BOOST_TEST(std::abs(v.x()) <= 1e-15);
    BOOST_TEST(v.y() == 1.5);
    BOOST_TEST(v.z() == 0.0);
    BOOST_TEST(asv.hotelW() == 20.0);
    BOOST_CHECK_THROW(AsvModel(0.0), std::invalid_argument);
    BOOST_CHECK_THROW(AsvModel(1.0, -1.0), std::invalid_argument);
}
