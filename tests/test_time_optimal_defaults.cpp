#define BOOST_TEST_MODULE time_optimal_defaults
#include <netcdf.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include "FlowPlanTestSupport.hpp"
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GeoFrame.hpp"
#include "ompl_glider/app/Replay.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"
#include "ompl_glider/app/ScenarioSummary.hpp"
#include "ompl_glider/base/AsvQuery.hpp"
#include "ompl_glider/planners/HierarchicalRRT.hpp"
#include "ompl_glider/planners/PFTDSP.hpp"
#include "ompl_glider/planners/TimeExpandedDijkstra.hpp"

// The three time-optimal planners with no parameters at all, against analytic optima at every scale: Zermelo's
// uniform current at 1 m, 1 km and 100 km, Bryson and Ho's shear from its scenario file, and a current uniform in
// space but tidal in time, read from a NetCDF forecast written here, whose reachable set is a disc around the drift
// D(T) = int w dt, so that the optimum is the first T with |d - D(T)| <= V T + r. Each plan must come within its
// tolerance of the optimum and never beat it.

using namespace ompl::glider;
namespace ob = ompl::base;
namespace fs = std::filesystem;

namespace
{
    const std::vector<std::string> kPlanners{"PFTDSP", "HierarchicalRRT", "TimeExpandedDijkstra"};

    /** Plan an ASV query with \a name at its defaults (departing at \a departure, or in \a window). */
    Plan planWith(const std::string &name, const std::shared_ptr<const FlowField> &flow, double speed,
                  const Eigen::Vector2d &lower, const Eigen::Vector2d &upper, const Eigen::Vector2d &start,
                  const Eigen::Vector2d &goal, double tolerance, double departure = 0.0,
                  const std::optional<std::pair<double, double>> &window = std::nullopt)
    {
        const AsvQuery query = makeAsvQuery(lower, upper, start, goal, tolerance);
        ob::PlannerPtr planner;
        std::function<Plan()> result;
        if (name == "TimeExpandedDijkstra")
        {
            auto dijkstra = std::make_shared<TimeExpandedDijkstra>(query.si, flow, nullptr, speed);
            dijkstra->setDeparture(departure);
            planner = dijkstra;
            result = [dijkstra] { return dijkstra->result().plan; };
        }
        else
        {
            FlowGraphVehicle vehicle;
            vehicle.asvSpeed = speed;
            std::shared_ptr<FlowGraphPlanner> pftdsp;
            if (name == "PFTDSP")
                pftdsp = std::make_shared<PFTDSP>(query.si, flow, nullptr, vehicle);
            else
                pftdsp = std::make_shared<HierarchicalRRT>(query.si, flow, nullptr, vehicle);
            pftdsp->setDeparture(departure);
            pftdsp->setDepartureWindow(window);
            planner = pftdsp;
            result = [pftdsp] { return pftdsp->plan(); };
        }
        planner->setProblemDefinition(query.pdef);
        planner->setup();
        planner->solve(ob::timedPlannerTerminationCondition(600.0));
        return result();
    }

    void ok(int status)
    {
        if (status != NC_NOERR)
            throw std::runtime_error(nc_strerror(status));
    }

    /** A tidal current, uniform in space: an ellipse turning with the M2 period. */
    Eigen::Vector2d tide(double t)
    {
        const double phase = 2.0 * 3.14159265358979323846 * t / (12.42 * 3600.0) + 0.7;
        return {0.5 * std::cos(phase), 0.3 * std::sin(phase)};
    }

