// TrimShooter against oracles: the still-water and uniform-flow closed forms solved independently here, an
// independent fixed-step RK4 re-integration of every feasible shot in non-uniform flows, and hand-built impossible
// targets with their expected reasons.
#define BOOST_TEST_MODULE trim_shooter
#include <boost/test/unit_test.hpp>
#include "SteerTestSupport.hpp"
#include "ompl_glider/env/Environment.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

#include <memory>
#include <thread>
#include <vector>

using namespace ompl::glider;
using namespace steer_test;

namespace
{
    constexpr double kDeg = kPi / 180.0;

    std::string statusName(ShotStatus status)
    {
        return toString(status);
    }

    ShooterSettings wideOpen()
    {
        // The accuracy tests are about reaching the target; the change limits get their own test.
        ShooterSettings settings;
        settings.maxGlideChange = 2.0 * kPi;
        settings.maxHeadingChange = 2.0 * kPi;
        return settings;
    }

    VehicleState state(const Eigen::Vector3d &p, double gamma, double heading, const GliderModel &model)
    {
        VehicleState s;
        s.position = p;
        s.attitude = {gamma, heading, model.ballastFor(gamma)};
        return s;
    }

    Eigen::Vector3d xyzVelocity(const GliderModel &model, const Attitude &trim)
    {
        const Eigen::Vector3d w = model.waterVelocity(trim);
        return {w.x(), w.y(), -w.z()};
    }

    // Random target within 1 km of the start, at a glide elevation of 3-60 deg either way, depth kept in [0, 400].
    Eigen::Vector3d randomTarget(Random &random, const Eigen::Vector3d &start)
    {
        const double bearing = random.uniform(-kPi, kPi);
        const double horizontal = random.uniform(50.0, 900.0);
        double climb = std::tan(random.uniform(3.0, 60.0) * kDeg) * horizontal * (random.uniform(0, 1) < 0.5 ? -1 : 1);
        climb = std::clamp(climb, start.z() - 400.0, start.z());  // up is -z
        return start + Eigen::Vector3d(horizontal * std::cos(bearing), horizontal * std::sin(bearing), -climb);
    }

    struct Tally
    {
        int shots{0};
        int feasible{0};
    };

    // Every feasible shot: residual within tolerance, trim within the limits, and an independent RK4 of the
    // reported trim and duration lands within tolerance of the target.
    void checkFeasible(const TrimShooter &shooter, const VehicleState &from, const Eigen::Vector3d &target,
                       const Shot &shot, double t0)
    {
        const GliderModel &model = shooter.model();
        BOOST_TEST(shot.residual <= shooter.settings().tolerance);
        BOOST_TEST(model.admitsSteadyGlide(shot.trim.glideAngle, shot.trim.ballast));
        BOOST_TEST((shot.trajectory.back().p - target).norm() <= shooter.settings().tolerance);
        BOOST_TEST(shot.trajectory.front().p == from.position);
        BOOST_TEST(std::abs(shot.trajectory.back().t - (t0 + shot.duration)) <= 1e-9);
        const Eigen::Vector3d end =
            rk4(*shooter.flow(), model.waterVelocity(shot.trim), from.position, t0, shot.duration, 0.25);
        BOOST_TEST((end - target).norm() <= shooter.settings().tolerance);
        // Eq. 4.4: climb empty to a shallower target, dive full otherwise.
        BOOST_TEST(shot.trim.ballast == model.ballastFor(target.z() < from.position.z() ? 1.0 : -1.0));
        const EnergyBreakdown expected = shooter.energyModel().edge(from.attitude, shot.trim, shot.trim,
                                                                    from.position.z(), target.z(), shot.duration);
        BOOST_TEST(std::abs(shot.energy.total() - expected.total()) <= 1e-9);
    }

