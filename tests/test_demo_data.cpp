#define BOOST_TEST_MODULE demo_data
#include <netcdf.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include "ompl_glider/env/Bathymetry.hpp"
#include "ompl_glider/flow/DemoData.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;

namespace
{
    const fs::path committed = fs::path(OMPL_GLIDER_SOURCE_DIR) / "data";
    const std::vector<std::string> names = {"eac_hycom.nc", "eac_cmems.nc", "eac_bathymetry.nc"};

    void ok(int status)
    {
        if (status != NC_NOERR)
            throw std::runtime_error(nc_strerror(status));
    }

    /** Regenerate with the command, once, into a temporary directory. */
    const fs::path &regenerated()
    {
        static const fs::path dir = []
        {
            const fs::path d = fs::temp_directory_path() / ("ompl_glider_demo_" + std::to_string(::getpid()));
            const std::string command = std::string(OMPL_GLIDER_CLI) + " make-demo-data --out " + d.string() + " > " +
                                        (d.string() + ".log") + " 2>&1";
            BOOST_REQUIRE_EQUAL(std::system(command.c_str()), 0);
            return d;
        }();
        return dir;
    }

    std::vector<std::string> attributeList(int nc, int var)
    {
        int n;
        ok(nc_inq_varnatts(nc, var, &n));
        std::vector<std::string> out;
        for (int a = 0; a < n; ++a)
        {
            char name[NC_MAX_NAME + 1];
            ok(nc_inq_attname(nc, var, a, name));
            nc_type type;
            std::size_t len;
            ok(nc_inq_att(nc, var, name, &type, &len));
            std::string value;
            if (type == NC_CHAR)
            {
                value.resize(len);
                ok(nc_get_att_text(nc, var, name, value.data()));
            }
            else
            {
                std::vector<double> numbers(len);
                ok(nc_get_att_double(nc, var, name, numbers.data()));
                for (double x : numbers)
                    value += std::to_string(x) + " ";
            }
            out.push_back(std::string(name) + "=" + value);
        }
        return out;
    }

    /** Same dimensions, variables, attributes and values (floats to 1e-6, as libm may differ by an ulp). */
    void compareFiles(const fs::path &a, const fs::path &b)
    {
        int na, nb;
        ok(nc_open(a.c_str(), NC_NOWRITE, &na));
        ok(nc_open(b.c_str(), NC_NOWRITE, &nb));
        int varsA, varsB;
        ok(nc_inq_nvars(na, &varsA));
        ok(nc_inq_nvars(nb, &varsB));
        BOOST_REQUIRE_EQUAL(varsA, varsB);
        BOOST_CHECK(attributeList(na, NC_GLOBAL) == attributeList(nb, NC_GLOBAL));
        for (int var = 0; var < varsA; ++var)
        {
            char nameA[NC_MAX_NAME + 1], nameB[NC_MAX_NAME + 1];
            nc_type typeA, typeB;
            int dimsA, dimsB;
            int dimIdsA[NC_MAX_VAR_DIMS], dimIdsB[NC_MAX_VAR_DIMS];
            ok(nc_inq_var(na, var, nameA, &typeA, &dimsA, dimIdsA, nullptr));
            ok(nc_inq_var(nb, var, nameB, &typeB, &dimsB, dimIdsB, nullptr));
            BOOST_TEST_INFO(a.filename().string() << " variable " << nameA);
            BOOST_REQUIRE_EQUAL(std::string(nameA), std::string(nameB));
            BOOST_CHECK_EQUAL(typeA, typeB);
            BOOST_REQUIRE_EQUAL(dimsA, dimsB);
            std::size_t total = 1;
            for (int d = 0; d < dimsA; ++d)
            {
                std::size_t la, lb;
                ok(nc_inq_dimlen(na, dimIdsA[d], &la));
                ok(nc_inq_dimlen(nb, dimIdsB[d], &lb));
                BOOST_REQUIRE_EQUAL(la, lb);
                total *= la;
            }
            BOOST_CHECK(attributeList(na, var) == attributeList(nb, var));
            std::vector<double> va(total), vb(total);
            ok(nc_get_var_double(na, var, va.data()));
            ok(nc_get_var_double(nb, var, vb.data()));
            const double tolerance = typeA == NC_FLOAT ? 1e-6 : 0.0;
            std::size_t differing = 0;
            for (std::size_t i = 0; i < total; ++i)
                if (!(std::abs(va[i] - vb[i]) <= tolerance))
                    ++differing;
            BOOST_CHECK_EQUAL(differing, 0u);
        }
        nc_close(na);
        nc_close(nb);
    }

