#ifndef OMPL_GLIDER_FLOW_GEO_FRAME_
#define OMPL_GLIDER_FLOW_GEO_FRAME_

#include <Eigen/Core>
#include <memory>

namespace ompl
{
    namespace glider
    {
        /** \brief Longitude/latitude (deg, WGS84) to local east/north metres on the tangent plane at an origin,
            through GeographicLib's LocalCartesian. Depth passes through unchanged (z positive down). */
        class GeoFrame
        {
        public:
            /** \brief Frame with its origin at (lon0, lat0) (deg). */
            GeoFrame(double lon0, double lat0);
            /** \brief Copy. */
            GeoFrame(const GeoFrame &other);
            /** \brief Assign. */
            GeoFrame &operator=(const GeoFrame &other);
            ~GeoFrame();

            /** \brief (lon, lat) (deg) to (x east, y north) (m). */
            Eigen::Vector2d toLocal(double lon, double lat) const;
            /** \brief (x east, y north) (m) to (lon, lat) (deg): the point on the ellipsoid whose tangent-plane
                coordinates are (x, y). Longitudes are continuous around lon0 (within lon0 +- 180). */
            Eigen::Vector2d toGeographic(double x, double y) const;
            /** \brief Newton refinement of toGeographic from a nearby (lon, lat) guess (deg), without calling
                GeographicLib: each iteration costs a few trigonometric functions. One iteration from a guess within
                ~100 m is exact to well below a millimetre. */
            Eigen::Vector2d refineGeographic(double x, double y, const Eigen::Vector2d &guess, int iterations) const;
            /** \brief d(lon, lat)/d(x, y) (deg/m) at a point (lon, lat) (deg) on the ellipsoid: the derivatives of
                toGeographic(), in closed form. */
            Eigen::Matrix2d geographicJacobian(double lon, double lat) const;
            /** \brief Origin longitude (deg). */
            double lon0() const { return lon0_; }
            /** \brief Origin latitude (deg). */
            double lat0() const { return lat0_; }

        private:
            struct Impl;
            double lon0_;
            double lat0_;
            std::unique_ptr<Impl> impl_;
        };
    }  // namespace glider
}  // namespace ompl

#endif
