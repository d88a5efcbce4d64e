// TrimMotionValidator: validates the shot trajectory, shares the ShotCache with the objectives (one integration per
// ordered edge, also under concurrency), and keeps OMPL's valid/invalid counters. Control propagations are recorded
// as shots, so the objective never re-shoots a propagated control.
#define BOOST_TEST_MODULE motion_validator
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <ompl/base/ScopedState.h>
#include <thread>
#include "base_test_support.hpp"
#include "ompl_glider/base/GliderControlSpace.hpp"
#include "ompl_glider/base/Objectives.hpp"
#include "ompl_glider/base/TrimMotionValidator.hpp"

namespace ob = ompl::base;
using namespace ompl::glider;
using base_test::node;

namespace
{
    const double full = GliderParams().mbMax;

    /** A cross-current that grows towards x = 250 and vanishes at both ends: v = c x (500 - x) / 250^2. */
    class BulgeFlow : public FlowField
    {
    public:
        explicit BulgeFlow(double peak) : peak_(peak) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            return {0.0, peak_ * p.x() * (500.0 - p.x()) / (250.0 * 250.0), 0.0};
        }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return std::fabs(peak_); }
        std::string typeName() const override { return "test_bulge"; }

    private:
        double peak_;
    };
}  // namespace

BOOST_AUTO_TEST_CASE(cost_and_validity_share_one_shot)
{
    auto context = base_test::makeContext({-100, -100, 0}, {600, 100, 200});
    auto si = makeGeometricSpaceInformation(context);
    GliderEnergyObjective energy(si, context.cache);
    ob::ScopedState<GliderTrimStateSpace> a(context.space), b(context.space), c(context.space);
    context.space->fromVehicleState(node(0, 0, 10, -0.2, 0, full), a.get());
    context.space->fromVehicleState(node(300 * std::cos(0.2), 0, 10 + 300 * std::sin(0.2), -0.2, 0, full), b.get());

    const double cost = energy.motionCost(a.get(), b.get()).value();
    BOOST_CHECK_EQUAL(context.cache->misses(), 1u);
    BOOST_CHECK_EQUAL(context.cache->hits(), 0u);
    BOOST_CHECK(si->checkMotion(a.get(), b.get()));
    BOOST_CHECK_EQUAL(context.cache->misses(), 1u);  // the validity query integrated nothing
    BOOST_CHECK_EQUAL(context.cache->hits(), 1u);
    BOOST_CHECK(si->checkMotion(a.get(), b.get()));
    BOOST_CHECK_EQUAL(energy.motionCost(a.get(), b.get()).value(), cost);
    BOOST_CHECK_EQUAL(context.cache->misses(), 1u);
    BOOST_CHECK_EQUAL(context.cache->hits(), 3u);
    BOOST_CHECK_EQUAL(context.cache->size(), 1u);

    // The reverse edge is another ordered pair: a new shot (a climb against the node attitudes: infeasible).
    BOOST_CHECK(!si->checkMotion(b.get(), a.get()));
    BOOST_CHECK_EQUAL(context.cache->misses(), 2u);
    BOOST_CHECK_EQUAL(context.cache->size(), 2u);

    const auto &mv = si->getMotionValidator();
    BOOST_CHECK_EQUAL(mv->getValidMotionCount(), 2u);
    BOOST_CHECK_EQUAL(mv->getInvalidMotionCount(), 1u);

    std::pair<ob::State *, double> last(c.get(), 1.0);
    BOOST_CHECK(!si->checkMotion(b.get(), a.get(), last));
    BOOST_CHECK(context.space->equalStates(c.get(), b.get()));
    BOOST_CHECK_EQUAL(last.second, 0.0);
    BOOST_CHECK_EQUAL(context.cache->misses(), 2u);

    context.cache->clear();
    BOOST_CHECK_EQUAL(context.cache->size(), 0u);
    BOOST_CHECK_EQUAL(context.cache->hits(), 0u);
}

BOOST_AUTO_TEST_CASE(concurrent_queries_integrate_once)
{
    auto context = base_test::makeContext({-100, -100, 0}, {600, 100, 200});
    const VehicleState from = node(0, 0, 10, -0.2, 0, full);
    const VehicleState to = node(280, 20, 50, -0.2, 0, full);
    std::vector<std::thread> threads;
    std::vector<std::shared_ptr<const Shot>> results(8);
    for (std::size_t i = 0; i < results.size(); ++i)
        threads.emplace_back([&, i] { results[i] = context.cache->get(from, to); });
    for (auto &t : threads)
        t.join();
    BOOST_CHECK_EQUAL(context.cache->misses(), 1u);
    BOOST_CHECK_EQUAL(context.cache->hits(), 7u);
    for (const auto &r : results)
        BOOST_CHECK_EQUAL(r.get(), results[0].get());
}

