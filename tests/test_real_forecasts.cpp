// Real third-party forecast files, bundled unchanged in data/real/ (data/README.md): each is loaded (or refused with
// the message a user needs), values are checked against the file's own, read here with the NetCDF C library, and
// missions are planned on the ones that can carry them: an ASV on the HF-radar surface field, a glider on the
// one-field HYCOM forecast (issue 14: TrimFMT with the scenario's params and with none, consistent plans; issue 17: a
// one-field file plans with no beyond_forecast key and the summary says it is steady). The glider missions in the
// HYCOM file's weak currents are in test_real_weak_currents.cpp.
#define BOOST_TEST_MODULE test_real_forecasts
#include <netcdf.h>
#include <boost/test/unit_test.hpp>
#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include "RealMissionSupport.hpp"
#include "ReliabilityTestSupport.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/io/ResultJson.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;

namespace
{
    const fs::path source(OMPL_GLIDER_SOURCE_DIR);
    const fs::path hfRadar = source / "data/real/hfr_rtv_midatl_6km_oi_maracoos_2022_02_21_1200.nc";
    const fs::path croco = source / "data/real/CROCO_idealized.nc";
    const fs::path hycom = source / "data/real/hycom_glby_930_2019030712_t003_uv3z.nc";
    const fs::path cmems = source / "data/real/cmems_glo_phy-cur_anfc_P1D-m_2025-01-01_north_sea.nc";
    const fs::path glorys = source / "data/real/GLORYS_NA_20120101.nc";

    void ok(int status)
    {
        BOOST_REQUIRE_MESSAGE(status == NC_NOERR, nc_strerror(status));
    }

    fs::path scratch()
    {
        static const fs::path dir = reliability::scratch("real_forecasts");
        return dir;
    }

    /** The file's own 1-D coordinate, read directly. */
    std::vector<double> coordinate(int nc, const char *name)
    {
        int var, dim;
        std::size_t n;
        ok(nc_inq_varid(nc, name, &var));
        ok(nc_inq_dimid(nc, name, &dim));
        ok(nc_inq_dimlen(nc, dim, &n));
        std::vector<double> values(n);
        ok(nc_get_var_double(nc, var, values.data()));
        return values;
    }

    /** \brief Names of a file's velocity components and coordinates. */
    struct FieldNames
    {
        /** \brief Eastward and northward components, latitude, longitude and depth coordinates. */
        const char *u, *v, *lat, *lon, *depth;
    };

