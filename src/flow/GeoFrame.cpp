#include "ompl_glider/flow/GeoFrame.hpp"
#include <boost/math/constants/constants.hpp>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <Eigen/LU>
#include <cmath>
#include "ompl_glider/util/Error.hpp"

namespace ompl
{
    namespace glider
    {
        namespace
        {
            constexpr double degree = boost::math::double_constants::degree;
        }

        /** GeographicLib's LocalCartesian for the forward map, plus the closed form of the same map on the
            ellipsoid surface (h = 0) for a cheap Newton inverse:
              x = A(phi) sin(dlambda)
              y = -sin(phi0) (A(phi) cos(dlambda) - A0) + cos(phi0) (B(phi) - B0)
            with A = N cos(phi), B = N (1 - e^2) sin(phi), N the prime-vertical radius. */
        struct GeoFrame::Impl
        {
            Impl(double lon0, double lat0)
                : local(lat0, lon0, 0.0, GeographicLib::Geocentric::WGS84()),
                  a(GeographicLib::Constants::WGS84_a()),
                  e2(GeographicLib::Constants::WGS84_f() * (2.0 - GeographicLib::Constants::WGS84_f())),
                  lon0Rad(lon0 * degree),
                  sinPhi0(std::sin(lat0 * degree)),
                  cosPhi0(std::cos(lat0 * degree))
            {
                const double n0 = a / std::sqrt(1.0 - e2 * sinPhi0 * sinPhi0);
                a0 = n0 * cosPhi0;
                b0 = n0 * (1.0 - e2) * sinPhi0;
            }

            /** The closed form at (phi, dlambda) (rad): (x, y) (m) and its Jacobian d(x, y)/d(phi, dlambda). */
            void closedForm(double phi, double dl, Eigen::Vector2d &xy, Eigen::Matrix2d &jacobian) const;

            GeographicLib::LocalCartesian local;
            double a, e2, lon0Rad, sinPhi0, cosPhi0, a0{0.0}, b0{0.0};
        };

        GeoFrame::GeoFrame(double lon0, double lat0) : lon0_(lon0), lat0_(lat0)
        {
            if (!std::isfinite(lon0) || !std::isfinite(lat0) || std::abs(lat0) >= 90.0)
                throw InputError("geographic origin (" + std::to_string(lon0) + ", " + std::to_string(lat0) +
                                 "): latitude must be in (-90, 90) and both finite");
            impl_ = std::make_unique<Impl>(lon0, lat0);
        }

        GeoFrame::GeoFrame(const GeoFrame &other)
            : lon0_(other.lon0_), lat0_(other.lat0_), impl_(std::make_unique<Impl>(*other.impl_))
        {
        }

        GeoFrame &GeoFrame::operator=(const GeoFrame &other)
        {
            if (this != &other)
            {
                lon0_ = other.lon0_;
                lat0_ = other.lat0_;
                impl_ = std::make_unique<Impl>(*other.impl_);
            }
            return *this;
        }

        GeoFrame::~GeoFrame() = default;

        Eigen::Vector2d GeoFrame::toLocal(double lon, double lat) const
        {
            double x, y, z;
            impl_->local.Forward(lat, lon, 0.0, x, y, z);
            return {x, y};
        }

        void GeoFrame::Impl::closedForm(double phi, double dl, Eigen::Vector2d &xy, Eigen::Matrix2d &jacobian) const
        {
            const double sp = std::sin(phi), cp = std::cos(phi), sl = std::sin(dl), cl = std::cos(dl);
            const double w2 = 1.0 - e2 * sp * sp;
            const double n = a / std::sqrt(w2);
            const double meridian = n * (1.0 - e2) / w2;
            const double A = n * cp, B = n * (1.0 - e2) * sp;
            xy << A * sl, -sinPhi0 * (A * cl - a0) + cosPhi0 * (B - b0);
            // dA/dphi = -M sin(phi), dB/dphi = M cos(phi).
            jacobian << -meridian * sp * sl, A * cl, sinPhi0 * meridian * sp * cl + cosPhi0 * meridian * cp,
                sinPhi0 * A * sl;
        }

        Eigen::Vector2d GeoFrame::refineGeographic(double x, double y, const Eigen::Vector2d &guess,
                                                   int iterations) const
        {
            const Impl &m = *impl_;
            double phi = guess.y() * degree;
            double dl = guess.x() * degree - m.lon0Rad;
            Eigen::Vector2d xy;
            Eigen::Matrix2d j;
            for (int i = 0; i < iterations; ++i)
            {
                m.closedForm(phi, dl, xy, j);
                const double fx = xy.x() - x, fy = xy.y() - y;
                const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
                phi -= (j(1, 1) * fx - j(0, 1) * fy) / det;
                dl -= (-j(1, 0) * fx + j(0, 0) * fy) / det;
            }
            return {(m.lon0Rad + dl) / degree, phi / degree};
        }

        Eigen::Matrix2d GeoFrame::geographicJacobian(double lon, double lat) const
        {
            Eigen::Vector2d xy;
            Eigen::Matrix2d jacobian;
            impl_->closedForm(lat * degree, lon * degree - impl_->lon0Rad, xy, jacobian);
            // The inverse's rows are (phi, dlambda); (lon, lat) in degrees swaps them.
            const Eigen::Matrix2d inverse = jacobian.inverse() / degree;
            Eigen::Matrix2d out;
            out.row(0) = inverse.row(1);
            out.row(1) = inverse.row(0);
            return out;
        }

        Eigen::Vector2d GeoFrame::toGeographic(double x, double y) const
        {
            // Start from the spherical small-offset guess; Newton converges quadratically (4-5 iterations reach
            // double precision at 1000 km).
            const double r = impl_->a;
            const Eigen::Vector2d guess(lon0_ + x / (r * impl_->cosPhi0) / degree, lat0_ + y / r / degree);
            Eigen::Vector2d lonLat = refineGeographic(x, y, guess, 6);
            if (!lonLat.allFinite() || std::abs(lonLat.y()) > 90.0)
                throw InputError("local position (" + std::to_string(x) + ", " + std::to_string(y) +
                                 ") m has no point on the ellipsoid in this frame");
            return lonLat;
        }
    }  // namespace glider
}  // namespace ompl
