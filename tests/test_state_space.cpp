// GliderTrimStateSpace, its samplers and the validity checker, against hand-computed values and OMPL's own checks.
#define BOOST_TEST_MODULE state_space
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>
#include <set>
#include <sstream>
#include "base_test_support.hpp"
#include "ompl_glider/base/GliderSamplers.hpp"
#include "ompl_glider/base/GliderTrimStateSpace.hpp"
#include "ompl_glider/base/GliderValidityChecker.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ob = ompl::base;
using namespace ompl::glider;
using base_test::node;

namespace
{
    constexpr double deg = M_PI / 180.0;

    std::shared_ptr<GliderTrimStateSpace> makeSpace(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        return std::make_shared<GliderTrimStateSpace>(GliderModel(), lo, hi);
    }
}  // namespace

// OMPL's seed can only be set before its first random number, so once for the whole module.
struct SeedOmpl
{
    SeedOmpl() { ompl::RNG::setSeed(7); }
};
BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_CASE(passes_ompl_sanity_checks)
{
    auto full = makeSpace({0, -100, 0}, {1000, 100, 200});
    full->setup();
    BOOST_CHECK_NO_THROW(full->sanityChecks());
    BOOST_CHECK_NO_THROW(full->sanityChecks(std::numeric_limits<double>::epsilon(),
                                            std::numeric_limits<float>::epsilon(),
                                            GliderTrimStateSpace::sanityCheckFlags()));
    // A vertical-plane problem (y fixed), as in thesis 4.3.4.
    auto plane = makeSpace({0, 0, 0}, {1000, 0, 150});
    plane->setup();
    BOOST_CHECK_NO_THROW(plane->sanityChecks(std::numeric_limits<double>::epsilon(),
                                             std::numeric_limits<float>::epsilon(),
                                             GliderTrimStateSpace::sanityCheckFlags()));
    BOOST_CHECK(full->hasSymmetricDistance());
    BOOST_CHECK(full->hasSymmetricInterpolate());
}

BOOST_AUTO_TEST_CASE(rejects_bad_bounds)
{
    BOOST_CHECK_THROW(makeSpace({0, 0, 10}, {100, 100, 5}), InputError);
    BOOST_CHECK_THROW(makeSpace({0, 0, 0}, {INFINITY, 1, 1}), InputError);
}

BOOST_AUTO_TEST_CASE(vehicle_state_round_trip_wraps_and_snaps)
{
    auto space = makeSpace({0, 0, 0}, {100, 100, 100});
    ob::ScopedState<GliderTrimStateSpace> s(space);
    space->fromVehicleState(node(1, 2, 3, -0.2, 1.5 * M_PI, 1.9), s.get());
    const VehicleState v = space->toVehicleState(s.get());
    BOOST_CHECK_EQUAL(v.position[0], 1.0);
    BOOST_CHECK_EQUAL(v.position[1], 2.0);
    BOOST_CHECK_EQUAL(v.position[2], 3.0);
    BOOST_CHECK_EQUAL(v.attitude.glideAngle, -0.2);
    BOOST_CHECK_CLOSE(v.attitude.heading, -0.5 * M_PI, 1e-9);
    BOOST_CHECK_EQUAL(v.attitude.ballast, GliderParams().mbMax);
    space->fromVehicleState(node(1, 2, 3, 0.2, 0.0, 0.4), s.get());
    BOOST_CHECK_EQUAL(space->toVehicleState(s.get()).attitude.ballast, 0.0);
    BOOST_CHECK(!s->isBallastFull());
}

BOOST_AUTO_TEST_CASE(distance_is_weighted_sum)
{
    auto space = makeSpace({-10, -10, 0}, {10, 10, 10});
    ob::ScopedState<GliderTrimStateSpace> a(space), b(space);
    space->fromVehicleState(node(0, 0, 0, -0.2, 170 * deg, 2.0), a.get());
    space->fromVehicleState(node(3, 4, 0, 0.1, -170 * deg, 0.0), b.get());
    // 5 m + 10 m/rad * (0.3 rad + 20 deg of shortest arc) + 10 m per ballast step.
    const double expected = 5.0 + 10.0 * (0.3 + 20 * deg) + 10.0;
    BOOST_CHECK_CLOSE(space->distance(a.get(), b.get()), expected, 1e-9);
    BOOST_CHECK_CLOSE(space->distance(b.get(), a.get()), expected, 1e-9);
    space->setAttitudeWeight(1.0);
    BOOST_CHECK_CLOSE(space->distance(a.get(), b.get()), 5.0 + 0.3 + 20 * deg + 1.0, 1e-9);
    BOOST_CHECK_THROW(space->setAttitudeWeight(0.0), InputError);
}

