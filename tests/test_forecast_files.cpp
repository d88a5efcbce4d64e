// Forecast files as they come from the common sources, written small by this test: a single-time HYCOM or CMEMS
// download is a steady field that plans with the default settings; HF-radar surface currents are found by their CF
// standard names; ROMS/CROCO native grids and projected x/y grids are refused saying what to do; a GMT z grid
// without units is read as metres; a start outside the file is named as such.
#define BOOST_TEST_MODULE test_forecast_files
#include <netcdf.h>
#include <sys/wait.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include "ompl_glider/env/Bathymetry.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/Error.hpp"
#include "NetcdfTestFiles.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;
using nlohmann::json;
using namespace nctest;

namespace
{
    fs::path scratch()
    {
        static const fs::path dir = freshDirectory("forecast");
        return dir;
    }

    std::string slurp(const fs::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    const std::vector<double> lons{151.6, 151.8, 152.0, 152.2, 152.4}, lats{-34.2, -34.0, -33.8, -33.6};

    /** An EAC-like current (about 0.65 m/s towards the south-south-west), varying in lon and lat. */
    double eastward(std::size_t iy, std::size_t ix)
    {
        return -0.30 + 0.01 * static_cast<double>(ix) - 0.005 * static_cast<double>(iy);
    }
    double northward(std::size_t iy, std::size_t ix)
    {
        return -0.60 + 0.005 * static_cast<double>(ix + iy);
    }

    /** A single-time forecast in HYCOM's layout (water_u, water_v; time, depth, lat, lon) or CMEMS's (uo, vo with
        standard names; time, depth, latitude, longitude). */
    fs::path singleTimeFile(const std::string &name, bool cmems)
    {
        const std::string lat = cmems ? "latitude" : "lat", lon = cmems ? "longitude" : "lon";
        const std::vector<Dim> dims{{"time",
                                     1,
                                     {cmems ? 648.0 : 219000.0},
                                     {{"units", cmems ? "hours since 2024-11-28" : "hours since 2000-01-01 00:00:00"},
                                      {"standard_name", "time"}}},
                                    {"depth", 4, {0.0, 200.0, 400.0, 700.0}, {{"units", "m"}, {"positive", "down"}}},
                                    {lat, lats.size(), lats, {{"units", "degrees_north"}}},
                                    {lon, lons.size(), lons, {{"units", "degrees_east"}}}};
        const std::vector<std::string> order{"time", "depth", lat, lon};
        Attributes u{{"units", "m/s"}}, v{{"units", "m/s"}};
        if (cmems)
        {
            u["standard_name"] = "eastward_sea_water_velocity";
            v["standard_name"] = "northward_sea_water_velocity";
        }
        const fs::path path = scratch() / (name + ".nc");
        writeFile(path, dims,
                  {{cmems ? "uo" : "water_u", order, u, [](const auto &i) { return eastward(i[2], i[3]); }},
                   {cmems ? "vo" : "water_v", order, v, [](const auto &i) { return northward(i[2], i[3]); }}});
        return path;
    }

    struct Run
    {
        int code;
        std::string out, err;
    };

    Run cli(const std::string &args)
    {
        const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
        const int status = std::system(
            (std::string("'") + OMPL_GLIDER_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'")
                .c_str());
        BOOST_REQUIRE(WIFEXITED(status));
        return {WEXITSTATUS(status), slurp(out), slurp(err)};
    }

    /** A Slocum mission down the current across the file's domain, with no beyond_forecast key. (Issue 14: in
        TrimFMT today a mission across or against a weak current often finds no chain of shots, so the mission
        goes with the current.) */
    fs::path missionOn(const fs::path &file, const std::string &name, const std::string &start)
    {
        std::ostringstream y;
        y << "name: " << name << "\nvehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
          << "flow: {type: netcdf, path: '" << file.string() << "'}\n"
          << "departure_time: 2024-12-28T06:00:00Z\n"  // not the file's time: a steady field holds at any time
          << "origin: {lon: 152.0, lat: -33.9}\n"
          << "bounds: {lon: [151.65, 152.35], lat: [-34.15, -33.65], z: [50, 650]}\n"
          << "start: " << start << "\ngoal: {lon: 152.0, lat: -33.95, z: 50, tolerance_m: 2000}\n"
          << "objective: energy\nplanner:\n  name: TrimFMT\n  time_limit_s: 300\n  seed: 1\n"
          << "  params: {max_batches: 2}\n";
        const fs::path path = scratch() / (name + ".yaml");
        std::ofstream(path) << y.str();
        return path;
    }

    std::string messageOf(const std::function<void()> &load)
    {
        try
        {
            load();
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        BOOST_ERROR("no InputError");
        return "";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_single_time_file_is_a_steady_field_that_plans_with_default_settings)
{
    for (const bool cmems : {false, true})
    {
        BOOST_TEST_CONTEXT((cmems ? "CMEMS" : "HYCOM") << " layout")
        {
            const fs::path file = singleTimeFile(cmems ? "cmems_one" : "hycom_one", cmems);
            const GeoFrame frame(152.0, -33.9);
            NetcdfFlowOptions options;
            options.path = file.string();
            options.departureIso = "2025-03-01T00:00:00Z";  // months after the field: still the field
            const auto flow = loadNetcdfFlow(options, frame);
            BOOST_CHECK(!flow->isTimeVarying());
            const Eigen::Vector2d q = frame.toLocal(lons[2], lats[1]);
            const Eigen::Vector3d p(q.x(), q.y(), 200.0);
            for (double t : {0.0, 86400.0, 30 * 86400.0, -86400.0})
            {
                BOOST_CHECK_CLOSE(flow->velocity(p, t).x(), static_cast<float>(eastward(1, 2)), 1e-4);
                BOOST_CHECK_CLOSE(flow->velocity(p, t).y(), static_cast<float>(northward(1, 2)), 1e-4);
            }

            const fs::path mission =
                missionOn(file, cmems ? "cmems_one" : "hycom_one", "{lon: 152.15, lat: -33.75, z: 50}");
            const Run summary = cli("plan '" + mission.string() + "' --validate-only");
            BOOST_CHECK_MESSAGE(summary.code == 0, summary.err);
            BOOST_CHECK_MESSAGE(summary.out.find("single forecast time") != std::string::npos, summary.out);
            BOOST_CHECK(summary.out.find("(steady)") != std::string::npos);
            const fs::path out = scratch() / (cmems ? "cmems_plan" : "hycom_plan");
            const Run planned = cli("plan '" + mission.string() + "' --out '" + out.string() + "'");
            BOOST_REQUIRE_MESSAGE(planned.code == 0, planned.err);
            BOOST_CHECK(json::parse(slurp(out / "result.json")).value("solved", false));
        }
    }
}

BOOST_AUTO_TEST_CASE(hf_radar_surface_currents_are_found_by_standard_name)
{
    // HF radar (CODAR / IOOS HFRNet style): u, v on (time, lat, lon), surface standard names, no depth axis.
    const fs::path path = scratch() / "hfr.nc";
    writeFile(path,
              {{"time", 2, {0.0, 3600.0}, {{"units", "seconds since 2024-12-28 00:00:00"}, {"standard_name", "time"}}},
               {"lat", lats.size(), lats, {{"units", "degrees_north"}, {"standard_name", "latitude"}}},
               {"lon", lons.size(), lons, {{"units", "degrees_east"}, {"standard_name", "longitude"}}}},
              {{"u",
                {"time", "lat", "lon"},
                {{"units", "m s-1"}, {"standard_name", "surface_eastward_sea_water_velocity"}},
                [](const auto &i) { return eastward(i[1], i[2]); }},
               {"v",
                {"time", "lat", "lon"},
                {{"units", "m s-1"}, {"standard_name", "surface_northward_sea_water_velocity"}},
                [](const auto &i) { return northward(i[1], i[2]); }}});
    NetcdfFlowOptions options;
    options.path = path.string();
    const GeoFrame frame(152.0, -33.9);
    const auto flow = loadNetcdfFlow(options, frame);
    const Eigen::Vector2d q = frame.toLocal(lons[3], lats[2]);
    BOOST_CHECK_CLOSE(flow->velocity({q.x(), q.y(), 0.0}, 0.0).x(), static_cast<float>(eastward(2, 3)), 1e-4);
    BOOST_CHECK_CLOSE(flow->velocity({q.x(), q.y(), 0.0}, 0.0).y(), static_cast<float>(northward(2, 3)), 1e-4);
}

BOOST_AUTO_TEST_CASE(a_roms_native_grid_is_refused_saying_how_to_regrid)
{
    // ROMS output: u on (ocean_time, s_rho, eta_u, xi_u) with 2-D lon_u/lat_u, s_rho an s-coordinate.
    const fs::path path = scratch() / "roms.nc";
    const auto zero = [](const auto &) { return 0.1; };
    writeFile(
        path,
        {{"ocean_time", 1, {0.0}, {{"units", "seconds since 2024-12-28"}}},
         {"s_rho", 3, {-0.833, -0.5, -0.167}, {{"standard_name", "ocean_s_coordinate_g2"}, {"positive", "up"}}},
         {"eta_u", 4, {}, {}},
         {"xi_u", 4, {}, {}}},
        {{"u", {"ocean_time", "s_rho", "eta_u", "xi_u"}, {{"units", "meter second-1"}}, zero},
         {"v", {"ocean_time", "s_rho", "eta_u", "xi_u"}, {{"units", "meter second-1"}}, zero},
         {"lon_u", {"eta_u", "xi_u"}, {{"units", "degree_east"}}, [](const auto &i) { return 152.0 + 0.1 * i[1]; }},
         {"lat_u", {"eta_u", "xi_u"}, {{"units", "degree_north"}}, [](const auto &i) { return -34.0 + 0.1 * i[0]; }}});
    NetcdfFlowOptions options;
    options.path = path.string();
    for (const std::string &message : {messageOf([&] { loadNetcdfFlow(options, GeoFrame(152.0, -33.9)); }),
                                       messageOf([&] { netcdfFlowCenter(path.string()); })})
    {
        BOOST_TEST_INFO(message);
        BOOST_CHECK(message.find(path.string()) == 0);
        BOOST_CHECK(message.find("ROMS/CROCO native grid") != std::string::npos);
        BOOST_CHECK(message.find("s_rho") != std::string::npos);
        BOOST_CHECK(message.find("regular lon/lat grid") != std::string::npos);
        BOOST_CHECK(message.find('\n') == std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(a_projected_grid_in_km_is_refused)
{
    // A polar-stereographic grid: x, y in km with CF projection standard names and X/Y axes.
    const fs::path path = scratch() / "stereo.nc";
    const auto one = [](const auto &) { return 0.1; };
    writeFile(
        path,
        {{"time", 1, {0.0}, {{"units", "hours since 2024-12-28"}}},
         {"y", 3, {-100.0, 0.0, 100.0}, {{"units", "km"}, {"axis", "Y"}, {"standard_name", "projection_y_coordinate"}}},
         {"x",
          3,
          {-100.0, 0.0, 100.0},
          {{"units", "km"}, {"axis", "X"}, {"standard_name", "projection_x_coordinate"}}}},
        {{"u", {"time", "y", "x"}, {{"units", "m/s"}, {"standard_name", "eastward_sea_water_velocity"}}, one},
         {"v", {"time", "y", "x"}, {{"units", "m/s"}, {"standard_name", "northward_sea_water_velocity"}}, one}});
    NetcdfFlowOptions options;
    options.path = path.string();
    for (const std::string &message : {messageOf([&] { loadNetcdfFlow(options, GeoFrame(0.0, 80.0)); }),
                                       messageOf([&] { netcdfFlowCenter(path.string()); })})
    {
        BOOST_TEST_INFO(message);
        BOOST_CHECK(message.find(path.string()) == 0);
        BOOST_CHECK(message.find("projected") != std::string::npos);
        BOOST_CHECK(message.find("'km'") != std::string::npos);
        BOOST_CHECK(message.find("regrid") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(a_gmt_z_grid_without_units_is_read_as_metres)
{
    // `gmt grdcut` output: z(y, x) elevation, no units attribute on z.
    const fs::path path = scratch() / "gmt.nc";
    const std::vector<double> xs{151.5, 152.0, 152.5}, ys{-34.5, -34.0, -33.5};
    writeFile(path,
              {{"y", ys.size(), ys, {{"units", "degrees_north"}, {"long_name", "latitude"}}},
               {"x", xs.size(), xs, {{"units", "degrees_east"}, {"long_name", "longitude"}}}},
              {{"z", {"y", "x"}, {{"long_name", "elevation"}}, [](const auto &i) { return -1000.0 - 100.0 * i[1]; }}});
    const GeoFrame frame(152.0, -34.0);
    std::vector<std::string> notes;
    const SeabedSpec seabed = loadNetcdfBathymetry(path.string(), frame, {-20e3, -20e3, 0}, {20e3, 20e3, 2000}, &notes);
    BOOST_REQUIRE_EQUAL(notes.size(), 1u);
    BOOST_CHECK(notes[0].find("read as metres") != std::string::npos);
    // The file's depth is linear in longitude (1000 m at 151.5 E, 100 m more per 0.5 deg), so bilinear resampling
    // must give it exactly at every node: metres, not some other unit.
    BOOST_REQUIRE(!seabed.gridDepth.empty());
    for (std::size_t iy = 0; iy < seabed.gridY.size(); ++iy)
        for (std::size_t ix = 0; ix < seabed.gridX.size(); ++ix)
        {
            const double lon = frame.toGeographic(seabed.gridX[ix], seabed.gridY[iy]).x();
            BOOST_CHECK_CLOSE(seabed.gridDepth[iy * seabed.gridX.size() + ix], 1000.0 + 200.0 * (lon - 151.5), 1e-3);
        }
}

BOOST_AUTO_TEST_CASE(a_start_outside_the_file_is_named_outside_the_forecast)
{
    const fs::path file = singleTimeFile("extent", false);
    const fs::path mission = missionOn(file, "outside", "{lon: 151.2, lat: -34.0, z: 50}");
    // Bounds that reach the start, so that only the forecast's coverage is at fault.
    std::string text = slurp(mission);
    text.replace(text.find("[151.65, 152.35]"), 16, "[151.1, 152.35]");
    std::ofstream(mission) << text;
    const Run r = cli("plan '" + mission.string() + "' --validate-only");
    BOOST_CHECK_NE(r.code, 0);
    BOOST_TEST_INFO(r.err);
    BOOST_CHECK(r.err.find("outside the forecast's extent") != std::string::npos);
    BOOST_CHECK(r.err.find("on land") == std::string::npos);
    BOOST_CHECK(r.err.find("start") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(scratch());
}
