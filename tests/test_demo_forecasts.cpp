// The demo truth, daily forecasts and their ensembles (make-demo-data --ensembles, docs/data.md "Truth and
// forecasts"): the files hold demo::truthCurrent, demo::forecastCurrent and demo::memberCurrent at their nodes, the
// day-0 forecast is the bundled field, the forecast error against the truth is of the published size and grows with
// lead, the members spread about their forecast as the truth differs from it, the truth stays an EAC, the manifest
// lists the issues and their ensembles, and two writes are byte-identical.
#define BOOST_TEST_MODULE demo_forecasts
#include <netcdf.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include "ompl_glider/flow/DemoData.hpp"
#include "ompl_glider/flow/EnsembleMean.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;
namespace fs = std::filesystem;

namespace
{
    const fs::path committed = fs::path(OMPL_GLIDER_SOURCE_DIR) / "data";

    void ok(int status)
    {
        if (status != NC_NOERR)
            throw std::runtime_error(nc_strerror(status));
    }

    fs::path scratch(const std::string &name)
    {
        return fs::temp_directory_path() / ("ompl_glider_demo_forecasts_" + name + "_" + std::to_string(::getpid()));
    }

    /** Written once with the command (so the flag is what is tested). */
    const fs::path &written()
    {
        static const fs::path dir = []
        {
            const fs::path d = scratch("cli");
            const std::string command = std::string(OMPL_GLIDER_CLI) + " make-demo-data --ensembles --out " +
                                        d.string() + " > " + (d.string() + ".log") + " 2>&1";
            BOOST_REQUIRE_EQUAL(std::system(command.c_str()), 0);
            return d;
        }();
        return dir;
    }

