#define BOOST_TEST_MODULE gridded_flow
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include "ompl_glider/flow/GriddedFlow.hpp"
#include "ompl_glider/util/Error.hpp"

using namespace ompl::glider;

namespace
{
    /** A field that is trilinear in (x, y, z) and linear in t, so interpolation must reproduce it exactly, plus
        node values that are not (to test node exactness separately). */
    Eigen::Vector3d trilinear(double x, double y, double z, double t)
    {
        return {0.1 + 1e-4 * x - 2e-4 * y + 3e-7 * x * y * 1e-2 + 1e-4 * z + 1e-6 * t,
                -0.2 + 5e-5 * x * 1e-3 * z + 2e-4 * y - 4e-7 * t, 1e-6 * x - 1e-6 * y * z * 1e-3};
    }

    struct Axes
    {
        std::vector<double> t{0, 3600, 9000};
        std::vector<double> z{0, 50, 150, 400};
        std::vector<double> y{-1000, 0, 1500, 4000, 4500};
        std::vector<double> x{0, 1000, 2000, 3000, 4000, 5000};
    };

    GriddedFlow::Grid makeGrid(const Axes &a, bool withW)
    {
        GriddedFlow::Grid g;
        g.times = a.t;
        g.depths = a.z;
        g.ys = a.y;
        g.xs = a.x;
        for (double t : a.t)
            for (double z : a.z)
                for (double y : a.y)
                    for (double x : a.x)
                    {
                        const Eigen::Vector3d v = trilinear(x, y, z, t);
                        g.u.push_back(static_cast<float>(v.x()));
                        g.v.push_back(static_cast<float>(v.y()));
                        if (withW)
                            g.w.push_back(static_cast<float>(v.z()));
                    }
        return g;
    }

    /** The stored node (float values, as the grid holds them) at time index it and spatial index n. */
    Eigen::Vector3d storedNode(const GriddedFlow::Grid &g, std::size_t it, std::size_t n)
    {
        const std::size_t k = it * (g.depths.size() * g.ys.size() * g.xs.size()) + n;
        return {g.u[k], g.v[k], g.w.empty() ? 0.0f : g.w[k]};
    }

