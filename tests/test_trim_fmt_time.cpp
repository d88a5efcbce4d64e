// Time-aware TrimFMT in a tide: a current the same everywhere that oscillates in time. In such a flow a glider's
// ground track is its still-water track plus the current's integral, which gives closed-form oracles:
// - the time-aware plan, every segment re-integrated here with a fixed-step RK4 from its start time, lands on its
//   'to', and flown open loop from the departure it ends at the goal;
// - its energy is not below the hotel load of the shortest flight that can reach the goal plus the pumping that
//   the least vertical travel of that glide forces (derived below);
// - the frozen plan (the flow seen at the departure, held) flown open loop in the tide misses the goal by exactly
//   the integral of the difference between the tide and its departure value over the flight.
// And in a flow that only claims to vary, the time-aware search gives the frozen one's plan.
#define BOOST_TEST_MODULE trim_fmt_time
#include <boost/test/unit_test.hpp>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include "SteerTestSupport.hpp"
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double pi = boost::math::double_constants::pi;
    constexpr double kAmplitude = 0.15;  // m/s, east
    constexpr double kPeriod = 3000.0;   // s

    /** A 900 m glide east in the tide (u, v) = (A cos(2 pi t / P), 0), start and goal 5 m deep. */
    std::string scenarioText(const std::string &flow)
    {
        return "name: tide\n"
               "vehicle: {type: glider}\n"
               "flow: " +
               flow +
               "\n"
               "bounds: {x: [0, 1000], y: [-50, 50], z: [0, 200]}\n"
               "start: {x: 50, y: 0, z: 5, glide_angle_deg: -20, heading_deg: 0, ballast: full}\n"
               "goal: {x: 950, y: 0, z: 5, tolerance_m: 2.0}\n"
               "objective: energy\n"
               "planner: {name: TrimFMT, time_limit_s: 60, seed: 1,\n"
               "          params: {sampler: random, num_positions: 300, max_batches: 3, threads: 2}}\n";
    }

    std::string tide()
    {
        return "{type: tide, amplitude: [" + std::to_string(kAmplitude) + ", 0], period: " + std::to_string(kPeriod) +
               "}";
    }

    Mission mission(const std::string &flow, const std::map<std::string, std::string> &params = {})
    {
        SolveOptions options;
        options.params = params;
        return makeMission(loadScenarioFromString(scenarioText(flow), "tide.yaml", "."), options);
    }

    /** The independent reference integrator: classic RK4 with a fixed step. */
    using steer_test::rk4;

    /** The plan's segments flown one after another from the departure, each holding its trim for its duration. */
    Eigen::Vector3d openLoop(const Plan &plan, const FlowField &flow, const GliderModel &model)
    {
        Eigen::Vector3d p = plan.segments.front().from;
        double t = plan.departureTime;
        for (const PlanSegment &s : plan.segments)
        {
            p = rk4(flow, model.waterVelocity(s.trim), p, t, s.duration);
            t += s.duration;
        }
        return p;
    }

    /** The tide's displacement (m, east) over [0, T]. */
    double tideDrift(double duration)
    {
        return kAmplitude * kPeriod / (2.0 * pi) * std::sin(2.0 * pi * duration / kPeriod);
    }

    /** A lower bound on the energy of any plan of the tide mission, the sum of one bound per energy term (every
        term is non-negative, so the moving-mass and heading terms are bounded by 0):
        - hotel: a flight of duration T moves the glider by its water-relative displacement plus the tide's drift
          C(T); the water-relative horizontal displacement is at most V T, V the glider's top horizontal speed
          through the water, so reaching within r of a goal D away needs |D - C(T)| - r <= V T. Every plan pays
          the hotel load for its duration, so hotel >= W_hotel T_min, T_min the least T that satisfies the
          inequality (the scan's step bounds T_min from below by taking the last duration that still fails).
        - pumping: the tide is horizontal, so depth changes and glide angles are the water's. The water-relative
          horizontal path is at least L = D - r - max C = D - r - A P / (2 pi), and at |gamma| >= gamma_min it
          needs at least L tan(gamma_min) of vertical travel. The end is within r of the start's depth z0, so the
          dives descend at least (L tan(gamma_min) - r) / 2 in all. A dive ends on a climb only by pumping the
          whole tank out (a dive needs full ballast, a climb empty) at its bottom, at least its own descent deep;
          only the last dive may end at the goal unpaid, and it descends at most z0 + r (from the surface at
          worst). So buoyancy >= eta_pump g m_bmax ((L tan(gamma_min) - r) / 2 - (z0 + r)). */
    double energyLowerBound(const Mission &m)
    {
        const double distance = (m.goal.position - m.start.position).head<2>().norm();
        const double speed = m.glider.maxHorizontalSpeed();
        const double r = m.goal.tolerance;
        const double step = 0.1;
        double failing = 0.0;
        for (double t = step; std::abs(distance - tideDrift(t)) - r > speed * t; t += step)
            failing = t;
        const EnergyCoefficients &c = m.energyModel().coefficients();
        const double hotel = c.hotelW * failing;
        const double water = distance - r - kAmplitude * kPeriod / (2.0 * pi);
        const double descent = 0.5 * (water * std::tan(m.glider.glideAngleMin()) - r) - (m.start.position.z() + r);
        const double pumping = c.etaPump * m.glider.params().g * m.glider.params().mbMax * std::max(0.0, descent);
        BOOST_TEST_MESSAGE("lower bound: hotel " << hotel << " J, pumping " << pumping << " J");
        return hotel + pumping;
    }

    double stat(const Plan &plan, PlanStat key)
    {
        BOOST_REQUIRE_MESSAGE(plan.stats.has(key), "no stat " << planStatName(key));
        return plan.stats.get(key);
    }

    /** A constant current that claims to vary in time, so that the planner keys its shots by departure time. */
    class ClaimsToVary : public FlowField
    {
    public:
        explicit ClaimsToVary(FlowFieldPtr flow) : flow_(std::move(flow)) {}
        Eigen::Vector3d velocity(const Eigen::Vector3d &p, double t) const override { return flow_->velocity(p, t); }
        bool isTimeVarying() const override { return true; }
        double maxSpeed() const override { return flow_->maxSpeed(); }
        double maxVerticalSpeed() const override { return flow_->maxVerticalSpeed(); }
        std::string typeName() const override { return "claims to vary"; }

    private:
        FlowFieldPtr flow_;
    };
}  // namespace

