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
            /** \brief (x east, y north) (m) to (lon, lat) (deg). */
            Eigen::Vector2d toGeographic(double x, double y) const;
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