BOOST_AUTO_TEST_CASE(interpolation_straight_shortest_arc_single_ballast_switch)
{
    auto space = makeSpace({-10, -10, 0}, {10, 10, 10});
    ob::ScopedState<GliderTrimStateSpace> a(space), b(space), m(space);
    space->fromVehicleState(node(0, 0, 0, -0.2, 170 * deg, 2.0), a.get());
    space->fromVehicleState(node(4, -2, 6, 0.1, -170 * deg, 0.0), b.get());
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    BOOST_CHECK_CLOSE(m->getX(), 2.0, 1e-12);
    BOOST_CHECK_CLOSE(m->getY(), -1.0, 1e-12);
    BOOST_CHECK_CLOSE(m->getZ(), 3.0, 1e-12);
    BOOST_CHECK_CLOSE(m->getGlideAngle(), -0.05, 1e-9);
    BOOST_CHECK_CLOSE(std::fabs(m->getHeading()), M_PI, 1e-9);  // through 180 deg, not through 0
    // The glide angle changes sign at t = 0.2 / 0.3 = 2/3: diving (full) before, climbing (empty) after.
    space->interpolate(a.get(), b.get(), 0.66, m.get());
    BOOST_CHECK(m->isBallastFull());
    space->interpolate(a.get(), b.get(), 0.67, m.get());
    BOOST_CHECK(!m->isBallastFull());
    space->interpolate(a.get(), b.get(), 0.0, m.get());
    BOOST_CHECK(space->equalStates(m.get(), a.get()));
    space->interpolate(a.get(), b.get(), 1.0, m.get());
    BOOST_CHECK(space->equalStates(m.get(), b.get()));
}

