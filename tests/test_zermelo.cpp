#define BOOST_TEST_MODULE zermelo
#include <boost/test/unit_test.hpp>
#include <cmath>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"

// Zermelo's navigation problem against its analytic optima, with PFTDSP at its default settings: a time-optimal
// plan may be slower than the optimum by the discretisation, never faster.

using namespace ompl::glider;
namespace ob = ompl::base;

namespace
{
    Plan planAsv(std::shared_ptr<const FlowField> flow, double speed, const Eigen::Vector2d &lower,
                 const Eigen::Vector2d &upper, const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                 double tolerance)
    {
        const AsvQuery query = makeAsvQuery(lower, upper, start, goal, tolerance);
        FlowGraphVehicle vehicle;
        vehicle.asvSpeed = speed;
        auto planner = std::make_shared<PFTDSP>(query.si, flow, nullptr, vehicle);
        const auto &pdef = query.pdef;
        planner->setProblemDefinition(pdef);
        planner->setup();
        planner->solve(ob::timedPlannerTerminationCondition(120.0));
        return planner->plan();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(bryson_ho_linear_shear)
{
    // u = -V y / h with V = h = 1, from (3.66, -1.86) to the origin: T* = 5.457865 (Bryson & Ho, sec. 2.7).
    const double optimum = 5.457865, tolerance = 0.01;
    auto flow = std::make_shared<testsupport::ShearFlow>(1.0, 1.0, 2.5);
    const Plan plan = planAsv(flow, 1.0, {-1.0, -2.5}, {6.0, 1.5}, {3.66, -1.86}, {0.0, 0.0}, tolerance);
    BOOST_REQUIRE(plan.solved);
    BOOST_TEST_MESSAGE("shear: T_sigma " << plan.duration() << " T_Lambda " << plan.discrete->travelTimeS << " T* "
                                         << optimum);
    // Stopping anywhere within the goal's radius can save at most tolerance / (V - |u|) near the origin.
    BOOST_CHECK_GE(plan.duration(), optimum - tolerance / 1.0);
    BOOST_CHECK_LE(plan.duration(), 1.05 * optimum);
    BOOST_CHECK_LE(testsupport::replayError(plan, *flow, 1.0, GliderModel(), 1e-3), 1e-3);
    const Eigen::Vector3d end = testsupport::replayChain(plan, *flow, 1.0, GliderModel(), 1e-3);
    BOOST_CHECK_LE(end.head<2>().norm(), tolerance + 1e-3);
}

BOOST_AUTO_TEST_CASE(uniform_flow_in_every_direction)
{
    // T = [-d.w + sqrt((d.w)^2 + (V^2 - |w|^2)|d|^2)] / (V^2 - |w|^2) over a 20 m x 10 m domain.
    const double speed = 1.0, tolerance = 0.02;
    const Eigen::Vector2d start(1.3, 1.1), goal(18.4, 8.7);
    for (int k = 0; k < 8; ++k)
    {
        const double angle = k * 3.14159265358979323846 / 4.0;
        const Eigen::Vector2d w = 0.6 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
        const Plan plan = planAsv(flow, speed, {0, 0}, {20, 10}, start, goal, tolerance);
        BOOST_REQUIRE(plan.solved);
        const double optimum = testsupport::uniformTime(goal - start, w, speed);
        BOOST_TEST_MESSAGE("uniform " << k << ": T_sigma " << plan.duration() << " T* " << optimum);
        BOOST_CHECK_GE(plan.duration(), optimum - tolerance / (speed - w.norm()));
        BOOST_CHECK_LE(plan.duration(), 1.03 * optimum);
        BOOST_CHECK_LE(testsupport::replayError(plan, *flow, speed, GliderModel(), 1e-3), 1e-3);
    }
}
