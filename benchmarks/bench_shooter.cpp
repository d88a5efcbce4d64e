// Shooting-method benchmark: Newton (default) against the thesis's lookup table on the same random targets, in the
// same run. Reports shots per second, feasibility and the end-point residual distribution, and their ratios. Then
// Newton in the bundled forecast (data/eac_hycom.nc) by the gridded flow's fast lookup against its reference lookup,
// in the same run.
//
//   bench_shooter [targets-per-flow (default 100)] [seed (default 1)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/steer/TrimShooter.hpp"

using namespace ompl::glider;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    struct Case
    {
        VehicleState from;
        Eigen::Vector3d target;
    };

    // Random connections of up to 1 km, at elevations of 3-45 deg, from a node whose heading and glide angle are
    // those of the straight line (so that the change limits rarely decide).
    std::vector<Case> makeCases(const GliderModel &model, int count, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Case> cases;
        for (int i = 0; i < count; ++i)
        {
            Case c;
            c.from.position = {-800.0 + 1600.0 * unit(rng), -800.0 + 1600.0 * unit(rng), 50.0 + 200.0 * unit(rng)};
            const double bearing = -kPi + 2.0 * kPi * unit(rng);
            const double horizontal = 100.0 + 850.0 * unit(rng);
            const double elevation = (3.0 + 42.0 * unit(rng)) * kPi / 180.0 * (unit(rng) < 0.5 ? -1.0 : 1.0);
            const double up =
                std::clamp(horizontal * std::tan(elevation), c.from.position.z() - 400.0, c.from.position.z());
            c.target =
                c.from.position + Eigen::Vector3d(horizontal * std::cos(bearing), horizontal * std::sin(bearing), -up);
            const double gamma = std::clamp(elevation, -0.6, 0.6);
            const double signedGamma = std::abs(gamma) < model.glideAngleMin() ? -0.2 : gamma;
            c.from.attitude = {signedGamma, bearing, model.ballastFor(signedGamma)};
            cases.push_back(c);
        }
        return cases;
    }

    // Planner-like node pairs: random positions 0-1.1 km apart and random node attitudes, so that the change limits
    // reject most of them, as in trim-based FMT*'s all-pairs connection attempts.
    std::vector<Case> makeNodePairs(const GliderModel &model, int count, unsigned seed)
    {
        std::mt19937_64 rng(seed + 1000u);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Case> cases;
        for (int i = 0; i < count; ++i)
        {
            Case c;
            c.from.position = {-400.0 + 800.0 * unit(rng), -400.0 + 800.0 * unit(rng), 400.0 * unit(rng)};
            c.target = {-400.0 + 800.0 * unit(rng), -400.0 + 800.0 * unit(rng), 400.0 * unit(rng)};
            const double magnitude =
                model.glideAngleMin() + (model.glideAngleMax() - model.glideAngleMin()) * unit(rng);
            const double gamma = unit(rng) < 0.5 ? -magnitude : magnitude;
            c.from.attitude = {gamma, -kPi + 2.0 * kPi * unit(rng), model.ballastFor(gamma)};
            cases.push_back(c);
        }
        return cases;
    }

    double percentile(std::vector<double> values, double q)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const double index = q * (values.size() - 1);
        const std::size_t lo = static_cast<std::size_t>(std::floor(index));
        const std::size_t hi = std::min(values.size() - 1, lo + 1);
        return values[lo] + (index - lo) * (values[hi] - values[lo]);
    }

    struct Run
    {
        std::vector<Shot> shots;
        double seconds{0.0};
        int repetitions{1};
        double shotsPerSecond() const { return shots.size() * repetitions / seconds; }
    };

    Run run(const TrimShooter &shooter, const std::vector<Case> &cases, double minSeconds)
    {
        Run r;
        const auto begin = std::chrono::steady_clock::now();
        r.repetitions = 0;
        do
        {
            r.shots.clear();
            for (const auto &c : cases)
                r.shots.push_back(shooter.shoot(c.from, c.target, 0.0));
            ++r.repetitions;
            r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        } while (r.seconds < minSeconds);
        return r;
    }

    void printResiduals(const char *label, const std::vector<double> &residuals)
    {
        std::printf("    %-34s n=%3zu  median %.3g m  p95 %.3g m  max %.3g m\n", label, residuals.size(),
                    percentile(residuals, 0.5), percentile(residuals, 0.95),
                    residuals.empty() ? std::nan("") : *std::max_element(residuals.begin(), residuals.end()));
    }
}  // namespace

