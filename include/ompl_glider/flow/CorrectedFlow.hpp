#ifndef OMPL_GLIDER_FLOW_CORRECTED_FLOW_
#define OMPL_GLIDER_FLOW_CORRECTED_FLOW_

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <vector>
#include "ompl_glider/flow/FlowField.hpp"

namespace ompl
{
    namespace glider
    {
        /** \brief A depth-averaged current measured by a vehicle (GPS displacement minus dead reckoning over a dive),
            against what a forecast said over the same dive. */
        struct CurrentObservation
        {
            /** \brief Where it applies: the middle of the dive (x east, y north) (m). */
            Eigen::Vector2d position{Eigen::Vector2d::Zero()};
            /** \brief When (s, scenario clock): the middle of the dive. */
            double time{0.0};
            /** \brief Measured minus forecast depth-averaged current (u east, v north) (m/s). */
            Eigen::Vector2d innovation{Eigen::Vector2d::Zero()};
        };

        /** \brief How far a measured current error is believed to reach: the covariance of the forecast's error
            field (a separable Gaussian in space, exponential in time) and the measurement's share of noise. */
        struct CurrentCorrectionSettings
        {
            /** \brief Spatial decorrelation length (m): mesoscale forecast errors decorrelate over tens of km. */
            double lengthScale{30000.0};
            /** \brief Temporal decorrelation (s): forecast errors change over a few days. */
            double timeScale{2.0 * 86400.0};
            /** \brief Measurement-noise variance over the error field's variance (dimensionless, > 0). */
            double noiseRatio{0.25};
        };

        /** \brief A forecast corrected by measured depth-averaged currents: the forecast plus the optimal
            interpolation (Gaussian-process regression) of the innovations, the same correction at every depth
            (a depth-averaged current says nothing of the shear) and no change to w. Land, extent and time window
            are the forecast's. */
        class CorrectedFlow : public FlowField
        {
        public:
            /** \brief Correct \a forecast (not null) by \a observations. Throws std::invalid_argument for a null
                forecast, non-finite observations or non-positive settings. */
            CorrectedFlow(FlowFieldPtr forecast, std::vector<CurrentObservation> observations,
                          const CurrentCorrectionSettings &settings = CurrentCorrectionSettings());

            /** \brief The forecast's velocity plus correction(). */
            Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override;
            /** \brief True: the correction fades with time from its observations. */
            bool isTimeVarying() const override { return true; }
            /** \brief The forecast's bound plus the largest correction's bound. */
            double maxSpeed() const override;
            /** \brief The forecast's |w| bound (w is not corrected). */
            double maxVerticalSpeed() const override { return forecast_->maxVerticalSpeed(); }
            /** \brief The forecast's bound over the box plus the largest correction's bound. */
            double maxSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override;
            /** \brief The forecast's. */
            double maxVerticalSpeedIn(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper) const override
            {
                return forecast_->maxVerticalSpeedIn(lower, upper);
            }
            /** \brief The forecast's. */
            FlowExtent extent() const override { return forecast_->extent(); }
            /** \brief The forecast's. */
            bool isLand(const Eigen::Vector3d &p) const override { return forecast_->isLand(p); }
            /** \brief The forecast's name with "+dac". */
            std::string typeName() const override { return forecast_->typeName() + "+dac"; }

            /** \brief The horizontal correction (m/s) at (x, y) and time t. */
            Eigen::Vector2d correction(const Eigen::Vector2d &xy, double t) const;
            /** \brief The observations. */
            const std::vector<CurrentObservation> &observations() const { return observations_; }
            /** \brief The forecast it corrects. */
            const FlowFieldPtr &forecast() const { return forecast_; }
            /** \brief The error covariance it corrects with. */
            const CurrentCorrectionSettings &settings() const { return settings_; }

        private:
            /** \brief Covariance of the error field between two points in space and time (unit variance). */
            double kernel(const Eigen::Vector2d &a, double ta, const Eigen::Vector2d &b, double tb) const;

            FlowFieldPtr forecast_;
            std::vector<CurrentObservation> observations_;
            CurrentCorrectionSettings settings_;
            /** \brief (K + noise I)^-1 times the innovations, one row per observation. */
            Eigen::MatrixX2d weights_;
            /** \brief Sum of |weights| rows: |correction| never exceeds it, since the kernel is at most 1. */
            double correctionBound_{0.0};
        };
    }  // namespace glider
}  // namespace ompl

#endif
