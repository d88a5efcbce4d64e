// Forecast ensembles (flow.ensemble, docs/scenario.md), written small by this test: a file with a member dimension
// (CF realization, and the names other products use) and a list of member files load to the same members; the mean
// is the members' average; members on another grid or at other times, a one-member file and bad ensemble options
// are refused with one line naming the file or the key.
#define BOOST_TEST_MODULE test_ensemble_files
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <sstream>
#include <tuple>
#include "NetcdfTestFiles.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;
using namespace nctest;

namespace
{
    fs::path scratch()
    {
        static const fs::path dir = freshDirectory("ensemble");
        return dir;
    }

    constexpr std::size_t members = 4;
    const std::vector<double> lons{151.6, 151.8, 152.0, 152.2, 152.4}, lats{-34.2, -34.0, -33.8, -33.6},
        depths{0.0, 200.0, 400.0, 700.0}, hours{0.0, 6.0, 12.0};

    /** Member k's current at a node: multiples of 2^-8 m/s, so that the mean of the 4 members is exact in float
        and its interpolation is the members' average to rounding. NaN (fill) at one deep corner node of member 2,
        to make the mean land there. */
    double component(int axis, std::size_t k, std::size_t it, std::size_t iz, std::size_t iy, std::size_t ix)
    {
        if (k == 2 && iz == 3 && iy == 0 && ix == 0)
            return std::nan("");
        const double node = static_cast<double>(ix + 2 * iy + 3 * iz + 5 * it + 7 * k * k);
        return axis == 0 ? -0.25 + 0.0625 * static_cast<double>(k) + node / 256.0
                         : -0.5 + 0.03125 * static_cast<double>(k) - node / 512.0;
    }

    /** How a test file differs from the members' common grid. */
    struct Variation
    {
        std::vector<double> lons = ::lons, hours = ::hours;
    };