    Tally randomShots(const TrimShooter &shooter, unsigned long long seed, int count, double extent)
    {
        Random random(seed);
        Tally tally;
        for (int i = 0; i < count; ++i)
        {
            const Eigen::Vector3d start(random.uniform(-extent, extent), random.uniform(-extent, extent),
                                        random.uniform(0.0, 300.0));
            const double gamma = random.uniform(0, 1) < 0.5 ? -0.3 : 0.3;
            const VehicleState from = state(start, gamma, random.uniform(-kPi, kPi), shooter.model());
            const Eigen::Vector3d target = randomTarget(random, start);
            const double t0 = random.uniform(0.0, 1000.0);
            const Shot shot = shooter.shoot(from, target, t0);
            ++tally.shots;
            if (shot.feasible())
            {
                ++tally.feasible;
                checkFeasible(shooter, from, target, shot, t0);
            }
            else
                BOOST_TEST((shot.status == ShotStatus::Unreachable || shot.status == ShotStatus::AngleLimits),
                           statusName(shot.status));
        }
        BOOST_TEST_MESSAGE(shooter.flow()->typeName()
                           << ": " << tally.feasible << " of " << tally.shots << " random targets feasible");
        return tally;
    }

    // Independent uniform-flow oracle, parametrised by the glide angle rather than the duration: for each gamma
    // the vertical balance fixes T = up / (V sin(gamma) + w), and the horizontal one must then hold:
    // |delta_h / T - c_h| = V cos(gamma). Returns the smallest T of all roots on a fine gamma grid (0 if none).
    double uniformOracle(const GliderModel &model, const Eigen::Vector3d &deltaXyz, const Eigen::Vector3d &current,
                         double maxDuration, double &gammaOut)
    {
        const double up = -deltaXyz.z();
        const double sign = up > 0.0 ? 1.0 : -1.0;
        const double ballast = model.ballastFor(sign);
        const Eigen::Vector2d dh = deltaXyz.head<2>();
        const auto duration = [&](double gamma)
        { return up / (*model.glideSpeed(gamma, ballast) * std::sin(gamma) + current.z()); };
        const auto mismatch = [&](double gamma)
        {
            const double v = *model.glideSpeed(gamma, ballast);
            return (dh / duration(gamma) - current.head<2>()).norm() - v * std::cos(gamma);
        };
        double best = 0.0;
        const int n = 20000;
        for (int i = 0; i < n; ++i)
        {
            double a = sign * (model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * i / n);
            double b = sign * (model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * (i + 1) / n);
            if (!(duration(a) > 0.0) || !(duration(b) > 0.0))
                continue;
            const double fa = mismatch(a), fb = mismatch(b);
            if ((fa > 0.0) == (fb > 0.0))
                continue;
            for (int k = 0; k < 100; ++k)
            {
                const double m = 0.5 * (a + b);
                ((mismatch(m) > 0.0) == (fa > 0.0) ? a : b) = m;
            }
            const double t = duration(0.5 * (a + b));
            if (t <= maxDuration && (best == 0.0 || t < best))
            {
                best = t;
                gammaOut = 0.5 * (a + b);
            }
        }
        return best;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(still_water_is_the_closed_form_exactly)
{
    const GliderModel model;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()),
                              nullptr, wideOpen());
    Random random(11);
    int feasible = 0;
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d start(random.uniform(-500, 500), random.uniform(-500, 500), random.uniform(0, 300));
        const Eigen::Vector3d target = randomTarget(random, start);
        const VehicleState from = state(start, -0.2, 0.0, model);
        const Shot shot = shooter.shoot(from, target, 0.0);
        // In still water the glide points straight at the target: gamma is the elevation, phi the bearing and T
        // the distance over V_G(gamma).
        const Eigen::Vector3d d = target - start;
        const double elevation = std::atan2(-d.z(), d.head<2>().norm());
        if (std::abs(elevation) < model.glideAngleMin() || std::abs(elevation) > model.glideAngleMax())
        {
            BOOST_TEST(statusName(shot.status) == statusName(ShotStatus::AngleLimits));
            continue;
        }
        const double duration = d.norm() / *model.glideSpeed(elevation, model.ballastFor(elevation));
        if (duration > shooter.settings().maxDuration)
        {
            BOOST_TEST(statusName(shot.status) == statusName(ShotStatus::Unreachable));
            continue;
        }
        BOOST_REQUIRE(shot.feasible());
        ++feasible;
        BOOST_TEST(std::abs(shot.trim.glideAngle - elevation) <= 1e-10);
        BOOST_TEST(std::abs(wrapAngle(shot.trim.heading - std::atan2(d.y(), d.x()))) <= 1e-10);
        BOOST_TEST(std::abs(shot.duration - duration) <= 1e-8 * duration);
        BOOST_TEST(shot.residual <= 1e-8);
        BOOST_TEST(shot.trim.ballast == model.ballastFor(elevation));
    }
    BOOST_TEST(feasible >= 100);
}

