// Velocity look-ups per second on the bundled HYCOM-layout forecast (geographic grid through the fast lon/lat
// mapping), next to the analytic taylor_green and to a local-metre grid of the same shape, in the same run.
// Usage: bench_flow [queries]   (default 2000000)
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"

using namespace ompl::glider;

namespace
{
    struct Query
    {
        Eigen::Vector3d p;
        double t;
    };

    /** Best of three passes, in queries per second; the checksum keeps the work from being optimised away. */
    template <typename F>
    double rate(const std::vector<Query> &queries, F &&f, double &checksum)
    {
        double best = 0.0;
        for (int pass = 0; pass < 3; ++pass)
        {
            const auto start = std::chrono::steady_clock::now();
            double sum = 0.0;
            for (const Query &q : queries)
                sum += f(q);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            checksum += sum;
            best = std::max(best, static_cast<double>(queries.size()) / seconds);
        }
        return best;
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 2000000;
    const GeoFrame frame(152.5, -33.23);  // Newcastle, the default mission's start
    NetcdfFlowOptions options;
    options.path = std::string(OMPL_GLIDER_SOURCE_DIR) + "/data/eac_hycom.nc";
    const auto loadStart = std::chrono::steady_clock::now();
    const auto hycom = std::dynamic_pointer_cast<GriddedFlow>(loadNetcdfFlow(options, frame));
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();
    const auto tg = makeAnalyticFlow("taylor_green", {});

    // The same grid shape on local metres (no lon/lat mapping), to separate the mapping's cost.
    GriddedFlow::Grid g;
    g.times = hycom->times();
    g.depths = hycom->depths();
    for (std::size_t i = 0; i < hycom->ys().size(); ++i)
        g.ys.push_back(5527.0 * static_cast<double>(i));
    for (std::size_t i = 0; i < hycom->xs().size(); ++i)
        g.xs.push_back(3255.0 * static_cast<double>(i));
    const std::size_t total = g.times.size() * g.depths.size() * g.ys.size() * g.xs.size();
    g.u.assign(total, 0.3f);
    g.v.assign(total, -0.2f);
    const GriddedFlow local(g);

    // Queries over the Newcastle-Sydney region (about 150 x 170 km), 0-900 m, the first 14 days.
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(-90e3, 60e3), uy(-120e3, 50e3), uz(0.0, 900.0), ut(0.0, 14 * 86400.0);
    std::vector<Query> queries(n), localQueries(n), track(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        queries[i] = {{ux(rng), uy(rng), uz(rng)}, ut(rng)};
        // The same region size on the local grid.
        localQueries[i] = {{queries[i].p.x() + 90e3, queries[i].p.y() + 120e3, queries[i].p.z()}, queries[i].t};
    }
    // Along-track queries, as a shot's integrator makes them: glides of 2000 steps of 60 s at ~1 m/s with a
    // sawtooth in depth, each from a random start.
    for (std::size_t i = 0; i < n; ++i)
    {
        if (i % 2000 == 0)
            track[i] = {queries[i].p, queries[i].t * 13.0 / 14.0};  // ends within the 15-day window
        else
        {
            const Query &prev = track[i - 1];
            const double phase = static_cast<double>(i % 2000) / 2000.0;
            track[i] = {prev.p + Eigen::Vector3d(45.0, -40.0, (phase < 0.5 ? 1 : -1) * 20.0), prev.t + 60.0};
            track[i].p.z() = std::clamp(track[i].p.z(), 0.0, 990.0);
        }
    }
    double checksum = 0.0;
    const double tgRate = rate(
        queries, [&](const Query &q) { return tg->velocity(q.p, q.t).x(); }, checksum);
    const double hycomRate = rate(
        queries, [&](const Query &q) { return hycom->velocity(q.p, q.t).x(); }, checksum);
    const double landRate = rate(
        queries, [&](const Query &q) { return hycom->isLand(q.p) ? 1.0 : 0.0; }, checksum);
    const double trackRate = rate(
        track, [&](const Query &q) { return hycom->velocity(q.p, q.t).x(); }, checksum);
    const double tgTrackRate = rate(
        track, [&](const Query &q) { return tg->velocity(q.p, q.t).x(); }, checksum);
    const double mappingRate = rate(
        queries, [&](const Query &q) { return hycom->mapping()->toGrid(q.p.x(), q.p.y()).x(); }, checksum);
    const double localRate = rate(
        localQueries, [&](const Query &q) { return local.velocity(q.p, q.t).x(); }, checksum);

    std::printf("bench_flow: %zu random queries (x, y, z, t), best of 3 passes, one thread\n", n);
    std::printf("  load eac_hycom.nc (101 x 181 x 7 x 16)      %8.3f s\n", loadSeconds);
    std::printf("  taylor_green velocity (baseline)            %8.2f M/s\n", tgRate / 1e6);
    std::printf("  eac_hycom.nc velocity (lon/lat grid)        %8.2f M/s   ratio to taylor_green %.3f\n",
                hycomRate / 1e6, hycomRate / tgRate);
    std::printf("  eac_hycom.nc isLand                         %8.2f M/s   ratio to taylor_green %.3f\n",
                landRate / 1e6, landRate / tgRate);
    std::printf("  along-track: taylor_green velocity           %8.2f M/s\n", tgTrackRate / 1e6);
    std::printf("  along-track: eac_hycom.nc velocity          %8.2f M/s   ratio to taylor_green %.3f\n",
                trackRate / 1e6, trackRate / tgTrackRate);
    std::printf("  lon/lat mapping alone (table + Newton step) %8.2f M/s\n", mappingRate / 1e6);
    std::printf("  same grid on local metres velocity          %8.2f M/s   ratio to taylor_green %.3f\n",
                localRate / 1e6, localRate / tgRate);
    std::printf("  (checksum %g)\n", checksum);
    return 0;
}
