// TrimFMT with no planner parameters in uniform currents of 0.3 and 0.5 m/s from eight directions (issue 14), on the
// default mission's vehicle (Slocum G2, 1000 m, top horizontal speed about 0.35 m/s) and depth band over a route
// scaled down from 100 km to 6 km, so the current against the glider's speed is the default geometry's. One batch
// of 200 uniform positions (besides the glide chains) on one thread bounds the work by counts, not by the clock, so
// the test holds under load; benchmarks/trim_fmt_robustness.sh runs the full-size geometry with no parameters.
//
// Oracles, independent of the planner:
// - in a uniform current c every plan's mean horizontal ground velocity lies in the disk of radius u about c, u the
//   top horizontal speed through the water over the model's trims (scanned here). The goal is reachable only if that
//   disk comes within u of the cone from the start onto the goal region; where it does not, the planner must refuse
//   with "goal unreachable", where it does, it must return a solved plan;
// - a solved plan re-simulates consistently (checkMissionPlan), and its energy is at least the hotel load of the
//   shortest flight: progress along the bearing to the goal is at most (c . g + u) per second, and it must be at
//   least the distance less the tolerance.
#define BOOST_TEST_MODULE trim_fmt_currents
#include <boost/test/unit_test.hpp>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <sstream>
#include "ompl_glider/app/Solve.hpp"
#include "ompl_glider/io/Scenario.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double pi = boost::math::double_constants::pi;
    constexpr double kRouteCompassDeg = 207.6;  // the default mission's bearing from start to goal
    constexpr double kRoute = 6000.0;           // m
    constexpr double kTolerance = 300.0;        // m

    Mission mission(double speed, double compassDeg, unsigned long seed)
    {
        const double a = compassDeg * pi / 180.0, r = kRouteCompassDeg * pi / 180.0;
        const double gx = 5000.0 + kRoute * std::sin(r), gy = 7000.0 + kRoute * std::cos(r);
        std::ostringstream text;
        text.precision(10);
        text << "name: currents\n"
             << "vehicle: {preset: slocum_g2_1000m, max_glide_change_deg: 110}\n"
             << "flow: {type: uniform, velocity: [" << speed * std::sin(a) << ", " << speed * std::cos(a) << ", 0]}\n"
             << "bounds: {x: [0, 8000], y: [0, 9000], z: [50, 650]}\n"
             << "start: {x: 5000, y: 7000, z: 50}\n"
             << "goal: {x: " << gx << ", y: " << gy << ", z: 50, tolerance_m: " << kTolerance << "}\n"
             << "objective: energy\n"
             << "planner: {name: TrimFMT, time_limit_s: 600, seed: " << seed
             << ", params: {num_positions: 200, max_batches: 1, threads: 1}}\n";
        return makeMission(loadScenarioFromString(text.str(), "currents.yaml", "."), SolveOptions{});
    }

    /** The top horizontal speed through the water over the allowed glide angles of both signs, scanned densely. */
    double topHorizontalSpeed(const GliderModel &model)
    {
        double top = 0.0;
        for (int i = 0; i <= 20000; ++i)
        {
            const double magnitude =
                model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * i / 20000;
            for (double sign : {1.0, -1.0})
                if (const auto v = model.glideSpeed(sign * magnitude, model.ballastFor(sign * magnitude)))
                    top = std::max(top, *v * std::cos(magnitude));
        }
        return top;
    }

    /** The distance from the current to the cone of ground velocities that head into the goal region. */
    double gapToGoalCone(const Mission &m)
    {
        const Eigen::Vector2d c = m.flow->velocity(m.start.position, m.departureTime).head<2>();
        const Eigen::Vector2d offset = (m.goal.position - m.start.position).head<2>();
        const double half = std::asin(m.goal.tolerance / offset.norm());
        const double off = std::acos(std::clamp(c.dot(offset) / (c.norm() * offset.norm()), -1.0, 1.0));
        if (off <= half)
            return 0.0;
        return off < half + pi / 2.0 ? c.norm() * std::sin(off - half) : c.norm();
    }

    /** Hotel load over the least time in which the progress along the bearing can cover the distance. */
    double hotelBound(const Mission &m, double top)
    {
        const Eigen::Vector2d c = m.flow->velocity(m.start.position, m.departureTime).head<2>();
        const Eigen::Vector2d offset = (m.goal.position - m.start.position).head<2>();
        const double along = c.dot(offset.normalized()) + top;
        return m.energyModel().coefficients().hotelW * (offset.norm() - m.goal.tolerance) / along;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(solved_where_reachable_and_refused_with_a_proof_where_not)
{
    int solved = 0, refused = 0;
    for (double speed : {0.3, 0.5})
        for (int compass = 0; compass < 360; compass += 45)
            for (unsigned long seed = 1; seed <= 5; ++seed)
            {
                const Mission m = mission(speed, compass, seed);
                const double top = topHorizontalSpeed(m.glider);
                const double gap = gapToGoalCone(m);
                BOOST_TEST_CONTEXT(speed << " m/s towards " << compass << " deg, seed " << seed << " (gap " << gap
                                         << " m/s, top speed " << top << " m/s)")
                {
                    if (gap >= top * 1.01)
                    {
                        // An unreachable goal is a verdict on the mission, not a bad input: a plan that says why.
                        const Plan refusedPlan = solveMission(m);
                        BOOST_TEST(!refusedPlan.solved);
                        BOOST_TEST(refusedPlan.failureReason.rfind("goal unreachable: the current is stronger", 0) == 0,
                                   refusedPlan.failureReason);
                        ++refused;
                        continue;
                    }
                    // Between the two a proof with the planner's 1 % margin could go either way; none of these
                    // cases lies there.
                    BOOST_REQUIRE(gap < top);
                    const Plan plan = solveMission(m);
                    BOOST_TEST_REQUIRE(plan.solved, plan.failureReason);
                    const PlanCheckReport check = checkMissionPlan(plan, m);
                    BOOST_TEST(check.ok(), check.summary());
                    BOOST_TEST(plan.energy.total() >= hotelBound(m, top));
                    ++solved;
                }
            }
    BOOST_TEST_MESSAGE(solved << " solved, " << refused << " refused");
    // 0.3 m/s is below the top speed, so every direction is reachable; 0.5 m/s allows only the two within about
    // 45 deg of the bearing (towards 180 and 225 deg).
    BOOST_TEST(solved == 5 * (8 + 2));
    BOOST_TEST(refused == 5 * 6);
}