BOOST_AUTO_TEST_CASE(uniform_flow_is_the_closed_form)
{
    const GliderModel model;
    Random random(5);
    int feasible = 0, compared = 0;
    for (int i = 0; i < 60; ++i)
    {
        const Eigen::Vector3d current(random.uniform(-0.4, 0.4), random.uniform(-0.4, 0.4),
                                      random.uniform(-0.01, 0.01));
        const TrimShooter shooter(model, EnergyModel(model), std::make_shared<UniformFlow>(current), nullptr,
                                  wideOpen());
        const Eigen::Vector3d start(0.0, 0.0, 200.0);
        const Eigen::Vector3d target = randomTarget(random, start);
        const Shot shot = shooter.shoot(state(start, 0.3, 0.0, model), target, 0.0);
        double gamma = 0.0;
        const double oracle = uniformOracle(model, target - start, current, shooter.settings().maxDuration, gamma);
        if (oracle == 0.0)
        {
            BOOST_TEST(!shot.feasible());
            continue;
        }
        ++compared;
        BOOST_REQUIRE(shot.feasible());
        ++feasible;
        BOOST_TEST(std::abs(shot.duration - oracle) <= 1e-6 * oracle);
        BOOST_TEST(std::abs(shot.trim.glideAngle - gamma) <= 1e-6);
        // The glide in a uniform current is a straight line: (v_water + c) T = delta.
        const Eigen::Vector3d c(current.x(), current.y(), -current.z());
        BOOST_TEST(((xyzVelocity(model, shot.trim) + c) * shot.duration - (target - start)).norm() <= 1e-6);
        BOOST_TEST(shot.residual <= 1e-6);
    }
    BOOST_TEST(compared >= 30);
    BOOST_TEST(feasible == compared);
}

BOOST_AUTO_TEST_CASE(depth_decaying_current_random_targets)
{
    const GliderModel model;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<DepthDecayingFlow>(0.35, -0.2, 250.0),
                              nullptr, wideOpen());
    const Tally tally = randomShots(shooter, 21, 150, 1000.0);
    BOOST_TEST(tally.feasible >= tally.shots * 6 / 10);
}

BOOST_AUTO_TEST_CASE(taylor_green_gyre_random_targets)
{
    const GliderModel model;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<TaylorGreenFlow>(0.4, 700.0), nullptr,
                              wideOpen());
    const Tally tally = randomShots(shooter, 33, 150, 1500.0);
    BOOST_TEST(tally.feasible >= tally.shots * 6 / 10);
}