BOOST_AUTO_TEST_CASE(time_aware_plan_holds_in_the_tide)
{
    const Mission m = mission(tide());
    BOOST_REQUIRE(m.flow->isTimeVarying());
    const Plan plan = solveMission(m);
    BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
    BOOST_TEST(stat(plan, PlanStat::TimeAware) == 1.0);

    const PlanCheckReport check = checkMissionPlan(plan, m);
    BOOST_TEST(check.ok(), check.summary());
    double t = plan.departureTime;
    for (const PlanSegment &s : plan.segments)
    {
        BOOST_TEST(s.startTime == t, boost::test_tools::tolerance(1e-9));
        const Eigen::Vector3d end = rk4(*m.flow, m.glider.waterVelocity(s.trim), s.from, s.startTime, s.duration);
        BOOST_TEST((end - s.to).norm() <= std::max(0.5, 0.002 * (s.to - s.from).norm()));
        t += s.duration;
    }
    const double miss = (openLoop(plan, *m.flow, m.glider) - m.goal.position).norm();
    BOOST_TEST(miss <= m.goal.tolerance + 1.0);
    BOOST_TEST(stat(plan, PlanStat::ReplayGoalDistance) <= m.goal.tolerance + 1.0);
    BOOST_TEST(stat(plan, PlanStat::ReplayGrounded) == 0.0);

    const double bound = energyLowerBound(m);
    BOOST_TEST_MESSAGE("time-aware: " << plan.energy.total() << " J over " << plan.duration() << " s; bound " << bound
                                      << " J");
    BOOST_TEST(bound > 0.0);
    BOOST_TEST(plan.energy.total() >= bound);
}

BOOST_AUTO_TEST_CASE(frozen_plan_misses_in_the_tide_by_the_drift_it_ignored)
{
    const Mission m = mission(tide(), {{"frozen", "true"}});
    const Plan plan = solveMission(m);
    BOOST_REQUIRE_MESSAGE(plan.solved, plan.failureReason);
    BOOST_TEST(stat(plan, PlanStat::TimeAware) == 0.0);
    // It holds in the flow it was planned in ...
    const PlanCheckReport check = checkMissionPlan(plan, m);
    BOOST_TEST(check.ok(), check.summary());
    // ... and, flown in the tide, ends off by the tide's drift less the drift the frozen current promised.
    const Eigen::Vector3d end = openLoop(plan, *m.flow, m.glider);
    const double duration = plan.duration();
    const Eigen::Vector3d predicted =
        plan.waypoints.back().state.position + Eigen::Vector3d(tideDrift(duration) - kAmplitude * duration, 0.0, 0.0);
    BOOST_TEST((end - predicted).norm() <= 1.0);
    const double miss = (end - m.goal.position).norm();
    BOOST_TEST_MESSAGE("frozen: " << plan.energy.total() << " J over " << duration << " s; replayed miss " << miss
                                  << " m");
    BOOST_TEST(miss > 20.0 * m.goal.tolerance);
    BOOST_TEST(stat(plan, PlanStat::ReplayGoalDistance) == miss, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(time_aware_equals_frozen_when_the_flow_does_not_change)
{
    Mission still = mission("{type: uniform, velocity: [0.1, 0, 0]}");
    const Plan frozen = solveMission(still);
    Mission claims = still;
    claims.flow = std::make_shared<ClaimsToVary>(still.flow);
    const Plan aware = solveMission(claims);
    BOOST_REQUIRE(frozen.solved);
    BOOST_REQUIRE(aware.solved);
    BOOST_TEST(stat(aware, PlanStat::TimeAware) == 1.0);
    BOOST_TEST(stat(frozen, PlanStat::TimeAware) == 0.0);
    BOOST_TEST(aware.energy.total() == frozen.energy.total(), boost::test_tools::tolerance(1e-9));
    BOOST_REQUIRE_EQUAL(aware.waypoints.size(), frozen.waypoints.size());
    for (std::size_t i = 0; i < aware.waypoints.size(); ++i)
        BOOST_TEST((aware.waypoints[i].state.position - frozen.waypoints[i].state.position).norm() <= 1e-6);
}