    struct Place
    {
        const char *name;
        double lon, lat;
    };
    // Mission end points of thesis 7.1 (glider) and 7.2 (ASV).
    const std::vector<Place> places = {{"Newcastle", 152.5, -33.23},
                                       {"Sydney (glider)", 152.0, -34.03},
                                       {"Brisbane", 154.0, -27.5},
                                       {"Sydney (ASV)", 151.5, -34.0}};
}  // namespace

BOOST_AUTO_TEST_CASE(committed_files_are_what_the_generator_writes)
{
    std::uintmax_t total = 0;
    for (const auto &name : names)
    {
        BOOST_REQUIRE(fs::exists(committed / name));
        total += fs::file_size(committed / name);
        compareFiles(committed / name, regenerated() / name);
    }
    BOOST_TEST_MESSAGE("bundled data: " << total << " bytes");
    BOOST_CHECK_LT(total, 10u * 1000u * 1000u);
}

BOOST_AUTO_TEST_CASE(hycom_file_reproduces_the_analytic_field)
{
    const GeoFrame frame(152.5, -33.23);
    NetcdfFlowOptions options;
    options.path = (committed / "eac_hycom.nc").string();
    options.departureIso = demo::epochIso();
    const auto flow = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, frame));
    BOOST_REQUIRE(flow);
    BOOST_CHECK_EQUAL(flow->timeWindow().first, 0.0);
    BOOST_CHECK_EQUAL(flow->timeWindow().second, 15 * 86400.0);
    BOOST_CHECK_EQUAL(flow->depths().size(), 7u);
    // Every water node holds the analytic current to the packing precision: half the stored step (the float
    // 0.001f) plus the rounding of the node's value to the float GriddedFlow keeps (docs/flows.md).
    const double halfStep = 0.5 * static_cast<double>(0.001f);
    std::size_t water = 0, land = 0;
    double worst = -1.0;
    for (std::size_t it = 0; it < flow->times().size(); it += 5)
        for (std::size_t iz = 0; iz < flow->depths().size(); ++iz)
            for (std::size_t iy = 0; iy < flow->ys().size(); iy += 3)
                for (std::size_t ix = 0; ix < flow->xs().size(); ix += 2)
                {
                    if (flow->nodeIsLand(iz, iy, ix))
                    {
                        ++land;
                        continue;
                    }
                    ++water;
                    const Eigen::Vector2d c =
                        demo::current(flow->xs()[ix], flow->ys()[iy], flow->depths()[iz], flow->times()[it] / 86400.0);
                    const Eigen::Vector2d error = (flow->nodeVelocity(it, iz, iy, ix).head<2>() - c).cwiseAbs();
                    for (int k = 0; k < 2; ++k)
                        worst = std::max(worst, error[k] - halfStep - std::abs(c[k]) * std::ldexp(1.0, -24));
                }
    BOOST_CHECK_LE(worst, 0.0);
    BOOST_CHECK_GT(water, 1000u);
    BOOST_CHECK_GT(land, 1000u);
}

BOOST_AUTO_TEST_CASE(a_pilot_would_recognise_the_eac)
{
    const GeoFrame frame(152.5, -33.23);
    NetcdfFlowOptions options;
    options.path = (committed / "eac_hycom.nc").string();
    const auto flow = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, frame));
    BOOST_REQUIRE(flow);
    // The surface jet north of the separation: southward, 1-1.5 m/s at its core.
    double peak = 0.0, peakV = 0.0, peakDeep = 0.0;
    bool coastLand = false;
    for (std::size_t iy = 0; iy < flow->ys().size(); ++iy)
        for (std::size_t ix = 0; ix < flow->xs().size(); ++ix)
        {
            coastLand |= flow->nodeIsLand(0, iy, ix);
            if (flow->ys()[iy] < -32.0 || flow->nodeIsLand(0, iy, ix))
                continue;
            const Eigen::Vector3d v = flow->nodeVelocity(0, 0, iy, ix);
            if (v.norm() > peak)
            {
                peak = v.norm();
                peakV = v.y();
            }
            if (!flow->nodeIsLand(6, iy, ix))
                peakDeep = std::max(peakDeep, flow->nodeVelocity(0, 6, iy, ix).norm());
        }
    BOOST_TEST_MESSAGE("surface jet peak " << peak << " m/s (v " << peakV << "), at 990 m " << peakDeep);
    BOOST_CHECK_GE(peak, 1.0);
    BOOST_CHECK_LE(peak, 1.5);
    BOOST_CHECK_LT(peakV, -0.8);
    BOOST_CHECK_LT(peakDeep, 0.3 * peak);
    BOOST_CHECK(coastLand);
    BOOST_CHECK_GE(flow->maxSpeed(), peak);
    // The warm-core eddy drifts: a plan made on day 0 meets different currents on day 14 off Sydney.
    const Eigen::Vector2d q = frame.toLocal(152.4, -34.5);
    const Eigen::Vector3d p(q.x(), q.y(), 0.0);
    const double change = (flow->velocity(p, 14 * 86400.0) - flow->velocity(p, 0.0)).norm();
    BOOST_TEST_MESSAGE("current change off Sydney over 14 days " << change << " m/s");
    BOOST_CHECK_GT(change, 0.2);
    // The mission end points are water at the surface (and at 100 m for the glider missions).
    for (const Place &place : places)
    {
        const Eigen::Vector2d e = frame.toLocal(place.lon, place.lat);
        BOOST_TEST_INFO(place.name);
        BOOST_CHECK(!flow->isLand({e.x(), e.y(), 0.0}));
        if (std::string(place.name) != "Sydney (ASV)")
            BOOST_CHECK(!flow->isLand({e.x(), e.y(), 100.0}));
    }
}

