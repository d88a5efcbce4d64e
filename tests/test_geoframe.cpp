#define BOOST_TEST_MODULE geoframe
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include "ompl_glider/flow/GeoFrame.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;

namespace
{
    double geodesicDistance(double lon1, double lat1, double lon2, double lat2)
    {
        double s12;
        GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s12);
        return s12;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(forward_matches_geographiclib_local_cartesian)
{
    const GeoFrame frame(152.5, -33.23);
    GeographicLib::LocalCartesian reference(-33.23, 152.5, 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> lon(148.0, 157.0), lat(-38.0, -26.0);
    for (int i = 0; i < 1000; ++i)
    {
        const double lo = lon(rng), la = lat(rng);
        double x, y, z;
        reference.Forward(la, lo, 0.0, x, y, z);
        const Eigen::Vector2d q = frame.toLocal(lo, la);
        BOOST_CHECK_SMALL(q.x() - x, 1e-9);
        BOOST_CHECK_SMALL(q.y() - y, 1e-9);
        // The inverse agrees with GeographicLib's own Reverse of the full (x, y, z) point.
        double rlat, rlon, rh;
        reference.Reverse(x, y, z, rlat, rlon, rh);
        const Eigen::Vector2d g = frame.toGeographic(q.x(), q.y());
        BOOST_CHECK_LT(geodesicDistance(g.x(), g.y(), rlon, rlat), 1e-3);
        BOOST_CHECK_LT(geodesicDistance(g.x(), g.y(), lo, la), 1e-3);
    }
}

BOOST_AUTO_TEST_CASE(round_trip_below_a_millimetre_far_from_the_origin)
{
    // Out to ~1000 km (Brisbane to Sydney from a Newcastle origin), in local metres and in degrees.
    const GeoFrame frame(152.5, -33.23);
    double worst = 0.0;
    for (double x = -600e3; x <= 600e3; x += 50e3)
        for (double y = -900e3; y <= 900e3; y += 50e3)
        {
            const Eigen::Vector2d g = frame.toGeographic(x, y);
            const Eigen::Vector2d back = frame.toLocal(g.x(), g.y());
            worst = std::max(worst, (back - Eigen::Vector2d(x, y)).norm());
        }
    BOOST_TEST_MESSAGE("worst local round trip " << worst << " m");
    BOOST_CHECK_LT(worst, 1e-3);
}

BOOST_AUTO_TEST_CASE(hundred_km_legs_match_the_geodesic)
{
    // Newcastle to Sydney (thesis 7.1) and legs in other directions; the frame origin is the start.
    const std::vector<std::array<double, 4>> legs = {{152.5, -33.23, 152.0, -34.03},
                                                     {152.5, -33.23, 153.57, -33.23},
                                                     {152.5, -33.23, 152.5, -32.33},
                                                     {154.0, -27.5, 153.3, -28.2}};
    for (const auto &leg : legs)
    {
        const GeoFrame frame(leg[0], leg[1]);
        const double local = (frame.toLocal(leg[2], leg[3]) - frame.toLocal(leg[0], leg[1])).norm();
        const double geodesic = geodesicDistance(leg[0], leg[1], leg[2], leg[3]);
        BOOST_TEST_MESSAGE("leg " << geodesic << " m, local " << local << " m");
        BOOST_CHECK_GT(geodesic, 85e3);
        BOOST_CHECK_LT(std::abs(local - geodesic) / geodesic, 1e-3);
    }
}

BOOST_AUTO_TEST_CASE(fast_geographic_mapping_is_exact)
{
    const GeoFrame frame(152.75, -31.5);
    const GeographicMapping mapping(frame, 151.0, 154.5, -36.0, -27.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> lon(150.9, 154.6), lat(-36.1, -26.9);
    for (int i = 0; i < 2000; ++i)
    {
        const double lo = lon(rng), la = lat(rng);
        const Eigen::Vector2d q = frame.toLocal(lo, la);
        const Eigen::Vector2d g = mapping.toGrid(q.x(), q.y());
        BOOST_CHECK_SMALL(g.x() - lo, 1e-10);
        BOOST_CHECK_SMALL(g.y() - la, 1e-10);
    }
}

BOOST_AUTO_TEST_CASE(longitudes_stay_continuous_across_the_antimeridian)
{
    const GeoFrame frame(179.5, -20.0);
    const Eigen::Vector2d east = frame.toLocal(-179.5, -20.0);
    BOOST_CHECK_GT(east.x(), 100e3);
    BOOST_CHECK_LT(east.x(), 110e3);
    const Eigen::Vector2d g = frame.toGeographic(east.x(), east.y());
    BOOST_CHECK_CLOSE(g.x(), 180.5, 1e-9);
    BOOST_CHECK_THROW(GeoFrame(0.0, 95.0), InputError);
    BOOST_CHECK_THROW(GeoFrame(NAN, 0.0), InputError);
}
