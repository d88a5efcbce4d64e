// The constant current every test-support header needs, written once and independently of src/flow (the tests
// use it as an oracle for the library's flows and integration).
#ifndef OMPL_GLIDER_TESTS_TEST_FLOWS_
#define OMPL_GLIDER_TESTS_TEST_FLOWS_

#include <Eigen/Core>
#include <string>
#include "ompl_glider/flow/FlowField.hpp"

namespace testflows
{
    /** \brief A constant current (u east, v north, w up) in m/s; zero is still water. */
    class UniformFlow : public ompl::glider::FlowField
    {
    public:
        explicit UniformFlow(const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero()) : velocity_(velocity) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &, double) const override { return velocity_; }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return velocity_.norm(); }
        std::string typeName() const override { return "test_uniform"; }

    private:
        Eigen::Vector3d velocity_;
    };
}  // namespace testflows

#endif