    std::string slurp(const fs::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    std::shared_ptr<GriddedFlow> load(const fs::path &path, const std::string &departure)
    {
        NetcdfFlowOptions options;
        options.path = path.string();
        options.departureIso = departure;
        return std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, GeoFrame(152.5, -33.23)));
    }

    std::string issuedIso(int issue)
    {
        std::ostringstream s;
        s << "2024-01-" << std::setw(2) << std::setfill('0') << issue + 1 << "T00:00:00Z";
        return s.str();
    }

    std::string fileName(const std::string &kind, int issue)
    {
        std::ostringstream s;
        s << "eac_" << kind << "_202401" << std::setw(2) << std::setfill('0') << issue + 1 << ".nc";
        return s.str();
    }

    std::string forecastName(int issue)
    {
        return fileName("forecast", issue);
    }

    std::string ensembleName(int issue)
    {
        return fileName("ensemble", issue);
    }

    /** The largest excess of a file's node values over \a oracle beyond the packing precision (half the stored
        step plus the rounding to the float GriddedFlow keeps); <= 0 when every node holds the oracle. Every
        \a stride-th time; counts the water nodes. */
    template <typename Oracle>
    double worstExcess(const GriddedFlow &flow, double startDay, std::size_t stride, const Oracle &oracle,
                       std::size_t &water)
    {
        const double halfStep = 0.5 * static_cast<double>(0.001f);
        double worst = -1.0;
        for (std::size_t it = 0; it < flow.times().size(); it += stride)
            for (std::size_t iz = 0; iz < flow.depths().size(); ++iz)
                for (std::size_t iy = 0; iy < flow.ys().size(); iy += 4)
                    for (std::size_t ix = 0; ix < flow.xs().size(); ix += 3)
                    {
                        const double lon = flow.xs()[ix], lat = flow.ys()[iy], depth = flow.depths()[iz];
                        const bool waterNode = -demo::elevation(lon, lat) >= std::max(depth, 1e-9);
                        BOOST_REQUIRE_EQUAL(flow.nodeIsLand(iz, iy, ix), !waterNode);
                        if (!waterNode)
                            continue;
                        ++water;
                        const Eigen::Vector2d c = oracle(lon, lat, depth, startDay + flow.times()[it] / 86400.0);
                        const Eigen::Vector2d error = (flow.nodeVelocity(it, iz, iy, ix).head<2>() - c).cwiseAbs();
                        for (int k = 0; k < 2; ++k)
                            worst = std::max(worst, error[k] - halfStep - std::abs(c[k]) * std::ldexp(1.0, -24));
                    }
        return worst;
    }

    /** The water nodes of the HYCOM grid where the missions fly: 151.5-153.5E, 35.5-32S, 0-650 m. */
    const std::vector<Eigen::Vector3d> &missionNodes()
    {
        static const std::vector<Eigen::Vector3d> nodes = []
        {
            std::vector<Eigen::Vector3d> n;
            for (int ix = 0; ix <= 100; ++ix)
                for (int iy = 0; iy <= 180; ++iy)
                    for (int iz = 0; iz < 7; ++iz)
                    {
                        const double lon = 151.0 + 0.035 * ix, lat = -36.0 + 0.05 * iy, depth = 165.0 * iz;
                        if (lon < 151.5 || lon > 153.5 || lat < -35.5 || lat > -32.0 || depth > 650.0 ||
                            -demo::elevation(lon, lat) < std::max(depth, 1e-9))
                            continue;
                        n.emplace_back(lon, lat, depth);
                    }
            return n;
        }();
        return nodes;
    }

    /** Mean square vector difference (m^2/s^2) between the oceans \a a and \a b on \a day over missionNodes(). */
    double meanSquareDifference(const demo::OceanState &a, const demo::OceanState &b, double day)
    {
        double sum = 0.0;
        for (const Eigen::Vector3d &n : missionNodes())
            sum +=
                (demo::current(n.x(), n.y(), n.z(), day, a) - demo::current(n.x(), n.y(), n.z(), day, b)).squaredNorm();
        return sum / static_cast<double>(missionNodes().size());
    }

    /** rms vector difference (m/s) between forecast \a issue and the truth at \a day over missionNodes(). */
    double rmsError(int issue, double day)
    {
        return std::sqrt(meanSquareDifference(demo::forecastState(issue, day), demo::truthState(day), day));
    }

    /** rms vector difference (m/s) of the members of ensemble \a issue from its forecast at \a day over
        missionNodes(): the ensemble's spread about the forecast. */
    double rmsSpread(int issue, double day)
    {
        double sum = 0.0;
        for (int k = 0; k < demo::ensembleMembers; ++k)
            sum += meanSquareDifference(demo::memberState(issue, k, day), demo::forecastState(issue, day), day);
        return std::sqrt(sum / demo::ensembleMembers);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_truth_file_holds_the_truth_and_loads_with_the_netcdf_reader)
{
    const auto truth = load(written() / "eac_truth.nc", demo::epochIso());
    BOOST_REQUIRE(truth);
    BOOST_CHECK_EQUAL(truth->timeWindow().first, 0.0);
    BOOST_CHECK_EQUAL(truth->timeWindow().second, 15 * 86400.0);
    BOOST_CHECK_EQUAL(truth->depths().size(), 7u);
    BOOST_CHECK_EQUAL(truth->xs().size(), 101u);
    BOOST_CHECK_EQUAL(truth->ys().size(), 181u);
    std::size_t water = 0;
    BOOST_CHECK_LE(worstExcess(*truth, 0.0, 7, demo::truthCurrent, water), 0.0);
    BOOST_CHECK_GT(water, 10000u);
}

BOOST_AUTO_TEST_CASE(every_forecast_file_holds_its_forecast)
{
    for (int issue = 0; issue < demo::forecastIssues; ++issue)
    {
        BOOST_TEST_INFO(forecastName(issue));
        // Loaded as a scenario would, with no key but the path: time 0 is the file's first time, the issue.
        NetcdfFlowOptions options;
        options.path = (written() / forecastName(issue)).string();
        const auto flow = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, GeoFrame(152.5, -33.23)));
        BOOST_REQUIRE(flow);
        BOOST_CHECK_EQUAL(flow->times().size(), 21u);
        BOOST_CHECK_EQUAL(flow->timeWindow().second - flow->timeWindow().first, demo::forecastHorizonDays * 86400.0);
        std::size_t water = 0;
        const double worst = worstExcess(
            *flow, issue, 4,
            [issue](double lon, double lat, double depth, double day)
            { return demo::forecastCurrent(issue, lon, lat, depth, day); },
            water);
        BOOST_CHECK_LE(worst, 0.0);
        BOOST_CHECK_GT(water, 5000u);
    }
    // Its issue time is where it starts.
    const auto last = load(written() / forecastName(11), "2024-01-12T00:00:00Z");
    BOOST_REQUIRE(last);
    BOOST_CHECK_EQUAL(last->timeWindow().first, 0.0);
}