BOOST_AUTO_TEST_CASE(impossible_targets_have_the_right_reason)
{
    const GliderModel model;
    const EnergyModel energy(model);
    const auto still = std::make_shared<UniformFlow>(Eigen::Vector3d::Zero());
    const TrimShooter calm(model, energy, still, nullptr, wideOpen());
    const VehicleState from = state({0, 0, 100}, -0.2, 0.0, model);
    // Too steep (80 deg) and too shallow (2 deg) for the glide-angle limits.
    BOOST_TEST(statusName(calm.shoot(from, {50, 0, 100 + 50 * std::tan(80 * kDeg)}, 0).status) == "angle_limits");
    BOOST_TEST(statusName(calm.shoot(from, {500, 0, 100 + 500 * std::tan(2 * kDeg)}, 0).status) == "angle_limits");
    // Directly below and above: a glider cannot go vertically in still water.
    BOOST_TEST(statusName(calm.shoot(from, {0, 0, 300}, 0).status) == "angle_limits");
    BOOST_TEST(statusName(calm.shoot(from, {0, 0, 20}, 0).status) == "angle_limits");
    // The start itself: a glide cannot stand still.
    BOOST_TEST(statusName(calm.shoot(from, from.position, 0).status) == "unreachable");
    // Too far for maxDuration, and beyond the reach bound.
    BOOST_TEST(statusName(calm.shoot(from, {3500, 0, 400}, 0).status) == "unreachable");
    BOOST_TEST(calm.reachBound() == calm.settings().maxDuration * model.maxSpeed());
    BOOST_TEST(statusName(calm.shoot(from, {calm.reachBound() + 1.0, 0, 100}, 0).status) == "unreachable");

    // Against a 1.5 m/s current, faster than any glide.
    const TrimShooter against(model, energy, std::make_shared<UniformFlow>(Eigen::Vector3d(1.5, 0, 0)), nullptr,
                              wideOpen());
    BOOST_TEST(statusName(against.shoot(from, {-400, 0, 200}, 0).status) == "unreachable");
    BOOST_TEST(against.shoot(from, {1600, 0, 200}, 0).feasible());  // with it, fine

    // Past the forecast window.
    const TrimShooter forecast(model, energy, std::make_shared<ForecastFlow>(Eigen::Vector3d(0.1, 0, 0), 600.0),
                               nullptr, wideOpen());
    BOOST_TEST(statusName(forecast.shoot(from, {900, 0, 300}, 0).status) == "beyond_forecast");
    BOOST_TEST(statusName(forecast.shoot(from, {100, 0, 150}, 700).status) == "beyond_forecast");
    const Shot inWindow = forecast.shoot(from, {200, 0, 150}, 0);
    BOOST_TEST(inWindow.feasible());
}

BOOST_AUTO_TEST_CASE(directly_below_with_a_current_to_stem)
{
    // A 0.3 m/s current lets the glider hold station horizontally (V cos(gamma) = 0.3) while sinking onto a target
    // straight below.
    const GliderModel model;
    ShooterSettings settings = wideOpen();
    settings.maxDuration = 20000.0;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<UniformFlow>(Eigen::Vector3d(0.3, 0, 0)),
                              nullptr, settings);
    const VehicleState from = state({0, 0, 50}, -0.2, kPi, model);
    const Shot shot = shooter.shoot(from, {0, 0, 150}, 0);
    BOOST_REQUIRE(shot.feasible());
    BOOST_TEST(std::abs(std::abs(shot.trim.heading) - kPi) <= 1e-9);
    BOOST_TEST(std::abs(*model.glideSpeed(shot.trim.glideAngle, shot.trim.ballast) * std::cos(shot.trim.glideAngle) -
                        0.3) <= 1e-9);
    BOOST_TEST(shot.residual <= 1e-6);
}

BOOST_AUTO_TEST_CASE(xz_plane_problems_stay_in_the_plane)
{
    const GliderModel model;
    auto env = std::make_shared<Environment>(Eigen::Vector3d(-2000, 0, 0), Eigen::Vector3d(2000, 0, 500));
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<DepthDecayingFlow>(0.15, 0.0, 200.0), env,
                              wideOpen());
    for (double x : {400.0, -400.0})
    {
        const VehicleState from = state({0, 0, 10}, -0.2, x > 0 ? 0.0 : kPi, model);
        const Shot shot = shooter.shoot(from, {x, 0, 90}, 0);
        BOOST_REQUIRE(shot.feasible());
        BOOST_TEST(std::abs(wrapAngle(shot.trim.heading - (x > 0 ? 0.0 : kPi))) <= 1e-9);
        for (const auto &sample : shot.trajectory)
            BOOST_TEST(std::abs(sample.p.y()) <= 1e-9);
        checkFeasible(shooter, from, {x, 0, 90}, shot, 0);
    }
}

