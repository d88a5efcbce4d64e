#ifndef OMPL_GLIDER_FLOW_FLOW_FIELD_
#define OMPL_GLIDER_FLOW_FLOW_FIELD_

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace ompl
{
    namespace glider
    {
        /** \brief The region of space and time over which a flow field is defined. Positions are local metres
            (x east, y north, z depth positive down); times are seconds from the scenario's departure epoch. */
        struct FlowExtent
        {
            /** \brief Lower corner (x, y, z). */
            Eigen::Vector3d lower{Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
            /** \brief Upper corner (x, y, z). */
            Eigen::Vector3d upper{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};
            /** \brief First valid time (s). */
            double timeBegin{-std::numeric_limits<double>::infinity()};
            /** \brief Last valid time (s). */
            double timeEnd{std::numeric_limits<double>::infinity()};
        };

        /** \brief A current field: velocity (u east, v north, w up) in m/s at a position and a time. Plain C++, no
            OMPL. Implementations must be thread-safe for concurrent const queries. */
        class FlowField
        {
        public:
            virtual ~FlowField() = default;

            /** \brief Velocity (u east, v north, w up) in m/s at p = (x east, y north, z depth) and time t (s).
                Throws OutOfDomainError when t lies outside a time window that the field does not extrapolate. */
            virtual Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const = 0;

            /** \brief Whether velocity() depends on t. */
            virtual bool isTimeVarying() const = 0;

            /** \brief An upper bound on |velocity| over the extent; used for conservative reachability pruning, so it
                must never be below the true maximum. */
            virtual double maxSpeed() const = 0;

            /** \brief An upper bound on |w| over the extent, never below the true maximum. Planners prune glides whose
                slope no trim can fly with it; most forecasts carry no w, and their bound is 0. */
            virtual double maxVerticalSpeed() const { return maxSpeed(); }

            /** \brief An upper bound on |velocity| at any time over the box [lower, upper] (local metres, z depth),
                never below the true maximum there: a mission's domain is often a small part of a forecast file
                whose strongest current (a western boundary current) lies elsewhere. Defaults to maxSpeed(). */
            virtual double maxSpeedIn(const Eigen::Vector3d & /*lower*/, const Eigen::Vector3d & /*upper*/) const
            {
                return maxSpeed();
            }

            /** \brief As maxSpeedIn() for |w|. Defaults to maxVerticalSpeed(). */
            virtual double maxVerticalSpeedIn(const Eigen::Vector3d & /*lower*/,
                                              const Eigen::Vector3d & /*upper*/) const
            {
                return maxVerticalSpeed();
            }

            /** \brief The valid extent. Analytic fields are unbounded. */
            virtual FlowExtent extent() const { return {}; }

            /** \brief True where the field has no water (land or fill cells). Land is an obstacle, never zero
                current. */
            virtual bool isLand(const Eigen::Vector3d & /*p*/) const { return false; }

            /** \brief The one velocity of a uniform current (the same everywhere and always), or nothing: closed-form
                bounds and proofs hold only for such a field, whatever its name. */
            virtual std::optional<Eigen::Vector3d> uniformVelocity() const { return std::nullopt; }
            /** \brief A short human-readable name of the field type, e.g. "uniform" or "netcdf". */
            virtual std::string typeName() const = 0;
        };

        /** \brief Shared pointer to a const flow field. */
        using FlowFieldPtr = std::shared_ptr<const FlowField>;
    }  // namespace glider
}  // namespace ompl

#endif