BOOST_AUTO_TEST_CASE(the_forecast_issued_on_day_0_is_the_bundled_field)
{
    for (double lon : {151.6, 152.5, 153.3, 154.2})
        for (double lat : {-35.1, -33.2, -31.0, -28.4})
            for (double depth : {0.0, 330.0, 990.0})
                for (double day : {0.0, 1.25, 3.5, 5.0})
                {
                    BOOST_TEST_INFO(lon << " " << lat << " " << depth << " " << day);
                    const Eigen::Vector2d a = demo::forecastCurrent(0, lon, lat, depth, day);
                    const Eigen::Vector2d b = demo::current(lon, lat, depth, day);
                    BOOST_CHECK_EQUAL(a.x(), b.x());
                    BOOST_CHECK_EQUAL(a.y(), b.y());
                }
    // In the files: its fields at 00:00Z on days 0-5 are the bundled eac_hycom.nc's, short for short.
    int fa, fb;
    ok(nc_open((written() / forecastName(0)).c_str(), NC_NOWRITE, &fa));
    ok(nc_open((committed / "eac_hycom.nc").c_str(), NC_NOWRITE, &fb));
    for (const char *name : {"water_u", "water_v"})
    {
        int va, vb;
        ok(nc_inq_varid(fa, name, &va));
        ok(nc_inq_varid(fb, name, &vb));
        for (std::size_t day = 0; day <= 5; ++day)
        {
            const std::size_t count[4] = {1, 7, 181, 101};
            const std::size_t startA[4] = {4 * day, 0, 0, 0}, startB[4] = {day, 0, 0, 0};
            std::vector<short> a(7 * 181 * 101), b(a.size());
            ok(nc_get_vara_short(fa, va, startA, count, a.data()));
            ok(nc_get_vara_short(fb, vb, startB, count, b.data()));
            BOOST_TEST_INFO(name << " day " << day);
            BOOST_CHECK(a == b);
        }
    }
    nc_close(fa);
    nc_close(fb);
}

BOOST_AUTO_TEST_CASE(the_forecast_error_is_the_published_size_and_grows_with_lead)
{
    // Real forecasts: about 0.1 m/s rms at analysis, 0.2-0.3 m/s by day 3 (docs/data.md).
    std::ostringstream table;
    table << "rms forecast - truth (m/s), 151.5-153.5E 35.5-32S 0-650 m, by lead 0..5 days:";
    std::vector<double> mean(6, 0.0);
    for (int issue = 0; issue < demo::forecastIssues; ++issue)
    {
        std::vector<double> rms;
        for (int lead = 0; lead <= 5; ++lead)
            rms.push_back(rmsError(issue, issue + lead));
        table << "\n  issue " << std::setw(2) << issue << ":";
        for (int lead = 0; lead <= 5; ++lead)
        {
            table << " " << std::fixed << std::setprecision(3) << rms[lead];
            mean[lead] += rms[lead] / demo::forecastIssues;
        }
        BOOST_TEST_INFO("issue " << issue);
        BOOST_CHECK_GE(rms[0], 0.07);
        BOOST_CHECK_LE(rms[0], 0.13);
        BOOST_CHECK_GE(rms[3], 0.18);
        BOOST_CHECK_LE(rms[3], 0.32);
        for (int lead = 1; lead <= 3; ++lead)
            BOOST_CHECK_GT(rms[lead], rms[lead - 1]);
        BOOST_CHECK_GE(rms[5], rms[3]);
    }
    table << "\n  mean    :";
    for (double m : mean)
        table << " " << std::fixed << std::setprecision(3) << m;
    BOOST_TEST_MESSAGE(table.str());
}