BOOST_AUTO_TEST_CASE(collisions_are_reported)
{
    const GliderModel model;
    auto env = std::make_shared<Environment>(Eigen::Vector3d(-2000, -2000, 0), Eigen::Vector3d(1000, 2000, 500));
    IslandSpec island;
    island.center = {250, 0};
    island.semiAxes = {40, 40};
    env->addIsland(island);
    SeabedSpec seabed;
    seabed.type = SeabedType::Flat;
    seabed.depth = 300.0;
    env->setSeabed(seabed);
    const auto still = std::make_shared<UniformFlow>(Eigen::Vector3d::Zero());
    const TrimShooter shooter(model, EnergyModel(model), still, env, wideOpen());
    const VehicleState from = state({0, 0, 20}, -0.2, 0.0, model);
    BOOST_TEST(statusName(shooter.shoot(from, {500, 0, 120}, 0).status) == "collision");   // across the island
    BOOST_TEST(shooter.shoot(from, {0, 500, 120}, 0).feasible());                          // beside it
    BOOST_TEST(statusName(shooter.shoot(from, {0, 500, 320}, 0).status) == "collision");   // into the seabed
    BOOST_TEST(statusName(shooter.shoot(from, {1200, 0, 220}, 0).status) == "collision");  // out of bounds
    // The same in a gyre, where the trajectory curves.
    const TrimShooter gyre(model, EnergyModel(model), std::make_shared<TaylorGreenFlow>(0.2, 800.0), env, wideOpen());
    BOOST_TEST(statusName(gyre.shoot(from, {500, 0, 120}, 0).status) == "collision");
}

