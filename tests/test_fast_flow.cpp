// The fast lookup of a gridded flow against its oracle, the reference lookup (the mapping's exact inverse and a
// per-corner stencil), on the bundled HYCOM and CMEMS layouts: velocities agree to 1e-9 m/s, and every land, edge,
// depth and forecast-window decision is the same, exceptions included.
#define BOOST_TEST_MODULE fast_flow
#include <boost/test/unit_test.hpp>
#include <random>
#include <string>
#include <thread>
#include "ompl_glider/flow/FlowFactory.hpp"
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;

namespace
{
    const GeoFrame frame(152.5, -33.23);  // the default mission's start

    std::shared_ptr<const GriddedFlow> load(const std::string &file, bool hold)
    {
        NetcdfFlowOptions options;
        options.path = std::string(OMPL_GLIDER_SOURCE_DIR) + "/data/" + file;
        options.holdBeyondForecast = hold;
        const auto flow = std::dynamic_pointer_cast<const GriddedFlow>(loadNetcdfFlow(options, frame));
        BOOST_REQUIRE(flow);
        BOOST_REQUIRE(flow->lookup() == GriddedFlow::Lookup::Fast);
        return flow;
    }

    /** The outcome of one velocity query: the value, or the exception's kind and message. */
    struct Outcome
    {
        Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
        std::string error;
    };

    Outcome query(const GriddedFlow &flow, const Eigen::Vector3d &p, double t)
    {
        Outcome o;
        try
        {
            o.velocity = flow.velocity(p, t);
        }
        catch (const OutOfDomainError &e)
        {
            o.error = std::string("OutOfDomainError: ") + e.what();
        }
        return o;
    }

    /** Velocity within 1e-9 m/s (rounding in a different summation order), the same exception, the same isLand. */
    void checkSame(const GriddedFlow &fast, const GriddedFlow &reference, const Eigen::Vector3d &p, double t)
    {
        BOOST_TEST_INFO("p (" << p.x() << ", " << p.y() << ", " << p.z() << ") t " << t);
        const Outcome a = query(fast, p, t), b = query(reference, p, t);
        BOOST_CHECK_EQUAL(a.error, b.error);
        BOOST_CHECK_SMALL((a.velocity - b.velocity).cwiseAbs().maxCoeff(), 1e-9);
        BOOST_CHECK_EQUAL(fast.isLand(p), reference.isLand(p));
    }

