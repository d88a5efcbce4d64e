#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "ShootingSolver.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using Solver = detail::ShootingSolver<2>;

            // In a uniform current c a vessel of speed V reaches delta in T iff |delta / T - c| = V, a quadratic
            // in s = 1 / T; the larger root is the faster arrival.
            bool solveUniform(const Eigen::Vector2d &delta, const Eigen::Vector2d &current, double speed,
                              double &heading, double &duration)
            {
                const double d2 = delta.squaredNorm();
                const double b = delta.dot(current);
                const double discriminant = b * b - d2 * (current.squaredNorm() - speed * speed);
                if (!(d2 > 0.0) || discriminant < 0.0)
                    return false;
                const double s = (b + std::sqrt(discriminant)) / d2;
                if (!(s > 0.0))
                    return false;
                const Eigen::Vector2d water = s * delta - current;
                heading = std::atan2(water.y(), water.x());
                duration = 1.0 / s;
                return true;
            }

            /** Newton's method on (heading, duration) for one shot of \a model from \a from at \a departureTime onto
                \a goal, the duration kept within (0, timeLimit]. */
            class ShotNewton
            {
            public:
                ShotNewton(const AsvModel &model, const FlowField &flow, const ShooterSettings &settings,
                           const Eigen::Vector3d &from, const Eigen::Vector3d &goal, double departureTime,
                           double timeLimit, bool still)
                    : model_(model),
                      flow_(flow),
                      settings_(settings),
                      from_(from),
                      goal_(goal),
                      departureTime_(departureTime),
                      timeLimit_(timeLimit),
                      still_(still),
                      aim_(settings.newtonTarget * settings.tolerance),
                      rough_(roughSettings(settings, aim_)),
                      staged_(!still && rough_.absTol > settings.integrator.absTol),
                      solver_(evaluateWith(settings.integrator), project(), differenceSteps()),
                      roughSolver_(evaluateWith(rough_), project(), differenceSteps())
                {
                }
                ShotNewton(const ShotNewton &) = delete;
                ShotNewton &operator=(const ShotNewton &) = delete;

                /** \a x with its duration clamped into the search's range. */
                Solver::Vector projected(const Solver::Vector &x) const
                {
                    return Solver::Vector(x[0], std::clamp(x[1], 1e-9 * timeLimit_, timeLimit_));
                }

                /** Newton from \a x0; the best iterate in \a best. */
                Solver::Outcome solve(const Solver::Vector &x0, Solver::Iterate &best) const
                {
                    if (!staged_)
                        return solver_.solve(x0, initialJacobian(x0), aim_, settings_.maxIterations, best);
                    Solver::Iterate roughBest;
                    const auto outcome =
                        roughSolver_.solve(x0, initialJacobian(x0), aim_, settings_.maxIterations, roughBest);
                    if (roughBest.trajectory.empty() || !(roughBest.norm <= settings_.tolerance))
                    {
                        best = std::move(roughBest);
                        return outcome;
                    }
                    auto polished =
                        solver_.solve(roughBest.x, initialJacobian(roughBest.x), aim_, settings_.maxIterations, best);
                    polished.leftDomain = polished.leftDomain || outcome.leftDomain;
                    return polished;
                }

            private:
                // Newton's iterates need the end point only to well within its target, not to the integrator
                // tolerance asked for the shot (1e-9 on thesis 5.5.2, against a 2e-4 m target): they run at a
                // fraction of the target, keeping one sample per step, and the root they find is then polished
                // (usually by the one integration that confirms it) at the asked tolerance, which alone yields the
                // returned trajectory.
                static IntegratorSettings roughSettings(const ShooterSettings &settings, double aim)
                {
                    IntegratorSettings rough = settings.integrator;
                    rough.absTol = std::max(rough.absTol, settings.roughFraction * aim);
                    rough.sampleStep = 0.0;
                    return rough;
                }

                static Solver::Vector differenceSteps() { return Solver::Vector(1e-4, 0.0); }

                Solver::Project project() const
                {
                    return [this](const Solver::Vector &x) { return projected(x); };
                }

                Solver::Evaluate evaluateWith(const IntegratorSettings &integrator) const
                {
                    return [this, integrator](const Solver::Vector &x, Solver::Iterate &iterate)
                    {
                        const Eigen::Vector3d water = model_.waterVelocity(x[0]);
                        if (still_)
                            iterate.trajectory = {{departureTime_, from_},
                                                  {departureTime_ + x[1], from_ + x[1] * water}};
                        else
                            iterate.trajectory =
                                integrateConstantVelocity(flow_, water, from_, departureTime_, x[1], integrator);
                        const Eigen::Vector3d end = iterate.trajectory.back().p;
                        const Eigen::Vector3d current =
                            still_ ? Eigen::Vector3d::Zero() : flow_.velocity(end, departureTime_ + x[1]);
                        iterate.residual = (end - goal_).head<2>();
                        iterate.endVelocity = (water + current).head<2>();
                    };
                }

                Solver::Matrix initialJacobian(const Solver::Vector &x) const
                {
                    Solver::Matrix jacobian = Solver::Matrix::Zero();
                    jacobian.col(0) = x[1] * model_.speed() * Eigen::Vector2d(-std::sin(x[0]), std::cos(x[0]));
                    return jacobian;
                }

                const AsvModel &model_;
                const FlowField &flow_;
                const ShooterSettings &settings_;
                const Eigen::Vector3d from_, goal_;
                const double departureTime_, timeLimit_;
                const bool still_;
                const double aim_;
                const IntegratorSettings rough_;
                const bool staged_;
                const Solver solver_, roughSolver_;
            };
        }  // namespace

        HeadingShooter::HeadingShooter(const AsvModel &model, FlowFieldPtr flow, EnvironmentPtr env,
                                       const ShooterSettings &settings)
            : model_(model), flow_(std::move(flow)), env_(std::move(env)), settings_(settings)
        {
            if (!flow_)
                throw std::invalid_argument("HeadingShooter: the flow must not be null");
            if (!(settings_.tolerance > 0.0) || !(settings_.maxDuration > 0.0) || settings_.maxIterations < 1 ||
                !(settings_.newtonTarget > 0.0 && settings_.newtonTarget <= 1.0) || !(settings_.roughFraction >= 0.0))
                throw std::invalid_argument("HeadingShooter: invalid settings");
            settings_.integrator.holdDepth = true;
        }

        Shot HeadingShooter::shoot(const Eigen::Vector3d &from, const Eigen::Vector3d &target,
                                   double departureTime) const
        {
            if (!from.allFinite() || !target.allFinite() || !std::isfinite(departureTime))
                throw std::invalid_argument("HeadingShooter::shoot: non-finite start, target or departure time");
            Shot shot;
            // The vessel keeps its depth: the target is taken at the start's.
            const Eigen::Vector3d goal(target.x(), target.y(), from.z());
            const Eigen::Vector2d delta = (goal - from).head<2>();
            shot.residual = delta.norm();
            if (delta.norm() > settings_.maxDuration * (model_.speed() + flow_->maxSpeed()))
                return shot;
            const double timeLimit = detail::forecastLimit(*flow_, departureTime, settings_.maxDuration);
            if (!(timeLimit > 0.0))
            {
                shot.status = ShotStatus::BeyondForecast;
                return shot;
            }
            const bool still = flow_->maxSpeed() == 0.0;
            const ShotNewton newton(model_, *flow_, settings_, from, goal, departureTime, timeLimit, still);

            // As for the glider: Newton from the closed form of the start's current, then restarts from the closed
            // form of the mean current that the best trajectory so far saw (exact for the right one).
            Eigen::Vector2d current;
            try
            {
                current = flow_->velocity(from, departureTime).head<2>();
            }
            catch (const OutOfDomainError &)
            {
                shot.status = ShotStatus::BeyondForecast;
                return shot;
            }
            Solver::Iterate result;
            bool triedGoal = false;
            constexpr int attempts = 3;
            for (int attempt = 0; attempt < attempts; ++attempt)
            {
                double heading = 0.0;
                double duration = 0.0;
                if (!solveUniform(delta, current, model_.speed(), heading, duration))
                {
                    if (still || triedGoal)
                        break;
                    triedGoal = true;
                    try
                    {
                        current = flow_->velocity(goal, departureTime).head<2>();
                    }
                    catch (const OutOfDomainError &)
                    {
                        break;
                    }
                    continue;
                }
                if (still && duration > settings_.maxDuration)
                    break;
                if (still && duration > timeLimit)
                {
                    shot.status = ShotStatus::BeyondForecast;
                    return shot;
                }
                Solver::Iterate best;
                const auto outcome = newton.solve(newton.projected({heading, duration}), best);
                if (best.trajectory.empty())
                {
                    if (outcome.leftDomain)
                        shot.status = ShotStatus::BeyondForecast;
                    break;
                }
                const bool atTimeLimit = best.x[1] >= timeLimit && timeLimit < settings_.maxDuration;
                shot.status = outcome.leftDomain || atTimeLimit ? ShotStatus::BeyondForecast : ShotStatus::Unreachable;
                if (result.trajectory.empty() || best.norm < result.norm)
                    result = std::move(best);
                if (result.norm <= settings_.tolerance || still)
                    break;
                const Eigen::Vector2d seen = (result.trajectory.back().p - from).head<2>() / result.x[1] -
                                             model_.waterVelocity(result.x[0]).head<2>();
                if ((seen - current).norm() < 1e-9)
                    break;
                current = seen;
            }
            if (result.trajectory.empty() || !(result.norm <= settings_.tolerance))
            {
                if (!result.trajectory.empty())
                    shot.residual = result.norm;
                return shot;
            }
            shot.trim = {0.0, wrapAngle(result.x[0]), 0.0};
            shot.duration = result.x[1];
            shot.residual = result.norm;
            shot.trajectory = std::move(result.trajectory);
            if (!detail::isTrajectoryFree(env_, shot.trajectory))
            {
                shot.status = ShotStatus::Collision;
                return shot;
            }
            shot.energy.hotel = model_.hotelW() * shot.duration;
            shot.status = ShotStatus::Ok;
            return shot;
        }
    }  // namespace glider
}  // namespace ompl
