// Test-local flows and an independent fixed-step RK4 integrator for the steer tests and the shooter benchmark.
// The analytic flows proper live in the flow layer; these small stand-ins keep the steer tests independent of it.
#ifndef OMPL_GLIDER_TESTS_STEER_TEST_SUPPORT_
#define OMPL_GLIDER_TESTS_STEER_TEST_SUPPORT_

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include "TestFlows.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/util/Error.hpp"

namespace steer_test
{
    using ompl::glider::FlowExtent;
    using ompl::glider::FlowField;

    constexpr double kPi = 3.14159265358979323846;

    using testflows::UniformFlow;

    /** \brief (u, v) = (u0, v0) max(0, 1 - z / D), w = 0: the depth_decaying flow. */
    class DepthDecayingFlow : public FlowField
    {
    public:
        DepthDecayingFlow(double u0, double v0, double decayDepth) : u0_(u0), v0_(v0), depth_(decayDepth) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            const double factor = std::max(0.0, 1.0 - p.z() / depth_);
            return {u0_ * factor, v0_ * factor, 0.0};
        }
        bool isTimeVarying() const override { return false; }
        // Above the surface (z < 0) the factor exceeds 1; gliders stay below it, but the bound must hold anyway
        // for the reach test, so it allows 1 km of overshoot.
        double maxSpeed() const override { return std::hypot(u0_, v0_) * (1.0 + 1000.0 / depth_); }
        std::string typeName() const override { return "test_depth_decaying"; }

    private:
        double u0_, v0_, depth_;
    };

    /** \brief The Taylor-Green gyre u = -U sin(pi x / L) cos(pi y / L), v = U cos(pi x / L) sin(pi y / L). */
    class TaylorGreenFlow : public FlowField
    {
    public:
        TaylorGreenFlow(double speed, double cell) : speed_(speed), cell_(cell) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            const double a = kPi * p.x() / cell_;
            const double b = kPi * p.y() / cell_;
            return {-speed_ * std::sin(a) * std::cos(b), speed_ * std::cos(a) * std::sin(b), 0.0};
        }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return speed_; }
        std::string typeName() const override { return "test_taylor_green"; }

    private:
        double speed_, cell_;
    };

    /** \brief A uniform current that is only forecast up to a time, like a gridded forecast. */
    class ForecastFlow : public FlowField
    {
    public:
        ForecastFlow(const Eigen::Vector3d &velocity, double timeEnd) : velocity_(velocity), timeEnd_(timeEnd) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &, double t) const override
        {
            if (t > timeEnd_)
                throw ompl::glider::OutOfDomainError("t = " + std::to_string(t) + " s is past the forecast");
            return velocity_;
        }
        bool isTimeVarying() const override { return true; }
        double maxSpeed() const override { return velocity_.norm(); }
        FlowExtent extent() const override
        {
            FlowExtent e;
            e.timeBegin = 0.0;
            e.timeEnd = timeEnd_;
            return e;
        }
        std::string typeName() const override { return "test_forecast"; }

    private:
        Eigen::Vector3d velocity_;
        double timeEnd_;
    };

    /** \brief Independent reference: classic RK4 with a fixed step of p' = v_water + v_flow (z down). */
    inline Eigen::Vector3d rk4(const FlowField &flow, const Eigen::Vector3d &waterVelocity, Eigen::Vector3d p,
                               double t0, double duration, double step = 0.25, bool holdDepth = false)
    {
        const auto rhs = [&](const Eigen::Vector3d &x, double t)
        {
            const Eigen::Vector3d c = flow.velocity(x, t);
            return Eigen::Vector3d(waterVelocity.x() + c.x(), waterVelocity.y() + c.y(),
                                   holdDepth ? 0.0 : -(waterVelocity.z() + c.z()));
        };
        const int n = std::max(1, static_cast<int>(std::ceil(duration / step)));
        const double h = duration / n;
        double t = t0;
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d k1 = rhs(p, t);
            const Eigen::Vector3d k2 = rhs(p + 0.5 * h * k1, t + 0.5 * h);
            const Eigen::Vector3d k3 = rhs(p + 0.5 * h * k2, t + 0.5 * h);
            const Eigen::Vector3d k4 = rhs(p + h * k3, t + h);
            p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += h;
        }
        return p;
    }

    /** \brief A small deterministic generator (splitmix64) so that tests do not depend on a library's RNG. */
    class Random
    {
    public:
        explicit Random(unsigned long long seed) : state_(seed) {}
        double uniform(double lo, double hi)
        {
            state_ += 0x9E3779B97F4A7C15ULL;
            unsigned long long z = state_;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
            z ^= z >> 31;
            return lo + (hi - lo) * (static_cast<double>(z >> 11) / 9007199254740992.0);
        }

    private:
        unsigned long long state_;
    };
}  // namespace steer_test

#endif