BOOST_AUTO_TEST_CASE(serialisation_print_and_projection)
{
    auto space = makeSpace({0, 0, 0}, {1000, 0, 200});
    space->setup();
    ob::ScopedState<GliderTrimStateSpace> a(space), b(space);
    space->fromVehicleState(node(12.5, 0, 40, 0.3, 1.0, 0.0), a.get());
    std::vector<char> buffer(space->getSerializationLength());
    space->serialize(buffer.data(), a.get());
    space->deserialize(b.get(), buffer.data());
    BOOST_CHECK(space->equalStates(a.get(), b.get()));

    std::ostringstream out;
    space->printState(a.get(), out);
    BOOST_CHECK_NE(out.str().find("glide 17.188733"), std::string::npos);
    BOOST_CHECK_NE(out.str().find("empty"), std::string::npos);

    // y is fixed, so the default projection is (x, z) with cells of 1/20 of the extents.
    auto projection = space->getDefaultProjection();
    BOOST_REQUIRE(projection);
    BOOST_CHECK_EQUAL(projection->getDimension(), 2u);
    Eigen::VectorXd p(2);
    projection->project(a.get(), p);
    BOOST_CHECK_EQUAL(p[0], 12.5);
    BOOST_CHECK_EQUAL(p[1], 40.0);
    BOOST_REQUIRE_EQUAL(projection->getCellSizes().size(), 2u);
    BOOST_CHECK_CLOSE(projection->getCellSizes()[0], 50.0, 1e-12);
    BOOST_CHECK_CLOSE(projection->getCellSizes()[1], 10.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(validity_is_steady_glide_and_free_position)
{
    auto space = makeSpace({0, 0, 0}, {100, 100, 100});
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto env = std::make_shared<Environment>(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 100));
    ZoneSpec zone;
    zone.center = Eigen::Vector2d(80, 80);
    zone.radius = 10;
    env->addZone(zone);
    GliderValidityChecker checker(si, env);
    ob::ScopedState<GliderTrimStateSpace> s(space);
    const double full = GliderParams().mbMax;
    auto valid = [&](const VehicleState &v)
    {
        space->fromVehicleState(v, s.get());
        return checker.isValid(s.get());
    };
    BOOST_CHECK(valid(node(10, 10, 10, -0.2, 0, full)));          // dive, full tank
    BOOST_CHECK(valid(node(10, 10, 10, 0.2, 0, 0)));              // climb, empty tank
    BOOST_CHECK(!valid(node(10, 10, 10, 0.2, 0, full)));          // climb needs empty ballast
    BOOST_CHECK(!valid(node(10, 10, 10, -0.2, 0, 0)));            // dive needs full ballast
    BOOST_CHECK(!valid(node(10, 10, 10, -3.0 * deg, 0, full)));   // below gamma_min = 3.74 deg
    BOOST_CHECK(valid(node(10, 10, 10, -3.8 * deg, 0, full)));    // just above it
    BOOST_CHECK(!valid(node(10, 10, 10, -61.0 * deg, 0, full)));  // beyond 60 deg
    BOOST_CHECK(!valid(node(10, 10, 101, -0.2, 0, full)));        // below the box
    BOOST_CHECK(!valid(node(80, 80, 10, -0.2, 0, full)));         // in the zone
    BOOST_CHECK(valid(node(80, 60, 10, -0.2, 0, full)));          // beside it
    BOOST_CHECK_CLOSE(checker.clearance(s.get()), 10.0, 2.0);
}

BOOST_AUTO_TEST_CASE(structured_sampler_counts_validity_determinism)
{
    GliderModel model;
    SampleBounds bounds{{0, -50, 0}, {1000, 50, 0}};  // z fixed
    const auto a = sampleStructuredStates(model, bounds, 7, 5, 42);
    BOOST_REQUIRE_EQUAL(a.size(), 7u * 5u * 2u);
    std::set<std::tuple<double, double, double>> positions;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const auto &v = a[i];
        positions.insert({v.position[0], v.position[1], v.position[2]});
        BOOST_CHECK(model.admitsSteadyGlide(v.attitude.glideAngle, v.attitude.ballast));
        BOOST_CHECK_EQUAL(v.position[2], 0.0);
        BOOST_CHECK(v.position[0] >= 0.0 && v.position[0] <= 1000.0);
        BOOST_CHECK(v.position[1] >= -50.0 && v.position[1] <= 50.0);
        // Each angle pair appears climbing then diving at the same position.
        if (i % 2 == 1)
        {
            BOOST_CHECK_EQUAL(v.attitude.glideAngle, -a[i - 1].attitude.glideAngle);
            BOOST_CHECK_EQUAL(v.attitude.heading, a[i - 1].attitude.heading);
            BOOST_CHECK(v.position == a[i - 1].position);
        }
    }
    BOOST_CHECK_EQUAL(positions.size(), 7u);
    const auto b = sampleStructuredStates(model, bounds, 7, 5, 42);
    const auto c = sampleStructuredStates(model, bounds, 7, 5, 43);
    BOOST_CHECK(a.front().position == b.front().position && a.back().attitude.heading == b.back().attitude.heading);
    BOOST_CHECK(a.front().position != c.front().position);

    const auto u = sampleUniformStates(model, bounds, 200, 1);
    BOOST_REQUIRE_EQUAL(u.size(), 200u);
    int climbs = 0;
    for (const auto &v : u)
    {
        BOOST_CHECK(model.admitsSteadyGlide(v.attitude.glideAngle, v.attitude.ballast));
        climbs += v.attitude.glideAngle > 0.0;
    }
    BOOST_CHECK(climbs > 60 && climbs < 140);  // a fair coin over 200 draws
}

