#include "ompl_glider/model/GliderModel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double kHalfPi = 1.5707963267948966;
            constexpr double kDefaultMaxGlide = 1.0471975511965976;  // 60 deg, thesis eq. 4.7

            // Slack on the discriminant of alpha(gamma) so that gamma == minGlideAngle() itself glides despite
            // rounding in cot(gamma).
            constexpr double kDiscriminantSlack = 1e-12;

            void requirePositive(double value, const char *name)
            {
                if (!(value > 0.0) || !std::isfinite(value))
                    throw std::invalid_argument(std::string("GliderParams: ") + name + " must be positive and finite");
            }

            // Maximise f over [lo, hi]: dense sampling, then golden-section refinement around the best sample, so
            // that a maximum in the interior is found to near machine precision.
            template <typename F>
            double maximise(const F &f, double lo, double hi)
            {
                constexpr int samples = 512;
                double best = -1.0;
                int bestIndex = 0;
                for (int i = 0; i <= samples; ++i)
                {
                    const double value = f(lo + (hi - lo) * i / samples);
                    if (value > best)
                    {
                        best = value;
                        bestIndex = i;
                    }
                }
                double a = lo + (hi - lo) * std::max(0, bestIndex - 1) / samples;
                double b = lo + (hi - lo) * std::min(samples, bestIndex + 1) / samples;
                const double ratio = 0.6180339887498949;
                for (int i = 0; i < 100 && b - a > 1e-14; ++i)
                {
                    const double c = b - ratio * (b - a);
                    const double d = a + ratio * (b - a);
                    if (f(c) > f(d))
                        b = d;
                    else
                        a = c;
                }
                return std::max(best, f(0.5 * (a + b)));
            }
        }  // namespace

        GliderModel::GliderModel(const GliderParams &params) : params_(params)
        {
            requirePositive(params_.g, "g");
            requirePositive(params_.m, "m");
            requirePositive(params_.mBar, "mBar");
            requirePositive(params_.mbMax, "mbMax");
            requirePositive(params_.KD0, "KD0");
            requirePositive(params_.KD, "KD");
            requirePositive(params_.KL, "KL");
            if (!std::isfinite(params_.mh) || !std::isfinite(params_.mf1) || !std::isfinite(params_.mf3) ||
                !std::isfinite(params_.zp) || !std::isfinite(params_.KL0) || !std::isfinite(params_.KM0) ||
                !std::isfinite(params_.KM) || !std::isfinite(params_.J2))
                throw std::invalid_argument("GliderParams: every parameter must be finite");
            // Eq. A.1's numerator (m_b - (m - m_h - mBar)) g must be negative when empty (to climb) and positive
            // when full (to dive); otherwise the vehicle cannot saw-tooth.
            const double neutral = params_.m - params_.mh - params_.mBar;
            if (!(neutral > 0.0) || !(params_.mbMax > neutral))
                throw std::invalid_argument(
                    "GliderParams: need 0 < m - mh - mBar < mbMax so that an empty tank climbs and a full one dives");
            glideMin_ = minGlideAngle();
            glideMax_ = kDefaultMaxGlide;
            if (glideMin_ > glideMax_)
                throw std::invalid_argument("GliderParams: the minimum glide angle of eq. 4.7 exceeds 60 deg");
            updateSpeedBounds();
        }

        // alpha(gamma) of appendix A.2 is KL/(2KD) tan(g) (-1 + sqrt(1 - q)) with q = 4KD/KL^2 cot(g) (KD0 cot(g) +
        // KL0). The form below is algebraically identical but avoids the cancellation in -1 + sqrt(1 - q) for
        // steep glides, where q is small.
        double GliderModel::angleOfAttack(double glideAngle) const
        {
            const auto &p = params_;
            if (!std::isfinite(glideAngle) || glideAngle == 0.0 || std::abs(glideAngle) > kHalfPi)
                throw std::domain_error(
                    "GliderModel::angleOfAttack: no steady glide at gamma = " + std::to_string(glideAngle) + " rad");
            const double cot = std::cos(glideAngle) / std::sin(glideAngle);
            const double q = 4.0 * p.KD / (p.KL * p.KL) * cot * (p.KD0 * cot + p.KL0);
            if (q > 1.0 + kDiscriminantSlack)
                throw std::domain_error("GliderModel::angleOfAttack: |gamma| = " + std::to_string(glideAngle) +
                                        " rad is below the minimum glide angle");
            return -2.0 / p.KL * (p.KD0 * cot + p.KL0) / (1.0 + std::sqrt(std::max(0.0, 1.0 - q)));
        }

        std::optional<double> GliderModel::glideSpeed(double glideAngle, double ballast) const
        {
            const auto &p = params_;
            if (!std::isfinite(glideAngle) || !std::isfinite(ballast) || glideAngle == 0.0 ||
                std::abs(glideAngle) > kHalfPi || std::abs(glideAngle) < minGlideAngle())
                return std::nullopt;
            const double alpha = angleOfAttack(glideAngle);
            const double lift = p.KL0 + p.KL * alpha;
            const double drag = p.KD0 + p.KD * alpha * alpha;
            const double ratio =
                (ballast - (p.m - p.mh - p.mBar)) * p.g / (-drag * std::sin(glideAngle) + lift * std::cos(glideAngle));
            if (!(ratio > 0.0) || !std::isfinite(ratio))
                return std::nullopt;
            return std::sqrt(ratio);
        }

        std::optional<double> GliderModel::movingMassPosition(double glideAngle, double ballast) const
        {
            const auto speed = glideSpeed(glideAngle, ballast);
            if (!speed)
                return std::nullopt;
            const auto &p = params_;
            const double alpha = angleOfAttack(glideAngle);
            const double pitch = alpha + glideAngle;
            const double v = *speed;
            const double ud = v * std::cos(alpha);
            const double wd = v * std::sin(alpha);
            return -p.zp * std::tan(pitch) +
                   ((p.mf3 - p.mf1) * ud * wd + (p.KM0 + p.KM * alpha) * v * v) / (p.mBar * p.g * std::cos(pitch));
        }

        double GliderModel::minGlideAngle() const
        {
            // Eq. 4.7: the two roots of the discriminant of alpha(gamma), one per sign of gamma. With KL0 != 0 they
            // differ; the larger magnitude is the one below which some sign has no steady glide.
            const auto &p = params_;
            const double s = std::sqrt(p.KL0 * p.KL0 + p.KD0 * p.KL * p.KL / p.KD);
            const double climb = std::atan2(2.0 * p.KD0, s - p.KL0);
            const double dive = std::atan2(2.0 * p.KD0, s + p.KL0);
            return std::max(climb, dive);
        }

        void GliderModel::setGlideAngleLimits(double minAbs, double maxAbs)
        {
            if (!std::isfinite(minAbs) || !std::isfinite(maxAbs) || minAbs < minGlideAngle() || maxAbs > kHalfPi ||
                minAbs > maxAbs)
                throw std::invalid_argument("GliderModel::setGlideAngleLimits: need " +
                                            std::to_string(minGlideAngle()) + " <= min <= max <= pi/2 rad, got [" +
                                            std::to_string(minAbs) + ", " + std::to_string(maxAbs) + "]");
            glideMin_ = minAbs;
            glideMax_ = maxAbs;
            updateSpeedBounds();
        }

        bool GliderModel::admitsSteadyGlide(double glideAngle, double ballast) const
        {
            const double magnitude = std::abs(glideAngle);
            if (!(magnitude >= glideMin_ && magnitude <= glideMax_))
                return false;
            if (std::abs(ballast - ballastFor(glideAngle)) > 1e-9 * params_.mbMax)
                return false;
            return glideSpeed(glideAngle, ballast).has_value();
        }

        Eigen::Vector3d GliderModel::waterVelocity(const Attitude &trim) const
        {
            if (!admitsSteadyGlide(trim.glideAngle, trim.ballast))
                return Eigen::Vector3d::Zero();
            const double v = *glideSpeed(trim.glideAngle, trim.ballast);
            const double horizontal = v * std::cos(trim.glideAngle);
            return {horizontal * std::cos(trim.heading), horizontal * std::sin(trim.heading),
                    v * std::sin(trim.glideAngle)};
        }

        void GliderModel::updateSpeedBounds()
        {
            maxSpeed_ = 0.0;
            maxHorizontalSpeed_ = 0.0;
            for (double sign : {1.0, -1.0})
            {
                const double ballast = ballastFor(sign);
                const auto speed = [&](double magnitude)
                { return glideSpeed(sign * magnitude, ballast).value_or(0.0); };
                const auto horizontal = [&](double magnitude) { return speed(magnitude) * std::cos(magnitude); };
                maxSpeed_ = std::max(maxSpeed_, maximise(speed, glideMin_, glideMax_));
                maxHorizontalSpeed_ = std::max(maxHorizontalSpeed_, maximise(horizontal, glideMin_, glideMax_));
            }
        }

        Eigen::Vector3d AsvModel::waterVelocity(double heading) const
        {
            return {speed_ * std::cos(heading), speed_ * std::sin(heading), 0.0};
        }
    }  // namespace glider
}  // namespace ompl