BOOST_AUTO_TEST_CASE(change_limits_at_both_ends)
{
    const GliderModel model;
    const EnergyModel energy(model);
    const TrimShooter shooter(model, energy, std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()), nullptr);
    const double mbMax = model.params().mbMax;
    // Bearing 90 deg from a node heading 0: a 90 deg turn exceeds the 45 deg limit.
    const VehicleState east = state({0, 0, 20}, -0.2, 0.0, model);
    BOOST_TEST(statusName(shooter.shoot(east, {0, 500, 120}, 0).status) == "angle_limits");
    BOOST_TEST(shooter.shoot(east, {500, 300, 120}, 0).feasible());  // 31 deg
    // Glide change: from a 0.2 rad dive to a ~45 deg climb is beyond 30 deg.
    BOOST_TEST(statusName(shooter.shoot(east, {300, 0, -280}, 0).status) == "angle_limits");

    // Node to node: the to-node's attitude is checked too, and the energy covers the chain to it.
    VehicleState to;
    to.position = {500, 0, 120};
    to.attitude = {-0.2, 0.0, mbMax};
    const Shot ok = shooter.shoot(east, to, 0);
    BOOST_REQUIRE(ok.feasible());
    const EnergyBreakdown chain = energy.edge(east.attitude, ok.trim, to.attitude, 20, 120, ok.duration);
    BOOST_TEST(std::abs(ok.energy.total() - chain.total()) <= 1e-12);
    BOOST_TEST(ok.energy.movingMass > 0.0);
    to.attitude.heading = 1.2;  // 69 deg from the trim's heading 0
    BOOST_TEST(statusName(shooter.shoot(east, to, 0).status) == "angle_limits");
    to.attitude = {0.5, 0.0, 0.0};  // climb attitude at the end of a dive: glide change 40 deg from the trim
    BOOST_TEST(statusName(shooter.shoot(east, to, 0).status) == "angle_limits");
    to.attitude = {0.2, 0.0, 0.0};  // 28 deg: allowed, and the tank is pumped out at the to-node's 120 m
    const Shot pumped = shooter.shoot(east, to, 0);
    BOOST_REQUIRE(pumped.feasible());
    BOOST_TEST(std::abs(pumped.energy.buoyancy - 9.81 * 120.0 * mbMax) <= 1e-9);
    // The to-state must be a valid node state.
    to.attitude = {0.0, 0.0, 0.0};
    BOOST_CHECK_THROW(shooter.shoot(east, to, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(lookup_table_method)
{
    const GliderModel model;
    ShooterSettings settings = wideOpen();
    settings.method = ShotMethod::Lookup;
    settings.lookupGlideAngles = 12;
    settings.lookupHeadings = 36;
    const auto still = std::make_shared<UniformFlow>(Eigen::Vector3d::Zero());
    const TrimShooter shooter(model, EnergyModel(model), still, nullptr, settings);
    const VehicleState from = state({0, 0, 20}, -0.2, 0.0, model);
    // A target on a table entry (gamma_3, phi_9) is hit exactly.
    const double gamma = -(model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * 3 / 11);
    const double phi = -kPi + 2.0 * kPi * 9 / 36;
    const Attitude entry{gamma, phi, model.ballastFor(gamma)};
    const Eigen::Vector3d onTable = from.position + 700.0 * xyzVelocity(model, entry);
    // Departing at t = 250 s: the duration is counted from the departure, not from t = 0.
    const Shot hit = shooter.shoot(from, onTable, 250.0);
    BOOST_REQUIRE(hit.feasible());
    BOOST_TEST(std::abs(hit.trim.glideAngle - gamma) <= 1e-12);
    BOOST_TEST(std::abs(hit.duration - 700.0) <= 1e-6);
    // Between entries it misses by metres and says so, while Newton hits the same target.
    const Eigen::Vector3d between = from.position + Eigen::Vector3d(433, 251, 97);
    const Shot miss = shooter.shoot(from, between, 250.0);
    BOOST_TEST(statusName(miss.status) == "unreachable");
    BOOST_TEST(miss.residual > settings.tolerance);
    BOOST_TEST(miss.residual < 60.0);
    BOOST_TEST((miss.trajectory.back().p - between).norm() == miss.residual);
    const TrimShooter newton(model, EnergyModel(model), still, nullptr, wideOpen());
    BOOST_TEST(newton.shoot(from, between, 0).feasible());
}

BOOST_AUTO_TEST_CASE(deterministic_and_thread_safe)
{
    const GliderModel model;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<TaylorGreenFlow>(0.4, 700.0), nullptr,
                              wideOpen());
    Random random(99);
    std::vector<VehicleState> froms;
    std::vector<Eigen::Vector3d> targets;
    for (int i = 0; i < 40; ++i)
    {
        const Eigen::Vector3d start(random.uniform(-800, 800), random.uniform(-800, 800), random.uniform(0, 300));
        froms.push_back(state(start, 0.3, 0.0, model));
        targets.push_back(randomTarget(random, start));
    }
    std::vector<Shot> serial;
    for (std::size_t i = 0; i < froms.size(); ++i)
        serial.push_back(shooter.shoot(froms[i], targets[i], 0.0));
    std::vector<Shot> parallel(froms.size());
    std::vector<std::thread> threads;
    for (int w = 0; w < 4; ++w)
        threads.emplace_back(
            [&, w]()
            {
                for (std::size_t i = w; i < froms.size(); i += 4)
                    parallel[i] = shooter.shoot(froms[i], targets[i], 0.0);
            });
    for (auto &thread : threads)
        thread.join();
    for (std::size_t i = 0; i < froms.size(); ++i)
    {
        BOOST_TEST(statusName(serial[i].status) == statusName(parallel[i].status));
        BOOST_TEST(serial[i].duration == parallel[i].duration);
        BOOST_TEST(serial[i].trim.heading == parallel[i].trim.heading);
        BOOST_TEST(serial[i].residual == parallel[i].residual);
    }
}

BOOST_AUTO_TEST_CASE(bad_inputs_throw)
{
    const GliderModel model;
    const TrimShooter shooter(model, EnergyModel(model), std::make_shared<UniformFlow>(Eigen::Vector3d::Zero()),
                              nullptr);
    VehicleState bad;
    bad.attitude = {0.0, 0.0, 0.0};
    BOOST_CHECK_THROW(shooter.shoot(bad, Eigen::Vector3d(100, 0, 50), 0), std::invalid_argument);
    BOOST_CHECK_THROW(shooter.shoot(state({0, 0, 0}, -0.2, 0, model), Eigen::Vector3d(std::nan(""), 0, 50), 0),
                      std::invalid_argument);
    BOOST_CHECK_THROW(TrimShooter(model, EnergyModel(model), nullptr, nullptr), std::invalid_argument);
}