BOOST_AUTO_TEST_CASE(grid_sampler_positions_and_connecting_attitudes)
{
    GliderModel model;
    // The 4.3.4 grid: x every 10 m, depth every 7.413 m, y fixed (its spacing is ignored).
    SampleBounds bounds{{0, 0, 0}, {100, 0, 50}};
    const Eigen::Vector3d spacing(10.0, 0.0, 7.413);
    const auto positions = gridPositions(bounds, spacing);
    BOOST_REQUIRE_EQUAL(positions.size(), 11u * 7u);  // 0..100 by 10; 0..44.478 by 7.413
    BOOST_CHECK_EQUAL(positions[0].x(), 0.0);
    BOOST_CHECK_EQUAL(positions[10].x(), 100.0);
    BOOST_CHECK_CLOSE(positions.back().z(), 6 * 7.413, 1e-12);

    // Neighbours one cell away: +-x with +-z at atan(7.413 / 10) = 36.545 deg; level moves admit no glide.
    const auto attitudes = gridConnectingAttitudes(model, bounds, spacing, 1);
    BOOST_REQUIRE_EQUAL(attitudes.size(), 4u);
    const double g = std::atan2(7.413, 10.0);
    BOOST_CHECK_CLOSE(attitudes[0].glideAngle, -g, 1e-12);
    BOOST_CHECK_CLOSE(attitudes[3].glideAngle, g, 1e-12);
    for (const auto &a : attitudes)
    {
        BOOST_CHECK_EQUAL(a.ballast, model.ballastFor(a.glideAngle));
        BOOST_CHECK(a.heading == 0.0 || std::fabs(a.heading) == M_PI);
    }
    // Two cells away adds the slopes atan(7.413 / 20) = 20.33 deg and atan(14.826 / 10) = 56.0 deg (< 60 deg),
    // each climbing and diving, east and west; (2, 2) repeats (1, 1).
    BOOST_CHECK_EQUAL(gridConnectingAttitudes(model, bounds, spacing, 2).size(), 12u);

    const auto states = sampleGridStates(bounds, spacing, attitudes);
    BOOST_CHECK_EQUAL(states.size(), positions.size() * attitudes.size());
    const auto random = sampleGridStates(model, bounds, spacing, 3, 5);
    BOOST_CHECK_EQUAL(random.size(), positions.size() * 3 * 2);

    BOOST_CHECK_THROW(gridPositions(bounds, Eigen::Vector3d(0.0, 0.0, 7.0)), InputError);
    BOOST_CHECK_THROW(gridPositions({{0, 0, 0}, {1e6, 1e6, 1e3}}, Eigen::Vector3d(1, 1, 1)), InputError);
}

BOOST_AUTO_TEST_CASE(ompl_samplers_draw_steady_glides)
{
    auto space = makeSpace({0, 0, 5}, {100, 100, 5});
    auto sampler = space->allocStateSampler();
    ob::ScopedState<GliderTrimStateSpace> s(space), near(space);
    const GliderModel &model = space->model();
    auto steady = [&](const ob::ScopedState<GliderTrimStateSpace> &x)
    {
        return model.admitsSteadyGlide(x->getGlideAngle(), x->isBallastFull() ? model.params().mbMax : 0.0) &&
               space->satisfiesBounds(x.get());
    };
    space->fromVehicleState(node(50, 50, 5, 0.07, 0, 0), near.get());
    for (int i = 0; i < 500; ++i)
    {
        sampler->sampleUniform(s.get());
        BOOST_CHECK(steady(s));
        BOOST_CHECK_EQUAL(s->getZ(), 5.0);
        sampler->sampleUniformNear(s.get(), near.get(), 5.0);
        BOOST_CHECK(steady(s));
        BOOST_CHECK(std::fabs(s->getX() - 50.0) <= 5.0);
        sampler->sampleGaussian(s.get(), near.get(), 5.0);
        BOOST_CHECK(steady(s));
    }

    GliderListStateSampler list(space.get(), {node(1, 2, 5, -0.3, 0.5, 2.0), node(3, 4, 5, 0.3, -0.5, 0.0)});
    list.sampleUniform(s.get());
    BOOST_CHECK_EQUAL(s->getX(), 1.0);
    list.sampleUniform(s.get());
    BOOST_CHECK_EQUAL(s->getX(), 3.0);
    list.sampleUniform(s.get());  // exhausted: uniform steady glides
    BOOST_CHECK(steady(s));
    BOOST_CHECK_EQUAL(list.consumed(), 2u);
}