    std::size_t nodeIndex(const Axes &a, std::size_t iz, std::size_t iy, std::size_t ix)
    {
        return (iz * a.y.size() + iy) * a.x.size() + ix;
    }
    /** A one-time, one-level lon/lat grid with (u, v) = \a field(lon, lat) at its nodes. */
    template <typename Field>
    GriddedFlow::Grid lonLatGrid(const std::vector<double> &lons, const std::vector<double> &lats, Field field)
    {
        GriddedFlow::Grid g;
        g.times = {0};
        g.depths = {0};
        g.ys = lats;
        g.xs = lons;
        for (double la : lats)
            for (double lo : lons)
            {
                const Eigen::Vector2d uv = field(lo, la);
                g.u.push_back(static_cast<float>(uv.x()));
                g.v.push_back(static_cast<float>(uv.y()));
            }
        return g;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(exact_at_nodes)
{
    const Axes a;
    const GriddedFlow::Grid g = makeGrid(a, true);
    const GriddedFlow flow(g);
    BOOST_CHECK(flow.isTimeVarying());
    for (std::size_t it = 0; it < a.t.size(); ++it)
        for (std::size_t iz = 0; iz < a.z.size(); ++iz)
            for (std::size_t iy = 0; iy < a.y.size(); ++iy)
                for (std::size_t ix = 0; ix < a.x.size(); ++ix)
                {
                    const Eigen::Vector3d expected = storedNode(g, it, nodeIndex(a, iz, iy, ix));
                    const Eigen::Vector3d got = flow.velocity({a.x[ix], a.y[iy], a.z[iz]}, a.t[it]);
                    BOOST_CHECK_EQUAL(got.x(), expected.x());
                    BOOST_CHECK_EQUAL(got.y(), expected.y());
                    BOOST_CHECK_EQUAL(got.z(), expected.z());
                }
}

BOOST_AUTO_TEST_CASE(linear_between_nodes)
{
    // The interpolant of float node values is multilinear in each cell: compare with the multilinear
    // combination of the stored nodes computed here independently, at random points and times.
    const Axes a;
    const GriddedFlow::Grid g = makeGrid(a, true);
    const GriddedFlow flow(g);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto bracket = [](const std::vector<double> &v, double q, std::size_t &i, double &f)
    {
        i = 0;
        while (i + 2 < v.size() && q > v[i + 1])
            ++i;
        f = (q - v[i]) / (v[i + 1] - v[i]);
    };
    for (int n = 0; n < 2000; ++n)
    {
        const double x = 5000 * u(rng), y = -1000 + 5500 * u(rng), z = 400 * u(rng), t = 9000 * u(rng);
        std::size_t ix, iy, iz, it;
        double fx, fy, fz, ft;
        bracket(a.x, x, ix, fx);
        bracket(a.y, y, iy, fy);
        bracket(a.z, z, iz, fz);
        bracket(a.t, t, it, ft);
        Eigen::Vector3d expected = Eigen::Vector3d::Zero();
        for (int c = 0; c < 16; ++c)
        {
            const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1, bt = (c >> 3) & 1;
            const double w = (bx ? fx : 1 - fx) * (by ? fy : 1 - fy) * (bz ? fz : 1 - fz) * (bt ? ft : 1 - ft);
            expected += w * storedNode(g, it + bt, nodeIndex(a, iz + bz, iy + by, ix + bx));
        }
        const Eigen::Vector3d got = flow.velocity({x, y, z}, t);
        BOOST_CHECK_SMALL((got - expected).norm(), 1e-12);
    }
    // Along one axis it is linear: the midpoint is the mean of its two nodes.
    const Eigen::Vector3d mid = flow.velocity({1500, 1500, 50}, 3600);
    const Eigen::Vector3d mean = 0.5 * (flow.nodeVelocity(1, 1, 2, 1) + flow.nodeVelocity(1, 1, 2, 2));
    BOOST_CHECK_SMALL((mid - mean).norm(), 1e-15);
}

BOOST_AUTO_TEST_CASE(land_is_not_zero_current)
{
    const Axes a;
    GriddedFlow::Grid g = makeGrid(a, false);
    g.land.assign(a.z.size() * a.y.size() * a.x.size(), 0);
    // One land node at (x 2000, y 1500, z 50); its values are garbage and must not leak.
    const std::size_t landNode = nodeIndex(a, 1, 2, 2);
    g.land[landNode] = 1;
    for (std::size_t it = 0; it < a.t.size(); ++it)
    {
        g.u[it * g.land.size() + landNode] = NAN;
        g.v[it * g.land.size() + landNode] = 1e20f;
    }
    const GriddedFlow flow(g);
    BOOST_CHECK(flow.nodeIsLand(1, 2, 2));
    BOOST_CHECK(flow.isLand({2000, 1500, 50}));
    BOOST_CHECK(flow.isLand({2500, 1000, 20}));   // stencil touches the node with non-zero weight
    BOOST_CHECK(!flow.isLand({1000, 1500, 50}));  // a neighbouring water node: zero weight on the land node
    BOOST_CHECK(!flow.isLand({2000, 1500, 150}));
    BOOST_CHECK(!flow.isLand({3000, 1500, 25}));
    BOOST_CHECK(!flow.isLand({2500, 4000, 50}));
    // Velocity near land comes from the water nodes only, and is finite.
    const Eigen::Vector3d v = flow.velocity({2500, 1000, 20}, 100);
    BOOST_CHECK(v.allFinite());
    BOOST_CHECK_LT(v.norm(), flow.maxSpeed());
    // At a water node next to land, the value is that node's exactly.
    BOOST_CHECK_EQUAL(flow.velocity({1000, 1500, 50}, 0).x(), static_cast<float>(trilinear(1000, 1500, 50, 0).x()));
    // Outside the horizontal coverage there is no water.
    BOOST_CHECK(flow.isLand({-10, 0, 0}));
    BOOST_CHECK(flow.isLand({0, 4600, 0}));
    BOOST_CHECK(!flow.isLand({0, 4500, 0}));
    // Depth beyond the layers holds them and is water.
    BOOST_CHECK(!flow.isLand({500, 0, 1000}));
    BOOST_CHECK_EQUAL(flow.velocity({500, 0, 1000}, 0).x(), flow.velocity({500, 0, 400}, 0).x());
}

BOOST_AUTO_TEST_CASE(time_window_policy)
{
    const Axes a;
    const GriddedFlow strict(makeGrid(a, false), GriddedFlow::BeyondWindow::Error, "test.nc");
    BOOST_CHECK_EQUAL(strict.extent().timeEnd, 9000.0);
    try
    {
        strict.velocity({0, 0, 0}, 9001);
        BOOST_ERROR("no error beyond the window");
    }
    catch (const OutOfDomainError &e)
    {
        const std::string m = e.what();
        BOOST_TEST_INFO(m);
        BOOST_CHECK(m.find("test.nc") != std::string::npos);
        BOOST_CHECK(m.find("9001") != std::string::npos);
        BOOST_CHECK(m.find("[0, 9000]") != std::string::npos);
    }
    BOOST_CHECK_THROW(strict.velocity({0, 0, 0}, -1), OutOfDomainError);
    BOOST_CHECK_THROW(strict.velocity({0, 0, NAN}, 0), OutOfDomainError);
    const GriddedFlow hold(makeGrid(a, false), GriddedFlow::BeyondWindow::Hold);
    BOOST_CHECK_EQUAL(hold.velocity({100, 200, 30}, 1e7).x(), hold.velocity({100, 200, 30}, 9000).x());
    BOOST_CHECK_EQUAL(hold.velocity({100, 200, 30}, -50).y(), hold.velocity({100, 200, 30}, 0).y());
    BOOST_CHECK(std::isinf(hold.extent().timeEnd));
    BOOST_CHECK_EQUAL(hold.timeWindow().second, 9000.0);
}

BOOST_AUTO_TEST_CASE(max_speed_bounds_samples_and_extent)
{
    const Axes a;
    const GriddedFlow flow(makeGrid(a, true));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double seen = 0.0;
    for (int n = 0; n < 20000; ++n)
        seen =
            std::max(seen, flow.velocity({5000 * u(rng), -1000 + 5500 * u(rng), 400 * u(rng)}, 9000 * u(rng)).norm());
    BOOST_CHECK_LE(seen, flow.maxSpeed());
    BOOST_CHECK_GT(seen, 0.9 * flow.maxSpeed());
    BOOST_CHECK_EQUAL(flow.extent().lower.x(), 0.0);
    BOOST_CHECK_EQUAL(flow.extent().upper.y(), 4500.0);
    BOOST_CHECK_EQUAL(flow.extent().upper.z(), 400.0);
}

BOOST_AUTO_TEST_CASE(single_value_axes_and_static_fields)
{
    GriddedFlow::Grid g;
    g.times = {0};
    g.depths = {0};
    g.ys = {0, 10};
    g.xs = {0, 10};
    g.u = {0, 1, 2, 3};
    g.v = {0, 0, 0, 0};
    const GriddedFlow flow(g);
    BOOST_CHECK(!flow.isTimeVarying());
    BOOST_CHECK_CLOSE(flow.velocity({5, 5, 300}, 1e9).x(), 1.5, 1e-12);
    BOOST_CHECK(std::isinf(flow.extent().timeEnd) || flow.extent().timeEnd == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_grids_are_input_errors)
{
    const Axes a;
    GriddedFlow::Grid g = makeGrid(a, false);
    g.u.pop_back();
    BOOST_CHECK_THROW(GriddedFlow{g}, InputError);
    g = makeGrid(a, false);
    g.xs[2] = g.xs[1];
    BOOST_CHECK_THROW(GriddedFlow{g}, InputError);
    g = makeGrid(a, false);
    g.v[7] = NAN;
    BOOST_CHECK_THROW(GriddedFlow{g}, InputError);
    g = makeGrid(a, false);
    g.land.assign(3, 0);
    BOOST_CHECK_THROW(GriddedFlow{g}, InputError);
}

BOOST_AUTO_TEST_CASE(geographic_grid_exact_at_nodes_and_linear_in_lon_lat)
{
    // A lon/lat grid through the fast mapping: node values are reproduced at the nodes' local positions, and a
    // point halfway in longitude along a parallel gets the mean of the two nodes.
    const GeoFrame frame(152.0, -33.0);
    const std::vector<double> lons{151.0, 151.5, 152.0, 152.5, 153.0}, lats{-34.0, -33.5, -33.0, -32.5};
    auto mapping = std::make_shared<GeographicMapping>(frame, lons.front(), lons.back(), lats.front(), lats.back());
    const GriddedFlow::Grid g = lonLatGrid(
        lons, lats,
        [](double lo, double la) { return Eigen::Vector2d(std::sin(lo) + la * 0.01, std::cos(la) - lo * 0.02); });
    const GriddedFlow flow(g, GriddedFlow::BeyondWindow::Hold, "geo", mapping);
    for (std::size_t iy = 0; iy < lats.size(); ++iy)
        for (std::size_t ix = 0; ix < lons.size(); ++ix)
        {
            const Eigen::Vector3d v = flow.velocity(flow.nodePosition(0, iy, ix), 0);
            BOOST_CHECK_EQUAL(static_cast<float>(v.x()), g.u[iy * lons.size() + ix]);
            BOOST_CHECK_EQUAL(static_cast<float>(v.y()), g.v[iy * lons.size() + ix]);
        }
    const Eigen::Vector2d mid = frame.toLocal(151.75, -33.5);
    const Eigen::Vector3d v = flow.velocity({mid.x(), mid.y(), 0}, 0);
    BOOST_CHECK_SMALL(v.x() - 0.5 * (double(g.u[1 * 5 + 1]) + double(g.u[1 * 5 + 2])), 1e-9);
    BOOST_CHECK(!flow.isLand({mid.x(), mid.y(), 0}));
    const Eigen::Vector2d outside = frame.toLocal(150.9, -33.5);
    BOOST_CHECK(flow.isLand({outside.x(), outside.y(), 0}));
}

BOOST_AUTO_TEST_CASE(max_speed_in_a_box_bounds_every_sample_there_and_ignores_a_jet_elsewhere)
{
    // A 2 m/s jet along the grid's eastern edge, weak water elsewhere: a box in the weak water must get a bound
    // near the weak speed, never below any sample in it, and a box reaching the jet the full speed.
    const Axes a;
    GriddedFlow::Grid g = makeGrid(a, true);
    for (std::size_t it = 0; it < a.t.size(); ++it)
        for (std::size_t iz = 0; iz < a.z.size(); ++iz)
            for (std::size_t iy = 0; iy < a.y.size(); ++iy)
            {
                const std::size_t k = it * a.z.size() * a.y.size() * a.x.size() + nodeIndex(a, iz, iy, 5);
                g.u[k] = 0.0f;
                g.v[k] = 2.0f;
            }
    const GriddedFlow flow(g);
    const Eigen::Vector3d lo(100, -500, 10), hi(1900, 1400, 120);
    const double inBox = flow.maxSpeedIn(lo, hi);
    BOOST_TEST(inBox < 0.5 * flow.maxSpeed());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 20000; ++n)
    {
        const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
        BOOST_TEST_REQUIRE(flow.velocity(p, 9000 * u(rng)).norm() <= inBox);
    }
    BOOST_TEST(flow.maxSpeedIn({3500, -500, 0}, {4100, 0, 50}) == flow.maxSpeed());
    BOOST_TEST(flow.maxVerticalSpeedIn(lo, hi) <= flow.maxVerticalSpeed());
}

BOOST_AUTO_TEST_CASE(max_speed_in_a_local_box_under_a_lon_lat_grid_bounds_every_sample_there)
{
    const GeoFrame frame(152.0, -33.0);
    const std::vector<double> lons{151.0, 151.25, 151.5, 151.75, 152.0, 152.25, 152.5, 152.75, 153.0};
    const std::vector<double> lats{-34.0, -33.75, -33.5, -33.25, -33.0, -32.75, -32.5};
    auto mapping = std::make_shared<GeographicMapping>(frame, lons.front(), lons.back(), lats.front(), lats.back());
    // Speed grows to the east and north, so the box's bound depends on where its outline maps.
    const GriddedFlow::Grid g = lonLatGrid(
        lons, lats, [](double lo, double la) { return Eigen::Vector2d(0.5 * (lo - 151.0) + 0.3 * (la + 34.0), 0.0); });
    const GriddedFlow flow(g, GriddedFlow::BeyondWindow::Hold, "geo", mapping);
    const Eigen::Vector3d lo(-40000, -30000, 0), hi(20000, 25000, 0);
    const double inBox = flow.maxSpeedIn(lo, hi);
    BOOST_TEST(inBox < flow.maxSpeed());
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double seen = 0.0;
    for (int n = 0; n < 20000; ++n)
    {
        const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), 0.0).cwiseProduct(hi - lo);
        seen = std::max(seen, flow.velocity(p, 0.0).norm());
    }
    BOOST_TEST(seen <= inBox);
    // No more than two grid steps past the box's corner: the cell holding it and one node of margin.
    const Eigen::Vector2d corner = mapping->toGrid(hi.x(), hi.y());
    BOOST_TEST(inBox <= 0.5 * (corner.x() + 0.5 - 151.0) + 0.3 * (corner.y() + 0.5 + 34.0));
}