BOOST_AUTO_TEST_CASE(every_issue_has_an_ensemble_of_distinct_members_on_its_forecast_grid)
{
    const GeoFrame frame(152.5, -33.23);
    for (int issue = 0; issue < demo::forecastIssues; ++issue)
    {
        BOOST_TEST_INFO(ensembleName(issue));
        NetcdfFlowOptions options;
        options.path = (written() / ensembleName(issue)).string();
        const NetcdfMembers members = loadNetcdfMembers(options, frame);
        BOOST_REQUIRE_GE(members.flows.size(), 10u);
        BOOST_CHECK_EQUAL(members.sources[3], options.path + "[realization=3]");
        options.path = (written() / forecastName(issue)).string();
        const auto forecast = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, frame));
        BOOST_REQUIRE(forecast);
        for (std::size_t k = 0; k < members.flows.size(); ++k)
        {
            const GriddedFlow &member = *members.flows[k];
            BOOST_TEST_INFO("member " << k);
            BOOST_CHECK_EQUAL(gridDifference(member, *forecast), "");
            // A third of the members (another third each issue) every other day, to bound the test's time.
            if (k % 3 != issue % 3)
                continue;
            std::size_t water = 0;
            const double worst = worstExcess(
                member, issue, 8,
                [issue, k](double lon, double lat, double depth, double day)
                { return demo::memberCurrent(issue, static_cast<int>(k), lon, lat, depth, day); },
                water);
            BOOST_CHECK_LE(worst, 0.0);
            BOOST_CHECK_GT(water, 5000u);
        }
        // The members differ from each other and from the forecast at every lead, by more than the packing.
        for (std::size_t it = 0; it < forecast->times().size(); it += 4)
        {
            double first = 0.0, forecastDifference = 0.0;
            std::size_t n = 0;
            for (std::size_t iy = 0; iy < forecast->ys().size(); iy += 2)
                for (std::size_t ix = 0; ix < forecast->xs().size(); ix += 2)
                    if (!forecast->nodeIsLand(0, iy, ix))
                    {
                        const Eigen::Vector3d a = members.flows[0]->nodeVelocity(it, 0, iy, ix);
                        first += (a - members.flows[1]->nodeVelocity(it, 0, iy, ix)).squaredNorm();
                        forecastDifference += (a - forecast->nodeVelocity(it, 0, iy, ix)).squaredNorm();
                        ++n;
                    }
            BOOST_TEST_INFO("time " << it);
            BOOST_CHECK_GT(std::sqrt(first / n), 0.02);
            BOOST_CHECK_GT(std::sqrt(forecastDifference / n), 0.02);
        }
    }
}

BOOST_AUTO_TEST_CASE(the_members_spread_about_the_forecast_as_the_truth_differs_from_it)
{
    // Calibrated: the truth looks like one more member, so its rms difference from the forecast is about the
    // members' rms spread about it, at every lead; and the spread grows with lead as the error does: in every issue
    // over the first three days, and on average over the issues to day 4 (beyond day 3 both saturate, and an
    // issue's may stall).
    std::ostringstream table;
    table << "rms member - forecast (spread) and rms truth - forecast (error), m/s, 151.5-153.5E 35.5-32S 0-650 m, "
             "by lead 0..4 days:";
    constexpr int leads = 5;
    std::vector<double> meanSpread(leads, 0.0), meanError(leads, 0.0), lowRatio(leads, 1e9), highRatio(leads, 0.0);
    for (int issue = 0; issue < demo::forecastIssues; ++issue)
    {
        table << "\n  issue " << std::setw(2) << issue << ":";
        std::vector<double> spread;
        for (int lead = 0; lead < leads; ++lead)
        {
            spread.push_back(rmsSpread(issue, issue + lead));
            const double error = rmsError(issue, issue + lead), ratio = error / spread.back();
            table << "  " << std::fixed << std::setprecision(3) << spread.back() << " / " << error;
            meanSpread[lead] += spread.back() / demo::forecastIssues;
            meanError[lead] += error / demo::forecastIssues;
            lowRatio[lead] = std::min(lowRatio[lead], ratio);
            highRatio[lead] = std::max(highRatio[lead], ratio);
            BOOST_TEST_INFO("issue " << issue << " lead " << lead << " d: spread " << spread.back() << ", error "
                                     << error);
            BOOST_CHECK_GE(ratio, 0.6);
            BOOST_CHECK_LE(ratio, 1.6);
            if (lead > 0 && lead <= 3)
                BOOST_CHECK_GT(spread[lead], spread[lead - 1]);
        }
    }
    table << "\n  mean    :";
    for (int lead = 0; lead < leads; ++lead)
        table << "  " << std::fixed << std::setprecision(3) << meanSpread[lead] << " / " << meanError[lead];
    table << "\n  error / spread over the issues:";
    for (int lead = 0; lead < leads; ++lead)
        table << "  " << std::fixed << std::setprecision(2) << lowRatio[lead] << "-" << highRatio[lead];
    BOOST_TEST_MESSAGE(table.str());
    // Over the issues the two agree closely: the mean error within 20 % of the mean spread at every lead.
    for (int lead = 0; lead < leads; ++lead)
    {
        BOOST_TEST_INFO("lead " << lead);
        BOOST_CHECK_CLOSE(meanError[lead], meanSpread[lead], 20.0);
        if (lead > 0)
            BOOST_CHECK_GT(meanSpread[lead], meanSpread[lead - 1]);
    }
}

