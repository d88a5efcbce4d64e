#ifndef OMPL_GLIDER_MODEL_GLIDER_MODEL_
#define OMPL_GLIDER_MODEL_GLIDER_MODEL_

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <stdexcept>
#include "ompl_glider/model/VehicleState.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief Glider parameters of the thesis's table A.1 (SI units). */
        struct GliderParams
        {
            /** \brief Gravity (m/s^2). */
            double g{9.81};
            /** \brief Total moment of inertia about the Y axis. */
            double J2{0.1};
            /** \brief Mass of displaced fluid (kg). */
            double m{11.22};
            /** \brief Movable mass (kg). */
            double mBar{2.0};
            /** \brief Variable ballast mass, full tank (kg). */
            double mbMax{2.0};
            /** \brief Uniformly distributed hull mass (kg). */
            double mh{8.22};
            /** \brief Added mass, X diagonal (kg). */
            double mf1{2.0};
            /** \brief Added mass, Z diagonal (kg). */
            double mf3{14.0};
            /** \brief Moving-mass position along the body Z axis (m). */
            double zp{0.04};
            /** \brief Drag coefficient at zero angle of attack. */
            double KD0{5.0};
            /** \brief Drag coefficient. */
            double KD{20.0};
            /** \brief Lift coefficient at zero angle of attack. */
            double KL0{0.0};
            /** \brief Lift coefficient. */
            double KL{306.0};
            /** \brief Pitching moment coefficient at zero angle of attack. */
            double KM0{0.0};
            /** \brief Pitching moment coefficient. */
            double KM{-36.5};
        };

        /** \brief Steady-glide (trim) model of appendix A: angle of attack, glide speed V_G(gamma, m_b) of eq. 3.1/A.1,
            moving-mass position x_p of eq. A.2, and the glide-angle limits of eq. 4.7. Angles in radians. */
        class GliderModel
        {
        public:
            /** \brief Build from parameters; the glide-angle limits default to [gamma_min (eq. 4.7), 60 deg]. */
            explicit GliderModel(const GliderParams &params = GliderParams());

            /** \brief The parameters. */
            const GliderParams &params() const { return params_; }

            /** \brief Angle of attack alpha(gamma) (rad) of appendix A.2. Throws std::domain_error where it has no
                real value (gamma = 0, |gamma| > pi/2 or below the minimum glide angle). */
            double angleOfAttack(double glideAngle) const;

            /** \brief Pitch theta = gamma + alpha(gamma) (rad, > 0 nose up) of a steady glide at \a glideAngle. Throws
                std::domain_error where angleOfAttack() does. */
            double pitchAngle(double glideAngle) const { return glideAngle + angleOfAttack(glideAngle); }

            /** \brief Glide speed V_G (m/s) of eq. A.1, or nothing when (gamma, m_b) physically admits no steady glide
                (|gamma| below minGlideAngle(), or a ballast that sinks while climbing / floats while diving). The
                configured limits are not applied here; see admitsSteadyGlide(). */
            std::optional<double> glideSpeed(double glideAngle, double ballast) const;

            /** \brief Moving-mass position x_p (m) of eq. A.2, or nothing when there is no steady glide. */
            std::optional<double> movingMassPosition(double glideAngle, double ballast) const;

            /** \brief The smallest |gamma| (rad) with a steady glide, eq. 4.7 (3.7395 deg with table A.1). */
            double minGlideAngle() const;

            /** \brief Set the allowed |gamma| range (rad). Throws std::invalid_argument if outside the physical one. */
            void setGlideAngleLimits(double minAbs, double maxAbs);

            /** \brief Smallest allowed |gamma| (rad). */
            double glideAngleMin() const { return glideMin_; }

            /** \brief Largest allowed |gamma| (rad). */
            double glideAngleMax() const { return glideMax_; }

            /** \brief True if (gamma, m_b) admits a steady glide within the limits: a climb needs empty ballast, a dive
                full ballast, and glideAngleMin() <= |gamma| <= glideAngleMax(). */
            bool admitsSteadyGlide(double glideAngle, double ballast) const;

            /** \brief The ballast that eq. 4.4 assigns to a glide angle: 0 to climb, m_bmax to dive. */
            double ballastFor(double glideAngle) const { return glideAngle > 0.0 ? 0.0 : params_.mbMax; }

            /** \brief Velocity through the water (east, north, up) in m/s of trim (gamma, phi, m_b), eq. 3.2. Zero if
                the trim admits no steady glide. */
            Eigen::Vector3d waterVelocity(const Attitude &trim) const;

            /** \brief The largest speed through the water over the allowed glide angles (m/s). */
            double maxSpeed() const { return maxSpeed_; }

            /** \brief The largest horizontal speed through the water over the allowed glide angles (m/s). */
            double maxHorizontalSpeed() const { return maxHorizontalSpeed_; }

        private:
            /** \brief Recompute the cached speed maxima after the limits change. */
            void updateSpeedBounds();

            GliderParams params_;
            double glideMin_;
            double glideMax_;
            double maxSpeed_{0.0};
            double maxHorizontalSpeed_{0.0};
        };

        /** \brief A surface vessel at a constant speed through the water, steered by heading. */
        class AsvModel
        {
        public:
            /** \brief Build with speed through the water (m/s, > 0) and hotel load (W, >= 0; the only energy a
                vessel spends in this model). Throws std::invalid_argument otherwise. */
            explicit AsvModel(double speed, double hotelW = 1.0) : speed_(speed), hotelW_(hotelW)
            {
                if (!(speed > 0.0) || !std::isfinite(speed) || !(hotelW >= 0.0) || !std::isfinite(hotelW))
                    throw std::invalid_argument("AsvModel: speed must be positive and hotel load non-negative");
            }

            /** \brief Speed through the water (m/s). */
            double speed() const { return speed_; }

            /** \brief Hotel load (W). */
            double hotelW() const { return hotelW_; }

            /** \brief Velocity through the water (east, north, 0) for a heading (rad). */
            Eigen::Vector3d waterVelocity(double heading) const;

        private:
            double speed_;
            double hotelW_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