    /** A HYCOM-layout file (water_u, water_v; time, depth, lat, lon) of one member, or of \a count members along a
        leading dimension \a memberDim (with a CF realization coordinate unless \a coordinate is false), or, with
        \a cmems, the CMEMS layout (uo, vo; latitude, longitude) with the member dimension second. */
    fs::path ensembleFile(const std::string &name, std::size_t first, std::size_t count, const std::string &memberDim,
                          bool coordinate = true, bool cmems = false, const Variation &variation = Variation())
    {
        const std::string lat = cmems ? "latitude" : "lat", lon = cmems ? "longitude" : "lon";
        std::vector<Dim> dims{
            {"time", variation.hours.size(), variation.hours, {{"units", "hours since 2024-12-28 00:00:00"}}},
            {"depth", depths.size(), depths, {{"units", "m"}, {"positive", "down"}}},
            {lat, lats.size(), lats, {{"units", "degrees_north"}}},
            {lon, variation.lons.size(), variation.lons, {{"units", "degrees_east"}}}};
        std::vector<std::string> order{"time", "depth", lat, lon};
        const bool ensemble = !memberDim.empty();
        if (ensemble)
        {
            std::vector<double> index;
            if (coordinate)
                for (std::size_t k = 0; k < count; ++k)
                    index.push_back(static_cast<double>(k));
            dims.push_back({memberDim, count, index, {{"standard_name", "realization"}}});
            order.insert(order.begin() + (cmems ? 1 : 0), memberDim);
        }
        const std::size_t memberAt = cmems ? 1 : 0;
        auto value = [=](int axis)
        {
            return [=](const std::vector<std::size_t> &i)
            {
                // Indices in `order`: the member's (if any) and then time, depth, lat, lon.
                std::vector<std::size_t> rest = i;
                std::size_t k = first;
                if (ensemble)
                {
                    k += i[memberAt];
                    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(memberAt));
                }
                return component(axis, k, rest[0], rest[1], rest[2], rest[3]);
            };
        };
        const fs::path path = scratch() / (name + ".nc");
        Attributes u{{"units", "m/s"}}, v{{"units", "m/s"}};
        if (cmems)
        {
            u["standard_name"] = "eastward_sea_water_velocity";
            v["standard_name"] = "northward_sea_water_velocity";
        }
        writeFile(path, dims,
                  {{cmems ? "uo" : "water_u", order, u, value(0)}, {cmems ? "vo" : "water_v", order, v, value(1)}});
        return path;
    }

    /** The member files m0.nc .. m3.nc (written once), as a YAML list. */
    const std::string &memberList()
    {
        static const std::string list = []
        {
            std::string l;
            for (std::size_t k = 0; k < members; ++k)
                l += (k ? ", " : "[") + ensembleFile("m" + std::to_string(k), k, 1, "").filename().string();
            return l + "]";
        }();
        return list;
    }

    /** A glider scenario in the files' domain whose flow block is \a flow; \a extra is appended. */
    std::string scenarioText(const std::string &flow, const std::string &extra = "")
    {
        std::ostringstream y;
        y << "name: ensemble\nvehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
          << "flow: " << flow << "\n"
          << "departure_time: 2024-12-28T00:00:00Z\n"
          << "origin: {lon: 152.0, lat: -33.9}\n"
          << "bounds: {lon: [151.65, 152.35], lat: [-34.15, -33.65], z: [50, 650]}\n"
          << "start: {lon: 152.15, lat: -33.75, z: 50}\ngoal: {lon: 152.0, lat: -33.95, z: 50, tolerance_m: 2000}\n"
          << extra;
        return y.str();
    }

    /** The scenario of scenarioText(flow, extra), with the member files written. */
    Scenario load(const std::string &flow, const std::string &extra = "")
    {
        memberList();
        return loadScenarioFromString(scenarioText(flow, extra), "ensemble.yaml", scratch().string());
    }

    std::string messageOf(const std::string &flow, const std::string &extra = "")
    {
        try
        {
            load(flow, extra);
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        BOOST_ERROR("no InputError");
        return "";
    }

    /** The message is one line, begins at the scenario's key and names every fragment. */
    void checkRefusal(const std::string &message, const std::string &key, const std::vector<std::string> &fragments)
    {
        BOOST_TEST_INFO(message);
        BOOST_CHECK(message.find('\n') == std::string::npos);
        BOOST_CHECK_EQUAL(message.rfind("ensemble.yaml:", 0), 0u);
        BOOST_CHECK(message.find("key '" + key + "'") != std::string::npos);
        for (const std::string &fragment : fragments)
        {
            BOOST_TEST_INFO(fragment);
            BOOST_CHECK(message.find(fragment) != std::string::npos);
        }
    }

    void checkSameMembers(const ForecastEnsemble &a, const ForecastEnsemble &b)
    {
        BOOST_REQUIRE_EQUAL(a.members.size(), b.members.size());
        for (std::size_t k = 0; k < a.members.size(); ++k)
        {
            const auto &ga = dynamic_cast<const GriddedFlow &>(*a.members[k]);
            const auto &gb = dynamic_cast<const GriddedFlow &>(*b.members[k]);
            BOOST_TEST_INFO("member " << k);
            BOOST_CHECK(ga.xs() == gb.xs() && ga.ys() == gb.ys() && ga.depths() == gb.depths() &&
                        ga.times() == gb.times());
            for (std::size_t it = 0; it < hours.size(); ++it)
                for (std::size_t iz = 0; iz < depths.size(); ++iz)
                    for (std::size_t iy = 0; iy < lats.size(); ++iy)
                        for (std::size_t ix = 0; ix < lons.size(); ++ix)
                        {
                            BOOST_REQUIRE_EQUAL(ga.nodeIsLand(iz, iy, ix), gb.nodeIsLand(iz, iy, ix));
                            if (ga.nodeIsLand(iz, iy, ix))
                                continue;
                            BOOST_REQUIRE(ga.nodeVelocity(it, iz, iy, ix) == gb.nodeVelocity(it, iz, iy, ix));
                            BOOST_REQUIRE_EQUAL(ga.nodeVelocity(it, iz, iy, ix).x(),
                                                static_cast<float>(component(0, k, it, iz, iy, ix)));
                        }
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_realization_file_and_a_member_list_load_to_the_same_members)
{
    const std::string file = ensembleFile("realization", 0, members, "realization").filename().string();
    const Scenario one = load("{type: netcdf, path: m0.nc, ensemble: " + file + "}"),
                   list = load("{type: netcdf, path: m0.nc, ensemble: " + memberList() + "}");
    BOOST_REQUIRE(one.ensemble && list.ensemble);
    checkSameMembers(*one.ensemble, *list.ensemble);
    BOOST_CHECK_EQUAL(one.ensemble->sources[3], (scratch() / file).string() + "[realization=3]");
    BOOST_CHECK_EQUAL(list.ensemble->sources[3], (scratch() / "m3.nc").string());
    // The flow is its own file, not the ensemble's mean.
    BOOST_CHECK(one.flow != one.ensemble->mean);

    // The member dimension under the other names real products give it, with or without a coordinate, in the
    // CMEMS layout and second among the dimensions (as xarray writes a stacked ensemble) too.
    for (const auto &[dim, coordinate, cmems] :
         {std::make_tuple("member", false, false), std::make_tuple("ensemble", true, true),
          std::make_tuple("number", false, true)})
    {
        BOOST_TEST_CONTEXT(dim << (coordinate ? " with" : " without") << " a coordinate, "
                               << (cmems ? "CMEMS" : "HYCOM") << " layout")
        {
            const std::string name = std::string(dim) + (cmems ? "_cmems" : "");
            ensembleFile(name, 0, members, dim, coordinate, cmems);
            const Scenario other = load("{type: netcdf, path: m0.nc, ensemble: " + name + ".nc}");
            BOOST_REQUIRE(other.ensemble);
            checkSameMembers(*one.ensemble, *other.ensemble);
            BOOST_CHECK_EQUAL(other.ensemble->sources[1], (scratch() / (name + ".nc")).string() + "[" + dim + "=1]");
        }
    }

    // With no path, the ensemble's first file sets the clock and the frame, and the flow is the mean.
    const Scenario meanOnly = load("{type: netcdf, ensemble: " + file + "}");
    BOOST_REQUIRE(meanOnly.ensemble);
    BOOST_CHECK(meanOnly.flow == meanOnly.ensemble->mean);

    // A forecast issued during the mission carries its ensemble, held past its last time as the forecast is.
    const Scenario issued =
        load("{type: netcdf, path: m0.nc, forecasts: [{path: m1.nc, issued: '2024-12-28T06:00:00Z', ensemble: " + file +
             "}]}");
    BOOST_REQUIRE_EQUAL(issued.forecasts.size(), 1u);
    BOOST_REQUIRE(issued.forecasts[0].ensemble);
    checkSameMembers(*one.ensemble, *issued.forecasts[0].ensemble);
    const Eigen::Vector3d p(0.0, 0.0, 100.0);
    BOOST_CHECK_NO_THROW(issued.forecasts[0].ensemble->members[0]->velocity(p, 5 * 86400.0));
    BOOST_CHECK_THROW(one.ensemble->members[0]->velocity(p, 5 * 86400.0), OutOfDomainError);

    // The options of the robust planner.
    const Scenario options =
        load("{type: netcdf, path: m0.nc, ensemble: " + file + "}", "ensemble: {min_arrival: 0.75, plan_members: 3}\n");
    BOOST_CHECK_EQUAL(options.ensembleSpec.minArrival, 0.75);
    BOOST_CHECK_EQUAL(options.ensembleSpec.planMembers, 3u);
    BOOST_CHECK_EQUAL(one.ensembleSpec.minArrival, 0.0);
    BOOST_CHECK_EQUAL(one.ensembleSpec.planMembers, 0u);
}

BOOST_AUTO_TEST_CASE(the_mean_is_the_members_average_and_land_where_any_member_is)
{
    const Scenario s = load("{type: netcdf, path: m0.nc, ensemble: " +
                            ensembleFile("mean", 0, members, "realization").filename().string() + "}");
    BOOST_REQUIRE(s.ensemble);
    const ForecastEnsemble &e = *s.ensemble;
    const GeoFrame &frame = *s.geo;
    std::mt19937 random(29);
    std::uniform_real_distribution<double> lon(151.85, 152.4), lat(-34.2, -33.6), depth(0.0, 700.0), t(0.0, 43200.0);
    double worst = 0.0;
    for (int n = 0; n < 500; ++n)
    {
        // East of the first longitude, whose deep corner is land in member 2.
        const Eigen::Vector2d q = frame.toLocal(lon(random), lat(random));
        const Eigen::Vector3d p(q.x(), q.y(), depth(random));
        const double time = t(random);
        Eigen::Vector3d average = Eigen::Vector3d::Zero();
        for (const auto &member : e.members)
            average += member->velocity(p, time) / static_cast<double>(e.members.size());
        BOOST_REQUIRE(!e.mean->isLand(p));
        worst = std::max(worst, (e.mean->velocity(p, time) - average).cwiseAbs().maxCoeff());
    }
    BOOST_TEST_MESSAGE("largest |mean - average of the members| at 500 random points: " << worst << " m/s");
    BOOST_CHECK_LE(worst, 1e-9);
    const auto &mean = dynamic_cast<const GriddedFlow &>(*e.mean);
    const auto &first = dynamic_cast<const GriddedFlow &>(*e.members[0]);
    BOOST_CHECK(mean.nodeIsLand(3, 0, 0));
    BOOST_CHECK(!first.nodeIsLand(3, 0, 0));
    BOOST_CHECK(mean.xs() == first.xs() && mean.times() == first.times());
    BOOST_CHECK_EQUAL(mean.nodeVelocity(1, 2, 3, 4).x(), (component(0, 0, 1, 2, 3, 4) + component(0, 1, 1, 2, 3, 4) +
                                                          component(0, 2, 1, 2, 3, 4) + component(0, 3, 1, 2, 3, 4)) /
                                                             4.0);
}

BOOST_AUTO_TEST_CASE(members_on_another_grid_or_at_other_times_are_refused)
{
    Variation lon;
    lon.lons[2] = 152.05;
    ensembleFile("other_lon", 1, 1, "", true, false, lon);
    checkRefusal(messageOf("{type: netcdf, path: m0.nc, ensemble: [m0.nc, other_lon.nc]}"), "flow.ensemble[1]",
                 {"other_lon.nc", "longitude axis", "member 0's", "at node 2: 152.05 against 152 deg", "m0.nc"});
    Variation time;
    time.hours = {0.0, 6.0};
    ensembleFile("other_time", 1, 1, "", true, false, time);
    checkRefusal(messageOf("{type: netcdf, path: m0.nc, ensemble: [m0.nc, other_time.nc]}"), "flow.ensemble[1]",
                 {"other_time.nc", "time axis (2 values, 0 to 21600 s)", "(3 values, 0 to 43200 s)"});
    // In a forecast's ensemble too, at its entry's key.
    checkRefusal(messageOf("{type: netcdf, path: m0.nc, forecasts: [{path: m0.nc, issued: '2024-12-28T00:00:00Z', "
                           "ensemble: [m0.nc, other_time.nc]}]}"),
                 "flow.forecasts[0].ensemble[1]", {"other_time.nc", "time axis"});
}

BOOST_AUTO_TEST_CASE(too_few_members_and_bad_options_are_refused)
{
    ensembleFile("single", 0, 1, "realization");
    checkRefusal(messageOf("{type: netcdf, path: m0.nc, ensemble: single.nc}"), "flow.ensemble",
                 {"single.nc", "dimension 'realization' holds 1 member; an ensemble needs at least 2"});
    checkRefusal(messageOf("{type: netcdf, path: m0.nc, ensemble: [m0.nc]}"), "flow.ensemble",
                 {"at least 2 members; ", "m0.nc is one field"});
    // An ensemble file is not one forecast.
    const std::string file = ensembleFile("four", 0, members, "realization").filename().string();
    checkRefusal(messageOf("{type: netcdf, path: " + file + "}"), "flow.path",
                 {"four.nc", "dimension 'realization' numbers 4 ensemble members", "flow.ensemble"});
    const std::string flow = "{type: netcdf, path: m0.nc, ensemble: " + file + "}";
    checkRefusal(messageOf(flow, "ensemble: {min_arrival: 1.5}\n"), "ensemble.min_arrival", {"in [0, 1], got 1.5"});
    checkRefusal(messageOf(flow, "ensemble: {plan_members: 5}\n"), "ensemble.plan_members",
                 {"5 members to plan on, but the ensemble has 4"});
    checkRefusal(messageOf("{type: netcdf, path: m0.nc}", "ensemble: {min_arrival: 0.9}\n"), "ensemble",
                 {"need an ensemble"});
    checkRefusal(messageOf(flow, "ensemble: {min_arival: 0.9}\n"), "ensemble.min_arival", {"min_arrival"});
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(scratch());
}