    /** Random points over the coverage and 20 km beyond it, above the surface to below the last layer, from a day
        before the window to a day after it; then the nodes, the grid lines and just inside and outside the edges. */
    void checkAgainstReference(const std::string &file, bool hold)
    {
        BOOST_TEST_CONTEXT(file << (hold ? " (hold)" : " (error beyond the window)"))
        {
            const auto fast = load(file, hold);
            const GriddedFlow reference(*fast, GriddedFlow::Lookup::Reference);
            BOOST_REQUIRE(reference.lookup() == GriddedFlow::Lookup::Reference);
            const FlowExtent extent = fast->extent();
            const auto [t0, t1] = fast->timeWindow();
            std::mt19937_64 rng(7);
            std::uniform_real_distribution<double> ux(extent.lower.x() - 20e3, extent.upper.x() + 20e3),
                uy(extent.lower.y() - 20e3, extent.upper.y() + 20e3), uz(-10.0, fast->depths().back() + 100.0),
                ut(t0 - 86400.0, t1 + 86400.0);
            int land = 0, water = 0, beyond = 0;
            for (int i = 0; i < 200000; ++i)
            {
                const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
                const double t = ut(rng);
                checkSame(*fast, reference, p, t);
                (fast->isLand(p) ? land : water) += 1;
                beyond += (t < t0 || t > t1) ? 1 : 0;
            }
            BOOST_TEST_MESSAGE(file << ": " << water << " water, " << land << " land, " << beyond
                                    << " beyond the window");
            BOOST_CHECK_GT(land, 1000);
            BOOST_CHECK_GT(water, 1000);

            // Nodes and the midpoints of the grid lines between them, where the stencil snaps, and points a
            // millionth of a cell either side of the grid's edges.
            const auto &xs = fast->xs();
            const auto &ys = fast->ys();
            const auto &mapping = *fast->mapping();
            std::uniform_int_distribution<std::size_t> ix(0, xs.size() - 2), iy(0, ys.size() - 2),
                iz(0, fast->depths().size() - 1);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            for (int i = 0; i < 20000; ++i)
            {
                const std::size_t a = ix(rng), b = iy(rng), c = iz(rng);
                const double t = t0 + unit(rng) * (t1 - t0);
                const double z = fast->depths()[c];
                const double f = unit(rng);
                for (const Eigen::Vector2d &q :
                     {mapping.toLocal(xs[a], ys[b]), mapping.toLocal(xs[a] + f * (xs[a + 1] - xs[a]), ys[b]),
                      mapping.toLocal(xs[a], ys[b] + f * (ys[b + 1] - ys[b]))})
                    checkSame(*fast, reference, {q.x(), q.y(), z}, t);
            }
            for (int i = 0; i < 2000; ++i)
            {
                const double f = unit(rng), t = t0 + unit(rng) * (t1 - t0), z = uz(rng);
                const double lon = xs.front() + f * (xs.back() - xs.front()),
                             lat = ys.front() + f * (ys.back() - ys.front());
                const double dLon = 1e-6 * (xs[1] - xs[0]), dLat = 1e-6 * (ys[1] - ys[0]);
                for (const Eigen::Vector2d &q :
                     {mapping.toLocal(xs.front() - dLon, lat), mapping.toLocal(xs.front() + dLon, lat),
                      mapping.toLocal(xs.back() - dLon, lat), mapping.toLocal(xs.back() + dLon, lat),
                      mapping.toLocal(lon, ys.front() - dLat), mapping.toLocal(lon, ys.front() + dLat),
                      mapping.toLocal(lon, ys.back() - dLat), mapping.toLocal(lon, ys.back() + dLat)})
                    checkSame(*fast, reference, {q.x(), q.y(), z}, t);
            }
            // The window's ends, just inside and just outside.
            const Eigen::Vector2d q = mapping.toLocal(xs[xs.size() / 2], ys[ys.size() / 2]);
            for (double t : {t0, t1, t0 - 1e-3, t1 + 1e-3, t1 + 30 * 86400.0})
                checkSame(*fast, reference, {q.x() + 123.0, q.y() - 456.0, 50.0}, t);
            // Non-finite queries.
            const double nan = std::numeric_limits<double>::quiet_NaN();
            checkSame(*fast, reference, {nan, q.y(), 10.0}, t0);
            checkSame(*fast, reference, {q.x(), q.y(), 10.0}, nan);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(hycom_fast_lookup_matches_the_reference)
{
    checkAgainstReference("eac_hycom.nc", false);
    checkAgainstReference("eac_hycom.nc", true);
}

BOOST_AUTO_TEST_CASE(cmems_fast_lookup_matches_the_reference)
{
    checkAgainstReference("eac_cmems.nc", false);
    checkAgainstReference("eac_cmems.nc", true);
}

BOOST_AUTO_TEST_CASE(non_uniform_axes_and_land_on_local_metres_match_the_reference)
{
    // Every axis non-uniform (the buckets' lookup), a land mask and w, on local metres (no mapping).
    GriddedFlow::Grid g;
    g.times = {0.0, 3600.0, 4000.0, 86400.0, 90000.0};
    g.depths = {0.0, 5.0, 50.0, 51.0, 400.0};
    g.ys = {0.0, 700.0, 1000.0, 5000.0, 5001.0, 9000.0};
    g.xs = {-3000.0, 0.0, 10.0, 2500.0, 8000.0, 8100.0, 12000.0};
    const std::size_t spatial = g.depths.size() * g.ys.size() * g.xs.size(), total = spatial * g.times.size();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> speed(-1.0f, 1.0f);
    for (std::size_t n = 0; n < total; ++n)
    {
        g.u.push_back(speed(rng));
        g.v.push_back(speed(rng));
        g.w.push_back(0.01f * speed(rng));
    }
    g.land.assign(spatial, 0);
    for (std::size_t n = 0; n < spatial; n += 7)
        g.land[n] = 1;
    for (auto beyond : {GriddedFlow::BeyondWindow::Error, GriddedFlow::BeyondWindow::Hold})
    {
        const GriddedFlow fast(g, beyond);
        const GriddedFlow reference(fast, GriddedFlow::Lookup::Reference);
        std::uniform_real_distribution<double> ux(-4000.0, 13000.0), uy(-1000.0, 10000.0), uz(-5.0, 450.0),
            ut(-3600.0, 95000.0);
        std::uniform_int_distribution<std::size_t> pick(0, 6);
        for (int i = 0; i < 100000; ++i)
        {
            // Half the coordinates exactly on a node, where the stencil snaps.
            Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
            double t = ut(rng);
            if (i % 2)
            {
                p.x() = g.xs[pick(rng) % g.xs.size()];
                p.z() = g.depths[pick(rng) % g.depths.size()];
                t = g.times[pick(rng) % g.times.size()];
            }
            checkSame(fast, reference, p, t);
        }
        const double nan = std::numeric_limits<double>::quiet_NaN();
        checkSame(fast, reference, {100.0, 100.0, 10.0}, nan);
        checkSame(fast, reference, {100.0, nan, 10.0}, 0.0);
    }
}

BOOST_AUTO_TEST_CASE(tabulated_inverse_is_within_its_bound)
{
    // Over the grid's coverage, against the exact inverse and against the reference's.
    const auto flow = load("eac_hycom.nc", false);
    const auto &mapping = dynamic_cast<const GeographicMapping &>(*flow->mapping());
    const FlowExtent extent = flow->extent();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(extent.lower.x(), extent.upper.x()),
        uy(extent.lower.y(), extent.upper.y());
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i)
    {
        const double x = ux(rng), y = uy(rng);
        const Eigen::Vector2d tabulated = mapping.toGridTabulated(x, y);
        worst = std::max({worst, (tabulated - frame.toGeographic(x, y)).cwiseAbs().maxCoeff(),
                          (tabulated - mapping.toGrid(x, y)).cwiseAbs().maxCoeff()});
    }
    BOOST_TEST_MESSAGE("largest |toGridTabulated - exact|: " << worst << " deg");
    BOOST_CHECK_LE(worst, GeographicMapping::tabulatedError());
}

BOOST_AUTO_TEST_CASE(concurrent_fast_queries_agree_with_serial_ones)
{
    const auto flow = load("eac_hycom.nc", true);
    std::vector<Eigen::Vector3d> points;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(-90e3, 60e3), uy(-120e3, 50e3), uz(0.0, 900.0);
    for (int i = 0; i < 20000; ++i)
        points.emplace_back(ux(rng), uy(rng), uz(rng));
    std::vector<Eigen::Vector3d> serial, parallel[2];
    for (const auto &p : points)
        serial.push_back(flow->velocity(p, 3600.0));
    std::thread threads[2];
    for (int k = 0; k < 2; ++k)
        threads[k] = std::thread(
            [&, k]
            {
                for (const auto &p : points)
                    parallel[k].push_back(flow->velocity(p, 3600.0));
            });
    for (auto &t : threads)
        t.join();
    for (int k = 0; k < 2; ++k)
        BOOST_CHECK(parallel[k] == serial);
}