BOOST_AUTO_TEST_CASE(the_truth_stays_an_eac)
{
    const auto truth = load(written() / "eac_truth.nc", demo::epochIso());
    BOOST_REQUIRE(truth);
    // Speeds of an EAC (below about 2.2 m/s), still a strong current, and smooth in time: no node changes by more
    // in 3 hours than the bundled field's meandering jet does (0.24 m/s at its flank).
    double peak = 0.0, step = 0.0;
    for (std::size_t it = 0; it < truth->times().size(); ++it)
        for (std::size_t iz = 0; iz < truth->depths().size(); ++iz)
            for (std::size_t iy = 0; iy < truth->ys().size(); ++iy)
                for (std::size_t ix = 0; ix < truth->xs().size(); ++ix)
                {
                    if (truth->nodeIsLand(iz, iy, ix))
                        continue;
                    const Eigen::Vector3d v = truth->nodeVelocity(it, iz, iy, ix);
                    peak = std::max(peak, v.head<2>().norm());
                    if (it > 0)
                        step = std::max(step, (v - truth->nodeVelocity(it - 1, iz, iy, ix)).head<2>().norm());
                }
    BOOST_TEST_MESSAGE("truth: peak speed " << peak << " m/s, largest change in 3 h " << step << " m/s");
    BOOST_CHECK_GE(peak, 1.5);
    BOOST_CHECK_LE(peak, 2.2);
    BOOST_CHECK_LE(step, 0.3);
    // The noise is divergence-free: its finite-difference divergence is small against its vorticity.
    const double h = 1e-3;  // deg
    double divergence = 0.0, vorticity = 0.0;
    for (double lon : {151.8, 152.6, 153.4})
        for (double lat : {-35.0, -33.5, -32.2})
        {
            const double kmLon = 111.320 * std::cos(lat * M_PI / 180.0) * h, kmLat = 110.574 * h;
            const Eigen::Vector2d east =
                demo::mesoscaleNoise(lon + h, lat, 0.0, 3.0) - demo::mesoscaleNoise(lon - h, lat, 0.0, 3.0);
            const Eigen::Vector2d north =
                demo::mesoscaleNoise(lon, lat + h, 0.0, 3.0) - demo::mesoscaleNoise(lon, lat - h, 0.0, 3.0);
            divergence = std::max(divergence, std::abs(east.x() / kmLon + north.y() / kmLat));
            vorticity = std::max(vorticity, std::abs(east.y() / kmLon - north.x() / kmLat));
        }
    BOOST_TEST_MESSAGE("noise: max |divergence| " << divergence << ", max |vorticity| " << vorticity << " (m/s/km)");
    BOOST_CHECK_LT(divergence, 0.05 * vorticity);
}

BOOST_AUTO_TEST_CASE(the_manifest_lists_the_issues)
{
    const fs::path manifest = written() / "forecasts.yaml";
    BOOST_CHECK_EQUAL(slurp(manifest).rfind("# written by ompl_glider make-demo-data --forecasts\n", 0), 0u);
    const YAML::Node root = YAML::LoadFile(manifest.string());
    BOOST_CHECK_EQUAL(root["truth"].as<std::string>(), "eac_truth.nc");
    BOOST_CHECK(fs::exists(manifest.parent_path() / root["truth"].as<std::string>()));
    const YAML::Node forecasts = root["forecasts"];
    BOOST_REQUIRE(forecasts.IsSequence());
    BOOST_REQUIRE_EQUAL(forecasts.size(), 12u);
    std::string previous;
    for (std::size_t i = 0; i < forecasts.size(); ++i)
    {
        const std::string path = forecasts[i]["path"].as<std::string>();
        const std::string issued = forecasts[i]["issued"].as<std::string>();
        BOOST_TEST_INFO("entry " << i);
        BOOST_CHECK_EQUAL(path, forecastName(static_cast<int>(i)));
        BOOST_CHECK_EQUAL(forecasts[i]["ensemble"].as<std::string>(), ensembleName(static_cast<int>(i)));
        BOOST_CHECK_EQUAL(issued, issuedIso(static_cast<int>(i)));
        BOOST_CHECK(fs::exists(manifest.parent_path() / path));
        BOOST_CHECK_GT(issued, previous);  // ISO-8601 UTC strings order as times
        previous = issued;
    }
}