BOOST_AUTO_TEST_CASE(the_forecast_evolves_like_the_eac)
{
    const GeoFrame frame(152.5, -33.23);
    NetcdfFlowOptions options;
    options.path = (committed / "eac_hycom.nc").string();
    const auto flow = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, frame));
    BOOST_REQUIRE(flow);
    const auto &xs = flow->xs(), &ys = flow->ys();
    const std::size_t days = flow->times().size(), deepest = flow->depths().size() - 1;
    // The warm-core eddy's centre is where its counter-clockwise vorticity (dv/dx - du/dy > 0) peaks; at 990 m the
    // jet has faded (e-folding 350 m against the eddy's 700 m), so the eddy stands alone there.
    auto warmCentre = [&](std::size_t it)
    {
        double best = -1.0;
        Eigen::Vector2d at(0.0, 0.0);
        for (std::size_t iy = 1; iy + 1 < ys.size(); ++iy)
            for (std::size_t ix = 1; ix + 1 < xs.size(); ++ix)
            {
                if (ys[iy] > -33.0 || ys[iy] < -35.5 || flow->nodeIsLand(deepest, iy, ix) ||
                    flow->nodeIsLand(deepest, iy, ix - 1) || flow->nodeIsLand(deepest, iy, ix + 1) ||
                    flow->nodeIsLand(deepest, iy - 1, ix) || flow->nodeIsLand(deepest, iy + 1, ix))
                    continue;
                const Eigen::Vector2d east = frame.toLocal(xs[ix + 1], ys[iy]) - frame.toLocal(xs[ix - 1], ys[iy]);
                const Eigen::Vector2d north = frame.toLocal(xs[ix], ys[iy + 1]) - frame.toLocal(xs[ix], ys[iy - 1]);
                const double zeta = (flow->nodeVelocity(it, deepest, iy, ix + 1).y() -
                                     flow->nodeVelocity(it, deepest, iy, ix - 1).y()) /
                                        east.norm() -
                                    (flow->nodeVelocity(it, deepest, iy + 1, ix).x() -
                                     flow->nodeVelocity(it, deepest, iy - 1, ix).x()) /
                                        north.norm();
                if (zeta > best)
                {
                    best = zeta;
                    at = frame.toLocal(xs[ix], ys[iy]);
                }
            }
        return at;
    };
    const Eigen::Vector2d drift = warmCentre(days - 1) - warmCentre(0);
    const double kmPerDay = drift.norm() / 1000.0 / (flow->times().back() / 86400.0);
    BOOST_TEST_MESSAGE("warm eddy drift (" << drift.x() / 1000 << ", " << drift.y() / 1000 << ") km, " << kmPerDay
                                           << " km/day");
    BOOST_CHECK_LT(drift.x(), -10e3);  // west
    BOOST_CHECK_LT(drift.y(), -10e3);  // and south
    BOOST_CHECK_GE(kmPerDay, 2.0);
    BOOST_CHECK_LE(kmPerDay, 10.0);
    // The attached jet off northern NSW (29.5S): its core (the fastest southward surface node along the row)
    // meanders offshore and back, and its peak strengthens and weakens over the 15 days.
    std::size_t row = 0;
    for (std::size_t iy = 0; iy < ys.size(); ++iy)
        if (std::abs(ys[iy] + 29.5) < std::abs(ys[row] + 29.5))
            row = iy;
    double coreMin = 1e9, coreMax = -1e9, peakMin = 1e9, peakMax = 0.0, surfaceMax = 0.0;
    for (std::size_t it = 0; it < days; ++it)
    {
        double peak = 0.0, core = 0.0;
        for (std::size_t ix = 0; ix < xs.size(); ++ix)
            if (!flow->nodeIsLand(0, row, ix) && -flow->nodeVelocity(it, 0, row, ix).y() > peak)
            {
                peak = -flow->nodeVelocity(it, 0, row, ix).y();
                core = frame.toLocal(xs[ix], ys[row]).x();
            }
        coreMin = std::min(coreMin, core);
        coreMax = std::max(coreMax, core);
        peakMin = std::min(peakMin, peak);
        peakMax = std::max(peakMax, peak);
        for (std::size_t iy = 0; iy < ys.size(); ++iy)
            for (std::size_t ix = 0; ix < xs.size(); ++ix)
                if (!flow->nodeIsLand(0, iy, ix))
                    surfaceMax = std::max(surfaceMax, flow->nodeVelocity(it, 0, iy, ix).norm());
    }
    BOOST_TEST_MESSAGE("jet core at 29.5S moves over " << (coreMax - coreMin) / 1000 << " km; its peak ranges "
                                                       << peakMin << "-" << peakMax << " m/s; surface maximum "
                                                       << surfaceMax << " m/s");
    BOOST_CHECK_GE(coreMax - coreMin, 15e3);
    BOOST_CHECK_GE(peakMax / peakMin, 1.3);
    BOOST_CHECK_GE(surfaceMax, 1.5);
    BOOST_CHECK_LE(surfaceMax, 2.0);
}

