// Shared fixtures of the base-layer tests (test_state_space, test_objectives, test_motion_validator,
// test_stock_planners): a test-local uniform current and a glider context over a box.
#ifndef OMPL_GLIDER_TESTS_BASE_TEST_SUPPORT_
#define OMPL_GLIDER_TESTS_BASE_TEST_SUPPORT_

#include <memory>
#include "ompl_glider/base/GliderSetup.hpp"
#include "TestFlows.hpp"
#include "ompl_glider/flow/FlowField.hpp"

namespace base_test
{
    using testflows::UniformFlow;

    /** Hotel 1 W and unit coefficients (EnergyCoefficients' defaults), table A.1 glider, no environment. */
    inline ompl::glider::GliderContext makeContext(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                                   const Eigen::Vector3d &current = Eigen::Vector3d::Zero(),
                                                   ompl::glider::EnvironmentPtr env = nullptr)
    {
        ompl::glider::GliderModel model;
        ompl::glider::EnergyModel energy(model);
        return ompl::glider::makeGliderContext(model, energy, std::make_shared<UniformFlow>(current), std::move(env),
                                               ompl::glider::ShooterSettings(), 0.0, lower, upper);
    }

    /** A node state. */
    inline ompl::glider::VehicleState node(double x, double y, double z, double gamma, double phi, double ballast)
    {
        ompl::glider::VehicleState v;
        v.position = Eigen::Vector3d(x, y, z);
        v.attitude.glideAngle = gamma;
        v.attitude.heading = phi;
        v.attitude.ballast = ballast;
        return v;
    }
}  // namespace base_test

#endif