    /** Hourly fields of the tide for \a hours hours on a lon/lat grid round (152E, 33S), as floats. */
    fs::path writeTidalForecast(int hours, std::vector<Eigen::Vector2d> &stored)
    {
        const fs::path path = fs::temp_directory_path() / ("ompl_glider_tide_" + std::to_string(::getpid()) + ".nc");
        const std::vector<double> lons{151.8, 151.9, 152.0, 152.1, 152.2}, lats{-33.1, -33.05, -33.0, -32.95, -32.9},
            depths{0.0, 100.0};
        std::vector<double> times;
        for (int h = 0; h < hours; ++h)
            times.push_back(219000.0 + h);
        int nc, dt, dz, dy, dx, vt, vz, vy, vx, vu, vv;
        ok(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
        ok(nc_def_dim(nc, "time", times.size(), &dt));
        ok(nc_def_dim(nc, "depth", depths.size(), &dz));
        ok(nc_def_dim(nc, "lat", lats.size(), &dy));
        ok(nc_def_dim(nc, "lon", lons.size(), &dx));
        ok(nc_def_var(nc, "time", NC_DOUBLE, 1, &dt, &vt));
        ok(nc_def_var(nc, "depth", NC_DOUBLE, 1, &dz, &vz));
        ok(nc_def_var(nc, "lat", NC_DOUBLE, 1, &dy, &vy));
        ok(nc_def_var(nc, "lon", NC_DOUBLE, 1, &dx, &vx));
        auto text = [&](int var, const char *name, const std::string &value)
        { ok(nc_put_att_text(nc, var, name, value.size(), value.c_str())); };
        text(vt, "units", "hours since 2000-01-01 00:00:00");
        text(vz, "units", "m");
        text(vz, "positive", "down");
        text(vy, "units", "degrees_north");
        text(vx, "units", "degrees_east");
        const int dims[4] = {dt, dz, dy, dx};
        ok(nc_def_var(nc, "water_u", NC_FLOAT, 4, dims, &vu));
        ok(nc_def_var(nc, "water_v", NC_FLOAT, 4, dims, &vv));
        for (int var : {vu, vv})
        {
            text(var, "units", "m/s");
            const float fill = 1e20f;
            ok(nc_put_att_float(nc, var, "_FillValue", NC_FLOAT, 1, &fill));
        }
        ok(nc_enddef(nc));
        ok(nc_put_var_double(nc, vt, times.data()));
        ok(nc_put_var_double(nc, vz, depths.data()));
        ok(nc_put_var_double(nc, vy, lats.data()));
        ok(nc_put_var_double(nc, vx, lons.data()));
        const std::size_t perTime = depths.size() * lats.size() * lons.size();
        std::vector<float> u, v;
        stored.clear();
        for (int h = 0; h < hours; ++h)
        {
            const Eigen::Vector2d w = tide(3600.0 * h);
            stored.emplace_back(static_cast<float>(w.x()), static_cast<float>(w.y()));
            u.insert(u.end(), perTime, static_cast<float>(w.x()));
            v.insert(v.end(), perTime, static_cast<float>(w.y()));
        }
        ok(nc_put_var_float(nc, vu, u.data()));
        ok(nc_put_var_float(nc, vv, v.data()));
        ok(nc_close(nc));
        return path;
    }

    /** The drift D(t1) - D(t0) of hourly fields interpolated linearly in time (held beyond the last): exact. */
    Eigen::Vector2d drift(const std::vector<Eigen::Vector2d> &fields, double t0, double t1)
    {
        auto at = [&](double t)
        {
            const double h = std::clamp(t / 3600.0, 0.0, static_cast<double>(fields.size() - 1));
            const std::size_t i = std::min(static_cast<std::size_t>(h), fields.size() - 2);
            return fields[i] + (h - i) * (fields[i + 1] - fields[i]);
        };
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        double t = t0;
        while (t < t1)
        {
            const double next = std::min(t1, 3600.0 * (std::floor(t / 3600.0 + 1e-12) + 1.0));
            sum += 0.5 * (next - t) * (at(t) + at(next));
            t = next;
        }
        return sum;
    }

    /** The first T with |d - D| <= V T + r, departing at t0: the reachable set is a disc of radius V T round the
        drift. */
    double driftOptimum(const std::vector<Eigen::Vector2d> &fields, const Eigen::Vector2d &d, double speed,
                        double radius, double t0)
    {
        auto gap = [&](double T) { return (d - drift(fields, t0, t0 + T)).norm() - speed * T - radius; };
        double lo = 0.0, hi = 10.0;
        while (gap(hi) > 0.0)
        {
            lo = hi;
            hi += 10.0;
        }
        for (int i = 0; i < 60; ++i)
            (gap(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
        return hi;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(uniform_flow_at_one_metre_one_kilometre_and_one_hundred_kilometres)
{
    // V = 1, w = (0.5, 0), d = (3, 4) scaled: T* = 4.110101 s scaled. The goal disc of radius r can save at most
    // what uniformTimeToDisc gives up, so that is the bound no plan may beat.
    const Eigen::Vector2d w(0.5, 0.0);
    auto flow = std::make_shared<testsupport::UniformFlow>(Eigen::Vector3d(w.x(), w.y(), 0.0));
    for (double scale : {1.0, 1e3, 1e5})
    {
        const double optimum = 4.110101 * scale, radius = 0.005 * scale;
        BOOST_REQUIRE_CLOSE(testsupport::uniformTime(Eigen::Vector2d(3, 4) * scale, w, 1.0), optimum, 1e-4);
        const double bound = testsupport::uniformTimeToDisc(Eigen::Vector2d(3, 4) * scale, radius, w, 1.0);
        for (const auto &name : kPlanners)
        {
            const Plan plan = planWith(name, flow, 1.0, Eigen::Vector2d(-1, -1) * scale, Eigen::Vector2d(4, 5) * scale,
                                       {0, 0}, Eigen::Vector2d(3, 4) * scale, radius);
            BOOST_TEST_INFO(name << " at scale " << scale << ": " << plan.failureReason);
            BOOST_REQUIRE(plan.solved);
            BOOST_TEST_MESSAGE(name << " scale " << scale << ": T " << plan.duration() / scale << " (T* 4.110101)");
            BOOST_CHECK_GE(plan.duration(), bound * (1.0 - 1e-9));
            BOOST_CHECK_LE(plan.duration(), 1.02 * optimum);
            BOOST_CHECK_LE(testsupport::replayError(plan, *flow, 1.0, GliderModel(), 1e-3 * scale), 1e-3 * scale);
        }
    }
}

BOOST_AUTO_TEST_CASE(bryson_ho_shear_scenario_plans_with_no_params)
{
    // The scenario that aborted with "integrate: tolerances and steps must be positive" from a worker thread: an
    // unbounded analytic shear has no finite maxSpeed(). T* = 5.457865 s; stopping on the goal disc (r = 0.02, where
    // |u| <= r) saves at most r / (V - r).
    ScenarioLoadOptions load;
    Scenario scenario =
        loadScenario(std::string(OMPL_GLIDER_SOURCE_DIR) + "/scenarios/zermelo_bryson_ho_shear_asv.yaml", load);
    BOOST_REQUIRE(scenario.planner.params.empty());
    const double optimum = 5.457865, radius = 0.02;
    for (const auto &name : kPlanners)
    {
        scenario.planner.name = name;
        // The summary names what the planner will choose, and where from.
        const std::string summary = summarizeScenario(scenario);
        BOOST_CHECK_NE(summary.find("defaults   "), std::string::npos);
        BOOST_CHECK_NE(summary.find(name == "TimeExpandedDijkstra" ? "move_radius=" : "partitions="),
                       std::string::npos);
        const Plan plan = solveScenario(scenario);
        BOOST_TEST_INFO(name << ": " << plan.failureReason);
        BOOST_REQUIRE(plan.solved);
        BOOST_TEST_MESSAGE(name << " shear: T " << plan.duration() << " (T* " << optimum << ")");
        BOOST_CHECK_GE(plan.duration(), optimum - radius / (1.0 - radius));
        BOOST_CHECK_LE(plan.duration(), 1.02 * optimum);
        BOOST_CHECK_LE(plan.waypoints.back().state.position.head<2>().norm(), radius + 1e-6);
    }
}

BOOST_AUTO_TEST_CASE(a_failure_in_a_worker_thread_is_the_plans_failure_reason)
{
    // A field that returns NaN throws std::runtime_error inside the graph's workers: the planner must report it.
    class BrokenFlow : public FlowField
    {
    public:
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double) const override
        {
            return p.x() > 2.0 ? Eigen::Vector3d::Constant(std::nan("")) : Eigen::Vector3d::Zero();
        }
        bool isTimeVarying() const override { return false; }
        double maxSpeed() const override { return 0.1; }
        std::string typeName() const override { return "broken"; }
    };
    auto flow = std::make_shared<BrokenFlow>();
    for (const auto &name : kPlanners)
    {
        const Plan plan = planWith(name, flow, 1.0, {0, 0}, {4, 2}, {0.5, 1.0}, {3.5, 1.0}, 0.05);
        BOOST_TEST_INFO(name);
        BOOST_CHECK(!plan.solved);
        // The lattice's own model skips moves it cannot evaluate; the graph planners hit the field in a worker.
        if (name == "TimeExpandedDijkstra")
            BOOST_CHECK(!plan.failureReason.empty());
        else
            BOOST_CHECK_NE(plan.failureReason.find("non-finite"), std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(tidal_netcdf_current_uniform_in_space_meets_the_drift_disc_optimum)
{
    // 16 km across a tide of up to 0.5 m/s at V = 1 m/s, hourly fields for two days.
    std::vector<Eigen::Vector2d> fields;
    const fs::path path = writeTidalForecast(48, fields);
    NetcdfFlowOptions options;
    options.path = path.string();
    const std::shared_ptr<const FlowField> flow = loadNetcdfFlow(options, GeoFrame(152.0, -33.0));
    fs::remove(path);
    BOOST_REQUIRE(flow->isTimeVarying());
    const Eigen::Vector2d start(-8000, 0), goal(8000, 0), lower(-10000, -4000), upper(10000, 4000);
    const double radius = 100.0, speed = 1.0;
    const double optimum = driftOptimum(fields, goal - start, speed, radius, 0.0);
    BOOST_TEST_MESSAGE("drift-disc optimum " << optimum << " s");
    for (const auto &name : kPlanners)
    {
        const Plan plan = planWith(name, flow, speed, lower, upper, start, goal, radius);
        BOOST_TEST_INFO(name << ": " << plan.failureReason);
        BOOST_REQUIRE(plan.solved);
        BOOST_TEST_MESSAGE(name << " tide: T " << plan.duration() << " (optimum " << optimum << ")");
        BOOST_CHECK_GE(plan.duration(), optimum - 1e-6);
        BOOST_CHECK_LE(plan.duration(), 1.01 * optimum);
    }

    // A departure window of six hours: the best departure is the exact minimum over departures, which no plan may
    // beat at its own departure and which the plan must come within 1% of.
    double best = std::numeric_limits<double>::infinity();
    for (double t0 = 0.0; t0 <= 6 * 3600.0; t0 += 60.0)
        best = std::min(best, driftOptimum(fields, goal - start, speed, radius, t0));
    BOOST_TEST_MESSAGE("best over departures " << best << " s");
    for (const std::string name : {"PFTDSP", "HierarchicalRRT"})
    {
        const Plan plan =
            planWith(name, flow, speed, lower, upper, start, goal, radius, 0.0, std::make_pair(0.0, 6 * 3600.0));
        BOOST_TEST_INFO(name << ": " << plan.failureReason);
        BOOST_REQUIRE(plan.solved);
        const double own = driftOptimum(fields, goal - start, speed, radius, plan.departureTime);
        BOOST_TEST_MESSAGE(name << " window: departs " << plan.departureTime << " T " << plan.duration()
                                << " (optimum there " << own << ", best " << best << ")");
        BOOST_CHECK_GE(plan.departureTime, 0.0);
        BOOST_CHECK_LE(plan.departureTime, 6 * 3600.0);
        BOOST_CHECK_GE(plan.duration(), own - 1e-6);
        BOOST_CHECK_LE(plan.duration(), 1.01 * best);
    }
}