BOOST_AUTO_TEST_CASE(validates_the_curved_trajectory_not_the_chord)
{
    // The chord from (0, 0) to (500, 0) stays at y = 0, but the cross-current bows the shot's track north (the
    // shooter aims south to end on target). A box of +-2 m in y holds the chord, not the trajectory.
    GliderModel model;
    EnergyModel energy(model);
    auto flow = std::make_shared<BulgeFlow>(0.15);
    auto wide =
        makeGliderContext(model, energy, flow, nullptr, ShooterSettings(), 0.0, {-10, -200, 0}, {510, 200, 200});
    auto narrow = makeGliderContext(model, energy, flow, nullptr, ShooterSettings(), 0.0, {-10, -2, 0}, {510, 2, 200});
    const VehicleState from = node(0, 0, 10, -0.1, 0, full);
    const VehicleState to = node(500, 0, 10 + 500 * std::tan(0.1), -0.1, 0, full);

    const Shot shot = wide.cache->shooter().shoot(from, to, 0.0);
    BOOST_REQUIRE(shot.feasible());
    double maxY = 0.0;
    for (const auto &p : shot.trajectory)
        maxY = std::max(maxY, std::fabs(p.p.y()));
    BOOST_REQUIRE_GT(maxY, 2.5);

    for (auto *context : {&wide, &narrow})
    {
        auto si = makeGeometricSpaceInformation(*context);
        ob::ScopedState<GliderTrimStateSpace> a(context->space), b(context->space);
        context->space->fromVehicleState(from, a.get());
        context->space->fromVehicleState(to, b.get());
        BOOST_CHECK_EQUAL(si->checkMotion(a.get(), b.get()), context == &wide);
    }
}

BOOST_AUTO_TEST_CASE(propagated_controls_are_recorded_shots)
{
    const Eigen::Vector3d current(0.05, -0.02, 0.0);
    auto context = base_test::makeContext({-100, -100, 0}, {600, 100, 200}, current);
    ControlSettings settings;
    settings.propagationStep = 10.0;
    auto si = makeControlSpaceInformation(context, settings);
    GliderEnergyObjective energy(si, context.cache);
    ob::ScopedState<GliderTrimStateSpace> a(context.space), b(context.space);
    const VehicleState start = node(0, 0, 10, -0.3, 0.1, full);
    context.space->fromVehicleState(start, a.get());
    auto *control = si->allocControl();
    Attitude trim;
    trim.glideAngle = -0.25;
    trim.heading = 0.3;
    trim.ballast = full;
    GliderControlSpace::fromTrim(trim, control);

    BOOST_REQUIRE_EQUAL(si->propagateWhileValid(a.get(), control, 7, b.get()), 7u);
    // The end point is the hand-integrated constant velocity over 70 s, the attitude the trim.
    const GliderModel model;
    const Eigen::Vector3d water = model.waterVelocity(trim);
    const Eigen::Vector3d ground(water.x() + current.x(), water.y() + current.y(), -(water.z() + current.z()));
    const VehicleState end = context.space->toVehicleState(b.get());
    BOOST_CHECK_SMALL((end.position - (start.position + 70.0 * ground)).norm(), 1e-6);
    BOOST_CHECK_CLOSE(end.attitude.heading, 0.3, 1e-9);

    // The seven steps form one recorded shot: the cost query integrates nothing.
    const double cost = energy.motionCost(a.get(), b.get()).value();
    BOOST_CHECK_EQUAL(context.cache->misses(), 0u);
    const EnergyModel em(model);
    BOOST_CHECK_CLOSE(cost, em.edge(start.attitude, trim, end.attitude, 10.0, end.position.z(), 70.0).total(), 1e-9);

    // A trim beyond the change limits from the node (heading 0.1 -> 1.5 rad > 45 deg) is not propagated.
    trim.heading = 1.5;
    GliderControlSpace::fromTrim(trim, control);
    BOOST_CHECK_EQUAL(si->propagateWhileValid(a.get(), control, 3, b.get()), 0u);

    const std::size_t generation = context.cache->generation();
    context.cache->clear();
    BOOST_CHECK_EQUAL(context.cache->generation(), generation + 1);
    si->freeControl(control);
}
