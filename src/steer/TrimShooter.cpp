#include "ompl_glider/steer/TrimShooter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "ShootingSolver.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using Solver = detail::ShootingSolver<3>;
            constexpr double kPi = 3.14159265358979323846;

            /** The trim of a glide in a uniform current, where it is a closed form up to a 1-D root. */
            struct UniformSolution
            {
                bool found{false};
                bool anglesFeasible{false};  // some duration needed an allowed glide angle
                double glideAngle{0.0};
                double heading{0.0};
                double duration{0.0};
            };

            // In a uniform current c, a trim held for T reaches delta (east, north, up) iff the water velocity
            // a(T) = delta / T - c has the glide speed of its own elevation: |a| = V_G(elevation(a)). That is a root
            // in T alone; the first root (the fastest glide) whose elevation is an allowed glide angle of the right
            // sign wins.
            UniformSolution solveUniform(const GliderModel &model, double sign, double ballast,
                                         const Eigen::Vector3d &delta, const Eigen::Vector3d &current,
                                         double maxDuration)
            {
                UniformSolution solution;
                const double distance = delta.norm();
                const double tLow = distance / (model.maxSpeed() + current.norm());
                if (!(distance > 0.0) || !(maxDuration > tLow))
                    return solution;
                const auto elevation = [](const Eigen::Vector3d &a)
                { return std::atan2(a.z(), std::hypot(a.x(), a.y())); };
                const auto allowed = [&](double gamma)
                { return sign * gamma >= model.glideAngleMin() && sign * gamma <= model.glideAngleMax(); };
                // Continuous in T: the speed is taken at the nearest allowed angle; a root only counts if its
                // elevation is allowed.
                const auto mismatch = [&](double t)
                {
                    const Eigen::Vector3d a = delta / t - current;
                    const double gamma =
                        sign * std::clamp(sign * elevation(a), model.glideAngleMin(), model.glideAngleMax());
                    return a.norm() - *model.glideSpeed(gamma, ballast);
                };
                constexpr int samples = 128;
                const double ratio = std::pow(maxDuration / tLow, 1.0 / (samples - 1));
                double tPrevious = tLow;
                double fPrevious = mismatch(tLow);
                for (int i = 1; i < samples; ++i)
                {
                    const double t = i + 1 == samples ? maxDuration : tLow * std::pow(ratio, i);
                    const double f = mismatch(t);
                    solution.anglesFeasible = solution.anglesFeasible || allowed(elevation(delta / t - current));
                    if ((fPrevious > 0.0) != (f > 0.0))
                    {
                        double lo = tPrevious;
                        double hi = t;
                        const bool positiveLow = fPrevious > 0.0;
                        for (int k = 0; k < 80 && hi - lo > 1e-13 * hi; ++k)
                        {
                            const double mid = 0.5 * (lo + hi);
                            ((mismatch(mid) > 0.0) == positiveLow ? lo : hi) = mid;
                        }
                        const double root = 0.5 * (lo + hi);
                        const Eigen::Vector3d a = delta / root - current;
                        if (allowed(elevation(a)))
                        {
                            solution.found = true;
                            solution.anglesFeasible = true;
                            solution.glideAngle = elevation(a);
                            solution.heading = std::atan2(a.y(), a.x());
                            solution.duration = root;
                            return solution;
                        }
                    }
                    tPrevious = t;
                    fPrevious = f;
                }
                return solution;
            }

            // dV_G/dgamma by central differences inside the physical domain, one-sided at its edge.
            double speedSlope(const GliderModel &model, double gamma, double ballast)
            {
                constexpr double h = 1e-7;
                const auto up = model.glideSpeed(gamma + h, ballast);
                const auto down = model.glideSpeed(gamma - h, ballast);
                const double v = *model.glideSpeed(gamma, ballast);
                if (up && down)
                    return (*up - *down) / (2.0 * h);
                if (up)
                    return (*up - v) / h;
                if (down)
                    return (v - *down) / h;
                return 0.0;
            }

            // d(end point)/d(gamma, phi) of a glide held for T in a uniform current, in (x, y, z down).
            Solver::Matrix uniformJacobian(const GliderModel &model, double ballast, const Solver::Vector &x)
            {
                const double gamma = x[0], phi = x[1], t = x[2];
                const double v = *model.glideSpeed(gamma, ballast);
                const double dv = speedSlope(model, gamma, ballast);
                const double dHorizontal = dv * std::cos(gamma) - v * std::sin(gamma);
                Solver::Matrix jacobian = Solver::Matrix::Zero();
                jacobian.col(0) = t * Eigen::Vector3d(dHorizontal * std::cos(phi), dHorizontal * std::sin(phi),
                                                      -(dv * std::sin(gamma) + v * std::cos(gamma)));
                jacobian.col(1) = t * v * std::cos(gamma) * Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0);
                return jacobian;
            }

            Eigen::Vector3d toEnu(const Eigen::Vector3d &xyz)
            {
                return {xyz.x(), xyz.y(), -xyz.z()};
            }
        }  // namespace

        TrimShooter::TrimShooter(const GliderModel &model, const EnergyModel &energy, FlowFieldPtr flow,
                                 EnvironmentPtr env, const ShooterSettings &settings)
            : model_(model), energy_(energy), flow_(std::move(flow)), env_(std::move(env)), settings_(settings)
        {
            if (!flow_)
                throw std::invalid_argument("TrimShooter: the flow must not be null");
            if (!(settings_.tolerance > 0.0) || !(settings_.maxDuration > 0.0) || settings_.maxIterations < 1 ||
                !(settings_.newtonTarget > 0.0 && settings_.newtonTarget <= 1.0) || settings_.lookupGlideAngles < 1 ||
                settings_.lookupHeadings < 1)
                throw std::invalid_argument("TrimShooter: invalid settings");
        }

        double TrimShooter::reachBound() const
        {
            return settings_.maxDuration * (model_.maxSpeed() + flow_->maxSpeed());
        }

        Shot TrimShooter::shoot(const VehicleState &from, const Eigen::Vector3d &target, double departureTime) const
        {
            return shootTo(from, target, nullptr, departureTime);
        }

        Shot TrimShooter::shoot(const VehicleState &from, const VehicleState &to, double departureTime) const
        {
            if (!model_.admitsSteadyGlide(to.attitude.glideAngle, to.attitude.ballast))
                throw std::invalid_argument("TrimShooter::shoot: the to-state's attitude admits no steady glide");
            return shootTo(from, to.position, &to.attitude, departureTime);
        }

        Shot TrimShooter::shootTo(const VehicleState &from, const Eigen::Vector3d &target, const Attitude *toAttitude,
                                  double departureTime) const
        {
            if (!from.position.allFinite() || !target.allFinite() || !std::isfinite(departureTime))
                throw std::invalid_argument("TrimShooter::shoot: non-finite start, target or departure time");
            if (!model_.admitsSteadyGlide(from.attitude.glideAngle, from.attitude.ballast))
                throw std::invalid_argument("TrimShooter::shoot: the from-state's attitude admits no steady glide");

            Shot shot;
            const Eigen::Vector3d delta = target - from.position;
            shot.residual = delta.norm();
            if (delta.norm() > reachBound())
                return shot;  // Unreachable
            const double timeLimit = detail::forecastLimit(*flow_, departureTime, settings_.maxDuration);
            if (!(timeLimit > 0.0))
            {
                shot.status = ShotStatus::BeyondForecast;
                return shot;
            }
            // Eq. 4.4: climb with an empty tank to a shallower target, dive with a full one otherwise.
            const double sign = target.z() < from.position.z() ? 1.0 : -1.0;
            const double ballast = model_.ballastFor(sign);

            Solver::Iterate result;
            if (settings_.method == ShotMethod::Newton)
            {
                Eigen::Vector3d startCurrent;
                try
                {
                    startCurrent = flow_->velocity(from.position, departureTime);
                }
                catch (const OutOfDomainError &)
                {
                    shot.status = ShotStatus::BeyondForecast;
                    return shot;
                }
                UniformSolution guess =
                    solveUniform(model_, sign, ballast, toEnu(delta), startCurrent, settings_.maxDuration);
                const bool still = flow_->maxSpeed() == 0.0;
                if (!guess.found && !still)
                {
                    // The start's current may mislead where the flow varies; the target's is a second guess.
                    try
                    {
                        const UniformSolution second =
                            solveUniform(model_, sign, ballast, toEnu(delta), flow_->velocity(target, departureTime),
                                         settings_.maxDuration);
                        if (second.found)
                            guess = second;
                    }
                    catch (const OutOfDomainError &)
                    {
                    }
                }
                if (!guess.found)
                {
                    shot.status = guess.anglesFeasible ? ShotStatus::Unreachable : ShotStatus::AngleLimits;
                    return shot;
                }
                if (still && guess.duration > timeLimit)
                {
                    shot.status = ShotStatus::BeyondForecast;
                    return shot;
                }

                const auto evaluate = [&](const Solver::Vector &x, Solver::Iterate &iterate)
                {
                    const Eigen::Vector3d water = model_.waterVelocity({x[0], x[1], ballast});
                    if (still)
                        iterate.trajectory = {
                            {departureTime, from.position},
                            {departureTime + x[2],
                             from.position + x[2] * Eigen::Vector3d(water.x(), water.y(), -water.z())}};
                    else
                        iterate.trajectory = integrateConstantVelocity(*flow_, water, from.position, departureTime,
                                                                       x[2], settings_.integrator);
                    const Eigen::Vector3d end = iterate.trajectory.back().p;
                    const Eigen::Vector3d current =
                        still ? Eigen::Vector3d::Zero() : flow_->velocity(end, departureTime + x[2]);
                    iterate.residual = end - target;
                    iterate.endVelocity =
                        Eigen::Vector3d(water.x() + current.x(), water.y() + current.y(), -(water.z() + current.z()));
                };
                const double tMin = 1e-9 * timeLimit;
                const auto project = [&](const Solver::Vector &x)
                {
                    Solver::Vector p = x;
                    p[0] = sign * std::clamp(sign * x[0], model_.glideAngleMin(), model_.glideAngleMax());
                    p[2] = std::clamp(x[2], tMin, timeLimit);
                    return p;
                };
                const Solver solver(evaluate, project, Solver::Vector(1e-4, 1e-4, 0.0));
                const Solver::Vector x0(guess.glideAngle, guess.heading, std::min(guess.duration, timeLimit));
                const auto outcome =
                    solver.solve(x0, uniformJacobian(model_, ballast, project(x0)),
                                 settings_.newtonTarget * settings_.tolerance, settings_.maxIterations, result);
                if (result.trajectory.empty())
                {
                    shot.status = outcome.leftDomain ? ShotStatus::BeyondForecast : ShotStatus::Unreachable;
                    return shot;
                }
                if (!(result.norm <= settings_.tolerance))
                {
                    shot.residual = result.norm;
                    const bool atTimeLimit = result.x[2] >= timeLimit;
                    const bool atAngleLimit =
                        sign * result.x[0] <= model_.glideAngleMin() || sign * result.x[0] >= model_.glideAngleMax();
                    if (outcome.leftDomain || (atTimeLimit && timeLimit < settings_.maxDuration))
                        shot.status = ShotStatus::BeyondForecast;
                    else if (atAngleLimit)
                        shot.status = ShotStatus::AngleLimits;
                    else
                        shot.status = ShotStatus::Unreachable;
                    return shot;
                }
            }
            else
            {
                // The thesis's lookup table: integrate every (gamma_i, phi_j) of the eq. 4.4 sign and take the
                // closest approach to the target along any of them.
                const int nGamma = settings_.lookupGlideAngles;
                const int nPhi = settings_.lookupHeadings;
                const double span = model_.glideAngleMax() - model_.glideAngleMin();
                double bestDistance = std::numeric_limits<double>::infinity();
                Solver::Vector bestControls = Solver::Vector::Zero();
                try
                {
                    for (int i = 0; i < nGamma; ++i)
                    {
                        const double gamma =
                            sign * (model_.glideAngleMin() + (nGamma == 1 ? 0.0 : span * i / (nGamma - 1)));
                        for (int j = 0; j < nPhi; ++j)
                        {
                            const double phi = -kPi + 2.0 * kPi * j / nPhi;
                            const Trajectory path = integrateConstantVelocity(
                                *flow_, model_.waterVelocity({gamma, phi, ballast}), from.position, departureTime,
                                timeLimit, settings_.integrator);
                            for (std::size_t k = 1; k < path.size(); ++k)
                            {
                                // Closest point on the chord between consecutive samples.
                                const Eigen::Vector3d chord = path[k].p - path[k - 1].p;
                                const double length2 = chord.squaredNorm();
                                const double s =
                                    length2 > 0.0 ? std::clamp((target - path[k - 1].p).dot(chord) / length2, 0.0, 1.0)
                                                  : 0.0;
                                const double distance = (path[k - 1].p + s * chord - target).norm();
                                if (distance < bestDistance)
                                {
                                    bestDistance = distance;
                                    bestControls =
                                        Solver::Vector(gamma, phi, path[k - 1].t + s * (path[k].t - path[k - 1].t));
                                }
                            }
                        }
                    }
                    if (!(bestControls[2] > 0.0))
                        return shot;
                    result.x = bestControls;
                    result.trajectory = integrateConstantVelocity(
                        *flow_, model_.waterVelocity({bestControls[0], bestControls[1], ballast}), from.position,
                        departureTime, bestControls[2], settings_.integrator);
                    result.norm = (result.trajectory.back().p - target).norm();
                }
                catch (const OutOfDomainError &)
                {
                    shot.status = ShotStatus::BeyondForecast;
                    return shot;
                }
                if (!(result.norm <= settings_.tolerance))
                {
                    shot.residual = result.norm;
                    shot.trim = {result.x[0], result.x[1], ballast};
                    shot.duration = result.x[2];
                    shot.trajectory = std::move(result.trajectory);
                    return shot;  // Unreachable: the table has no entry close enough
                }
            }

            shot.trim = {result.x[0], wrapAngle(result.x[1]), ballast};
            shot.duration = result.x[2];
            shot.residual = result.norm;
            shot.trajectory = std::move(result.trajectory);
            const Attitude &to = toAttitude ? *toAttitude : shot.trim;
            const auto withinChangeLimits = [&](const Attitude &node)
            {
                return std::abs(shot.trim.glideAngle - node.glideAngle) <= settings_.maxGlideChange &&
                       std::abs(wrapAngle(shot.trim.heading - node.heading)) <= settings_.maxHeadingChange;
            };
            if (!withinChangeLimits(from.attitude) || !withinChangeLimits(to))
            {
                shot.status = ShotStatus::AngleLimits;
                return shot;
            }
            if (!detail::isTrajectoryFree(env_, shot.trajectory))
            {
                shot.status = ShotStatus::Collision;
                return shot;
            }
            shot.energy = energy_.edge(from.attitude, shot.trim, to, from.position.z(), target.z(), shot.duration);
            shot.status = ShotStatus::Ok;
            return shot;
        }
    }  // namespace glider
}  // namespace ompl
