#define BOOST_TEST_MODULE bathymetry
#include <netcdf.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include "ompl_glider/env/Bathymetry.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;

namespace
{
    void ok(int status)
    {
        if (status != NC_NOERR)
            throw std::runtime_error(nc_strerror(status));
    }

    const double lat0 = -34.5, lon0 = 151.0, step = 0.05;
    const int nLat = 31, nLon = 41;

    /** The elevation the file samples: linear in lon and lat, so bilinear resampling reproduces it exactly. */
    double plane(double lon, double lat)
    {
        return -2000.0 - 2000.0 * (lon - lon0) + 400.0 * (lat - lat0);
    }

    struct Options
    {
        bool descending{false};
        bool withUnits{true};
        std::string name{"elevation"};
    };

    /** GEBCO-style: short elevation(lat, lon), _FillValue 32767, with land (>= 0) west of 151.1E and one fill. */
    fs::path write(const std::string &file, const Options &o)
    {
        const fs::path path = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + file);
        int nc, dy, dx, vy, vx, ve;
        ok(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
        ok(nc_def_dim(nc, "lat", nLat, &dy));
        ok(nc_def_dim(nc, "lon", nLon, &dx));
        ok(nc_def_var(nc, "lat", NC_DOUBLE, 1, &dy, &vy));
        ok(nc_def_var(nc, "lon", NC_DOUBLE, 1, &dx, &vx));
        ok(nc_put_att_text(nc, vy, "units", 13, "degrees_north"));
        ok(nc_put_att_text(nc, vx, "units", 12, "degrees_east"));
        const int dims[2] = {dy, dx};
        ok(nc_def_var(nc, o.name.c_str(), NC_SHORT, 2, dims, &ve));
        if (o.withUnits)
            ok(nc_put_att_text(nc, ve, "units", 1, "m"));
        const short fill = 32767;
        ok(nc_put_att_short(nc, ve, "_FillValue", NC_SHORT, 1, &fill));
        ok(nc_enddef(nc));
        std::vector<double> lats(nLat), lons(nLon);
        std::vector<short> e(nLat * nLon);
        for (int i = 0; i < nLat; ++i)
            lats[i] = lat0 + step * (o.descending ? nLat - 1 - i : i);
        for (int j = 0; j < nLon; ++j)
            lons[j] = lon0 + step * j;
        for (int i = 0; i < nLat; ++i)
            for (int j = 0; j < nLon; ++j)
            {
                short value = static_cast<short>(std::lround(plane(lons[j], lats[i])));
                if (j <= 2)
                    value = 50;
                if (std::abs(lats[i] - (-33.5)) < 1e-9 && j == 30)
                    value = fill;
                e[i * nLon + j] = value;
            }
        ok(nc_put_var_double(nc, vy, lats.data()));
        ok(nc_put_var_double(nc, vx, lons.data()));
        ok(nc_put_var_short(nc, ve, e.data()));
        ok(nc_close(nc));
        return path;
    }

    void checkSeabed(const SeabedSpec &s, const GeoFrame &frame)
    {
        BOOST_CHECK(s.type == SeabedType::Grid);
        BOOST_REQUIRE_EQUAL(s.gridDepth.size(), s.gridX.size() * s.gridY.size());
        int water = 0, land = 0, nearFill = 0;
        for (std::size_t iy = 0; iy < s.gridY.size(); ++iy)
            for (std::size_t ix = 0; ix < s.gridX.size(); ++ix)
            {
                const Eigen::Vector2d g = frame.toGeographic(s.gridX[ix], s.gridY[iy]);
                const double depth = s.gridDepth[iy * s.gridX.size() + ix];
                const bool touchesFill = std::abs(g.y() - (-33.5)) < step && std::abs(g.x() - 152.5) < step;
                if (g.x() < lon0 + 2 * step)
                {
                    BOOST_CHECK_LE(depth, 0.0);  // land
                    ++land;
                }
                else if (touchesFill)
                {
                    BOOST_CHECK_EQUAL(depth, 0.0);  // no data is land, never deep water
                    ++nearFill;
                }
                else if (g.x() > lon0 + 3 * step)
                {
                    BOOST_CHECK_SMALL(depth + plane(g.x(), g.y()), 1e-6);
                    ++water;
                }
            }
        BOOST_CHECK_GT(water, 500);
        BOOST_CHECK_GT(land, 10);
        BOOST_CHECK_GT(nearFill, 0);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(gebco_style_resampled_to_local_metres)
{
    const GeoFrame frame(152.0, -33.75);
    const Eigen::Vector3d lower(-85e3, -50e3, 0), upper(60e3, 50e3, 1000);
    const fs::path path = write("gebco.nc", {});
    const SeabedSpec s = loadNetcdfBathymetry(path.string(), frame, lower, upper);
    BOOST_CHECK_EQUAL(s.gridX.front(), lower.x());
    BOOST_CHECK_EQUAL(s.gridX.back(), upper.x());
    BOOST_CHECK_EQUAL(s.gridY.front(), lower.y());
    BOOST_CHECK_EQUAL(s.gridY.back(), upper.y());
    // About the source spacing (0.05 deg is ~4.6 km east-west here).
    BOOST_CHECK_LT(s.gridX[1] - s.gridX[0], 5000.0);
    checkSeabed(s, frame);
    // North-to-south storage gives the same seabed.
    const fs::path reversed = write("gebco_desc.nc", {true});
    const SeabedSpec r = loadNetcdfBathymetry(reversed.string(), frame, lower, upper);
    BOOST_CHECK(r.gridDepth == s.gridDepth);
    fs::remove(path);
    fs::remove(reversed);
}

BOOST_AUTO_TEST_CASE(degenerate_axis_gets_two_nodes)
{
    const GeoFrame frame(152.0, -33.75);
    const fs::path path = write("gebco_line.nc", {});
    const SeabedSpec s = loadNetcdfBathymetry(path.string(), frame, {0, 0, 0}, {50e3, 0, 500});
    BOOST_CHECK_EQUAL(s.gridY.size(), 2u);
    BOOST_CHECK_LT(s.gridY.front(), 0.0);
    BOOST_CHECK_GT(s.gridY.back(), 0.0);
    fs::remove(path);
}

BOOST_AUTO_TEST_CASE(errors_name_the_file_and_the_problem)
{
    const GeoFrame frame(152.0, -33.75);
    const fs::path path = write("gebco_err.nc", {});
    auto expect =
        [&](const std::string &file, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, const std::string &fragment)
    {
        try
        {
            loadNetcdfBathymetry(file, frame, lo, hi);
            BOOST_ERROR("no error, expected " + fragment);
        }
        catch (const InputError &e)
        {
            const std::string m = e.what();
            BOOST_TEST_INFO(m);
            BOOST_CHECK(m.find(file) == 0);
            BOOST_CHECK(m.find(fragment) != std::string::npos);
        }
    };
    expect(path.string(), {-500e3, 0, 0}, {0, 1e3, 0}, "the bathymetry covers longitude");
    expect("/nonexistent/gebco.nc", {0, 0, 0}, {1, 1, 0}, "no such file");
    const fs::path noUnits = write("gebco_nounits.nc", {false, false});
    expect(noUnits.string(), {0, 0, 0}, {1e3, 1e3, 0}, "expected m");
    const fs::path other = write("gebco_other.nc", {false, true, "height"});
    expect(other.string(), {0, 0, 0}, {1e3, 1e3, 0}, "no elevation variable");
    for (const auto &p : {path, noUnits, other})
        fs::remove(p);
}