int main(int argc, char **argv)
{
    const int count = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
    const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
    const GliderModel model;
    const EnergyModel energy(model);
    const std::vector<Case> cases = makeCases(model, count, seed);

    struct Flow
    {
        std::string label;
        FlowFieldPtr field;
    };
    const std::vector<Flow> flows = {
        {"none", makeAnalyticFlow("none", {})},
        {"uniform [0.2, -0.1, 0]", makeAnalyticFlow("uniform", {{"velocity", {0.2, -0.1, 0.0}}})},
        {"depth_decaying [0.3, 0.1] D=150",
         makeAnalyticFlow("depth_decaying", {{"surface_velocity", {0.3, 0.1}}, {"decay_depth", {150.0}}})},
        {"taylor_green U=0.4 L=700", makeAnalyticFlow("taylor_green", {{"speed", {0.4}}, {"cell_size", {700.0}}})},
    };

    std::printf("bench_shooter: %d random targets per flow (<= 1 km), seed %u, lookup table 30 x 72\n", count, seed);
    double totalNewton = 0.0, totalLookup = 0.0;
    for (const auto &flow : flows)
    {
        ShooterSettings newtonSettings;
        ShooterSettings lookupSettings;
        lookupSettings.method = ShotMethod::Lookup;
        const TrimShooter newton(model, energy, flow.field, nullptr, newtonSettings);
        const TrimShooter lookup(model, energy, flow.field, nullptr, lookupSettings);
        const Run n = run(newton, cases, 1.0);
        const Run l = run(lookup, cases, 0.0);
        totalNewton += n.seconds / n.repetitions;
        totalLookup += l.seconds / l.repetitions;

        std::vector<double> newtonOk, lookupOnNewtonOk, lookupAll;
        int newtonFeasible = 0, lookupFeasible = 0;
        for (std::size_t i = 0; i < cases.size(); ++i)
        {
            if (n.shots[i].feasible())
            {
                ++newtonFeasible;
                newtonOk.push_back(n.shots[i].residual);
                if (!l.shots[i].trajectory.empty())
                    lookupOnNewtonOk.push_back(l.shots[i].residual);
            }
            if (l.shots[i].feasible())
                ++lookupFeasible;
            if (!l.shots[i].trajectory.empty())
                lookupAll.push_back(l.shots[i].residual);
        }
        std::printf("\n  flow %s\n", flow.label.c_str());
        std::printf("    newton: %8.1f shots/s  feasible %3d / %zu\n", n.shotsPerSecond(), newtonFeasible,
                    cases.size());
        std::printf("    lookup: %8.1f shots/s  feasible %3d / %zu (residual <= 0.1 m)\n", l.shotsPerSecond(),
                    lookupFeasible, cases.size());
        printResiduals("newton, feasible shots", newtonOk);
        printResiduals("lookup, same targets", lookupOnNewtonOk);
        printResiduals("lookup, every target", lookupAll);
        std::printf("    ratio newton/lookup: speed x%.1f, median residual x%.2g\n",
                    n.shotsPerSecond() / l.shotsPerSecond(),
                    percentile(newtonOk, 0.5) / percentile(lookupOnNewtonOk, 0.5));
    }
    std::printf("\n  all flows: newton %.3f s, lookup %.3f s per pass over the targets (speed-up x%.1f)\n", totalNewton,
                totalLookup, totalLookup / totalNewton);

    // Newton on planner-like pairs, against Newton on the aligned targets above, in the same flow.
    const FlowFieldPtr gyre = flows.back().field;
    const TrimShooter newton(model, energy, gyre, nullptr);
    const std::vector<Case> pairs = makeNodePairs(model, 4 * count, seed);
    const Run aligned = run(newton, cases, 1.0);
    const Run planner = run(newton, pairs, 1.0);
    int byStatus[5] = {0, 0, 0, 0, 0};
    for (const auto &shot : planner.shots)
        ++byStatus[static_cast<int>(shot.status)];
    std::printf("\n  planner-like node pairs in %s (random attitudes, default change limits), newton only:\n",
                flows.back().label.c_str());
    std::printf("    %zu pairs: ok %d, angle_limits %d, unreachable %d\n", pairs.size(), byStatus[0], byStatus[2],
                byStatus[1]);
    std::printf("    %.1f shots/s against %.1f on the aligned targets (x%.2f)\n", planner.shotsPerSecond(),
                aligned.shotsPerSecond(), planner.shotsPerSecond() / aligned.shotsPerSecond());

    // The same targets around the default mission's start in the bundled forecast, with Newton, by the flow's
    // reference lookup and by its fast one: the shots must agree, only their rate changes.
    NetcdfFlowOptions options;
    options.path = std::string(OMPL_GLIDER_SOURCE_DIR) + "/data/eac_hycom.nc";
    const auto fast = std::dynamic_pointer_cast<const GriddedFlow>(loadNetcdfFlow(options, GeoFrame(152.5, -33.23)));
    const auto reference = std::make_shared<const GriddedFlow>(*fast, GriddedFlow::Lookup::Reference);
    const Run byReference = run(TrimShooter(model, energy, reference, nullptr), cases, 1.0);
    const Run byFast = run(TrimShooter(model, energy, fast, nullptr), cases, 1.0);
    int feasibleReference = 0, feasibleFast = 0;
    double endDifference = 0.0;
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        feasibleReference += byReference.shots[i].feasible() ? 1 : 0;
        feasibleFast += byFast.shots[i].feasible() ? 1 : 0;
        if (!byReference.shots[i].trajectory.empty() && !byFast.shots[i].trajectory.empty())
            endDifference = std::max(
                endDifference, (byReference.shots[i].trajectory.back().p - byFast.shots[i].trajectory.back().p).norm());
    }
    std::printf("\n  flow eac_hycom.nc (lon/lat forecast, from (152.5, -33.23) at t = 0), newton:\n");
    std::printf("    reference lookup: %8.1f shots/s  feasible %3d / %zu\n", byReference.shotsPerSecond(),
                feasibleReference, cases.size());
    std::printf("    fast lookup:      %8.1f shots/s  feasible %3d / %zu\n", byFast.shotsPerSecond(), feasibleFast,
                cases.size());
    std::printf("    ratio fast/reference: x%.2f; largest end-point difference %.2g m\n",
                byFast.shotsPerSecond() / byReference.shotsPerSecond(), endDifference);
    return 0;
}
