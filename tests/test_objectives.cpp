// GliderEnergyObjective and TravelTimeObjective against the shots of an independent TrimShooter, against the
// still-water closed form, and for directionality.
#define BOOST_TEST_MODULE objectives
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <ompl/base/ScopedState.h>
#include "base_test_support.hpp"
#include "ompl_glider/base/GliderGoal.hpp"
#include "ompl_glider/base/Objectives.hpp"

namespace ob = ompl::base;
using namespace ompl::glider;
using base_test::node;

namespace
{
    struct Fixture
    {
        explicit Fixture(const Eigen::Vector3d &current)
            : context(base_test::makeContext({-100, -100, 0}, {600, 100, 200}, current)),
              si(makeGeometricSpaceInformation(context)),
              energy(si, context.cache),
              time(si, context.cache),
              a(context.space),
              b(context.space),
              oracle(GliderModel(), EnergyModel(GliderModel()), std::make_shared<base_test::UniformFlow>(current),
                     nullptr)
        {
        }
        void set(const VehicleState &from, const VehicleState &to)
        {
            context.space->fromVehicleState(from, a.get());
            context.space->fromVehicleState(to, b.get());
        }
        GliderContext context;
        ob::SpaceInformationPtr si;
        GliderEnergyObjective energy;
        TravelTimeObjective time;
        ob::ScopedState<GliderTrimStateSpace> a, b;
        TrimShooter oracle;  // a separate shooter: the objective must report exactly its shot
    };

    const double full = GliderParams().mbMax;
}  // namespace

BOOST_AUTO_TEST_CASE(still_water_matches_closed_form)
{
    Fixture f(Eigen::Vector3d::Zero());
    // A dive along gamma = -0.2 rad, from and to that same attitude: no transition cost, only hotel (1 W) for
    // length / V_G(-0.2, full).
    const double length = 300.0;
    const VehicleState from = node(0, 0, 10, -0.2, 0, full);
    const VehicleState to = node(length * std::cos(0.2), 0, 10 + length * std::sin(0.2), -0.2, 0, full);
    f.set(from, to);
    const double speed = *GliderModel().glideSpeed(-0.2, full);
    const double duration = length / speed;
    BOOST_CHECK_CLOSE(f.time.motionCost(f.a.get(), f.b.get()).value(), duration, 1e-3);
    BOOST_CHECK_CLOSE(f.energy.motionCost(f.a.get(), f.b.get()).value(), 1.0 * duration, 1e-3);
    BOOST_CHECK(!f.energy.isSymmetric());
    BOOST_CHECK(!f.time.isSymmetric());
    BOOST_CHECK_EQUAL(f.energy.stateCost(f.a.get()).value(), 0.0);
    BOOST_CHECK_EQUAL(f.energy.motionCost(f.a.get(), f.a.get()).value(), 0.0);
}

BOOST_AUTO_TEST_CASE(costs_equal_the_shot_and_are_directional_in_a_current)
{
    Fixture f(Eigen::Vector3d(0.1, 0.0, 0.0));  // 0.1 m/s eastward
    const VehicleState east = node(400, 0, 60, -0.15, 0, full);
    // Two dives of equal length, with and against the current.
    const VehicleState withFrom = node(0, 0, 10, -0.15, 0, full);
    const VehicleState againstFrom = node(400, 0, 10, -0.15, M_PI, full);
    const VehicleState againstTo = node(0, 0, 60, -0.15, M_PI, full);

    f.set(withFrom, east);
    const Shot with = f.oracle.shoot(withFrom, east, 0.0);
    BOOST_REQUIRE(with.feasible());
    BOOST_CHECK_CLOSE(f.energy.motionCost(f.a.get(), f.b.get()).value(), with.energy.total(), 1e-9);
    BOOST_CHECK_CLOSE(f.time.motionCost(f.a.get(), f.b.get()).value(), with.duration, 1e-9);
    BOOST_CHECK_LE(f.energy.motionCostHeuristic(f.a.get(), f.b.get()).value(), with.energy.total());
    BOOST_CHECK_LE(f.time.motionCostHeuristic(f.a.get(), f.b.get()).value(), with.duration);

    f.set(againstFrom, againstTo);
    const Shot against = f.oracle.shoot(againstFrom, againstTo, 0.0);
    BOOST_REQUIRE(against.feasible());
    BOOST_CHECK_CLOSE(f.time.motionCost(f.a.get(), f.b.get()).value(), against.duration, 1e-9);
    // With the current the same geometry takes less time (and, at 1 W hotel, less energy).
    BOOST_CHECK_LT(with.duration, against.duration);
    BOOST_CHECK_LT(with.energy.total(), against.energy.total());

    // The reverse of a motion is a different shot with a different cost.
    f.set(east, withFrom);
    const double reverse = f.energy.motionCost(f.a.get(), f.b.get()).value();
    const Shot oracleReverse = f.oracle.shoot(east, withFrom, 0.0);
    if (oracleReverse.feasible())
        BOOST_CHECK_CLOSE(reverse, oracleReverse.energy.total(), 1e-9);
    else
        BOOST_CHECK(!f.energy.isFinite(ob::Cost(reverse)));
}

