// Velocity and isLand look-ups per second on the bundled HYCOM-layout forecast (geographic grid), by the fast lookup
// against the reference (the mapping's exact inverse and a per-corner stencil, the path before the fast one) in the
// same run, with the analytic taylor_green and a local-metre grid of the same shape beside them.
// Usage: bench_flow [queries]   (default 2000000)
#include <algorithm>
#include <chrono>
#include <cstdio>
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

    /** The reference's and the fast lookup's rates of one kind of query, and the largest difference of results. */
    struct Comparison
    {
        double reference{0.0}, fast{0.0}, maxDifference{0.0};
    };

    template <typename F>
    Comparison compare(const std::vector<Query> &queries, const GriddedFlow &reference, const GriddedFlow &fast, F &&f,
                       double &checksum)
    {
        Comparison c;
        c.reference = rate(
            queries, [&](const Query &q) { return f(reference, q); }, checksum);
        c.fast = rate(
            queries, [&](const Query &q) { return f(fast, q); }, checksum);
        for (const Query &q : queries)
            c.maxDifference = std::max(c.maxDifference, std::abs(f(reference, q) - f(fast, q)));
        return c;
    }

    void print(const char *label, const Comparison &c)
    {
        std::printf("  %-38s %8.2f %8.2f   x%5.2f   %.2g\n", label, c.reference / 1e6, c.fast / 1e6,
                    c.fast / c.reference, c.maxDifference);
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
    const GriddedFlow hycomReference(*hycom, GriddedFlow::Lookup::Reference);
    const auto tg = makeAnalyticFlow("taylor_green", {});
    const auto &geographic = dynamic_cast<const GeographicMapping &>(*hycom->mapping());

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
    const GriddedFlow localReference(local, GriddedFlow::Lookup::Reference);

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
    auto speed = [](const GriddedFlow &flow, const Query &q) { return flow.velocity(q.p, q.t).norm(); };
    auto land = [](const GriddedFlow &flow, const Query &q) { return flow.isLand(q.p) ? 1.0 : 0.0; };
    double checksum = 0.0;
    const double tgRate = rate(
        queries, [&](const Query &q) { return tg->velocity(q.p, q.t).x(); }, checksum);
    const Comparison random = compare(queries, hycomReference, *hycom, speed, checksum);
    const Comparison randomLand = compare(queries, hycomReference, *hycom, land, checksum);
    const Comparison along = compare(track, hycomReference, *hycom, speed, checksum);
    const Comparison alongLand = compare(track, hycomReference, *hycom, land, checksum);
    const Comparison localRandom = compare(localQueries, localReference, local, speed, checksum);
    Comparison mapping;
    mapping.reference = rate(
        queries, [&](const Query &q) { return geographic.toGrid(q.p.x(), q.p.y()).x(); }, checksum);
    mapping.fast = rate(
        queries, [&](const Query &q) { return geographic.toGridTabulated(q.p.x(), q.p.y()).x(); }, checksum);
    for (const Query &q : queries)
        mapping.maxDifference = std::max(
            mapping.maxDifference,
            (geographic.toGrid(q.p.x(), q.p.y()) - geographic.toGridTabulated(q.p.x(), q.p.y())).cwiseAbs().maxCoeff());

    std::printf("bench_flow: %zu queries (x, y, z, t), best of 3 passes, one thread\n", n);
    std::printf("  load eac_hycom.nc (101 x 181 x 7 x 16)  %8.3f s\n", loadSeconds);
    std::printf("  taylor_green velocity (analytic)        %8.2f M/s\n", tgRate / 1e6);
    std::printf("  %-38s %8s %8s   %6s   %s\n", "eac_hycom.nc look-up, M/s", "old", "new", "ratio", "max |new - old|");
    print("velocity |v| (m/s), random", random);
    print("isLand, random", randomLand);
    print("velocity |v| (m/s), along-track", along);
    print("isLand, along-track", alongLand);
    print("lon/lat mapping alone (deg), random", mapping);
    print("same grid on local metres |v|, random", localRandom);
    std::printf("  (checksum %g)\n", checksum);
    return 0;
}