    /** A one-time file of packed shorts (time, depth, lat, lon), loaded as it is: the loader must give a steady field
        whose value at every \a strides-th node (depth, lat, lon) is the file's packed value times its scale, at any
        time, and land where the file has fill (below the seabed). Returns the counts of water and land nodes. */
    std::pair<std::size_t, std::size_t> checkPackedSteadyField(const fs::path &path, const GeoFrame &frame,
                                                               const FieldNames &names,
                                                               const std::array<std::size_t, 3> &strides)
    {
        NetcdfFlowOptions options;
        options.path = path.string();
        const auto flow = loadNetcdfFlow(options, frame);
        BOOST_CHECK(!flow->isTimeVarying());
        int nc;
        ok(nc_open(path.c_str(), NC_NOWRITE, &nc));
        const auto lats = coordinate(nc, names.lat), lons = coordinate(nc, names.lon),
                   depths = coordinate(nc, names.depth);
        int u, v;
        ok(nc_inq_varid(nc, names.u, &u));
        ok(nc_inq_varid(nc, names.v, &v));
        double scale, offset;
        short fill;
        ok(nc_get_att_double(nc, u, "scale_factor", &scale));
        ok(nc_get_att_double(nc, u, "add_offset", &offset));
        ok(nc_get_att_short(nc, u, "_FillValue", &fill));
        std::size_t water = 0, land = 0;
        for (std::size_t iz = 0; iz < depths.size(); iz += strides[0])
            for (std::size_t iy = 0; iy < lats.size(); iy += strides[1])
                for (std::size_t ix = 0; ix < lons.size(); ix += strides[2])
                {
                    const std::size_t index[4] = {0, iz, iy, ix};
                    short rawU, rawV;
                    ok(nc_get_var1_short(nc, u, index, &rawU));
                    ok(nc_get_var1_short(nc, v, index, &rawV));
                    const Eigen::Vector2d q = frame.toLocal(lons[ix], lats[iy]);
                    const Eigen::Vector3d p(q.x(), q.y(), depths[iz]);
                    BOOST_TEST_CONTEXT(path.filename()
                                       << " lon " << lons[ix] << " lat " << lats[iy] << " depth " << depths[iz])
                    {
                        const bool missing = rawU == fill || rawV == fill;
                        BOOST_CHECK_EQUAL(flow->isLand(p), missing);
                        if (missing)
                        {
                            ++land;
                            continue;
                        }
                        ++water;
                        BOOST_CHECK_SMALL(flow->velocity(p, 0.0).x() - (rawU * scale + offset), 1e-5);
                        BOOST_CHECK_SMALL(flow->velocity(p, 86400.0).y() - (rawV * scale + offset), 1e-5);
                    }
                }
        ok(nc_close(nc));
        return {water, land};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(hf_radar_totals_load_by_standard_name_with_the_files_values)
{
    // The file as it is: no `variables` override, default beyond_forecast.
    const GeoFrame frame(-73.0, 39.5);
    NetcdfFlowOptions options;
    options.path = hfRadar.string();
    const auto flow = loadNetcdfFlow(options, frame);
    BOOST_CHECK(!flow->isTimeVarying());  // one hourly field: steady

    int nc;
    ok(nc_open(hfRadar.c_str(), NC_NOWRITE, &nc));
    const auto lats = coordinate(nc, "lat"), lons = coordinate(nc, "lon");
    int u, v;
    ok(nc_inq_varid(nc, "u", &u));
    ok(nc_inq_varid(nc, "v", &v));
    float scale, fill;
    ok(nc_get_att_float(nc, u, "scale_factor", &scale));
    ok(nc_get_att_float(nc, u, "_FillValue", &fill));
    // Every node of a block off New Jersey with data: the loader gives the file's scaled value, land where fill.
    std::size_t water = 0;
    for (std::size_t iy = 0; iy < lats.size(); iy += 7)
        for (std::size_t ix = 0; ix < lons.size(); ix += 7)
        {
            if (std::abs(lats[iy] - 39.5) > 1.5 || std::abs(lons[ix] + 73.0) > 1.5)
                continue;
            const std::size_t index[4] = {0, 0, iy, ix};
            float rawU, rawV;
            ok(nc_get_var1_float(nc, u, index, &rawU));
            ok(nc_get_var1_float(nc, v, index, &rawV));
            const Eigen::Vector2d q = frame.toLocal(lons[ix], lats[iy]);
            const Eigen::Vector3d p(q.x(), q.y(), 0.0);
            BOOST_TEST_CONTEXT("lon " << lons[ix] << " lat " << lats[iy])
            {
                const bool missing = rawU == fill || rawV == fill;
                BOOST_CHECK_EQUAL(flow->isLand(p), missing);
                if (missing)
                    continue;
                ++water;
                BOOST_CHECK_SMALL(flow->velocity(p, 0.0).x() - rawU * scale, 1e-5);
                BOOST_CHECK_SMALL(flow->velocity(p, 3600.0).y() - rawV * scale, 1e-5);
            }
        }
    ok(nc_close(nc));
    BOOST_CHECK_GT(water, 10u);
}

BOOST_AUTO_TEST_CASE(an_asv_plans_on_the_hf_radar_field_and_a_glider_is_told_it_is_surface_only)
{
    const fs::path out = scratch() / "asv";
    const auto run = reliability::runCli(
        {"plan", (source / "scenarios/real_hfradar_maracoos_asv.yaml").string(), "--out", out.string(), "--no-plots"},
        scratch());
    BOOST_REQUIRE_MESSAGE(run.exitCode == 0, run.err);
    BOOST_CHECK(nlohmann::json::parse(reliability::readFile(out / "result.json")).value("solved", false));

    // A glider at 10 m: the file has surface currents only.
    const std::string glider = "vehicle: {preset: slocum_g2_200m}\nflow: {type: netcdf, path: '" + hfRadar.string() +
                               "'}\norigin: {lon: -73.0, lat: 39.5}\n"
                               "bounds: {lon: [-73.3, -72.7], lat: [39.3, 39.7], z: [10, 150]}\n"
                               "start: {lon: -73.2, lat: 39.4, z: 10}\ngoal: {lon: -72.8, lat: 39.6, z: 10}\n";
    try
    {
        loadScenarioFromString(glider, "glider.yaml", "");
        BOOST_ERROR("a glider at depth loaded on a surface-only field");
    }
    catch (const InputError &e)
    {
        const std::string what = e.what();
        BOOST_TEST_INFO(what);
        BOOST_CHECK(what.find("outside the forecast's extent") != std::string::npos);
        BOOST_CHECK(what.find("z not in [0, 0] m") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(a_croco_history_file_is_refused_saying_how_to_regrid)
{
    NetcdfFlowOptions options;
    options.path = croco.string();
    for (int pass = 0; pass < 2; ++pass)
        try
        {
            if (pass == 0)
                loadNetcdfFlow(options, GeoFrame(0.0, 0.0));
            else
                netcdfFlowCenter(croco.string());
            BOOST_ERROR("the CROCO file loaded");
        }
        catch (const InputError &e)
        {
            const std::string what = e.what();
            BOOST_TEST_INFO(what);
            BOOST_CHECK(what.find("ROMS/CROCO native grid") != std::string::npos);
            BOOST_CHECK(what.find("s_rho") != std::string::npos);
            BOOST_CHECK(what.find("z levels on a regular lon/lat grid") != std::string::npos);
        }
}

BOOST_AUTO_TEST_CASE(a_one_field_hycom_forecast_loads_with_the_files_values_and_its_seabed_as_land)
{
    // The file as it is: found by HYCOM's names, one field (steady) with the default beyond_forecast. Nodes through
    // the whole water column, from the shelf off Cape Hatteras to the Gulf Stream and the 3 km deep slope.
    const auto [water, land] =
        checkPackedSteadyField(hycom, GeoFrame(-75.0, 35.0), {"water_u", "water_v", "lat", "lon", "depth"}, {3, 4, 3});
    BOOST_CHECK_GT(water, 300u);
    BOOST_CHECK_GT(land, 100u);
}

BOOST_AUTO_TEST_CASE(a_glorys_reanalysis_field_loads_with_the_files_values_and_its_seabed_as_land)
{
    // The CMEMS names and standard names, packed shorts, one daily mean (steady): every node of the five levels
    // (6 m to 3868 m) from the Rockall Trough to the Faroe-Shetland Channel.
    const auto [water, land] =
        checkPackedSteadyField(glorys, GeoFrame(-7.5, 60.0), {"uo", "vo", "latitude", "longitude", "depth"}, {1, 1, 1});
    BOOST_CHECK_GT(water, 700u);
    BOOST_CHECK_GT(land, 200u);
}

BOOST_AUTO_TEST_CASE(a_glider_plans_on_the_one_field_hycom_file_with_no_beyond_forecast_key)
{
    // The pilot's run: the CLI on the scenario as shipped, which sets no beyond_forecast.
    const fs::path file = source / "scenarios/real_hycom_hatteras_glider.yaml";
    BOOST_REQUIRE(reliability::readFile(file).find("beyond_forecast:") == std::string::npos);
    const fs::path out = scratch() / "hycom_glider";
    const auto run = reliability::runCli({"plan", file.string(), "--out", out.string(), "--no-plots"}, scratch());
    BOOST_REQUIRE_MESSAGE(run.exitCode == 0, run.out << run.err);
    const std::string summary = reliability::readFile(out / "summary.txt");
    BOOST_TEST_INFO(summary);
    BOOST_CHECK(summary.find("netcdf (steady)") != std::string::npos);
    BOOST_CHECK(summary.find("single forecast time") != std::string::npos);

    // What it wrote is a plan that reaches the goal and passes the consistency check.
    const nlohmann::json doc = nlohmann::json::parse(reliability::readFile(out / "result.json"));
    BOOST_REQUIRE(doc.value("solved", false));
    const PlanCheckReport check = checkScenarioPlan(planFromJson(doc), loadScenario(file.string()));
    BOOST_TEST(check.ok(), check.summary());
}

BOOST_AUTO_TEST_CASE(trim_fmt_plans_both_hycom_missions_with_their_params_and_with_none)
{
    // The scenario's params (two batches) end the run after its first refinement; with none, the planner derives
    // its settings and runs to the limit, which leaves its first batch (5-8 s on a loaded two-core machine) room.
    for (const char *file : {"real_hycom_hatteras_glider.yaml", "real_hycom_hatteras_east_glider.yaml"})
    {
        for (unsigned long seed = 2; seed <= 3; ++seed)
            realMission::requireSolvedMission(file, true, seed, 60.0);
        for (unsigned long seed = 1; seed <= 2; ++seed)
            realMission::requireSolvedMission(file, false, seed, 20.0);
    }
}

BOOST_AUTO_TEST_CASE(a_copernicus_marine_download_loads_with_its_string_attributes_and_the_files_values)
{
    // The file as the Copernicus Marine web form wrote it: netCDF-4 string attributes, NaN fill, two daily means; no
    // `variables` override, the default departure (the first time).
    const GeoFrame frame(3.0, 53.0);
    NetcdfFlowOptions options;
    options.path = cmems.string();
    const auto flow = loadNetcdfFlow(options, frame);
    BOOST_CHECK(flow->isTimeVarying());

    int nc;
    ok(nc_open(cmems.c_str(), NC_NOWRITE, &nc));
    const auto lats = coordinate(nc, "latitude"), lons = coordinate(nc, "longitude"), depths = coordinate(nc, "depth"),
               times = coordinate(nc, "time");
    BOOST_REQUIRE_EQUAL(times.size(), 2u);
    int u, v;
    ok(nc_inq_varid(nc, "uo", &u));
    ok(nc_inq_varid(nc, "vo", &v));
    // Nodes across the southern North Sea, the Dover Strait and the Dutch and German coasts, at both depths and both
    // days (seconds since 1970 in the file, scenario time from the first): the loader gives the file's value, and
    // land where it has NaN.
    std::size_t water = 0, land = 0;
    for (std::size_t it = 0; it < times.size(); ++it)
        for (std::size_t iz = 0; iz < depths.size(); ++iz)
            for (std::size_t iy = 0; iy < lats.size(); iy += 5)
                for (std::size_t ix = 0; ix < lons.size(); ix += 7)
                {
                    const std::size_t index[4] = {it, iz, iy, ix};
                    float rawU, rawV;
                    ok(nc_get_var1_float(nc, u, index, &rawU));
                    ok(nc_get_var1_float(nc, v, index, &rawV));
                    const Eigen::Vector2d q = frame.toLocal(lons[ix], lats[iy]);
                    const Eigen::Vector3d p(q.x(), q.y(), depths[iz]);
                    BOOST_TEST_CONTEXT("day " << it << " lon " << lons[ix] << " lat " << lats[iy] << " depth "
                                              << depths[iz])
                    {
                        const bool missing = std::isnan(rawU) || std::isnan(rawV);
                        BOOST_CHECK_EQUAL(flow->isLand(p), missing);
                        if (missing)
                        {
                            ++land;
                            continue;
                        }
                        ++water;
                        const Eigen::Vector3d got = flow->velocity(p, times[it] - times[0]);
                        BOOST_CHECK_SMALL(got.x() - rawU, 1e-6);
                        BOOST_CHECK_SMALL(got.y() - rawV, 1e-6);
                    }
                }
    ok(nc_close(nc));
    BOOST_CHECK_GT(water, 300u);
    BOOST_CHECK_GT(land, 300u);
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(scratch());
}
