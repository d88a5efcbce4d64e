// Private to the steer layer: the root finder shared by TrimShooter and HeadingShooter.
#ifndef OMPL_GLIDER_STEER_SHOOTING_SOLVER_
#define OMPL_GLIDER_STEER_SHOOTING_SOLVER_

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/flow/FlowField.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace detail
        {
            /** \brief The longest duration (s) from t0 that stays inside the flow's time window, capped at
                maxDuration; <= 0 if t0 itself is outside it. */
            inline double forecastLimit(const FlowField &flow, double t0, double maxDuration)
            {
                const FlowExtent extent = flow.extent();
                if (t0 < extent.timeBegin)
                    return -1.0;
                return std::min(maxDuration, extent.timeEnd - t0);
            }

            /** \brief True if the environment (null: none) accepts the trajectory polyline and its end. */
            inline bool isTrajectoryFree(const EnvironmentPtr &env, const Trajectory &trajectory)
            {
                if (!env)
                    return true;
                std::vector<Eigen::Vector3d> polyline;
                polyline.reserve(trajectory.size());
                for (const auto &sample : trajectory)
                    polyline.push_back(sample.p);
                return env->isPathValid(polyline) && env->isValid(polyline.back());
            }

            /** \brief Damped Broyden-Newton on N controls whose last one is the duration T, against the N-vector
                from the target to the integrated end point. Each evaluation is one integration, so the solver
                spends as few as it can: it starts from an analytic Jacobian (exact in a uniform flow), updates it
                by Broyden's rank-one rule, always overwrites the T column with the exact end velocity, and falls
                back to a finite-difference Jacobian only when a step fails to reduce the residual. */
            template <int N>
            class ShootingSolver
            {
            public:
                /** \brief Control vector (last entry: duration). */
                using Vector = Eigen::Matrix<double, N, 1>;
                /** \brief Jacobian of the end point with respect to the controls. */
                using Matrix = Eigen::Matrix<double, N, N>;

                /** \brief One integrated control vector. */
                struct Iterate
                {
                    /** \brief Controls. */
                    Vector x{Vector::Zero()};
                    /** \brief End point minus target. */
                    Vector residual{Vector::Zero()};
                    /** \brief d(end point)/dT: the velocity at the end. */
                    Vector endVelocity{Vector::Zero()};
                    /** \brief The integrated trajectory. */
                    Trajectory trajectory;
                    /** \brief |residual|, infinite until evaluated. */
                    double norm{std::numeric_limits<double>::infinity()};
                };

                /** \brief Integrate controls x into an iterate. Throws OutOfDomainError if the flow does. */
                using Evaluate = std::function<void(const Vector &, Iterate &)>;
                /** \brief Clamp controls into their box (glide-angle limits, duration range). */
                using Project = std::function<Vector(const Vector &)>;

                /** \brief How the last solve ended. */
                struct Outcome
                {
                    /** \brief The residual reached the tolerance. */
                    bool converged{false};
                    /** \brief Some evaluation ran outside the flow's domain. */
                    bool leftDomain{false};
                    /** \brief Integrations spent. */
                    int evaluations{0};
                };

                /** \brief Build for an evaluation, a projection and the finite-difference steps per control (the
                    last, T, is never differenced). */
                ShootingSolver(Evaluate evaluate, Project project, const Vector &differenceSteps)
                    : evaluate_(std::move(evaluate)), project_(std::move(project)), steps_(differenceSteps)
                {
                }

                /** \brief Solve from x0 with an initial Jacobian guess; best holds the best iterate found. Stops once
                    |residual| <= target, after maxIterations, when no step reduces the residual, or when the
                    residual has not halved over the last few iterations. */
                Outcome solve(const Vector &x0, Matrix jacobian, double target, int maxIterations, Iterate &best) const
                {
                    Outcome outcome;
                    Iterate current;
                    if (!tryEvaluate(project_(x0), current, outcome))
                        return outcome;
                    bool fresh = false;  // jacobian is a finite-difference one at current.x
                    jacobian.col(N - 1) = current.endVelocity;
                    // Residual norms of recent iterations: a solve that has not halved its residual in
                    // stallWindow iterations is stuck in a local minimum (an unreachable target) and gives up.
                    constexpr int stallWindow = 4;
                    double history[stallWindow];
                    for (int iteration = 0; iteration < maxIterations && current.norm > target; ++iteration)
                    {
                        if (iteration >= stallWindow && current.norm > 0.5 * history[iteration % stallWindow])
                            break;
                        history[iteration % stallWindow] = current.norm;
                        Vector step = jacobian.colPivHouseholderQr().solve(-current.residual);
                        if (!step.allFinite())
                            step = -jacobian.transpose() * current.residual;
                        Iterate trial;
                        bool accepted = false;
                        double scale = 1.0;
                        for (int halving = 0; halving < 4 && !accepted; ++halving, scale *= 0.5)
                        {
                            const Vector x = project_(current.x + scale * step);
                            if ((x - current.x).norm() == 0.0)
                                break;
                            accepted = tryEvaluate(x, trial, outcome) && trial.norm < current.norm;
                        }
                        if (!accepted)
                        {
                            if (fresh)
                                break;
                            jacobian = differenceJacobian(current, outcome);
                            fresh = true;
                            continue;
                        }
                        const Vector dx = trial.x - current.x;
                        const Vector df = trial.residual - current.residual;
                        jacobian += (df - jacobian * dx) * dx.transpose() / dx.squaredNorm();
                        jacobian.col(N - 1) = trial.endVelocity;
                        // A weak decrease means the secant model is poor: refresh it before the next step.
                        const bool slow = trial.norm > 0.5 * current.norm;
                        current = std::move(trial);
                        fresh = false;
                        if (slow && current.norm > target)
                        {
                            jacobian = differenceJacobian(current, outcome);
                            fresh = true;
                        }
                    }
                    outcome.converged = current.norm <= target;
                    best = std::move(current);
                    return outcome;
                }

            private:
                bool tryEvaluate(const Vector &x, Iterate &iterate, Outcome &outcome) const
                {
                    ++outcome.evaluations;
                    try
                    {
                        iterate.x = x;
                        evaluate_(x, iterate);
                        iterate.norm = iterate.residual.norm();
                        return std::isfinite(iterate.norm);
                    }
                    catch (const OutOfDomainError &)
                    {
                        outcome.leftDomain = true;
                        return false;
                    }
                }

                Matrix differenceJacobian(const Iterate &at, Outcome &outcome) const
                {
                    Matrix jacobian;
                    jacobian.col(N - 1) = at.endVelocity;
                    for (int j = 0; j + 1 < N; ++j)
                    {
                        // Forward difference, or backward where the box stops it.
                        Vector x = at.x;
                        x[j] += steps_[j];
                        x = project_(x);
                        if (x[j] == at.x[j])
                        {
                            x[j] -= steps_[j];
                            x = project_(x);
                        }
                        Iterate shifted;
                        if (x[j] == at.x[j] || !tryEvaluate(x, shifted, outcome))
                        {
                            jacobian.col(j).setZero();
                            continue;
                        }
                        jacobian.col(j) = (shifted.residual - at.residual) / (x[j] - at.x[j]);
                    }
                    return jacobian;
                }

                Evaluate evaluate_;
                Project project_;
                Vector steps_;
            };
        }  // namespace detail
    }      // namespace glider
}  // namespace ompl

#endif
