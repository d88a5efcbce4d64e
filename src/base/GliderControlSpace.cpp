#include "ompl_glider/base/GliderControlSpace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "ompl_glider/model/EnergyModel.hpp"
#include "ompl_glider/steer/Integrate.hpp"
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            using RealControl = ompl::control::RealVectorControlSpace::ControlType;

            const GliderTrimStateSpace *gliderOf(const ompl::base::StateSpacePtr &space, const char *who)
            {
                const auto *g = dynamic_cast<const GliderTrimStateSpace *>(space.get());
                if (g == nullptr)
                    throw InputError(std::string(who) + ": the state space is not a GliderTrimStateSpace");
                return g;
            }
        }  // namespace

        GliderControlSpace::GliderControlSpace(const GliderTrimStateSpacePtr &space)
            : ompl::control::RealVectorControlSpace(space, 3),
              glider_(space.get()),
              maxGlideChange_(std::numeric_limits<double>::infinity()),
              maxHeadingChange_(std::numeric_limits<double>::infinity())
        {
            setName("GliderTrimControl" + getName());
            ompl::base::RealVectorBounds b(3);
            b.setLow(0, -glider_->model().glideAngleMax());
            b.setHigh(0, glider_->model().glideAngleMax());
            b.setLow(1, -M_PI);
            b.setHigh(1, M_PI);
            b.setLow(2, 0.0);
            b.setHigh(2, glider_->model().params().mbMax);
            setBounds(b);
        }

        ompl::control::ControlSamplerPtr GliderControlSpace::allocDefaultControlSampler() const
        {
            return std::make_shared<GliderControlSampler>(this, maxGlideChange_, maxHeadingChange_);
        }

        void GliderControlSpace::setChangeLimits(double maxGlideChange, double maxHeadingChange)
        {
            if (!(maxGlideChange > 0.0) || !(maxHeadingChange > 0.0))
                throw InputError("GliderControlSpace: change limits must be > 0");
            maxGlideChange_ = maxGlideChange;
            maxHeadingChange_ = maxHeadingChange;
        }

        Attitude GliderControlSpace::toTrim(const ompl::control::Control *control)
        {
            const double *v = control->as<RealControl>()->values;
            Attitude a;
            a.glideAngle = v[0];
            a.heading = v[1];
            a.ballast = v[2];
            return a;
        }

        void GliderControlSpace::fromTrim(const Attitude &trim, ompl::control::Control *control)
        {
            double *v = control->as<RealControl>()->values;
            v[0] = trim.glideAngle;
            v[1] = trim.heading;
            v[2] = trim.ballast;
        }

        GliderControlSampler::GliderControlSampler(const GliderControlSpace *space, double maxGlideChange,
                                                   double maxHeadingChange)
            : ompl::control::ControlSampler(space),
              glider_(space),
              maxGlideChange_(maxGlideChange),
              maxHeadingChange_(maxHeadingChange)
        {
        }

        void GliderControlSampler::sample(ompl::control::Control *control)
        {
            const GliderModel &model = glider_->glider().model();
            Attitude trim;
            const double magnitude = rng_.uniformReal(model.glideAngleMin(), model.glideAngleMax());
            trim.glideAngle = rng_.uniformBool() ? magnitude : -magnitude;
            trim.heading = rng_.uniformReal(-M_PI, M_PI);
            trim.ballast = model.ballastFor(trim.glideAngle);
            GliderControlSpace::fromTrim(trim, control);
        }

        void GliderControlSampler::sample(ompl::control::Control *control, const ompl::base::State *state)
        {
            const GliderModel &model = glider_->glider().model();
            const auto *s = state->as<GliderTrimStateSpace::StateType>();
            const double g0 = s->getGlideAngle();
            const double lo = std::max(-model.glideAngleMax(), g0 - maxGlideChange_);
            const double hi = std::min(model.glideAngleMax(), g0 + maxGlideChange_);
            // The admissible glide angles within reach: [lo, hi] minus the no-glide gap (-gamma_min, gamma_min).
            const double gap = model.glideAngleMin();
            const double climbLength = std::max(0.0, hi - std::max(lo, gap));
            const double diveLength = std::max(0.0, std::min(hi, -gap) - lo);
            Attitude trim;
            if (climbLength + diveLength <= 0.0)
                trim.glideAngle = g0 >= 0.0 ? gap : -gap;  // unreachable band: the nearest admissible trim
            else
            {
                const double u = rng_.uniformReal(0.0, climbLength + diveLength);
                trim.glideAngle = u < climbLength ? std::max(lo, gap) + u : lo + (u - climbLength);
            }
            const double dphi = std::min(maxHeadingChange_, M_PI);
            trim.heading = wrapAngle(s->getHeading() + rng_.uniformReal(-dphi, dphi));
            trim.ballast = model.ballastFor(trim.glideAngle);
            GliderControlSpace::fromTrim(trim, control);
        }

        void GliderControlSampler::sampleNext(ompl::control::Control *control,
                                              const ompl::control::Control * /*previous*/)
        {
            sample(control);
        }

        void GliderControlSampler::sampleNext(ompl::control::Control *control,
                                              const ompl::control::Control * /*previous*/,
                                              const ompl::base::State *state)
        {
            sample(control, state);
        }

        GliderStatePropagator::GliderStatePropagator(const ompl::control::SpaceInformationPtr &si, ShotCachePtr cache,
                                                     EnvironmentPtr env)
            : ompl::control::StatePropagator(si),
              glider_(gliderOf(si->getStateSpace(), "GliderStatePropagator")),
              cache_(std::move(cache)),
              env_(std::move(env))
        {
            if (!cache_)
                throw InputError("GliderStatePropagator: no shot cache");
        }

        void GliderStatePropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                              double duration, ompl::base::State *result) const
        {
            const TrimShooter &shooter = cache_->shooter();
            const GliderModel &model = shooter.model();
            const VehicleState start = glider_->toVehicleState(state);

            // Writing the trim into the result normalises it (wrapped heading, snapped ballast) as stored states are.
            VehicleState to;
            to.position = start.position;
            to.attitude = GliderControlSpace::toTrim(control);
            glider_->fromVehicleState(to, result);
            to = glider_->toVehicleState(result);
            const Attitude &trim = to.attitude;

            // Chain onto the previous step if it held the same trim, so the whole control is one recorded shot.
            VehicleState chainStart = start;
            std::shared_ptr<const Shot> prefix;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (generation_ != cache_->generation())
                {
                    chainStart_.clear();
                    generation_ = cache_->generation();
                }
                auto it = chainStart_.find(ShotKey(start, start));
                if (it != chainStart_.end())
                {
                    prefix = cache_->find(it->second, start);
                    if (prefix && prefix->trim.glideAngle == trim.glideAngle && prefix->trim.heading == trim.heading &&
                        prefix->trim.ballast == trim.ballast)
                        chainStart = it->second;
                    else
                        prefix.reset();
                }
            }
            const double elapsed = prefix ? prefix->duration : 0.0;

            Trajectory step;
            bool ok = model.admitsSteadyGlide(trim.glideAngle, trim.ballast);
            if (ok && !prefix)
            {
                const ShooterSettings &limits = shooter.settings();
                ok = std::fabs(trim.glideAngle - start.attitude.glideAngle) <= limits.maxGlideChange &&
                     std::fabs(wrapAngle(trim.heading - start.attitude.heading)) <= limits.maxHeadingChange;
            }
            if (ok)
            {
                try
                {
                    step = integrateConstantVelocity(*shooter.flow(), model.waterVelocity(trim), start.position,
                                                     cache_->departureTime() + elapsed, duration,
                                                     shooter.settings().integrator);
                }
                catch (const OutOfDomainError &)
                {
                    ok = false;
                }
            }
            if (ok && env_)
            {
                std::vector<Eigen::Vector3d> polyline;
                polyline.reserve(step.size());
                for (const auto &sample : step)
                    polyline.push_back(sample.p);
                ok = env_->isPathValid(polyline);
            }
            if (!ok)
            {
                // Glide angle 0 admits no steady glide, so the validity checker stops propagateWhileValid here.
                to.attitude.glideAngle = 0.0;
                glider_->fromVehicleState(to, result);
                return;
            }
            to.position = step.back().p;
            glider_->fromVehicleState(to, result);
            const VehicleState end = glider_->toVehicleState(result);

            Shot shot;
            shot.status = ShotStatus::Ok;
            shot.trim = trim;
            shot.residual = 0.0;
            shot.duration = elapsed + duration;
            if (prefix)
            {
                shot.trajectory = prefix->trajectory;
                shot.trajectory.insert(shot.trajectory.end(), step.begin() + 1, step.end());
            }
            else
                shot.trajectory = std::move(step);
            shot.energy = shooter.energyModel().edge(chainStart.attitude, trim, end.attitude, chainStart.position[2],
                                                     end.position[2], shot.duration);
            {
                std::lock_guard<std::mutex> lock(mutex_);
                chainStart_.emplace(ShotKey(end, end), chainStart);
            }
            cache_->insert(chainStart, end, std::move(shot));
        }
    }  // namespace glider
}  // namespace ompl