BOOST_AUTO_TEST_CASE(the_ensembles_load_through_the_manifest)
{
    // As the closed loop loads them: every forecast of the manifest with the ensemble issued with it.
    const std::string text =
        "name: demo_ensembles\nvehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
        "flow: {type: netcdf, path: eac_forecast_20240101.nc, ensemble: eac_ensemble_20240101.nc, "
        "forecasts: forecasts.yaml}\n"
        "ensemble: {min_arrival: 0.9, plan_members: 8}\n"
        "bounds: {lon: [151.7, 152.8], lat: [-34.3, -33.0], z: [50, 650]}\n"
        "start: {lon: 152.5, lat: -33.23, z: 50}\n"
        "goal: {lon: 152.0, lat: -34.03, z: 50, tolerance_m: 2000}\n";
    const auto begin = std::chrono::steady_clock::now();
    const Scenario s = loadScenarioFromString(text, "demo_ensembles.yaml", written().string());
    BOOST_TEST_MESSAGE("the scenario with 13 ensembles loaded in "
                       << std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() << " s");
    BOOST_REQUIRE(s.ensemble);
    BOOST_CHECK_EQUAL(s.ensemble->members.size(), static_cast<std::size_t>(demo::ensembleMembers));
    BOOST_CHECK_EQUAL(s.ensembleSpec.planMembers, 8u);
    BOOST_REQUIRE_EQUAL(s.forecasts.size(), static_cast<std::size_t>(demo::forecastIssues));
    const Eigen::Vector3d start(0.0, 0.0, 165.0);
    for (int issue = 0; issue < demo::forecastIssues; ++issue)
    {
        const IssuedForecast &f = s.forecasts[static_cast<std::size_t>(issue)];
        BOOST_TEST_INFO(forecastName(issue));
        BOOST_CHECK_EQUAL(f.issued, 86400.0 * issue);
        BOOST_REQUIRE(f.ensemble);
        BOOST_REQUIRE_EQUAL(f.ensemble->members.size(), static_cast<std::size_t>(demo::ensembleMembers));
        BOOST_CHECK_EQUAL(f.ensemble->sources[9], (written() / ensembleName(issue)).string() + "[realization=9]");
        // The mean at the start on each day of the forecast: the members' average, within the float it is kept in.
        for (double day = 0.0; day <= demo::forecastHorizonDays; day += 1.0)
        {
            const double t = 86400.0 * (issue + day);
            Eigen::Vector3d average = Eigen::Vector3d::Zero();
            for (const auto &member : f.ensemble->members)
                average += member->velocity(start, t) / demo::ensembleMembers;
            BOOST_CHECK_SMALL((f.ensemble->mean->velocity(start, t) - average).norm(), 1e-6);
        }
    }
}

BOOST_AUTO_TEST_CASE(two_writes_are_identical_and_the_set_is_small)
{
    const fs::path again = scratch("again");
    const auto begin = std::chrono::steady_clock::now();
    const DemoForecastFiles files = writeDemoForecasts(again.string(), true);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    BOOST_CHECK_EQUAL(files.forecasts.size(), 12u);
    BOOST_CHECK_EQUAL(files.ensembles.size(), 12u);
    BOOST_CHECK_EQUAL(files.issued.front(), "2024-01-01T00:00:00Z");
    std::uintmax_t total = 0;
    for (const auto &entry : fs::directory_iterator(again))
    {
        const fs::path name = entry.path().filename();
        BOOST_TEST_INFO(name);
        BOOST_CHECK(slurp(entry.path()) == slurp(written() / name));
        total += fs::file_size(entry.path());
    }
    BOOST_TEST_MESSAGE("truth, forecasts and ensembles: " << total << " bytes, written in " << seconds << " s");
    BOOST_CHECK_LT(total, 600u * 1000u * 1000u);
    fs::remove_all(again);
}

BOOST_AUTO_TEST_CASE(cleanup)
{
    fs::remove_all(written());
    fs::remove(written().string() + ".log");
}
