// Test-local oracles shared by the flow-graph, PFTDSP and Zermelo tests: analytic flows written independently of
// src/flow, the closed-form uniform-flow travel time, and a plan re-integration with a fixed-step RK4 that shares
// nothing with the library's adaptive Odeint integration.
#ifndef OMPL_GLIDER_TESTS_FLOW_PLAN_TEST_SUPPORT_
#define OMPL_GLIDER_TESTS_FLOW_PLAN_TEST_SUPPORT_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include "TestFlows.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/model/GliderModel.hpp"
#include "ompl_glider/steer/Plan.hpp"

namespace testsupport
{
    using testflows::UniformFlow;

    /** Bryson & Ho's linear shear u = -V y / h. */
    class ShearFlow : public ompl::glider::FlowField
    {
    public:
        ShearFlow(double speed, double h, double yMax) : k_(speed / h), yMax_(yMax) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            return Eigen::Vector3d(-k_ * p.y(), 0.0, 0.0);
        }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return k_ * yMax_; }
        std::string typeName() const override { return "test_shear"; }

    private:
        double k_;
        double yMax_;
    };

    /** A current of constant strength whose direction turns with time, plus a gentle spatial shear, so that edge
        times depend on the departure and the field is not uniform. */
    class TurningFlow : public ompl::glider::FlowField
    {
    public:
        TurningFlow(double amplitude, double omega) : a_(amplitude), omega_(omega) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override
        {
            const double s = 1.0 + 0.1 * std::sin(0.5 * p.y());
            return Eigen::Vector3d(a_ * s * std::cos(omega_ * t), a_ * s * std::sin(omega_ * t), 0.0);
        }
        bool isTimeVarying() const override { return true; }
        double maxSpeed() const override { return 1.1 * a_; }
        std::string typeName() const override { return "test_turning"; }

    private:
        double a_;
        double omega_;
    };

    /** The fastest time to go d in a uniform current w at speed V (> |w|). */
    inline double uniformTime(const Eigen::Vector2d &d, const Eigen::Vector2d &w, double speed)
    {
        const double a = speed * speed - w.squaredNorm();
        const double dw = d.dot(w);
        return (-dw + std::sqrt(dw * dw + a * d.squaredNorm())) / a;
    }

    /** The fastest time to any point of a goal disc of radius \a tolerance at \a d in a uniform current: the
        analytic optimum minimised over 1e4 points of the rim. */
    inline double uniformTimeToDisc(const Eigen::Vector2d &d, double tolerance, const Eigen::Vector2d &w, double speed)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 10000; ++i)
        {
            const double a = 2.0 * 3.14159265358979323846 * i / 10000.0;
            best = std::min(best, uniformTime(d + tolerance * Eigen::Vector2d(std::cos(a), std::sin(a)), w, speed));
        }
        return best;
    }

    /** The water velocity (east, north, up) a plan segment holds. */
    inline Eigen::Vector3d waterVelocity(const ompl::glider::Plan &plan, const ompl::glider::PlanSegment &segment,
                                         double asvSpeed, const ompl::glider::GliderModel &glider)
    {
        if (plan.vehicle == ompl::glider::VehicleKind::Asv)
            return Eigen::Vector3d(asvSpeed * std::cos(segment.trim.heading), asvSpeed * std::sin(segment.trim.heading),
                                   0.0);
        const auto v = glider.glideSpeed(segment.trim.glideAngle, segment.trim.ballast);
        if (!v)
            return Eigen::Vector3d::Constant(std::nan(""));
        const double g = segment.trim.glideAngle, h = segment.trim.heading;
        return *v * Eigen::Vector3d(std::cos(g) * std::cos(h), std::cos(g) * std::sin(h), std::sin(g));
    }

    /** Fixed-step RK4 of p' = water + flow (z down) over a duration. */
    inline Eigen::Vector3d rk4(const ompl::glider::FlowField &flow, const Eigen::Vector3d &water, Eigen::Vector3d p,
                               double t0, double duration, double step)
    {
        auto f = [&](const Eigen::Vector3d &q, double t)
        {
            const Eigen::Vector3d c = flow.velocity(q, t);
            return Eigen::Vector3d(water.x() + c.x(), water.y() + c.y(), -(water.z() + c.z()));
        };
        const int n = std::max(1, static_cast<int>(std::ceil(duration / step)));
        const double h = duration / n;
        double t = t0;
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d k1 = f(p, t), k2 = f(p + 0.5 * h * k1, t + 0.5 * h),
                                  k3 = f(p + 0.5 * h * k2, t + 0.5 * h), k4 = f(p + h * k3, t + h);
            p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += h;
        }
        return p;
    }

    /** Largest distance (m) between a segment's recorded end and its RK4 re-integration, or +inf when the chain
        has a gap (in space or time) or a segment holds an impossible trim. */
    inline double replayError(const ompl::glider::Plan &plan, const ompl::glider::FlowField &flow, double asvSpeed,
                              const ompl::glider::GliderModel &glider, double step)
    {
        double worst = 0.0;
        for (std::size_t i = 0; i < plan.segments.size(); ++i)
        {
            const auto &segment = plan.segments[i];
            if (i > 0)
            {
                const auto &previous = plan.segments[i - 1];
                if ((previous.to - segment.from).norm() > 1e-9 ||
                    std::abs(previous.startTime + previous.duration - segment.startTime) > 1e-9)
                    return std::numeric_limits<double>::infinity();
            }
            const Eigen::Vector3d end = rk4(flow, waterVelocity(plan, segment, asvSpeed, glider), segment.from,
                                            segment.startTime, segment.duration, step);
            if (!end.allFinite())
                return std::numeric_limits<double>::infinity();
            worst = std::max(worst, (end - segment.to).norm());
        }
        return worst;
    }

    /** Execute the plan's segments open loop from its first waypoint with RK4, as a vehicle would, and return
        where it ends. */
    inline Eigen::Vector3d replayChain(const ompl::glider::Plan &plan, const ompl::glider::FlowField &flow,
                                       double asvSpeed, const ompl::glider::GliderModel &glider, double step)
    {
        Eigen::Vector3d p = plan.waypoints.front().state.position;
        for (const auto &segment : plan.segments)
            p = rk4(flow, waterVelocity(plan, segment, asvSpeed, glider), p, segment.startTime, segment.duration, step);
        return p;
    }
}  // namespace testsupport

#endif
