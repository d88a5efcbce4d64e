#define BOOST_TEST_MODULE netcdf_flow
#include <netcdf.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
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

    fs::path tempDir()
    {
        static const fs::path dir = []
        {
            fs::path d = fs::temp_directory_path() / ("ompl_glider_netcdf_" + std::to_string(::getpid()));
            fs::create_directories(d);
            return d;
        }();
        return dir;
    }

    /** The analytic field the files sample: smooth, different in each component, varying in every axis. */
    Eigen::Vector3d field(double lon, double lat, double depth, double hours)
    {
        return {0.8 * std::sin(lon * 0.7) * std::cos(lat * 0.3) * std::exp(-depth / 500.0) + 0.01 * hours / 24.0,
                -0.5 + 0.2 * std::cos(lon) - 0.0005 * depth + 0.02 * std::sin(hours / 24.0),
                1e-4 * std::sin(lat + lon) * (1 + depth / 100.0)};
    }

    /** A text attribute as NC_CHAR, or as a netCDF-4 NC_STRING when \a asString. */
    void textAttribute(int nc, int var, const char *name, const std::string &value, bool asString = false)
    {
        if (!asString)
        {
            ok(nc_put_att_text(nc, var, name, value.size(), value.c_str()));
            return;
        }
        const char *strings[1] = {value.c_str()};
        ok(nc_put_att_string(nc, var, name, 1, strings));
    }

    /** A description of a test file; the writer below turns it into NetCDF. */
    struct Spec
    {
        std::string uName{"water_u"}, vName{"water_v"}, wName;
        std::string uStandard, vStandard, wStandard;
        std::string timeName{"time"}, depthName{"depth"}, latName{"lat"}, lonName{"lon"};
        std::string timeUnits{"hours since 2000-01-01 00:00:00"};
        std::string velocityUnits{"m/s"};
        bool axisAttributesOnly{false};  // describe coordinates only by CF axis (no standard_name/units hints)
        bool packed{true};               // short with scale_factor; else float with _FillValue 1e20
        bool depthLast{false};           // (time, lat, lon, depth) instead of (time, depth, lat, lon)
        bool writeV{true};
        bool stringAttributes{false};  // text attributes as netCDF-4 strings, as the Copernicus Marine toolbox writes
        int format{NC_NETCDF4};
        std::vector<double> times{219000, 219024, 219048};  // hours; 219000 h after 2000-01-01 is 2024-12-25 00:00
        std::vector<double> depths{0, 50, 200};
        std::vector<double> lats{-34.0, -33.5, -33.0, -32.5};
        std::vector<double> lons{151.0, 151.5, 152.0, 152.5, 153.0};
        /** The hours since 2000-01-01 that a file time value means (for the analytic field). */
        std::function<double(double)> hoursOf = [](double t) { return t - 219000; };
        /** Land nodes (iz, iy, ix) written as fill. */
        std::vector<std::array<std::size_t, 3>> land{{0, 0, 0}, {2, 1, 1}};
    };

    /** The CMEMS layout: uo and vo as floats in m s-1 over latitude and longitude. */
    Spec cmemsSpec()
    {
        Spec s;
        s.uName = "uo";
        s.vName = "vo";
        s.latName = "latitude";
        s.lonName = "longitude";
        s.packed = false;
        s.velocityUnits = "m s-1";
        return s;
    }

    const double fillShort = -30000, fillFloat = 1e20;

    /** Normalised longitude for the analytic field (the files may store 0-360). */
    double lon180(double lon)
    {
        return std::remainder(lon, 360.0);
    }

    /** The value a node stores, as the file holds it and as the loader must return it (float). */
    float storedValue(const Spec &s, double value)
    {
        if (s.packed)
            return static_cast<float>(static_cast<short>(std::lround(value / 0.001)) * 0.001);
        return static_cast<float>(static_cast<double>(static_cast<float>(value)));
    }

    void write(const fs::path &path, const Spec &s)
    {
        int nc;
        ok(nc_create(path.c_str(), NC_CLOBBER | s.format, &nc));
        auto text = [&](int var, const char *name, const std::string &value)
        { textAttribute(nc, var, name, value, s.stringAttributes); };
        int dt, dz, dy, dx;
        ok(nc_def_dim(nc, s.timeName.c_str(), s.times.size(), &dt));
        ok(nc_def_dim(nc, s.depthName.c_str(), s.depths.size(), &dz));
        ok(nc_def_dim(nc, s.latName.c_str(), s.lats.size(), &dy));
        ok(nc_def_dim(nc, s.lonName.c_str(), s.lons.size(), &dx));
        int vt, vz, vy, vx;
        ok(nc_def_var(nc, s.timeName.c_str(), NC_DOUBLE, 1, &dt, &vt));
        ok(nc_def_var(nc, s.depthName.c_str(), NC_DOUBLE, 1, &dz, &vz));
        ok(nc_def_var(nc, s.latName.c_str(), NC_DOUBLE, 1, &dy, &vy));
        ok(nc_def_var(nc, s.lonName.c_str(), NC_DOUBLE, 1, &dx, &vx));
        text(vt, "units", s.timeUnits);
        text(vz, "units", "m");
        text(vz, "positive", "down");
        if (s.axisAttributesOnly)
        {
            text(vt, "axis", "T");
            text(vz, "axis", "Z");
            text(vy, "axis", "Y");
            text(vx, "axis", "X");
        }
        else
        {
            text(vt, "standard_name", "time");
            text(vy, "units", "degrees_north");
            text(vx, "units", "degrees_east");
        }
        const int dims4[4] = {dt, dz, dy, dx}, dimsDepthLast[4] = {dt, dy, dx, dz};
        const int *dims = s.depthLast ? dimsDepthLast : dims4;
        std::vector<std::pair<int, int>> vars;  // (varid, component)
        auto defineVelocity = [&](const std::string &name, const std::string &standard, int component)
        {
            if (name.empty())
                return;
            int var;
            ok(nc_def_var(nc, name.c_str(), s.packed ? NC_SHORT : NC_FLOAT, 4, dims, &var));
            text(var, "units", s.velocityUnits);
            if (!standard.empty())
                text(var, "standard_name", standard);
            if (s.packed)
            {
                const short fill = static_cast<short>(fillShort);
                const double scale = 0.001, offset = 0.0;
                ok(nc_put_att_short(nc, var, "_FillValue", NC_SHORT, 1, &fill));
                ok(nc_put_att_double(nc, var, "scale_factor", NC_DOUBLE, 1, &scale));
                ok(nc_put_att_double(nc, var, "add_offset", NC_DOUBLE, 1, &offset));
            }
            else
            {
                const float fill = static_cast<float>(fillFloat);
                ok(nc_put_att_float(nc, var, "_FillValue", NC_FLOAT, 1, &fill));
            }
            vars.push_back({var, component});
        };
        defineVelocity(s.uName, s.uStandard, 0);
        if (s.writeV)
            defineVelocity(s.vName, s.vStandard, 1);
        defineVelocity(s.wName, s.wStandard, 2);
        ok(nc_enddef(nc));
        ok(nc_put_var_double(nc, vt, s.times.data()));
        ok(nc_put_var_double(nc, vz, s.depths.data()));
        ok(nc_put_var_double(nc, vy, s.lats.data()));
        ok(nc_put_var_double(nc, vx, s.lons.data()));
        for (const auto &[var, component] : vars)
        {
            std::vector<short> shorts;
            std::vector<float> floats;
            for (std::size_t it = 0; it < s.times.size(); ++it)
                for (std::size_t a = 0; a < (s.depthLast ? s.lats.size() : s.depths.size()); ++a)
                    for (std::size_t b = 0; b < (s.depthLast ? s.lons.size() : s.lats.size()); ++b)
                        for (std::size_t c = 0; c < (s.depthLast ? s.depths.size() : s.lons.size()); ++c)
                        {
                            const std::size_t iz = s.depthLast ? c : a, iy = s.depthLast ? a : b,
                                              ix = s.depthLast ? b : c;
                            const bool isLand = std::find(s.land.begin(), s.land.end(),
                                                          std::array<std::size_t, 3>{iz, iy, ix}) != s.land.end();
                            const double value =
                                field(lon180(s.lons[ix]), s.lats[iy], s.depths[iz], s.hoursOf(s.times[it]))[component];
                            shorts.push_back(isLand ? static_cast<short>(fillShort)
                                                    : static_cast<short>(std::lround(value / 0.001)));
                            floats.push_back(isLand ? static_cast<float>(fillFloat) : static_cast<float>(value));
                        }
            if (s.packed)
                ok(nc_put_var_short(nc, var, shorts.data()));
            else
                ok(nc_put_var_float(nc, var, floats.data()));
        }
        ok(nc_close(nc));
    }

    /** Options whose path is \a s written to \a name in the scratch directory. */
    NetcdfFlowOptions written(const Spec &s, const std::string &name)
    {
        NetcdfFlowOptions options;
        options.path = (tempDir() / name).string();
        write(options.path, s);
        return options;
    }

    /** Check every node and the midpoints along longitude against the analytic field as stored. */
    void checkRoundTrip(const Spec &s, const FlowField &flow, const GeoFrame &frame, double departureHours)
    {
        for (std::size_t it = 0; it < s.times.size(); ++it)
        {
            const double hours = s.hoursOf(s.times[it]);
            const double t = (hours - departureHours) * 3600.0;
            for (std::size_t iz = 0; iz < s.depths.size(); ++iz)
                for (std::size_t iy = 0; iy < s.lats.size(); ++iy)
                    for (std::size_t ix = 0; ix < s.lons.size(); ++ix)
                    {
                        const Eigen::Vector2d q = frame.toLocal(s.lons[ix], s.lats[iy]);
                        const Eigen::Vector3d p(q.x(), q.y(), s.depths[iz]);
                        const bool land = std::find(s.land.begin(), s.land.end(),
                                                    std::array<std::size_t, 3>{iz, iy, ix}) != s.land.end();
                        BOOST_TEST_INFO("node t " << it << " z " << iz << " y " << iy << " x " << ix);
                        BOOST_CHECK_EQUAL(flow.isLand(p), land);
                        if (land)
                            continue;
                        const Eigen::Vector3d expected = field(lon180(s.lons[ix]), s.lats[iy], s.depths[iz], hours);
                        const Eigen::Vector3d got = flow.velocity(p, t);
                        BOOST_CHECK_EQUAL(static_cast<float>(got.x()), storedValue(s, expected.x()));
                        BOOST_CHECK_EQUAL(static_cast<float>(got.y()), storedValue(s, expected.y()));
                        if (!s.wName.empty())
                            BOOST_CHECK_EQUAL(static_cast<float>(got.z()), storedValue(s, expected.z()));
                        // Halfway to the next longitude, away from land: the mean of the two stored nodes.
                        if (ix + 1 < s.lons.size() && !flow.isLand(p) &&
                            std::find(s.land.begin(), s.land.end(), std::array<std::size_t, 3>{iz, iy, ix + 1}) ==
                                s.land.end())
                        {
                            const Eigen::Vector2d m = frame.toLocal(0.5 * (s.lons[ix] + s.lons[ix + 1]), s.lats[iy]);
                            const Eigen::Vector3d next = field(lon180(s.lons[ix + 1]), s.lats[iy], s.depths[iz], hours);
                            const double mean =
                                0.5 * (double(storedValue(s, expected.x())) + double(storedValue(s, next.x())));
                            const Eigen::Vector3d mid(m.x(), m.y(), s.depths[iz]);
                            if (!flow.isLand(mid))
                                BOOST_CHECK_SMALL(flow.velocity(mid, t).x() - mean, 1e-7);
                        }
                    }
        }
    }

    void expectInputError(const NetcdfFlowOptions &options, const GeoFrame &frame, const std::string &fragment)
    {
        try
        {
            loadNetcdfFlow(options, frame);
            BOOST_ERROR("no error, expected '" + fragment + "'");
        }
        catch (const InputError &e)
        {
            const std::string message = e.what();
            BOOST_TEST_MESSAGE(message);
            BOOST_TEST_INFO(message);
            BOOST_CHECK(message.find(options.path) == 0);
            BOOST_CHECK(message.find(fragment) != std::string::npos);
            BOOST_CHECK(message.find('\n') == std::string::npos);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(hycom_packed_round_trip)
{
    const Spec s;
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options = written(s, "hycom.nc");
    options.departureIso = "2024-12-25T12:00:00Z";  // 12 h after the first field
    const auto flow = loadNetcdfFlow(options, frame);
    BOOST_CHECK_EQUAL(flow->typeName(), "netcdf");
    BOOST_CHECK(flow->isTimeVarying());
    BOOST_CHECK_EQUAL(flow->extent().timeBegin, -12 * 3600.0);
    BOOST_CHECK_EQUAL(flow->extent().timeEnd, 36 * 3600.0);
    checkRoundTrip(s, *flow, frame, 12.0);
    // Linear in time: halfway between two fields at a node.
    const Eigen::Vector2d q = frame.toLocal(152.0, -33.0);
    const Eigen::Vector3d p(q.x(), q.y(), 50);
    const double a = storedValue(s, field(152.0, -33.0, 50, 0).x()),
                 b = storedValue(s, field(152.0, -33.0, 50, 24).x());
    BOOST_CHECK_SMALL(flow->velocity(p, 0.0).x() - 0.5 * (a + b), 1e-7);
    // maxSpeed bounds every node.
    BOOST_CHECK_GE(flow->maxSpeed(), flow->velocity(p, 0.0).norm());
}

BOOST_AUTO_TEST_CASE(longitudes_0_360_west_of_greenwich)
{
    // A California grid stored in 0-360 longitudes; frames given either way agree.
    Spec s;
    s.lons = {235.0, 235.5, 236.0, 236.5};
    s.lats = {35.0, 35.5, 36.0};
    NetcdfFlowOptions options = written(s, "hycom_0_360.nc");
    for (double lon0 : {-124.2, 235.8})
    {
        const GeoFrame frame(lon0, 35.4);
        const auto flow = loadNetcdfFlow(options, frame);
        checkRoundTrip(s, *flow, frame, 0.0);
    }
}

BOOST_AUTO_TEST_CASE(cmems_float_descending_latitude)
{
    Spec s = cmemsSpec();
    s.timeUnits = "hours since 1950-01-01";
    // 656976 h after 1950-01-01 is 2024-12-12 00:00.
    s.times = {656976, 657000};
    s.hoursOf = [](double t) { return t - 656976; };
    s.lats = {-32.5, -33.0, -33.5};  // north to south, as some products store it
    s.land = {{1, 2, 0}};
    const GeoFrame frame(152.0, -33.0);
    NetcdfFlowOptions options = written(s, "cmems.nc");
    options.departureTimeS = 6 * 3600.0;
    const auto flow = loadNetcdfFlow(options, frame);
    checkRoundTrip(s, *flow, frame, 6.0);
}

BOOST_AUTO_TEST_CASE(netcdf4_string_attributes_as_the_copernicus_marine_toolbox_writes)
{
    // Units, standard names, axes and positive as NC_STRING attributes (the Copernicus Marine toolbox 2 and its web
    // form write every text attribute so): read like NC_CHAR ones.
    Spec s = cmemsSpec();
    s.uStandard = "eastward_sea_water_velocity";
    s.vStandard = "northward_sea_water_velocity";
    s.timeUnits = "seconds since 1970-01-01 00:00:00";
    // 1735689600 s after 1970-01-01 is 2025-01-01 00:00.
    s.times = {1735689600, 1735776000};
    s.hoursOf = [](double t) { return (t - 1735689600) / 3600.0; };
    s.stringAttributes = true;
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options = written(s, "string_attributes.nc");
    const auto flow = loadNetcdfFlow(options, frame);
    BOOST_CHECK(flow->isTimeVarying());
    checkRoundTrip(s, *flow, frame, 0.0);

    // An attribute holding several strings cannot be one unit or name: refused, naming it.
    int nc, var;
    ok(nc_open(options.path.c_str(), NC_WRITE, &nc));
    ok(nc_inq_varid(nc, "time", &var));
    ok(nc_redef(nc));
    const char *two[2] = {"seconds since 1970-01-01", "hours since 1950-01-01"};
    ok(nc_put_att_string(nc, var, "units", 2, two));
    ok(nc_close(nc));
    expectInputError(options, frame, "attribute 'units' of 'time' holds 2 strings, expected one");
}

BOOST_AUTO_TEST_CASE(cf_standard_names_axes_and_overrides)
{
    Spec s;
    s.uName = "cur_e";
    s.vName = "cur_n";
    s.wName = "cur_up";
    s.uStandard = "eastward_sea_water_velocity";
    s.vStandard = "northward_sea_water_velocity";
    s.wStandard = "upward_sea_water_velocity";
    s.timeName = "t";
    s.depthName = "z";
    s.latName = "y";
    s.lonName = "x";
    s.axisAttributesOnly = true;
    s.depthLast = true;
    s.timeUnits = "days since 2024-12-24T00:00:00Z";
    s.times = {0, 1};
    s.hoursOf = [](double t) { return 24 * t; };
    s.packed = false;
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options = written(s, "cf.nc");
    checkRoundTrip(s, *loadNetcdfFlow(options, frame), frame, 0.0);

    // Names without standard_name need the override.
    Spec plain = s;
    plain.uName = "east";
    plain.vName = "north";
    plain.wName = "";
    plain.uStandard = plain.vStandard = "";
    const fs::path plainPath = tempDir() / "plain.nc";
    write(plainPath, plain);
    options.path = plainPath.string();
    expectInputError(options, frame, "no u velocity variable");
    options.uName = "east";
    options.vName = "north";
    checkRoundTrip(plain, *loadNetcdfFlow(options, frame), frame, 0.0);
    options.vName = "northward";
    expectInputError(options, frame, "variable 'northward' (variables.v) not found");
}

BOOST_AUTO_TEST_CASE(netcdf3_classic_files_load_too)
{
    Spec s;
    s.format = 0;  // plain netCDF-3 classic (nc_create's default format)
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options = written(s, "classic.nc");
    checkRoundTrip(s, *loadNetcdfFlow(options, frame), frame, 0.0);
}

BOOST_AUTO_TEST_CASE(time_window_errors_and_hold)
{
    const Spec s;
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options = written(s, "window.nc");
    const auto flow = loadNetcdfFlow(options, frame);
    const Eigen::Vector2d q = frame.toLocal(152.0, -33.0);
    try
    {
        flow->velocity({q.x(), q.y(), 0}, 3 * 86400.0);
        BOOST_ERROR("no error beyond the forecast");
    }
    catch (const OutOfDomainError &e)
    {
        const std::string m = e.what();
        BOOST_TEST_INFO(m);
        BOOST_CHECK(m.find(options.path) == 0);
        BOOST_CHECK(m.find("259200") != std::string::npos);
        BOOST_CHECK(m.find("[0, 172800] s") != std::string::npos);
    }
    options.holdBeyondForecast = true;
    const auto held = loadNetcdfFlow(options, frame);
    BOOST_CHECK_EQUAL(held->velocity({q.x(), q.y(), 0}, 30 * 86400.0).x(),
                      held->velocity({q.x(), q.y(), 0}, 172800).x());
    // A departure outside the window is caught at load time unless holding.
    options.holdBeyondForecast = false;
    options.departureIso = "2025-02-01T00:00:00Z";
    expectInputError(options, frame,
                     "the departure 2025-02-01T00:00:00Z is outside the forecast window "
                     "2024-12-25T00:00:00Z to 2024-12-27T00:00:00Z");
    options.departureIso = "next tuesday";
    BOOST_CHECK_THROW(loadNetcdfFlow(options, frame), InputError);
}

BOOST_AUTO_TEST_CASE(bad_files_give_one_line_errors)
{
    const GeoFrame frame(152.0, -33.2);
    NetcdfFlowOptions options;

    options.path = (tempDir() / "absent.nc").string();
    expectInputError(options, frame, "no such file");

    options.path = (tempDir() / "garbage.nc").string();
    std::ofstream(options.path) << "this is not a forecast\n";
    expectInputError(options, frame, "not a readable NetCDF file");

    // Truncated: the first half of a valid netCDF-4 and a valid classic file.
    for (int format : {NC_NETCDF4, 0})
    {
        Spec s;
        s.format = format;
        const fs::path whole = tempDir() / "whole.nc";
        write(whole, s);
        const auto size = fs::file_size(whole);
        options.path = (tempDir() / ("truncated" + std::to_string(format) + ".nc")).string();
        fs::copy_file(whole, options.path, fs::copy_options::overwrite_existing);
        fs::resize_file(options.path, size / 2);
        expectInputError(options, frame, format == 0 ? "truncated: the file has" : "not a readable NetCDF file");
    }

    // One component alone (u and v in separate files, as ACCESS-OM2 and NEMO write them): no variables override can
    // reach the other, so the message says to merge the files; with neither, it says what it looked for.
    Spec noV;
    noV.writeV = false;
    options.path = (tempDir() / "no_v.nc").string();
    write(options.path, noV);
    expectInputError(options, frame, "no v velocity variable, only u 'water_u'");
    expectInputError(options, frame, "merge the two into one");

    Spec noU;
    noU.uName.clear();
    options.path = (tempDir() / "no_u.nc").string();
    write(options.path, noU);
    expectInputError(options, frame, "no u velocity variable, only v 'water_v'");

    Spec neither = noU;
    neither.writeV = false;
    options.path = (tempDir() / "neither.nc").string();
    write(options.path, neither);
    expectInputError(options, frame, "no u velocity variable (looked for standard_name");

    Spec knots;
    knots.velocityUnits = "knots";
    options.path = (tempDir() / "knots.nc").string();
    write(options.path, knots);
    expectInputError(options, frame, "variable 'water_u' has units 'knots', expected m/s");

    Spec fortnights;
    fortnights.timeUnits = "fortnights since 2000-01-01";
    options.path = (tempDir() / "fortnights.nc").string();
    write(options.path, fortnights);
    expectInputError(options, frame, "time coordinate 'time' has units 'fortnights since 2000-01-01'");

    Spec allLand;
    allLand.land.clear();
    for (std::size_t iz = 0; iz < 3; ++iz)
        for (std::size_t iy = 0; iy < 4; ++iy)
            for (std::size_t ix = 0; ix < 5; ++ix)
                allLand.land.push_back({iz, iy, ix});
    options.path = (tempDir() / "all_land.nc").string();
    write(options.path, allLand);
    expectInputError(options, frame, "every grid node is land or fill");
}

BOOST_AUTO_TEST_CASE(center_of_the_grid)
{
    Spec s;
    s.lons = {235.0, 235.5, 236.0};
    s.lats = {35.0, 36.0};
    const fs::path path = tempDir() / "center.nc";
    write(path, s);
    const auto [lon, lat] = netcdfFlowCenter(path.string());
    BOOST_CHECK_CLOSE(lon, -124.5, 1e-9);
    BOOST_CHECK_CLOSE(lat, 35.5, 1e-9);
    BOOST_CHECK_THROW(netcdfFlowCenter((tempDir() / "absent.nc").string()), InputError);
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(tempDir());
}
