// The analytic ocean of the bundled demo data (DemoOcean.cpp), as the file writers of DemoData.cpp sample it: a
// column of nodes costs one evaluation of everything but the depth decay. Private to flow.
#ifndef OMPL_GLIDER_FLOW_DEMO_OCEAN_
#define OMPL_GLIDER_FLOW_DEMO_OCEAN_

#include <Eigen/Core>
#include "ompl_glider/flow/DemoData.hpp"

namespace ompl
{
    namespace glider
    {
        namespace demo_ocean
        {
            /** An eddy's velocity above the depth decay: v = s (-dy, dx) with s = scale * exp(-depth / depthScale). */
            struct EddyPart
            {
                double scale, dx, dy;  // 1/s-like (m/s per km), km
            };

            /** Everything of the current at (lon, lat, day) but its decay with depth, so that a column of nodes
                costs one evaluation; combine() adds the depth decay in the order current() always has, so that
                the bundled field is bit-for-bit what it was. */
            struct Column
            {
                Eigen::Vector2d south;  // the coast's southward tangent, the jet's direction
                double jet, front;      // m/s at the surface
                EddyPart warm, cold;
                Eigen::Vector2d noise;  // weighted mesoscale noise at the surface (m/s)
                bool hasNoise;
            };

            /** The depth decay of each part of the field at one depth. */
            struct DepthFactors
            {
                double jet, front, warm, cold, noise;
            };

            /** The depth decay of each part of the field at \a depth (m). */
            DepthFactors depthFactors(double depth);

            /** The current of column \a c at the depth of \a f, bit for bit demo::current(). */
            Eigen::Vector2d combine(const Column &c, const DepthFactors &f);

            /** The column of the ocean \a state at (lon, lat) (deg) on \a day. */
            Column column(double lon, double lat, double day, const demo::OceanState &state);
        }  // namespace demo_ocean
    }      // namespace glider
}  // namespace ompl

#endif