BOOST_AUTO_TEST_CASE(infeasible_shots_cost_infinity)
{
    Fixture f(Eigen::Vector3d::Zero());
    // Straight down: no steady glide is steeper than 60 deg.
    f.set(node(0, 0, 10, -0.5, 0, full), node(1, 0, 100, -0.5, 0, full));
    BOOST_CHECK(!f.energy.isFinite(f.energy.motionCost(f.a.get(), f.b.get())));
    BOOST_CHECK(!f.time.isFinite(f.time.motionCost(f.a.get(), f.b.get())));
    // Level: no steady glide is flatter than 3.74 deg.
    f.set(node(0, 0, 10, -0.2, 0, full), node(300, 0, 10, -0.2, 0, full));
    BOOST_CHECK(!f.energy.isFinite(f.energy.motionCost(f.a.get(), f.b.get())));
}

BOOST_AUTO_TEST_CASE(transition_energy_is_charged)
{
    Fixture f(Eigen::Vector3d::Zero());
    // The node attitude differs from the needed trim (-0.2 rad): the moving-mass term must be positive and the
    // total equals the independent shot's.
    const VehicleState from = node(0, 0, 10, -0.4, 0.3, full);
    const VehicleState to = node(300 * std::cos(0.2), 0, 10 + 300 * std::sin(0.2), -0.2, 0, full);
    f.set(from, to);
    const Shot shot = f.oracle.shoot(from, to, 0.0);
    BOOST_REQUIRE(shot.feasible());
    BOOST_CHECK_GT(shot.energy.movingMass, 0.0);
    BOOST_CHECK_GT(shot.energy.heading, 0.0);
    BOOST_CHECK_CLOSE(f.energy.motionCost(f.a.get(), f.b.get()).value(), shot.energy.total(), 1e-9);
}

BOOST_AUTO_TEST_CASE(heuristics_are_admissible_bounds)
{
    Fixture f(Eigen::Vector3d(0.1, 0.0, 0.0));
    const VehicleState from = node(0, 0, 10, -0.15, 0, full);
    const VehicleState to = node(400, 0, 60, -0.15, 0, full);
    f.set(from, to);
    const GliderModel model;
    const double fastest = model.maxSpeed() + 0.1;  // through the water plus the current's bound
    const double distance = std::sqrt(400.0 * 400.0 + 50.0 * 50.0);
    BOOST_CHECK_CLOSE(f.time.motionCostHeuristic(f.a.get(), f.b.get()).value(), distance / fastest, 1e-9);
    BOOST_CHECK_CLOSE(f.energy.motionCostHeuristic(f.a.get(), f.b.get()).value(), 1.0 * distance / fastest, 1e-9);

    // To a goal ball of 20 m around 'to': the gap is the distance less the radius; inside the ball it is 0.
    GliderGoal goal(f.si, to.position, 20.0);
    BOOST_CHECK_CLOSE(f.time.costToGo(f.a.get(), &goal).value(), (distance - 20.0) / fastest, 1e-9);
    BOOST_CHECK_EQUAL(f.energy.costToGo(f.b.get(), &goal).value(), 0.0);
    BOOST_CHECK_LE(f.energy.costToGo(f.a.get(), &goal).value(), f.energy.motionCost(f.a.get(), f.b.get()).value());
}
