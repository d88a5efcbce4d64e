// Environment query cost on a mission-sized domain: the exact swept-segment check (FCL) against the cheap
// alternative a planner might otherwise use, point tests sampled every 10 m along each segment, measured in the same
// run. Also point clearance through FCL distance.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
#include "ompl_glider/env/Environment.hpp"

using namespace ompl::glider;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace
{
    template <typename F>
    double seconds(const F &f)
    {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
}  // namespace

int main()
{
    // 100 km x 120 km x 700 m, a 1 km bathymetry grid with a shelf, slope and ripples; islands and zones.
    const Vector3d lower(-50000, -60000, 0), upper(50000, 60000, 700);
    Environment env(lower, upper);
    SeabedSpec grid;
    grid.type = SeabedType::Grid;
    for (double x = lower.x(); x <= upper.x(); x += 1000)
        grid.gridX.push_back(x);
    for (double y = lower.y(); y <= upper.y(); y += 1000)
        grid.gridY.push_back(y);
    for (double y : grid.gridY)
        for (double x : grid.gridX)
            grid.gridDepth.push_back(900 + 700 * std::tanh((x + 20000) / 8000) +
                                     40 * std::sin(x / 3000) * std::cos(y / 4000));
    env.setSeabed(grid);
    env.setSeabedClearance(10);
    env.addIsland({Vector2d(10000, 20000), Vector2d(4000, 2000), 0.3, {}});
    env.addIsland({Vector2d(-30000, -30000), Vector2d(3000, 3000), 0.0, {}});
    IslandSpec polygon;
    polygon.polygon = {{20000, -20000}, {26000, -20000}, {26000, -14000}, {23000, -17000}, {20000, -14000}};
    env.addIsland(polygon);
    env.addZone({Vector2d(0, 0), 2500});
    env.addZone({Vector2d(-10000, 40000), 1500});

    // Trajectory-like polylines: 20 vertices, ~200 m apart horizontally, gliding between 0 and 650 m.
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<std::vector<Vector3d>> paths;
    while (paths.size() < 4000)
    {
        Vector3d p(lower.x() + 1e5 * u(rng), lower.y() + 1.2e5 * u(rng), 650 * u(rng));
        const double heading = 6.283185307179586 * u(rng), dz = 30 * (u(rng) - 0.5);
        std::vector<Vector3d> path{p};
        for (int k = 1; k < 20; ++k)
        {
            p += Vector3d(200 * std::cos(heading), 200 * std::sin(heading), dz);
            path.push_back(p);
        }
        if (env.isValid(path.front()) && env.isValid(path.back()))
            paths.push_back(path);
    }
    const std::size_t segments = paths.size() * 19;

    std::size_t sweptValid = 0, sampledValid = 0;
    const double swept = seconds(
        [&]
        {
            for (int r = 0; r < 5; ++r)
                for (const auto &path : paths)
                    sweptValid += env.isPathValid(path);
        });
    const double sampled = seconds(
        [&]
        {
            for (int r = 0; r < 5; ++r)
                for (const auto &path : paths)
                {
                    bool ok = true;
                    for (std::size_t k = 0; ok && k + 1 < path.size(); ++k)
                        for (int s = 0; ok && s <= 20; ++s)  // every 10 m of a ~200 m segment
                            ok = env.isValid(path[k] + (path[k + 1] - path[k]) * (s / 20.0));
                    sampledValid += ok;
                }
        });
    double sink = 0;
    const double clearance = seconds(
        [&]
        {
            for (const auto &path : paths)
                for (const auto &p : path)
                    sink += env.clearance(p);
        });

    const double sweptRate = 5 * segments / swept, sampledRate = 5 * segments / sampled;
    std::printf("domain: 101 x 121 grid seabed (24200 triangles), 3 islands, 2 zones; %zu polylines of 19 segments\n",
                paths.size());
    std::printf("swept segments (FCL)          : %10.0f segments/s  (%zu/%zu polylines valid)\n", sweptRate,
                sweptValid / 5, paths.size());
    std::printf("point tests every 10 m (base) : %10.0f segments/s  (%zu/%zu polylines valid)\n", sampledRate,
                sampledValid / 5, paths.size());
    std::printf("ratio swept / sampled         : %10.2f\n", sweptRate / sampledRate);
    std::printf("clearance (FCL distance)      : %10.0f points/s (checksum %.3g)\n", paths.size() * 20 / clearance,
                sink);
    return 0;
}