BOOST_AUTO_TEST_CASE(cmems_variant_agrees_with_hycom)
{
    const GeoFrame frame(152.5, -33.23);
    NetcdfFlowOptions options;
    // CMEMS daily means are stamped at noon, so depart then (day 0.5 of the data set).
    options.departureIso = "2024-01-01T12:00:00Z";
    options.path = (committed / "eac_cmems.nc").string();
    const auto cmems = loadNetcdfFlow(options, frame);
    options.path = (committed / "eac_hycom.nc").string();
    const auto hycom = loadNetcdfFlow(options, frame);
    // Away from the coast both sample the same analytic field; they differ by interpolation only.
    for (const Place &place : {places[0], places[1]})
    {
        const Eigen::Vector2d e = frame.toLocal(place.lon, place.lat);
        for (double day : {1.0, 7.0, 12.0})
        {
            const Eigen::Vector3d a = cmems->velocity({e.x(), e.y(), 0.0}, (day - 0.5) * 86400.0);
            const Eigen::Vector3d b = hycom->velocity({e.x(), e.y(), 0.0}, (day - 0.5) * 86400.0);
            const Eigen::Vector2d c = demo::current(place.lon, place.lat, 0.0, day);
            BOOST_TEST_INFO(place.name << " day " << day);
            BOOST_CHECK_LT((b.head<2>() - c).norm(), 0.05);
            BOOST_CHECK_LT((a.head<2>() - c).norm(), 0.1);
        }
    }
}

BOOST_AUTO_TEST_CASE(bathymetry_has_shelf_slope_and_coast)
{
    const GeoFrame frame(152.5, -33.23);
    // A box from the coast near Newcastle out to the glider mission.
    const Eigen::Vector2d coast = frame.toLocal(151.3, -33.8), sea = frame.toLocal(152.8, -33.0);
    const SeabedSpec s = loadNetcdfBathymetry((committed / "eac_bathymetry.nc").string(), frame,
                                              {coast.x(), coast.y(), 0}, {sea.x(), sea.y(), 1000});
    double deepest = 0.0;
    std::size_t landCount = 0, shelfCount = 0;
    for (double d : s.gridDepth)
    {
        deepest = std::max(deepest, d);
        landCount += d <= 0.0;
        shelfCount += d > 0.0 && d < 200.0;
    }
    BOOST_TEST_MESSAGE("deepest " << deepest << " m, land nodes " << landCount << ", shelf nodes " << shelfCount);
    BOOST_CHECK_GT(deepest, 3000.0);
    BOOST_CHECK_GT(landCount, 0u);
    BOOST_CHECK_GT(shelfCount, 0u);
    // The glider end points are over deep water.
    for (const Place &place : {places[0], places[1]})
        BOOST_CHECK_LT(demo::elevation(place.lon, place.lat), -1000.0);
    BOOST_CHECK_LT(demo::elevation(151.5, -34.0), 0.0);
    BOOST_CHECK_GT(demo::elevation(151.2, -33.0), 0.0);  // inland of Newcastle
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(regenerated());
    fs::remove(regenerated().string() + ".log");
}
